// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_GIVEN_SIDE_MESH_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_GIVEN_SIDE_MESH_H

// A neighbour's quadrilaterals on a whole linking face of a sweep (in an assembly, the last box
// of four in a square, whose side the box beside it meshed): the face they cover, and their
// structured grid turned as the sweep's side of that face is (column 0 on its left linking edge,
// row 0 on its bottom), with its border nodes as positions along the face's four curves. The
// sweep then keeps them: its layers are the grid's rows, the face's intervals its columns.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Given_cap_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Structured_quad_grid.h>

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// The curves of a linking face as polylines: bottom and top from left to right, left and right
// from bottom to top (a sweep's side, Linking_side.h).
struct Face_polylines
{
  std::vector<Eigen::Vector3d> bottom, top, left, right;
  bool annular = false;
  std::size_t patch = 0; // for messages
};

struct Given_side_on_face
{
  std::size_t mesh = 0;       // its index among the given side meshes
  std::size_t band = 0, face = 0;
  Structured_quad_grid grid;  // node (i, k): column i from the left edge, level k from the bottom
  std::vector<Polyline_position> bottom, top, left, right; // the grid's border rows and columns on the face's curves
};

// The positions of `points`, in order, on `polyline` from its first vertex to its last: each
// within `tolerance` of it, going forward, the first and last at its ends.
inline std::optional<std::vector<Polyline_position>> positions_along_polyline(const std::vector<Eigen::Vector3d>& polyline,
                                                                              const std::vector<Eigen::Vector3d>& points,
                                                                              double tolerance)
{
  const std::vector<double> length = cumulative_arc_lengths(polyline);
  std::vector<Polyline_position> positions;
  double last = -1;
  for(const Eigen::Vector3d& p : points)
  {
    const auto at = nearest_position_on_polyline(polyline, p);
    const double s = arc_length_at(length, at.first);
    if(at.second > tolerance || s <= last) return std::nullopt;
    positions.push_back(at.first);
    last = s;
  }
  if(positions.size() < 2 || (positions.front().segment != 0 || positions.front().t * (length[1] - length[0]) > tolerance) ||
     length.back() - last > tolerance)
    return std::nullopt;
  positions.front() = Polyline_position{0, 0.};
  positions.back() = Polyline_position{polyline.size() - 2, 1.};
  return positions;
}

// The linking face that `given` covers whole, among `faces` (by band, face), with its grid. `error`
// makes the exception for a message that completes "the neighbour's quadrilaterals on a linking
// side ...".
template <class Point_3, class MakeError>
Given_side_on_face find_given_side_face(const Given_cap_mesh<Point_3>& given, std::size_t mesh,
                                        const std::vector<std::vector<Face_polylines>>& faces, double tolerance,
                                        const MakeError& error)
{
  std::vector<Eigen::Vector3d> x;
  for(const Point_3& p : given.points)
    x.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  const auto node_at = [&](const Eigen::Vector3d& p) {
    for(std::size_t n = 0; n < x.size(); ++n)
      if((x[n] - p).norm() <= tolerance) return n;
    return std::size_t(-1);
  };
  for(std::size_t b = 0; b < faces.size(); ++b)
    for(std::size_t q = 0; q < faces[b].size(); ++q)
    {
      const Face_polylines& f = faces[b][q];
      if(f.annular) continue;
      const std::size_t bottom_left = node_at(f.bottom.front()), bottom_right = node_at(f.bottom.back());
      const std::size_t top_left = node_at(f.top.front()), top_right = node_at(f.top.back());
      if(bottom_left == std::size_t(-1) || bottom_right == std::size_t(-1) || top_left == std::size_t(-1) ||
         top_right == std::size_t(-1))
        continue;
      const std::string face = "linking face " + std::to_string(f.patch);
      // Row 0 runs from the bottom-left corner along the bottom: of the corner quad's two edges
      // there, the one nearer the bottom curve.
      std::vector<std::size_t> at_corner;
      for(const auto& quad : given.quads)
        for(int i = 0; i < 4; ++i)
          if(quad[i] == bottom_left)
          {
            at_corner.push_back(quad[(i + 1) % 4]);
            at_corner.push_back(quad[(i + 3) % 4]);
          }
      if(at_corner.size() != 2)
        throw error("are not a structured grid on " + face + ": its corner is in " + std::to_string(at_corner.size() / 2) +
                    " quadrilaterals");
      const double d0 = nearest_position_on_polyline(f.bottom, x[at_corner[0]]).second;
      const double d1 = nearest_position_on_polyline(f.bottom, x[at_corner[1]]).second;
      Given_side_on_face side;
      side.mesh = mesh;
      side.band = b;
      side.face = q;
      side.grid = structured_grid_of_quads(given.quads, bottom_left, at_corner[d0 <= d1 ? 0 : 1]);
      const Structured_quad_grid& grid = side.grid;
      if(!grid.found()) throw error("are not a structured grid on " + face + ": " + grid.failure);
      if(grid.node(grid.columns, 0) != bottom_right || grid.node(0, grid.rows) != top_left ||
         grid.node(grid.columns, grid.rows) != top_right)
        throw error("do not have their grid's corners at the corners of " + face);
      std::vector<Eigen::Vector3d> bottom, top, left, right;
      for(std::size_t i = 0; i <= grid.columns; ++i)
      {
        bottom.push_back(x[grid.node(i, 0)]);
        top.push_back(x[grid.node(i, grid.rows)]);
      }
      for(std::size_t k = 0; k <= grid.rows; ++k)
      {
        left.push_back(x[grid.node(0, k)]);
        right.push_back(x[grid.node(grid.columns, k)]);
      }
      const auto along = [&](const std::vector<Eigen::Vector3d>& polyline, const std::vector<Eigen::Vector3d>& points,
                             const std::string& curve) {
        const auto positions = positions_along_polyline(polyline, points, tolerance);
        if(!positions) throw error("have border nodes off the " + curve + " of " + face + " (or out of order along it)");
        return *positions;
      };
      side.bottom = along(f.bottom, bottom, "bottom");
      side.top = along(f.top, top, "top");
      side.left = along(f.left, left, "left linking edge");
      side.right = along(f.right, right, "right linking edge");
      return side;
    }
  throw error("cover no whole linking face of its sweep (their corners are no linking face's: they lie on a cap, on part of "
              "a face, or on a closed band, which is not supported yet)");
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_GIVEN_SIDE_MESH_H
