// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_BANDS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_BANDS_H

#include <CGAL/license/Sweep_mesher_3.h>

// What finding the sweep produces: the caps, and for each source loop the band of linking faces
// that joins it to a target loop, as halfedge chains of the solid (Sweep_topology).

#include <CGAL/Sweep_mesher_3/internal/Solid/Surface_patches.h>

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
  /// edges that split faces whatever their angle (an assembly's shared surfaces' borders)
  Feature_edges<Point_3> feature_edges;
  /// the first pass of `find_sweep_topology()` to try: 0 at sharp edges, 1 with planar regions
  /// separated, 2 with stacked side faces merged (a retry when an earlier pass's sweep gave
  /// hexahedra that do not fill the solid), 3 with cylindrical regions separated too
  int first_pass = 0;
  /// when set, pass 2 (or 3, when `first_pass` is 3) tries only this pair (source, target) of
  /// caps, by their ids among that pass's patches: one of `Sweep_topology::composite_alternatives`
  /// of an earlier recognition, tried when its first pair's hexahedra do not fill the solid
  std::optional<std::pair<std::size_t, std::size_t>> composite_caps;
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

  /// the pass of `find_sweep_topology()` that found it (see `Sweep_topology_options::first_pass`)
  int pass = 0;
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
  /// pass 2: the caps (source, target) by their ids among the patches with planar regions
  /// separated, before the side faces are merged
  std::optional<std::pair<std::size_t, std::size_t>> composite_caps;
  /// pass 2: other pairs of caps whose merged side faces raise no objection, by the same ids,
  /// the most plausible first (their mean area times their distance nearest the solid's
  /// volume); not checked further (see `Sweep_topology_options::composite_caps`)
  std::vector<std::pair<std::size_t, std::size_t>> composite_alternatives;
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

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_BANDS_H
