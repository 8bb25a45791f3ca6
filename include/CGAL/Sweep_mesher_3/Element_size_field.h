// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_ELEMENT_SIZE_FIELD_H
#define CGAL_SWEEP_MESHER_3_ELEMENT_SIZE_FIELD_H

#include <CGAL/license/Sweep_mesher_3.h>

// The wanted element size at a point of space: a uniform size, refined around given points with
// a bounded growth rate, so that the size varies smoothly (it is Lipschitz with constant equal
// to the grading).

#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3CapMeshing
/// A wanted element size at a point (the `--size-at x,y,z,h` option of `sweep_mesh`).
template <class Point_3>
struct Local_element_size
{
  Point_3 point; ///< where the size is wanted
  double size;   ///< the element size there, positive
};

/// \ingroup PkgSweepMesher3CapMeshing
/// The element size `h(x) = min(H, min_i(h_i + g |x - p_i|))` for a uniform size `H`, local
/// sizes `h_i` at points `p_i` and a grading `g`: around each point the size grows linearly
/// with the distance, by `g` per unit length (0.25 by default: a neighbouring element is at
/// most about 25 % larger), until it reaches `H`.
/// \tparam Point_3 a point type with `x()`, `y()`, `z()` convertible by `CGAL::to_double()`
template <class Point_3>
class Element_size_field_3
{
public:
  /// \param uniform_size `H`, positive and finite
  /// \param local_sizes the points and their sizes, each positive and finite
  /// \param grading `g`, positive and finite
  /// \throws Sweep_error with `TOO_FEW_BOUNDARY_NODES` for a size or grading that is not positive
  explicit Element_size_field_3(double uniform_size, std::vector<Local_element_size<Point_3>> local_sizes = {},
                                double grading = 0.25)
    : uniform_(uniform_size), local_(std::move(local_sizes)), grading_(grading)
  {
    const auto check = [](double value, const char* what) {
      if(value > 0 && std::isfinite(value)) return;
      std::ostringstream msg;
      msg << "the " << what << " must be positive and finite, not " << value;
      throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, msg.str());
    };
    check(uniform_, "element size");
    check(grading_, "size grading");
    for(const auto& l : local_) check(l.size, "local element size");
  }

  /// The size at `p`.
  double operator()(const Point_3& p) const
  {
    double h = uniform_;
    for(const auto& l : local_)
    {
      const double dx = CGAL::to_double(p.x()) - CGAL::to_double(l.point.x());
      const double dy = CGAL::to_double(p.y()) - CGAL::to_double(l.point.y());
      const double dz = CGAL::to_double(p.z()) - CGAL::to_double(l.point.z());
      h = (std::min)(h, l.size + grading_ * std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    return h;
  }

  /// `H`
  double uniform_size() const { return uniform_; }
  /// the smallest size anywhere
  double smallest_size() const
  {
    double h = uniform_;
    for(const auto& l : local_) h = (std::min)(h, l.size);
    return h;
  }
  /// whether the field is the uniform size everywhere
  bool is_uniform() const { return smallest_size() >= uniform_; }

private:
  double uniform_;
  std::vector<Local_element_size<Point_3>> local_;
  double grading_;
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_ELEMENT_SIZE_FIELD_H
