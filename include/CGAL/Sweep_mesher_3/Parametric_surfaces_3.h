// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_PARAMETRIC_SURFACES_3_H
#define CGAL_SWEEP_MESHER_3_PARAMETRIC_SURFACES_3_H

#include <CGAL/license/Sweep_mesher_3.h>

// Models of the ParametricSurface_3 concept: the map phi from a parameter space to R^3 that
// the projection of section 2.2 and the linking-side meshing of section 2.3 query.

#include <CGAL/Kernel_traits.h>

#include <utility>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// A surface given by any callable `uv -> Point_3`.
///
/// \cgalModels `ParametricSurface_3`
///
/// \sa `make_function_surface()`
template <class Traits_, class Function>
class Function_surface_3
{
public:
  typedef Traits_ Traits;
  typedef typename Traits::Point_2 Point_2;
  typedef typename Traits::Point_3 Point_3;

  explicit Function_surface_3(Function phi) : phi_(std::move(phi)) {}

  /// \f$ \phi(uv) \f$
  Point_3 point(const Point_2& uv) const { return phi_(uv); }

private:
  Function phi_;
};

/// \ingroup PkgSweepMesher3Surfaces
/// Wraps a callable `Point_2 -> Point_3` as a `Function_surface_3`.
/// \sa `Function_surface_3`
template <class Traits, class Function>
Function_surface_3<Traits, Function> make_function_surface(Function phi)
{
  return Function_surface_3<Traits, Function>(std::move(phi));
}

/// \ingroup PkgSweepMesher3Surfaces
/// The plane \f$ \phi(u,v) = o + u\,e_u + v\,e_v \f$.
/// The axes need be neither unit nor orthogonal, only independent.
///
/// \cgalModels `ParametricSurface_3`
template <class Traits_>
class Plane_surface_3
{
public:
  typedef Traits_ Traits;
  typedef typename Traits::FT FT;
  typedef typename Traits::Point_2 Point_2;
  typedef typename Traits::Point_3 Point_3;
  typedef typename Traits::Vector_3 Vector_3;

  Plane_surface_3(const Point_3& origin, const Vector_3& u_axis, const Vector_3& v_axis,
                  const Traits& traits = Traits())
    : origin_(origin), u_axis_(u_axis), v_axis_(v_axis), traits_(traits)
  {}

  Point_3 point(const Point_2& uv) const
  {
    const FT u = traits_.compute_x_2_object()(uv);
    const FT v = traits_.compute_y_2_object()(uv);
    typename Traits::Construct_scaled_vector_3 scale = traits_.construct_scaled_vector_3_object();
    typename Traits::Construct_sum_of_vectors_3 sum = traits_.construct_sum_of_vectors_3_object();
    return traits_.construct_translated_point_3_object()(
      origin_, sum(scale(u_axis_, u), scale(v_axis_, v)));
  }

  const Point_3& origin() const { return origin_; }
  const Vector_3& u_axis() const { return u_axis_; }
  const Vector_3& v_axis() const { return v_axis_; }

private:
  Point_3 origin_;
  Vector_3 u_axis_, v_axis_;
  Traits traits_;
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_PARAMETRIC_SURFACES_3_H
