// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_DISCRETIZED_CURVE_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_DISCRETIZED_CURVE_H

// Curves of a solid's edges (the loops and linking edges of a sweep) split into nodes, and the
// nodes' parameters in any piecewise-linear parameterization of a face.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// The vertices of a chain of halfedges: source of the first, then every target.
template <class Mesh, class Chain>
std::vector<typename Mesh::Vertex_index> vertices_of_chain(const Mesh& mesh, const Chain& chain)
{
  std::vector<typename Mesh::Vertex_index> vertices;
  if(chain.empty()) return vertices;
  vertices.push_back(mesh.source(chain.front()));
  for(auto h : chain) vertices.push_back(mesh.target(h));
  return vertices;
}

template <class Mesh>
std::vector<Eigen::Vector3d> polyline_of(const Mesh& mesh, const std::vector<typename Mesh::Vertex_index>& vertices)
{
  std::vector<Eigen::Vector3d> points;
  for(auto v : vertices)
  {
    const auto& p = mesh.point(v);
    points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return points;
}

inline double polyline_length(const std::vector<Eigen::Vector3d>& p) { return cumulative_arc_lengths(p).back(); }

// A curve of the solid's edges, split into nodes; the parameter of each node in any
// piecewise-linear parameterization follows from its vertices' parameters.
template <class Mesh>
struct Discretized_curve
{
  typedef typename Mesh::Vertex_index Vertex_index;
  std::vector<Vertex_index> vertices;
  std::vector<Polyline_position> nodes;

  template <class Point_2, class UvOfVertex>
  std::vector<Point_2> parameters(UvOfVertex uv_of) const
  {
    std::vector<Point_2> uv;
    for(const Polyline_position& p : nodes)
    {
      const Point_2 a = uv_of(vertices[p.segment], p.segment), b = uv_of(vertices[p.segment + 1], p.segment + 1);
      uv.emplace_back((1 - p.t) * a.x() + p.t * b.x(), (1 - p.t) * a.y() + p.t * b.y());
    }
    return uv;
  }
};

template <class Mesh>
Discretized_curve<Mesh> discretize(const Mesh& mesh, std::vector<typename Mesh::Vertex_index> vertices,
                                   std::size_t intervals)
{
  Discretized_curve<Mesh> curve;
  curve.nodes = split_polyline_by_arc_length(polyline_of(mesh, vertices), intervals);
  curve.vertices = std::move(vertices);
  return curve;
}

// The same with nodes graded by an element size field.
template <class Mesh, class SizeField>
Discretized_curve<Mesh> discretize(const Mesh& mesh, std::vector<typename Mesh::Vertex_index> vertices,
                                   std::size_t intervals, const SizeField& size)
{
  Discretized_curve<Mesh> curve;
  curve.nodes = split_polyline_by_element_size(polyline_of(mesh, vertices), intervals, size);
  curve.vertices = std::move(vertices);
  return curve;
}

// The same with nodes at equal steps of the climb along `height` (a unit vector): a linking
// edge between caps on parallel planes that rounds a fillet keeps its nodes at the heights of a
// straight one's. By arc length when the curve does not climb.
template <class Mesh>
Discretized_curve<Mesh> discretize_by_height(const Mesh& mesh, std::vector<typename Mesh::Vertex_index> vertices,
                                             std::size_t intervals, const Eigen::Vector3d& height)
{
  const std::vector<Eigen::Vector3d> polyline = polyline_of(mesh, vertices);
  const std::vector<double> climb = cumulative_climb(polyline, height);
  if(polyline.size() < 2 || !(climb.back() > 0)) return discretize(mesh, std::move(vertices), intervals);
  Discretized_curve<Mesh> curve;
  for(std::size_t k = 0; k <= intervals; ++k)
    curve.nodes.push_back(position_at_arc_length_fraction(climb, double(k) / double(intervals)));
  curve.nodes.front() = Polyline_position{0, 0.};
  curve.nodes.back() = Polyline_position{polyline.size() - 2, 1.};
  curve.vertices = std::move(vertices);
  return curve;
}

// Nodes of `vertices` at the arc-length fractions of the nodes of `model` (another curve).
template <class Mesh>
Discretized_curve<Mesh> discretize_like(const Mesh& mesh, std::vector<typename Mesh::Vertex_index> vertices,
                                        const Discretized_curve<Mesh>& model)
{
  const std::vector<Eigen::Vector3d> model_polyline = polyline_of(mesh, model.vertices);
  const std::vector<double> model_length = cumulative_arc_lengths(model_polyline);
  const std::vector<double> length = cumulative_arc_lengths(polyline_of(mesh, vertices));
  Discretized_curve<Mesh> curve;
  for(const Polyline_position& p : model.nodes)
  {
    const double at = arc_length_at(model_length, p);
    curve.nodes.push_back(position_at_arc_length_fraction(length, at / model_length.back()));
  }
  curve.nodes.front() = Polyline_position{0, 0.};
  curve.nodes.back() = Polyline_position{vertices.size() - 2, 1.};
  curve.vertices = std::move(vertices);
  return curve;
}
} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_DISCRETIZED_CURVE_H
