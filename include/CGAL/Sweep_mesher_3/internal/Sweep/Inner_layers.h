// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_INNER_LAYERS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_INNER_LAYERS_H

#include <CGAL/license/Sweep_mesher_3.h>
#include <CGAL/Sweep_mesher_3/Sweep_fit_reports.h>

// Section 2.4, eq. (27)-(28): the nodes of layer k are the source mesh mapped to level k from
// the source side and the target mesh mapped from the target side, blended by k/m.

#include <CGAL/Sweep_mesher_3/internal/Sweep/Boundary_residual_correction.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Level_affine_map_3.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Coordinates.h>
#include <CGAL/Sweep_mesher_3/internal/Parallel_for.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>

#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Sweep
/// The loops of every level: node `j` of all loops (outer and holes, concatenated in a fixed
/// order) at level `k`, for `k = 0` (source cap) to `m` (target cap). Level-major storage.
struct Sweep_levels
{
  std::size_t loop_nodes = 0;    ///< n, nodes per level
  std::size_t intervals = 0;     ///< m, the number of hexahedra layers
  std::vector<Eigen::Vector3d> nodes;

  const Eigen::Vector3d& node(std::size_t level, std::size_t j) const { return nodes[level * loop_nodes + j]; }
  Eigen::Vector3d& node(std::size_t level, std::size_t j) { return nodes[level * loop_nodes + j]; }
  std::vector<Eigen::Vector3d> level(std::size_t k) const
  {
    return std::vector<Eigen::Vector3d>(nodes.begin() + k * loop_nodes, nodes.begin() + (k + 1) * loop_nodes);
  }
};


namespace internal {

// Eq. (27) written as one affine map of (source node, target node):
// x_k = B_S x_S + B_T x_T + c with B_S = (1-w) A_0, B_T = w A_m.
struct Blended_level_map
{
  Eigen::Matrix3d source_part, target_part;
  Eigen::Vector3d translation;
};

// Whether all the level nodes lie in one plane (a flat sweep, with no volume), within 1e-9 of
// their extent.
inline bool all_levels_in_one_plane(const std::vector<Eigen::Vector3d>& nodes)
{
  if(nodes.size() < 4) return true;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for(const auto& x : nodes) centre += x;
  centre /= double(nodes.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double extent = 0;
  for(const auto& x : nodes)
  {
    scatter += (x - centre) * (x - centre).transpose();
    extent = std::max(extent, (x - centre).norm());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d normal = eigen.eigenvectors().col(0);
  for(const auto& x : nodes)
    if(std::abs(normal.dot(x - centre)) > 1e-9 * extent) return false;
  return true;
}

inline Blended_level_map blend_level_maps(const Level_affine_map_3& from_source,
                                          const Level_affine_map_3& from_target, double target_weight)
{
  Blended_level_map b;
  b.source_part = (1 - target_weight) * from_source.linear_part;
  b.target_part = target_weight * from_target.linear_part;
  b.translation = (1 - target_weight) * from_source.translation() + target_weight * from_target.translation();
  return b;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Computes the layers \f$ M_k = \phi_k(M_S) \f$ (eq. 28), k = 0..m, into `layer_points`
/// (node `i` of layer `k` at index `k * N + i`, N the number of cap nodes).
///
/// `source_nodes[i]` and `target_nodes[i]` are corresponding nodes of the cap meshes (the target
/// mesh stored in source order, as section 2.4 suggests). Cap node `loop_node_to_cap_node[j]` is
/// loop node `j` of `levels`: on every layer it takes the level's loop node exactly, so that the
/// layers conform to the linking-side meshes.
///
/// Each inner level fits eq. (25) on the source loops and eq. (26) on the target loops. When one
/// of the two systems is singular (for instance planar cap loops whose level centroid lies in the
/// cap plane, as in a U-shaped sweep), the level uses the other map alone and the report says so.
///
/// With `correction`, the misfit of the blended map at the level's loop nodes is spread over the
/// inner nodes (`Boundary_residual_correction`); without it the layers are eq. (28) exactly.
///
/// With `progress`, the levels are computed in about 50 rounds (each in parallel) and
/// `progress(fraction done)` is called after each, in the calling thread; the layers are the same.
///
/// \throws Sweep_error with `DEGENERATE_LOOPS_3` when both fits of a level are singular,
/// `TOO_FEW_LEVELS` when m < 1, `NON_FINITE_RESULT` on a non-finite node.
///
/// \pre `target_nodes.size() == source_nodes.size()`, `loop_node_to_cap_node.size() == levels.loop_nodes`
///      and `levels.nodes.size() == (levels.intervals + 1) * levels.loop_nodes`
///
/// \sa `fit_level_affine_map()`, `assemble_hexahedra()`
template <class Traits>
std::vector<Level_fit_report>
compute_layers(const Sweep_levels& levels, const std::vector<std::size_t>& loop_node_to_cap_node,
               const std::vector<Eigen::Vector3d>& source_nodes,
               const std::vector<Eigen::Vector3d>& target_nodes,
               std::vector<typename Traits::Point_3>& layer_points, const Traits& traits,
               double min_reciprocal_condition = default_min_reciprocal_condition,
               const Boundary_residual_correction* correction = nullptr,
               const std::function<void(double)>& progress = {})
{
  const std::size_t m = levels.intervals, N = source_nodes.size(), n = levels.loop_nodes;
  if(m < 1)
    throw Sweep_error(Error_code::TOO_FEW_LEVELS, "the sweep has m = 0 intervals; at least one layer of hexahedra (m >= 1) is needed");
  CGAL_precondition(target_nodes.size() == N && loop_node_to_cap_node.size() == n);
  CGAL_precondition(levels.nodes.size() == (m + 1) * n);

  // Cap node i is loop node loop_node_of_cap_node[i] of every level, or no loop node (n).
  std::vector<std::size_t> loop_node_of_cap_node(N, n);
  for(std::size_t j = 0; j < n; ++j) loop_node_of_cap_node[loop_node_to_cap_node[j]] = j;

  // Written in place; emptied again if an exception leaves it incomplete.
  layer_points.clear();
  layer_points.resize((m + 1) * N);
  for(std::size_t i = 0; i < N; ++i) layer_points[i] = internal::to_point_3(source_nodes[i], traits);

  const std::vector<Eigen::Vector3d> source_loops = levels.level(0), target_loops = levels.level(m);
  std::vector<Level_fit_report> reports(m + 1);
  reports[m].target_weight = 1;
  // The levels are independent: blocks of them run in parallel with TBB, each with its own
  // buffers; the first failing level (lowest k) is reported, as in one thread.
  std::vector<std::exception_ptr> level_error(m + 1);
  const auto make_layers = [&](std::size_t first_level, std::size_t last_level) {
    std::vector<Eigen::Vector3d> level_loops(n), layer_nodes(N), misfit(n);
    for(std::size_t k = first_level; k < last_level; ++k)
    try
    {
      level_loops.assign(levels.nodes.begin() + k * n, levels.nodes.begin() + (k + 1) * n);
      const Level_affine_map_3 from_source = // eq. (25)
        internal::fit_level_affine_map_unchecked(source_loops, level_loops, min_reciprocal_condition);
      const Level_affine_map_3 from_target = // eq. (26)
        internal::fit_level_affine_map_unchecked(target_loops, level_loops, min_reciprocal_condition);
      const bool source_ok = std::isfinite(from_source.rms_residual), target_ok = std::isfinite(from_target.rms_residual);
      Level_fit_report& report = reports[k];
      report.source_reciprocal_condition = from_source.reciprocal_condition;
      report.target_reciprocal_condition = from_target.reciprocal_condition;
      report.source_rms_residual = from_source.rms_residual;
      report.target_rms_residual = from_target.rms_residual;
      internal::Blended_level_map phi_k;
      if(!source_ok && !target_ok)
      {
        const Level_linear_map_3 similar_source = fit_level_similarity_map(source_loops, level_loops);
        const Level_linear_map_3 similar_target = fit_level_similarity_map(target_loops, level_loops);
        if(!similar_source.valid || !similar_target.valid || internal::all_levels_in_one_plane(levels.nodes))
        {
          std::ostringstream msg;
          msg << "level " << k << " of " << m
              << ": the 3D loops are degenerate: the 9x9 normal matrices of eq. 23 in Knupp's coordinates have "
                 "reciprocal condition numbers "
              << from_source.reciprocal_condition << " and " << from_target.reciprocal_condition
              << " from both caps (the loops are collinear, or planar with the level centroid in both cap planes; "
                 "here no similarity fits them either, or every level lies in one plane: a flat sweep)";
          throw Sweep_error(Error_code::DEGENERATE_LOOPS_3, msg.str());
        }
        report.similarity_fallback = true;
        report.target_weight = double(k) / double(m); // eq. (27)
        const double w = report.target_weight;
        phi_k.source_part = (1 - w) * similar_source.linear_part;
        phi_k.target_part = w * similar_target.linear_part;
        phi_k.translation = (1 - w) * similar_source.translation + w * similar_target.translation;
      }
      else
      {
        report.target_weight = !source_ok ? 1. : !target_ok ? 0. : double(k) / double(m); // eq. (27)
        phi_k = internal::blend_level_maps(from_source, from_target, report.target_weight);
      }
      const Eigen::Vector3d* level_k = levels.nodes.data() + k * n;
      typename Traits::Point_3* layer_k = layer_points.data() + k * N;
      const auto phi = [&](std::size_t i) {
        return Eigen::Vector3d(phi_k.source_part * source_nodes[i] + phi_k.target_part * target_nodes[i] + phi_k.translation);
      };
      for(std::size_t i = 0; i < N; ++i) // eq. (27)-(28); loop nodes take the level's node exactly
      {
        const std::size_t j = loop_node_of_cap_node[i];
        layer_nodes[i] = j < n ? level_k[j] : phi(i);
      }
      for(std::size_t j = 0; j < n; ++j)
      {
        misfit[j] = level_k[j] - phi(loop_node_to_cap_node[j]);
        report.max_loop_misfit = std::max(report.max_loop_misfit, misfit[j].norm());
      }
      if(correction) correction->add_extension(misfit, layer_nodes.data());
      for(std::size_t i = 0; i < N; ++i)
      {
        const Eigen::Vector3d& x = layer_nodes[i];
        if(!internal::is_finite(x))
        {
          std::ostringstream msg;
          msg << "node " << i << " of layer " << k << " is not finite";
          throw Sweep_error(Error_code::NON_FINITE_RESULT, msg.str());
        }
        layer_k[i] = internal::to_point_3(x, traits);
      }
    }
    catch(...)
    {
      level_error[k] = std::current_exception();
      return; // the later levels of this block are not needed
    }
  };
  const std::size_t inner_levels = m > 1 ? m - 1 : 0, grain = (std::max)(std::size_t(1), std::size_t(65536) / (N + 1));
  const std::size_t rounds = progress ? (std::min)(inner_levels, std::size_t(50)) : std::size_t(1);
  for(std::size_t r = 0; r < rounds; ++r)
  {
    const std::size_t begin = inner_levels * r / rounds, end = inner_levels * (r + 1) / rounds;
    internal::parallel_for_blocks(end - begin, grain, [&](std::size_t first, std::size_t last) {
      make_layers(begin + first + 1, begin + last + 1);
    });
    if(progress) progress(double(end) / double(inner_levels));
  }
  for(const std::exception_ptr& error : level_error)
    if(error)
    {
      layer_points.clear();
      std::rethrow_exception(error);
    }
  for(std::size_t i = 0; i < N; ++i) layer_points[m * N + i] = internal::to_point_3(target_nodes[i], traits);
  return reports;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_INNER_LAYERS_H
