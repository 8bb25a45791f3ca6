// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_CURVATURE_ELEMENT_SIZES_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_CURVATURE_ELEMENT_SIZES_H

#include <CGAL/license/Sweep_mesher_3.h>

// A default element size that resolves the part: where the caps' boundary curves bend, a chord of
// length h cuts off about h^2 kappa / 12 of area per unit length of curve (a circular segment of
// sagitta h^2 kappa / 8), and the swept mesh loses that much volume per unit of area. This stage
// predicts that loss and lowers the size until it fits a budget: a thin tube gets elements that
// follow its curvature, a large part with small fillets keeps its size.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3CapMeshing
/// The volume the default element size may lose to the chords of curved cap boundaries, as a
/// fraction (predicted, `curvature_element_size()`): 0.4 %, so that the mesh's volume is within
/// 1 % of the solid's with room for the other approximations (curved caps, bent sweeps).
constexpr double default_volume_budget = 0.004;

/// \ingroup PkgSweepMesher3CapMeshing
/// The volume the default layers may lose to the chords of a bent sweep (`layers_for_bend()`):
/// 0.2 %, so that with the caps' 0.4 % and an input triangulation's own few tenths the mesh stays
/// within 1 % of the solid (tori cut into sectors at twice this came to 0.99 % short of the CAD
/// volume).
constexpr double default_bend_volume_budget = 0.002;

/// \ingroup PkgSweepMesher3CapMeshing
/// A boundary curve of a cap, as a polyline of the solid's vertices, and whether it is closed
/// (its last vertex then repeats the first).
struct Cap_curve
{
  std::vector<Eigen::Vector3d> points; ///< the vertices along the curve
  bool closed = false;                 ///< whether the curve is a whole loop
};

namespace internal {

// The curves are resampled at this fraction of the size before their turns are summed.
constexpr double turn_sampling = 0.125;

// The curve resampled at equal arc-length steps of about `step`: the triangulation's zigzags
// finer than that (a spline edge's facets, rounding) would otherwise add turns of their own.
inline Cap_curve resampled(const Cap_curve& curve, double step)
{
  Cap_curve out;
  out.closed = curve.closed;
  if(curve.points.size() < 2) return curve;
  const std::vector<double> s = cumulative_arc_lengths(curve.points);
  if(!(s.back() > 0) || !(step > 0)) return curve;
  const std::size_t n = (std::max)(std::size_t(2), std::size_t(std::ceil(s.back() / step)));
  for(std::size_t i = 0; i <= n; ++i)
    out.points.push_back(point_on_polyline(curve.points, position_at_arc_length_fraction(s, double(i) / double(n))));
  return out;
}

// The sum of a polyline's exterior angles (the integral of kappa ds), its ends excluded unless it
// is closed (they are the corners of the face, not bends).
inline double total_turn(const Cap_curve& curve)
{
  const std::vector<Eigen::Vector3d>& p = curve.points;
  const std::size_t n = p.size();
  double sum = 0;
  for(std::size_t i = 0; i + 1 < n; ++i)
  {
    if(i == 0 && !curve.closed) continue;
    const Eigen::Vector3d before = p[i] - p[i == 0 ? n - 2 : i - 1], after = p[i + 1] - p[i];
    if(before.norm() > 0 && after.norm() > 0) sum += std::atan2(before.cross(after).norm(), before.dot(after));
  }
  return sum;
}

} // namespace internal

/// \ingroup PkgSweepMesher3CapMeshing
/// The factor by which the default size may always be lowered (64 times the hexahedra).
constexpr double max_default_refinement = 4.;
/// \ingroup PkgSweepMesher3CapMeshing
/// Beyond `max_default_refinement`, the default size is lowered only while the solid's volume
/// over h^3 (about its number of hexahedra) stays within this: a thin tube (a helical pipe whose
/// diameter is 1/14 of its box diagonal needs a size 6 times finer than the diagonal / 30) gets
/// the size its curvature needs, while a massive part whose caps turn a lot (many holes, fine
/// teeth) would need sizes of its own, `--size` or `--size-at`.
constexpr double max_default_hexahedra = 2e5;

/// \ingroup PkgSweepMesher3CapMeshing
/// The smallest size the default may fall to, for the uniform size H and the solid's volume V:
/// min(H / `max_default_refinement`, (V / `max_default_hexahedra`)^(1/3)).
inline double smallest_default_size(double uniform_size, double solid_volume)
{
  return (std::min)(uniform_size / max_default_refinement, std::cbrt((std::max)(solid_volume, 0.) / max_default_hexahedra));
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The largest uniform element size at most `uniform_size` whose chords along the caps'
/// boundary curves cut off at most `volume_budget` (a fraction) of each cap's area, predicted as
/// h^2 / 12 times the curves' total turn (the integral of kappa ds) over the cap's area. One size
/// for the whole mesh, not local sizes along the curves: refining the caps alone would leave the
/// layers coarse, and a twisting section then shears the small elements at the wall (measured on
/// the non-affine family: graded caps lowered the minimum scaled Jacobian, 0.45 to 0.19 on a
/// moving hole).
///
/// \param caps for each cap, its boundary curves and its area
/// \param uniform_size the size wanted otherwise, H
/// \param volume_budget the largest predicted relative loss, e.g. 0.004
/// \param smallest_size the size is never lowered below this (`smallest_default_size()`)
inline double curvature_element_size(const std::vector<std::pair<std::vector<Cap_curve>, double>>& caps,
                                     double uniform_size, double volume_budget, double smallest_size)
{
  double size = uniform_size;
  for(const auto& cap : caps)
  {
    double total_turn = 0;
    for(const Cap_curve& curve : cap.first)
      total_turn += internal::total_turn(internal::resampled(curve, internal::turn_sampling * uniform_size));
    if(cap.second > 0 && total_turn > 0) size = (std::min)(size, std::sqrt(12 * volume_budget * cap.second / total_turn));
  }
  return (std::max)(size, (std::min)(smallest_size, uniform_size));
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The fewest layers, at least `layers` and at most `max_default_refinement` times it, whose
/// chords along a sweep that bends by `bend` radians lose at most `volume_budget` of the volume.
/// A layer that turns by alpha replaces an arc by its chord: a swept section at distance r from
/// the axis of the bend keeps r sin(alpha) of r alpha, a loss of about alpha^2 / 6 (a torus cut
/// into sectors at the default size lost 0.5 to 0.8 % this way, measured on make_assemblies.py's
/// tori), so alpha stays within sqrt(6 budget).
inline std::size_t layers_for_bend(double bend, std::size_t layers, double volume_budget)
{
  const double largest_turn_per_layer = std::sqrt(6 * volume_budget);
  const double wanted = std::ceil((std::max)(bend, 0.) / largest_turn_per_layer);
  const double most = max_default_refinement * double(layers);
  return (std::max)(layers, std::size_t((std::min)(wanted, most)));
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_CURVATURE_ELEMENT_SIZES_H
