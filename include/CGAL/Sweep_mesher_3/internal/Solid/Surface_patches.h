// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SURFACE_PATCHES_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SURFACE_PATCHES_H

#include <CGAL/license/Sweep_mesher_3.h>

// The faces (patches) of a closed triangle mesh between its sharp edges, each with its boundary
// loops, their logical sides (split at corners) and the patch across each side.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Cylindrical_regions.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Planar_regions.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Solid
/// Default bound, in degrees, on the angle between the normals of two adjacent triangles above
/// which their common edge is sharp and separates two faces (patches). 40 degrees keeps a
/// coarsely tessellated smooth surface (a 10-gon cylinder turns by 36 degrees per edge) in one
/// piece while the usual junctions between caps and sides (60 to 90 degrees) are cut.
constexpr double default_sharp_edge_angle = 40.;

/// \ingroup PkgSweepMesher3Solid
/// Default bound, in degrees, on how far the interior angle of a patch at a vertex of its
/// boundary may differ from 180 degrees before the vertex is a corner even though the
/// neighbouring patch is the same on both sides.
constexpr double default_corner_angle = 30.;

/// \ingroup PkgSweepMesher3Solid
/// The faces (patches) of a closed triangle mesh split along its sharp edges, with their
/// boundary loops and logical sides.
///
/// Orientation: every loop is a cycle of halfedges of the patch itself (`face(h)` is in the
/// patch, `target(h[k]) == source(h[k+1])`), running counterclockwise around the patch seen
/// from outside the solid (the orientation of an outward-oriented mesh). The neighbour of a
/// halfedge `h` is the patch of `face(opposite(h))`; it may be the patch itself where a sharp
/// crease ends inside a patch.
///
/// A vertex of a loop is a *corner* when the neighbour changes there, or when the interior
/// angle of the patch at that vertex (the sum of its triangle angles between the two loop
/// edges) differs from 180 degrees by more than `corner_angle`. The *logical sides* of a
/// loop are its maximal chains between consecutive corners.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with an internal
///         vertex point map, such as `CGAL::Surface_mesh<Point_3>` (without removed elements)
template <class TriangleMesh>
struct Surface_patches
{
  /// vertex descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// halfedge descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  /// face descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// point type of the mesh vertices
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;
  /// face index map used to index `face_patch`
  typedef typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type Face_index_map;
  /// a path of halfedges, each starting where the previous one ends
  typedef std::vector<halfedge_descriptor> Halfedge_chain;

  /// A logical side: a maximal chain of a loop between two consecutive corners.
  struct Logical_side
  {
    Halfedge_chain halfedges; ///< halfedges of the patch, in the loop's direction
    std::size_t neighbour;    ///< the patch on the other side of every halfedge of the chain
  };

  /// A boundary loop of a patch.
  struct Boundary_loop
  {
    /// the cycle of halfedges of the patch; when the loop has corners it starts at the first one
    Halfedge_chain halfedges;
    /// the logical sides in loop order: side `i` starts at `corners[i]`; a loop without corner
    /// has one side, the whole loop
    std::vector<Logical_side> sides;
    /// the corner vertices in loop order (empty for a smooth loop along one neighbour)
    std::vector<vertex_descriptor> corners;
  };

  /// A patch: a maximal set of triangles connected through edges that are not sharp.
  struct Patch
  {
    std::vector<face_descriptor> faces; ///< its triangles
    /// its boundary loops, by decreasing number of edges (the outer loop of a planar cap first)
    std::vector<Boundary_loop> loops;
    double area = 0;                    ///< the sum of the triangle areas
    Point_3 centroid;                   ///< the area-weighted centroid of the triangles
    /// the number of logical sides over all loops
    std::size_t number_of_logical_sides() const
    {
      std::size_t n = 0;
      for(const Boundary_loop& loop : loops) n += loop.sides.size();
      return n;
    }
  };

  /// the patches, indexed by patch id; "face k" in messages is `patches[k]`
  std::vector<Patch> patches;
  /// the patch id of every triangle, indexed by `get(face_index_map, f)`; see `patch_of()`
  std::vector<std::size_t> face_patch;
  /// the face index map that indexes `face_patch`
  Face_index_map face_index_map;
  /// the sharp-edge angle used, in degrees
  double sharp_edge_angle = default_sharp_edge_angle;
  /// the corner angle used, in degrees
  double corner_angle = default_corner_angle;
  /// whether planar regions were separated from their smooth neighbours
  bool planar_regions_separated = false;
  /// whether cylindrical regions were separated from their smooth neighbours too
  bool cylindrical_regions_separated = false;
  /// how many cylindrical regions that pass separated (0 when none or not asked)
  std::size_t cylindrical_regions = 0;
  /// whether side faces stacked along the sweep were merged into composite linking faces
  bool stacked_faces_merged = false;
  /// the edge index map that indexes `edge_is_sharp`
  typedef typename CGAL::GetInitializedEdgeIndexMap<TriangleMesh>::const_type Edge_index_map;
  /// the edge index map that indexes `edge_is_sharp`
  Edge_index_map edge_index_map;
  /// whether each edge bounds patches (or is a crease inside one), indexed by `get(edge_index_map, e)`
  std::vector<bool> edge_is_sharp;

  /// the patch id of the triangle `f`
  std::size_t patch_of(face_descriptor f) const { return face_patch[get(face_index_map, f)]; }
};

namespace internal {

template <class Point_3>
double squared_distance_3(const Point_3& a, const Point_3& b)
{
  const double dx = CGAL::to_double(a.x()) - CGAL::to_double(b.x());
  const double dy = CGAL::to_double(a.y()) - CGAL::to_double(b.y());
  const double dz = CGAL::to_double(a.z()) - CGAL::to_double(b.z());
  return dx * dx + dy * dy + dz * dz;
}

// The angle at `v` between the directions to `a` and `b`, in degrees.
template <class Point_3>
double angle_in_degrees(const Point_3& v, const Point_3& a, const Point_3& b)
{
  double u[3] = {CGAL::to_double(a.x()) - CGAL::to_double(v.x()), CGAL::to_double(a.y()) - CGAL::to_double(v.y()),
                 CGAL::to_double(a.z()) - CGAL::to_double(v.z())};
  double w[3] = {CGAL::to_double(b.x()) - CGAL::to_double(v.x()), CGAL::to_double(b.y()) - CGAL::to_double(v.y()),
                 CGAL::to_double(b.z()) - CGAL::to_double(v.z())};
  const double dot = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * 180. / CGAL_PI;
}

// Creases that end inside a face (sharp edges with the same face on both sides, in a chain with
// a free end) would be slits, extra boundary loops; on triangulated smooth surfaces they are
// mostly artefacts of poor triangles. They are pruned from their free ends, so that only
// creases that join other sharp edges remain (the tip of a teardrop, from cap to cap).
template <class TriangleMesh, class EdgeIsSharpMap, class PatchIdMap>
void prune_free_creases(const TriangleMesh& mesh, EdgeIsSharpMap is_sharp, const PatchIdMap& patch_id)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  auto sharp_degree = get(CGAL::dynamic_vertex_property_t<std::size_t>(), mesh);
  for(vertex_descriptor v : vertices(mesh)) put(sharp_degree, v, 0);
  for(auto e : edges(mesh))
    if(get(is_sharp, e))
    {
      put(sharp_degree, source(e, mesh), get(sharp_degree, source(e, mesh)) + 1);
      put(sharp_degree, target(e, mesh), get(sharp_degree, target(e, mesh)) + 1);
    }
  const auto is_crease = [&](halfedge_descriptor h) {
    return get(is_sharp, edge(h, mesh)) && get(patch_id, face(h, mesh)) == get(patch_id, face(opposite(h, mesh), mesh));
  };
  std::vector<vertex_descriptor> free_ends;
  for(vertex_descriptor v : vertices(mesh))
    if(get(sharp_degree, v) == 1) free_ends.push_back(v);
  while(!free_ends.empty())
  {
    const vertex_descriptor v = free_ends.back();
    free_ends.pop_back();
    if(get(sharp_degree, v) != 1) continue;
    for(halfedge_descriptor h : halfedges_around_target(v, mesh))
      if(is_crease(h))
      {
        put(is_sharp, edge(h, mesh), false);
        put(sharp_degree, v, 0);
        const vertex_descriptor w = source(h, mesh);
        put(sharp_degree, w, get(sharp_degree, w) - 1);
        if(get(sharp_degree, w) == 1) free_ends.push_back(w);
        break;
      }
  }
}

// Clusters of at most this many triangles, of patches of at most 3 each, may be merged (below).
constexpr std::size_t max_island_triangles = 6;
// A cluster on several faces joins the one it meets at less than this (degrees), when it meets
// every other one at more.
constexpr double weak_island_border = 60.;

// A few triangles whose every edge is sharp: on a triangulated CAD surface, a sliver or a spike
// of the triangulation, not a face a designer drew (measured on lofts meshed by Gmsh: single
// triangles at 40 to 84 degrees to all their neighbours, which left the side face with extra
// loops or logical sides, or were taken as caps). A cluster of adjacent patches of at most 3
// triangles each, 6 in all, is merged into the patch round it when its border meets only that
// one, or into the one patch it meets at a weak crease (every border edge with it under 60
// degrees) when it meets all the others at strong ones (a triangle bent off a side at 45
// degrees, square to the cap). A small face between two faces it meets alike (a chamfer strip
// of 2 triangles, at 45 degrees to both) stays. The edges between the merged triangles and their
// patch are no longer sharp. Returns the number of clusters merged.
template <class TriangleMesh, class EdgeIsSharpMap, class PatchIdMap>
std::size_t merge_triangle_islands(const TriangleMesh& mesh, EdgeIsSharpMap is_sharp, PatchIdMap patch_id,
                                   std::size_t number_of_patches)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const auto vpm = get(CGAL::vertex_point, mesh);
  std::vector<std::size_t> triangles(number_of_patches, 0);
  for(face_descriptor f : faces(mesh)) ++triangles[get(patch_id, f)];
  const auto is_small = [&](std::size_t p) { return triangles[p] <= 3; };
  // Clusters of small patches (union-find over the edges between two small patches).
  std::vector<std::size_t> root(number_of_patches);
  for(std::size_t p = 0; p < number_of_patches; ++p) root[p] = p;
  const auto find = [&](std::size_t p) {
    while(root[p] != p) p = root[p] = root[root[p]];
    return p;
  };
  const auto patch_of = [&](halfedge_descriptor h) { return std::size_t(get(patch_id, face(h, mesh))); };
  for(auto e : edges(mesh))
  {
    const std::size_t a = patch_of(halfedge(e, mesh)), b = patch_of(opposite(halfedge(e, mesh), mesh));
    if(a != b && is_small(a) && is_small(b)) root[find(a)] = find(b);
  }
  std::vector<std::size_t> cluster_triangles(number_of_patches, 0);
  for(std::size_t p = 0; p < number_of_patches; ++p)
    if(is_small(p)) cluster_triangles[find(p)] += triangles[p];
  const auto normal = [&](face_descriptor f) {
    const halfedge_descriptor h = halfedge(f, mesh);
    const auto p = get(vpm, source(h, mesh)), q = get(vpm, target(h, mesh)), r = get(vpm, target(next(h, mesh), mesh));
    const auto n = CGAL::cross_product(q - p, r - p);
    const double length = std::sqrt(CGAL::to_double(n.squared_length()));
    return std::array<double, 3>{CGAL::to_double(n.x()) / length, CGAL::to_double(n.y()) / length, CGAL::to_double(n.z()) / length};
  };
  // For each cluster (by its root): every patch it meets, with the largest dihedral angle there.
  std::vector<std::vector<std::pair<std::size_t, double>>> borders(number_of_patches);
  for(auto e : edges(mesh))
  {
    const halfedge_descriptor h = halfedge(e, mesh);
    for(const auto& [in, out] : {std::make_pair(h, opposite(h, mesh)), std::make_pair(opposite(h, mesh), h)})
    {
      const std::size_t inside = patch_of(in), outside = patch_of(out);
      if(!is_small(inside) || outside == inside || (is_small(outside) && find(outside) == find(inside))) continue;
      const std::array<double, 3> a = normal(face(in, mesh)), b = normal(face(out, mesh));
      const double angle = std::acos((std::max)(-1., (std::min)(1., a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))) * 180 / std::acos(-1.);
      auto& list = borders[find(inside)];
      auto it = std::find_if(list.begin(), list.end(), [&](const auto& x) { return x.first == outside; });
      if(it == list.end()) list.emplace_back(outside, angle);
      else it->second = (std::max)(it->second, angle);
    }
  }
  std::vector<std::size_t> merge_into(number_of_patches, number_of_patches);
  std::size_t merged = 0;
  for(std::size_t p = 0; p < number_of_patches; ++p)
  {
    if(!is_small(p) || find(p) != p || cluster_triangles[p] > max_island_triangles || borders[p].empty()) continue;
    std::size_t weak = 0, into = number_of_patches;
    for(const auto& [patch, angle] : borders[p])
      if(angle < weak_island_border) { ++weak; into = patch; }
    if(borders[p].size() == 1) into = borders[p][0].first;
    else if(weak != 1) continue;
    merge_into[p] = into;
    ++merged;
  }
  if(merged == 0) return 0;
  const auto target_of = [&](face_descriptor f) {
    const std::size_t p = get(patch_id, f);
    return is_small(p) ? merge_into[find(p)] : number_of_patches;
  };
  // The cluster's edges inside it and towards the patch it joins stop being sharp.
  for(auto e : edges(mesh))
  {
    const face_descriptor f = face(halfedge(e, mesh), mesh), g = face(opposite(halfedge(e, mesh), mesh), mesh);
    const std::size_t into_f = target_of(f), into_g = target_of(g);
    const std::size_t pf = get(patch_id, f), pg = get(patch_id, g);
    if((into_f < number_of_patches && (into_f == into_g || into_f == pg)) || (into_g < number_of_patches && into_g == pf))
      put(is_sharp, e, false);
  }
  for(face_descriptor f : faces(mesh))
    if(target_of(f) < number_of_patches) put(patch_id, f, target_of(f));
  return merged;
}

// The triangles of each patch, its area and its centroid.
template <class TriangleMesh, class PatchIdMap>
void measure_patches(const TriangleMesh& mesh, const PatchIdMap& patch_id, std::size_t number_of_patches,
                     Surface_patches<TriangleMesh>& result)
{
  typedef Surface_patches<TriangleMesh> Result;
  typedef typename Result::halfedge_descriptor halfedge_descriptor;
  typedef typename Result::face_descriptor face_descriptor;
  typedef typename Result::Point_3 Point_3;
  const auto vpm = get(CGAL::vertex_point, mesh);
  std::size_t index_bound = 0;
  for(face_descriptor f : faces(mesh))
    index_bound = (std::max)(index_bound, std::size_t(get(result.face_index_map, f)) + 1);
  result.face_patch.assign(index_bound, 0);
  result.patches.resize(number_of_patches);
  std::vector<std::array<double, 3>> weighted_centroid(number_of_patches, {{0., 0., 0.}});
  for(face_descriptor f : faces(mesh))
  {
    const std::size_t p = get(patch_id, f);
    result.face_patch[get(result.face_index_map, f)] = p;
    result.patches[p].faces.push_back(f);
    const halfedge_descriptor h = halfedge(f, mesh);
    const Point_3& a = get(vpm, source(h, mesh));
    const Point_3& b = get(vpm, target(h, mesh));
    const Point_3& c = get(vpm, target(next(h, mesh), mesh));
    // Area from the angle at b: |ba| |bc| sin / 2.
    const double area = 0.5 * std::sqrt(internal::squared_distance_3(a, b) * internal::squared_distance_3(c, b)) *
                        std::sin(internal::angle_in_degrees(b, a, c) * CGAL_PI / 180.);
    result.patches[p].area += area;
    weighted_centroid[p][0] += area * (CGAL::to_double(a.x()) + CGAL::to_double(b.x()) + CGAL::to_double(c.x())) / 3.;
    weighted_centroid[p][1] += area * (CGAL::to_double(a.y()) + CGAL::to_double(b.y()) + CGAL::to_double(c.y())) / 3.;
    weighted_centroid[p][2] += area * (CGAL::to_double(a.z()) + CGAL::to_double(b.z()) + CGAL::to_double(c.z())) / 3.;
  }
  for(std::size_t p = 0; p < number_of_patches; ++p)
  {
    const double w = result.patches[p].area > 0 ? result.patches[p].area : 1.;
    result.patches[p].centroid =
      Point_3(weighted_centroid[p][0] / w, weighted_centroid[p][1] / w, weighted_centroid[p][2] / w);
  }
}

// The patches of `mesh` between the edges marked in `is_sharp` (which loses the creases that end
// inside a patch), with their loops, corners and logical sides; the body of
// make_surface_patches(), also used on the sharp edges that remain once stacked side faces are
// merged (internal/Composite_linking_sides.h).
// `no_angle_corner`, when given and true at a vertex index, keeps that vertex from being a corner
// by its interior angle alone (the ends of merged chains, where the angle measures the crease).
template <class TriangleMesh, class EdgeIsSharpMap>
Surface_patches<TriangleMesh> surface_patches_of_sharp_edges(const TriangleMesh& mesh, EdgeIsSharpMap is_sharp,
                                                             double corner_angle,
                                                             const std::vector<bool>* no_angle_corner = nullptr)
{
  const auto vertex_index = CGAL::get_initialized_vertex_index_map(mesh);
  const auto angle_may_make_a_corner = [&](auto v) {
    return no_angle_corner == nullptr || !(*no_angle_corner)[get(vertex_index, v)];
  };
  typedef Surface_patches<TriangleMesh> Result;
  typedef typename Result::halfedge_descriptor halfedge_descriptor;

  Result result;
  result.corner_angle = corner_angle;
  result.face_index_map = CGAL::get_initialized_face_index_map(mesh);
  const auto vpm = get(CGAL::vertex_point, mesh);
  auto patch_id = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  const std::size_t number_of_patches =
    Polygon_mesh_processing::connected_components(mesh, patch_id, parameters::edge_is_constrained_map(is_sharp));

  prune_free_creases(mesh, is_sharp, patch_id);
  measure_patches(mesh, patch_id, number_of_patches, result);

  // Boundary loops. A sharp edge bounds the patch even when the same patch lies on both sides
  // (a crease ending inside the patch), so the walk follows sharp edges, not patch changes.
  const auto is_cut = [&](halfedge_descriptor h) { return bool(get(is_sharp, edge(h, mesh))); };
  const auto neighbour = [&](halfedge_descriptor h) { return get(patch_id, face(opposite(h, mesh), mesh)); };
  // The next boundary halfedge after `h`, turning around target(h) inside the patch; adds the
  // triangle angles swept on the way, which sum to the patch's interior angle at that vertex.
  const auto next_on_loop = [&](halfedge_descriptor h, double& interior_angle) {
    interior_angle = 0;
    halfedge_descriptor current = h;
    for(;;)
    {
      interior_angle += internal::angle_in_degrees(get(vpm, target(current, mesh)), get(vpm, source(current, mesh)),
                                                   get(vpm, target(next(current, mesh), mesh)));
      const halfedge_descriptor out = next(current, mesh);
      if(is_cut(out)) return out;
      current = opposite(out, mesh);
    }
  };

  auto on_a_loop = get(CGAL::dynamic_halfedge_property_t<bool>(), mesh);
  for(halfedge_descriptor h : halfedges(mesh))
  {
    if(!is_cut(h) || get(on_a_loop, h)) continue;
    typename Result::Boundary_loop loop;
    std::vector<bool> corner_after; // corner_after[k]: target(loop[k]) is a corner
    halfedge_descriptor current = h;
    do
    {
      put(on_a_loop, current, true);
      loop.halfedges.push_back(current);
      double interior_angle = 0;
      const halfedge_descriptor following = next_on_loop(current, interior_angle);
      corner_after.push_back(neighbour(current) != neighbour(following) ||
                             (std::abs(180. - interior_angle) > corner_angle &&
                              angle_may_make_a_corner(target(current, mesh))));
      current = following;
    } while(current != h);

    const std::size_t n = loop.halfedges.size();
    const auto first_corner = std::find(corner_after.begin(), corner_after.end(), true);
    if(first_corner == corner_after.end())
    {
      loop.sides.push_back({loop.halfedges, neighbour(loop.halfedges.front())});
    }
    else
    {
      // Start the loop right after the first corner so that no side wraps around.
      const std::size_t start = (std::size_t(first_corner - corner_after.begin()) + 1) % n;
      std::rotate(loop.halfedges.begin(), loop.halfedges.begin() + start, loop.halfedges.end());
      std::rotate(corner_after.begin(), corner_after.begin() + start, corner_after.end());
      for(std::size_t k = 0; k < n; ++k)
      {
        if(k == 0 || corner_after[k - 1])
        {
          loop.corners.push_back(source(loop.halfedges[k], mesh));
          loop.sides.push_back({{}, neighbour(loop.halfedges[k])});
        }
        loop.sides.back().halfedges.push_back(loop.halfedges[k]);
      }
    }
    result.patches[get(patch_id, face(h, mesh))].loops.push_back(std::move(loop));
  }
  for(typename Result::Patch& patch : result.patches)
    std::stable_sort(patch.loops.begin(), patch.loops.end(),
                     [](const typename Result::Boundary_loop& a, const typename Result::Boundary_loop& b) {
                       return a.halfedges.size() > b.halfedges.size();
                     });
  result.edge_index_map = CGAL::get_initialized_edge_index_map(mesh);
  for(auto e : edges(mesh))
  {
    const std::size_t i = get(result.edge_index_map, e);
    if(i >= result.edge_is_sharp.size()) result.edge_is_sharp.resize(i + 1, false);
    result.edge_is_sharp[i] = get(is_sharp, e);
  }
  return result;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Solid
/// Edges that split faces whatever their dihedral angle, by their end points: the borders of the
/// surfaces that a part of an assembly shares with another (`CGAL::make_assembly_sweep_mesh_3()`).
template <class Point_3>
class Feature_edges
{
public:
  void insert(const Point_3& a, const Point_3& b) { edges_.insert(key(a, b)); }
  bool contains(const Point_3& a, const Point_3& b) const { return edges_.count(key(a, b)) != 0; }
  bool empty() const { return edges_.empty(); }

private:
  typedef std::array<double, 6> Key;
  static Key key(const Point_3& a, const Point_3& b)
  {
    std::array<double, 3> x{CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z())};
    std::array<double, 3> y{CGAL::to_double(b.x()), CGAL::to_double(b.y()), CGAL::to_double(b.z())};
    if(y < x) std::swap(x, y);
    return Key{x[0], x[1], x[2], y[0], y[1], y[2]};
  }
  std::set<Key> edges_;
};

/// \ingroup PkgSweepMesher3Solid
/// Splits a closed triangle mesh into patches along its sharp edges (with
/// `CGAL::Polygon_mesh_processing::sharp_edges_segmentation()`) and computes the boundary
/// loops, corners and logical sides of every patch.
///
/// \tparam TriangleMesh see `Surface_patches`
/// \param mesh a closed triangle mesh, oriented outward
/// \param sharp_edge_angle an edge is sharp when the normals of its two triangles make an angle
///        of at least this many degrees (0: every edge, 180: none)
/// \param corner_angle a loop vertex is a corner when the interior angle of the patch there
///        differs from 180 degrees by more than this many degrees (besides the vertices where
///        the neighbouring patch changes)
/// \param separate_planar_regions whether planar regions that sharp edges do not bound (a planar
///        cap meeting its side through a tangent fillet or at a shallow angle) become patches of
///        their own (see `internal/Planar_regions.h`)
/// \param feature_edges edges that split patches whatever their angle
/// \param separate_cylindrical_regions whether cylindrical regions that neither sharp edges nor
///        planar regions bound (a cylindrical cap meeting its sides through tangent fillets)
///        become patches of their own too (see `internal/Cylindrical_regions.h`)
/// \pre `CGAL::is_closed(mesh)` and `CGAL::is_triangle_mesh(mesh)`
///
/// \sa `find_sweep_topology()`, `nearest_patch()`
template <class TriangleMesh>
Surface_patches<TriangleMesh>
make_surface_patches(const TriangleMesh& mesh, double sharp_edge_angle = default_sharp_edge_angle,
                     double corner_angle = default_corner_angle, bool separate_planar_regions = false,
                     const Feature_edges<typename Surface_patches<TriangleMesh>::Point_3>& feature_edges = {},
                     bool separate_cylindrical_regions = false)
{
  CGAL_precondition(CGAL::is_closed(mesh) && CGAL::is_triangle_mesh(mesh));
  auto is_sharp = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  auto patch_id = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  std::size_t number_of_patches =
    Polygon_mesh_processing::sharp_edges_segmentation(mesh, sharp_edge_angle, is_sharp, patch_id,
                                                      parameters::first_index(0)); // PMP numbers from 1 by default
  if(!feature_edges.empty())
  {
    const auto vpm = get(CGAL::vertex_point, mesh);
    for(auto e : edges(mesh))
      if(feature_edges.contains(get(vpm, source(halfedge(e, mesh), mesh)), get(vpm, target(halfedge(e, mesh), mesh))))
        put(is_sharp, e, true);
    number_of_patches = Polygon_mesh_processing::connected_components(mesh, patch_id, parameters::edge_is_constrained_map(is_sharp));
  }
  internal::merge_triangle_islands(mesh, is_sharp, patch_id, number_of_patches);
  if(separate_planar_regions) internal::mark_planar_region_borders(mesh, is_sharp, patch_id, number_of_patches);
  const std::size_t cylindrical_regions =
    separate_cylindrical_regions ? internal::mark_cylindrical_region_borders(mesh, is_sharp, patch_id, number_of_patches) : 0;
  Surface_patches<TriangleMesh> result = internal::surface_patches_of_sharp_edges(mesh, is_sharp, corner_angle);
  result.sharp_edge_angle = sharp_edge_angle;
  result.planar_regions_separated = separate_planar_regions;
  result.cylindrical_regions_separated = separate_cylindrical_regions;
  result.cylindrical_regions = cylindrical_regions;
  return result;
}

/// \ingroup PkgSweepMesher3Solid
/// The patch whose triangles are closest to `point` (ties: the lower patch id). This is how a
/// user names a cap by a point near it.
///
/// \tparam TriangleMesh see `Surface_patches`
/// \param mesh the mesh the patches were computed from
/// \param patches the patches of `mesh`
/// \param point the query point
template <class TriangleMesh>
std::size_t nearest_patch(const TriangleMesh& mesh, const Surface_patches<TriangleMesh>& patches,
                          const typename Surface_patches<TriangleMesh>::Point_3& point)
{
  typedef typename Surface_patches<TriangleMesh>::Point_3 Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Kernel;
  const auto vpm = get(CGAL::vertex_point, mesh);
  const auto squared_distance = Kernel().compute_squared_distance_3_object();
  std::size_t best = 0;
  double best_distance = (std::numeric_limits<double>::max)();
  for(std::size_t p = 0; p < patches.patches.size(); ++p)
    for(const auto f : patches.patches[p].faces)
    {
      const auto h = halfedge(f, mesh);
      const typename Kernel::Triangle_3 triangle(get(vpm, source(h, mesh)), get(vpm, target(h, mesh)),
                                                 get(vpm, target(next(h, mesh), mesh)));
      const double d = CGAL::to_double(squared_distance(point, triangle));
      if(d < best_distance) { best_distance = d; best = p; }
    }
  return best;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SURFACE_PATCHES_H
