// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_POINT_IN_DOMAIN_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_POINT_IN_DOMAIN_H

// How the stages ask a `ParametricSurface_3` for a point that may be outside its domain: a
// surface on a bounded domain says so with `point_if_in_domain()` (an empty optional outside);
// any other surface is defined everywhere.

#include <optional>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

template <class Surface, class = void>
struct Has_bounded_domain : std::false_type {};

template <class Surface>
struct Has_bounded_domain<Surface, std::void_t<decltype(std::declval<const Surface&>().point_if_in_domain(
                                      std::declval<const typename Surface::Point_2&>()))>> : std::true_type {};

template <class Surface>
std::optional<typename Surface::Point_3> point_if_in_domain(const Surface& surface, const typename Surface::Point_2& uv)
{
  if constexpr(Has_bounded_domain<Surface>::value) return surface.point_if_in_domain(uv);
  else return surface.point(uv);
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_POINT_IN_DOMAIN_H
