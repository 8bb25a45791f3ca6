// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_LOOP_DISCRETIZATION_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_LOOP_DISCRETIZATION_H

#include <CGAL/license/Sweep_mesher_3.h>

// Discretization of the curves that bound the linking faces: how many intervals each logical
// side gets for an element size h (opposite sides alike, an even total on each cap), and where
// the nodes fall along a polyline, spaced by arc length.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3CapMeshing
/// A point of a polyline: `t` in [0, 1] along the segment from vertex `segment` to `segment + 1`.
/// Points of a triangulated surface's edges carry over to any piecewise-linear parameterization
/// of that surface by the same interpolation.
struct Polyline_position
{
  std::size_t segment = 0;
  double t = 0;
};

/// \ingroup PkgSweepMesher3CapMeshing
/// The arc length from the first vertex of `polyline` to each vertex.
/// \param polyline the polyline's vertices
inline std::vector<double> cumulative_arc_lengths(const std::vector<Eigen::Vector3d>& polyline)
{
  std::vector<double> length(polyline.size(), 0.);
  for(std::size_t i = 1; i < polyline.size(); ++i) length[i] = length[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  return length;
}

// The cumulative climb of a polyline along the unit vector `height` (the sum of the segments'
// |rise|): the measure of levels spaced by height (Linking_side::height_direction), used where
// cumulative_arc_lengths() is otherwise.
inline std::vector<double> cumulative_climb(const std::vector<Eigen::Vector3d>& polyline, const Eigen::Vector3d& height)
{
  std::vector<double> climb(polyline.size(), 0.);
  for(std::size_t i = 1; i < polyline.size(); ++i)
    climb[i] = climb[i - 1] + std::abs((polyline[i] - polyline[i - 1]).dot(height));
  return climb;
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The position at arc-length fraction `fraction` (in [0, 1]) of a polyline whose cumulative
/// arc lengths are `length` (see `cumulative_arc_lengths()`).
/// \param length the cumulative arc lengths, at least two
/// \param fraction the fraction of the total length
inline Polyline_position position_at_arc_length_fraction(const std::vector<double>& length, double fraction)
{
  const double wanted = fraction * length.back();
  // The first segment whose end reaches `wanted` (the last one if none does).
  const std::size_t segment =
    std::size_t(std::lower_bound(length.begin() + 1, length.end() - 1, wanted) - (length.begin() + 1));
  const double piece = length[segment + 1] - length[segment];
  Polyline_position p;
  p.segment = segment;
  p.t = piece > 0 ? std::min(1., std::max(0., (wanted - length[segment]) / piece)) : 0.;
  return p;
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The arc length from the first vertex to `position` of a polyline whose cumulative arc lengths
/// are `length` (the inverse of `position_at_arc_length_fraction()`, times the total length).
/// \param length the cumulative arc lengths
/// \param position a position on the polyline
inline double arc_length_at(const std::vector<double>& length, const Polyline_position& position)
{
  return (1 - position.t) * length[position.segment] + position.t * length[position.segment + 1];
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The `intervals + 1` positions that split the open polyline `polyline` into `intervals` pieces
/// of equal arc length; the first and last are its end vertices exactly.
///
/// \param polyline the polyline's vertices, at least two, not all equal
/// \param intervals the number of pieces, at least one
/// \throws Sweep_error with `TOO_FEW_BOUNDARY_NODES` for fewer than two vertices or no interval,
/// `DEGENERATE_LOOPS_3` for a polyline of zero length.
///
/// \sa `split_polyline_by_element_size()`, `point_on_polyline()`
inline std::vector<Polyline_position>
split_polyline_by_arc_length(const std::vector<Eigen::Vector3d>& polyline, std::size_t intervals)
{
  if(polyline.size() < 2 || intervals < 1)
    throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES,
                      "a curve to discretize needs at least two vertices and one interval");
  const std::vector<double> length = cumulative_arc_lengths(polyline);
  if(!(length.back() > 0))
    throw Sweep_error(Error_code::DEGENERATE_LOOPS_3, "a curve to discretize has zero length");

  std::vector<Polyline_position> nodes;
  nodes.reserve(intervals + 1);
  for(std::size_t k = 0; k <= intervals; ++k)
    nodes.push_back(position_at_arc_length_fraction(length, double(k) / double(intervals)));
  nodes.front() = Polyline_position{0, 0.};
  nodes.back() = Polyline_position{polyline.size() - 2, 1.};
  return nodes;
}

/// \ingroup PkgSweepMesher3CapMeshing
/// Samples of the number of elements of size `size` along a polyline, the integral of
/// ds / size(s) from its first vertex: (position, count) pairs in order, each segment sampled
/// finely enough (pieces of at most a quarter of the local size, at most 64 per segment) for a
/// graded size to be followed inside a long segment.
/// \tparam SizeField a callable `double(const Eigen::Vector3d&)` returning a positive size
///
/// \sa `element_count_along()`
template <class SizeField>
std::vector<std::pair<Polyline_position, double>>
element_count_samples(const std::vector<Eigen::Vector3d>& polyline, const SizeField& size)
{
  std::vector<std::pair<Polyline_position, double>> samples(1, {Polyline_position{0, 0.}, 0.});
  double count = 0;
  for(std::size_t i = 0; i + 1 < polyline.size(); ++i)
  {
    const double length = (polyline[i + 1] - polyline[i]).norm();
    const double h = (std::min)(size(polyline[i]), size(polyline[i + 1]));
    const std::size_t pieces = (std::min)(std::size_t(64), std::max<std::size_t>(1, std::size_t(std::ceil(4 * length / h))));
    for(std::size_t k = 1; k <= pieces; ++k)
    {
      const double t0 = double(k - 1) / double(pieces), t1 = double(k) / double(pieces);
      const Eigen::Vector3d middle = polyline[i] + 0.5 * (t0 + t1) * (polyline[i + 1] - polyline[i]);
      count += (t1 - t0) * length / size(middle); // midpoint rule on the piece
      samples.push_back({Polyline_position{i, t1}, count});
    }
  }
  return samples;
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The number of elements of size `size` that fit along `polyline`, not rounded: the integral
/// of ds / size(s) (see `element_count_samples()`).
template <class SizeField>
double element_count_along(const std::vector<Eigen::Vector3d>& polyline, const SizeField& size)
{
  return element_count_samples(polyline, size).back().second;
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The `intervals + 1` positions that split the open polyline `polyline` into `intervals` pieces
/// holding equal numbers of elements of size `size`: where the size is small the nodes are
/// close. With a constant size this is `split_polyline_by_arc_length()`. The first and last
/// positions are the end vertices exactly.
/// \tparam SizeField a callable `double(const Eigen::Vector3d&)` returning a positive size
/// \throws Sweep_error as `split_polyline_by_arc_length()` does.
///
/// \sa `split_polyline_by_arc_length()`, `element_count_samples()`
template <class SizeField>
std::vector<Polyline_position> split_polyline_by_element_size(const std::vector<Eigen::Vector3d>& polyline,
                                                              std::size_t intervals, const SizeField& size)
{
  std::vector<Polyline_position> nodes = split_polyline_by_arc_length(polyline, intervals); // checks the input
  const std::vector<std::pair<Polyline_position, double>> samples = element_count_samples(polyline, size);
  const double total = samples.back().second;
  if(!(total > 0) || !std::isfinite(total)) return nodes;
  std::size_t s = 0;
  for(std::size_t k = 1; k < intervals; ++k)
  {
    const double wanted = total * double(k) / double(intervals);
    while(s + 2 < samples.size() && samples[s + 1].second < wanted) ++s;
    const auto& a = samples[s];
    const auto& b = samples[s + 1];
    const double w = b.second > a.second ? std::min(1., std::max(0., (wanted - a.second) / (b.second - a.second))) : 0.;
    // a and b are on the same segment unless a ends the previous one (t = 1 there).
    const double t_start = a.first.segment == b.first.segment ? a.first.t : 0.;
    nodes[k] = Polyline_position{b.first.segment, t_start + w * (b.first.t - t_start)};
  }
  return nodes;
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The point of `polyline` at `position`.
inline Eigen::Vector3d point_on_polyline(const std::vector<Eigen::Vector3d>& polyline, const Polyline_position& position)
{
  return (1 - position.t) * polyline[position.segment] + position.t * polyline[position.segment + 1];
}

/// \ingroup PkgSweepMesher3CapMeshing
/// Interval counts for curves of the given lengths and element size `h`: each count is the
/// nearest integer to length / h, at least 1. With `even_total`, when the sum is odd, the one
/// count whose change by one (up or down, never below 1) moves its element size least away
/// from `h` is changed, so that an all-quadrilateral cap mesh exists.
///
/// \param lengths the length of each curve (for a linking face, the longer of its source and
///        target sides, which receive the same count)
/// \param h the target element size, positive
/// \param even_total whether the sum of the counts must be even
/// \throws Sweep_error with `TOO_FEW_BOUNDARY_NODES` for a non-positive or non-finite `h`.
///
/// \sa `even_interval_counts()`
inline std::vector<std::size_t> interval_counts(const std::vector<double>& lengths, double h, bool even_total)
{
  if(!(h > 0) || !std::isfinite(h))
  {
    std::ostringstream msg;
    msg << "the element size must be positive and finite, not " << h;
    throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, msg.str());
  }
  std::vector<std::size_t> counts;
  std::size_t total = 0;
  for(double length : lengths)
  {
    counts.push_back(std::max<std::size_t>(1, std::size_t(std::llround(length / h))));
    total += counts.back();
  }
  if(!even_total || total % 2 == 0 || counts.empty()) return counts;

  // Relative deviation of the element size from h after changing count i by `change`.
  const auto deviation = [&](std::size_t i, int change) {
    return std::abs(lengths[i] / double(long(counts[i]) + change) - h) / h;
  };
  std::size_t best = 0;
  int best_change = 1;
  double best_deviation = deviation(0, 1);
  for(std::size_t i = 0; i < counts.size(); ++i)
    for(int change : {1, -1})
    {
      if(change < 0 && counts[i] == 1) continue;
      const double d = deviation(i, change);
      if(d < best_deviation) { best = i; best_change = change; best_deviation = d; }
    }
  counts[best] = std::size_t(long(counts[best]) + best_change);
  return counts;
}

/// \ingroup PkgSweepMesher3CapMeshing
/// Interval counts that are each even: the even number (at least 2) nearest to length / h.
/// Even sides between the corners of a cap let its quadrilateral mesher keep every corner as a
/// coarse node with every coarse edge spanning two fine edges; an odd side forces a coarse edge
/// of one or three fine edges next to a corner and a parity path across the cap.
/// \param lengths the length of each curve
/// \param h the target element size, positive
/// \throws Sweep_error with `TOO_FEW_BOUNDARY_NODES` for a non-positive or non-finite `h`.
///
/// \sa `interval_counts()`
inline std::vector<std::size_t> even_interval_counts(const std::vector<double>& lengths, double h)
{
  std::vector<std::size_t> counts = interval_counts(lengths, h, false); // checks h
  for(std::size_t i = 0; i < counts.size(); ++i)
    counts[i] = 2 * std::max<std::size_t>(1, std::size_t(std::llround(lengths[i] / (2 * h))));
  return counts;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_LOOP_DISCRETIZATION_H
