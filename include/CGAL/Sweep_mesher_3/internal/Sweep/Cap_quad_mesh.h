// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_CAP_QUAD_MESH_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_CAP_QUAD_MESH_H

#include <CGAL/license/Sweep_mesher_3.h>

// Step 1 output, as the later stages read it: the source cap's quadrilaterals with the
// parametric and physical coordinates of every node, and its boundary loops in order.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Coordinates.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <array>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3CapMeshing
/// A quadrilateral cap mesh in flat arrays: node `i` has parameter `uv[i]` and point
/// `points[i]`; each boundary loop lists node indices in the order of the mesh's border
/// halfedges (outer loop and one loop per hole).
struct Cap_quad_mesh
{
  std::vector<Eigen::Vector2d> uv;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<std::size_t, 4>> quads;
  std::vector<std::vector<std::size_t>> boundary_loops;

  std::size_t number_of_nodes() const { return points.size(); }
  std::size_t number_of_boundary_nodes() const
  {
    std::size_t n = 0;
    for(const auto& loop : boundary_loops) n += loop.size();
    return n;
  }
};

/// \ingroup PkgSweepMesher3CapMeshing
/// Reads an all-quadrilateral `FaceGraph` (for instance a `CGAL::Surface_mesh`) with a vertex
/// point map and a vertex uv map (`Point_2` values) into a `Cap_quad_mesh`.
///
/// \throws Sweep_error with `INVALID_SOURCE_MESH` when the mesh is empty, has a face that is
/// not a quadrilateral, an isolated vertex, a non-finite coordinate, or no border.
template <class FaceGraph, class VertexPointMap, class VertexUVMap, class Traits>
Cap_quad_mesh make_cap_quad_mesh(const FaceGraph& graph, VertexPointMap point_map, VertexUVMap uv_map,
                                 const Traits& traits)
{
  typedef typename boost::graph_traits<FaceGraph>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<FaceGraph>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<FaceGraph>::face_descriptor face_descriptor;

  const auto fail = [](const std::string& what) {
    throw Sweep_error(Error_code::INVALID_SOURCE_MESH, "invalid source cap mesh: " + what);
  };

  Cap_quad_mesh cap;
  // Our own dense numbering: the graph's native indices may have gaps.
  std::map<vertex_descriptor, std::size_t> node_of;
  const auto vertex_id = [&](vertex_descriptor v) { return node_of.at(v); };
  std::size_t n = 0;
  for(vertex_descriptor v : vertices(graph))
  {
    node_of.emplace(v, n);
    cap.points.push_back(internal::to_eigen(get(point_map, v), traits));
    cap.uv.push_back(internal::to_eigen(get(uv_map, v), traits));
    if(!internal::is_finite(cap.points.back()) || !cap.uv.back().allFinite())
    {
      std::ostringstream msg;
      msg << "vertex " << n << " has a non-finite coordinate";
      fail(msg.str());
    }
    if(halfedge(v, graph) == boost::graph_traits<FaceGraph>::null_halfedge())
    {
      std::ostringstream msg;
      msg << "vertex " << n << " is isolated";
      fail(msg.str());
    }
    ++n;
  }
  if(n == 0 || faces(graph).empty()) fail("it has no face");

  std::size_t face_number = 0;
  for(face_descriptor f : faces(graph))
  {
    std::array<std::size_t, 4> quad;
    std::size_t degree = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, graph), graph))
    {
      if(degree < 4) quad[degree] = vertex_id(v);
      ++degree;
    }
    if(degree != 4)
    {
      std::ostringstream msg;
      msg << "face " << face_number << " has " << degree
          << " vertices; the source cap mesh must be all-quadrilateral";
      fail(msg.str());
    }
    cap.quads.push_back(quad);
    ++face_number;
  }

  // Border loops: follow next() along border halfedges, each loop once.
  std::set<halfedge_descriptor> visited;
  for(halfedge_descriptor h : halfedges(graph))
  {
    if(!is_border(h, graph) || visited.count(h)) continue;
    std::vector<std::size_t> loop;
    halfedge_descriptor g = h;
    do
    {
      visited.insert(g);
      loop.push_back(vertex_id(target(g, graph)));
      g = next(g, graph);
    } while(g != h);
    cap.boundary_loops.push_back(std::move(loop));
  }
  if(cap.boundary_loops.empty()) fail("it has no border: a cap must be a disc, possibly with holes");
  return cap;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_CAP_QUAD_MESH_H
