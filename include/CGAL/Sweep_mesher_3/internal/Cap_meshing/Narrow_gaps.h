// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_NARROW_GAPS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_NARROW_GAPS_H

// Narrow gaps in the cap mesher: a coarse quad that spans a gap between two boundary edges (two
// coarse triangles, each on one side of the gap) is split into four like any other, so a gap
// gets two rows of quadrilaterals however narrow it is, sheared where the coarse nodes of the two
// sides do not face each other (the 0.1 wide bridge between the holes of a revolved block at size
// 0.091: 0.56). Two remedies, each a variant that the cap mesher tries and keeps if its worst
// quad is better: coarse nodes aligned across the gap (narrow_gap_nodes(), the
// bridge: 0.73), and one row across: coarse quads split into two across the gap, their cross
// edges left with one fine segment, which makes each end of a chain of them odd; the cap
// mesher's parity paths join the ends like the odd loops (Uv_quad_mesher::join_odd_edges()).

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_templates.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Uv_loop_coarsening.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {
namespace uv_quad {

// A boundary node across a narrow gap from a node that faces it: each is the other's nearest
// node beyond its own neighbourhood (other loops, or its own loop more than 3 nodes away), at
// most `facing_offset` of an edge length off the line across, and closer than
// `narrow_gap_width` edges; `narrowest` where the gap is no wider than at its two neighbours.
struct Gap_node
{
  bool narrow = false;    // closer than `narrow_gap_width` edges to the boundary beyond its neighbourhood
  bool facing = false;    // faces node `facing_position` of loop `facing_loop` across a narrow gap
  bool narrowest = false; // facing, where the gap is narrowest
  std::size_t facing_loop = 0, facing_position = 0;
};

// What the cap mesher does at narrow gaps, one of the variants that Quad_mesh_of_uv_domain.h
// tries: coarse nodes that face each other across gaps (`aligned`: narrow_gap_nodes() by loop
// and position), coarse quads split across gaps (one row), spans of 3 fine edges at boundary
// nodes (true: starting there along the loop, false: ending there).
struct Narrow_gap_choice
{
  const std::vector<std::vector<Gap_node>>* aligned = nullptr;
  bool split_across = false;
  std::map<std::size_t, bool> span3_at;
};

// Aligning the coarse nodes across a gap: a loop coarsened before its neighbour across has its
// node where the gap is narrowest made a coarse edge's midpoint (centring the coarse quad across
// there); a loop coarsened after it keeps as coarse nodes those that face coarse nodes and skips
// those that face midpoints. Skipping costs this much less or more, about the cost of skipping
// a node where the boundary turns by 30 degrees.
constexpr double narrow_gap_alignment_cost = 1.;

// A variant of the cap mesh at narrow gaps replaces an earlier one (one row before aligned rows
// before the plain mesh) only when its worst quad is better by this: scaled Jacobians do not see
// the aspect ratio of two squeezed rows.
constexpr double narrow_gap_quality_margin = 0.01;

// A span of 3 fine edges where a chain of quads across a narrow gap ends costs its penalty and
// this much less (Uv_quad_mesher::narrow_gap_span3_requests()).
constexpr double narrow_gap_span3_bonus_cost = 1.;

// A coarse quad spans a narrow gap when its narrowest rung across (its two cross edges and the
// segment between the midpoints of its boundary edges) is shorter than this many fine edge
// lengths along the gap (one row of quads of aspect up to 1.5, rather than two of 0.75 and
// less) ...
constexpr double narrow_gap_width = 1.5;
// ... and its widest rung shorter than this many: a gap between two holes is narrow over a short
// length only, and a coarse quad whose narrowest rung is at its middle has its cross edges
// where the gap widens.
constexpr double widest_narrow_gap_rung = 2.75;
// The two quadrilaterals of a split across a gap must reach this scaled Jacobian (as a pair of
// triangles must in Uv_quad_mesher::pair_triangles()).
constexpr double minimum_narrow_gap_quality = 0.4;
// The coarse quad p0 p1 p2 p3 (counterclockwise) whose sides p0 p1 and p2 p3 are boundary edges
// with the fine midpoints m01 and m23: the worse of its two quads (p0, m01, m23, p3) and
// (m01, p1, p2, m23) when it spans a narrow gap, else -1.
inline double narrow_gap_split_quality(const Uv& p0, const Uv& m01, const Uv& p1, const Uv& p2, const Uv& m23, const Uv& p3)
{
  const double along = 0.25 * (length(p1 - p0) + length(p3 - p2));
  const double rungs[3] = {length(p3 - p0), length(m23 - m01), length(p2 - p1)};
  const double narrowest = (std::min)({rungs[0], rungs[1], rungs[2]}), widest = (std::max)({rungs[0], rungs[1], rungs[2]});
  if(!(narrowest < narrow_gap_width * along) || !(widest < widest_narrow_gap_rung * along)) return -1;
  return (std::min)(scaled_jacobian(p0, m01, m23, p3), scaled_jacobian(m01, p1, p2, m23));
}

// The Gap_node of every node of every loop (by loop and position). Coarse nodes that face each
// other make a symmetric coarse quad across the gap; where the nodes of the two sides are
// staggered, no coarsening helps (measured).
inline std::vector<std::vector<Gap_node>> narrow_gap_nodes(const std::vector<std::vector<Uv>>& loops)
{
  const double facing_offset = 0.25;
  typedef std::pair<std::size_t, std::size_t> Node; // loop, position
  std::vector<std::vector<double>> gap(loops.size());
  std::vector<std::vector<Node>> across(loops.size());
  const auto far_apart = [&](std::size_t k, std::size_t j, std::size_t l, std::size_t i) {
    const std::size_t n = loops[k].size();
    return l != k || (std::min)((i + n - j) % n, (j + n - i) % n) > 3;
  };
  for(std::size_t k = 0; k < loops.size(); ++k)
  {
    const std::size_t n = loops[k].size();
    gap[k].assign(n, HUGE_VAL);
    across[k].assign(n, Node(k, 0));
    for(std::size_t j = 0; j < n; ++j)
    {
      double nearest = HUGE_VAL;
      for(std::size_t l = 0; l < loops.size(); ++l)
      {
        const std::size_t m = loops[l].size();
        for(std::size_t i = 0; i < m; ++i)
        {
          if(far_apart(k, j, l, i) && far_apart(k, j, l, (i + 1) % m))
            gap[k][j] = (std::min)(gap[k][j], distance_to_segment(loops[k][j], loops[l][i], loops[l][(i + 1) % m]));
          if(far_apart(k, j, l, i) && length(loops[l][i] - loops[k][j]) < nearest)
          {
            nearest = length(loops[l][i] - loops[k][j]);
            across[k][j] = Node(l, i);
          }
        }
      }
    }
  }
  const auto edge_at = [&](const Node& v) {
    const std::vector<Uv>& loop = loops[v.first];
    const std::size_t n = loop.size(), j = v.second;
    return 0.5 * (length(loop[j] - loop[(j + n - 1) % n]) + length(loop[(j + 1) % n] - loop[j]));
  };
  const auto narrow = [&](const Node& v) { return gap[v.first][v.second] < narrow_gap_width * edge_at(v); };
  const auto local_minimum = [&](const Node& v) {
    const std::size_t n = loops[v.first].size(), j = v.second;
    const std::vector<double>& g = gap[v.first];
    return g[j] <= g[(j + n - 1) % n] && g[j] <= g[(j + 1) % n];
  };
  std::vector<std::vector<Gap_node>> nodes(loops.size());
  for(std::size_t k = 0; k < loops.size(); ++k)
  {
    nodes[k].resize(loops[k].size());
    for(std::size_t j = 0; j < loops[k].size(); ++j)
    {
      const Node here(k, j), there = across[k][j];
      Gap_node& g = nodes[k][j];
      g.narrow = narrow(here);
      if(!g.narrow || !narrow(there) || across[there.first][there.second] != here) continue;
      const double distance = length(loops[there.first][there.second] - loops[k][j]);
      const double offset = std::sqrt((std::max)(0., distance * distance - gap[k][j] * gap[k][j]));
      g.facing = offset <= facing_offset * edge_at(here);
      g.narrowest = g.facing && local_minimum(here) && local_minimum(there);
      g.facing_loop = there.first;
      g.facing_position = there.second;
    }
  }
  return nodes;
}

// A thin ring, the cap of a thin-walled tube: two loops with as many nodes each, every node of
// them narrow (narrow_gap_nodes()). It is meshed as one row of quadrilaterals, node i of the
// outer loop joined to node i + shift of the hole, the shift within 3 of the nearest node that
// gives the best worst quad; the general mesher gives such a ring two squeezed rows (0.45 at a
// wall of 0.66 elements, 0.21 at 0.22). Loops of different counts have no such row: the sweep
// gives a thin ring's loops equal counts (Solid_sweep::equalize_thin_ring_counts()).
// `oriented`: the outer loop counterclockwise, the hole clockwise, as input ids into `positions`;
// empty when the domain is no thin ring or the row has an inverted quad.
inline std::optional<Quad_builder> thin_ring_quads(const std::vector<std::vector<std::size_t>>& oriented, std::size_t outer,
                                                   const std::vector<Uv>& positions,
                                                   const std::vector<std::vector<Gap_node>>& gap_nodes)
{
  if(oriented.size() != 2 || oriented[0].size() != oriented[1].size() || oriented[0].size() < 3) return std::nullopt;
  for(const auto& loop : gap_nodes)
    for(const Gap_node& g : loop)
      if(!g.narrow) return std::nullopt;
  const std::vector<std::size_t>& out = oriented[outer];
  const std::vector<std::size_t> in(oriented[1 - outer].rbegin(), oriented[1 - outer].rend()); // counterclockwise
  const std::size_t n = out.size();
  std::size_t nearest = 0;
  for(std::size_t j = 1; j < n; ++j)
    if(length(positions[in[j]] - positions[out[0]]) < length(positions[in[nearest]] - positions[out[0]])) nearest = j;
  const auto quad_at = [&](std::size_t i, std::size_t shift) {
    return std::array<std::size_t, 4>{out[i], out[(i + 1) % n], in[(i + 1 + shift) % n], in[(i + shift) % n]};
  };
  const auto worst_of = [&](std::size_t shift) {
    double worst = 1;
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::array<std::size_t, 4> q = quad_at(i, shift);
      worst = (std::min)(worst, scaled_jacobian(positions[q[0]], positions[q[1]], positions[q[2]], positions[q[3]]));
    }
    return worst;
  };
  std::size_t best_shift = nearest;
  double best = worst_of(nearest);
  for(std::size_t k = 1; k <= 3 && k < n; ++k)
    for(std::size_t shift : {(nearest + k) % n, (nearest + n - k) % n})
    {
      const double worst = worst_of(shift);
      if(worst > best)
      {
        best = worst;
        best_shift = shift;
      }
    }
  if(!(best > 0)) return std::nullopt;
  Quad_builder ring;
  ring.nodes = positions;
  ring.quality_min = best;
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::array<std::size_t, 4> q = quad_at(i, best_shift);
    ring.quads.push_back(q);
    ring.quality_sum += scaled_jacobian(positions[q[0]], positions[q[1]], positions[q[2]], positions[q[3]]);
  }
  ring.narrow_gap_quads = n;
  return ring;
}

} // namespace uv_quad
} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_NARROW_GAPS_H
