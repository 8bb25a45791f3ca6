// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_BAND_CORRESPONDENCE_H
#define CGAL_SWEEP_MESHER_3_BAND_CORRESPONDENCE_H

#include <CGAL/license/Sweep_mesher_3.h>

// How the nodes of an annular linking band are paired across it (named parameter
// `band_correspondence`, `Solid_sweep_report::band_correspondence`).

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Main
/// How `CGAL::make_sweep_mesh_3()` pairs the source and target nodes of an annular linking
/// band (a side face that goes all round a cap loop: a tube's wall, a loft's side). The pairing
/// decides where each column of hexahedra starts and ends, so how far the band's columns lean.
enum class Band_correspondence
{
  /// the shift of the target nodes round their loop whose cap parameters fit an affine map of
  /// the source's best (the misfit of eq.\ (9)): right for affine families (an ellipse turning
  /// along a loft), where eq.\ (27) is then exact
  AFFINE_CAPS,
  /// the shift that brings each target node closest in space to its source node: right for
  /// sections whose shape changes without an affine relation (the lobes of a star loft moving
  /// round it), where the affine fit can lean the columns by tens of degrees
  CLOSEST_IN_SPACE,
  /// `AFFINE_CAPS`, and when its layers (before the hexahedral mesh optimization) have an
  /// inverted hexahedron or a minimum scaled Jacobian below 0.5 and the two pairings differ, the
  /// solid is swept again with `CLOSEST_IN_SPACE` and the better optimized mesh is kept (fewer
  /// inverted hexahedra, then the higher minimum)
  BETTER_OF_BOTH
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_BAND_CORRESPONDENCE_H
