// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_TARGET_CAP_SMOOTHING_H
#define CGAL_SWEEP_MESHER_3_TARGET_CAP_SMOOTHING_H

// When the caps are not affine images of each other (a convex source, a target with
// concavities: the paper's example 5), the projected target mesh of eq. (14) folds near the
// concavities or leaves the target. The paper then smooths the target surface mesh; this stage
// does it in the target's parameter space, boundary nodes fixed: Laplacian moves untangle the
// folded region, then the guarded smoother of Quad_mesh_smoothing.h raises the worst quads.

#include <CGAL/Sweep_mesher_3/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/Quad_mesh_smoothing.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Ref
/// When the target cap mesh is smoothed after its projection.
enum class Target_smoothing
{
  NEVER,       ///< keep the projection of eq.\ (15); folds and nodes outside the target are errors
  WHEN_NEEDED, ///< smooth when a projected quad folds (or is worse than the threshold) or a node leaves the target
  ALWAYS       ///< always smooth the target's interior nodes
};

/// \ingroup PkgSweepMesher3Ref
/// What the target smoothing found and did; qualities are scaled Jacobians of the quads in the
/// target's parameter space (`quad_scaled_jacobian_in_uv()` semantics, 1 for a rectangle).
struct Target_smoothing_report
{
  bool smoothed = false;                ///< whether the interior nodes were moved
  std::size_t folded_before = 0;        ///< projected quads with a non-positive scaled Jacobian in uv
  std::size_t outside_before = 0;       ///< projected nodes outside the target cap
  double min_before = 0, min_after = 0; ///< worst quad in uv before and after (the same if not smoothed)
  std::size_t untangling_passes = 0;    ///< Laplacian passes spent removing folds
  std::size_t folded_after = 0;         ///< quads still folded after smoothing (then the sweep fails)
};

/// \ingroup PkgSweepMesher3Ref
/// Smooths the interior nodes of the projected target cap in its parameter space (the paper's
/// target smoothing, section 3, examples 5 and 7), boundary nodes fixed, when `policy` asks for
/// it.
///
/// \param source the source cap (its quads and boundary loops give the target's connectivity)
/// \param target_uv the projected target parameters, node `i` for source node `i`; changed in place
/// \param outside `outside[i]` is `true` when node `i` could not be lifted onto the target
/// \param policy when to smooth
/// \param smooth_below with `WHEN_NEEDED`, smooth also when the worst quad in uv is below this
inline Target_smoothing_report smooth_target_cap_parameters(const Cap_quad_mesh& source,
                                                            std::vector<Eigen::Vector2d>& target_uv,
                                                            const std::vector<bool>& outside, Target_smoothing policy,
                                                            double smooth_below = 0.)
{
  using internal::quad_smoothing::Point;
  using internal::quad_smoothing::quad_scaled_jacobian;
  std::vector<Point> uv(target_uv.size());
  for(std::size_t i = 0; i < uv.size(); ++i) uv[i] = {target_uv[i][0], target_uv[i][1]};
  const std::vector<std::array<std::size_t, 4>> quads = internal::quad_smoothing::counterclockwise_quads(uv, source.quads);
  std::vector<bool> fixed(uv.size(), false);
  for(const auto& loop : source.boundary_loops)
    for(std::size_t v : loop) fixed[v] = true;

  const auto folded_quads = [&]() {
    std::vector<std::size_t> folded;
    for(std::size_t q = 0; q < quads.size(); ++q)
      if(!(quad_scaled_jacobian(uv[quads[q][0]], uv[quads[q][1]], uv[quads[q][2]], uv[quads[q][3]]) > 0)) folded.push_back(q);
    return folded;
  };
  const auto worst_quad = [&]() {
    double worst = 1.;
    for(const auto& q : quads) worst = (std::min)(worst, quad_scaled_jacobian(uv[q[0]], uv[q[1]], uv[q[2]], uv[q[3]]));
    return worst;
  };

  Target_smoothing_report report;
  report.folded_before = folded_quads().size();
  report.outside_before = std::size_t(std::count(outside.begin(), outside.end(), true));
  report.min_before = report.min_after = worst_quad();
  const bool needed = report.folded_before > 0 || report.outside_before > 0 || report.min_before < smooth_below;
  if(policy == Target_smoothing::NEVER || (policy == Target_smoothing::WHEN_NEEDED && !needed)) return report;
  report.smoothed = true;

  // Untangling: the free nodes of folded quads and the nodes off the target move to the mean of
  // their edge neighbours; when that stalls, the moving region grows by one ring of quads.
  std::vector<std::vector<std::size_t>> neighbours(uv.size());
  for(const auto& q : quads)
    for(int c = 0; c < 4; ++c)
    {
      neighbours[q[c]].push_back(q[(c + 1) % 4]);
      neighbours[q[c]].push_back(q[(c + 3) % 4]);
    }
  std::vector<bool> moving(uv.size(), false);
  for(std::size_t i = 0; i < uv.size(); ++i) moving[i] = outside[i] && !fixed[i];
  std::size_t best_folded = report.folded_before, stalled = 0;
  for(std::size_t pass = 0; pass < 400; ++pass)
  {
    const std::vector<std::size_t> folded = folded_quads();
    for(std::size_t q : folded)
      for(std::size_t v : quads[q]) moving[v] = moving[v] || !fixed[v];
    if(folded.size() < best_folded) { best_folded = folded.size(); stalled = 0; }
    else if(++stalled % 10 == 0)
    {
      const std::vector<bool> was = moving;
      for(std::size_t v = 0; v < uv.size(); ++v)
        if(was[v])
          for(std::size_t w : neighbours[v]) moving[w] = moving[w] || !fixed[w];
    }
    for(std::size_t v = 0; v < uv.size(); ++v)
    {
      if(!moving[v] || neighbours[v].empty()) continue;
      Point mean = {0, 0};
      for(std::size_t w : neighbours[v]) mean = mean + uv[w];
      uv[v] = (1. / double(neighbours[v].size())) * mean;
    }
    report.untangling_passes = pass + 1;
    if(folded.empty()) break; // only nodes off the target had to move: one pass brought them in
  }
  internal::quad_smoothing::smooth(uv, quads, fixed, Quad_smoothing_options());
  report.folded_after = folded_quads().size();
  report.min_after = worst_quad();
  for(std::size_t i = 0; i < uv.size(); ++i) target_uv[i] = Eigen::Vector2d(uv[i].u, uv[i].v);
  return report;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_TARGET_CAP_SMOOTHING_H
