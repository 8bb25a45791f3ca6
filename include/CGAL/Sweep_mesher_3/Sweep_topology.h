// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_SWEEP_TOPOLOGY_H
#define CGAL_SWEEP_MESHER_3_SWEEP_TOPOLOGY_H

#include <CGAL/license/Sweep_mesher_3.h>

// Finding the sweep of a closed triangulated solid: the boundary is split into faces (patches)
// along sharp edges, each patch gets its boundary loops and logical sides, and a pair of caps
// is chosen such that every other patch is a linking face of one band per cap loop.
// Input: a closed, outward-oriented triangle mesh. Output: Sweep_topology (halfedge chains only;
// parameterizing and discretizing them is the job of later stages).

#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Composite_linking_sides.h>
#include <CGAL/Sweep_mesher_3/internal/Planar_regions.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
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
  typedef typename Result::face_descriptor face_descriptor;
  typedef typename Result::Point_3 Point_3;

  Result result;
  result.corner_angle = corner_angle;
  result.face_index_map = CGAL::get_initialized_face_index_map(mesh);
  const auto vpm = get(CGAL::vertex_point, mesh);
  auto patch_id = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  const std::size_t number_of_patches =
    Polygon_mesh_processing::connected_components(mesh, patch_id, parameters::edge_is_constrained_map(is_sharp));

  // Creases that end inside a face (sharp edges with the same face on both sides, in a chain with
  // a free end) would be slits, extra boundary loops; on triangulated smooth surfaces they are
  // mostly artefacts of poor triangles. They are pruned from their free ends, so that only
  // creases that join other sharp edges remain (the tip of a teardrop, from cap to cap).
  {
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

  // Triangles, areas and centroids.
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
/// \pre `CGAL::is_closed(mesh)` and `CGAL::is_triangle_mesh(mesh)`
///
/// \sa `find_sweep_topology()`, `nearest_patch()`
template <class TriangleMesh>
Surface_patches<TriangleMesh>
make_surface_patches(const TriangleMesh& mesh, double sharp_edge_angle = default_sharp_edge_angle,
                     double corner_angle = default_corner_angle, bool separate_planar_regions = false)
{
  CGAL_precondition(CGAL::is_closed(mesh) && CGAL::is_triangle_mesh(mesh));
  auto is_sharp = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  auto patch_id = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  const std::size_t number_of_patches =
    Polygon_mesh_processing::sharp_edges_segmentation(mesh, sharp_edge_angle, is_sharp, patch_id,
                                                      parameters::first_index(0)); // PMP numbers from 1 by default
  if(separate_planar_regions) internal::mark_planar_region_borders(mesh, is_sharp, patch_id, number_of_patches);
  Surface_patches<TriangleMesh> result = internal::surface_patches_of_sharp_edges(mesh, is_sharp, corner_angle);
  result.sharp_edge_angle = sharp_edge_angle;
  result.planar_regions_separated = separate_planar_regions;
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

/// \ingroup PkgSweepMesher3Solid
/// Options of `find_sweep_topology()`.
///
/// \tparam Point_3 the point type of the mesh
template <class Point_3>
struct Sweep_topology_options
{
  /// see `make_surface_patches()`; the command line's `--sharp-angle`
  double sharp_edge_angle = default_sharp_edge_angle;
  /// see `make_surface_patches()`
  double corner_angle = default_corner_angle;
  /// when set, the source cap is the patch nearest to this point (`--source-near`)
  std::optional<Point_3> source_near;
  /// when set, the target cap is the patch nearest to this point (`--target-near`)
  std::optional<Point_3> target_near;
};

/// \ingroup PkgSweepMesher3Solid
/// The sweep of a closed solid: its patches, the two caps and, for each source loop, the band
/// of linking faces that joins it to a target loop. Computed by `find_sweep_topology()`.
///
/// Directions: the source loop is a cycle of halfedges of the source cap in its own
/// orientation (counterclockwise seen from outside the solid). Everything else runs parallel
/// to it: bottoms and tops of the linking faces and the target loop run in the direction of the
/// source loop, left and right sides run from the source cap to the target cap. Every chain is
/// a path of halfedges in its stated direction, so which patch a halfedge belongs to follows
/// from it: a `bottom` is made of halfedges of the source cap, `left` and `top` of the linking
/// face itself, `right` of the next linking face (it is that face's `left`), and the target
/// loop of the linking faces (the halfedges of the target cap are their opposites).
///
/// \tparam TriangleMesh see `Surface_patches`
template <class TriangleMesh>
struct Sweep_topology
{
  /// the patches of the solid
  typedef Surface_patches<TriangleMesh> Patches;
  /// vertex descriptor of the mesh
  typedef typename Patches::vertex_descriptor vertex_descriptor;
  /// halfedge descriptor of the mesh
  typedef typename Patches::halfedge_descriptor halfedge_descriptor;
  /// point type of the mesh
  typedef typename Patches::Point_3 Point_3;
  /// a path of halfedges, each starting where the previous one ends
  typedef typename Patches::Halfedge_chain Halfedge_chain;

  /// A mappable linking face: one loop with four logical sides.
  struct Mappable_linking_face
  {
    std::size_t patch;    ///< its patch id
    Halfedge_chain bottom; ///< on the source cap, along the source loop (source cap halfedges)
    Halfedge_chain right;  ///< from source to target, shared with the next face of the band
    Halfedge_chain top;    ///< on the target cap, parallel to `bottom` (halfedges of this face)
    Halfedge_chain left;   ///< from source to target, shared with the previous face (halfedges of this face)
  };

  /// A smooth annular linking face: two loops, one along a source loop, one along a target loop.
  struct Annular_linking_face
  {
    std::size_t patch;              ///< its patch id
    /// its loop along the source cap, halfedges of the face, running against the source loop
    Halfedge_chain source_boundary;
    /// its loop along the target cap, halfedges of the face, parallel to the source loop
    Halfedge_chain target_boundary;
  };

  /// The band of linking faces around one source loop.
  struct Loop_band
  {
    /// index of the source loop in `patches.patches[source_patch].loops`
    std::size_t source_loop_index;
    /// index of the target loop in `patches.patches[target_patch].loops`
    std::size_t target_loop_index;
    /// the source loop: halfedges of the source cap; for a mappable band it starts at
    /// `source_corners[0]`
    Halfedge_chain source_loop;
    /// the target loop, parallel to the source loop (halfedges of the linking faces); for a
    /// mappable band it starts at `target_corners[0]`, for an annular band at the vertex
    /// nearest to the start of the source loop
    Halfedge_chain target_loop;
    /// where consecutive linking faces meet on the source loop, in loop order: corner `i`
    /// starts the bottom of `mappable_faces[i]` (empty for an annular band). These vertices
    /// must become mesh nodes.
    std::vector<vertex_descriptor> source_corners;
    /// the matching corners on the target loop: `target_corners[i]` ends the left side of
    /// `mappable_faces[i]`
    std::vector<vertex_descriptor> target_corners;
    /// the mappable linking faces in the order of the source loop, each one's right side being
    /// the next one's left side (cyclically); empty for an annular band
    std::vector<Mappable_linking_face> mappable_faces;
    /// the annular linking face, for an annular band
    std::optional<Annular_linking_face> annular_face;
    /// `true` if the band is one smooth annular face
    bool is_annular() const { return bool(annular_face); }
  };

  /// A pair of caps that qualifies, with its score (see `find_sweep_topology()`).
  struct Cap_pair
  {
    std::size_t source; ///< source cap patch id
    std::size_t target; ///< target cap patch id
    double score;       ///< distance between the cap centroids / sqrt(mean cap area)
  };

  /// the patches, with the face-to-patch map
  Patches patches;
  /// the source cap patch id
  std::size_t source_patch = 0;
  /// the target cap patch id
  std::size_t target_patch = 0;
  /// one band per source loop, in the order of the source cap's loops
  std::vector<Loop_band> bands;
  /// every qualifying pair of caps, best score first (the chosen pair need not be first when
  /// the user named a cap)
  std::vector<Cap_pair> candidates;
  /// `true` if the source cap was named by a point
  bool source_named = false;
  /// `true` if the target cap was named by a point
  bool target_named = false;
  /// one line describing the choice, for a command-line program to print
  std::string description;

  /// the number of linking faces over all bands
  std::size_t number_of_linking_faces() const
  {
    std::size_t n = 0;
    for(const Loop_band& band : bands) n += band.is_annular() ? 1 : band.mappable_faces.size();
    return n;
  }
};

namespace internal {

// Checks whether two patches are the caps of a sweep, and builds the bands when they are.
template <class TriangleMesh>
class Sweep_pair_checker
{
  typedef Sweep_topology<TriangleMesh> Topology;
  typedef typename Topology::Patches Patches;
  typedef typename Topology::halfedge_descriptor halfedge_descriptor;
  typedef typename Topology::Halfedge_chain Halfedge_chain;
  typedef typename Topology::Loop_band Loop_band;
  typedef typename Patches::Patch Patch;
  static constexpr std::size_t none = (std::numeric_limits<std::size_t>::max)();

public:
  Sweep_pair_checker(const TriangleMesh& mesh, const Patches& patches)
    : mesh_(mesh), patches_(patches), halfedge_index_(CGAL::get_initialized_halfedge_index_map(mesh))
  {
    std::size_t bound = 0;
    for(halfedge_descriptor h : halfedges(mesh))
      bound = (std::max)(bound, std::size_t(get(halfedge_index_, h)) + 1);
    loop_of_halfedge_.assign(bound, none);
    for(const Patch& patch : patches.patches)
      for(std::size_t l = 0; l < patch.loops.size(); ++l)
        for(halfedge_descriptor h : patch.loops[l].halfedges)
          loop_of_halfedge_[get(halfedge_index_, h)] = l;
  }

  // Empty when `s` and `t` are the caps of a sweep (then `bands`, if given, receives the bands
  // with `s` as source), else why not.
  std::string check(std::size_t s, std::size_t t, std::vector<Loop_band>* bands) const
  {
    const std::vector<Patch>& P = patches_.patches;
    const Patch& S = P[s];
    const Patch& T = P[t];
    std::ostringstream why;
    if(S.loops.size() != T.loops.size())
    {
      why << "the two caps have " << S.loops.size() << " and " << T.loops.size() << " boundary loops";
      return why.str();
    }
    if(S.loops.empty())
    {
      why << "caps " << s << " and " << t << " have no boundary loop"; // closed patches: several components
      return why.str();
    }

    // 1. Shape of each linking face, independently of the caps.
    for(std::size_t p = 0; p < P.size(); ++p)
    {
      if(p == s || p == t) continue;
      const std::size_t loops = P[p].loops.size();
      if(loops == 1 && P[p].loops[0].sides.size() != 4)
      {
        why << "face " << p << " has " << P[p].loops[0].sides.size() << " logical side"
            << (P[p].loops[0].sides.size() == 1 ? "" : "s") << " where a mappable linking face has 4";
        return why.str();
      }
      if(loops == 0 || loops > 2)
      {
        why << "face " << p << " has " << loops
            << " boundary loops (a linking face has 1, or 2 when it is a smooth annular band)";
        return why.str();
      }
    }

    // 2. How each linking face meets the caps.
    std::vector<std::size_t> bottom_side(P.size(), none);      // mappable: its side on s
    std::vector<std::size_t> annular_source_loop(P.size(), none); // annular: its loop along s
    for(std::size_t p = 0; p < P.size(); ++p)
    {
      if(p == s || p == t) continue;
      if(P[p].loops.size() == 1)
      {
        const auto& sides = P[p].loops[0].sides;
        std::size_t on_s = 0, on_t = 0, position_s = 0, position_t = 0;
        for(std::size_t i = 0; i < 4; ++i)
        {
          if(sides[i].neighbour == s) { ++on_s; position_s = i; }
          if(sides[i].neighbour == t) { ++on_t; position_t = i; }
        }
        for(const auto& count : {std::make_pair(on_s, s), std::make_pair(on_t, t)})
          if(count.first != 1)
          {
            why << "face " << p << " has ";
            if(count.first == 0) why << "no logical side";
            else why << count.first << " logical sides";
            why << " on cap " << count.second << " (a mappable linking face has exactly one on each cap)";
            return why.str();
          }
        if(position_t != (position_s + 2) % 4)
        {
          why << "the logical sides of face " << p << " on caps " << s << " and " << t
              << " are next to each other instead of opposite";
          return why.str();
        }
        bottom_side[p] = position_s;
      }
      else
      {
        const auto along = [&](std::size_t l) {
          const auto& sides = P[p].loops[l].sides; // turn corners do not matter here
          for(const auto& side : sides)
            if(side.neighbour != sides.front().neighbour) return none;
          return sides.front().neighbour;
        };
        if(along(0) == s && along(1) == t) annular_source_loop[p] = 0;
        else if(along(0) == t && along(1) == s) annular_source_loop[p] = 1;
        else
        {
          why << "face " << p << " has 2 boundary loops, but not one all along cap " << s
              << " and one all along cap " << t;
          return why.str();
        }
      }
    }

    // 3. One band per source loop, ending on one target loop.
    std::vector<std::size_t> band_of_target_loop(T.loops.size(), none);
    std::size_t linking_faces_met = 0;
    for(std::size_t li = 0; li < S.loops.size(); ++li)
    {
      Halfedge_chain loop = S.loops[li].halfedges;
      const std::size_t n = loop.size();
      for(halfedge_descriptor h : loop)
        if(neighbour(h) == t)
        {
          why << "caps " << s << " and " << t << " share an edge";
          return why.str();
        }
      Loop_band band;
      band.source_loop_index = li;
      const std::size_t first_face = neighbour(loop[0]);

      std::size_t run_start = none; // a vertex where the neighbour changes
      for(std::size_t k = 0; k < n && run_start == none; ++k)
        if(neighbour(loop[k]) != neighbour(loop[(k + n - 1) % n])) run_start = k;

      if(run_start == none && annular_source_loop[first_face] != none)
      {
        const Patch& A = P[first_face];
        const auto& source_boundary = A.loops[annular_source_loop[first_face]].halfedges;
        Halfedge_chain target_boundary = A.loops[1 - annular_source_loop[first_face]].halfedges;
        const std::size_t tl = target_loop_of(target_boundary.front());
        if(source_boundary.size() != n || T.loops[tl].halfedges.size() != target_boundary.size())
        {
          why << "face " << first_face << " (an annular band) does not run once around loop " << li
              << " of cap " << s << " and a loop of cap " << t;
          return why.str();
        }
        if(!claim_target_loop(band_of_target_loop, tl, li, s, t, why)) return why.str();
        ++linking_faces_met;
        if(bands)
        {
          band.target_loop_index = tl;
          // No corner to align: start the target loop near the start of the source loop.
          const auto start_point = get(CGAL::vertex_point, mesh_, source(loop[0], mesh_));
          std::size_t nearest = 0;
          for(std::size_t k = 1; k < target_boundary.size(); ++k)
            if(squared_distance_3(get(CGAL::vertex_point, mesh_, source(target_boundary[k], mesh_)), start_point) <
               squared_distance_3(get(CGAL::vertex_point, mesh_, source(target_boundary[nearest], mesh_)), start_point))
              nearest = k;
          band.source_loop = loop;
          band.target_loop = target_boundary;
          std::rotate(band.target_loop.begin(), band.target_loop.begin() + nearest, band.target_loop.end());
          band.annular_face = typename Topology::Annular_linking_face{first_face, source_boundary,
                                                                       A.loops[1 - annular_source_loop[first_face]].halfedges};
          bands->push_back(std::move(band));
        }
        continue;
      }
      if(run_start == none)
      {
        // One mappable face all around (its left and right sides are one crease): start where
        // its bottom starts.
        if(bottom_side[first_face] == none)
        {
          why << "cap " << s << " has a sharp crease ending inside it";
          return why.str();
        }
        const auto& bottom = P[first_face].loops[0].sides[bottom_side[first_face]].halfedges;
        run_start = std::size_t(std::find(loop.begin(), loop.end(), opposite(bottom.back(), mesh_)) - loop.begin());
        if(run_start == n) run_start = 0;
      }
      std::rotate(loop.begin(), loop.begin() + run_start, loop.end());

      // The runs of the loop along one linking face each.
      struct Run { std::size_t first, length, face; };
      std::vector<Run> runs;
      for(std::size_t k = 0; k < n; ++k)
      {
        if(runs.empty() || neighbour(loop[k]) != runs.back().face)
          runs.push_back({k, 0, neighbour(loop[k])});
        ++runs.back().length;
      }
      for(const Run& run : runs)
      {
        if(run.face == s)
        {
          why << "cap " << s << " has a sharp crease ending inside it";
          return why.str();
        }
        if(annular_source_loop[run.face] != none)
        {
          why << "face " << run.face << " (an annular band) meets loop " << li << " of cap " << s << " only in part";
          return why.str();
        }
        const auto& bottom = P[run.face].loops[0].sides[bottom_side[run.face]].halfedges;
        bool matches = bottom.size() == run.length;
        for(std::size_t j = 0; matches && j < run.length; ++j)
          matches = loop[run.first + j] == opposite(bottom[run.length - 1 - j], mesh_);
        if(!matches)
        {
          why << "face " << run.face << " meets loop " << li << " of cap " << s
              << " elsewhere than along its logical side on that cap";
          return why.str();
        }
      }

      std::size_t tl = none, top_length = 0;
      for(std::size_t r = 0; r < runs.size(); ++r)
      {
        const std::size_t F = runs[r].face, G = runs[(r + 1) % runs.size()].face;
        const auto& F_sides = P[F].loops[0].sides;
        const auto& G_sides = P[G].loops[0].sides;
        const std::size_t bF = bottom_side[F], bG = bottom_side[G];
        const auto& F_right = F_sides[(bF + 3) % 4]; // from the target down to the source
        const auto& G_left = G_sides[(bG + 1) % 4];  // from the source up to the target
        bool shared = F_right.neighbour == G && G_left.neighbour == F &&
                      F_right.halfedges.size() == G_left.halfedges.size();
        for(std::size_t j = 0; shared && j < G_left.halfedges.size(); ++j)
          shared = G_left.halfedges[j] == opposite(F_right.halfedges[F_right.halfedges.size() - 1 - j], mesh_);
        if(!shared)
        {
          why << "faces " << F << " and " << G << ", next to each other along loop " << li << " of cap " << s
              << ", do not share a whole logical side";
          return why.str();
        }
        const auto& top = F_sides[(bF + 2) % 4].halfedges;
        const std::size_t face_tl = target_loop_of(top.front());
        if(tl != none && face_tl != tl)
        {
          why << "the band of loop " << li << " of cap " << s << " reaches loops " << tl << " and " << face_tl
              << " of cap " << t;
          return why.str();
        }
        tl = face_tl;
        top_length += top.size();
      }
      if(top_length != T.loops[tl].halfedges.size())
      {
        why << "the band of loop " << li << " of cap " << s << " does not go once around loop " << tl
            << " of cap " << t;
        return why.str();
      }
      if(!claim_target_loop(band_of_target_loop, tl, li, s, t, why)) return why.str();
      linking_faces_met += runs.size();

      if(bands)
      {
        band.target_loop_index = tl;
        band.source_loop = loop;
        for(std::size_t r = 0; r < runs.size(); ++r)
        {
          const std::size_t F = runs[r].face, G = runs[(r + 1) % runs.size()].face;
          const auto& F_sides = P[F].loops[0].sides;
          typename Topology::Mappable_linking_face face;
          face.patch = F;
          face.bottom.assign(loop.begin() + runs[r].first, loop.begin() + runs[r].first + runs[r].length);
          face.left = F_sides[(bottom_side[F] + 1) % 4].halfedges;
          face.top = F_sides[(bottom_side[F] + 2) % 4].halfedges;
          face.right = P[G].loops[0].sides[(bottom_side[G] + 1) % 4].halfedges;
          band.source_corners.push_back(source(face.bottom.front(), mesh_));
          band.target_corners.push_back(source(face.top.front(), mesh_));
          band.target_loop.insert(band.target_loop.end(), face.top.begin(), face.top.end());
          band.mappable_faces.push_back(std::move(face));
        }
        bands->push_back(std::move(band));
      }
    }
    if(linking_faces_met != P.size() - 2)
    {
      why << "some faces are in no band joining caps " << s << " and " << t;
      return why.str();
    }
    return std::string();
  }

private:
  std::size_t neighbour(halfedge_descriptor h) const { return patches_.patch_of(face(opposite(h, mesh_), mesh_)); }
  // The index of the target-cap loop along which the linking-face halfedge `h` runs.
  std::size_t target_loop_of(halfedge_descriptor h) const
  {
    return loop_of_halfedge_[get(halfedge_index_, opposite(h, mesh_))];
  }
  static bool claim_target_loop(std::vector<std::size_t>& band_of_target_loop, std::size_t tl, std::size_t li,
                                std::size_t s, std::size_t t, std::ostringstream& why)
  {
    if(band_of_target_loop[tl] != none)
    {
      why << "loops " << band_of_target_loop[tl] << " and " << li << " of cap " << s << " both lead to loop " << tl
          << " of cap " << t;
      return false;
    }
    band_of_target_loop[tl] = li;
    return true;
  }

  const TriangleMesh& mesh_;
  const Patches& patches_;
  typename CGAL::GetInitializedHalfedgeIndexMap<TriangleMesh>::const_type halfedge_index_;
  std::vector<std::size_t> loop_of_halfedge_; // index of the loop in its patch, `none` if inside
};

} // namespace internal

namespace internal {

// The sweep on the given patches; with `forced_caps`, only that pair (source, target) is tried.
template <class TriangleMesh>
Sweep_topology<TriangleMesh>
find_sweep_topology_of_patches(const TriangleMesh& mesh,
                               const Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>& options,
                               Surface_patches<TriangleMesh> patches,
                               std::optional<std::pair<std::size_t, std::size_t>> forced_caps = std::nullopt)
{
  typedef Sweep_topology<TriangleMesh> Topology;
  typedef typename Topology::Cap_pair Cap_pair;
  Topology result;
  result.patches = std::move(patches);
  const auto& P = result.patches.patches;
  const std::size_t N = P.size();
  const internal::Sweep_pair_checker<TriangleMesh> checker(mesh, result.patches);
  const auto fail = [](const std::string& message) { throw Sweep_error(Error_code::NOT_SWEEPABLE, message); };

  const auto score = [&](std::size_t a, std::size_t b) {
    return std::sqrt(internal::squared_distance_3(P[a].centroid, P[b].centroid)) /
           std::sqrt(0.5 * (P[a].area + P[b].area));
  };
  const auto equal_scores = [](double a, double b) { return std::abs(a - b) <= 1e-9 * (std::max)(a, b); };
  const auto better = [&](const Cap_pair& a, const Cap_pair& b) {
    if(!equal_scores(a.score, b.score)) return a.score > b.score;
    return std::make_pair((std::min)(a.source, a.target), (std::max)(a.source, a.target)) <
           std::make_pair((std::min)(b.source, b.target), (std::max)(b.source, b.target));
  };
  const auto oriented = [&](std::size_t a, std::size_t b) {
    const bool a_first = equal_scores(P[a].area, P[b].area) ? a < b : P[a].area > P[b].area;
    return a_first ? Cap_pair{a, b, score(a, b)} : Cap_pair{b, a, score(a, b)};
  };

  if(forced_caps)
  {
    const Cap_pair pair{forced_caps->first, forced_caps->second, score(forced_caps->first, forced_caps->second)};
    const std::string why = checker.check(pair.source, pair.target, &result.bands);
    if(!why.empty()) fail(why);
    result.candidates.push_back(pair);
    result.source_patch = pair.source;
    result.target_patch = pair.target;
    result.source_named = bool(options.source_near);
    result.target_named = bool(options.target_near);
  }
  else
  {
  for(std::size_t a = 0; a < N; ++a)
    for(std::size_t b = a + 1; b < N; ++b)
    {
      const Cap_pair pair = oriented(a, b);
      if(checker.check(pair.source, pair.target, nullptr).empty()) result.candidates.push_back(pair);
    }
  std::sort(result.candidates.begin(), result.candidates.end(), better);

  // The best-scoring pair with equal loop counts, among those containing `cap` if given: the
  // pair to explain when nothing qualifies.
  const auto most_plausible = [&](std::optional<std::size_t> cap) {
    std::optional<Cap_pair> best;
    for(std::size_t a = 0; a < N; ++a)
      for(std::size_t b = a + 1; b < N; ++b)
      {
        if(P[a].loops.size() != P[b].loops.size() || (cap && a != *cap && b != *cap)) continue;
        const Cap_pair pair = oriented(a, b);
        if(!best || better(pair, *best)) best = pair;
      }
    return best;
  };

  std::optional<std::size_t> named_source, named_target;
  if(options.source_near) named_source = nearest_patch(mesh, result.patches, *options.source_near);
  if(options.target_near) named_target = nearest_patch(mesh, result.patches, *options.target_near);
  result.source_named = bool(named_source);
  result.target_named = bool(named_target);

  std::ostringstream message;
  if(named_source && named_target)
  {
    if(*named_source == *named_target)
    {
      message << "the source and target points are both nearest to face " << *named_source;
      fail(message.str());
    }
    result.source_patch = *named_source;
    result.target_patch = *named_target;
    const std::string why = checker.check(result.source_patch, result.target_patch, nullptr);
    if(!why.empty())
    {
      message << "faces " << result.source_patch << " and " << result.target_patch
              << ", named as the caps, are not the caps of a sweep: " << why;
      fail(message.str());
    }
  }
  else if(named_source || named_target)
  {
    const std::size_t cap = named_source ? *named_source : *named_target;
    const char* role = named_source ? "source" : "target";
    const auto pair = std::find_if(result.candidates.begin(), result.candidates.end(),
                                   [&](const Cap_pair& c) { return c.source == cap || c.target == cap; });
    if(pair == result.candidates.end())
    {
      message << "face " << cap << ", named as the " << role << " cap, is a cap of no sweep";
      const std::optional<Cap_pair> best = most_plausible(cap);
      if(!best)
        message << ": no other face has " << P[cap].loops.size() << " boundary loop"
                << (P[cap].loops.size() == 1 ? "" : "s");
      else
      {
        const std::size_t other = best->source == cap ? best->target : best->source;
        message << " (with face " << other << ", the best-scoring one with as many loops: "
                << checker.check(cap, other, nullptr) << ")";
      }
      fail(message.str());
    }
    const std::size_t other = pair->source == cap ? pair->target : pair->source;
    result.source_patch = named_source ? cap : other;
    result.target_patch = named_source ? other : cap;
  }
  else
  {
    if(result.candidates.empty())
    {
      message << "no pair of opposite faces is joined by mappable linking sides";
      const std::optional<Cap_pair> best = most_plausible(std::nullopt);
      if(N == 1)
        message << ": the surface is one smooth face (no edge is sharper than " << options.sharp_edge_angle
                << " degrees)";
      else if(!best)
        message << ": no two of the " << N << " faces have the same number of boundary loops";
      else
        message << " (" << N << " faces; with the best-scoring pair, faces " << best->source << " and "
                << best->target << ": " << checker.check(best->source, best->target, nullptr) << ")";
      fail(message.str());
    }
    result.source_patch = result.candidates.front().source;
    result.target_patch = result.candidates.front().target;
  }

  const std::string why = checker.check(result.source_patch, result.target_patch, &result.bands);
  if(!why.empty()) fail(why); // cannot happen: the checks do not depend on which cap is the source
  }

  // The one-line description.
  std::size_t mappable = 0, annular = 0;
  for(const auto& band : result.bands) band.is_annular() ? ++annular : mappable += band.mappable_faces.size();
  std::ostringstream line;
  line << "sweep from face " << result.source_patch << " to face " << result.target_patch << " ("
       << result.bands.size() << " loop" << (result.bands.size() == 1 ? "" : "s") << ", " << mappable
       << " mappable and " << annular << " annular linking face" << (mappable + annular == 1 ? "" : "s") << "; "
       << N << " faces at a sharp-edge angle of " << options.sharp_edge_angle << " degrees), ";
  if(result.source_named || result.target_named)
    line << (result.source_named && result.target_named ? "caps named by the user"
             : result.source_named                      ? "source named by the user"
                                                        : "target named by the user");
  else
    line << "chosen as the longest sweep for its cap size";
  line << "; score " << score(result.source_patch, result.target_patch) << " (centroid distance / sqrt(mean cap area))";
  std::size_t alternatives = 0;
  for(const Cap_pair& c : result.candidates)
  {
    if((c.source == result.source_patch && c.target == result.target_patch) ||
       (c.source == result.target_patch && c.target == result.source_patch))
      continue;
    line << (alternatives++ == 0 ? "; alternatives: " : ", ") << "faces " << c.source << "-" << c.target << " ("
         << c.score << ")";
  }
  if(alternatives == 0) line << "; no alternative";
  result.description = line.str();
  return result;
}

// The sweep once the side faces stacked along it are merged (internal/Composite_linking_sides.h),
// on the patches with planar regions separated: the pairs of caps (those the user named, or all
// with as many loops, not touching) are tried by decreasing area, the one merging the fewest
// chains wins. Nothing when none does; `not_one_to_one` then says why the best-scoring pair of parallel
// planar caps is no one-to-one sweep when that is the reason (a plane at a third height).
template <class TriangleMesh>
std::optional<Sweep_topology<TriangleMesh>>
find_sweep_topology_of_composite_sides(const TriangleMesh& mesh,
                                       const Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>& options,
                                       std::string& not_one_to_one)
{
  typedef Surface_patches<TriangleMesh> Patches;
  const Patches patches = make_surface_patches(mesh, options.sharp_edge_angle, options.corner_angle, true);
  const auto& P = patches.patches;
  std::optional<std::size_t> named_source, named_target;
  if(options.source_near) named_source = nearest_patch(mesh, patches, *options.source_near);
  if(options.target_near) named_target = nearest_patch(mesh, patches, *options.target_near);

  struct Pair { std::size_t source, target; double score; };
  std::vector<Pair> pairs;
  for(std::size_t a = 0; a < P.size(); ++a)
    for(std::size_t b = 0; b < P.size(); ++b)
    {
      if(a == b || P[a].loops.empty() || P[a].loops.size() != P[b].loops.size()) continue;
      if(named_source && a != *named_source) continue;
      if(named_target && b != *named_target) continue;
      // Unnamed, the larger cap is the source (equal areas: the lower id), as for the other passes.
      if(!named_source && !named_target && (P[a].area < P[b].area || (P[a].area == P[b].area && a > b))) continue;
      pairs.push_back({a, b, std::sqrt(squared_distance_3(P[a].centroid, P[b].centroid)) /
                               std::sqrt(0.5 * (P[a].area + P[b].area))});
    }
  // Tried by decreasing area of the smaller cap: caps are the large faces of such parts, fillets,
  // chamfers and grooves the small ones (by score, a grooved block has 60 pairs of its groove
  // faces and walls ahead of its caps).
  const auto smaller_area = [&](const Pair& x) { return (std::min)(P[x.source].area, P[x.target].area); };
  std::stable_sort(pairs.begin(), pairs.end(),
                   [&](const Pair& x, const Pair& y) { return smaller_area(x) > smaller_area(y); });

  const Stacked_side_merger<TriangleMesh, Patches> merger(mesh, patches);
  // Each try solves one Laplace problem on the side triangles (about 30 ms for 10^4 vertices):
  // the first 64 pairs whose caps do not touch. Of the pairs that qualify,
  // the one that merges the fewest chains wins (ties: the higher score): it keeps the most of
  // the faces the designer drew. Merging can make a sweep of nearly anything (a nut swept from
  // one bore chamfer around its cross-section to the other, through its top, sides and bottom
  // merged: 12 chains), the nut's real sweep merges 2.
  const std::size_t max_tries = 64;
  std::optional<Sweep_topology<TriangleMesh>> best;
  std::size_t best_chains = 0, tries = 0;
  for(std::size_t k = 0; k < pairs.size() && tries < max_tries; ++k)
  {
    if(merger.caps_touch(pairs[k].source, pairs[k].target)) continue;
    ++tries;
    const Stacked_side_faces merged = merger.merge(pairs[k].source, pairs[k].target);
    if(!merged.not_one_to_one.empty())
    {
      if(not_one_to_one.empty()) not_one_to_one = merged.not_one_to_one; // the best-scoring such pair
      continue;
    }
    if(merged.merged_chains == 0) continue; // the same patches: the planar pass has tried them
    if(best && merged.merged_chains >= best_chains) continue;
    auto marks = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
    for(auto e : edges(mesh)) put(marks, e, bool(merged.edge_is_sharp[get(patches.edge_index_map, e)]));
    Patches composite =
      surface_patches_of_sharp_edges(mesh, marks, options.corner_angle, &merged.vertex_on_merged_chain);
    composite.sharp_edge_angle = options.sharp_edge_angle;
    composite.planar_regions_separated = true;
    composite.stacked_faces_merged = true;
    // Merging side faces keeps the caps' triangles together; find their new ids.
    const std::size_t source = composite.patch_of(P[pairs[k].source].faces.front());
    const std::size_t target = composite.patch_of(P[pairs[k].target].faces.front());
    try
    {
      best = find_sweep_topology_of_patches(mesh, options, std::move(composite), std::make_pair(source, target));
      best_chains = merged.merged_chains;
    }
    catch(const Sweep_error& e)
    {
      if(e.code() != Error_code::NOT_SWEEPABLE) throw;
    }
  }
  if(best)
  {
    std::ostringstream note;
    note << "; planar faces separated and side faces stacked along the sweep merged (" << best_chains
         << " chain" << (best_chains == 1 ? "" : "s") << " of edges across it)";
    best->description += note.str();
  }
  return best;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Solid
/// Finds the source cap, the target cap and the linking bands of a one-to-one sweepable solid.
///
/// The boundary is split into patches by `make_surface_patches()`: at sharp edges, and, when no
/// sweep is found so, also around the planar regions that sharp edges do not bound (a planar cap
/// that meets its side through a tangent fillet or at a shallow angle). When that fails too, side
/// patches stacked along the sweep are merged into composite linking faces for each candidate
/// pair of caps (`internal/Composite_linking_sides.h`; the pair merging the fewest chains of
/// edges wins), and planar parallel caps with a planar side face parallel to both between them
/// (a step, a head) are refused with that reason. Two patches `S` and `T`
/// qualify as caps when they have the same number of boundary loops and every other patch is a
/// linking face, that is either
/// - mappable: one loop with exactly four logical sides, one on `S` (bottom), one on `T` (top)
///   opposite to it, the other two (left, right) on linking faces; or
/// - smooth annular: two loops, one all along a loop of `S`, the other all along a loop of `T`;
///
/// and when, for each loop of `S`, the linking faces along it form one band: one annular face,
/// or mappable faces each sharing its whole right side with the next one's left side, whose tops
/// go once around one loop of `T`, each loop of `T` being reached by one band.
///
/// Choice among qualifying pairs, unless the caller names caps: the pair with the highest score,
/// the distance between the cap centroids divided by the square root of the mean cap area (the
/// longest sweep relative to the size of its caps; a 1 x 2 x 4 box is swept along its length 4).
/// Scores equal to a relative 1e-9 are broken by the lower patch ids. Of the two caps, the one
/// with the larger area is the source (equal areas: the lower patch id). A cap named by a point
/// (`options.source_near`, `options.target_near`) is the patch nearest to it (`nearest_patch()`);
/// when one cap is named the other is the best-scoring partner that qualifies.
///
/// \tparam TriangleMesh see `Surface_patches`
/// \param mesh a closed triangle mesh, oriented outward, without self-intersections
/// \param options angles for the patches, and the optional points naming the caps
/// \returns the sweep, with `description` summing up the choice in one line
/// \throws Sweep_error with code `Error_code::NOT_SWEEPABLE` when no pair qualifies, or when the
///         named caps do not; the message says why (for instance "face 12 has 5 logical sides")
/// \pre `CGAL::is_closed(mesh)` and `CGAL::is_triangle_mesh(mesh)`
///
/// \sa `make_surface_patches()`, `read_solid()`
template <class TriangleMesh>
Sweep_topology<TriangleMesh>
find_sweep_topology(const TriangleMesh& mesh,
                    const Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>& options =
                      Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>())
{
  const auto patches = [&](bool separate_planar_regions) {
    return make_surface_patches(mesh, options.sharp_edge_angle, options.corner_angle, separate_planar_regions);
  };
  try { return internal::find_sweep_topology_of_patches(mesh, options, patches(false)); }
  catch(const Sweep_error& at_sharp_edges)
  {
    if(at_sharp_edges.code() != Error_code::NOT_SWEEPABLE) throw;
    try
    {
      Sweep_topology<TriangleMesh> topology = internal::find_sweep_topology_of_patches(mesh, options, patches(true));
      topology.description += "; planar faces separated where no sharp edge bounds them";
      return topology;
    }
    catch(const Sweep_error& e)
    {
      if(e.code() != Error_code::NOT_SWEEPABLE) throw;
    }
    std::string not_one_to_one;
    if(auto topology = internal::find_sweep_topology_of_composite_sides(mesh, options, not_one_to_one))
      return *topology;
    if(!not_one_to_one.empty()) throw Sweep_error(Error_code::NOT_SWEEPABLE, not_one_to_one);
    throw at_sharp_edges; // the first reason is the one the user can act on
  }
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_SWEEP_TOPOLOGY_H
