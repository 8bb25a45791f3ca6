// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_STRUCTURED_CAP_MESHES_H
#define CGAL_SWEEP_MESHER_3_STRUCTURED_CAP_MESHES_H

#include <CGAL/license/Sweep_mesher_3.h>

// Step 1 for analytic caps: structured quadrilateral meshes of the unit disc (an O-grid) and of
// an annulus (a polar grid) in parameter space, lifted by the cap's phi. Unstructured meshing of
// general caps is a separate stage.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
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

namespace internal {

// Points of the ellipse (A cos a, B sin a) for angles a in [a0, a1], spaced by equal arc length.
inline std::vector<std::array<double, 2>>
ellipse_arc_by_arc_length(double A, double B, double a0, double a1, std::size_t intervals)
{
  const std::size_t samples = 64 * intervals;
  std::vector<double> angle(samples + 1), length(samples + 1, 0.);
  for(std::size_t i = 0; i <= samples; ++i) angle[i] = a0 + (a1 - a0) * double(i) / double(samples);
  for(std::size_t i = 1; i <= samples; ++i)
    length[i] = length[i - 1] + std::hypot(A * (std::cos(angle[i]) - std::cos(angle[i - 1])),
                                           B * (std::sin(angle[i]) - std::sin(angle[i - 1])));
  std::vector<std::array<double, 2>> points;
  std::size_t i = 0;
  for(std::size_t k = 0; k <= intervals; ++k)
  {
    const double wanted = length.back() * double(k) / double(intervals);
    while(i + 1 < samples && length[i + 1] < wanted) ++i;
    const double w = length[i + 1] > length[i] ? (wanted - length[i]) / (length[i + 1] - length[i]) : 0.;
    const double a = k == intervals ? a1 : (1 - w) * angle[i] + w * angle[i + 1];
    points.push_back({A * std::cos(a), B * std::sin(a)});
  }
  return points;
}

} // namespace internal

/// \ingroup PkgSweepMesher3CapMeshing
/// Fills `mesh` with an O-grid quadrilateral mesh of the ellipse
/// \f$ (u/A)^2 + (v/B)^2 \le 1 \f$ of the cap's parameter space, lifted by `cap.point()`:
/// a central `nu x nv` rectangular block inscribed in the ellipse scaled by `block_scale`, its
/// corners where the block's cells are square, and `radial_layers` rings joining it to the ellipse. The `2 (nu + nv)` boundary nodes are
/// spaced by arc length on the four arcs cut by the rays through the block's corners,
/// counterclockwise from the ray through corner `(+, -)`. Quads are counterclockwise in uv.
/// The parameters are stored in the vertex property `uv_property` (type `Point_2`).
///
/// Choose `A`, `B` so that the map from uv to the cap is close to a similarity: the O-grid is
/// made for the parameter space, and a stretched parameterization stretches its cells.
///
/// \sa `make_disc_o_grid()`, `make_annulus_polar_grid()`, `make_cap_quad_mesh()`
template <class Point_3, class CapSurface, class Traits>
void make_ellipse_o_grid(Surface_mesh<Point_3>& mesh, const CapSurface& cap, double A, double B,
                         std::size_t nu, std::size_t nv, std::size_t radial_layers, double block_scale,
                         const Traits& traits, const std::string& uv_property = "v:uv")
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex_index;
  if(nu < 1 || nv < 1 || radial_layers < 1 || !(A > 0) || !(B > 0) || !(block_scale > 0) || !(block_scale < 1))
    throw Sweep_error(Error_code::INVALID_SOURCE_MESH,
                      "an O-grid needs nu, nv, radial_layers >= 1, A, B > 0 and 0 < block_scale < 1");
  mesh.clear();
  auto uv_map = mesh.template add_property_map<Vertex_index, typename Traits::Point_2>(uv_property).first;
  // The block [-hu, hu] x [-hv, hv]: its corner on the scaled ellipse, cells hu/nu = hv/nv.
  const double corner = std::atan2(A * double(nv), B * double(nu));
  const double hu = block_scale * A * std::cos(corner), hv = block_scale * B * std::sin(corner);

  std::vector<Vertex_index> block((nu + 1) * (nv + 1));
  for(std::size_t j = 0; j <= nv; ++j)
    for(std::size_t i = 0; i <= nu; ++i)
      block[j * (nu + 1) + i] = internal::add_cap_vertex(mesh, uv_map, cap, hu * (2. * i / nu - 1.),
                                                         hv * (2. * j / nv - 1.), traits);
  for(std::size_t j = 0; j < nv; ++j)
    for(std::size_t i = 0; i < nu; ++i)
      mesh.add_face(block[j * (nu + 1) + i], block[j * (nu + 1) + i + 1], block[(j + 1) * (nu + 1) + i + 1],
                    block[(j + 1) * (nu + 1) + i]);

  // Block perimeter and ellipse nodes, counterclockwise from the corner (hu, -hv).
  const double pi = std::acos(-1.);
  const std::array<double, 5> arc_ends = {-corner, corner, pi - corner, pi + corner, 2 * pi - corner};
  const std::array<std::size_t, 4> arc_intervals = {nv, nu, nv, nu};
  std::vector<Vertex_index> ring;
  std::vector<std::array<double, 2>> ring_uv, ellipse_uv;
  for(std::size_t side = 0; side < 4; ++side)
  {
    const std::size_t count = arc_intervals[side];
    const auto arc = internal::ellipse_arc_by_arc_length(A, B, arc_ends[side], arc_ends[side + 1], count);
    for(std::size_t q = 0; q < count; ++q)
    {
      std::size_t i, j;
      if(side == 0) { i = nu; j = q; }
      else if(side == 1) { i = nu - q; j = nv; }
      else if(side == 2) { i = 0; j = nv - q; }
      else { i = q; j = 0; }
      ring.push_back(block[j * (nu + 1) + i]);
      ring_uv.push_back({hu * (2. * i / nu - 1.), hv * (2. * j / nv - 1.)});
      ellipse_uv.push_back(arc[q]);
    }
  }
  const std::size_t perimeter = ring.size();
  for(std::size_t layer = 1; layer <= radial_layers; ++layer)
  {
    const double t = double(layer) / double(radial_layers);
    std::vector<Vertex_index> next(perimeter);
    for(std::size_t p = 0; p < perimeter; ++p)
    {
      const double u = layer == radial_layers ? ellipse_uv[p][0] : (1 - t) * ring_uv[p][0] + t * ellipse_uv[p][0];
      const double v = layer == radial_layers ? ellipse_uv[p][1] : (1 - t) * ring_uv[p][1] + t * ellipse_uv[p][1];
      next[p] = internal::add_cap_vertex(mesh, uv_map, cap, u, v, traits);
    }
    for(std::size_t p = 0; p < perimeter; ++p)
      mesh.add_face(ring[p], next[p], next[(p + 1) % perimeter], ring[(p + 1) % perimeter]);
    ring.swap(next);
  }
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The O-grid of the unit disc: `make_ellipse_o_grid()` with `A = B = 1`, an `n x n` block of
/// half side 0.45 and `4n` boundary nodes at angles \f$ -\pi/4 + 2\pi p / (4n) \f$.
///
/// \sa `make_ellipse_o_grid()`
template <class Point_3, class CapSurface, class Traits>
void make_disc_o_grid(Surface_mesh<Point_3>& mesh, const CapSurface& cap, std::size_t n,
                      std::size_t radial_layers, const Traits& traits, const std::string& uv_property = "v:uv")
{
  make_ellipse_o_grid(mesh, cap, 1., 1., n, n, radial_layers, 0.45 * std::sqrt(2.), traits, uv_property);
}

/// \ingroup PkgSweepMesher3CapMeshing
/// Fills `mesh` with a polar grid of the annulus `inner_radius <= |uv| <= outer_radius` of the
/// cap's parameter space: `angular` nodes per circle, starting at angle 0, and `radial` layers.
/// Quads are counterclockwise in uv.
///
/// \sa `make_ellipse_o_grid()`, `make_cap_quad_mesh()`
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
