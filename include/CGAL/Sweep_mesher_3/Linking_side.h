// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_LINKING_SIDE_H
#define CGAL_SWEEP_MESHER_3_LINKING_SIDE_H

#include <CGAL/license/Sweep_mesher_3.h>

// A linking side as `Sweep_mesher_3::add_linking_band()` takes it: its surface and the nodes of
// its four logical sides in the surface's parameters.

#include <array>
#include <optional>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Main
/// How the nodes of the inner levels of a linking side are placed along their level.
enum class Level_spacing
{
  /// where transfinite interpolation puts them in the parameter space (exact for analytic sides
  /// whose parameterization is uniform along the levels)
  TRANSFINITE,
  /// then moved along the columns and along the levels so that their arc-length fractions blend
  /// those of the four sides: with a parameterization that distorts lengths (a harmonic map of
  /// a bent or obliquely cut band), levels stay where the sides put them instead of wandering
  ARC_LENGTH,
  /// `ARC_LENGTH` for a band that closes on itself (its right edge is its left edge, a cut made
  /// only to parameterize it): the cut is not a curve of the solid, so each inner level also
  /// turns round the band to start where the straight segment from the first source node to
  /// the first target node crosses it
  ARC_LENGTH_CLOSED_BAND
};

/// \ingroup PkgSweepMesher3Main
/// A mappable linking side: its surface and the nodes of its four logical sides in the
/// surface's parameter space.
///
/// `bottom` runs along the source cap and `top` along the target cap, in the same direction;
/// `left` and `right` run from the source (level 0) to the target (level m). Corners are
/// shared: `bottom.front() == left.front()`, `bottom.back() == right.front()`,
/// `top.front() == left.back()`, `top.back() == right.back()`.
/// Opposite sides must have as many nodes; `Sweep_mesher_3::mesh()` checks it and the corners.
///
/// \tparam ParametricSurface a model of `ParametricSurface_3`
///
/// \sa `Sweep_mesher_3::add_linking_band()`, `make_periodic_band_sides()`
template <class ParametricSurface>
struct Linking_side
{
  typedef typename ParametricSurface::Point_2 Point_2; ///< a parameter of the surface

  ParametricSurface surface;                     ///< the side's surface
  std::vector<Point_2> bottom;                   ///< the nodes along the source cap
  std::vector<Point_2> right;                    ///< the right linking edge, source to target
  std::vector<Point_2> top;                      ///< the nodes along the target cap
  std::vector<Point_2> left;                     ///< the left linking edge, source to target
  Level_spacing level_spacing = Level_spacing::TRANSFINITE; ///< how the inner levels are placed
  /// with `ARC_LENGTH` or `ARC_LENGTH_CLOSED_BAND`: when set, the nodes along each column are
  /// spaced by their height along this direction instead of their arc length (caps on parallel
  /// planes: a column that rounds a fillet at a cap then keeps its levels as high as its
  /// neighbours' instead of crowding them into the fillet)
  std::optional<std::array<double, 3>> height_direction;
  /// when not empty, the side's nodes as a neighbour in an assembly made them, level-major
  /// (`bottom.size()` per level, `left.size()` levels): the grid keeps them exactly instead of
  /// interpolating its own, and the optimization does not move them
  std::vector<typename ParametricSurface::Point_3> fixed_points;
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_LINKING_SIDE_H
