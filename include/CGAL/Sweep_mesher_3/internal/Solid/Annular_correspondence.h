// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_ANNULAR_CORRESPONDENCE_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_ANNULAR_CORRESPONDENCE_H

// Where the target nodes of an annular linking band start: the shift along the target loop
// that pairs them with the source nodes.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// The shift (in arc-length fraction along the closed target loop) that makes corresponding
// source and target nodes closest in the least-squares sense. For a tube, straight, tilted or
// bent, that is the correspondence along the tube; a band's seam, a path of mesh edges that may
// lean by many edges, does not give it.
inline double closest_correspondence_shift(const std::vector<Eigen::Vector3d>& bottom_nodes,
                                           const std::vector<Eigen::Vector3d>& top_loop)
{
  const std::vector<double> length = cumulative_arc_lengths(top_loop);
  const std::size_t n = bottom_nodes.size(), samples = 8 * n;
  const auto cost = [&](double shift) {
    double sum = 0;
    for(std::size_t k = 0; k < n; ++k)
    {
      double f = double(k) / double(n) + shift;
      f -= std::floor(f);
      sum += (point_on_polyline(top_loop, position_at_arc_length_fraction(length, f)) - bottom_nodes[k]).squaredNorm();
    }
    return sum;
  };
  double best_shift = 0, best_cost = cost(0.);
  for(std::size_t i = 1; i < samples; ++i)
  {
    const double shift = double(i) / double(samples), c = cost(shift);
    if(c < best_cost) { best_cost = c; best_shift = shift; }
  }
  const double coarse = best_shift;
  for(int i = -20; i <= 20; ++i)
  {
    const double shift = coarse + i / (20. * double(samples)), c = cost(shift);
    if(c < best_cost) { best_cost = c; best_shift = shift; }
  }
  return best_shift - std::round(best_shift);
}

// Where the target nodes of an annular band start, as a shift of arc-length fraction along the
// target loop. For loops that are not circles (a twisted loft) the shift is the one whose cap
// parameters fit an affine map best (the misfit of eq. 9), searched round the whole loop. When
// no shift stands out, circular loops for which every rotation is affine, `closest_shift` (the
// closest correspondence in space) is kept.
template <class TargetUvAt>
double annular_correspondence_shift(const std::vector<Eigen::Vector2d>& source_uv, TargetUvAt target_uv_at,
                                    double closest_shift)
{
  const std::size_t n = source_uv.size(), samples = 4 * n;
  const auto misfit = [&](double shift) {
    std::vector<Eigen::Vector2d> target_uv;
    for(std::size_t k = 0; k < n; ++k) target_uv.push_back(target_uv_at(double(k) / double(n) + shift));
    try { return fit_parametric_affine_map(source_uv, target_uv).rms_residual; }
    catch(const Sweep_error&) { return HUGE_VAL; }
  };
  std::vector<double> values(samples);
  for(std::size_t i = 0; i < samples; ++i) values[i] = misfit(double(i) / double(samples));
  const std::size_t best = std::size_t(std::min_element(values.begin(), values.end()) - values.begin());
  std::vector<double> sorted(values);
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[samples / 2];
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for(const auto& p : source_uv) centroid += p;
  centroid /= double(n);
  double spread = 0;
  for(const auto& p : source_uv) spread += (p - centroid).squaredNorm();
  spread = std::sqrt(spread / double(n));
  if(!(median - values[best] > 0.02 * spread)) return closest_shift;
  // A loop with a symmetry (a rounded rectangle turned by half a turn is the same loop) has
  // several shifts that fit equally well, and rounding noise alone would choose among them: the
  // same slab, its vertices rounded to floats, was swept half a turn twisted (54 inverted
  // hexahedra). Of the local minima within 5 % of the contrast of the best, the one nearest
  // the closest correspondence in space is taken.
  const auto cyclic_distance = [](double a, double b) { return std::abs(a - b - std::round(a - b)); };
  const double equally_good = values[best] + 0.05 * (median - values[best]);
  std::size_t chosen = best;
  for(std::size_t i = 0; i < samples; ++i)
  {
    const double before = values[(i + samples - 1) % samples], after = values[(i + 1) % samples];
    if(values[i] > equally_good || values[i] > before || values[i] > after) continue;
    if(cyclic_distance(double(i) / double(samples), closest_shift) <
       cyclic_distance(double(chosen) / double(samples), closest_shift))
      chosen = i;
  }
  // Refine around the chosen sample.
  double best_shift = double(chosen) / double(samples), best_value = values[chosen];
  for(int i = -20; i <= 20; ++i)
  {
    const double shift = (double(chosen) + i / 20.) / double(samples);
    const double value = misfit(shift);
    if(value < best_value) { best_value = value; best_shift = shift; }
  }
  // The equivalent shift nearest the closest correspondence's, so that the sides stay short.
  return best_shift - std::round(best_shift - closest_shift);
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_ANNULAR_CORRESPONDENCE_H
