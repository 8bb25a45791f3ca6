// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_GIVEN_CAP_MESH_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_GIVEN_CAP_MESH_H

// Quadrilaterals that a neighbour in an assembly has already made on part of a solid's source
// cap (its own cap, shared with this solid): the sweep takes them as they are, so that the two
// meshes meet node for node. Here: the given mesh, its border loops, and where its nodes lie on
// the solid's curves and faces.

#include <CGAL/Sweep_mesher_3/Element_size_field.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Dense>

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// A quadrilateral mesh of a surface region, in the solid's coordinates.
template <class Point_3>
struct Given_cap_mesh
{
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 4>> quads;
};

// The border loops of a quadrilateral mesh (edges used by one quad), each in the direction of
// its quads' edges. Empty when the quads have no border or an edge is used more than twice.
inline std::vector<std::vector<std::size_t>> border_loops_of_quads(const std::vector<std::array<std::size_t, 4>>& quads)
{
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for(const auto& q : quads)
    for(int i = 0; i < 4; ++i)
    {
      const std::size_t a = q[i], b = q[(i + 1) % 4];
      ++uses[{(std::min)(a, b), (std::max)(a, b)}];
    }
  std::map<std::size_t, std::size_t> next;
  for(const auto& q : quads)
    for(int i = 0; i < 4; ++i)
    {
      const std::size_t a = q[i], b = q[(i + 1) % 4];
      const int n = uses[{(std::min)(a, b), (std::max)(a, b)}];
      if(n > 2) return {};
      if(n == 1)
      {
        if(next.count(a)) return {}; // a node where two border loops touch
        next[a] = b;
      }
    }
  std::vector<std::vector<std::size_t>> loops;
  while(!next.empty())
  {
    std::vector<std::size_t> loop;
    std::size_t v = next.begin()->first;
    while(true)
    {
      const auto found = next.find(v);
      if(found == next.end()) break;
      loop.push_back(v);
      v = found->second;
      next.erase(found);
    }
    if(v != loop.front()) return {};
    loops.push_back(std::move(loop));
  }
  return loops;
}

// The size wanted along a given mesh's border: each border edge's length at its midpoint, so
// that the cap around it grades from its edges (a pin meshed finer than the plate it stands on
// would otherwise meet the plate's coarser quads in one step).
template <class Point_3>
void add_border_edge_sizes(const Given_cap_mesh<Point_3>& given, std::vector<Local_element_size<Point_3>>& sizes)
{
  for(const std::vector<std::size_t>& loop : border_loops_of_quads(given.quads))
    for(std::size_t i = 0; i < loop.size(); ++i)
    {
      const Point_3& a = given.points[loop[i]];
      const Point_3& b = given.points[loop[(i + 1) % loop.size()]];
      sizes.push_back({CGAL::midpoint(a, b), std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)))});
    }
}

// Whether two closed loops of the plane cross or touch: where a neighbour's mesh brought onto a
// cap would overlap another one or the cap's border.
template <class Point_2>
bool uv_loops_cross(const std::vector<Point_2>& a, const std::vector<Point_2>& b)
{
  const auto xy = [](const Point_2& p) { return Eigen::Vector2d(CGAL::to_double(p.x()), CGAL::to_double(p.y())); };
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u[0] * v[1] - u[1] * v[0]; };
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    const Eigen::Vector2d p = xy(a[i]), q = xy(a[(i + 1) % a.size()]);
    for(std::size_t j = 0; j < b.size(); ++j)
    {
      const Eigen::Vector2d r = xy(b[j]), s = xy(b[(j + 1) % b.size()]);
      const double d1 = cross(q - p, r - p), d2 = cross(q - p, s - p), d3 = cross(s - r, p - r), d4 = cross(s - r, q - r);
      if(d1 * d2 <= 0 && d3 * d4 <= 0 && (std::max)(p[0], q[0]) >= (std::min)(r[0], s[0]) &&
         (std::max)(r[0], s[0]) >= (std::min)(p[0], q[0]) && (std::max)(p[1], q[1]) >= (std::min)(r[1], s[1]) &&
         (std::max)(r[1], s[1]) >= (std::min)(p[1], q[1]))
        return true;
    }
  }
  return false;
}

// Whether `x` lies inside the closed loop (even-odd rule).
template <class Point_2>
bool is_inside_uv_loop(const Point_2& x, const std::vector<Point_2>& loop)
{
  const double x0 = CGAL::to_double(x.x()), x1 = CGAL::to_double(x.y());
  bool in = false;
  for(std::size_t i = 0; i < loop.size(); ++i)
  {
    const Point_2& u = loop[i];
    const Point_2& v = loop[(i + 1) % loop.size()];
    const double u0 = CGAL::to_double(u.x()), u1 = CGAL::to_double(u.y());
    const double v0 = CGAL::to_double(v.x()), v1 = CGAL::to_double(v.y());
    if((u1 > x1) != (v1 > x1) && x0 < u0 + (x1 - u1) / (v1 - u1) * (v0 - u0)) in = !in;
  }
  return in;
}

// Where `p` lies on a polyline: the position nearest to it and its distance.
inline std::pair<Polyline_position, double> nearest_position_on_polyline(const std::vector<Eigen::Vector3d>& polyline,
                                                                         const Eigen::Vector3d& p)
{
  std::pair<Polyline_position, double> best{Polyline_position{0, 0.}, std::numeric_limits<double>::infinity()};
  for(std::size_t i = 0; i + 1 < polyline.size(); ++i)
  {
    const Eigen::Vector3d d = polyline[i + 1] - polyline[i];
    const double length2 = d.squaredNorm();
    const double t = length2 > 0 ? (std::max)(0., (std::min)(1., (p - polyline[i]).dot(d) / length2)) : 0.;
    const double distance = (polyline[i] + t * d - p).norm();
    if(distance < best.second) best = {Polyline_position{i, t}, distance};
  }
  return best;
}

// The parameter of a point that lies on a parameterized triangle patch: the barycentric
// coordinates of the nearest triangle applied to its corners' uv. (Linear in the patch's size
// per point: given caps are located once per assembly interface.)
template <class PatchSurface>
std::pair<typename PatchSurface::Point_2, double> uv_of_point_on_patch(const PatchSurface& patch,
                                                                       const typename PatchSurface::Point_3& point)
{
  typedef typename PatchSurface::Point_2 Point_2;
  const auto& mesh = patch.patch_mesh();
  const Eigen::Vector3d p(CGAL::to_double(point.x()), CGAL::to_double(point.y()), CGAL::to_double(point.z()));
  double best_distance = std::numeric_limits<double>::infinity();
  Point_2 best_uv(0, 0);
  for(auto f : mesh.faces())
  {
    std::array<Eigen::Vector3d, 3> x;
    std::array<Point_2, 3> uv;
    int i = 0;
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
    {
      const auto& q = mesh.point(v);
      x[i] = Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
      uv[i] = patch.uv_of_copy(v);
      ++i;
    }
    // The nearest point of the triangle: its plane's projection if inside, else the nearest edge point.
    const Eigen::Vector3d e1 = x[1] - x[0], e2 = x[2] - x[0];
    Eigen::Matrix2d gram;
    gram << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
    const Eigen::Vector2d rhs((p - x[0]).dot(e1), (p - x[0]).dot(e2));
    Eigen::Vector3d w(1, 0, 0);
    bool inside = false;
    if(std::abs(gram.determinant()) > 0)
    {
      const Eigen::Vector2d st = gram.inverse() * rhs;
      w = Eigen::Vector3d(1 - st[0] - st[1], st[0], st[1]);
      inside = w.minCoeff() >= 0;
    }
    if(!inside)
    {
      double edge_best = std::numeric_limits<double>::infinity();
      for(int k = 0; k < 3; ++k)
      {
        const Eigen::Vector3d d = x[(k + 1) % 3] - x[k];
        const double t = d.squaredNorm() > 0 ? (std::max)(0., (std::min)(1., (p - x[k]).dot(d) / d.squaredNorm())) : 0.;
        const double distance = (x[k] + t * d - p).norm();
        if(distance < edge_best)
        {
          edge_best = distance;
          w = Eigen::Vector3d::Zero();
          w[k] = 1 - t;
          w[(k + 1) % 3] = t;
        }
      }
    }
    const double distance = (w[0] * x[0] + w[1] * x[1] + w[2] * x[2] - p).norm();
    if(distance < best_distance)
    {
      best_distance = distance;
      best_uv = Point_2(w[0] * uv[0].x() + w[1] * uv[1].x() + w[2] * uv[2].x(),
                        w[0] * uv[0].y() + w[1] * uv[1].y() + w[2] * uv[2].y());
    }
  }
  return {best_uv, best_distance};
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_GIVEN_CAP_MESH_H
