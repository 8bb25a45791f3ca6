// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_UV_TRIANGLE_GRID_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_UV_TRIANGLE_GRID_H

// Point location among the uv triangles of a parameterized patch with a uniform grid of buckets:
// each cell lists the triangles whose bounding box meets it, so a query tests the few triangles
// of one cell. Evaluating phi (eq. 15) is then a constant-time lookup plus a barycentric
// interpolation, which is what makes the paper's parametric projection cheap; an AABB tree
// closest-point search costs several times more per query (benchmark/Sweep_mesher_3/RESULTS.md).
// Queries outside every triangle return nothing: the caller's AABB tree handles them.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

class Uv_triangle_grid
{
public:
  struct Hit
  {
    std::size_t triangle;           // index in the order given to build()
    std::array<double, 3> weights;  // barycentric coordinates of the query
  };

  // `corners[3 t + c]` is corner c of triangle t, as (u, v).
  void build(const std::vector<std::array<double, 2>>& corners)
  {
    corners_ = corners;
    const std::size_t n = corners.size() / 3;
    cell_start_.assign(1, 0);
    cell_triangles_.clear();
    if(n == 0) return;
    double u_max = corners[0][0], v_max = corners[0][1];
    u0_ = u_max;
    v0_ = v_max;
    for(const auto& c : corners)
    {
      u0_ = (std::min)(u0_, c[0]); v0_ = (std::min)(v0_, c[1]);
      u_max = (std::max)(u_max, c[0]); v_max = (std::max)(v_max, c[1]);
    }
    const double width = (std::max)(u_max - u0_, 1e-300), height = (std::max)(v_max - v0_, 1e-300);
    // About one cell per triangle, square cells.
    nu_ = std::size_t((std::max)(1., std::ceil(std::sqrt(double(n) * width / height))));
    nv_ = std::size_t((std::max)(1., std::ceil(double(n) / double(nu_))));
    inverse_du_ = double(nu_) / width;
    inverse_dv_ = double(nv_) / height;
    // Two passes (count, then fill) give the cells' triangle lists in one array.
    std::vector<std::uint32_t> count(nu_ * nv_ + 1, 0);
    const auto for_each_cell = [&](std::size_t t, auto&& visit) {
      const auto& a = corners[3 * t];
      const auto& b = corners[3 * t + 1];
      const auto& c = corners[3 * t + 2];
      const std::size_t i0 = cell_u((std::min)({a[0], b[0], c[0]})), i1 = cell_u((std::max)({a[0], b[0], c[0]}));
      const std::size_t j0 = cell_v((std::min)({a[1], b[1], c[1]})), j1 = cell_v((std::max)({a[1], b[1], c[1]}));
      for(std::size_t j = j0; j <= j1; ++j)
        for(std::size_t i = i0; i <= i1; ++i) visit(j * nu_ + i);
    };
    for(std::size_t t = 0; t < n; ++t) for_each_cell(t, [&](std::size_t cell) { ++count[cell + 1]; });
    for(std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
    cell_start_ = count;
    cell_triangles_.resize(count.back());
    for(std::size_t t = 0; t < n; ++t)
      for_each_cell(t, [&](std::size_t cell) { cell_triangles_[count[cell]++] = std::uint32_t(t); });
  }

  // The triangle containing (u, v), with a relative tolerance for points on edges and vertices.
  std::optional<Hit> locate(double u, double v) const
  {
    if(corners_.empty() || !(u >= u0_ && v >= v0_)) return std::nullopt;
    const double fu = (u - u0_) * inverse_du_, fv = (v - v0_) * inverse_dv_;
    if(!(fu <= double(nu_) && fv <= double(nv_))) return std::nullopt;
    const std::size_t cell = cell_v(v) * nu_ + cell_u(u);
    std::optional<Hit> best;
    double best_worst = -1e-12;
    for(std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
    {
      const std::size_t t = cell_triangles_[k];
      const auto& a = corners_[3 * t];
      const auto& b = corners_[3 * t + 1];
      const auto& c = corners_[3 * t + 2];
      const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if(area == 0) continue;
      const double wa = ((b[0] - u) * (c[1] - v) - (b[1] - v) * (c[0] - u)) / area;
      const double wb = ((c[0] - u) * (a[1] - v) - (c[1] - v) * (a[0] - u)) / area;
      const double wc = 1 - wa - wb;
      const double worst = (std::min)({wa, wb, wc});
      if(worst >= 0) return Hit{t, {wa, wb, wc}};
      if(worst > best_worst) { best_worst = worst; best = Hit{t, {wa, wb, wc}}; }
    }
    return best; // on an edge within rounding, or nothing
  }

private:
  std::size_t cell_u(double u) const
  {
    return std::min<std::size_t>(nu_ - 1, std::size_t((std::max)(0., (u - u0_) * inverse_du_)));
  }
  std::size_t cell_v(double v) const
  {
    return std::min<std::size_t>(nv_ - 1, std::size_t((std::max)(0., (v - v0_) * inverse_dv_)));
  }

  std::vector<std::array<double, 2>> corners_;
  double u0_ = 0, v0_ = 0, inverse_du_ = 1, inverse_dv_ = 1;
  std::size_t nu_ = 1, nv_ = 1;
  std::vector<std::uint32_t> cell_start_, cell_triangles_;
};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_UV_TRIANGLE_GRID_H
