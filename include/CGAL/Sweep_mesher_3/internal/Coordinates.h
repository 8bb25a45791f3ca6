// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_COORDINATES_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_COORDINATES_H

// The algorithm computes in double precision whatever the kernel: the least-squares fits are
// numerical by nature. These helpers are the only place where kernel objects and doubles meet.

#include <CGAL/number_utils.h>
#include <Eigen/Core>
#include <cmath>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

template <class Traits>
Eigen::Vector2d to_eigen(const typename Traits::Point_2& p, const Traits& traits)
{
  return Eigen::Vector2d(CGAL::to_double(traits.compute_x_2_object()(p)),
                         CGAL::to_double(traits.compute_y_2_object()(p)));
}

template <class Traits>
Eigen::Vector3d to_eigen(const typename Traits::Point_3& p, const Traits& traits)
{
  return Eigen::Vector3d(CGAL::to_double(traits.compute_x_3_object()(p)),
                         CGAL::to_double(traits.compute_y_3_object()(p)),
                         CGAL::to_double(traits.compute_z_3_object()(p)));
}

template <class Traits>
typename Traits::Point_2 to_point_2(const Eigen::Vector2d& v, const Traits& traits)
{
  typedef typename Traits::FT FT;
  return traits.construct_point_2_object()(FT(v[0]), FT(v[1]));
}

template <class Traits>
typename Traits::Point_3 to_point_3(const Eigen::Vector3d& v, const Traits& traits)
{
  typedef typename Traits::FT FT;
  return traits.construct_point_3_object()(FT(v[0]), FT(v[1]), FT(v[2]));
}

inline bool is_finite(const Eigen::Vector3d& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_COORDINATES_H
