// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_MESH_SMOOTHING_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_MESH_SMOOTHING_H

#include <CGAL/license/Sweep_mesher_3.h>

// The one smoother of quadrilateral meshes in a parameter (uv) plane: the source cap mesher
// uses it, and the projection stage can apply it to a target cap in the target's uv domain.
// Every move is accepted only if it does not lower the worst quad around the moved vertex, so a
// valid mesh stays valid (no quad is ever inverted) and its minimum quality never decreases.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3CapMeshing
/// Options of `smooth_quad_mesh_in_uv()`.
struct Quad_smoothing_options
{
  /// passes of the averaging moves (Laplacian or parallelogram rule, whichever is better locally)
  std::size_t smoothing_passes = 12;
  /// passes of the local optimization that raises the worst quad around each vertex
  std::size_t optimization_passes = 8;
  /// vertices whose worst incident quad is at least this good are left to the averaging moves
  double optimize_below = 0.8;
};

/// \ingroup PkgSweepMesher3CapMeshing
/// What `smooth_quad_mesh_in_uv()` did: quality (`quad_scaled_jacobian_in_uv()` semantics)
/// before and after.
struct Quad_smoothing_report
{
  double min_before = 0, mean_before = 0; ///< worst and mean quad quality in uv before smoothing
  double min_after = 0, mean_after = 0;   ///< the same after smoothing
  std::size_t moved_vertices = 0;         ///< number of accepted vertex moves, all passes together
};

namespace internal {
namespace quad_smoothing {

// A point of the parameter plane (also the cap mesher's, Quad_mesh_of_uv_domain.h).
struct Point
{
  double u, v;
};
inline Point operator+(const Point& a, const Point& b) { return {a.u + b.u, a.v + b.v}; }
inline Point operator-(const Point& a, const Point& b) { return {a.u - b.u, a.v - b.v}; }
inline Point operator*(double s, const Point& a) { return {s * a.u, s * a.v}; }
inline double cross(const Point& a, const Point& b) { return a.u * b.v - a.v * b.u; }
inline double dot(const Point& a, const Point& b) { return a.u * b.u + a.v * b.v; }
inline double norm(const Point& a) { return std::sqrt(dot(a, a)); }

// Min over the corners of the sine of the corner angle, signed: > 0 iff the quad is strictly
// convex and counterclockwise; a zero-length edge gives -1. (The scaled Jacobian in uv.)
inline double quad_scaled_jacobian(const Point& p0, const Point& p1, const Point& p2, const Point& p3)
{
  const Point q[4] = {p0, p1, p2, p3};
  double worst = 1.;
  for(int i = 0; i < 4; ++i)
  {
    const Point to_next = q[(i + 1) % 4] - q[i], to_previous = q[(i + 3) % 4] - q[i];
    const double scale = norm(to_next) * norm(to_previous);
    if(!(scale > 0)) return -1.;
    worst = (std::min)(worst, cross(to_next, to_previous) / scale);
  }
  return worst;
}

// What the smoother maximizes: min over the corners of 2 |a x b| / (|a|^2 + |b|^2), signed
// (Verdict's quad shape, the inverse of the corner condition number). Unlike the scaled
// Jacobian it also falls when an edge shrinks, so no move can collapse an edge.
inline double quad_shape(const Point& p0, const Point& p1, const Point& p2, const Point& p3)
{
  const Point q[4] = {p0, p1, p2, p3};
  double worst = 1.;
  for(int i = 0; i < 4; ++i)
  {
    const Point a = q[(i + 1) % 4] - q[i], b = q[(i + 3) % 4] - q[i];
    const double scale = a.u * a.u + a.v * a.v + b.u * b.u + b.v * b.v;
    if(!(scale > 0)) return -1.;
    worst = (std::min)(worst, 2 * cross(a, b) / scale);
  }
  return worst;
}

// The quads in the orientation of their parameter plane: reversed when the mesh lies clockwise
// there (a target cap whose parameterization mirrors it), so that valid quads have positive quality.
inline std::vector<std::array<std::size_t, 4>> counterclockwise_quads(const std::vector<Point>& uv,
                                                                      std::vector<std::array<std::size_t, 4>> quads)
{
  double signed_area = 0;
  for(const auto& q : quads)
    for(int c = 0; c < 4; ++c) signed_area += cross(uv[q[c]], uv[q[(c + 1) % 4]]);
  if(signed_area < 0)
    for(auto& q : quads) std::swap(q[1], q[3]);
  return quads;
}

// Smoothing of `uv` in place; vertices with `fixed[v]` never move. Moves are judged by the
// shape of the incident quads.
class Smoother
{
public:
  typedef std::array<std::size_t, 4> Quad;

  Smoother(std::vector<Point>& uv, const std::vector<Quad>& quads, const std::vector<bool>& fixed)
    : uv_(uv), quads_(quads), fixed_(fixed), incident_(uv.size())
  {
    for(std::size_t q = 0; q < quads.size(); ++q)
      for(int c = 0; c < 4; ++c) incident_[quads[q][c]].push_back({q, c});
  }

  double quality(std::size_t q) const
  {
    const Quad& f = quads_[q];
    return quad_shape(uv_[f[0]], uv_[f[1]], uv_[f[2]], uv_[f[3]]);
  }
  double local_min(std::size_t v) const
  {
    double m = 1.;
    for(const auto& qc : incident_[v]) m = (std::min)(m, quality(qc.first));
    return m;
  }
  // The averaging moves raise the incident quads' scaled Jacobians, the measure that is reported;
  // the shape guards them (see try_move()).
  double local_sum(std::size_t v) const
  {
    double s = 0;
    for(const auto& qc : incident_[v])
    {
      const Quad& f = quads_[qc.first];
      s += quad_scaled_jacobian(uv_[f[0]], uv_[f[1]], uv_[f[2]], uv_[f[3]]);
    }
    return s;
  }
  void statistics(double& worst, double& mean) const
  {
    worst = 1.;
    double sum = 0;
    for(std::size_t q = 0; q < quads_.size(); ++q)
    {
      const Quad& f = quads_[q];
      const double j = quad_scaled_jacobian(uv_[f[0]], uv_[f[1]], uv_[f[2]], uv_[f[3]]);
      worst = (std::min)(worst, j);
      sum += j;
    }
    mean = quads_.empty() ? 0. : sum / double(quads_.size());
  }

  // Moves v to `target` (or part of the way) if the worst incident quad does not get worse and
  // the incident quads improve on the whole; returns whether it moved.
  bool try_move(std::size_t v, const Point& target)
  {
    const Point old_position = uv_[v];
    const double old_min = local_min(v), old_sum = local_sum(v);
    for(double step = 1.; step > 0.12; step *= 0.5)
    {
      uv_[v] = old_position + step * (target - old_position);
      const double new_min = local_min(v);
      if(new_min > 0 && new_min >= old_min - 1e-12 && local_sum(v) > old_sum + 1e-12) return true;
    }
    uv_[v] = old_position;
    return false;
  }

  // Averaging targets: the mean of the edge neighbours (Laplacian), and the mean over the
  // incident quads of the point completing the parallelogram of the two edge neighbours
  // (exact on any affine image of a regular grid, better at valence 3 and 5 vertices).
  std::size_t averaging_pass()
  {
    std::size_t moved = 0;
    for(std::size_t v = 0; v < uv_.size(); ++v)
    {
      if(fixed_[v] || incident_[v].empty()) continue;
      Point laplacian = {0, 0}, parallelogram = {0, 0};
      for(const auto& qc : incident_[v])
      {
        const Quad& f = quads_[qc.first];
        const Point& next = uv_[f[(qc.second + 1) % 4]];
        const Point& opposite = uv_[f[(qc.second + 2) % 4]];
        const Point& previous = uv_[f[(qc.second + 3) % 4]];
        laplacian = laplacian + 0.5 * (next + previous);
        parallelogram = parallelogram + (next + previous - opposite);
      }
      const double n = double(incident_[v].size());
      laplacian = (1. / n) * laplacian;
      parallelogram = (1. / n) * parallelogram;
      const Point blend = 0.5 * (laplacian + parallelogram);
      const Point old_position = uv_[v];
      double best_min = local_min(v), best_sum = local_sum(v);
      Point best = old_position;
      for(const Point& target : {laplacian, parallelogram, blend})
      {
        uv_[v] = old_position;
        if(!try_move(v, target)) continue;
        const double m = local_min(v), s = local_sum(v);
        if(s > best_sum || (s == best_sum && m > best_min)) { best = uv_[v]; best_min = m; best_sum = s; }
      }
      uv_[v] = best;
      if(best.u != old_position.u || best.v != old_position.v) ++moved;
    }
    return moved;
  }

  // Pattern search on the worst incident quad: moves in eight directions with a shrinking step,
  // each accepted only if it raises the worst incident quad.
  std::size_t optimization_pass(double optimize_below)
  {
    std::size_t moved = 0;
    const double s = std::sqrt(0.5);
    const Point directions[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {s, s}, {-s, s}, {s, -s}, {-s, -s}};
    for(std::size_t v = 0; v < uv_.size(); ++v)
    {
      if(fixed_[v] || incident_[v].empty()) continue;
      double current = local_min(v);
      if(current >= optimize_below) continue;
      double shortest = HUGE_VAL;
      for(const auto& qc : incident_[v])
      {
        const Quad& f = quads_[qc.first];
        shortest = (std::min)(shortest, norm(uv_[f[(qc.second + 1) % 4]] - uv_[v]));
        shortest = (std::min)(shortest, norm(uv_[f[(qc.second + 3) % 4]] - uv_[v]));
      }
      bool any = false;
      for(double step = 0.25 * shortest; step > 0.01 * shortest; step *= 0.5)
      {
        bool improved = true;
        while(improved)
        {
          improved = false;
          const Point start = uv_[v];
          Point best = start;
          double best_value = current;
          for(const Point& d : directions)
          {
            uv_[v] = start + step * d;
            const double m = local_min(v);
            if(m > best_value + 1e-9) { best_value = m; best = uv_[v]; }
          }
          uv_[v] = best;
          if(best_value > current) { current = best_value; improved = any = true; }
        }
      }
      if(any) ++moved;
    }
    return moved;
  }

private:
  std::vector<Point>& uv_;
  const std::vector<Quad>& quads_;
  const std::vector<bool>& fixed_;
  std::vector<std::vector<std::pair<std::size_t, int>>> incident_; // (quad, corner) at each vertex
};

// Averaging passes, then optimization passes, then one more averaging pass.
inline Quad_smoothing_report smooth(std::vector<Point>& uv, const std::vector<std::array<std::size_t, 4>>& quads,
                                    const std::vector<bool>& fixed, const Quad_smoothing_options& options)
{
  Smoother smoother(uv, quads, fixed);
  Quad_smoothing_report report;
  smoother.statistics(report.min_before, report.mean_before);
  for(std::size_t pass = 0; pass < options.smoothing_passes; ++pass)
  {
    const std::size_t moved = smoother.averaging_pass();
    report.moved_vertices += moved;
    if(moved == 0) break;
  }
  for(std::size_t pass = 0; pass < options.optimization_passes; ++pass)
  {
    const std::size_t moved = smoother.optimization_pass(options.optimize_below);
    report.moved_vertices += moved;
    if(moved == 0) break;
  }
  if(options.smoothing_passes > 0) report.moved_vertices += smoother.averaging_pass();
  smoother.statistics(report.min_after, report.mean_after);
  return report;
}

} // namespace quad_smoothing
} // namespace internal

/// \ingroup PkgSweepMesher3CapMeshing
/// Smooths the interior vertices of a quadrilateral mesh in its parameter plane and lifts them
/// back through `surface`. Border vertices do not move. The moves are averaging moves (towards
/// the mean of the edge neighbours, or towards the parallelogram rule's point, whichever helps
/// the incident quads more) and then a local optimization of the worst incident quad; a move is
/// kept only when no incident quad ends worse than the worst one before it, so a mesh without
/// inverted quads in uv never gets one. Moves are judged by the quads' shape in uv (the minimum
/// over the corners of 2 |a x b| / (|a|^2 + |b|^2) for the corner's edges a and b, Verdict's
/// shape), which also guards against collapsing edges; the report gives the scaled Jacobian in
/// uv (see `quad_scaled_jacobian_in_uv()`).
///
/// \tparam Point_3 the point type of the mesh
/// \tparam ParametricSurface a model of `ParametricSurface_3` (`Point_3 point(const Point_2&) const`)
/// \param mesh a quadrilateral mesh whose faces are counterclockwise in uv
/// \param surface the surface that lifts a uv point, `surface.point(uv)`
/// \param options passes and threshold
/// \param uv_property the name of the vertex property with the uv coordinates (type `ParametricSurface::Point_2`)
/// \returns the quality before and after
/// \throws Sweep_error with `INVALID_SOURCE_MESH` when a face is not a quadrilateral or the uv
///   property is missing
template <class Point_3, class ParametricSurface>
Quad_smoothing_report smooth_quad_mesh_in_uv(Surface_mesh<Point_3>& mesh, const ParametricSurface& surface,
                                             const Quad_smoothing_options& options = Quad_smoothing_options(),
                                             const std::string& uv_property = "v:uv")
{
  typedef typename ParametricSurface::Point_2 Point_2;
  typedef typename Surface_mesh<Point_3>::Vertex_index Vertex_index;
  auto found = mesh.template property_map<Vertex_index, Point_2>(uv_property);
  if(!found.second)
    throw Sweep_error(Error_code::INVALID_SOURCE_MESH, "quad smoothing: the mesh has no vertex property " + uv_property);
  auto uv_map = found.first;
  std::vector<internal::quad_smoothing::Point> uv;
  std::vector<Vertex_index> vertex;
  std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  std::vector<bool> fixed;
  for(Vertex_index v : mesh.vertices())
  {
    index[std::size_t(v)] = uv.size();
    uv.push_back({CGAL::to_double(uv_map[v].x()), CGAL::to_double(uv_map[v].y())});
    vertex.push_back(v);
    fixed.push_back(mesh.is_border(v, false));
  }
  std::vector<std::array<std::size_t, 4>> quads;
  for(auto f : mesh.faces())
  {
    std::array<std::size_t, 4> q;
    std::size_t corners = 0;
    for(Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
    {
      if(corners < 4) q[corners] = index[std::size_t(v)];
      ++corners;
    }
    if(corners != 4)
      throw Sweep_error(Error_code::INVALID_SOURCE_MESH,
                        "quad smoothing: face " + std::to_string(std::size_t(f)) + " has " + std::to_string(corners) +
                          " vertices, not 4");
    quads.push_back(q);
  }
  // A mesh lying clockwise in uv (a target cap whose parameterization reverses it) is smoothed
  // with its quads reversed, so that valid quads have positive quality.
  quads = internal::quad_smoothing::counterclockwise_quads(uv, std::move(quads));
  const Quad_smoothing_report report = internal::quad_smoothing::smooth(uv, quads, fixed, options);
  for(std::size_t i = 0; i < uv.size(); ++i)
  {
    if(fixed[i]) continue;
    const Point_2 p(uv[i].u, uv[i].v);
    uv_map[vertex[i]] = p;
    mesh.point(vertex[i]) = surface.point(p);
  }
  return report;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_MESH_SMOOTHING_H
