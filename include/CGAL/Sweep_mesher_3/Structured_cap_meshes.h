// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_STRUCTURED_CAP_MESHES_H
#define CGAL_SWEEP_MESHER_3_STRUCTURED_CAP_MESHES_H

// Step 1 for analytic caps: structured quadrilateral meshes of the unit disc (an O-grid) and of
// an annulus (a polar grid) in parameter space, lifted by the cap's phi. Unstructured meshing of
// general caps is a separate stage.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

namespace internal {

template <class SurfaceMesh, class CapSurface, class Traits>
typename SurfaceMesh::Vertex_index
add_cap_vertex(SurfaceMesh& mesh, typename SurfaceMesh::template Property_map<typename SurfaceMesh::Vertex_index,
                                                                           typename Traits::Point_2>& uv_map,
               const CapSurface& cap, double u, double v, const Traits& traits)
{
  typedef typename Traits::FT FT;
  const typename Traits::Point_2 uv = traits.construct_point_2_object()(FT(u), FT(v));
  const auto vertex = mesh.add_vertex(cap.point(uv));
  uv_map[vertex] = uv;
  return vertex;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Ref
/// Fills `mesh` with an O-grid quadrilateral mesh of the unit disc of the cap's parameter space:
/// an `n x n` central square block and `radial_layers` rings joining it to the circle, lifted by
/// `cap.point()`. The `4n` boundary nodes lie on the unit circle at angles
/// \f$ -\pi/4 + 2\pi p / (4n) \f$, counterclockwise. Quads are counterclockwise in uv.
/// The parameters are stored in the vertex property `uv_property` (type `Point_2`).
template <class Point_3, class CapSurface, class Traits>
void make_disc_o_grid(Surface_mesh<Point_3>& mesh, const CapSurface& cap, std::size_t n,
                      std::size_t radial_layers, const Traits& traits, const std::string& uv_property = "v:uv")
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex_index;
  if(n < 1 || radial_layers < 1)
    throw Sweep_error(Error_code::INVALID_SOURCE_MESH, "an O-grid needs n >= 1 and radial_layers >= 1");
  mesh.clear();
  auto uv_map = mesh.template add_property_map<Vertex_index, typename Traits::Point_2>(uv_property).first;
  const double half_side = 0.45; // central square [-a, a]^2: its corner at radius 0.64
  const double pi = std::acos(-1.);

  std::vector<Vertex_index> square((n + 1) * (n + 1));
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i)
      square[j * (n + 1) + i] = internal::add_cap_vertex(mesh, uv_map, cap, half_side * (2. * i / n - 1.),
                                                         half_side * (2. * j / n - 1.), traits);
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
      mesh.add_face(square[j * (n + 1) + i], square[j * (n + 1) + i + 1], square[(j + 1) * (n + 1) + i + 1],
                    square[(j + 1) * (n + 1) + i]);

  // Square perimeter, counterclockwise from the corner (a, -a).
  const std::size_t perimeter = 4 * n;
  std::vector<Vertex_index> ring(perimeter);
  std::vector<std::array<double, 2>> ring_uv(perimeter);
  for(std::size_t p = 0; p < perimeter; ++p)
  {
    std::size_t i, j;
    if(p < n) { i = n; j = p; }
    else if(p < 2 * n) { i = 2 * n - p; j = n; }
    else if(p < 3 * n) { i = 0; j = 3 * n - p; }
    else { i = p - 3 * n; j = 0; }
    ring[p] = square[j * (n + 1) + i];
    ring_uv[p] = {half_side * (2. * i / n - 1.), half_side * (2. * j / n - 1.)};
  }
  for(std::size_t layer = 1; layer <= radial_layers; ++layer)
  {
    const double t = double(layer) / double(radial_layers);
    std::vector<Vertex_index> next(perimeter);
    for(std::size_t p = 0; p < perimeter; ++p)
    {
      const double angle = -pi / 4 + 2 * pi * double(p) / double(perimeter);
      const double u = layer == radial_layers ? std::cos(angle) : (1 - t) * ring_uv[p][0] + t * std::cos(angle);
      const double v = layer == radial_layers ? std::sin(angle) : (1 - t) * ring_uv[p][1] + t * std::sin(angle);
      next[p] = internal::add_cap_vertex(mesh, uv_map, cap, u, v, traits);
    }
    for(std::size_t p = 0; p < perimeter; ++p)
      mesh.add_face(ring[p], next[p], next[(p + 1) % perimeter], ring[(p + 1) % perimeter]);
    ring.swap(next);
  }
}

/// \ingroup PkgSweepMesher3Ref
/// Fills `mesh` with a polar grid of the annulus `inner_radius <= |uv| <= outer_radius` of the
/// cap's parameter space: `angular` nodes per circle, starting at angle 0, and `radial` layers.
/// Quads are counterclockwise in uv.
template <class Point_3, class CapSurface, class Traits>
void make_annulus_polar_grid(Surface_mesh<Point_3>& mesh, const CapSurface& cap, double inner_radius,
                             double outer_radius, std::size_t angular, std::size_t radial, const Traits& traits,
                             const std::string& uv_property = "v:uv")
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex_index;
  if(angular < 3 || radial < 1 || !(inner_radius > 0) || !(outer_radius > inner_radius))
    throw Sweep_error(Error_code::INVALID_SOURCE_MESH,
                      "a polar annulus grid needs angular >= 3, radial >= 1 and 0 < inner_radius < outer_radius");
  mesh.clear();
  auto uv_map = mesh.template add_property_map<Vertex_index, typename Traits::Point_2>(uv_property).first;
  const double pi = std::acos(-1.);
  std::vector<Vertex_index> grid((radial + 1) * angular);
  for(std::size_t r = 0; r <= radial; ++r)
  {
    const double radius = inner_radius + (outer_radius - inner_radius) * double(r) / double(radial);
    for(std::size_t a = 0; a < angular; ++a)
    {
      const double angle = 2 * pi * double(a) / double(angular);
      grid[r * angular + a] = internal::add_cap_vertex(mesh, uv_map, cap, radius * std::cos(angle),
                                                       radius * std::sin(angle), traits);
    }
  }
  for(std::size_t r = 0; r < radial; ++r)
    for(std::size_t a = 0; a < angular; ++a)
      mesh.add_face(grid[r * angular + a], grid[(r + 1) * angular + a], grid[(r + 1) * angular + (a + 1) % angular],
                    grid[r * angular + (a + 1) % angular]);
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_STRUCTURED_CAP_MESHES_H
