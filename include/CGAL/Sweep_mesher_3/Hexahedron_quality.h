// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_HEXAHEDRON_QUALITY_H
#define CGAL_SWEEP_MESHER_3_HEXAHEDRON_QUALITY_H

#include <CGAL/license/Sweep_mesher_3.h>

// Quality of hexahedra with the definitions of Sandia's Verdict library as shipped in VTK 9.1
// (vtkMeshQuality::HexScaledJacobian, vtkMeshQuality::HexCondition), so that the numbers we
// print are the numbers ParaView shows. The metrics are computed in double precision whatever
// the kernel. The test suite cross-checks every value against vtkMeshQuality.

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/internal/Parallel_for.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <ios>
#include <iomanip>
#include <limits>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Quality
/// The value Verdict returns where a metric is undefined (`VERDICT_DBL_MAX`, 1e30).
/// `hexahedron_scaled_jacobian()` returns it for a hexahedron with a zero-length edge (or a
/// zero principal axis); `hexahedron_condition_number()` returns one third of it (as
/// VTK 9.1 does) for a hexahedron with a non-positive corner Jacobian.
constexpr double verdict_huge_value = 1.0e30;

namespace internal {

// Verdict's thresholds (VERDICT_DBL_MIN / VERDICT_DBL_MAX).
constexpr double verdict_tiny = 1.0e-30;

struct Hex_quality_values
{
  double scaled_jacobian;
  double condition_number;
  bool degenerate; // a zero-length edge or principal axis: scaled_jacobian is the huge value
};

// The 8 corner frames of Verdict: at corner i, the edges to the nodes listed, in that order
// (right-handed for a valid VTK_HEXAHEDRON).
constexpr int hex_corner_frames[8][4] = {
  { 0, 1, 3, 4 }, { 1, 2, 0, 5 }, { 2, 3, 1, 6 }, { 3, 0, 2, 7 },
  { 4, 7, 5, 0 }, { 5, 4, 6, 1 }, { 6, 5, 7, 2 }, { 7, 6, 4, 3 } };

// The nine Jacobian matrices Verdict examines, as columns: frames[0] the centre's principal
// axes (each the sum of one face's nodes minus the opposite face's), frames[1 + i] the edges
// leaving corner i in the order of hex_corner_frames.
inline void hex_jacobian_frames(const double (&c)[8][3], double (&frames)[9][3][3])
{
  for(int d = 0; d < 3; ++d)
  {
    frames[0][0][d] = (c[1][d] + c[2][d] + c[5][d] + c[6][d]) - (c[0][d] + c[3][d] + c[4][d] + c[7][d]);
    frames[0][1][d] = (c[2][d] + c[3][d] + c[6][d] + c[7][d]) - (c[0][d] + c[1][d] + c[4][d] + c[5][d]);
    frames[0][2][d] = (c[4][d] + c[5][d] + c[6][d] + c[7][d]) - (c[0][d] + c[1][d] + c[2][d] + c[3][d]);
  }
  for(int i = 0; i < 8; ++i)
  {
    const int* f = hex_corner_frames[i];
    for(int k = 0; k < 3; ++k)
      for(int d = 0; d < 3; ++d) frames[i + 1][k][d] = c[f[k + 1]][d] - c[f[0]][d];
  }
}

// c: 8 nodes x 3 coordinates in VTK_HEXAHEDRON order. Without `with_condition` only the
// scaled Jacobian is computed (condition_number is then 0).
inline Hex_quality_values hex_quality_values(const double (&c)[8][3], bool with_condition = true)
{
  Hex_quality_values out{ 0., 0., false };
  double min_sj = verdict_huge_value;
  double max_cond = 0.;

  // One frame: the columns u, v, w of a Jacobian matrix.
  auto frame = [&](const double* u, const double* v, const double* w, bool condition) {
    const double vxw[3] = { v[1] * w[2] - v[2] * w[1], v[2] * w[0] - v[0] * w[2],
                            v[0] * w[1] - v[1] * w[0] };
    const double det = u[0] * vxw[0] + u[1] * vxw[1] + u[2] * vxw[2];
    const double lu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    const double lv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    const double lw = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    if(lu <= verdict_tiny || lv <= verdict_tiny || lw <= verdict_tiny)
      out.degenerate = true;
    else
      min_sj = (std::min)(min_sj, det / std::sqrt(lu * lv * lw));
    if(!condition)
      return;
    double cond = verdict_huge_value;
    if(det > verdict_tiny)
    {
      const double uxv[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                              u[0] * v[1] - u[1] * v[0] };
      const double wxu[3] = { w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2],
                              w[0] * u[1] - w[1] * u[0] };
      // |A|_F^2 and |adj A|_F^2 = sum of the squared cross products of the columns.
      const double adj2 = uxv[0] * uxv[0] + uxv[1] * uxv[1] + uxv[2] * uxv[2] +
                          vxw[0] * vxw[0] + vxw[1] * vxw[1] + vxw[2] * vxw[2] +
                          wxu[0] * wxu[0] + wxu[1] * wxu[1] + wxu[2] * wxu[2];
      cond = std::sqrt((lu + lv + lw) * adj2) / det;
    }
    max_cond = (std::max)(max_cond, cond);
  };

  double frames[9][3][3];
  hex_jacobian_frames(c, frames);
  frame(frames[0][0], frames[0][1], frames[0][2], false); // Verdict's hex condition ignores the centre
  for(int i = 1; i < 9; ++i) frame(frames[i][0], frames[i][1], frames[i][2], with_condition);

  out.scaled_jacobian = out.degenerate ? verdict_huge_value : min_sj;
  out.condition_number = (std::min)(max_cond / 3., verdict_huge_value);
  return out;
}

template <class Point_3, class Traits>
inline void hex_coordinates(const Point_3& p, const Traits& traits, double* out)
{
  out[0] = CGAL::to_double(traits.compute_x_3_object()(p));
  out[1] = CGAL::to_double(traits.compute_y_3_object()(p));
  out[2] = CGAL::to_double(traits.compute_z_3_object()(p));
}

template <class Point_3, class Traits>
Hex_quality_values hex_quality_values(const std::array<Point_3, 8>& p, const Traits& traits)
{
  double c[8][3];
  for(int i = 0; i < 8; ++i)
    hex_coordinates(p[i], traits, c[i]);
  return hex_quality_values(c);
}

template <class Point_3, class Traits>
Hex_quality_values hex_quality_values(const Hexahedral_mesh_3<Point_3>& mesh, std::size_t h,
                                      const Traits& traits)
{
  double c[8][3];
  const typename Hexahedral_mesh_3<Point_3>::Hexahedron& hex = mesh.hexahedra()[h];
  for(int i = 0; i < 8; ++i)
    hex_coordinates(mesh.points()[hex[i]], traits, c[i]);
  return hex_quality_values(c);
}

} // namespace internal

/// \ingroup PkgSweepMesher3Quality
/// The scaled Jacobian of a hexahedron, as Verdict (VTK 9.1 `vtkMeshQuality`,
/// `HexScaledJacobian`) defines it.
///
/// Nine 3x3 matrices are examined: at each corner, the three edge vectors leaving it in
/// Verdict's fixed order (corner 0: edges to 1, 3, 4; corner 1: to 2, 0, 5; corner 2: to 3,
/// 1, 6; corner 3: to 0, 2, 7; corner 4: to 7, 5, 0; corner 5: to 4, 6, 1; corner 6: to 5, 7,
/// 2; corner 7: to 6, 4, 3), and at the centre the three principal axes (the sum of the nodes
/// of one face minus the sum of the nodes of the opposite face). For each matrix
/// `[u v w]` the normalized triple product `u.(v x w) / (|u||v||w|)` is taken; the result is
/// the minimum of the nine, in [-1, 1], 1 for a rectangular box.
///
/// If any of the 27 vectors has a squared length not above 1e-30 the result is
/// `verdict_huge_value` (1e30), as in Verdict: such a value means *degenerate*, not *good*.
/// `compute_quality_summary()` counts these hexahedra as degenerate and inverted.
///
/// \tparam Point_3 a point type; `Traits` provides `Compute_x_3`, `Compute_y_3`,
///         `Compute_z_3` functors for it (every CGAL kernel does).
/// \param p the nodes in VTK_HEXAHEDRON order (see `Hexahedral_mesh_3`).
/// \param traits the traits object providing the coordinate functors.
///
/// \sa `hexahedron_condition_number()`, `scaled_jacobians()`, `compute_quality_summary()`
template <class Point_3, class Traits = typename CGAL::Kernel_traits<Point_3>::Kernel>
double hexahedron_scaled_jacobian(const std::array<Point_3, 8>& p, const Traits& traits = Traits())
{
  return internal::hex_quality_values(p, traits).scaled_jacobian;
}

/// \ingroup PkgSweepMesher3Quality
/// The scaled Jacobian of a quadrilateral (p0, p1, p2, p3) of space: the minimum over its
/// corners of the triple product of the two edges leaving the corner (to the next corner, then
/// to the previous one) with the unit normal n, divided by the two edge lengths, where n is the
/// direction of the cross product of the diagonals (p2 - p0) and (p3 - p1). For a planar quad
/// this is the sine of the smallest corner angle, negative at a re-entrant corner, as in
/// the quality of the cap mesher in uv; a quad with a zero-length edge or parallel diagonals gets -1.
///
/// \sa `hexahedron_scaled_jacobian()`
template <class Point_3, class Traits = typename CGAL::Kernel_traits<Point_3>::Kernel>
double quadrilateral_scaled_jacobian(const std::array<Point_3, 4>& p, const Traits& traits = Traits())
{
  double c[4][3];
  for(int i = 0; i < 4; ++i) internal::hex_coordinates(p[i], traits, c[i]);
  const auto sub = [](const double* a, const double* b, double* out) { for(int k = 0; k < 3; ++k) out[k] = a[k] - b[k]; };
  const auto cross = [](const double* a, const double* b, double* out) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
  };
  const auto norm = [](const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); };
  double d0[3], d1[3], n[3];
  sub(c[2], c[0], d0);
  sub(c[3], c[1], d1);
  cross(d0, d1, n);
  const double n_length = norm(n);
  if(!(n_length > 0)) return -1.;
  double worst = 1.;
  for(int i = 0; i < 4; ++i)
  {
    double a[3], b[3], axb[3];
    sub(c[(i + 1) % 4], c[i], a);
    sub(c[(i + 3) % 4], c[i], b);
    const double scale = norm(a) * norm(b) * n_length;
    if(!(scale > 0)) return -1.;
    cross(a, b, axb);
    worst = (std::min)(worst, (axb[0] * n[0] + axb[1] * n[1] + axb[2] * n[2]) / scale);
  }
  return worst;
}

/// \ingroup PkgSweepMesher3Quality
/// The condition number of a hexahedron, as Verdict (VTK 9.1 `vtkMeshQuality`,
/// `HexCondition`, a.k.a. maximum aspect Frobenius) defines it: the maximum over the
/// 8 corner matrices `A` of `hexahedron_scaled_jacobian()` (the centre matrix is *not* used)
/// of `|A|_F |A^-1|_F`, divided by 3. It is 1 for a cube, larger otherwise.
///
/// If the determinant of a corner matrix is not above 1e-30 (inverted or flat corner; note
/// the absolute threshold) that corner contributes 1e30, so the result is
/// `verdict_huge_value / 3` (3.33e29), exactly as VTK 9.1 reports it.
///
/// \sa `hexahedron_scaled_jacobian()`, `condition_numbers()`, `compute_quality_summary()`
template <class Point_3, class Traits = typename CGAL::Kernel_traits<Point_3>::Kernel>
double hexahedron_condition_number(const std::array<Point_3, 8>& p, const Traits& traits = Traits())
{
  return internal::hex_quality_values(p, traits).condition_number;
}

/// \ingroup PkgSweepMesher3Quality
/// Aggregated quality of a hexahedral mesh, filled by `compute_quality_summary()`.
///
/// Conventions:
/// - a hexahedron is *degenerate* if `hexahedron_scaled_jacobian()` returns
///   `verdict_huge_value` (zero-length edge); its scaled Jacobian is taken as 0 in the
///   statistics and the histogram;
/// - a hexahedron is *inverted* if its scaled Jacobian is <= 0; degenerate ones included;
/// - the condition number statistics cover the non-inverted hexahedra only;
/// - statistics over an empty set are NaN.
struct Quality_summary
{
  /// The number of bins of `scaled_jacobian_histogram`.
  static constexpr std::size_t number_of_bins = 5;

  /// Bin `i > 0` holds the scaled Jacobians `sj` with
  /// `bin_lower_bounds[i] <= sj < bin_lower_bounds[i+1]` (the last bin is closed: [0.8, 1]);
  /// bin 0 holds `sj <= 0` (inverted and degenerate hexahedra) and bin 1 is (0, 0.2).
  /// Bins 3 and 4 together are the "good" hexahedra (>= 0.5).
  static constexpr std::array<double, number_of_bins> bin_lower_bounds = { { -1., 0., 0.2, 0.5, 0.8 } };

  std::size_t number_of_hexahedra = 0;
  std::size_t number_of_inverted = 0;   ///< scaled Jacobian <= 0, degenerate ones included
  std::size_t number_of_degenerate = 0; ///< zero-length edge or principal axis

  double min_scaled_jacobian = std::numeric_limits<double>::quiet_NaN();
  double max_scaled_jacobian = std::numeric_limits<double>::quiet_NaN();
  double mean_scaled_jacobian = std::numeric_limits<double>::quiet_NaN();

  double min_condition_number = std::numeric_limits<double>::quiet_NaN();  ///< non-inverted only
  double max_condition_number = std::numeric_limits<double>::quiet_NaN();  ///< non-inverted only
  double mean_condition_number = std::numeric_limits<double>::quiet_NaN(); ///< non-inverted only

  /// Counts per bin: <= 0, (0, 0.2), [0.2, 0.5), [0.5, 0.8), [0.8, 1].
  std::array<std::size_t, number_of_bins> scaled_jacobian_histogram = { { 0, 0, 0, 0, 0 } };

  /// `true` if some hexahedron is inverted or degenerate: the mesh is not valid.
  bool has_inverted() const { return number_of_inverted > 0; }
};

namespace internal {

// The quality pass works on fixed blocks of hexahedra, in parallel when TBB is linked; each
// block's figures are combined in block order, so that every figure (sums included) is the
// same whatever the number of threads.
constexpr std::size_t quality_block_size = 8192;

struct Quality_block_figures
{
  double sj_min = std::numeric_limits<double>::infinity(), sj_max = -std::numeric_limits<double>::infinity(), sj_sum = 0.;
  double c_min = std::numeric_limits<double>::infinity(), c_max = -std::numeric_limits<double>::infinity(), c_sum = 0.;
  std::size_t valid = 0, inverted = 0, degenerate = 0;
  std::array<std::size_t, Quality_summary::number_of_bins> histogram = { { 0, 0, 0, 0, 0 } };

  void add(const Hex_quality_values& q)
  {
    double sj = q.scaled_jacobian;
    if(q.degenerate)
    {
      ++degenerate;
      sj = 0.;
    }
    sj_min = (std::min)(sj_min, sj);
    sj_max = (std::max)(sj_max, sj);
    sj_sum += sj;
    std::size_t bin = 0;
    if(sj > 0.)
    {
      bin = Quality_summary::number_of_bins - 1;
      while(bin > 1 && sj < Quality_summary::bin_lower_bounds[bin]) --bin;
    }
    ++histogram[bin];
    if(!(sj > 0.))
    {
      ++inverted;
      return;
    }
    ++valid;
    c_min = (std::min)(c_min, q.condition_number);
    c_max = (std::max)(c_max, q.condition_number);
    c_sum += q.condition_number;
  }

  void add(const Quality_block_figures& b)
  {
    sj_min = (std::min)(sj_min, b.sj_min);
    sj_max = (std::max)(sj_max, b.sj_max);
    sj_sum += b.sj_sum;
    c_min = (std::min)(c_min, b.c_min);
    c_max = (std::max)(c_max, b.c_max);
    c_sum += b.c_sum;
    valid += b.valid;
    inverted += b.inverted;
    degenerate += b.degenerate;
    for(std::size_t i = 0; i < histogram.size(); ++i) histogram[i] += b.histogram[i];
  }
};

// The summary of `mesh`; with `scaled_jacobians`, each hexahedron's raw scaled Jacobian too.
template <class Point_3, class Traits>
Quality_summary quality_pass(const Hexahedral_mesh_3<Point_3>& mesh, std::vector<double>* scaled_jacobians,
                             const Traits& traits)
{
  Quality_summary s;
  const std::size_t n = mesh.number_of_hexahedra();
  s.number_of_hexahedra = n;
  if(scaled_jacobians) scaled_jacobians->resize(n);
  if(n == 0) return s;
  std::vector<Quality_block_figures> blocks((n + quality_block_size - 1) / quality_block_size);
  parallel_for_blocks(blocks.size(), 1, [&](std::size_t first, std::size_t last) {
    for(std::size_t b = first; b < last; ++b)
      for(std::size_t h = b * quality_block_size, end = (std::min)(n, h + quality_block_size); h < end; ++h)
      {
        const Hex_quality_values q = hex_quality_values(mesh, h, traits);
        blocks[b].add(q);
        if(scaled_jacobians) (*scaled_jacobians)[h] = q.scaled_jacobian;
      }
  });
  Quality_block_figures all;
  for(const Quality_block_figures& b : blocks) all.add(b);
  s.number_of_degenerate = all.degenerate;
  s.number_of_inverted = all.inverted;
  s.scaled_jacobian_histogram = all.histogram;
  s.min_scaled_jacobian = all.sj_min;
  s.max_scaled_jacobian = all.sj_max;
  s.mean_scaled_jacobian = all.sj_sum / double(n);
  if(all.valid > 0)
  {
    s.min_condition_number = all.c_min;
    s.max_condition_number = all.c_max;
    s.mean_condition_number = all.c_sum / double(all.valid);
  }
  return s;
}

// One value per hexahedron, computed in parallel blocks when TBB is linked.
template <class Point_3, class Traits, class Value>
std::vector<double> per_hexahedron(const Hexahedral_mesh_3<Point_3>& mesh, const Traits& traits, const Value& value)
{
  std::vector<double> out(mesh.number_of_hexahedra());
  parallel_for_blocks(out.size(), quality_block_size, [&](std::size_t first, std::size_t last) {
    for(std::size_t h = first; h < last; ++h) out[h] = value(hex_quality_values(mesh, h, traits));
  });
  return out;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Quality
/// The scaled Jacobian of every hexahedron of `mesh`, in the order of `mesh.hexahedra()`,
/// with the raw values of `hexahedron_scaled_jacobian()` (degenerate cells give 1e30).
/// \sa `hexahedron_scaled_jacobian()`, `condition_numbers()`
template <class Point_3, class Traits = typename CGAL::Kernel_traits<Point_3>::Kernel>
std::vector<double> scaled_jacobians(const Hexahedral_mesh_3<Point_3>& mesh,
                                     const Traits& traits = Traits())
{
  return internal::per_hexahedron(mesh, traits, [](const internal::Hex_quality_values& q) { return q.scaled_jacobian; });
}

/// \ingroup PkgSweepMesher3Quality
/// The condition number of every hexahedron of `mesh` (`hexahedron_condition_number()`).
/// \sa `hexahedron_condition_number()`, `scaled_jacobians()`
template <class Point_3, class Traits = typename CGAL::Kernel_traits<Point_3>::Kernel>
std::vector<double> condition_numbers(const Hexahedral_mesh_3<Point_3>& mesh,
                                      const Traits& traits = Traits())
{
  return internal::per_hexahedron(mesh, traits, [](const internal::Hex_quality_values& q) { return q.condition_number; });
}

/// \ingroup PkgSweepMesher3Quality
/// Scaled Jacobian and condition number statistics of `mesh`, with the conventions of
/// `Quality_summary`. One pass (in parallel when the program links TBB, with the same figures
/// as one thread), no allocation proportional to the mesh.
/// \sa `print_quality_summary()`, `scaled_jacobians()`, `condition_numbers()`
template <class Point_3, class Traits = typename CGAL::Kernel_traits<Point_3>::Kernel>
Quality_summary compute_quality_summary(const Hexahedral_mesh_3<Point_3>& mesh,
                                        const Traits& traits = Traits())
{
  return internal::quality_pass(mesh, static_cast<std::vector<double>*>(nullptr), traits);
}

/// \ingroup PkgSweepMesher3Quality
/// As `compute_quality_summary(mesh)`, and fills `scaled_jacobians` as `scaled_jacobians(mesh)`
/// does, in the same pass (a writer's cell field and the summary cost one quality pass).
template <class Point_3, class Traits = typename CGAL::Kernel_traits<Point_3>::Kernel>
Quality_summary compute_quality_summary(const Hexahedral_mesh_3<Point_3>& mesh,
                                        std::vector<double>& scaled_jacobians,
                                        const Traits& traits = Traits())
{
  return internal::quality_pass(mesh, &scaled_jacobians, traits);
}

inline void print_quality_summary(std::ostream& os, const Quality_summary& s)
{
  const std::ios_base::fmtflags flags = os.flags();
  const std::streamsize precision = os.precision();
  os << std::setprecision(4);
  auto value = [&os](double v) -> std::ostream& {
    if(std::isnan(v))
      return os << "n/a";
    return os << v;
  };
  os << "Hexahedra:                   " << s.number_of_hexahedra << "\n";
  os << "Scaled Jacobian:             min ";
  value(s.min_scaled_jacobian) << "  mean ";
  value(s.mean_scaled_jacobian) << "  max ";
  value(s.max_scaled_jacobian) << "\n";
  os << "Inverted (scaled Jac. <= 0): " << s.number_of_inverted
     << " (of which degenerate: " << s.number_of_degenerate << ")\n";
  os << "Condition number:            min ";
  value(s.min_condition_number) << "  mean ";
  value(s.mean_condition_number) << "  max ";
  value(s.max_condition_number) << "  (non-inverted hexahedra)\n";
  os << "Scaled Jacobian histogram:\n";
  static const char* const labels[Quality_summary::number_of_bins] = {
    "  <= 0       ", "  (0, 0.2)   ", "  [0.2, 0.5) ", "  [0.5, 0.8) ", "  [0.8, 1]   " };
  for(std::size_t i = 0; i < Quality_summary::number_of_bins; ++i)
    os << labels[i] << std::setw(10) << s.scaled_jacobian_histogram[i] << "\n";
  os.flags(flags);
  os.precision(precision);
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_HEXAHEDRON_QUALITY_H
