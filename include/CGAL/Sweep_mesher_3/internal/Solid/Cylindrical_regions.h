// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_CYLINDRICAL_REGIONS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_CYLINDRICAL_REGIONS_H

// Cylindrical regions of a triangulated boundary, for the faces a CAD kernel would have drawn
// where neither sharp edges nor planes show them: a cylindrical cap that meets its sides through
// tangent fillets (a curved cover with rounded edges, swept through its thickness). Region
// growing from the largest triangles, as for the planar regions: a seed whose neighbourhood turns
// about one axis fits a cylinder (axis from the normals, then a least-squares fit of the
// vertices); a neighbour joins when its normal is radial and its vertices lie on the cylinder,
// refitted as the region doubles. A region large enough, and smaller than the patch it lies in,
// gets its border marked as sharp. A fillet meets the cylinder tangentially but on another axis
// or radius: its first vertices leave the cylinder by far more than the tolerance.

#include <CGAL/Sweep_mesher_3/internal/Solid/Triangle_geometry.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// Vertices within 1e-4 of the bounding-box diagonal of the cylinder (a CAD cylinder's
// triangulation has its vertices on it to rounding, as a plane's), normals within 10 degrees of
// radial (a chord triangle's normal tilts off the radial direction by about half the angle it
// spans along the axis' direction and around it).
constexpr double cylindrical_region_distance = 1e-4;
constexpr double cylindrical_region_max_normal_tilt = 10.0;
// Regions under this fraction of the surface's area are not separated.
constexpr double cylindrical_region_min_area = 0.01;
// A seed's neighbourhood: this many triangles; it must turn by this many degrees about one axis
// (a plane turns by none, a sphere about every axis), with a radius under this many diagonals.
constexpr std::size_t cylinder_seed_triangles = 40;
constexpr double cylinder_seed_min_turn = 3.0;
constexpr double cylinder_max_radius = 10.0;

// A cylinder fitted to points by least squares on their distance to it.
struct Fitted_cylinder
{
  Eigen::Vector3d axis, origin; // unit direction, and a point of the axis
  double radius = 0;

  double distance(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - origin;
    return std::abs((d - d.dot(axis) * axis).norm() - radius);
  }
  // The unit vector from the axis to p, at right angles to it.
  Eigen::Vector3d radial(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - origin;
    return (d - d.dot(axis) * axis).normalized();
  }
};

// The axis is the direction the normals turn about: the eigenvector of the smallest eigenvalue
// of sum(a n n^T); none when they do not turn by `min_turn` radians or turn about two axes.
inline std::optional<Eigen::Vector3d> turning_axis(const std::vector<Eigen::Vector3d>& normals,
                                                   const std::vector<double>& weights, double min_turn)
{
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  double total = 0;
  for(std::size_t i = 0; i < normals.size(); ++i)
  {
    m += weights[i] * normals[i] * normals[i].transpose();
    total += weights[i];
  }
  if(!(total > 0)) return std::nullopt;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m / total);
  const Eigen::Vector3d lambda = eigen.eigenvalues(); // increasing
  // normals spread by an angle t about the axis give a middle eigenvalue of about t^2 / 12
  if(lambda(1) < CGAL::square(min_turn) / 12 || lambda(0) > 0.1 * lambda(1)) return std::nullopt;
  return Eigen::Vector3d(eigen.eigenvectors().col(0));
}

// Gauss-Newton on the five parameters (two of the axis' direction, two of its position, the
// radius) from an axis estimate; the circle of the first guess is the algebraic (Kasa) fit of the
// points projected along the axis.
inline std::optional<Fitted_cylinder> fit_cylinder(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d axis)
{
  if(points.size() < 6) return std::nullopt;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& p : points) centre += p;
  centre /= double(points.size());
  const auto frame = [](const Eigen::Vector3d& a) {
    const Eigen::Vector3d e1 = a.unitOrthogonal();
    return std::make_pair(e1, Eigen::Vector3d(a.cross(e1)));
  };
  auto [e1, e2] = frame(axis);
  // x^2 + y^2 + D x + E y + F = 0 in the plane's coordinates
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& p : points)
  {
    const double x = (p - centre).dot(e1), y = (p - centre).dot(e2);
    const Eigen::Vector3d row(x, y, 1.);
    A += row * row.transpose();
    b -= (x * x + y * y) * row;
  }
  if(std::abs(A.determinant()) < 1e-300) return std::nullopt;
  const Eigen::Vector3d def = A.lu().solve(b);
  const double cx = -def(0) / 2, cy = -def(1) / 2, r2 = cx * cx + cy * cy - def(2);
  if(!(r2 > 0)) return std::nullopt;
  Fitted_cylinder c;
  c.axis = axis;
  c.origin = centre + cx * e1 + cy * e2;
  c.radius = std::sqrt(r2);
  for(int iteration = 0; iteration < 8; ++iteration)
  {
    std::tie(e1, e2) = frame(c.axis);
    Eigen::Matrix<double, 5, 5> N = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> g = Eigen::Matrix<double, 5, 1>::Zero();
    for(const Eigen::Vector3d& p : points)
    {
      const Eigen::Vector3d d = p - c.origin;
      const Eigen::Vector3d across = d - d.dot(c.axis) * c.axis;
      const double length = across.norm();
      if(!(length > 0)) continue;
      const Eigen::Vector3d u = across / length;
      const double along = d.dot(c.axis);
      Eigen::Matrix<double, 5, 1> J;
      J << -along * u.dot(e1), -along * u.dot(e2), -u.dot(e1), -u.dot(e2), -1.;
      N += J * J.transpose();
      g += J * (length - c.radius);
    }
    const Eigen::Matrix<double, 5, 1> step = N.fullPivLu().solve(-g);
    if(!step.allFinite()) return std::nullopt;
    c.axis = (c.axis + step(0) * e1 + step(1) * e2).normalized();
    c.origin += step(2) * e1 + step(3) * e2;
    c.radius += step(4);
    if(step.norm() < 1e-12 * (1 + c.radius)) break;
  }
  if(!(c.radius > 0)) return std::nullopt;
  return c;
}

/// Marks as sharp the border edges of the cylindrical regions of `mesh` that are smaller than the
/// patch they lie in (`patch_id`, faces between sharp edges); returns how many were separated.
template <class TriangleMesh, class EdgeIsSharpMap, class FacePatchMap>
std::size_t mark_cylindrical_region_borders(const TriangleMesh& mesh, EdgeIsSharpMap is_sharp, FacePatchMap patch_id,
                                            std::size_t number_of_patches)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const Triangle_geometry<TriangleMesh> triangles(mesh, patch_id, number_of_patches);
  const auto& normal = triangles.normal;
  const auto& corners = triangles.corners;
  const auto& area = triangles.area;
  const auto face_index = triangles.face_index;
  const std::size_t bound = triangles.bound();
  const double diagonal = triangles.diagonal;
  const double tolerance = cylindrical_region_distance * diagonal;
  const double max_tilt = std::sin(cylindrical_region_max_normal_tilt * CGAL_PI / 180.);
  const double min_radial = std::cos(cylindrical_region_max_normal_tilt * CGAL_PI / 180.);

  // Across a smooth edge, to the face on the other side.
  const auto neighbours = [&](face_descriptor f, auto&& visit) {
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
      if(!get(is_sharp, edge(h, mesh))) visit(face(opposite(h, mesh), mesh));
  };
  const auto points_of = [&](const std::vector<face_descriptor>& members) {
    std::vector<Eigen::Vector3d> points;
    points.reserve(3 * members.size());
    for(face_descriptor f : members)
      for(const Eigen::Vector3d& p : corners[get(face_index, f)]) points.push_back(p);
    return points;
  };
  // The sign of the normal against the radial direction (+1: outside of a cylinder, -1: a bore).
  const auto fits = [&](const Fitted_cylinder& c, std::size_t i, double side) {
    if(std::abs(normal[i].dot(c.axis)) > max_tilt) return false;
    if(side * normal[i].dot(c.radial(triangles.centroid(i))) < min_radial) return false;
    for(const Eigen::Vector3d& p : corners[i])
      if(c.distance(p) > tolerance) return false;
    return true;
  };

  std::vector<int> region(bound, -1);
  std::vector<char> in_near(bound, 0); // cleared after each seed through its neighbourhood
  std::size_t separated = 0;
  int regions = 0;
  for(face_descriptor seed : triangles.faces_by_area)
  {
    const std::size_t s = get(face_index, seed);
    if(region[s] >= 0 || normal[s].squaredNorm() == 0) continue;
    // The seed's neighbourhood, breadth first.
    std::vector<face_descriptor> near = {seed};
    in_near[s] = 1;
    for(std::size_t k = 0; k < near.size() && near.size() < cylinder_seed_triangles; ++k)
      neighbours(near[k], [&](face_descriptor g) {
        const std::size_t j = get(face_index, g);
        if(in_near[j] || region[j] >= 0 || near.size() >= cylinder_seed_triangles) return;
        in_near[j] = 1;
        near.push_back(g);
      });
    for(face_descriptor f : near) in_near[get(face_index, f)] = 0;
    if(near.size() < cylinder_seed_triangles / 2) continue;
    std::vector<Eigen::Vector3d> normals;
    std::vector<double> weights;
    for(face_descriptor f : near)
    {
      normals.push_back(normal[get(face_index, f)]);
      weights.push_back(area[get(face_index, f)]);
    }
    const std::optional<Eigen::Vector3d> axis = turning_axis(normals, weights, cylinder_seed_min_turn * CGAL_PI / 180.);
    if(!axis) continue;
    std::optional<Fitted_cylinder> cylinder = fit_cylinder(points_of(near), *axis);
    if(!cylinder || cylinder->radius > cylinder_max_radius * diagonal) continue;
    const double side = normal[s].dot(cylinder->radial(triangles.centroid(s))) > 0 ? 1. : -1.;
    bool all_fit = true;
    for(face_descriptor f : near) all_fit = all_fit && fits(*cylinder, get(face_index, f), side);
    if(!all_fit) continue;

    // Grown breadth first and refitted each time it doubles; the faces refused are tried again
    // with the last fit when the growth stops (a fit from a few triangles is off at a
    // distance), until they add none.
    const int r = regions++;
    std::vector<face_descriptor> members = {seed}, refused;
    region[s] = r;
    std::size_t head = 0, fitted_on = near.size();
    const auto refit = [&] {
      if(const std::optional<Fitted_cylinder> c = fit_cylinder(points_of(members), cylinder->axis)) cylinder = c;
      fitted_on = members.size();
    };
    for(int round = 0; round < 100; ++round)
    {
      while(head < members.size())
      {
        neighbours(members[head++], [&](face_descriptor g) {
          const std::size_t j = get(face_index, g);
          if(region[j] >= 0) return;
          if(fits(*cylinder, j, side))
          {
            region[j] = r;
            members.push_back(g);
          }
          else refused.push_back(g);
        });
        if(members.size() >= 2 * fitted_on) refit();
      }
      refit();
      const std::size_t before = members.size();
      for(face_descriptor g : refused)
      {
        const std::size_t j = get(face_index, g);
        if(region[j] < 0 && fits(*cylinder, j, side))
        {
          region[j] = r;
          members.push_back(g);
        }
      }
      refused.clear();
      if(members.size() == before) break;
    }
    double region_area = 0;
    for(face_descriptor f : members) region_area += area[get(face_index, f)];
    const double whole = triangles.patch_area[get(patch_id, seed)];
    if(region_area < cylindrical_region_min_area * triangles.total_area || region_area >= whole * (1 - 1e-9)) continue;
    ++separated;
    for(face_descriptor f : members)
      for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
        if(region[get(face_index, face(opposite(h, mesh), mesh))] != r) put(is_sharp, edge(h, mesh), true);
  }
  return separated;
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_CYLINDRICAL_REGIONS_H
