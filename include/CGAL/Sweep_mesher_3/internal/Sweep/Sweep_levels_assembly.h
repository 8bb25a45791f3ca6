// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_SWEEP_LEVELS_ASSEMBLY_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_SWEEP_LEVELS_ASSEMBLY_H

#include <CGAL/license/Sweep_mesher_3.h>

// From the structured meshes of the linking sides to the level loops of section 2.4: sides are
// chained into one band per cap loop, and each band is matched node by node to a loop of the
// source cap mesh and to a loop of the target cap.

#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Inner_layers.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Linking_side_mesh.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <Eigen/Core>

#include <algorithm>
#include <limits>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Sweep
/// The boundary data of a sweep, in the order of the source cap's boundary loops.
struct Sweep_boundary
{
  Sweep_levels levels;                                      ///< loops of levels 0..m
  std::vector<std::vector<Eigen::Vector2d>> target_uv;      ///< target parameter of each source loop node
  std::vector<std::vector<std::size_t>> side_patch_of_edge; ///< linking side of each source boundary edge
};

namespace internal {

// Node j of a loop Q is node (offset +/- j) mod n of a candidate loop P.
struct Cyclic_correspondence
{
  std::size_t candidate = 0, offset = 0, n = 0;
  bool reversed = false;
  std::size_t operator()(std::size_t j) const { return reversed ? (offset + n - j) % n : (offset + j) % n; }
};

// Finds (offset, reversed) such that Q[j] ~ P[(offset +/- j) mod n] for every j.
inline bool match_cyclic_loops(const std::vector<Eigen::Vector3d>& P, const std::vector<Eigen::Vector3d>& Q,
                               double tolerance, Cyclic_correspondence& match)
{
  const std::size_t n = P.size();
  if(n != Q.size() || n == 0) return false;
  match.n = n;
  for(std::size_t start = 0; start < n; ++start)
  {
    if(!((P[start] - Q[0]).norm() <= tolerance)) continue;
    for(bool backwards : {false, true})
    {
      match.offset = start;
      match.reversed = backwards;
      bool all = true;
      for(std::size_t j = 1; j < n && all; ++j) all = (P[match(j)] - Q[j]).norm() <= tolerance;
      if(all) return true;
    }
  }
  return false;
}

// The first candidate loop not used yet that Q matches; marks it used.
inline bool match_unused_loop(const std::vector<std::vector<Eigen::Vector3d>>& candidates, std::vector<bool>& used,
                              const std::vector<Eigen::Vector3d>& Q, double tolerance, Cyclic_correspondence& match)
{
  for(std::size_t c = 0; c < candidates.size(); ++c)
    if(!used[c] && match_cyclic_loops(candidates[c], Q, tolerance, match))
    {
      match.candidate = c;
      used[c] = true;
      return true;
    }
  return false;
}

struct Band_loops
{
  std::size_t columns = 0;              // nodes per loop
  std::vector<Eigen::Vector3d> nodes;   // level-major, columns per level
  std::vector<std::size_t> side_of_segment; // global side index of segment c -> c+1
};

// Chains the side grids of one band: the right column of each side is the left column of the next.
inline Band_loops chain_band(const std::vector<Structured_side_grid>& sides, std::size_t first_side_index,
                             std::size_t band_index, double tolerance)
{
  Band_loops band;
  const std::size_t levels = sides.front().levels;
  for(std::size_t s = 0; s < sides.size(); ++s)
  {
    if(sides[s].levels != levels)
    {
      std::ostringstream msg;
      msg << "band " << band_index << ": linking side " << s << " has " << sides[s].levels - 1
          << " intervals along the sweep but side 0 has " << levels - 1 << "; all linking edges need the same m";
      throw Sweep_error(Error_code::UNEQUAL_OPPOSITE_SIDES, msg.str());
    }
    const Structured_side_grid& next = sides[(s + 1) % sides.size()];
    for(std::size_t k = 0; k < levels; ++k)
      if(!((sides[s].point(sides[s].columns - 1, k) - next.point(0, k)).norm() <= tolerance))
      {
        std::ostringstream msg;
        msg << "band " << band_index << ": the right edge of linking side " << s
            << " does not coincide with the left edge of the next side at level " << k
            << " (distance " << (sides[s].point(sides[s].columns - 1, k) - next.point(0, k)).norm()
            << "); give the sides of a band in order around the loop";
        throw Sweep_error(Error_code::LOOP_MISMATCH, msg.str());
      }
    band.columns += sides[s].columns - 1;
    for(std::size_t i = 0; i + 1 < sides[s].columns; ++i) band.side_of_segment.push_back(first_side_index + s);
  }
  band.nodes.reserve(levels * band.columns);
  for(std::size_t k = 0; k < levels; ++k)
    for(const Structured_side_grid& side : sides)
      for(std::size_t i = 0; i + 1 < side.columns; ++i) band.nodes.push_back(side.point(i, k));
  return band;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Assembles the sweep boundary from the linking-side grids, one band (a cyclic sequence of
/// sides) per cap loop. Level 0 takes the source mesh's boundary points and level m the target
/// points \f$ \phi_T(u_T) \f$, so both caps conform exactly; the side grids must agree with
/// them within `tolerance`.
///
/// \param source_cap the source cap mesh; its boundary loops fix the order of the result
/// \param bands the structured grids of the linking sides, one vector of sides per band, in order along its loop
/// \param target_loops_uv the target boundary loops as parameters
/// \param target_loops_points the same loops as points
/// \param tolerance the absolute distance within which nodes must match
/// \throws Sweep_error with `LOOP_MISMATCH` when the numbers of loops differ or a band matches no
/// cap loop, `UNEQUAL_OPPOSITE_SIDES` when two sides have different m.
inline Sweep_boundary
assemble_sweep_boundary(const Cap_quad_mesh& source_cap,
                        const std::vector<std::vector<Structured_side_grid>>& bands,
                        const std::vector<std::vector<Eigen::Vector2d>>& target_loops_uv,
                        const std::vector<std::vector<Eigen::Vector3d>>& target_loops_points,
                        double tolerance)
{
  const std::size_t loops = source_cap.boundary_loops.size();
  if(bands.size() != loops || target_loops_uv.size() != loops)
  {
    std::ostringstream msg;
    msg << "the source cap has " << loops << " boundary loop(s), the target cap "
        << target_loops_uv.size() << ", and " << bands.size()
        << " linking band(s) were given; one-to-one sweeping needs one band per loop on both caps";
    throw Sweep_error(Error_code::LOOP_MISMATCH, msg.str());
  }
  for(std::size_t b = 0; b < bands.size(); ++b)
    if(bands[b].empty())
    {
      std::ostringstream msg;
      msg << "linking band " << b << " has no side";
      throw Sweep_error(Error_code::LOOP_MISMATCH, msg.str());
    }

  // Loop sizes first: the clearest diagnosis of caps discretized differently.
  const auto sorted_sizes = [](const auto& loops_of_nodes) {
    std::vector<std::size_t> sizes;
    for(const auto& loop : loops_of_nodes) sizes.push_back(loop.size());
    std::sort(sizes.begin(), sizes.end());
    return sizes;
  };
  const std::vector<std::size_t> source_sizes = sorted_sizes(source_cap.boundary_loops);
  if(sorted_sizes(target_loops_uv) != source_sizes)
  {
    std::ostringstream msg;
    msg << "the source and target caps' boundary loops differ in size: source";
    for(std::size_t s : source_sizes) msg << " " << s;
    msg << " nodes, target";
    for(std::size_t s : sorted_sizes(target_loops_uv)) msg << " " << s;
    msg << " nodes; the loops must correspond node by node";
    throw Sweep_error(Error_code::LOOP_SIZE_MISMATCH, msg.str());
  }

  std::vector<internal::Band_loops> chained;
  std::size_t side_count = 0;
  for(std::size_t b = 0; b < bands.size(); ++b)
  {
    chained.push_back(internal::chain_band(bands[b], side_count, b, tolerance));
    side_count += bands[b].size();
  }
  const std::size_t levels = bands.front().front().levels;
  for(std::size_t b = 1; b < bands.size(); ++b)
    if(bands[b].front().levels != levels)
    {
      std::ostringstream msg;
      msg << "linking band " << b << " has " << bands[b].front().levels - 1 << " intervals but band 0 has "
          << levels - 1 << "; all linking edges need the same m";
      throw Sweep_error(Error_code::UNEQUAL_OPPOSITE_SIDES, msg.str());
    }
  const std::size_t m = levels - 1;

  Sweep_boundary boundary;
  boundary.levels.intervals = m;
  boundary.levels.loop_nodes = source_cap.number_of_boundary_nodes();
  boundary.levels.nodes.resize((m + 1) * boundary.levels.loop_nodes);
  boundary.target_uv.resize(loops);
  boundary.side_patch_of_edge.resize(loops);

  std::vector<std::vector<Eigen::Vector3d>> band_bottoms;
  for(const internal::Band_loops& band : chained)
    band_bottoms.emplace_back(band.nodes.begin(), band.nodes.begin() + band.columns);
  std::vector<bool> band_used(bands.size(), false), target_used(loops, false);
  std::size_t first_node = 0;
  for(std::size_t l = 0; l < loops; ++l)
  {
    const std::vector<std::size_t>& loop = source_cap.boundary_loops[l];
    const std::size_t n = loop.size();
    std::vector<Eigen::Vector3d> source_points;
    for(std::size_t v : loop) source_points.push_back(source_cap.points[v]);

    // The band whose level 0 is this source loop: source node j is band column column_of(j).
    internal::Cyclic_correspondence column_of;
    if(!internal::match_unused_loop(band_bottoms, band_used, source_points, tolerance, column_of))
    {
      std::ostringstream msg;
      msg << "boundary loop " << l << " of the source cap (" << n
          << " nodes) matches the bottom of no linking band: the bottom nodes of the linking sides"
             " must be the source mesh's boundary nodes";
      throw Sweep_error(Error_code::LOOP_MISMATCH, msg.str());
    }
    const internal::Band_loops& band = chained[column_of.candidate];
    const bool reversed = column_of.reversed;

    // The target loop that is this band's level m: band column c is target node target_node_of_column(c).
    const std::vector<Eigen::Vector3d> level_m(band.nodes.begin() + m * n, band.nodes.begin() + (m + 1) * n);
    internal::Cyclic_correspondence target_node_of_column;
    if(!internal::match_unused_loop(target_loops_points, target_used, level_m, tolerance, target_node_of_column))
    {
      std::ostringstream msg;
      msg << "the top of linking band " << column_of.candidate << " (" << n
          << " nodes) matches no boundary loop of the target cap: the target loops must lie at the"
             " top nodes of the linking sides";
      throw Sweep_error(Error_code::LOOP_MISMATCH, msg.str());
    }
    const std::size_t t = target_node_of_column.candidate;

    for(std::size_t j = 0; j < n; ++j)
    {
      const std::size_t c = column_of(j);
      const std::size_t target_node = target_node_of_column(c);
      boundary.target_uv[l].push_back(target_loops_uv[t][target_node]);
      boundary.levels.node(0, first_node + j) = source_points[j];
      for(std::size_t k = 1; k < m; ++k) boundary.levels.node(k, first_node + j) = band.nodes[k * n + c];
      boundary.levels.node(m, first_node + j) = target_loops_points[t][target_node];
      // Edge j -> j+1 of the source loop is band segment c -> c+1, or c-1 -> c when reversed.
      boundary.side_patch_of_edge[l].push_back(band.side_of_segment[reversed ? (c + n - 1) % n : c]);
    }
    first_node += n;
  }
  return boundary;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_SWEEP_LEVELS_ASSEMBLY_H
