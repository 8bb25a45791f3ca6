// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_PROJECTION_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_PROJECTION_H

#include <CGAL/license/Sweep_mesher_3.h>

// Section 2.2, eq. (15): the target cap mesh is the source mesh mapped in parameter space by
// psi_0 and lifted by the target's phi. No root finding: nodes lie on the target by construction.

#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Coordinates.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Point_in_domain.h>

#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Sweep
/// The target cap mesh: node `i` corresponds to node `i` of the source cap mesh
/// (the correspondence is stored once, by order), with its target parameter and point.
struct Target_cap_nodes
{
  std::vector<Eigen::Vector2d> uv;
  std::vector<Eigen::Vector3d> points;
};

/// \ingroup PkgSweepMesher3Sweep
/// The target parameters of the source cap nodes (eq.\ 14): interior node `i` at
/// \f$ \psi_0(u_S) \f$; boundary node `source_cap.boundary_loops[l][j]` at the given target
/// parameter `target_boundary_uv[l][j]`, so the target mesh conforms to the linking sides.
inline std::vector<Eigen::Vector2d> target_cap_parameters(const Cap_quad_mesh& source_cap,
                                                          const std::vector<std::vector<Eigen::Vector2d>>& target_boundary_uv,
                                                          const Parametric_affine_map_2& psi)
{
  CGAL_precondition(target_boundary_uv.size() == source_cap.boundary_loops.size());
  std::vector<Eigen::Vector2d> uv(source_cap.number_of_nodes());
  for(std::size_t i = 0; i < source_cap.number_of_nodes(); ++i)
    uv[i] = psi(source_cap.uv[i]); // eq. (14)
  for(std::size_t l = 0; l < source_cap.boundary_loops.size(); ++l)
  {
    CGAL_precondition(target_boundary_uv[l].size() == source_cap.boundary_loops[l].size());
    for(std::size_t j = 0; j < source_cap.boundary_loops[l].size(); ++j)
      uv[source_cap.boundary_loops[l][j]] = target_boundary_uv[l][j];
  }
  return uv;
}

/// \ingroup PkgSweepMesher3Sweep
/// Lifts target parameters onto the target cap (eq.\ 15): `target.points[i]` is
/// \f$ \phi_T(\) `target.uv[i]` \f$. Outside the domain of a surface defined on a bounded
/// domain (its `point_if_in_domain()` is empty) a node is flagged in the result (its point is
/// left unchanged), so that the caller can smooth it back in; see `smooth_target_cap_parameters()`.
///
/// \tparam ParametricSurface a model of `ParametricSurface_3`
/// \throws Sweep_error with `NON_FINITE_RESULT` when phi returns a non-finite point.
template <class ParametricSurface, class Traits>
std::vector<bool> lift_target_cap_nodes(Target_cap_nodes& target, const ParametricSurface& target_surface,
                                        const Traits& traits)
{
  std::vector<bool> outside(target.uv.size(), false);
  target.points.resize(target.uv.size(), Eigen::Vector3d::Zero());
  for(std::size_t i = 0; i < target.uv.size(); ++i) // eq. (15)
  {
    const auto point = internal::point_if_in_domain(target_surface, internal::to_point_2(target.uv[i], traits));
    if(!point) { outside[i] = true; continue; }
    target.points[i] = internal::to_eigen(*point, traits);
    if(!internal::is_finite(target.points[i]))
    {
      std::ostringstream msg;
      msg << "the target surface returned a non-finite point at parameter (" << target.uv[i][0]
          << ", " << target.uv[i][1] << ") for source node " << i;
      throw Sweep_error(Error_code::NON_FINITE_RESULT, msg.str());
    }
  }
  return outside;
}

/// \ingroup PkgSweepMesher3Sweep
/// The error for node `i` of `target`, flagged outside the target cap by
/// `lift_target_cap_nodes()`, with its target parameter and `advice`.
template <class ParametricSurface, class Traits>
Sweep_error projection_outside_target_error(std::size_t i, const Target_cap_nodes& target,
                                            const ParametricSurface& /*target_surface*/, const Traits& /*traits*/,
                                            const std::string& advice)
{
  std::ostringstream msg;
  msg << "source node " << i << " maps to the target parameter (" << target.uv[i][0] << ", " << target.uv[i][1]
      << "), outside the target cap";
  msg << ": " << advice;
  return Sweep_error(Error_code::PROJECTION_OUTSIDE_TARGET, msg.str());
}

/// \ingroup PkgSweepMesher3Sweep
/// Projects the source cap nodes onto the target cap, eq.\ (14) then (15), without smoothing:
/// `target_cap_parameters()` then `lift_target_cap_nodes()`.
///
/// \tparam ParametricSurface a model of `ParametricSurface_3`
/// \throws Sweep_error with `PROJECTION_OUTSIDE_TARGET` when a node falls outside the target's
///   domain, with `NON_FINITE_RESULT` when phi returns a non-finite point.
template <class ParametricSurface, class Traits>
Target_cap_nodes project_onto_target_cap(const Cap_quad_mesh& source_cap,
                                         const std::vector<std::vector<Eigen::Vector2d>>& target_boundary_uv,
                                         const Parametric_affine_map_2& psi,
                                         const ParametricSurface& target_surface,
                                         const Traits& traits)
{
  Target_cap_nodes target;
  target.uv = target_cap_parameters(source_cap, target_boundary_uv, psi);
  const std::vector<bool> outside = lift_target_cap_nodes(target, target_surface, traits);
  for(std::size_t i = 0; i < outside.size(); ++i)
    if(outside[i])
      throw projection_outside_target_error(
        i, target, target_surface, traits, "the caps differ too much for the affine projection of eq. 14; the target needs smoothing");
  return target;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_PROJECTION_H
