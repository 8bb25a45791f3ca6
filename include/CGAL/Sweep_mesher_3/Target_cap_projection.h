// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_TARGET_CAP_PROJECTION_H
#define CGAL_SWEEP_MESHER_3_TARGET_CAP_PROJECTION_H

// Section 2.2, eq. (15): the target cap mesh is the source mesh mapped in parameter space by
// psi_0 and lifted by the target's phi. No root finding: nodes lie on the target by construction.

#include <CGAL/Sweep_mesher_3/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Coordinates.h>

#include <sstream>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Ref
/// The target cap mesh: node `i` corresponds to node `i` of the source cap mesh
/// (the correspondence is stored once, by order), with its target parameter and point.
struct Target_cap_nodes
{
  std::vector<Eigen::Vector2d> uv;
  std::vector<Eigen::Vector3d> points;
};

/// \ingroup PkgSweepMesher3Ref
/// Projects the source cap nodes onto the target cap (eq.\ 15): interior nodes by
/// \f$ \phi_T(\psi_0(u_S)) \f$; boundary node `source_cap.boundary_loops[l][j]` takes the given
/// target parameter `target_boundary_uv[l][j]`, so the target mesh conforms to the linking sides.
///
/// \tparam ParametricSurface a model of `ParametricSurface_3`
/// \throws Sweep_error with `NON_FINITE_RESULT` when phi returns a non-finite point.
template <class ParametricSurface, class Traits>
Target_cap_nodes project_onto_target_cap(const Cap_quad_mesh& source_cap,
                                         const std::vector<std::vector<Eigen::Vector2d>>& target_boundary_uv,
                                         const Parametric_affine_map_2& psi,
                                         const ParametricSurface& target_surface,
                                         const Traits& traits)
{
  CGAL_precondition(target_boundary_uv.size() == source_cap.boundary_loops.size());
  Target_cap_nodes target;
  target.uv.resize(source_cap.number_of_nodes());
  for(std::size_t i = 0; i < source_cap.number_of_nodes(); ++i)
    target.uv[i] = psi(source_cap.uv[i]); // eq. (14)
  for(std::size_t l = 0; l < source_cap.boundary_loops.size(); ++l)
  {
    CGAL_precondition(target_boundary_uv[l].size() == source_cap.boundary_loops[l].size());
    for(std::size_t j = 0; j < source_cap.boundary_loops[l].size(); ++j)
      target.uv[source_cap.boundary_loops[l][j]] = target_boundary_uv[l][j];
  }
  target.points.resize(target.uv.size());
  for(std::size_t i = 0; i < target.uv.size(); ++i) // eq. (15)
  {
    try { target.points[i] = internal::to_eigen(target_surface.point(internal::to_point_2(target.uv[i], traits)), traits); }
    catch(const std::out_of_range& e) // a surface defined on a bounded domain
    {
      std::ostringstream msg;
      msg << "source node " << i << " maps to the target parameter (" << target.uv[i][0] << ", " << target.uv[i][1]
          << "), outside the target cap (" << e.what()
          << "): the caps differ too much for the affine projection of eq. 14; the target needs smoothing";
      throw Sweep_error(Error_code::PROJECTION_OUTSIDE_TARGET, msg.str());
    }
    if(!internal::is_finite(target.points[i]))
    {
      std::ostringstream msg;
      msg << "the target surface returned a non-finite point at parameter (" << target.uv[i][0]
          << ", " << target.uv[i][1] << ") for source node " << i;
      throw Sweep_error(Error_code::NON_FINITE_RESULT, msg.str());
    }
  }
  return target;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_TARGET_CAP_PROJECTION_H
