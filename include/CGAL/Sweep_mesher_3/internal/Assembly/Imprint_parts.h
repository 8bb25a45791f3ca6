// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_IMPRINT_PARTS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_IMPRINT_PARTS_H

// Parts triangulated one by one made imprinted: where two parts touch over a plane, both are
// triangulated again there (Planar_imprint.h) until they have the same triangles, as a CAD
// kernel's fragment would have made them. Then every triangle of a part that lies on another part's
// surface must be one that both have; parts that face each other over a curved surface without
// sharing triangles, and parts that overlap, are refused.
//
// A tilted plane's points are not coplanar after rounding: each plane is imprinted in a frame
// where it is z = constant, with the points on it set to that constant, and the points are
// taken back afterwards (a part's own points unchanged, each new point computed once for both).

#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Assembly/Planar_imprint.h>
#include <CGAL/Sweep_mesher_3/internal/Assembly/Shared_surfaces.h>
#include <CGAL/Sweep_mesher_3/internal/Parallel_for.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

template <class Point_3>
class Part_imprinting
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Face_index Face_index;
  typedef typename Mesh::Vertex_index Vertex_index;
  typedef typename Kernel_traits<Point_3>::Kernel Kernel;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>> Tree;
  typedef std::set<shared_surfaces::Triangle_key> Triangle_set;

  // Rounds of imprinting: a pair imprinted after its neighbour may split triangles that the
  // neighbour shares, which the next round imprints again.
  static constexpr std::size_t max_rounds = 6;

  struct Plane
  {
    Eigen::Vector3d normal; // outward for the first part of the pair
    double offset;          // normal . x on the plane
  };

public:
  explicit Part_imprinting(std::vector<Mesh>& parts) : parts_(parts), trees_(parts.size()), triangle_sets_(parts.size())
  {
    Bbox_3 all;
    for(const Mesh& part : parts_)
    {
      Bbox_3 box;
      for(auto v : part.vertices()) box += part.point(v).bbox();
      boxes_.push_back(box);
      all += box;
    }
    diagonal_ = std::sqrt(CGAL::square(all.xmax() - all.xmin()) + CGAL::square(all.ymax() - all.ymin()) +
                          CGAL::square(all.zmax() - all.zmin()));
    tolerance_ = 1e-9 * diagonal_;
    snap_ = 1e-6 * diagonal_;
    for(std::size_t i = 0; i < parts_.size(); ++i)
      for(std::size_t j = i + 1; j < parts_.size(); ++j)
        if(CGAL::do_overlap(grown(boxes_[i]), boxes_[j])) candidates_.emplace_back(i, j);
  }

  // Imprints the parts that touch over a plane without sharing its triangles, then checks that
  // the parts fit together. Returns the pairs (first < second) that were imprinted.
  std::set<std::pair<std::size_t, std::size_t>> run()
  {
    std::set<std::pair<std::size_t, std::size_t>> imprinted;
    for(std::size_t round = 0; round < max_rounds; ++round)
    {
      // On several threads, every pair's contact as the round starts; a pair is looked at again
      // when an earlier pair of the round imprinted one of its parts, so that the result is one
      // thread's, pair after pair (which one thread does directly: parts triangulated one by one
      // are imprinted pair after pair, and most contacts found first would be found again).
      typedef std::pair<std::vector<Face_index>, std::vector<Face_index>> Contacts;
      const bool in_parallel = parallel_threads() > 1;
      std::vector<Contacts> at_start(in_parallel ? candidates_.size() : 0);
      if(in_parallel)
      {
        prepare_queries();
        parallel_for_blocks(candidates_.size(), 8, [&](std::size_t begin, std::size_t end) {
          for(std::size_t k = begin; k < end; ++k)
          {
            const auto [i, j] = candidates_[k];
            at_start[k] = {unshared_contact(i, j), unshared_contact(j, i)};
          }
        });
      }
      std::vector<bool> imprinted_now(parts_.size(), false);
      bool changed = false;
      for(std::size_t k = 0; k < candidates_.size(); ++k)
      {
        const auto [i, j] = candidates_[k];
        const Contacts contacts = !in_parallel || imprinted_now[i] || imprinted_now[j]
                                    ? Contacts(unshared_contact(i, j), unshared_contact(j, i))
                                    : std::move(at_start[k]);
        const std::vector<Face_index>& first = contacts.first;
        const std::vector<Face_index>& second = contacts.second;
        if(first.empty() && second.empty()) continue;
        for(const Plane& plane : contact_planes(i, first, j, second)) imprint_on_plane(i, j, plane);
        imprinted.insert({i, j});
        imprinted_now[i] = imprinted_now[j] = true;
        changed = true;
      }
      if(!changed) break;
    }
    check_parts_fit();
    return imprinted;
  }

private:
  static std::string part_name(std::size_t p) { return "part " + std::to_string(p + 1); }

  Bbox_3 grown(const Bbox_3& b) const
  {
    return Bbox_3(b.xmin() - tolerance_, b.ymin() - tolerance_, b.zmin() - tolerance_, b.xmax() + tolerance_,
                  b.ymax() + tolerance_, b.zmax() + tolerance_);
  }

  static Eigen::Vector3d vector_of(const Point_3& p)
  {
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  // Whether the triangle x, grown by `margin`, reaches into part j's box: the tests below skip
  // the others, which cannot touch j, face it closely or lie in it (most of a part's triangles,
  // in an array of parts with many neighbours).
  bool near_box_of(const std::array<Point_3, 3>& x, std::size_t j, double margin) const
  {
    const Bbox_3 b = x[0].bbox() + x[1].bbox() + x[2].bbox();
    return CGAL::do_overlap(Bbox_3(b.xmin() - margin, b.ymin() - margin, b.zmin() - margin, b.xmax() + margin,
                                   b.ymax() + margin, b.zmax() + margin),
                            boxes_[j]);
  }

  std::array<Point_3, 3> corners(const Mesh& mesh, Face_index f) const
  {
    std::array<Point_3, 3> x;
    std::size_t k = 0;
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh)) x[k++ % 3] = mesh.point(v);
    return x;
  }

  // Each part's AABB tree and triangles, made when first asked for and again after the part is
  // imprinted: the checks ask for them once per neighbour and round.
  const Tree& tree_of(std::size_t p) const
  {
    if(!trees_[p]) trees_[p] = std::make_unique<Tree>(faces(parts_[p]).first, faces(parts_[p]).second, parts_[p]);
    return *trees_[p];
  }
  const Triangle_set& triangle_set_of(std::size_t p) const
  {
    if(!triangle_sets_[p]) triangle_sets_[p] = triangles_of(parts_[p]);
    return *triangle_sets_[p];
  }
  // Every part's tree and triangles, made before queries
  // run on several threads.
  void prepare_queries() const
  {
    parallel_for_blocks(parts_.size(), 4, [&](std::size_t begin, std::size_t end) {
      for(std::size_t p = begin; p < end; ++p)
      {
        tree_of(p); // its internal structures are built on first use, under CGAL's lock
        triangle_set_of(p);
      }
    });
  }

  void changed(std::size_t p)
  {
    trees_[p].reset();
    triangle_sets_[p].reset();
  }

  Triangle_set triangles_of(const Mesh& mesh) const
  {
    Triangle_set keys;
    for(Face_index f : mesh.faces())
    {
      const std::array<Point_3, 3> x = corners(mesh, f);
      keys.insert(shared_surfaces::key_of(x[0], x[1], x[2]).first);
    }
    return keys;
  }

  // The triangles of part `i` that lie on part `j`'s surface (corners and centroid do; a
  // triangle that crosses the surface may have its centroid on it, not its corners), with
  // whether `j` has the same triangle.
  std::vector<std::pair<Face_index, bool>> contact(std::size_t i, std::size_t j) const
  {
    std::vector<std::pair<Face_index, bool>> on;
    if(!CGAL::do_overlap(grown(boxes_[i]), boxes_[j])) return on;
    const Tree& tree = tree_of(j);
    const Triangle_set& theirs = triangle_set_of(j);
    const auto on_surface = [&](const Point_3& q) {
      return CGAL::squared_distance(tree.closest_point(q), q) <= tolerance_ * tolerance_;
    };
    for(Face_index f : parts_[i].faces())
    {
      const std::array<Point_3, 3> x = corners(parts_[i], f);
      if(!near_box_of(x, j, tolerance_)) continue;
      if(on_surface(CGAL::centroid(x[0], x[1], x[2])) && on_surface(x[0]) && on_surface(x[1]) && on_surface(x[2]))
        on.emplace_back(f, theirs.count(shared_surfaces::key_of(x[0], x[1], x[2]).first) > 0);
    }
    return on;
  }

  std::vector<Face_index> unshared_contact(std::size_t i, std::size_t j) const
  {
    std::vector<Face_index> unshared;
    for(const auto& [f, shared] : contact(i, j))
      if(!shared) unshared.push_back(f);
    return unshared;
  }

  // The planes of the unshared contact triangles, normals taken from the largest triangles
  // (a sliver's normal is the least accurate).
  std::vector<Plane> contact_planes(std::size_t i, const std::vector<Face_index>& first, std::size_t j,
                                    const std::vector<Face_index>& second) const
  {
    struct Oriented
    {
      std::array<Eigen::Vector3d, 3> x;
      Eigen::Vector3d normal;
      double area;
    };
    std::vector<Oriented> triangles;
    for(int side = 0; side < 2; ++side)
      for(Face_index f : side == 0 ? first : second)
      {
        const std::array<Point_3, 3> p = corners(parts_[side == 0 ? i : j], f);
        Oriented t{{vector_of(p[0]), vector_of(p[1]), vector_of(p[2])}, Eigen::Vector3d::Zero(), 0};
        const Eigen::Vector3d n = (t.x[1] - t.x[0]).cross(t.x[2] - t.x[0]);
        t.area = 0.5 * n.norm();
        if(t.area == 0) continue;
        t.normal = (side == 0 ? 1.0 : -1.0) * n.normalized();
        triangles.push_back(t);
      }
    std::sort(triangles.begin(), triangles.end(), [](const Oriented& a, const Oriented& b) { return a.area > b.area; });
    std::vector<Plane> planes;
    for(const Oriented& t : triangles)
    {
      const auto fits = [&](const Plane& plane) {
        if(t.normal.cross(plane.normal).norm() > 1e-6 || t.normal.dot(plane.normal) < 0) return false;
        for(const Eigen::Vector3d& x : t.x)
          if(std::abs(plane.normal.dot(x) - plane.offset) > tolerance_) return false;
        return true;
      };
      if(std::none_of(planes.begin(), planes.end(), fits)) planes.push_back(Plane{t.normal, t.normal.dot(t.x[0])});
    }
    return planes;
  }

  typedef planar_imprint::Key Key;
  typedef planar_imprint::Triangle Soup_triangle;

  static Key key_of(const Point_3& p) { return Key{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }

  // Imprints parts i and j on `plane` in a frame where it is z = its offset, the points within
  // the tolerance of it set on it (coplanar to the bit). Their triangles that a third part
  // shares stay as they are.
  void imprint_on_plane(std::size_t i, std::size_t j, const Plane& plane)
  {
    const Eigen::Vector3d n = plane.normal;
    const Eigen::Vector3d e1 = (std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(n).normalized();
    const Eigen::Vector3d e2 = n.cross(e1); // e1 x e2 = n: the first part's plane faces turn counterclockwise
    std::map<Key, Point_3> original;        // the parts' own points, by their frame coordinates
    Triangle_set third;                     // triangles of the parts near both but these two
    for(std::size_t k = 0; k < parts_.size(); ++k)
      if(k != i && k != j && (CGAL::do_overlap(grown(boxes_[k]), boxes_[i]) || CGAL::do_overlap(grown(boxes_[k]), boxes_[j])))
      {
        const Triangle_set& theirs = triangle_set_of(k);
        third.insert(theirs.begin(), theirs.end());
      }
    std::array<std::vector<Soup_triangle>, 2> soups;
    std::array<std::vector<bool>, 2> locked;
    for(int side = 0; side < 2; ++side)
    {
      const Mesh& part = parts_[side == 0 ? i : j];
      std::map<Vertex_index, Key> frame;
      for(Vertex_index v : part.vertices())
      {
        const Eigen::Vector3d x = vector_of(part.point(v));
        const double z = n.dot(x);
        const Key k{e1.dot(x), e2.dot(x), std::abs(z - plane.offset) <= tolerance_ ? plane.offset : z};
        original.emplace(k, part.point(v));
        frame[v] = k;
      }
      for(Face_index f : part.faces())
      {
        Soup_triangle t;
        std::array<Point_3, 3> x;
        std::size_t k = 0;
        for(auto v : vertices_around_face(part.halfedge(f), part))
        {
          t[k % 3] = frame[v];
          x[k++ % 3] = part.point(v);
        }
        soups[side].push_back(t);
        locked[side].push_back(third.count(shared_surfaces::key_of(x[0], x[1], x[2]).first) > 0);
      }
    }
    if(!imprint_plane_faces(soups, locked, plane.offset, snap_))
      throw Sweep_error(Error_code::ASSEMBLY_MISMATCH, part_name(i) + " and " + part_name(j) +
                                                         " touch over a plane but could not be imprinted there (their "
                                                         "borders there meet at points too close to tell apart)");
    const auto world = [&](const Key& k) {
      const auto found = original.find(k);
      if(found != original.end()) return found->second;
      const Eigen::Vector3d x = k[0] * e1 + k[1] * e2 + k[2] * n;
      return Point_3(x.x(), x.y(), x.z());
    };
    std::optional<Mesh> a = mesh_of_soup(soups[0], world), b = mesh_of_soup(soups[1], world);
    if(!a || !b)
      throw Sweep_error(Error_code::ASSEMBLY_MISMATCH, part_name(i) + " and " + part_name(j) +
                                                         " touch over a plane but imprinting them there left a surface "
                                                         "that is not a closed manifold");
    parts_[i] = std::move(*a);
    parts_[j] = std::move(*b);
    changed(i);
    changed(j);
  }

  template <class World>
  static std::optional<Mesh> mesh_of_soup(const std::vector<Soup_triangle>& soup, const World& world)
  {
    Mesh mesh;
    std::map<Key, Vertex_index> vertex_at;
    for(const Soup_triangle& t : soup)
    {
      std::array<Vertex_index, 3> v;
      for(std::size_t k = 0; k < 3; ++k)
      {
        const auto found = vertex_at.find(t[k]);
        v[k] = found != vertex_at.end() ? found->second : (vertex_at[t[k]] = mesh.add_vertex(world(t[k])));
      }
      if(mesh.add_face(v[0], v[1], v[2]) == Mesh::null_face()) return std::nullopt;
    }
    for(auto h : mesh.halfedges())
      if(mesh.is_border(h)) return std::nullopt;
    return mesh;
  }

  // Every triangle of a part that lies on another part's surface is one that both have; parts
  // that face each other closely over an area without touching exactly touch along a curved
  // surface; parts that do not touch over an area do not overlap either.
  void check_parts_fit() const
  {
    // The pairs on several threads; the first failure in the pairs' order is the one reported.
    prepare_queries();
    std::vector<std::optional<Sweep_error>> failure(candidates_.size());
    parallel_for_blocks(candidates_.size(), 8, [&](std::size_t begin, std::size_t end) {
      for(std::size_t k = begin; k < end; ++k)
      {
        try { check_pair_fits(candidates_[k].first, candidates_[k].second); }
        catch(const Sweep_error& e) { failure[k] = e; }
      }
    });
    for(const std::optional<Sweep_error>& f : failure)
      if(f) throw *f;
  }

  void check_pair_fits(std::size_t i, std::size_t j) const
  {
    {
      std::size_t on = 0, unshared = 0;
      for(const auto& c : contact(i, j))
      {
        ++on;
        if(!c.second) ++unshared;
      }
      if(unshared > 0)
        throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                          part_name(i) + " and " + part_name(j) + " touch over a surface that could not be imprinted: " +
                            std::to_string(unshared) + " triangles of " + part_name(i) + " lie on " + part_name(j) +
                            " but are not triangles of both; export the assembly imprinted and merged (a CAD kernel's "
                            "fragment, or imprint and merge)");
      if(on > 0) return;
      check_no_close_contact(i, j);
      check_no_close_contact(j, i);
      check_no_overlap(i, j);
    }
  }

  // Parts triangulated one by one that touch along a curved surface have different chords of
  // it: their triangles face each other a fraction of their size apart without touching.
  void check_no_close_contact(std::size_t i, std::size_t j) const
  {
    const Tree& tree = tree_of(j);
    std::size_t close = 0;
    for(Face_index f : parts_[i].faces())
    {
      const std::array<Point_3, 3> x = corners(parts_[i], f);
      const std::array<Eigen::Vector3d, 3> p{vector_of(x[0]), vector_of(x[1]), vector_of(x[2])};
      const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
      const double longest = (std::max)({(p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm()});
      if(normal.norm() == 0 || !near_box_of(x, j, 0.1 * longest)) continue;
      bool facing = true;
      for(const Point_3& q : {x[0], x[1], x[2], CGAL::centroid(x[0], x[1], x[2])})
      {
        const auto [at, g] = tree.closest_point_and_primitive(q);
        const std::array<Point_3, 3> y = corners(parts_[j], g);
        const Eigen::Vector3d other = (vector_of(y[1]) - vector_of(y[0])).cross(vector_of(y[2]) - vector_of(y[0]));
        if(CGAL::squared_distance(at, q) > CGAL::square(0.1 * longest) || other.norm() == 0 ||
           normal.normalized().dot(other.normalized()) > -0.9)
        {
          facing = false;
          break;
        }
      }
      if(facing) ++close;
    }
    if(close >= 3)
      throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                        part_name(i) + " and " + part_name(j) + " face each other over " + std::to_string(close) +
                          " triangles of " + part_name(i) +
                          " that lie within a tenth of their size of " + part_name(j) +
                          " without touching it: they touch along a curved surface (or nearly touch) and share no "
                          "triangle there. Only parts that touch over planes are imprinted here; export the assembly "
                          "imprinted and merged (a CAD kernel's fragment, or imprint and merge)");
  }

  // No vertex or triangle centroid of one part inside the other (parts that touch along an
  // edge have theirs on the boundary).
  void check_no_overlap(std::size_t i, std::size_t j) const
  {
    const Tree& tree = tree_of(j);
    const CGAL::Side_of_triangle_mesh<Mesh, Kernel, Default, Tree> inside(tree);
    std::size_t in = 0;
    for(Face_index f : parts_[i].faces())
    {
      const std::array<Point_3, 3> x = corners(parts_[i], f);
      if(!near_box_of(x, j, 0)) continue;
      for(const Point_3& q : {x[0], CGAL::centroid(x[0], x[1], x[2])})
        if(inside(q) == CGAL::ON_BOUNDED_SIDE) ++in;
    }
    if(in > 0)
      throw Sweep_error(Error_code::ASSEMBLY_MISMATCH, part_name(i) + " and " + part_name(j) + " overlap: " +
                                                         std::to_string(in) + " points of " + part_name(i) +
                                                         "'s surface are inside " + part_name(j));
  }

  std::vector<Mesh>& parts_;
  mutable std::vector<std::unique_ptr<Tree>> trees_;
  mutable std::vector<std::optional<Triangle_set>> triangle_sets_;
  std::vector<Bbox_3> boxes_;
  std::vector<std::pair<std::size_t, std::size_t>> candidates_;
  double diagonal_ = 0;
  double tolerance_ = 0; // points this close are one point, as a CAD export rounds them
  double snap_ = 0;      // border points this close, drawn by two meshers, are made one
};

// Imprints `parts` (closed, outward oriented, in one frame) where they touch over planes and
// checks that they fit together; returns the pairs of parts that were imprinted.
template <class Point_3>
std::set<std::pair<std::size_t, std::size_t>> imprint_parts(std::vector<Surface_mesh<Point_3>>& parts)
{
  return Part_imprinting<Point_3>(parts).run();
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_IMPRINT_PARTS_H
