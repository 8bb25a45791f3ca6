// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_PLANAR_REGIONS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_PLANAR_REGIONS_H

// Planar regions of a triangulated boundary, for the faces a CAD kernel would have drawn where
// sharp edges do not show them: a planar cap that meets its side through a tangent fillet, or
// at a shallow angle (the side of a strongly twisted loft leans over the cap). Region growing
// from the largest triangles: a neighbour joins when its normal is within `max_angle` of the
// region's and its vertices lie on the region's plane (refitted as it grows); a region large
// enough, and smaller than the sharp-edge patch it lies in, gets its border marked as sharp.

#include <CGAL/Sweep_mesher_3/internal/Solid/Triangle_geometry.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// Normals within 1 degree, vertices within 1e-4 of the bounding-box diagonal of the region's
// plane: a CAD plane's triangles are coplanar to rounding, a curved face's neighbours turn by
// far more at any triangulation that follows its curvature. The rounding can be a float STL's
// far from the origin: at 1000 sizes away it is 1.5e-5 of the part, and 1e-5 split both
// hexagonal nuts' flat faces (at 1e-4 they mesh up to 10^4 sizes away; no bundled solid moved).
constexpr double planar_region_max_angle = 1.0;
constexpr double planar_region_distance = 1e-4;
// Regions under this fraction of the surface's area are not separated (a few coplanar
// triangles of a curved face).
constexpr double planar_region_min_area = 0.01;
// A region whose vertices leave its plane by more than this fraction of the tolerance is a facet
// of a curved face; so is one without a vertex inside it that meets another region across a
// smooth edge at under this angle (in degrees).
constexpr double planar_region_max_rounding = 0.5;
constexpr double planar_region_max_strip_angle = 30.0;

/// Marks as sharp the border edges of the planar regions of `mesh` that are smaller than the
/// patch they lie in (`patch_id`, faces between sharp edges); returns how many were separated.
template <class TriangleMesh, class EdgeIsSharpMap, class FacePatchMap>
std::size_t mark_planar_region_borders(const TriangleMesh& mesh, EdgeIsSharpMap is_sharp, FacePatchMap patch_id,
                                       std::size_t number_of_patches)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const Triangle_geometry<TriangleMesh> triangles(mesh, patch_id, number_of_patches);
  const auto& normal = triangles.normal;
  const auto& area = triangles.area;
  const double tolerance = planar_region_distance * triangles.diagonal;
  const double cos_max = std::cos(planar_region_max_angle * CGAL_PI / 180.);

  std::vector<int> region(triangles.bound(), -1);
  // A facet of a curved face is no plane a designer drew: a cylinder triangulated between its
  // generator lines is a row of strips, each exactly planar, whose triangles all touch its two
  // long borders (a 40 degree sector of a shell had 25 such strips over 1 % of the area each,
  // neighbours within 10 degrees: "a plane parallel to the caps at a third height").
  const auto has_inner_vertex = [&](const std::vector<face_descriptor>& members, int r) {
    for(face_descriptor f : members)
      for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
      {
        bool inner = true;
        for(auto h : halfedges_around_target(halfedge(v, mesh), mesh))
          if(is_border(h, mesh) || region[triangles.index(face(h, mesh))] != r) { inner = false; break; }
        if(inner) return true;
      }
    return false;
  };
  int regions = 0;
  // the regions large enough, not the whole face and flat to rounding, with their triangles
  std::vector<std::pair<int, std::vector<face_descriptor>>> candidates;
  for(face_descriptor seed : triangles.faces_by_area)
  {
    const std::size_t s = triangles.index(seed);
    if(region[s] >= 0 || normal[s].squaredNorm() == 0) continue;
    const int r = regions++;
    // The plane is refitted as the region grows (area-weighted normal and centroid): the seed's
    // own normal, rounded with its vertices, tilts by noise / its size, which carried across a
    // whole face leaves its far end off the plane.
    Eigen::Vector3d normal_sum = area[s] * normal[s], centroid_sum = area[s] * triangles.centroid(s);
    Eigen::Vector3d n = normal[s], origin = triangles.centroid(s);
    const auto off_plane = [&](std::size_t i) {
      double farthest = 0;
      for(const Eigen::Vector3d& p : triangles.corners[i]) farthest = (std::max)(farthest, std::abs((p - origin).dot(n)));
      return farthest;
    };
    std::vector<face_descriptor> members = {seed}, stack = {seed};
    region[s] = r;
    double region_area = area[s];
    while(!stack.empty())
    {
      const face_descriptor f = stack.back();
      stack.pop_back();
      for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
      {
        if(get(is_sharp, edge(h, mesh))) continue;
        const face_descriptor g = face(opposite(h, mesh), mesh);
        const std::size_t j = triangles.index(g);
        if(region[j] >= 0 || normal[j].dot(n) < cos_max || off_plane(j) > tolerance) continue;
        region[j] = r;
        region_area += area[j];
        normal_sum += area[j] * normal[j];
        centroid_sum += area[j] * triangles.centroid(j);
        n = normal_sum.normalized();
        origin = centroid_sum / region_area;
        members.push_back(g);
        stack.push_back(g);
      }
    }
    const double whole = triangles.patch_area[get(patch_id, seed)];
    if(region_area < planar_region_min_area * triangles.total_area || region_area >= whole * (1 - 1e-9)) continue;
    // A facet of a large curved face grows until its far vertices reach the tolerance or its
    // normals turn by the angle: its vertices leave the plane by a good part of the tolerance
    // (the strips of a finely meshed shell of radius 1.8: 0.98 to 1.43 of it); a CAD plane's
    // only by the rounding (bundled parts as float STL 1000 sizes away: at most 0.23).
    double farthest = 0;
    for(face_descriptor f : members) farthest = (std::max)(farthest, off_plane(triangles.index(f)));
    if(farthest > planar_region_max_rounding * tolerance) continue;
    candidates.push_back({r, std::move(members)});
  }
  // A strip of a curved face (no vertex inside it) meets the next strip across a smooth edge at
  // the facet angle; a plane triangulated without inner vertices (a box face of two triangles at
  // --sharp-angle 100) meets its neighbours at a crease.
  const double cos_strip = std::cos(planar_region_max_strip_angle * CGAL_PI / 180.);
  std::size_t separated = 0;
  for(const auto& [r, members] : candidates)
  {
    if(!has_inner_vertex(members, r))
    {
      bool between_strips = false;
      for(face_descriptor f : members)
        for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
        {
          const std::size_t i = triangles.index(f), j = triangles.index(face(opposite(h, mesh), mesh));
          between_strips = between_strips ||
                           (region[j] != r && !get(is_sharp, edge(h, mesh)) && normal[i].dot(normal[j]) > cos_strip);
        }
      if(between_strips) continue;
    }
    ++separated;
    for(face_descriptor f : members)
      for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
        if(region[triangles.index(face(opposite(h, mesh), mesh))] != r) put(is_sharp, edge(h, mesh), true);
  }
  return separated;
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_PLANAR_REGIONS_H
