// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_PERIODIC_BAND_SIDES_H
#define CGAL_SWEEP_MESHER_3_PERIODIC_BAND_SIDES_H

#include <CGAL/license/Sweep_mesher_3.h>

// Analytic linking bands: a surface phi(s, t), periodic in s with period 1 (s runs along the cap
// loop, t from 0 on the source cap to 1 on the target cap), cut into mappable linking sides.

#include <CGAL/Sweep_mesher_3/Linking_side.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

namespace internal {

// Adds whole periods so that consecutive values advance in one direction by less than a period.
inline std::vector<double> unwrap_periodic_parameters(const std::vector<double>& s)
{
  std::vector<double> u(s);
  if(u.size() < 2) return u;
  const auto wrapped_step = [](double d) { return d - std::round(d); };
  const double direction = wrapped_step(s[1] - s[0]) >= 0 ? 1. : -1.;
  for(std::size_t i = 1; i < u.size(); ++i)
  {
    double step = wrapped_step(s[i] - s[i - 1]);
    if(step * direction < 0) step += direction; // a step against the direction goes round instead
    u[i] = u[i - 1] + step;
  }
  return u;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Cuts a periodic band into `number_of_sides` linking sides with corners at loop nodes
/// `q * n / number_of_sides`. Node `i` of the cap loop has band parameter `(bottom_s[i], 0)` on
/// the source cap and `(top_s[i], 1)` on the target cap; level `k` of the linking edges lies at
/// `t = level_t[k]` on the straight parameter line between the two.
///
/// \pre `level_t` increases from 0 to 1; `bottom_s` runs once around the loop.
template <class BandSurface, class Traits>
std::vector<Linking_side<BandSurface>>
make_periodic_band_sides(const BandSurface& band, const std::vector<double>& bottom_s,
                         const std::vector<double>& top_s, const std::vector<double>& level_t,
                         std::size_t number_of_sides, const Traits& traits)
{
  typedef typename Traits::FT FT;
  const std::size_t n = bottom_s.size();
  if(top_s.size() != n)
  {
    std::ostringstream msg;
    msg << "a periodic band has " << n << " source nodes but " << top_s.size() << " target nodes";
    throw Sweep_error(Error_code::LOOP_SIZE_MISMATCH, msg.str());
  }
  if(number_of_sides < 1 || n < number_of_sides || n < 3)
    throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, "a periodic band needs at least 3 loop nodes and one per side");

  std::vector<double> bottom = internal::unwrap_periodic_parameters(bottom_s);
  const double direction = bottom.back() >= bottom.front() ? 1. : -1.;
  bottom.push_back(bottom.front() + direction); // closing node, one period on
  std::vector<double> top(n + 1);
  for(std::size_t i = 0; i <= n; ++i) // the top node nearest its bottom node, period-wise
  {
    const double s = top_s[i % n];
    top[i] = s + std::round(bottom[i] - s);
  }

  const auto uv = [&](double s, double t) { return traits.construct_point_2_object()(FT(s), FT(t)); };
  std::vector<Linking_side<BandSurface>> sides;
  for(std::size_t q = 0; q < number_of_sides; ++q)
  {
    const std::size_t first = q * n / number_of_sides, last = (q + 1) * n / number_of_sides;
    Linking_side<BandSurface> side{band, {}, {}, {}, {}};
    for(std::size_t i = first; i <= last; ++i)
    {
      side.bottom.push_back(uv(bottom[i], 0.));
      side.top.push_back(uv(top[i], 1.));
    }
    for(double t : level_t)
    {
      side.left.push_back(uv((1 - t) * bottom[first] + t * top[first], t));
      side.right.push_back(uv((1 - t) * bottom[last] + t * top[last], t));
    }
    sides.push_back(std::move(side));
  }
  return sides;
}

/// \ingroup PkgSweepMesher3Sweep
/// `m + 1` uniformly spaced levels `k / m`.
inline std::vector<double> uniform_levels(std::size_t m)
{
  std::vector<double> t(m + 1, 0.);
  if(m == 0) return t;
  for(std::size_t k = 0; k <= m; ++k) t[k] = double(k) / double(m);
  return t;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_PERIODIC_BAND_SIDES_H
