// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_SMOOTHING_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_SMOOTHING_H

#include <CGAL/license/Sweep_mesher_3.h>

// When the caps are not affine images of each other (a convex source, a target with
// concavities: the paper's example 5), the projected target mesh of eq. (14) folds near the
// concavities or leaves the target. The paper then smooths the target surface mesh; this stage
// does it in the target's parameter space, boundary nodes fixed. First try, the paper's examples'
// way: Laplacian moves untangle the folded region, then the guarded smoother of
// Quad_mesh_smoothing.h raises the worst quads. Where that leaves folds (stars, holes that move
// and resize), the fallback of internal/Target_cap_untangling.h: a harmonic map of the source mesh
// onto the target boundary, Knupp's untangling by optimization where it still folds, then the
// guarded smoother. With the boundary fixed and no quad folded the mesh is an embedding, so every
// node lies inside the target's boundary loops.

#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/Target_smoothing.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_smoothing.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_untangling.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {


namespace internal {
namespace target_smoothing {

using quad_smoothing::Point;
typedef std::array<std::size_t, 4> Quad;

// The first try: the free nodes of folded quads and the nodes off the target move to the mean of
// their edge neighbours; when that stalls, the moving region grows by one ring of quads. Returns
// the number of passes.
inline std::size_t untangle_by_laplacian_moves(std::vector<Point>& uv, const std::vector<Quad>& quads,
                                               const std::vector<bool>& fixed, const std::vector<bool>& outside,
                                               std::size_t folded_before)
{
  using target_untangling::folded_quads;
  std::vector<std::vector<std::size_t>> neighbours(uv.size());
  for(const auto& q : quads)
    for(int c = 0; c < 4; ++c)
    {
      neighbours[q[c]].push_back(q[(c + 1) % 4]);
      neighbours[q[c]].push_back(q[(c + 3) % 4]);
    }
  std::vector<bool> moving(uv.size(), false);
  for(std::size_t i = 0; i < uv.size(); ++i) moving[i] = outside[i] && !fixed[i];
  std::size_t best_folded = folded_before, stalled = 0, passes = 0;
  for(std::size_t pass = 0; pass < 400; ++pass)
  {
    const std::vector<std::size_t> folded = folded_quads(uv, quads);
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
    passes = pass + 1;
    if(folded.empty()) break; // only nodes off the target had to move: one pass brought them in
  }
  return passes;
}

// The fallback, from the projection `uv`: the harmonic map of the source mesh, Knupp's untangling
// where it folds, then the guarded smoother. Fills the fallback's fields of `report`.
inline void untangle_from_harmonic_map(const std::vector<Point>& source_uv, std::vector<Point>& uv,
                                       const std::vector<Quad>& quads, const std::vector<bool>& fixed,
                                       Target_smoothing_report& report)
{
  using namespace target_untangling;
  // A safety net: test_target_cap_smoothing's caps need at most 324 sweeps.
  const std::size_t max_untangling_sweeps = 5000;
  // The untangled mesh is valid but distorted where nodes had to travel: more local optimization
  // than the default 8 passes. On test_target_cap_smoothing's caps whose harmonic map folds, the
  // worst quad after 8 / 40 / 100 / 200 passes is 0.19 / 0.40 / 0.41 / 0.41 in the ranges
  // and 0.05 / 0.14 / 0.16 / 0.16 beyond them (stopping when a round of 10 passes raises it by
  // less than 0.005 gives 0.29 and 0.11 in the same time).
  Quad_smoothing_options options;
  options.optimization_passes = 100;
  report.method = Target_smoothing_method::HARMONIC_MAP;
  harmonic_map(source_uv, quads, fixed, uv); // if it cannot be solved, the untangling starts from the projection
  report.folded_after_harmonic_map = folded_quads(uv, quads).size();
  if(report.folded_after_harmonic_map > 0)
  {
    report.method = Target_smoothing_method::OPTIMIZATION_UNTANGLING;
    const std::vector<double> floors = corner_area_floors(source_uv, uv, quads);
    report.optimization_sweeps = Corner_untangler(uv, quads, fixed, floors).untangle(max_untangling_sweeps);
  }
  quad_smoothing::smooth(uv, quads, fixed, options);
}

} // namespace target_smoothing
} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Smooths the interior nodes of the projected target cap in its parameter space (the paper's
/// target smoothing, section 3, examples 5 and 7), boundary nodes fixed, when `policy` asks for
/// it. First Laplacian untangling of the folded region and the guarded smoother of
/// `smooth_quad_mesh_in_uv()`; if quads stay folded, a harmonic map of the source mesh onto the
/// target boundary (mean-value weights of the source mesh), Knupp's untangling by optimization
/// where that folds, and the guarded smoother. This unfolds any target whose loops correspond to
/// the source's (a simple outer loop, the holes inside it, in the same directions); if quads stay
/// folded, `failure_reason` says why.
///
/// \param source the source cap (its quads and boundary loops give the target's connectivity)
/// \param target_uv the projected target parameters, node `i` for source node `i`; changed in place
/// \param outside `outside[i]` is `true` when node `i` could not be lifted onto the target
/// \param policy when to smooth
/// \param smooth_below with `WHEN_NEEDED`, smooth also when the worst quad in uv is below this
/// \param fixed_nodes inner nodes kept where they are, as the boundary nodes (a neighbour's mesh
///   inside the target cap)
inline Target_smoothing_report smooth_target_cap_parameters(const Cap_quad_mesh& source,
                                                            std::vector<Eigen::Vector2d>& target_uv,
                                                            const std::vector<bool>& outside, Target_smoothing policy,
                                                            double smooth_below = 0.,
                                                            const std::vector<std::size_t>& fixed_nodes = {})
{
  using internal::quad_smoothing::Point;
  using internal::target_untangling::folded_quads;
  using internal::target_untangling::worst_quad;
  std::vector<Point> uv(target_uv.size()), source_uv(source.uv.size());
  for(std::size_t i = 0; i < uv.size(); ++i) uv[i] = {target_uv[i][0], target_uv[i][1]};
  for(std::size_t i = 0; i < source_uv.size(); ++i) source_uv[i] = {source.uv[i][0], source.uv[i][1]};
  const std::vector<std::array<std::size_t, 4>> quads = internal::quad_smoothing::counterclockwise_quads(uv, source.quads);
  std::vector<bool> fixed(uv.size(), false);
  for(const auto& loop : source.boundary_loops)
    for(std::size_t v : loop) fixed[v] = true;
  for(std::size_t v : fixed_nodes) fixed[v] = true;

  Target_smoothing_report report;
  report.folded_before = folded_quads(uv, quads).size();
  report.outside_before = std::size_t(std::count(outside.begin(), outside.end(), true));
  report.min_before = report.min_after = worst_quad(uv, quads);
  const bool needed = report.folded_before > 0 || report.outside_before > 0 || report.min_before < smooth_below;
  if(policy == Target_smoothing::NEVER || (policy == Target_smoothing::WHEN_NEEDED && !needed)) return report;
  report.smoothed = true;

  const std::vector<Point> projected = uv;
  report.method = Target_smoothing_method::LAPLACIAN_UNTANGLING;
  report.untangling_passes = internal::target_smoothing::untangle_by_laplacian_moves(uv, quads, fixed, outside, report.folded_before);
  internal::quad_smoothing::smooth(uv, quads, fixed, Quad_smoothing_options());
  report.folded_after = report.folded_after_first_try = folded_quads(uv, quads).size();
  if(report.folded_after_first_try > 0)
  {
    std::vector<Point> fallback = projected;
    Target_smoothing_report fallback_report = report;
    internal::target_smoothing::untangle_from_harmonic_map(source_uv, fallback, quads, fixed, fallback_report);
    fallback_report.folded_after = folded_quads(fallback, quads).size();
    if(fallback_report.folded_after <= report.folded_after)
    {
      uv.swap(fallback);
      report = fallback_report;
    }
    else // keep the first try's mesh, report what the fallback did
    {
      report.folded_after_harmonic_map = fallback_report.folded_after_harmonic_map;
      report.optimization_sweeps = fallback_report.optimization_sweeps;
    }
  }
  report.min_after = worst_quad(uv, quads);
  if(report.folded_after > 0)
    report.failure_reason = internal::target_untangling::why_target_stays_folded(source_uv, uv, quads, source.boundary_loops,
                                                                                 fixed, folded_quads(uv, quads));
  for(std::size_t i = 0; i < uv.size(); ++i)
    if(!fixed[i]) target_uv[i] = Eigen::Vector2d(uv[i].u, uv[i].v);
  return report;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_SMOOTHING_H
