// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_ASSEMBLY_SWEEP_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_ASSEMBLY_SWEEP_H

// Several solids that touch along shared surfaces, swept one after the other into one conformal
// mesh: a part whose cap a meshed neighbour shares takes that neighbour's quadrilaterals on it
// as they are (Given_cap_mesh.h) and sweeps from there, so that every node on a shared surface
// is made once. The order follows the shared surfaces: a cap imprinted on a larger cap is meshed
// with its own part first.

#include <CGAL/Sweep_mesher_3/Assembly_sweep_report.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/Sweep_visitor.h>
#include <CGAL/Sweep_mesher_3/internal/Assembly/Imprint_parts.h>
#include <CGAL/Sweep_mesher_3/internal/Assembly/Shared_surfaces.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Solid_sweep.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Surface_patches.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Sweep_mesher_3/internal/Parallel_for.h>

#include <algorithm>
#include <array>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// A visitor that names the part before each stage of its sweep; parts swept at once on several
// threads call the assembly's visitor one at a time (`lock`).
template <class Visitor>
struct Part_visitor
{
  Visitor& visitor;
  std::string part;
  std::mutex* lock = nullptr;
  void after_stage(const std::string& stage, const std::string& summary)
  {
    std::unique_lock<std::mutex> one_at_a_time = locked();
    visitor.after_stage(part + ": " + stage, summary);
  }
  bool stop_requested() const
  {
    std::unique_lock<std::mutex> one_at_a_time = locked();
    return visitor.stop_requested();
  }
  void progress(const std::string& stage, double fraction)
  {
    std::unique_lock<std::mutex> one_at_a_time = locked();
    report_progress(visitor, part + ": " + stage, fraction);
  }
  std::unique_lock<std::mutex> locked() const { return lock ? std::unique_lock<std::mutex>(*lock) : std::unique_lock<std::mutex>(); }
};

template <class Point_3, class Visitor>
class Assembly_sweep
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Face_index Face_index;
  typedef std::array<std::size_t, 4> Quad;

  typedef CGAL::AABB_tree<CGAL::AABB_traits<typename Kernel_traits<Point_3>::Kernel,
                                             CGAL::AABB_face_graph_triangle_primitive<Mesh>>> Triangle_tree;

public:
  // `parts`: closed, outward oriented, in one frame (the assembly's local frame).
  Assembly_sweep(std::vector<Mesh> parts, const Solid_sweep_settings<Point_3>& settings,
                 Assembly_sweep_report& report, Visitor& visitor)
    : parts_(std::move(parts)), settings_(settings), report_(report), visitor_(visitor)
  {}

  Hexahedral_mesh_3<Point_3> run()
  {
    const std::set<std::pair<std::size_t, std::size_t>> imprinted = imprint_parts(parts_);
    if(!imprinted.empty()) stage("imprint", std::to_string(imprinted.size()) + " pairs of touching parts imprinted");
    surfaces_ = find_shared_surfaces(parts_);
    classify_surfaces();
    for(Assembly_interface_report& r : report_.interfaces) r.imprinted = imprinted.count({r.first_part, r.second_part}) > 0;
    order_parts();
    const std::vector<std::vector<std::size_t>> levels = meshing_levels();
    report_.meshing_order.clear();
    for(const std::vector<std::size_t>& level : levels)
      report_.meshing_order.insert(report_.meshing_order.end(), level.begin(), level.end());
    std::ostringstream line;
    line << parts_.size() << " parts, " << surfaces_.size() << " shared surfaces; meshing order";
    for(std::size_t p : report_.meshing_order) line << ' ' << p + 1;
    line << " (" << levels.size() << (levels.size() == 1 ? " level" : " levels") << ")";
    stage("assembly", line.str());
    quads_of_part_.assign(parts_.size(), {});
    meshed_.assign(parts_.size(), false);
    report_.parts.assign(parts_.size(), Solid_sweep_report());
    report_.hexahedra_of_part.assign(parts_.size(), 0);
    for(const std::vector<std::size_t>& level : levels)
    {
      // The parts of a level on several threads (each takes meshes of lower levels only), then
      // joined to the assembly in order: the mesh does not depend on the number of threads. A
      // failure is the first part's of the level that failed.
      std::vector<std::optional<Swept_part>> swept(level.size());
      std::vector<std::exception_ptr> failure(level.size());
      std::mutex visitor_lock;
      const bool at_once = level.size() > 1 && parallel_threads() > 1;
      parallel_for_blocks(level.size(), 1, [&](std::size_t begin, std::size_t end) {
        for(std::size_t i = begin; i < end; ++i)
        {
          try { swept[i] = sweep_part(level[i], at_once ? &visitor_lock : nullptr); }
          catch(...) { failure[i] = std::current_exception(); }
        }
      });
      for(const std::exception_ptr& f : failure)
        if(f) std::rethrow_exception(f);
      for(std::size_t i = 0; i < level.size(); ++i) add_to_assembly(level[i], *swept[i]);
    }
    return merged_mesh();
  }

private:
  void stage(const std::string& name, const std::string& summary)
  {
    visitor_.after_stage(name, summary);
    if(visitor_.stop_requested()) throw Sweep_error(Error_code::CANCELLED, "stopped by the visitor after the stage '" + name + "'");
  }

  static std::string part_name(std::size_t p) { return "part " + std::to_string(p + 1); }

  static double diagonal_of(const Bbox_3& box)
  {
    return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                     CGAL::square(box.zmax() - box.zmin()));
  }

  // Whether the faces listed are exactly one face of a segmentation.
  bool is_whole_face(std::size_t part, const std::vector<std::size_t>& faces) const { return is_whole_face_of(patches_[part], faces); }
  static bool is_whole_face_of(const Surface_patches<Mesh>& patches, const std::vector<std::size_t>& faces)
  {
    const std::size_t patch = patches.face_patch[faces.front()];
    for(std::size_t f : faces)
      if(patches.face_patch[f] != patch) return false;
    return patches.patches[patch].faces.size() == faces.size();
  }

  static bool is_planar(const Mesh& mesh, const std::vector<Face_index>& faces)
  {
    std::optional<Eigen::Vector3d> first;
    for(Face_index f : faces)
    {
      std::array<Eigen::Vector3d, 3> x;
      std::size_t i = 0;
      for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
        x[i++ % 3] = Eigen::Vector3d(CGAL::to_double(mesh.point(v).x()), CGAL::to_double(mesh.point(v).y()),
                                     CGAL::to_double(mesh.point(v).z()));
      const Eigen::Vector3d n = (x[1] - x[0]).cross(x[2] - x[0]).normalized();
      if(!first) first = n;
      else if(n.cross(*first).norm() > 1e-6) return false;
    }
    return true;
  }

  // Each shared surface must be a whole face of at least one of its parts, which then goes
  // first: the other part's cap carries it as an imprint. A shared surface inside a curved face
  // (a tooth on a hub's wall) is a face of its own: its border splits that face, which can then
  // be linking faces side by side; inside a planar face it stays an imprint on a cap.
  void classify_surfaces()
  {
    feature_edges_.assign(parts_.size(), Feature_edges<Point_3>());
    patches_.clear();
    for(std::size_t p = 0; p < parts_.size(); ++p)
    {
      Surface_patches<Mesh> plain = make_surface_patches(parts_[p], settings_.sharp_edge_angle);
      for(std::size_t k = 0; k < surfaces_.size(); ++k)
      {
        const Shared_surface& s = surfaces_[k];
        if(s.first_part != p && s.second_part != p) continue;
        const std::vector<std::size_t> mine = side_of(k, p).first;
        const std::size_t around = plain.face_patch[mine.front()];
        if(is_whole_face_of(plain, mine) || is_planar(parts_[p], plain.patches[around].faces)) continue;
        const std::set<std::size_t> in(mine.begin(), mine.end());
        for(std::size_t f : mine)
          for(auto h : halfedges_around_face(parts_[p].halfedge(Face_index(f)), parts_[p]))
            if(!in.count(std::size_t(parts_[p].face(parts_[p].opposite(h)))))
              feature_edges_[p].insert(parts_[p].point(parts_[p].source(h)), parts_[p].point(parts_[p].target(h)));
      }
      // Segmented again only where shared surfaces split faces.
      patches_.push_back(feature_edges_[p].empty()
                           ? std::move(plain)
                           : make_surface_patches(parts_[p], settings_.sharp_edge_angle, default_corner_angle, false, feature_edges_[p]));
    }
    whole_in_first_.clear();
    whole_in_second_.clear();
    report_.interfaces.clear();
    for(const Shared_surface& s : surfaces_)
    {
      const bool first = is_whole_face(s.first_part, s.first_faces), second = is_whole_face(s.second_part, s.second_faces);
      if(!first && !second)
        throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                          part_name(s.first_part) + " and " + part_name(s.second_part) + " share a surface of " +
                            std::to_string(s.first_faces.size()) + " triangles that is a whole face of neither (a face "
                            "that ends inside faces of both parts): not supported yet; a shared surface must be a "
                            "whole cap of at least one of the two parts");
      whole_in_first_.push_back(first);
      whole_in_second_.push_back(second);
      Assembly_interface_report r;
      r.first_part = s.first_part;
      r.second_part = s.second_part;
      r.triangles = s.first_faces.size();
      r.role = first && second ? "cap of both" : "cap imprinted on a cap";
      report_.interfaces.push_back(r);
    }
  }

  // A part goes after every part whose whole face lies inside one of its faces; of the parts
  // that may go, one that touches a meshed part goes first (the mesh grows from part to part, so
  // that a ring of parts closes on meshes that came round from one start), and among those the
  // one that shares the most surfaces (a hub before its teeth, which then start from the hub's
  // faces). A cycle of imprints cannot be ordered.
  void order_parts()
  {
    const std::size_t n = parts_.size();
    std::vector<std::size_t> waiting_for(n, 0);
    std::vector<std::vector<std::size_t>> before(n);
    std::vector<std::size_t> shared_by(n, 0); // the surfaces each part shares
    for(std::size_t k = 0; k < surfaces_.size(); ++k)
    {
      const Shared_surface& s = surfaces_[k];
      ++shared_by[s.first_part];
      ++shared_by[s.second_part];
      if(whole_in_first_[k] == whole_in_second_[k]) continue;
      const std::size_t earlier = whole_in_first_[k] ? s.first_part : s.second_part;
      const std::size_t later = whole_in_first_[k] ? s.second_part : s.first_part;
      before[earlier].push_back(later);
      ++waiting_for[later];
    }
    std::vector<bool> done(n, false), touched(n, false);
    std::vector<std::vector<std::size_t>> neighbours(n);
    for(const Shared_surface& s : surfaces_)
    {
      neighbours[s.first_part].push_back(s.second_part);
      neighbours[s.second_part].push_back(s.first_part);
    }
    const auto goes_before = [&](std::size_t p, std::size_t q) {
      return touched[p] != touched[q] ? bool(touched[p]) : shared_by[p] > shared_by[q];
    };
    report_.meshing_order.clear();
    for(std::size_t round = 0; round < n; ++round)
    {
      std::size_t next = n;
      for(std::size_t p = 0; p < n; ++p)
        if(!done[p] && waiting_for[p] == 0 && (next == n || goes_before(p, next))) next = p;
      if(next == n)
      {
        std::string cycle;
        for(std::size_t p = 0; p < n; ++p)
          if(!done[p]) cycle += (cycle.empty() ? "" : ", ") + std::to_string(p + 1);
        throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                          "the caps of parts " + cycle + " are imprinted on each other in a cycle: no part can be swept first");
      }
      done[next] = true;
      for(std::size_t q : neighbours[next]) touched[q] = true;
      report_.meshing_order.push_back(next);
      for(std::size_t later : before[next]) --waiting_for[later];
    }
  }

  // The meshing order in levels: a part's level is one more than the highest level of its
  // neighbours that go before it (0 without one). Parts of one level share no surface, so they
  // take meshes of lower levels only, the same as in the order; each level keeps the order.
  std::vector<std::vector<std::size_t>> meshing_levels() const
  {
    std::vector<std::size_t> position(parts_.size()), level(parts_.size(), 0);
    for(std::size_t k = 0; k < report_.meshing_order.size(); ++k) position[report_.meshing_order[k]] = k;
    std::vector<std::vector<std::size_t>> levels;
    for(std::size_t p : report_.meshing_order)
    {
      for(const Shared_surface& s : surfaces_)
      {
        if(s.first_part != p && s.second_part != p) continue;
        const std::size_t other = s.first_part == p ? s.second_part : s.first_part;
        if(position[other] < position[p]) level[p] = std::max(level[p], level[other] + 1);
      }
      if(level[p] >= levels.size()) levels.resize(level[p] + 1);
      levels[level[p]].push_back(p);
    }
    return levels;
  }

  // Whether part p's faces carrying shared surfaces k and l meet along an edge.
  bool faces_are_adjacent(std::size_t p, std::size_t k, std::size_t l) const
  {
    const Mesh& mesh = parts_[p];
    const std::size_t first = patches_[p].face_patch[side_of(k, p).first.front()];
    const std::size_t second = patches_[p].face_patch[side_of(l, p).first.front()];
    for(Face_index f : patches_[p].patches[first].faces)
      for(auto h : halfedges_around_face(mesh.halfedge(f), mesh))
      {
        const Face_index across = mesh.face(mesh.opposite(h));
        if(across != Mesh::null_face() && patches_[p].face_patch[std::size_t(across)] == second) return true;
      }
    return false;
  }

  // A point on the part's triangles of a surface (the centroid of the largest), for the hints.
  Point_3 point_on(std::size_t part, const std::vector<std::size_t>& faces) const
  {
    const Mesh& mesh = parts_[part];
    double best = -1;
    Point_3 at;
    for(std::size_t f : faces)
    {
      std::array<Point_3, 3> x;
      std::size_t i = 0;
      for(auto v : vertices_around_face(mesh.halfedge(Face_index(f)), mesh)) x[i++ % 3] = mesh.point(v);
      const double area = CGAL::to_double(CGAL::squared_area(x[0], x[1], x[2]));
      if(area > best)
      {
        best = area;
        at = CGAL::centroid(x[0], x[1], x[2]);
      }
    }
    return at;
  }

  static std::vector<std::size_t> sorted(std::vector<std::size_t> v)
  {
    std::sort(v.begin(), v.end());
    return v;
  }

  // Part p's triangles of surface k, sorted, and the other part.
  std::pair<std::vector<std::size_t>, std::size_t> side_of(std::size_t k, std::size_t p) const
  {
    const Shared_surface& s = surfaces_[k];
    return s.first_part == p ? std::make_pair(sorted(s.first_faces), s.second_part)
                             : std::make_pair(sorted(s.second_faces), s.first_part);
  }

  // A meshed part's boundary quadrilaterals on its triangles `faces` (all four nodes on them),
  // which must cover them: its sweep may have merged the face with another.
  std::vector<Quad> quads_on_surface(std::size_t part, const std::vector<std::size_t>& faces, std::size_t for_part) const
  {
    const Mesh& mesh = parts_[part];
    std::vector<Face_index> triangles;
    double area = 0;
    Bbox_3 box;
    for(std::size_t f : faces)
    {
      triangles.push_back(Face_index(f));
      std::array<Point_3, 3> x;
      std::size_t i = 0;
      for(auto v : vertices_around_face(mesh.halfedge(Face_index(f)), mesh)) x[i++ % 3] = mesh.point(v);
      area += std::sqrt(CGAL::to_double(CGAL::squared_area(x[0], x[1], x[2])));
      for(const Point_3& q : x) box += q.bbox();
    }
    const Triangle_tree tree(triangles.begin(), triangles.end(), mesh);
    const double tolerance = 1e-7 * diagonal_of(box);
    std::vector<Quad> on;
    double quads_area = 0;
    for(const Quad& q : quads_of_part_[part])
    {
      bool all = true;
      for(std::size_t v : q)
        if(CGAL::squared_distance(tree.closest_point(points_[v]), points_[v]) > tolerance * tolerance)
        {
          all = false;
          break;
        }
      if(!all) continue;
      on.push_back(q);
      const auto x = [&](int i) {
        return Eigen::Vector3d(CGAL::to_double(points_[q[i]].x()), CGAL::to_double(points_[q[i]].y()), CGAL::to_double(points_[q[i]].z()));
      };
      quads_area += 0.5 * (x(2) - x(0)).cross(x(3) - x(1)).norm();
    }
    if(on.empty() || std::abs(quads_area - area) > 0.02 * area)
    {
      std::ostringstream msg;
      msg << part_name(part) << ": its quadrilaterals on the face it shares with " << part_name(for_part) << " cover "
          << quads_area / area << " of it (its sweep did not keep that face whole)";
      throw Sweep_error(Error_code::ASSEMBLY_MISMATCH, msg.str());
    }
    return on;
  }

  // The assembly's quadrilaterals `quads` as a given mesh of their own numbering; `nodes` gets
  // the assembly's node of each of its nodes.
  Given_cap_mesh<Point_3> given_mesh_of(const std::vector<Quad>& quads, std::vector<std::size_t>& nodes) const
  {
    Given_cap_mesh<Point_3> given;
    std::map<std::size_t, std::size_t> local;
    for(const Quad& q : quads)
    {
      Quad l;
      for(int i = 0; i < 4; ++i)
      {
        const auto inserted = local.emplace(q[i], given.points.size());
        if(inserted.second)
        {
          given.points.push_back(points_[q[i]]);
          nodes.push_back(q[i]);
        }
        l[i] = inserted.first->second;
      }
      given.quads.push_back(l);
    }
    return given;
  }

  // A part swept, before its nodes join the assembly's: its mesh, which of its nodes are given
  // nodes (Solid_sweep's maps), and the assembly's nodes of each given mesh.
  struct Swept_part
  {
    Hexahedral_mesh_3<Point_3> hexahedra;
    std::vector<std::pair<std::size_t, std::size_t>> given_of_source, given_of_target;
    std::vector<std::array<std::size_t, 3>> side_nodes;
    std::vector<std::vector<std::size_t>> given_nodes, given_target_nodes, given_side_nodes;
  };

  // Sweeps part p from its meshed neighbours' meshes; reads the assembly, writes only p's reports.
  Swept_part sweep_part(std::size_t p, std::mutex* visitor_lock)
  {
    Solid_sweep_settings<Point_3> settings = settings_;
    settings.feature_edges = feature_edges_[p];
    settings.source_near.reset();
    settings.target_near.reset();
    std::vector<std::size_t> incoming; // shared surfaces with meshed parts
    for(std::size_t k = 0; k < surfaces_.size(); ++k)
    {
      const Shared_surface& s = surfaces_[k];
      if(s.first_part != p && s.second_part != p) continue;
      if(meshed_[side_of(k, p).second]) incoming.push_back(k);
    }
    // They lie on faces of this part: the first that carries a whole face of it (else the
    // first) is the source cap; a face beside it is a linking side, which the neighbour's mesh
    // must cover whole (the last box of four in a square); a face apart from it is the target
    // cap, given whole (the last bar of a mitred frame) or carrying them inside it (a crank arm
    // between its journal and its pin).
    std::vector<std::vector<std::size_t>> on_face; // the incoming surfaces by face, in order
    std::vector<std::size_t> face_patch;
    for(std::size_t k : incoming)
    {
      const std::size_t patch = patches_[p].face_patch[side_of(k, p).first.front()];
      const std::size_t f = std::find(face_patch.begin(), face_patch.end(), patch) - face_patch.begin();
      if(f == face_patch.size())
      {
        face_patch.push_back(patch);
        on_face.emplace_back();
      }
      on_face[f].push_back(k);
    }
    const auto whole_here = [&](std::size_t k) { return is_whole_face(p, side_of(k, p).first); };
    std::size_t source_face = 0;
    for(std::size_t f = 0; f < on_face.size(); ++f)
      if(std::any_of(on_face[f].begin(), on_face[f].end(), whole_here))
      {
        source_face = f;
        break;
      }
    std::vector<std::size_t> source_incoming, target_incoming, side_incoming;
    if(!on_face.empty()) source_incoming = on_face[source_face];
    for(std::size_t f = 0; f < on_face.size(); ++f)
    {
      if(f == source_face) continue;
      const std::size_t k = on_face[f].front();
      const std::string faces = "(" + part_name(side_of(source_incoming.front(), p).second) + " on one, " +
                                part_name(side_of(k, p).second) + " on the other)";
      if(!faces_are_adjacent(p, source_incoming.front(), k))
      {
        if(!target_incoming.empty())
          throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                            part_name(p) + " meets parts meshed before it on three faces apart (" +
                              part_name(side_of(source_incoming.front(), p).second) + ", " +
                              part_name(side_of(target_incoming.front(), p).second) + " and " + part_name(side_of(k, p).second) +
                              "): a sweep has two caps only");
        target_incoming = on_face[f];
        continue;
      }
      if(on_face[f].size() > 1 || !whole_here(k))
        throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                          part_name(p) + " meets parts meshed before it on two adjacent faces " + faces + ", the second " +
                            (on_face[f].size() > 1 ? "shared with several parts" : "shared on part of it only") +
                            ": a linking side is taken from a neighbour only when its mesh covers the whole face");
      side_incoming.push_back(k);
    }
    // The target given whole: the neighbour's mesh on it must then be the source cap's swept there.
    const bool whole_target = !target_incoming.empty() && whole_here(target_incoming.front());
    if(whole_target && target_incoming.size() > 1)
      throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                        part_name(p) + " meets parts meshed before it on two of its faces (" +
                          part_name(side_of(source_incoming.front(), p).second) + " on one, " +
                          part_name(side_of(target_incoming.front(), p).second) + " on the other), the second "
                          "shared with several parts: a target cap given whole takes one neighbour's mesh only");
    // The given meshes: the meshed neighbours' quadrilaterals on the shared surfaces (on a cap or
    // a linking side of theirs), node for node. Surfaces on one cap that share nodes (the tops of
    // two boxes side by side under a third) are one given mesh, so that its border, not theirs,
    // is what meets the cap's boundary.
    std::vector<std::vector<std::size_t>> given_nodes, given_target_nodes;
    for(const bool on_target : {false, true})
    {
      const std::vector<std::size_t>& surfaces = on_target ? target_incoming : source_incoming;
      std::vector<std::vector<Quad>> quads_of;
      for(std::size_t k : surfaces)
      {
        const std::size_t other = side_of(k, p).second;
        quads_of.push_back(quads_on_surface(other, side_of(k, other).first, p));
        report_.interfaces[k].quadrilaterals = quads_of.back().size();
      }
      std::vector<std::size_t> group(surfaces.size());
      for(std::size_t s = 0; s < group.size(); ++s) group[s] = s;
      const auto root = [&](std::size_t s) {
        while(group[s] != s) s = group[s] = group[group[s]];
        return s;
      };
      std::map<std::size_t, std::size_t> surface_of_node;
      for(std::size_t s = 0; s < surfaces.size(); ++s)
        for(const Quad& q : quads_of[s])
          for(std::size_t v : q)
          {
            const auto found = surface_of_node.emplace(v, s);
            if(!found.second) group[root(s)] = root(found.first->second);
          }
      for(std::size_t r = 0; r < surfaces.size(); ++r)
      {
        if(root(r) != r) continue;
        std::vector<Quad> quads;
        for(std::size_t s = 0; s < surfaces.size(); ++s)
          if(root(s) == r) quads.insert(quads.end(), quads_of[s].begin(), quads_of[s].end());
        std::vector<std::size_t> nodes;
        Given_cap_mesh<Point_3> given = given_mesh_of(quads, nodes);
        if(on_target)
        {
          if(whole_target) settings.given_target_cap = std::move(given);
          else settings.given_target_meshes.push_back(std::move(given));
          given_target_nodes.push_back(std::move(nodes));
          continue;
        }
        // The cap around a neighbour's face grades from that face's edges (measured on the
        // randomized pins of make_assemblies.py --family: min 0.35-0.69 without it).
        add_border_edge_sizes(given, settings.local_sizes);
        settings.given_source_meshes.push_back(std::move(given));
        given_nodes.push_back(std::move(nodes));
      }
    }
    // A linking side's given mesh: the neighbour's quadrilaterals on the face, as they are.
    std::vector<std::vector<std::size_t>> given_side_nodes;
    for(std::size_t k : side_incoming)
    {
      const std::size_t other = side_of(k, p).second;
      const std::vector<Quad> quads = quads_on_surface(other, side_of(k, other).first, p);
      report_.interfaces[k].quadrilaterals = quads.size();
      report_.interfaces[k].role = "a linking side of " + part_name(p) + ", given";
      given_side_nodes.emplace_back();
      settings.given_side_meshes.push_back(given_mesh_of(quads, given_side_nodes.back()));
    }
    if(!source_incoming.empty()) settings.source_near = point_on(p, side_of(source_incoming.front(), p).first);
    if(!target_incoming.empty()) settings.target_near = point_on(p, side_of(target_incoming.front(), p).first);

    Part_visitor<Visitor> visitor{visitor_, part_name(p), visitor_lock};
    Solid_sweep_report& report = report_.parts[p];
    Solid_sweep<Point_3, Part_visitor<Visitor>> sweep(parts_[p], settings, report, visitor);
    Hexahedral_mesh_3<Point_3> hexahedra;
    try { hexahedra = sweep.run(); }
    catch(const Sweep_error& e)
    {
      throw Sweep_error(e.code(), part_name(p) + ": " + e.what());
    }

    // The surfaces shared with meshed parts must be on its caps, as given.
    for(const bool target : {false, true})
    {
      const std::size_t cap = target ? report.target_face : report.source_face;
      std::vector<std::size_t> cap_faces;
      for(std::size_t f = 0; f < report.face_of_triangle.size(); ++f)
        if(report.face_of_triangle[f] == cap) cap_faces.push_back(f);
      for(std::size_t k : target ? target_incoming : source_incoming)
      {
        const auto mine = side_of(k, p).first;
        if(!std::includes(cap_faces.begin(), cap_faces.end(), mine.begin(), mine.end()))
          throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                            part_name(p) + ": its face shared with " + part_name(side_of(k, p).second) + " is not on its " +
                              (target ? "target" : "source") + " cap (" + report.description + ")");
      }
    }
    return Swept_part{std::move(hexahedra), sweep.given_node_of_source_node(), sweep.given_node_of_target_node(),
                      sweep.given_side_nodes(), std::move(given_nodes), std::move(given_target_nodes),
                      std::move(given_side_nodes)};
  }

  // Part p's nodes into the assembly's: the source cap's given nodes are the neighbours', the
  // target cap (the last level, cap node i at m N + i) keeps the given target nodes, a given
  // linking side its nodes at every level.
  void add_to_assembly(std::size_t p, const Swept_part& swept)
  {
    const Hexahedral_mesh_3<Point_3>& hexahedra = swept.hexahedra;
    const auto& given_of = swept.given_of_source;
    const auto& given_on_target = swept.given_of_target;
    const auto& given_nodes = swept.given_nodes;
    const auto& given_target_nodes = swept.given_target_nodes;
    const auto& given_side_nodes = swept.given_side_nodes;
    const std::size_t cap_nodes = given_of.size(), target_level = hexahedra.number_of_vertices() - cap_nodes;
    CGAL_assertion(target_level % cap_nodes == 0);
    std::vector<std::size_t> node(hexahedra.number_of_vertices(), std::size_t(-1));
    // A node given twice (by a cap's neighbour and a side's, or by two sides') is one node that
    // two parts meshed apart both made on the curve they share without sharing a face.
    std::size_t made_twice = 0;
    Bbox_3 box;
    for(auto v : parts_[p].vertices()) box += parts_[p].point(v).bbox();
    const double tolerance = 1e-6 * diagonal_of(box);
    const auto take = [&](std::size_t i, std::size_t given) {
      given = kept_node(given);
      if(node[i] == std::size_t(-1)) node[i] = given;
      else if(node[i] != given)
      {
        if(!(CGAL::squared_distance(points_[node[i]], points_[given]) <= tolerance * tolerance))
          throw Sweep_error(Error_code::ASSEMBLY_MISMATCH, part_name(p) + ": two neighbours give it different nodes at one place "
                                                           "(their meshes do not meet on the curve they share)");
        const std::size_t keep = std::min(node[i], given), drop = std::max(node[i], given);
        kept_node_of_.resize(points_.size(), std::size_t(-1));
        kept_node_of_[drop] = keep;
        node[i] = keep;
        ++made_twice;
      }
    };
    // The given linking sides' nodes: they are the neighbours' at every level.
    for(const std::array<std::size_t, 3>& at : swept.side_nodes)
    {
      const std::size_t given = given_side_nodes[at[1]][at[2]];
      if(!(CGAL::squared_distance(hexahedra.point(at[0]), points_[given]) <= tolerance * tolerance))
        throw Sweep_error(Error_code::ASSEMBLY_MISMATCH, part_name(p) + ": internal error: a node of its given linking side is "
                                                         "not where the neighbour made it");
      take(at[0], given);
    }
    for(std::size_t i = 0; i < node.size(); ++i)
    {
      if(i < cap_nodes && given_of[i].first != std::size_t(-1)) take(i, given_nodes[given_of[i].first][given_of[i].second]);
      if(i >= target_level && given_on_target[i - target_level].first != std::size_t(-1))
      {
        const auto& at = given_on_target[i - target_level];
        take(i, given_target_nodes[at.first][at.second]);
      }
      if(node[i] != std::size_t(-1)) continue;
      node[i] = points_.size();
      points_.push_back(hexahedra.point(i));
    }
    if(made_twice > 0)
    {
      for(std::size_t& n : node) n = kept_node(n);
      forget_dropped_nodes();
      report_.nodes_made_twice += made_twice;
      stage(part_name(p), std::to_string(made_twice) + " nodes that parts meshed apart made each on a curve they share "
                                                       "(touching along it only) taken as one");
    }
    check_number_of_vertices_fits<Hexahedral_mesh_3<Point_3>>(points_.size());
    typedef typename Hexahedral_mesh_3<Point_3>::Index Index;
    for(const auto& h : hexahedra.hexahedra())
    {
      typename Hexahedral_mesh_3<Point_3>::Hexahedron g;
      for(int i = 0; i < 8; ++i) g[i] = Index(node[h[i]]);
      hexahedra_.push_back(g);
      blocks_.push_back(p + 1);
    }
    const std::size_t first_hexahedron = hexahedra_.size() - hexahedra.number_of_hexahedra();
    for(auto quad : hexahedra.boundary_quads())
    {
      Quad nodes;
      for(int i = 0; i < 4; ++i) quad.vertices[i] = Index(nodes[i] = node[quad.vertices[i]]);
      quad.hexahedron += first_hexahedron;
      quads_of_part_[p].push_back(nodes);
      boundary_quads_.push_back(quad);
    }
    report_.hexahedra_of_part[p] = hexahedra.number_of_hexahedra();
    meshed_[p] = true;
  }

  // The node kept for `n`, where two parts made one node each (n itself otherwise).
  std::size_t kept_node(std::size_t n) const
  {
    while(n < kept_node_of_.size() && kept_node_of_[n] != std::size_t(-1)) n = kept_node_of_[n];
    return n;
  }

  // The meshed parts' hexahedra and quadrilaterals name the kept nodes only; the dropped points
  // stay in points_ until merged_mesh() leaves them out.
  void forget_dropped_nodes()
  {
    for(auto& h : hexahedra_)
      for(auto& v : h) v = typename Hexahedral_mesh_3<Point_3>::Index(kept_node(std::size_t(v)));
    for(auto& q : boundary_quads_)
      for(auto& v : q.vertices) v = typename Hexahedral_mesh_3<Point_3>::Index(kept_node(std::size_t(v)));
    for(auto& quads : quads_of_part_)
      for(Quad& q : quads)
        for(std::size_t& v : q) v = kept_node(v);
  }

  // The parts' meshes as one: the quadrilaterals met twice (one from each side of a shared
  // surface) are inside the assembly and leave its boundary.
  Hexahedral_mesh_3<Point_3> merged_mesh()
  {
    std::map<std::array<Hexahedral_mesh_index, 4>, std::vector<std::size_t>> by_nodes;
    for(std::size_t q = 0; q < boundary_quads_.size(); ++q)
    {
      std::array<Hexahedral_mesh_index, 4> key = boundary_quads_[q].vertices;
      std::sort(key.begin(), key.end());
      by_nodes[key].push_back(q);
    }
    std::vector<bool> inside(boundary_quads_.size(), false);
    for(const auto& entry : by_nodes)
    {
      if(entry.second.size() == 1) continue;
      if(entry.second.size() > 2 || blocks_[boundary_quads_[entry.second[0]].hexahedron] ==
                                      blocks_[boundary_quads_[entry.second[1]].hexahedron])
        throw Sweep_error(Error_code::ASSEMBLY_MISMATCH, "internal error: a boundary quadrilateral of the assembly is met "
                                                         "more than once on one side");
      for(std::size_t q : entry.second) inside[q] = true;
    }
    Hexahedral_mesh_3<Point_3> mesh;
    if(report_.nodes_made_twice > 0)
    {
      // Without the nodes dropped: the others renumbered in order.
      std::vector<std::size_t> renumbered(points_.size(), std::size_t(-1));
      std::vector<Point_3> kept;
      for(std::size_t n = 0; n < points_.size(); ++n)
        if(kept_node(n) == n)
        {
          renumbered[n] = kept.size();
          kept.push_back(points_[n]);
        }
      points_.swap(kept);
      for(auto& h : hexahedra_)
        for(auto& v : h) v = typename Hexahedral_mesh_3<Point_3>::Index(renumbered[std::size_t(v)]);
      for(std::size_t q = 0; q < boundary_quads_.size(); ++q)
        for(auto& v : boundary_quads_[q].vertices) v = typename Hexahedral_mesh_3<Point_3>::Index(renumbered[std::size_t(v)]);
    }
    mesh.points() = std::move(points_);
    mesh.hexahedra() = std::move(hexahedra_);
    mesh.block_ids() = std::move(blocks_);
    for(std::size_t q = 0; q < boundary_quads_.size(); ++q)
      if(!inside[q]) mesh.boundary_quads().push_back(boundary_quads_[q]);
    return mesh;
  }

  std::vector<Mesh> parts_; // imprinted where they touch
  const Solid_sweep_settings<Point_3>& settings_;
  Assembly_sweep_report& report_;
  Visitor& visitor_;
  std::vector<Shared_surface> surfaces_;
  std::vector<Surface_patches<Mesh>> patches_;
  std::vector<Feature_edges<Point_3>> feature_edges_;
  std::vector<bool> whole_in_first_, whole_in_second_;
  std::vector<bool> meshed_; // by part: swept already
  std::vector<std::vector<Quad>> quads_of_part_; // each meshed part's boundary quadrilaterals
  std::vector<Point_3> points_;
  std::vector<std::size_t> kept_node_of_; // by node: the node kept for it where two were made, or -1
  std::vector<typename Hexahedral_mesh_3<Point_3>::Hexahedron> hexahedra_;
  std::vector<std::size_t> blocks_;
  std::vector<typename Hexahedral_mesh_3<Point_3>::Boundary_quad> boundary_quads_;
};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_ASSEMBLY_SWEEP_H
