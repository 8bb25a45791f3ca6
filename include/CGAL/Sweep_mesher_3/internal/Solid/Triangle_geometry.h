// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_GEOMETRY_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_GEOMETRY_H

// What the region growers (Planar_regions.h, Cylindrical_regions.h) start from: each triangle's
// corners, unit normal and area by face index, the area of each patch between sharp edges and of
// the whole surface, its bounding-box diagonal, and the triangles by decreasing area (the order
// in which they seed regions).

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

template <class TriangleMesh>
struct Triangle_geometry
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type Face_index_map;

  Face_index_map face_index;
  std::vector<face_descriptor> faces_by_area; // largest first
  // by face index; the corners in the order source(h), target(h), target(next(h)) of halfedge(f)
  std::vector<std::array<Eigen::Vector3d, 3>> corners;
  std::vector<Eigen::Vector3d> normal; // zero for a degenerate triangle
  std::vector<double> area;
  std::vector<double> patch_area; // by patch id
  double total_area = 0;
  double diagonal = 0;

  template <class FacePatchMap>
  Triangle_geometry(const TriangleMesh& mesh, FacePatchMap patch_id, std::size_t number_of_patches)
    : face_index(CGAL::get_initialized_face_index_map(mesh)),
      faces_by_area(faces(mesh).begin(), faces(mesh).end()),
      patch_area(number_of_patches, 0.)
  {
    const auto vpm = get(CGAL::vertex_point, mesh);
    const auto point = [&](auto v) {
      const auto& p = get(vpm, v);
      return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    };
    std::size_t bound = 0;
    for(face_descriptor f : faces_by_area) bound = (std::max)(bound, std::size_t(get(face_index, f)) + 1);
    corners.resize(bound);
    normal.assign(bound, Eigen::Vector3d::Zero());
    area.assign(bound, 0.);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
    for(face_descriptor f : faces_by_area)
    {
      const auto h = halfedge(f, mesh);
      const std::size_t i = get(face_index, f);
      corners[i] = {point(source(h, mesh)), point(target(h, mesh)), point(target(next(h, mesh), mesh))};
      const Eigen::Vector3d n = (corners[i][1] - corners[i][0]).cross(corners[i][2] - corners[i][0]);
      area[i] = 0.5 * n.norm();
      if(n.norm() > 0) normal[i] = n.normalized();
      patch_area[get(patch_id, f)] += area[i];
      total_area += area[i];
      for(const Eigen::Vector3d& p : corners[i]) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    }
    diagonal = (hi - lo).norm();
    std::sort(faces_by_area.begin(), faces_by_area.end(),
              [&](face_descriptor f, face_descriptor g) { return area[get(face_index, f)] > area[get(face_index, g)]; });
  }

  std::size_t index(face_descriptor f) const { return get(face_index, f); }
  Eigen::Vector3d centroid(std::size_t i) const { return (corners[i][0] + corners[i][1] + corners[i][2]) / 3; }
  std::size_t bound() const { return area.size(); }
};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_GEOMETRY_H
