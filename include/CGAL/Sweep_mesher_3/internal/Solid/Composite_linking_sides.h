// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_COMPOSITE_LINKING_SIDES_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_COMPOSITE_LINKING_SIDES_H

// Composite linking sides: side faces stacked along the sweep (a shaft's cylinder, groove and
// cylinder; a wall under its fillet; a bore between two chamfers) are one linking side of the
// sweep, as Cubit's composite faces are. For a candidate pair of caps S and T, the sweep height
// h is the harmonic function on the other triangles with h = 0 on S and h = 1 on T; a chain of
// sharp edges between two side faces runs across the sweep when it follows the level lines of h
// rather than its gradient, and the faces it separates are merged. Chains along the gradient
// (the edges between the linking sides of a box, a fillet's miter) stay.
// Input: a closed triangle mesh, its patches and the caps. Output: the sharp-edge marks without
// the chains across the sweep, or why the caps are no one-to-one sweep (a side plane parallel to
// both caps at a third height: a step, a head).

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// A chain runs across the sweep when the mean |cos| of the angle between it and the gradient of
// the sweep height is below 0.5 (more than 60 degrees from the sweep direction): the stacked
// faces' borders of the bundled CAD parts measure below 0.1, the edges between linking sides,
// miters of corner fillets included, above 0.7 (test_sweep_topology, composite sides).
constexpr double stacked_chain_max_alignment = 0.5;
// Chains are measured between junctions and between the vertices where they turn by more than
// this (degrees): the corners of a planar wall whose every edge is filleted. A triangulated
// circle turns by 360 / n at each vertex (22.5 degrees at 16 per turn); cut into more pieces, its
// pieces still run across the sweep.
constexpr double stacked_chain_max_turn = 40.;
// A face is planar when every triangle normal is within 2 degrees of its mean normal; two planes
// are parallel within 10 degrees.
constexpr double planar_face_max_angle = 2.;
constexpr double parallel_planes_max_angle = 10.;

// A triangle's normal, of length twice its area (the patches' mean normals sum these).
template <class TriangleMesh>
Eigen::Vector3d doubled_area_normal(const TriangleMesh& mesh, typename boost::graph_traits<TriangleMesh>::face_descriptor f)
{
  const auto vpm = get(CGAL::vertex_point, mesh);
  const auto at = [&](auto v) {
    const auto& p = get(vpm, v);
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  const auto h = halfedge(f, mesh);
  const Eigen::Vector3d a = at(source(h, mesh)), b = at(target(h, mesh)), c = at(target(next(h, mesh), mesh));
  return (b - a).cross(c - a);
}

// The unit normal of a patch (its faces) when it is planar: every triangle normal within
// planar_face_max_angle of their area-weighted mean; zero otherwise.
template <class TriangleMesh, class FaceRange>
Eigen::Vector3d planar_patch_normal(const TriangleMesh& mesh, const FaceRange& faces)
{
  const auto normal = [&](auto f) { return doubled_area_normal(mesh, f); };
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(auto f : faces) mean += normal(f);
  if(mean.norm() == 0) return mean;
  mean.normalize();
  const double cos_max = std::cos(planar_face_max_angle * CGAL_PI / 180.);
  for(auto f : faces)
  {
    const Eigen::Vector3d n = normal(f);
    if(n.norm() > 0 && n.dot(mean) < cos_max * n.norm()) return Eigen::Vector3d::Zero();
  }
  return mean;
}

// What merge_stacked_side_faces() found for one pair of caps.
struct Stacked_side_faces
{
  std::vector<bool> edge_is_sharp; // the patches' marks without the chains across the sweep
  std::size_t merged_chains = 0;   // chains of sharp edges removed
  // Planar side patches parallel to a planar cap: a face the sweep can only cross level (a nut's
  // top made a linking face when its fillet band is the target cap), so its layers end thin.
  std::size_t planar_sides_parallel_to_a_cap = 0;
  std::vector<bool> vertex_on_merged_chain; // by vertex index: its angle in a face measures a crease
  std::string not_one_to_one;      // non-empty: why the caps are no one-to-one sweep
};

template <class TriangleMesh, class Patches>
class Stacked_side_merger
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;

public:
  Stacked_side_merger(const TriangleMesh& mesh, const Patches& patches)
    : mesh_(mesh), patches_(patches), vertex_index_(CGAL::get_initialized_vertex_index_map(mesh))
  {
    std::size_t bound = 0;
    for(vertex_descriptor v : vertices(mesh)) bound = (std::max)(bound, std::size_t(get(vertex_index_, v)) + 1);
    point_.resize(bound);
    const auto vpm = get(CGAL::vertex_point, mesh);
    for(vertex_descriptor v : vertices(mesh))
    {
      const auto& p = get(vpm, v);
      point_[get(vertex_index_, v)] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    }
    plane_normal_.reserve(patches.patches.size());
    for(const auto& patch : patches.patches) plane_normal_.push_back(planar_patch_normal(mesh, patch.faces));
  }

  Stacked_side_faces merge(std::size_t s, std::size_t t) const
  {
    Stacked_side_faces result;
    result.edge_is_sharp = patches_.edge_is_sharp;
    result.not_one_to_one = plane_at_a_third_height(s, t);
    if(!result.not_one_to_one.empty()) return result;
    result.planar_sides_parallel_to_a_cap = planar_sides_parallel_to_a_cap(s, t);
    const std::vector<double> h = sweep_height(s, t);
    if(h.empty()) return result;

    // Sharp edges between side triangles, grouped into chains between junctions (a vertex with
    // other than two such edges, or on a cap).
    const auto is_side = [&](face_descriptor f) { const std::size_t p = patches_.patch_of(f); return p != s && p != t; };
    const auto index = [&](vertex_descriptor v) { return std::size_t(get(vertex_index_, v)); };
    const auto is_side_chain_edge = [&](edge_descriptor e) {
      const halfedge_descriptor g = halfedge(e, mesh_);
      return patches_.edge_is_sharp[get(patches_.edge_index_map, e)] && is_side(face(g, mesh_)) &&
             is_side(face(opposite(g, mesh_), mesh_));
    };
    std::vector<int> degree(point_.size(), 0);
    std::vector<std::array<std::size_t, 2>> chain_neighbours(point_.size());
    for(edge_descriptor e : edges(mesh_))
      if(is_side_chain_edge(e))
      {
        const std::size_t a = index(source(halfedge(e, mesh_), mesh_)), b = index(target(halfedge(e, mesh_), mesh_));
        if(degree[a] < 2) chain_neighbours[a][std::size_t(degree[a])] = b;
        if(degree[b] < 2) chain_neighbours[b][std::size_t(degree[b])] = a;
        ++degree[a];
        ++degree[b];
      }
    // A chain also ends where it turns sharply: a planar wall's border with the fillets round it
    // is one closed chain, across the sweep at top and bottom and along it at the sides.
    const double cos_turn = std::cos(stacked_chain_max_turn * CGAL_PI / 180.);
    const auto turns_sharply = [&](std::size_t v) {
      const Eigen::Vector3d in = point_[v] - point_[chain_neighbours[v][0]], out = point_[chain_neighbours[v][1]] - point_[v];
      return in.norm() > 0 && out.norm() > 0 && in.dot(out) < cos_turn * in.norm() * out.norm();
    };
    const auto is_junction = [&](vertex_descriptor v) {
      const std::size_t i = index(v);
      return degree[i] != 2 || on_cap_[i] || turns_sharply(i);
    };

    std::vector<bool> visited(result.edge_is_sharp.size(), false);
    result.vertex_on_merged_chain.assign(point_.size(), false);
    for(edge_descriptor first : edges(mesh_))
    {
      if(!is_side_chain_edge(first) || visited[get(patches_.edge_index_map, first)]) continue;
      // Walk both ways from `first` to the chain's ends.
      std::vector<edge_descriptor> chain{first};
      visited[get(patches_.edge_index_map, first)] = true;
      for(halfedge_descriptor start : {halfedge(first, mesh_), opposite(halfedge(first, mesh_), mesh_)})
      {
        halfedge_descriptor current = start;
        while(!is_junction(target(current, mesh_)))
        {
          halfedge_descriptor following = current;
          bool found = false;
          for(halfedge_descriptor g : halfedges_around_source(target(current, mesh_), mesh_))
          {
            const edge_descriptor e = edge(g, mesh_);
            if(is_side_chain_edge(e) && !visited[get(patches_.edge_index_map, e)]) { following = g; found = true; break; }
          }
          if(!found) break; // a closed chain, back at its start
          visited[get(patches_.edge_index_map, edge(following, mesh_))] = true;
          chain.push_back(edge(following, mesh_));
          current = following;
        }
      }
      double rise = 0, expected = 0;
      for(edge_descriptor e : chain)
      {
        const halfedge_descriptor g = halfedge(e, mesh_);
        const std::size_t a = index(source(g, mesh_)), b = index(target(g, mesh_));
        const double gradient = 0.5 * (gradient_norm(face(g, mesh_), h) + gradient_norm(face(opposite(g, mesh_), mesh_), h));
        rise += std::abs(h[b] - h[a]);
        expected += (point_[b] - point_[a]).norm() * gradient;
      }
      if(expected > 0 && rise < stacked_chain_max_alignment * expected)
      {
        for(edge_descriptor e : chain)
        {
          result.edge_is_sharp[get(patches_.edge_index_map, e)] = false;
          for(vertex_descriptor v : {source(halfedge(e, mesh_), mesh_), target(halfedge(e, mesh_), mesh_)})
            result.vertex_on_merged_chain[index(v)] = true;
        }
        ++result.merged_chains;
      }
    }
    return result;
  }

  // Whether the patches `s` and `t` share a vertex (then they are no caps of one sweep).
  bool caps_touch(std::size_t s, std::size_t t) const
  {
    std::vector<bool> on_s(point_.size(), false);
    for(face_descriptor f : patches_.patches[s].faces)
      for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh_), mesh_)) on_s[get(vertex_index_, v)] = true;
    for(face_descriptor f : patches_.patches[t].faces)
      for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh_), mesh_))
        if(on_s[get(vertex_index_, v)]) return true;
    return false;
  }

private:
  Eigen::Vector3d corner(face_descriptor f, int k) const
  {
    halfedge_descriptor g = halfedge(f, mesh_);
    for(int i = 0; i < k; ++i) g = next(g, mesh_);
    return point_[get(vertex_index_, source(g, mesh_))];
  }

  // The unit normal of a planar patch, or zero when the patch is not planar.
  const Eigen::Vector3d& plane_normal(std::size_t p) const { return plane_normal_[p]; }

  static bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
  {
    return a.norm() > 0 && b.norm() > 0 && std::abs(a.dot(b)) >= std::cos(parallel_planes_max_angle * CGAL_PI / 180.);
  }

  std::size_t planar_sides_parallel_to_a_cap(std::size_t s, std::size_t t) const
  {
    std::size_t count = 0;
    for(std::size_t p = 0; p < patches_.patches.size(); ++p)
      if(p != s && p != t && (parallel(plane_normal(p), plane_normal(s)) || parallel(plane_normal(p), plane_normal(t))))
        ++count;
    return count;
  }

  Eigen::Vector3d centroid(std::size_t p) const
  {
    const auto& c = patches_.patches[p].centroid;
    return Eigen::Vector3d(CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z()));
  }

  // Why planar, parallel caps are no one-to-one sweep: a planar side face parallel to both,
  // strictly between them (a step, a head's underside). Empty when there is none.
  std::string plane_at_a_third_height(std::size_t s, std::size_t t) const
  {
    const Eigen::Vector3d& ns = plane_normal(s);
    if(!parallel(ns, plane_normal(t))) return std::string();
    const double hs = ns.dot(centroid(s)), ht = ns.dot(centroid(t));
    if(!(std::abs(ht - hs) > 0)) return std::string(); // caps in one plane (a U): no heights between
    for(std::size_t p = 0; p < patches_.patches.size(); ++p)
    {
      if(p == s || p == t || !parallel(plane_normal(p), ns)) continue;
      const double fraction = (ns.dot(centroid(p)) - hs) / (ht - hs);
      if(fraction <= 0.01 || fraction >= 0.99) continue;
      std::ostringstream why;
      why << "face " << p << " is a plane parallel to the caps " << s << " and " << t << ", "
          << std::lround(100 * fraction) << " % of the way from " << s << " to " << t
          << ": the solid has caps at three heights (a step or a head), so it is not one-to-one sweepable; "
             "it needs a many-to-one sweep or a cut into pieces at that face";
      return why.str();
    }
    return std::string();
  }

  // The sweep height: harmonic (cotangent weights, clamped at zero so that the discrete maximum
  // principle holds) on the vertices of the side triangles, 0 on the source cap's vertices and
  // 1 on the target's; NaN elsewhere. Empty when the caps touch.
  std::vector<double> sweep_height(std::size_t s, std::size_t t) const
  {
    const std::size_t n = point_.size();
    std::vector<double> h(n, std::numeric_limits<double>::quiet_NaN());
    on_cap_.assign(n, false);
    std::vector<int> cap(n, -1);
    for(std::size_t c : {s, t})
      for(face_descriptor f : patches_.patches[c].faces)
        for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh_), mesh_))
        {
          const std::size_t i = get(vertex_index_, v);
          if(cap[i] >= 0 && cap[i] != int(c == t)) return std::vector<double>();
          cap[i] = int(c == t);
        }
    std::vector<int> unknown(n, -1);
    int unknowns = 0;
    std::vector<face_descriptor> side;
    for(face_descriptor f : faces(mesh_))
    {
      const std::size_t p = patches_.patch_of(f);
      if(p == s || p == t) continue;
      side.push_back(f);
      for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh_), mesh_))
      {
        const std::size_t i = get(vertex_index_, v);
        if(cap[i] >= 0) { h[i] = cap[i]; on_cap_[i] = true; }
        else if(unknown[i] < 0) unknown[i] = unknowns++;
      }
    }
    if(unknowns == 0) return h;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
    for(face_descriptor f : side)
      for(int k = 0; k < 3; ++k)
      {
        // The edge opposite corner k, weighted by the cotangent at k.
        const Eigen::Vector3d o = corner(f, k), a = corner(f, (k + 1) % 3), b = corner(f, (k + 2) % 3);
        const Eigen::Vector3d u = a - o, w = b - o;
        const double sine = u.cross(w).norm();
        const double weight = sine > 0 ? (std::max)(0., 0.5 * u.dot(w) / sine) : 0.;
        if(weight == 0) continue;
        halfedge_descriptor g = halfedge(f, mesh_);
        for(int i = 0; i < (k + 1) % 3; ++i) g = next(g, mesh_);
        const std::size_t ia = get(vertex_index_, source(g, mesh_)), ib = get(vertex_index_, target(g, mesh_));
        for(auto [i, j] : {std::make_pair(ia, ib), std::make_pair(ib, ia)})
        {
          if(unknown[i] < 0) continue;
          entries.emplace_back(unknown[i], unknown[i], weight);
          if(unknown[j] >= 0) entries.emplace_back(unknown[i], unknown[j], -weight);
          else rhs[unknown[i]] += weight * h[j];
        }
      }
    // A tiny diagonal keeps side vertices without any positive weight (needles) solvable.
    for(int i = 0; i < unknowns; ++i) entries.emplace_back(i, i, 1e-12);
    Eigen::SparseMatrix<double> A(unknowns, unknowns);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if(solver.info() != Eigen::Success) return std::vector<double>();
    const Eigen::VectorXd x = solver.solve(rhs);
    for(std::size_t i = 0; i < n; ++i)
      if(unknown[i] >= 0) h[i] = x[unknown[i]];
    return h;
  }

  // |grad h| on the triangle `f` (h linear on it).
  double gradient_norm(face_descriptor f, const std::vector<double>& h) const
  {
    halfedge_descriptor g = halfedge(f, mesh_);
    const std::size_t i0 = get(vertex_index_, source(g, mesh_)), i1 = get(vertex_index_, target(g, mesh_)),
                      i2 = get(vertex_index_, target(next(g, mesh_), mesh_));
    if(std::isnan(h[i0]) || std::isnan(h[i1]) || std::isnan(h[i2])) return 0;
    const Eigen::Vector3d e1 = point_[i1] - point_[i0], e2 = point_[i2] - point_[i0];
    const Eigen::Vector3d n = e1.cross(e2);
    const double twice_area = n.norm();
    if(twice_area == 0) return 0;
    // grad h = ((h1 - h0) (e2 x n) + (h2 - h0) (n x e1)) / |n|^2
    const Eigen::Vector3d grad = ((h[i1] - h[i0]) * e2.cross(n) + (h[i2] - h[i0]) * n.cross(e1)) / (twice_area * twice_area);
    return grad.norm();
  }

  const TriangleMesh& mesh_;
  const Patches& patches_;
  typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type vertex_index_;
  std::vector<Eigen::Vector3d> point_;
  std::vector<Eigen::Vector3d> plane_normal_; // by patch: planar_patch_normal()
  mutable std::vector<bool> on_cap_;
};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_COMPOSITE_LINKING_SIDES_H
