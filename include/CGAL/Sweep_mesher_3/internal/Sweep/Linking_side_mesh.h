// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_LINKING_SIDE_MESH_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_LINKING_SIDE_MESH_H

#include <CGAL/license/Sweep_mesher_3.h>

// Section 2.3: a linking side is mappable (four logical sides) and is meshed with a structured
// grid by transfinite interpolation (TFI) in its parameter space, then lifted by its phi.

#include <CGAL/Sweep_mesher_3/Linking_side.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Coordinates.h>
#include <CGAL/Sweep_mesher_3/internal/Parallel_for.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Sweep
/// A structured quadrilateral grid of `columns x levels` nodes; node `(i, k)` is column `i`
/// (along the bottom side) of level `k` (0 on the source cap, `levels - 1` on the target).
struct Structured_side_grid
{
  std::size_t columns = 0;
  std::size_t levels = 0;
  std::vector<Eigen::Vector2d> uv;     ///< parameter-space nodes, level-major
  std::vector<Eigen::Vector3d> points; ///< their images by phi, level-major

  std::size_t index(std::size_t column, std::size_t level) const { return level * columns + column; }
  const Eigen::Vector3d& point(std::size_t column, std::size_t level) const
  { return points[index(column, level)]; }
};

namespace internal {

// Normalized chord length along a polyline: 0 at the first node, 1 at the last.
inline std::vector<double> normalized_chord_lengths(const std::vector<Eigen::Vector2d>& polyline)
{
  std::vector<double> s(polyline.size(), 0.);
  for(std::size_t i = 1; i < polyline.size(); ++i)
    s[i] = s[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  const double total = s.back();
  for(double& x : s) x = total > 0 ? x / total : 0.;
  if(!s.empty()) s.back() = 1.;
  return s;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Transfinite interpolation of four discrete logical sides (section 2.3), in the plane.
///
/// The interpolation parameters (xi, eta) of node (i, k) solve
/// xi = (1-eta) s_bottom(i) + eta s_top(i) and eta = (1-xi) s_left(k) + xi s_right(k),
/// with s the normalized chord lengths of the sides, so that the grid reproduces the
/// four sides exactly even when opposite sides are spaced differently.
///
/// \throws Sweep_error with `UNEQUAL_OPPOSITE_SIDES`, `TOO_FEW_LEVELS` or `INVALID_LINKING_SIDE`.
///
/// \sa `mesh_linking_side()`
inline std::vector<Eigen::Vector2d>
transfinite_interpolation(const std::vector<Eigen::Vector2d>& bottom,
                          const std::vector<Eigen::Vector2d>& right,
                          const std::vector<Eigen::Vector2d>& top,
                          const std::vector<Eigen::Vector2d>& left)
{
  if(bottom.size() != top.size())
  {
    std::ostringstream msg;
    msg << "opposite logical sides differ: the bottom (source) side has " << bottom.size()
        << " nodes but the top (target) side has " << top.size()
        << "; transfinite interpolation needs equal node counts";
    throw Sweep_error(Error_code::UNEQUAL_OPPOSITE_SIDES, msg.str());
  }
  if(left.size() != right.size())
  {
    std::ostringstream msg;
    msg << "opposite logical sides differ: the left linking side has " << left.size()
        << " nodes but the right one has " << right.size()
        << "; transfinite interpolation needs equal node counts";
    throw Sweep_error(Error_code::UNEQUAL_OPPOSITE_SIDES, msg.str());
  }
  if(left.size() < 2)
  {
    std::ostringstream msg;
    msg << "the linking edges have " << left.size()
        << " node(s): at least 2 (m >= 1 layer of hexahedra) are needed";
    throw Sweep_error(Error_code::TOO_FEW_LEVELS, msg.str());
  }
  if(bottom.size() < 2)
    throw Sweep_error(Error_code::INVALID_LINKING_SIDE,
                      "a linking side has fewer than 2 nodes along the caps");

  // Corners must be shared: a mismatch means the sides were not given in the documented order.
  double extent = 0;
  for(const auto* side : {&bottom, &right, &top, &left})
    for(const Eigen::Vector2d& p : *side) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  const double tolerance = 1e-9 * std::max(extent, 1.);
  const auto check_corner = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const char* which) {
    if(!((a - b).norm() <= tolerance))
    {
      std::ostringstream msg;
      msg << "the logical sides of a linking side do not meet at its " << which
          << " corner (distance " << (a - b).norm() << " in parameter space)";
      throw Sweep_error(Error_code::INVALID_LINKING_SIDE, msg.str());
    }
  };
  check_corner(bottom.front(), left.front(), "source-left");
  check_corner(bottom.back(), right.front(), "source-right");
  check_corner(top.front(), left.back(), "target-left");
  check_corner(top.back(), right.back(), "target-right");

  const std::vector<double> s_bottom = internal::normalized_chord_lengths(bottom);
  const std::vector<double> s_top = internal::normalized_chord_lengths(top);
  const std::vector<double> s_left = internal::normalized_chord_lengths(left);
  const std::vector<double> s_right = internal::normalized_chord_lengths(right);

  const std::size_t columns = bottom.size(), levels = left.size();
  std::vector<Eigen::Vector2d> grid(columns * levels);
  const Eigen::Vector2d &c00 = bottom.front(), &c10 = bottom.back(), &c01 = top.front(), &c11 = top.back();
  for(std::size_t k = 0; k < levels; ++k)
    for(std::size_t i = 0; i < columns; ++i)
    {
      const double db = s_top[i] - s_bottom[i], dl = s_right[k] - s_left[k];
      const double xi = (s_bottom[i] + s_left[k] * db) / (1. - db * dl);
      const double eta = (1. - xi) * s_left[k] + xi * s_right[k];
      grid[k * columns + i] = (1 - eta) * bottom[i] + eta * top[i] + (1 - xi) * left[k] + xi * right[k]
                              - ((1 - xi) * (1 - eta) * c00 + xi * (1 - eta) * c10
                                 + (1 - xi) * eta * c01 + xi * eta * c11);
    }
  // The four sides are reproduced exactly, not up to round-off.
  for(std::size_t i = 0; i < columns; ++i)
  {
    grid[i] = bottom[i];
    grid[(levels - 1) * columns + i] = top[i];
  }
  for(std::size_t k = 0; k < levels; ++k)
  {
    grid[k * columns] = left[k];
    grid[k * columns + columns - 1] = right[k];
  }
  return grid;
}

namespace internal {

inline std::vector<double> normalized_arc_lengths(const std::vector<Eigen::Vector3d>& p)
{
  std::vector<double> s(p.size(), 0.);
  for(std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  for(double& x : s) x = s.back() > 0 ? x / s.back() : 0.;
  return s;
}

// The fractions of a column's nodes: by arc length, or with a height direction by the climb
// along it (the sum of |rise| of the segments; arc length where the column does not climb).
inline std::vector<double> normalized_column_measure(const std::vector<Eigen::Vector3d>& p,
                                                     const std::optional<Eigen::Vector3d>& height)
{
  if(!height) return normalized_arc_lengths(p);
  std::vector<double> s = cumulative_climb(p, *height);
  if(!(s.back() > 0)) return normalized_arc_lengths(p);
  for(double& x : s) x /= s.back();
  return s;
}

// Moves the inner nodes of one grid line (the nodes `first + j * stride`, j = 0..count-1) along
// the line, measured as the polyline of its nodes and interpolated in parameter space between
// them, to the normalized arc-length fractions `wanted` (end nodes stay).
template <class ParametricSurface, class Traits>
void respace_grid_line(Structured_side_grid& grid, std::size_t first, std::size_t stride, std::size_t count,
                       const std::vector<double>& wanted, const ParametricSurface& surface, const Traits& traits,
                       const std::optional<Eigen::Vector3d>& height = std::nullopt)
{
  std::vector<Eigen::Vector3d> line;
  std::vector<Eigen::Vector2d> line_uv;
  for(std::size_t j = 0; j < count; ++j) { line.push_back(grid.points[first + j * stride]); line_uv.push_back(grid.uv[first + j * stride]); }
  const std::vector<double> f = normalized_column_measure(line, height);
  for(std::size_t j = 1; j + 1 < count; ++j)
  {
    const Polyline_position at = position_at_arc_length_fraction(f, wanted[j]);
    const Eigen::Vector2d uv = (1 - at.t) * line_uv[at.segment] + at.t * line_uv[at.segment + 1];
    grid.uv[first + j * stride] = uv;
    grid.points[first + j * stride] = to_eigen(surface.point(to_point_2(uv, traits)), traits);
  }
}

// The turn (an arc-length fraction in [-0.5, 0.5)) that brings the nodes of level k of a closed
// band, moved round the level keeping their spacing, closest in the least-squares sense to
// `predicted` (one point per node, the last one being the first again).
inline double best_turn_of_closed_level(const Structured_side_grid& grid, std::size_t k,
                                        const std::vector<Eigen::Vector3d>& predicted)
{
  const std::size_t columns = grid.columns;
  const std::vector<Eigen::Vector3d> line(grid.points.begin() + k * columns, grid.points.begin() + (k + 1) * columns);
  const std::vector<double> f = normalized_arc_lengths(line);
  // The fractions f[i] + turn (modulo 1) increase with i but for one wrap: one walk along the
  // level finds all their segments, O(columns) per turn instead of a search per node.
  const auto misfit = [&](double turn) {
    double sum = 0;
    std::size_t segment = 0;
    double previous = -1;
    for(std::size_t i = 0; i + 1 < columns; ++i)
    {
      const double g = f[i] + turn - std::floor(f[i] + turn);
      if(g < previous) segment = 0; // wrapped past the end of the level
      previous = g;
      while(segment + 2 < columns && f[segment + 1] < g) ++segment;
      const double piece = f[segment + 1] - f[segment];
      const double t = piece > 0 ? std::min(1., std::max(0., (g - f[segment]) / piece)) : 0.;
      sum += ((1 - t) * line[segment] + t * line[segment + 1] - predicted[i]).squaredNorm();
    }
    return sum;
  };
  // Coarse samples, then a golden-section search around the best one. The misfit varies with the
  // level's shape, not with its node count: 4 samples per node up to 256 resolve a 12-tooth gear.
  // The samples are independent (in parallel with TBB); the first best one wins, as in one thread.
  const std::size_t samples = std::min<std::size_t>(4 * columns, 256);
  const auto sample_turn = [samples](std::size_t n) { return n == 0 ? 0. : -0.5 + double(n) / double(samples); };
  std::vector<double> sample_value(samples);
  parallel_for_blocks(samples, std::max<std::size_t>(1, 16384 / columns), [&](std::size_t first, std::size_t last) {
    for(std::size_t n = first; n < last; ++n) sample_value[n] = misfit(sample_turn(n));
  });
  double best = 0, best_value = sample_value[0];
  for(std::size_t n = 1; n < samples; ++n)
    if(sample_value[n] < best_value) { best_value = sample_value[n]; best = sample_turn(n); }
  double lo = best - 1. / double(samples), hi = best + 1. / double(samples);
  const double golden = 0.5 * (std::sqrt(5.) - 1);
  for(int iteration = 0; iteration < 30; ++iteration)
  {
    const double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    if(misfit(x1) < misfit(x2)) hi = x2;
    else lo = x1;
  }
  const double refined = 0.5 * (lo + hi);
  return misfit(refined) < best_value ? refined : best;
}

// Turns level k of a closed band round itself, keeping the spacing of its nodes, so that its first
// node is at arc-length fraction `start` of the level (taken modulo 1, the shorter way). The
// level's parameters are continuous across the cut (u and u + 1 are the same point).
template <class ParametricSurface, class Traits>
void turn_closed_level(Structured_side_grid& grid, std::size_t k, double start,
                       const ParametricSurface& surface, const Traits& traits)
{
  const std::size_t columns = grid.columns;
  std::vector<Eigen::Vector3d> line(grid.points.begin() + k * columns, grid.points.begin() + (k + 1) * columns);
  std::vector<Eigen::Vector2d> line_uv(grid.uv.begin() + k * columns, grid.uv.begin() + (k + 1) * columns);
  const std::vector<double> f = normalized_arc_lengths(line);
  double best = start - std::floor(start);
  if(best > 0.5) best -= 1; // the equivalent turn nearest to none
  const Eigen::Vector2d period = line_uv.back() - line_uv.front();
  for(std::size_t i = 0; i < columns; ++i)
  {
    const double wanted = f[i] + best;
    const double wraps = std::floor(wanted);
    const Polyline_position at = position_at_arc_length_fraction(f, wanted - wraps);
    const Eigen::Vector2d uv = (1 - at.t) * line_uv[at.segment] + at.t * line_uv[at.segment + 1] + wraps * period;
    grid.uv[k * columns + i] = uv;
    grid.points[k * columns + i] = to_eigen(surface.point(to_point_2(uv, traits)), traits);
  }
}

// Moves the inner nodes along the columns and along the levels, so that their arc-length
// fractions blend those of the four sides: the columns' level fractions blend the left and right
// sides', the levels' column fractions blend the bottom's and the top's.
// The worst corner of the grid's quadrilaterals: the sine of its angle, signed by the quad's own
// normal (negative where a quad folds).
inline double worst_side_quad_corner(const Structured_side_grid& grid)
{
  double worst = 1;
  for(std::size_t k = 0; k + 1 < grid.levels; ++k)
    for(std::size_t i = 0; i + 1 < grid.columns; ++i)
    {
      const Eigen::Vector3d p[4] = {grid.point(i, k), grid.point(i + 1, k), grid.point(i + 1, k + 1), grid.point(i, k + 1)};
      const Eigen::Vector3d normal = (p[2] - p[0]).cross(p[3] - p[1]);
      if(!(normal.norm() > 0)) return -1;
      for(int c = 0; c < 4; ++c)
      {
        const Eigen::Vector3d next = p[(c + 1) % 4] - p[c], previous = p[(c + 3) % 4] - p[c];
        const double lengths = next.norm() * previous.norm();
        worst = std::min(worst, lengths > 0 ? next.cross(previous).dot(normal) / (lengths * normal.norm()) : -1.);
      }
    }
  return worst;
}

template <class ParametricSurface, class Traits>
void respace_grid_by_arc_length(Structured_side_grid& grid, const ParametricSurface& surface, const Traits& traits,
                                bool closed_band, bool follow_level_below, const std::optional<Eigen::Vector3d>& height);

template <class ParametricSurface, class Traits>
void respace_inner_levels_by_arc_length(Structured_side_grid& grid, const ParametricSurface& surface, const Traits& traits,
                                        bool closed_band, const std::optional<Eigen::Vector3d>& height = std::nullopt)
{
  // A closed band's levels follow the level below them, then share the top's turn (below); on a
  // thin helical pipe of 133 levels that chain drifted until the band's quadrilaterals folded
  // (2,173 inverted hexahedra), where sharing the top's turn alone gave none; on the bundled
  // solids the chain gives the better hexahedra on 7 of the 11 it changes (a twisted loft 0.73
  // against 0.62). Both are made, and the one whose worst quadrilateral corner is larger is kept
  // (the chain on a tie).
  if(closed_band && grid.levels > 2)
  {
    Structured_side_grid shared_turn = grid;
    respace_grid_by_arc_length(grid, surface, traits, true, true, height);
    respace_grid_by_arc_length(shared_turn, surface, traits, true, false, height);
    if(worst_side_quad_corner(shared_turn) > worst_side_quad_corner(grid)) grid = std::move(shared_turn);
    return;
  }
  respace_grid_by_arc_length(grid, surface, traits, closed_band, true, height);
}

// The body of respace_inner_levels_by_arc_length(), with or without each level first turned to
// the one below it.
template <class ParametricSurface, class Traits>
void respace_grid_by_arc_length(Structured_side_grid& grid, const ParametricSurface& surface, const Traits& traits,
                                bool closed_band, bool follow_level_below, const std::optional<Eigen::Vector3d>& height)
{
  const std::size_t columns = grid.columns, levels = grid.levels;
  if(columns < 3 && levels < 3) return;
  std::vector<Eigen::Vector3d> bottom, top, left, right;
  for(std::size_t i = 0; i < columns; ++i) { bottom.push_back(grid.point(i, 0)); top.push_back(grid.point(i, levels - 1)); }
  for(std::size_t k = 0; k < levels; ++k) { left.push_back(grid.point(0, k)); right.push_back(grid.point(columns - 1, k)); }
  const std::vector<double> f_bottom = normalized_arc_lengths(bottom), f_top = normalized_arc_lengths(top);
  const std::vector<double> t_left = normalized_column_measure(left, height), t_right = normalized_column_measure(right, height);
  for(int pass = 0; pass < 2; ++pass) // the second pass measures the lines on the moved nodes
  {
    // The levels of a closed band are turned round it in two steps. First each level, from the
    // bottom up, turns to the position closest in space (least squares over its nodes) to the
    // level below it: the nodes follow the band wherever it goes, a bend or a helix. Then the
    // turn that the top would need to match the last level is spread over the levels in
    // proportion to t, so that they meet the top's nodes: where the band twists, the levels
    // follow the twist evenly.
    if(closed_band && levels > 2)
    {
      const auto row = [&](std::size_t k) {
        return std::vector<Eigen::Vector3d>(grid.points.begin() + k * columns, grid.points.begin() + (k + 1) * columns);
      };
      if(follow_level_below)
        for(std::size_t k = 1; k + 1 < levels; ++k)
          turn_closed_level(grid, k, best_turn_of_closed_level(grid, k, row(k - 1)), surface, traits);
      const double top_turn = best_turn_of_closed_level(grid, levels - 1, row(levels - 2));
      for(std::size_t k = 1; k + 1 < levels; ++k)
      {
        const double t = 0.5 * (t_left[k] + t_right[k]);
        turn_closed_level(grid, k, -t * top_turn, surface, traits);
      }
    }
    for(std::size_t i = 1; i + 1 < columns; ++i)
    {
      std::vector<double> wanted(levels);
      for(std::size_t k = 0; k < levels; ++k) wanted[k] = (1 - f_bottom[i]) * t_left[k] + f_bottom[i] * t_right[k];
      respace_grid_line(grid, i, columns, levels, wanted, surface, traits, height);
    }
    for(std::size_t k = 1; k + 1 < levels; ++k)
    {
      const double t = 0.5 * (t_left[k] + t_right[k]);
      std::vector<double> wanted(columns);
      for(std::size_t i = 0; i < columns; ++i) wanted[i] = (1 - t) * f_bottom[i] + t * f_top[i];
      respace_grid_line(grid, k * columns, 1, columns, wanted, surface, traits);
    }
  }
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Meshes a linking side: TFI in its parameter space, then lifting by its surface's phi, and
/// with `Level_spacing::ARC_LENGTH` the inner levels respaced along themselves.
///
/// \sa `transfinite_interpolation()`, `Linking_side`
template <class ParametricSurface, class Traits>
Structured_side_grid mesh_linking_side(const Linking_side<ParametricSurface>& side, const Traits& traits)
{
  const auto to_uv = [&](const std::vector<typename ParametricSurface::Point_2>& in) {
    std::vector<Eigen::Vector2d> out;
    out.reserve(in.size());
    for(const auto& p : in) out.push_back(internal::to_eigen(p, traits));
    return out;
  };
  Structured_side_grid grid;
  grid.columns = side.bottom.size();
  grid.levels = side.left.size();
  grid.uv = transfinite_interpolation(to_uv(side.bottom), to_uv(side.right), to_uv(side.top), to_uv(side.left));
  grid.points.resize(grid.uv.size());
  for(std::size_t n = 0; n < grid.uv.size(); ++n)
  {
    grid.points[n] = internal::to_eigen(side.surface.point(internal::to_point_2(grid.uv[n], traits)), traits);
    if(!internal::is_finite(grid.points[n]))
    {
      std::ostringstream msg;
      msg << "the linking side surface returned a non-finite point at parameter ("
          << grid.uv[n][0] << ", " << grid.uv[n][1] << ")";
      throw Sweep_error(Error_code::NON_FINITE_RESULT, msg.str());
    }
  }
  if(side.level_spacing != Level_spacing::TRANSFINITE)
    internal::respace_inner_levels_by_arc_length(
      grid, side.surface, traits, side.level_spacing == Level_spacing::ARC_LENGTH_CLOSED_BAND,
      side.height_direction ? std::optional<Eigen::Vector3d>(Eigen::Vector3d((*side.height_direction)[0], (*side.height_direction)[1],
                                                                             (*side.height_direction)[2]))
                            : std::nullopt);
  if(!side.fixed_points.empty())
  {
    if(side.fixed_points.size() != grid.points.size())
    {
      std::ostringstream msg;
      msg << "the side's fixed points are " << side.fixed_points.size() << " where its grid has " << grid.columns << " x "
          << grid.levels << " nodes";
      throw Sweep_error(Error_code::UNEQUAL_OPPOSITE_SIDES, msg.str());
    }
    for(std::size_t n = 0; n < grid.points.size(); ++n) grid.points[n] = internal::to_eigen(side.fixed_points[n], traits);
  }
  return grid;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_LINKING_SIDE_MESH_H
