// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_RECTANGULAR_CAP_GRID_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_RECTANGULAR_CAP_GRID_H

// A cap bounded by four sides with as many intervals on opposite sides (a box's face, a slab's,
// a beam's section) is best meshed as a grid: the unstructured cap mesher fills a rectangle of
// 4 x 6 intervals with transitions (measured: a box 0.76 x 0.73 x 0.75 at size 0.149 got 28
// quadrilaterals, minimum 0.82, where the grid's 24 are rectangles). The grid is the transfinite
// interpolation of the sides in the cap's parameter space (the map of section 2.3, here for a
// cap), lifted by the cap's surface.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_of_uv_domain.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Linking_side_mesh.h>

#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// The grid of the cap bounded by `loop` (uv, in order) whose sides start at loop nodes
// `corners[0..3]` (increasing): into `mesh` with the loop's nodes first, in loop order, then the
// inner nodes, and the uv of every vertex in property `uv_property`; its quadrilaterals turn
// counterclockwise in uv, as make_quad_mesh_of_uv_domain() makes them. False (and `mesh` left as
// it was) when opposite sides have different counts or a quadrilateral is not convex in uv.
template <class Point_3, class Point_2, class CapSurface>
bool make_grid_of_uv_rectangle(Surface_mesh<Point_3>& mesh, const std::vector<Point_2>& loop,
                               const std::array<std::size_t, 4>& corners, const CapSurface& cap,
                               const std::string& uv_property = "v:uv")
{
  const std::size_t n = loop.size();
  const std::size_t a = corners[1] - corners[0], b = corners[2] - corners[1];
  if(corners[3] - corners[2] != a || n - corners[3] + corners[0] != b || a == 0 || b == 0) return false;
  const auto uv = [&](std::size_t i) {
    const Point_2& p = loop[(corners[0] + i) % n];
    return Eigen::Vector2d(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  };
  // Loop node of grid node (i, k): the bottom runs from corner 0, the right side up from corner 1,
  // the top back from corner 2, the left side down from corner 3.
  std::vector<Eigen::Vector2d> bottom, right, top, left;
  for(std::size_t i = 0; i <= a; ++i) bottom.push_back(uv(i));
  for(std::size_t k = 0; k <= b; ++k) right.push_back(uv(a + k));
  for(std::size_t i = 0; i <= a; ++i) top.push_back(uv(2 * a + b - i));
  for(std::size_t k = 0; k <= b; ++k) left.push_back(uv((2 * a + 2 * b - k) % (2 * a + 2 * b)));
  const std::vector<Eigen::Vector2d> grid = transfinite_interpolation(bottom, right, top, left);
  const auto at = [a](std::size_t i, std::size_t k) { return k * (a + 1) + i; };
  double area = 0; // the loop's turn
  for(std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d p = uv(i), q = uv(i + 1);
    area += p.x() * q.y() - q.x() * p.y();
  }
  const bool turned = area < 0;
  std::vector<std::array<std::size_t, 4>> quads;
  for(std::size_t k = 0; k < b; ++k)
    for(std::size_t i = 0; i < a; ++i)
    {
      std::array<std::size_t, 4> q{at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1)};
      if(turned) std::swap(q[1], q[3]);
      const auto x = [&](int c) { return Point_2(grid[q[c]].x(), grid[q[c]].y()); };
      if(!(quad_scaled_jacobian_in_uv(x(0), x(1), x(2), x(3)) > 0)) return false;
      quads.push_back(q);
    }
  // Grid node -> mesh vertex: the loop's nodes keep their loop order (vertex j is loop node j).
  std::vector<std::size_t> loop_node(grid.size(), std::size_t(-1));
  for(std::size_t i = 0; i <= a; ++i)
  {
    loop_node[at(i, 0)] = (corners[0] + i) % n;
    loop_node[at(i, b)] = (corners[0] + 2 * a + b - i) % n;
  }
  for(std::size_t k = 0; k <= b; ++k)
  {
    loop_node[at(a, k)] = (corners[0] + a + k) % n;
    loop_node[at(0, k)] = (corners[0] + (2 * a + 2 * b - k) % (2 * a + 2 * b)) % n;
  }
  typedef typename Surface_mesh<Point_3>::Vertex_index Vertex_index;
  mesh.clear();
  auto uv_map = mesh.template add_property_map<Vertex_index, Point_2>(uv_property).first;
  std::vector<Vertex_index> vertex(grid.size());
  for(std::size_t j = 0; j < n; ++j) uv_map[mesh.add_vertex(cap.point(loop[j]))] = loop[j];
  for(std::size_t g = 0; g < grid.size(); ++g)
  {
    if(loop_node[g] != std::size_t(-1))
    {
      vertex[g] = Vertex_index(typename Surface_mesh<Point_3>::size_type(loop_node[g]));
      continue;
    }
    const Point_2 p(grid[g].x(), grid[g].y());
    vertex[g] = mesh.add_vertex(cap.point(p));
    uv_map[vertex[g]] = p;
  }
  for(const auto& q : quads)
    if(mesh.add_face(vertex[q[0]], vertex[q[1]], vertex[q[2]], vertex[q[3]]) == Surface_mesh<Point_3>::null_face())
      uv_quad::quad_mesh_failure("grid of a rectangular cap: internal error, the quadrilaterals are not a manifold surface");
  return true;
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_RECTANGULAR_CAP_GRID_H
