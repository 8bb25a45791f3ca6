// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_HEXAHEDRA_FROM_LAYERS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_HEXAHEDRA_FROM_LAYERS_H

#include <CGAL/license/Sweep_mesher_3.h>

// The last step of section 2.4: hexahedra join corresponding quadrilaterals of consecutive
// layers, oriented so that every valid element has a positive Jacobian.

#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/internal/Coordinates.h>

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

namespace internal {

// Sum over the source quads of the corner triple products towards layer 1: positive when the
// quads' right-hand normals point along the sweep.
template <class Point_3, class Traits>
double sweep_orientation_of_quads(const Cap_quad_mesh& cap, const std::vector<Point_3>& layer_points,
                                  const Traits& traits)
{
  const std::size_t N = cap.number_of_nodes();
  double sum = 0;
  for(const auto& q : cap.quads)
    for(int c = 0; c < 4; ++c)
    {
      const Eigen::Vector3d p = to_eigen(layer_points[q[c]], traits);
      const Eigen::Vector3d next = to_eigen(layer_points[q[(c + 1) % 4]], traits) - p;
      const Eigen::Vector3d previous = to_eigen(layer_points[q[(c + 3) % 4]], traits) - p;
      const Eigen::Vector3d up = to_eigen(layer_points[N + q[c]], traits) - p;
      sum += next.cross(previous).dot(up);
    }
  return sum;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Builds the hexahedra and the tagged boundary quadrilaterals of a swept mesh whose points are
/// already in `mesh.points()`, layer by layer (node `i` of layer `k` at `k * N + i`).
///
/// `side_patch_of_edge[l][j]` is the linking side holding boundary edge `j` of loop `l`, from
/// node `cap.boundary_loops[l][j]` to the next node of the loop.
///
/// The cell orientation is chosen once for the whole mesh, from the direction of the sweep, so
/// that a reversed source mesh still gives positive Jacobians while a genuinely folded element
/// stays visible as inverted.
/// \returns `true` when the source quads had to be reversed.
/// \pre `mesh.points().size() == (intervals + 1) * cap.number_of_nodes()`
///
/// \sa `compute_layers()`
template <class Point_3, class Traits>
bool assemble_hexahedra(const Cap_quad_mesh& cap, std::size_t intervals,
                        const std::vector<std::vector<std::size_t>>& side_patch_of_edge,
                        Hexahedral_mesh_3<Point_3>& mesh, const Traits& traits)
{
  typedef typename Hexahedral_mesh_3<Point_3>::Index Index;
  const std::size_t F = cap.quads.size(), m = intervals;
  const Index N = Index(cap.number_of_nodes());
  CGAL_precondition(mesh.points().size() == (m + 1) * N);
  internal::check_number_of_vertices_fits<Hexahedral_mesh_3<Point_3>>(mesh.points().size());

  const bool reversed = internal::sweep_orientation_of_quads(cap, mesh.points(), traits) < 0;
  std::vector<std::array<Index, 4>> bottoms(F);
  for(std::size_t f = 0; f < F; ++f)
    for(int c = 0; c < 4; ++c) bottoms[f][c] = Index(cap.quads[f][c]);
  if(reversed)
    for(auto& q : bottoms) std::swap(q[1], q[3]);

  auto& cells = mesh.hexahedra();
  cells.clear();
  cells.reserve(m * F);
  for(std::size_t k = 0; k < m; ++k)
    for(const auto& q : bottoms)
    {
      const Index lo = Index(k * N), hi = Index((k + 1) * N);
      cells.push_back({lo + q[0], lo + q[1], lo + q[2], lo + q[3], hi + q[0], hi + q[1], hi + q[2], hi + q[3]});
    }

  auto& faces = mesh.boundary_quads();
  faces.clear();
  faces.reserve(2 * F + m * cap.number_of_boundary_nodes()); // both caps, one side face per boundary edge and layer
  for(std::size_t f = 0; f < F; ++f)
  {
    const auto& q = bottoms[f];
    faces.push_back({{q[0], q[3], q[2], q[1]}, Boundary_tag::SOURCE_CAP, 0, f});
  }
  for(std::size_t f = 0; f < F; ++f)
  {
    const auto& q = bottoms[f];
    const Index top = Index(m * N);
    faces.push_back({{top + q[0], top + q[1], top + q[2], top + q[3]}, Boundary_tag::TARGET_CAP, 0, (m - 1) * F + f});
  }

  // Each boundary edge, as a consecutive pair (a, b) of its cell's bottom, gives the outward
  // side faces (a_k, b_k, b_k+1, a_k+1).
  std::unordered_map<std::uint64_t, std::size_t> patch_of_directed_edge;
  const auto key = [N](std::size_t a, std::size_t b) { return std::uint64_t(a) * N + b; };
  for(std::size_t l = 0; l < cap.boundary_loops.size(); ++l)
  {
    const auto& loop = cap.boundary_loops[l];
    for(std::size_t j = 0; j < loop.size(); ++j)
    {
      const std::size_t a = loop[j], b = loop[(j + 1) % loop.size()];
      // Border halfedges run opposite to the face's own order.
      patch_of_directed_edge[reversed ? key(a, b) : key(b, a)] = side_patch_of_edge[l][j];
    }
  }
  for(std::size_t f = 0; f < F; ++f)
  {
    const auto& q = bottoms[f];
    for(int c = 0; c < 4; ++c)
    {
      const auto found = patch_of_directed_edge.find(key(q[c], q[(c + 1) % 4]));
      if(found == patch_of_directed_edge.end()) continue;
      for(std::size_t k = 0; k < m; ++k)
      {
        const Index lo = Index(k * N), hi = Index((k + 1) * N);
        const Index a = q[c], b = q[(c + 1) % 4];
        faces.push_back({{lo + a, lo + b, hi + b, hi + a}, Boundary_tag::LINKING_SIDE, found->second, k * F + f});
      }
    }
  }
  return reversed;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_HEXAHEDRA_FROM_LAYERS_H
