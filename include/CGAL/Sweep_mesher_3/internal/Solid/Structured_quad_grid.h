// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_STRUCTURED_QUAD_GRID_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_STRUCTURED_QUAD_GRID_H

// Quadrilaterals read as one structured grid: a neighbour's mesh on a linking side of a sweep
// must be one (the sweep makes its own sides so), and its rows and columns are then the layers
// and the intervals along the cap curve.

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// Node (i, k) of a grid of `columns` x `rows` quadrilaterals, i along row 0, k across the rows.
struct Structured_quad_grid
{
  std::size_t columns = 0, rows = 0;
  std::vector<std::size_t> nodes; // (columns + 1) (rows + 1), row-major
  std::string failure;            // why the quads are not one grid; empty when they are
  bool found() const { return failure.empty(); }
  std::size_t node(std::size_t i, std::size_t k) const { return nodes[k * (columns + 1) + i]; }
};

// The grid of `quads` whose row 0 starts at node `corner` and runs along the border edge
// (corner, along): walked quad by quad along each row, then across to the next. Every quad must
// be met once, every row as long as the first, no node twice (a band closed on itself is no
// grid), and row 0's first quad must be the only one on (corner, along).
inline Structured_quad_grid structured_grid_of_quads(const std::vector<std::array<std::size_t, 4>>& quads, std::size_t corner,
                                                     std::size_t along)
{
  Structured_quad_grid grid;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> quads_of_edge;
  const auto key = [](std::size_t a, std::size_t b) { return std::make_pair((std::min)(a, b), (std::max)(a, b)); };
  for(std::size_t f = 0; f < quads.size(); ++f)
    for(int i = 0; i < 4; ++i) quads_of_edge[key(quads[f][i], quads[f][(i + 1) % 4])].push_back(f);
  std::vector<bool> used(quads.size(), false);
  // The quad on edge (a, b) not used yet, with its nodes as (a, b, c, d): b-c and a-d across.
  const auto quad_on = [&](std::size_t a, std::size_t b, std::array<std::size_t, 4>& abcd) {
    const auto found = quads_of_edge.find(key(a, b));
    if(found == quads_of_edge.end()) return false;
    for(std::size_t f : found->second)
    {
      if(used[f]) continue;
      const auto& q = quads[f];
      for(int i = 0; i < 4; ++i)
      {
        if(q[i] != a) continue;
        if(q[(i + 1) % 4] == b) abcd = {a, b, q[(i + 2) % 4], q[(i + 3) % 4]};
        else if(q[(i + 3) % 4] == b) abcd = {a, b, q[(i + 2) % 4], q[(i + 1) % 4]};
        else return false;
        used[f] = true;
        return true;
      }
    }
    return false;
  };
  const auto edge_uses = [&](std::size_t a, std::size_t b) {
    const auto found = quads_of_edge.find(key(a, b));
    return found == quads_of_edge.end() ? std::size_t(0) : found->second.size();
  };
  if(edge_uses(corner, along) != 1)
  {
    grid.failure = "no border edge at the corner";
    return grid;
  }
  // Row by row: `bottom` is the row's lower nodes, found from the row below.
  std::vector<std::size_t> bottom;
  std::array<std::size_t, 4> q;
  std::size_t first_a = corner, first_b = along;
  for(std::size_t k = 0;; ++k)
  {
    std::vector<std::size_t> lower{first_a}, upper;
    if(!quad_on(first_a, first_b, q))
    {
      grid.failure = "a row that ends early";
      return grid;
    }
    upper.push_back(q[3]);
    while(true)
    {
      lower.push_back(q[1]);
      upper.push_back(q[2]);
      // The next quad of the row is across (b, c); its bottom edge starts at b.
      const std::size_t b = q[1], c = q[2];
      if(edge_uses(b, c) == 1) break;
      std::array<std::size_t, 4> next;
      if(!quad_on(c, b, next)) // (c, b, x, y): b-x along the row's bottom, c-y along its top
      {
        grid.failure = "a quadrilateral met twice along a row";
        return grid;
      }
      q = {b, next[2], next[3], c};
    }
    if(k == 0)
    {
      grid.columns = lower.size() - 1;
      grid.nodes = lower;
    }
    else if(lower != bottom)
    {
      grid.failure = "rows of different lengths";
      return grid;
    }
    if(upper.size() != grid.columns + 1)
    {
      grid.failure = "rows of different lengths";
      return grid;
    }
    grid.nodes.insert(grid.nodes.end(), upper.begin(), upper.end());
    ++grid.rows;
    bottom = upper;
    if(edge_uses(upper[0], upper[1]) == 1) break;
    first_a = upper[0];
    first_b = upper[1];
  }
  if(grid.rows * grid.columns != quads.size())
  {
    grid.failure = std::to_string(quads.size()) + " quadrilaterals where a grid of " + std::to_string(grid.columns) + " x " +
                   std::to_string(grid.rows) + " has " + std::to_string(grid.rows * grid.columns);
    return grid;
  }
  std::vector<std::size_t> sorted = grid.nodes;
  std::sort(sorted.begin(), sorted.end());
  if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) grid.failure = "a node met twice (a band closed on itself)";
  return grid;
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_STRUCTURED_QUAD_GRID_H
