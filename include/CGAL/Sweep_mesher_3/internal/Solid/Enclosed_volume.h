// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_ENCLOSED_VOLUME_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_ENCLOSED_VOLUME_H

// The volume a closed triangle mesh encloses, measured about the centre of its box so that a
// part far from the origin keeps its digits. Input: a closed, outward triangle mesh (any
// FaceGraph with a vertex point map). Output: its volume.

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// Six times the signed volume of the tetrahedron (origin, a, b, c).
template <class Point_3>
double six_signed_volume(const Point_3& origin, const Point_3& a, const Point_3& b, const Point_3& c)
{
  return CGAL::to_double(CGAL::scalar_product(a - origin, CGAL::cross_product(b - origin, c - origin)));
}

template <class TriangleMesh>
typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type
box_centre(const TriangleMesh& mesh)
{
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;
  const auto vpm = get(CGAL::vertex_point, mesh);
  Bbox_3 box;
  for(auto v : vertices(mesh)) box += get(vpm, v).bbox();
  return Point_3((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2, (box.zmin() + box.zmax()) / 2);
}

template <class TriangleMesh>
double enclosed_volume(const TriangleMesh& mesh)
{
  const auto vpm = get(CGAL::vertex_point, mesh);
  const auto origin = box_centre(mesh);
  double six = 0;
  for(auto f : faces(mesh))
  {
    const auto h = halfedge(f, mesh);
    six += six_signed_volume(origin, get(vpm, source(h, mesh)), get(vpm, target(h, mesh)),
                             get(vpm, target(next(h, mesh), mesh)));
  }
  return six / 6;
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_ENCLOSED_VOLUME_H
