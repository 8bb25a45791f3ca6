// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_SOLID_SWEEP_REPORT_H
#define CGAL_SWEEP_MESHER_3_SOLID_SWEEP_REPORT_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_optimization.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>
#include <CGAL/Sweep_mesher_3/Target_smoothing.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Main
/// What `CGAL::make_sweep_mesh_3()` found, chose and did (named parameter `sweep_report`).
struct Solid_sweep_report
{
  /// the validation of the input surface (`solid_from_polygon_soup()`), when it was validated
  Solid_input_report input;
  bool size_from_curvature = false; ///< whether the default size was lowered for curved cap boundaries
  std::string description;       ///< the caps and linking faces found, and why this pair
  bool input_reoriented = false; ///< `true` when the input surface was oriented inward and was reversed
  double element_size = 0;       ///< the size used
  std::size_t layers = 0;        ///< m, the layers used
  std::size_t source_quads = 0;  ///< quadrilaterals of the source (and target) cap
  double source_cap_min_scaled_jacobian = 0;  ///< worst `quadrilateral_scaled_jacobian()` of the source cap
  double source_cap_mean_scaled_jacobian = 0; ///< mean of the same
  /// how the nodes of annular linking bands were paired across them: "affine caps" (the shift
  /// that fits an affine map of the caps best), "closest in space" (kept after a retry because
  /// it gave the better mesh), or empty without annular bands
  std::string band_correspondence;
  /// `true` when the solid was swept the other way round (the smaller cap as the source) because
  /// that gave the better mesh (see `make_sweep_mesh_3()`)
  bool caps_swapped = false;
  /// `true` when the linking sides' levels were spaced by height between the caps (on parallel
  /// planes) instead of by arc length, because that gave the better layers
  bool levels_by_height = false;
  /// the pass of the recognition that gave the sweep: 0 at sharp edges, 1 with planar regions
  /// separated, 2 with stacked side faces merged, 3 with cylindrical regions separated too
  /// (`find_sweep_topology()`); a later pass is
  /// tried when the hexahedra of an earlier one do not fill the solid
  int recognition_pass = 0;
  Target_smoothing_report target_smoothing;   ///< whether the target cap was smoothed, and why
  Hexahedral_optimization_report optimization; ///< whether the hexahedra were optimized, quality before and after
  /// the face (patch) of each triangle of the solid, by its index, in the segmentation that gave
  /// the sweep (when the solid is refused as not sweepable: its faces at sharp edges); the
  /// triangles are the input's, in the order of `faces(tmesh)`, when the validation removed or
  /// triangulated none (see `input`)
  std::vector<std::size_t> face_of_triangle;
  std::size_t source_face = 0; ///< the source cap's face id in `face_of_triangle`
  std::size_t target_face = 0; ///< the target cap's face id
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_SOLID_SWEEP_REPORT_H
