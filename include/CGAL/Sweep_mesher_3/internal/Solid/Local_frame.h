// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_LOCAL_FRAME_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_LOCAL_FRAME_H

// The frame a solid is meshed in: centred on its bounding box, with the box's largest side as
// the unit. The method is affine-invariant; its tolerances are numbers. Meshed in this frame,
// the same solid in millimetres or in kilometres, at the origin or 1e9 away, gives the same
// mesh: every tolerance is then relative to the part, and no coordinate carries the offset's
// digits (at 1e9 a double keeps only 1e-7 of the part's size).

#include <CGAL/Bbox_3.h>
#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// Local coordinates are rounded to multiples of 2^-32 of the unit (2.3e-10 of the part): the same
// solid given in another unit differs in the last bits (about 1e-16) of its local coordinates,
// and these bits break ties of the cap mesher one way or the other (a symmetric cap has many).
// Rounded, the local coordinates are the same bit for bit, unless one lies within 1e-16 of a
// rounding boundary: about one coordinate in 10^6 (at 2^-40, one in 4000: the bundled paper
// example 5, 17,000 coordinates, then got another cap mesh at 1e6 than at 1). The quantum stays
// far below the stages' tolerances (the planarity of a cap, 1e-5 of its size); 2^-28 with a
// planarity of 1e-9 made planar caps curved by the rounding alone.
constexpr double local_coordinate_quantum = 1. / 4294967296.; // 2^-32

class Local_frame
{
public:
  explicit Local_frame(const Bbox_3& box) : unit_(0)
  {
    for(int k = 0; k < 3; ++k)
    {
      corner_[k] = box.min(k);
      half_[k] = 0.5 * (box.max(k) - box.min(k));
      unit_ = (std::max)(unit_, box.max(k) - box.min(k));
    }
    if(!(unit_ > 0) || !std::isfinite(unit_)) unit_ = 1;
  }

  double unit() const { return unit_; }
  // A length's 32 leading bits: a size given in another unit then gives the same local size, and
  // the counts rounded from length / size (an exact 20 in one unit, 19.999... in another) too.
  double length_to_local(double length) const
  {
    if(!(quantum_ > 0)) return length / unit_;
    int exponent = 0;
    const double mantissa = std::frexp(length / unit_, &exponent);
    return std::ldexp(std::nearbyint(std::ldexp(mantissa, 32)), exponent - 32);
  }

  // The same frame without the rounding: for a part with features near the quantum.
  Local_frame unrounded() const
  {
    Local_frame f = *this;
    f.quantum_ = 0;
    return f;
  }
  double length_to_world(double length) const { return length * unit_; }

  template <class Point_3> Point_3 to_local(const Point_3& p) const
  {
    return Point_3(local(CGAL::to_double(p.x()), 0), local(CGAL::to_double(p.y()), 1), local(CGAL::to_double(p.z()), 2));
  }
  template <class Point_3> Point_3 to_world(const Point_3& p) const
  {
    return Point_3(world(CGAL::to_double(p.x()), 0), world(CGAL::to_double(p.y()), 1), world(CGAL::to_double(p.z()), 2));
  }

private:
  // x - corner - half, not x - (corner + half): the midpoint as one double may be rounded (at
  // 1e9 it is), while x - corner is exact where the coordinates share the corner's exponent.
  // The part moved away and back then has the same local coordinates, bit for bit.
  double local(double x, int k) const
  {
    const double local = ((x - corner_[k]) - half_[k]) / unit_;
    return quantum_ > 0 ? std::nearbyint(local / quantum_) * quantum_ : local;
  }
  double world(double x, int k) const { return (x * unit_ + half_[k]) + corner_[k]; }

  std::array<double, 3> corner_{{0., 0., 0.}}, half_{{0., 0., 0.}};
  double unit_ = 1;
  double quantum_ = local_coordinate_quantum;
};

// The local frame of solids (an assembly's, or one solid's), and their points moved into it:
// all in the frame of their common box, so that points two solids share stay equal. When the
// rounding would flatten a triangle (a feature near 1e-10 of the part), the points are moved
// unrounded.
template <class MeshIterator> Local_frame move_to_local_frame(MeshIterator first, MeshIterator beyond)
{
  Bbox_3 box;
  for(MeshIterator solid = first; solid != beyond; ++solid)
    for(auto v : solid->vertices()) box += solid->point(v).bbox();
  Local_frame frame(box);
  const auto flattens_a_triangle = [&] {
    for(MeshIterator solid = first; solid != beyond; ++solid)
      for(auto f : solid->faces())
      {
        const auto h = solid->halfedge(f);
        if(CGAL::collinear(frame.to_local(solid->point(solid->source(h))), frame.to_local(solid->point(solid->target(h))),
                           frame.to_local(solid->point(solid->target(solid->next(h))))))
          return true;
      }
    return false;
  };
  if(flattens_a_triangle()) frame = frame.unrounded();
  for(MeshIterator solid = first; solid != beyond; ++solid)
    for(auto v : solid->vertices()) solid->point(v) = frame.to_local(solid->point(v));
  return frame;
}

template <class Mesh> Local_frame move_to_local_frame(Mesh& solid)
{
  return move_to_local_frame(&solid, &solid + 1);
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_LOCAL_FRAME_H
