// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_MESH_OF_UV_DOMAIN_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_MESH_OF_UV_DOMAIN_H

#include <CGAL/license/Sweep_mesher_3.h>

// Step 1 for general caps: an unstructured all-quadrilateral mesh of a planar (uv) domain with
// holes whose boundary nodes are imposed. Method (details at make_quad_mesh_of_uv_domain()):
// coarsen each loop to every second node, triangulate the coarse domain with an offset layer
// and a square lattice of interior points, carry the parity of odd loops along dual paths whose
// edges get two nodes instead of one, pair triangles into quads, split every coarse face into
// quadrilaterals, smooth in uv (Quad_mesh_smoothing.h).

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_smoothing.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_templates.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Uv_loop_coarsening.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Uv_quad_mesher.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <list>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3CapMeshing
/// What `make_quad_mesh_of_uv_domain()` built. Mesh vertex `loop_first_vertex[k] + i` is node
/// `i` of input loop `k`, in the input order; interior vertices follow the boundary vertices.
struct Quad_mesh_of_uv_domain_report
{
  std::size_t number_of_quads = 0;             ///< faces of the mesh, all quadrilaterals
  std::size_t number_of_interior_vertices = 0; ///< vertices not on the boundary loops
  std::size_t number_of_parity_paths = 0;      ///< dual paths that join the odd-parity coarse boundary edges
  std::size_t number_of_narrow_gap_quads = 0;  ///< coarse quads split into two across a narrow gap (one row of quads)
  double min_scaled_jacobian = 0;              ///< min over quads of `quad_scaled_jacobian_in_uv()`
  double mean_scaled_jacobian = 0;             ///< mean over quads of `quad_scaled_jacobian_in_uv()`
  std::vector<std::size_t> loop_first_vertex;  ///< index of the vertex of node 0 of each loop
};

/// \ingroup PkgSweepMesher3Quality
/// Quality of the quadrilateral `(p0, p1, p2, p3)` of the uv plane: the minimum over its four
/// corners of the cross product of the two edges leaving the corner, divided by their lengths
/// (the sine of the corner angle). It is positive if and only if the quad is strictly convex and
/// counterclockwise, 1 for a rectangle; a quad with a zero-length edge gets -1.
/// \tparam Point_2 a point type with `x()` and `y()` convertible by `CGAL::to_double()`
/// \param p0 first corner
/// \param p1 second corner
/// \param p2 third corner
/// \param p3 fourth corner
/// \sa `quadrilateral_scaled_jacobian()`
template <class Point_2>
double quad_scaled_jacobian_in_uv(const Point_2& p0, const Point_2& p1, const Point_2& p2, const Point_2& p3)
{
  using internal::uv_quad::to_uv;
  return internal::uv_quad::scaled_jacobian(to_uv(p0), to_uv(p1), to_uv(p2), to_uv(p3));
}

/// \ingroup PkgSweepMesher3CapMeshing
/// The interior angles, on the cap a domain is swept to, at the nodes its boundary nodes are
/// swept to (see `make_quad_mesh_of_uv_domain()`); empty: none given.
struct Paired_boundary_angles
{
  std::vector<std::vector<double>> angles; ///< `angles[k][i]`: radians, for node `i` of loop `k`
};

/// \ingroup PkgSweepMesher3CapMeshing
/// The interior angle (radians, in (0, 2 pi)) of the uv domain bounded by `boundary_loops` (any
/// orientation; the loop of largest area is the outer one) at each of their nodes.
template <class Point_2>
std::vector<std::vector<double>> interior_angles_of_uv_loops(const std::vector<std::vector<Point_2>>& boundary_loops);

namespace internal {
namespace uv_quad {

// The boundary loops checked and oriented: outer loop counterclockwise, holes clockwise.
struct Oriented_domain
{
  std::vector<std::vector<std::size_t>> oriented; // oriented[k][j]: the input id of the j-th node along loop k
  std::vector<Uv> positions;                      // every node, in input order
  std::vector<std::size_t> loop_first_vertex;     // the input id of node 0 of each loop
  std::size_t total = 0, outer = 0;               // the number of nodes; the outer loop
  std::vector<bool> two_quads_wanted;             // by input id: the node must not be the corner of a single quad
};

inline void quad_mesh_failure(const std::string& what) { throw Sweep_error(Error_code::INVALID_SOURCE_MESH, what); }

// Whether a boundary node is better as the corner of two quads than of one, given its interior
// angles on this cap and on the cap it is swept to: the node keeps its number of quads on both,
// so the choice takes the worse corner (the sine of angle / quads) of the two caps. A node at
// 156 degrees gets two corners of 78 rather than one of 156; the corner of a square swept to a
// circle gets two of 45 (and of 90 on the circle) rather than one of 90 that opens to 180.
inline bool prefers_two_quads(double own_angle, double paired_angle)
{
  const auto worst_corner = [&](double quads) {
    return (std::min)(std::sin(own_angle / quads), std::sin(paired_angle / quads));
  };
  return worst_corner(2.) > worst_corner(1.);
}

template <class Point_2>
Oriented_domain oriented_domain(const std::vector<std::vector<Point_2>>& boundary_loops)
{
  const auto fail = quad_mesh_failure;
  const std::size_t loop_count = boundary_loops.size();
  if(loop_count == 0) throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, "quad mesh of a uv domain: no boundary loop");
  Oriented_domain d;
  std::size_t& total = d.total;
  std::vector<std::vector<Uv>> input_loops(loop_count);
  for(std::size_t k = 0; k < loop_count; ++k)
  {
    const auto& loop = boundary_loops[k];
    if(loop.size() < 3)
      throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, "quad mesh of a uv domain: boundary loop " + std::to_string(k) +
                                                                " has " + std::to_string(loop.size()) + " nodes (at least 3 needed)");
    d.loop_first_vertex.push_back(total);
    total += loop.size();
    for(const Point_2& p : loop)
    {
      const Uv q = to_uv(p);
      if(!std::isfinite(q.u) || !std::isfinite(q.v))
        fail("quad mesh of a uv domain: boundary loop " + std::to_string(k) + " has a non-finite node");
      input_loops[k].push_back(q);
    }
    for(std::size_t i = 0; i < loop.size(); ++i)
      if(length(input_loops[k][i] - input_loops[k][(i + 1) % loop.size()]) == 0)
        fail("quad mesh of a uv domain: boundary loop " + std::to_string(k) + " repeats node " + std::to_string(i));
  }
  if(total % 2 != 0)
  {
    std::ostringstream message;
    message << "quad mesh of a uv domain: the boundary loops have " << total
            << " nodes in all, an odd number; an all-quadrilateral mesh needs an even number of boundary edges";
    throw Sweep_error(Error_code::ODD_NUMBER_OF_BOUNDARY_NODES, message.str());
  }
  std::size_t& outer = d.outer;
  std::vector<double> areas(loop_count);
  for(std::size_t k = 0; k < loop_count; ++k)
  {
    areas[k] = signed_area(input_loops[k]);
    if(!(std::abs(areas[k]) > 0)) fail("quad mesh of a uv domain: boundary loop " + std::to_string(k) + " has zero area");
    if(std::abs(areas[k]) > std::abs(areas[outer])) outer = k;
  }
  // oriented[k][j] is the global id (input order) of the j-th node along the oriented loop.
  std::vector<std::vector<std::size_t>>& oriented = d.oriented;
  oriented.assign(loop_count, {});
  std::vector<Uv>& positions = d.positions;
  for(std::size_t k = 0; k < loop_count; ++k)
  {
    const std::size_t n = input_loops[k].size();
    const bool reverse = (k == outer) ? areas[k] < 0 : areas[k] > 0;
    for(std::size_t j = 0; j < n; ++j)
      oriented[k].push_back(d.loop_first_vertex[k] + (reverse ? (n - j) % n : j));
    for(const Uv& p : input_loops[k]) positions.push_back(p);
  }
  return d;
}

// The interior angle (radians, in (0, 2 pi)) of the domain at every node of the oriented loops,
// by input id: the domain lies to the left of each oriented loop.
inline std::vector<double> interior_angles(const Oriented_domain& d)
{
  std::vector<double> angles(d.total, std::acos(-1.));
  for(const auto& loop : d.oriented)
    for(std::size_t j = 0; j < loop.size(); ++j)
    {
      const Uv here = d.positions[loop[j]];
      const Uv in = here - d.positions[loop[(j + loop.size() - 1) % loop.size()]];
      const Uv out = d.positions[loop[(j + 1) % loop.size()]] - here;
      angles[loop[j]] = std::acos(-1.) - std::atan2(cross(in, out), dot(in, out));
    }
  return angles;
}

} // namespace uv_quad
} // namespace internal

template <class Point_2>
std::vector<std::vector<double>> interior_angles_of_uv_loops(const std::vector<std::vector<Point_2>>& boundary_loops)
{
  const internal::uv_quad::Oriented_domain d = internal::uv_quad::oriented_domain(boundary_loops);
  const std::vector<double> by_id = internal::uv_quad::interior_angles(d);
  std::vector<std::vector<double>> angles(boundary_loops.size());
  for(std::size_t k = 0; k < boundary_loops.size(); ++k)
    angles[k].assign(by_id.begin() + d.loop_first_vertex[k], by_id.begin() + d.loop_first_vertex[k] + boundary_loops[k].size());
  return angles;
}

namespace internal {
namespace uv_quad {

// Marks the nodes that prefer two quads (prefers_two_quads()), the paired angles given by loop
// and node in input order; without them each node is paired with itself.
inline void mark_nodes_wanting_two_quads(Oriented_domain& d, const std::vector<std::vector<double>>& paired_angles)
{
  const std::vector<double> own = interior_angles(d);
  d.two_quads_wanted.assign(d.total, false);
  for(std::size_t id = 0; id < d.total; ++id) d.two_quads_wanted[id] = prefers_two_quads(own[id], own[id]);
  for(std::size_t k = 0; k < paired_angles.size(); ++k) // sizes checked by the caller's preconditions
    for(std::size_t i = 0; i < paired_angles[k].size(); ++i)
    {
      const std::size_t id = d.loop_first_vertex[k] + i;
      d.two_quads_wanted[id] = prefers_two_quads(own[id], paired_angles[k][i]);
    }
}

// Holes inside the outer loop, and no two fine boundary segments crossing or touching.
inline void check_loops_do_not_cross(const Oriented_domain& d)
{
  const auto fail = quad_mesh_failure;
  const auto& oriented = d.oriented;
  const auto& positions = d.positions;
  const std::size_t loop_count = oriented.size(), outer = d.outer;
  // Fine boundary segments as pairs of global node ids.
  std::vector<std::pair<std::size_t, std::size_t>> fine_segments;
  for(std::size_t k = 0; k < loop_count; ++k)
    for(std::size_t j = 0; j < oriented[k].size(); ++j)
      fine_segments.push_back({oriented[k][j], oriented[k][(j + 1) % oriented[k].size()]});
  std::vector<std::pair<Uv, Uv>> outer_segments;
  for(std::size_t j = 0; j < oriented[outer].size(); ++j)
    outer_segments.push_back({positions[oriented[outer][j]], positions[oriented[outer][(j + 1) % oriented[outer].size()]]});
  for(std::size_t k = 0; k < loop_count; ++k)
    if(k != outer && !inside_segments(positions[oriented[k][0]], outer_segments))
      fail("quad mesh of a uv domain: hole loop " + std::to_string(k) + " is not inside the outer loop " + std::to_string(outer));
  // Quadratic, so only for moderate sizes; the triangulation still refuses crossing coarse loops.
  if(fine_segments.size() <= 6000)
    for(std::size_t a = 0; a < fine_segments.size(); ++a)
      for(std::size_t b = a + 1; b < fine_segments.size(); ++b)
      {
        const Uv p = positions[fine_segments[a].first], q = positions[fine_segments[a].second];
        const Uv r = positions[fine_segments[b].first], t = positions[fine_segments[b].second];
        if((std::max)(p.u, q.u) < (std::min)(r.u, t.u) || (std::max)(r.u, t.u) < (std::min)(p.u, q.u) ||
           (std::max)(p.v, q.v) < (std::min)(r.v, t.v) || (std::max)(r.v, t.v) < (std::min)(p.v, q.v))
          continue;
        if(fine_segments[a].second == fine_segments[b].first || fine_segments[b].second == fine_segments[a].first)
        {
          // Consecutive segments meet only at their shared node unless they fold back.
          const bool forward = fine_segments[a].second == fine_segments[b].first;
          const Uv shared = forward ? q : p, x = forward ? p : q, y = forward ? t : r;
          if(cross(x - shared, y - shared) == 0 && dot(x - shared, y - shared) > 0)
            fail("quad mesh of a uv domain: a boundary loop folds back on itself");
          continue;
        }
        if(segments_meet(p, q, r, t))
          fail("quad mesh of a uv domain: boundary loops cross or touch each other (or themselves)");
      }
}

// One coarsening attempt: where the domain has narrow gaps (Narrow_gaps.h), the best of the
// mesh with one row of quads across them (then again with spans of 3 where their chains end),
// the mesh with coarse nodes aligned across the gaps, and the plain mesh, by the worst quad
// (the earlier one unless a later one is better by `narrow_gap_quality_margin`); throws the
// plain mesh's error if none is valid.
template <class Point_2, class SizeAt>
Quad_builder quad_builder_for(const Oriented_domain& d, const std::vector<std::vector<Gap_node>>& gap_nodes,
                              const SizeAt& size_at, const Coarsening_costs& costs, std::size_t smoothing_iterations,
                              std::size_t& parity_paths)
{
  typedef internal::uv_quad::Uv_quad_mesher<Point_2, SizeAt> Mesher;
  bool narrow = false, facing = false;
  for(const auto& loop : gap_nodes)
    for(const Gap_node& g : loop)
    {
      narrow = narrow || g.narrow;
      facing = facing || g.facing;
    }
  if(!narrow) return Mesher(d.oriented, d.positions, d.two_quads_wanted, size_at, costs, smoothing_iterations).run(parity_paths);
  std::optional<Quad_builder> best;
  std::string plain_error;
  std::map<std::size_t, bool> span3_requests;
  const auto consider = [&](const Narrow_gap_choice& choice) {
    try
    {
      Mesher mesher(d.oriented, d.positions, d.two_quads_wanted, size_at, costs, smoothing_iterations, choice);
      std::size_t paths = 0;
      Quad_builder mesh = mesher.run(paths);
      if(choice.split_across && choice.span3_at.empty() && mesh.narrow_gap_quads > 0)
        span3_requests = mesher.narrow_gap_span3_requests();
      if(!best || mesh.quality_min > best->quality_min + narrow_gap_quality_margin)
      {
        best = std::move(mesh);
        parity_paths = paths;
      }
    }
    catch(const Sweep_error& e)
    {
      if(!choice.aligned) plain_error = e.what();
    }
  };
  consider({&gap_nodes, true, {}});
  if(!span3_requests.empty()) consider({&gap_nodes, true, span3_requests});
  if(facing) consider({&gap_nodes, false, {}});
  consider({});
  if(!best) throw Sweep_error(Error_code::INVALID_SOURCE_MESH, plain_error);
  return std::move(*best);
}

// The best of the coarsening attempts; `parity_paths` receives its number of parity paths.
template <class Point_2, class SizeAt>
Quad_builder best_quad_builder(const Oriented_domain& d, const SizeAt& size_at, std::size_t smoothing_iterations,
                               std::size_t& parity_paths)
{
  const auto fail = quad_mesh_failure;
  // Coarsening costs, tried in turn until the worst quad reaches 0.2 (else the best valid mesh
  // is kept): the first gives the best meshes on the tests; keeping all re-entrant nodes, then
  // skipping them freely, rescue domains where it inverts a quad; the last keeps every node
  // coarse (spans of 1), for loops so coarse that their chords would cross other loops.
  const std::array<Coarsening_costs, 4> attempts = {{{2., 1.5, 4.}, {10., 1.5, 4.}, {1., 1.5, 4.}, {10., 1.5, 0.}}};
  std::vector<std::vector<Uv>> loops;
  for(const auto& loop : d.oriented)
  {
    loops.emplace_back();
    for(std::size_t id : loop) loops.back().push_back(d.positions[id]);
  }
  const std::vector<std::vector<Gap_node>> gap_nodes = narrow_gap_nodes(loops);
  // A thin ring's single row comes first; a coarsening replaces it only when better by
  // `narrow_gap_quality_margin`, as the one-row variants at narrow gaps.
  std::optional<Quad_builder> ring = thin_ring_quads(d.oriented, d.outer, d.positions, gap_nodes);
  Quad_builder best;
  bool found = false;
  std::string first_error;
  for(const Coarsening_costs& costs : attempts)
  {
    try
    {
      std::size_t paths = 0;
      Quad_builder attempt = quad_builder_for<Point_2>(d, gap_nodes, size_at, costs, smoothing_iterations, paths);
      if(!found || attempt.quality_min > best.quality_min)
      {
        best = std::move(attempt);
        parity_paths = paths;
        found = true;
      }
      if(best.quality_min >= 0.2) break;
    }
    catch(const Sweep_error& e)
    {
      if(first_error.empty()) first_error = e.what();
    }
  }
  if(ring && (!found || !(best.quality_min > ring->quality_min + narrow_gap_quality_margin)))
  {
    parity_paths = 0;
    return std::move(*ring);
  }
  if(!found) fail(first_error);
  return best;
}

} // namespace uv_quad
} // namespace internal

/// \ingroup PkgSweepMesher3CapMeshing
/// Fills `mesh` with an all-quadrilateral mesh of the planar domain bounded by
/// `boundary_loops` in uv, lifted by `cap.point()`. The loops (the outer loop and one per hole,
/// any orientation) give the boundary nodes: each one is a mesh vertex with exactly its input
/// coordinates, there is no other boundary vertex, and the border cycle of each loop visits its
/// nodes in the input cyclic order (reversed for a loop given clockwise for the outer loop or
/// counterclockwise for a hole, since quads are counterclockwise in uv). The uv coordinates are
/// stored in the vertex property `uv_property` (type `Point_2`).
///
/// Method. Each loop is coarsened: normally every second node is kept, the skipped node
/// becoming the "midpoint" of its coarse edge; skipping costs more at sharp and re-entrant
/// corners, so corners stay coarse. An odd loop needs an odd number of coarse edges spanning 3
/// fine edges (2 inner nodes, preferred) or 1 (used when a loop has fewer than 7 nodes, to keep
/// 3 coarse nodes). Interior points are placed one coarse edge inside each coarse boundary node
/// (on its bisector) and on a square lattice of spacing twice the target length kept away from
/// the boundary; with the coarse loops they are triangulated by a
/// `Constrained_Delaunay_triangulation_2` (no refinement: boundary edges are never split; an ear
/// with a flat boundary angle gets a point at its missing square corner). Every coarse face must
/// have an even number of nodes on its border for quads: the coarse edges with an even number of
/// inner nodes ("flipped" edges) are joined in pairs by paths in the dual graph, and each
/// interior edge crossed by a path gets 2 inner nodes instead of 1. Adjacent triangles without a
/// flipped side are then paired into coarse quads (Blossom-quad's idea): a pair is acceptable
/// when its merged quad, measured at its corners between the first fine nodes of its sides, has
/// a minimum corner sine of at least 0.4; the pairing is greedy by that quality, then enlarged by
/// augmenting paths (`internal::Triangle_pairing`). A coarse quad is split into 4 quads (centre
/// and midpoints); templates split a triangle with 2, 2, 2 segments per side into 3 quads, with
/// 3, 3, 2 into 5, with 1, 3, 2 into 4, and with 1, 1, 2 into 1. Interior vertices are smoothed
/// in uv by the smoother of `smooth_quad_mesh_in_uv()` (moves never make the worst incident quad
/// worse), and the result is checked: every quad must have four positive corners. When a
/// coarsening gives an inverted quad, crossing coarse loops or a worst quad below 0.2, other
/// coarsening costs are tried (keeping re-entrant nodes, then every node) and the best valid
/// mesh is returned. Where two parts of the boundary are closer than 1.5 target lengths, each
/// coarsening is also tried with coarse nodes aligned across the gap (loops coarsened after their
/// neighbour keep the nodes that face its coarse nodes; the first centres a coarse edge where the
/// gap is narrowest), and with one row of quads across the gap (coarse quads spanning it split
/// into two, their ends joined by parity paths, then again with spans of 3 next to those ends);
/// the variant with the best worst quad is kept (`number_of_narrow_gap_quads` counts the coarse
/// quads split across). A single loop of 4 nodes gives a single quad.
///
/// \tparam Point_3 the point type of the mesh
/// \tparam Point_2 a point type of a CGAL kernel (its kernel triangulates the coarse domain)
/// \tparam SizingField a callable `double(const Point_2&)`
/// \tparam CapSurface a model with `Point_3 point(const Point_2&) const`
/// \param mesh the output mesh, cleared first
/// \param boundary_loops the boundary nodes in uv, one vector per loop (outer loop and holes);
///        their total number must be even
/// \param target_edge_length the wanted quad edge length in uv at a point of the domain
/// \param cap the surface that lifts a uv point to the mesh point `cap.point(uv)`
/// \param smoothing_iterations the number of averaging passes of the smoother (0: no smoothing)
/// \param uv_property the name of the vertex property that receives the uv coordinates
/// \returns the counts and the quality (`quad_scaled_jacobian_in_uv()`) of the mesh
/// \throws Sweep_error with `ODD_NUMBER_OF_BOUNDARY_NODES` when the nodes are odd in number,
///   `TOO_FEW_BOUNDARY_NODES` for a loop of fewer than 3 nodes, `INVALID_SOURCE_MESH` for
///   non-finite or repeated nodes, loops of zero area, crossing or nested loops, a sizing field
///   that is not positive, or when no valid quad mesh was obtained (the message names the quad).
///
/// \sa `smooth_quad_mesh_in_uv()`, `make_cap_quad_mesh()`
template <class Point_3, class Point_2, class SizingField, class CapSurface>
typename std::enable_if<!std::is_arithmetic<SizingField>::value, Quad_mesh_of_uv_domain_report>::type
make_quad_mesh_of_uv_domain(Surface_mesh<Point_3>& mesh, const std::vector<std::vector<Point_2>>& boundary_loops,
                            const SizingField& target_edge_length, const CapSurface& cap,
                            std::size_t smoothing_iterations = 20, const std::string& uv_property = "v:uv")
{
  return make_quad_mesh_of_uv_domain(mesh, boundary_loops, target_edge_length, cap, Paired_boundary_angles(),
                                     smoothing_iterations, uv_property);
}

/// \ingroup PkgSweepMesher3CapMeshing
/// `make_quad_mesh_of_uv_domain()` for a cap that is swept: `paired.angles[k][i]` is the
/// interior angle (radians) of the other cap at the node that node `i` of loop `k` is swept
/// to. A boundary node is the corner of a single quad only where that suits both caps (the
/// smaller of the sines of angle / quads on the two caps is larger with one quad than with two,
/// which for equal angles means at most 120 degrees); elsewhere its coarse triangles are not
/// paired into its single quad and an ear there gets an interior point.
/// \pre `paired.angles` is empty or has one entry per node of `boundary_loops`
template <class Point_3, class Point_2, class SizingField, class CapSurface>
typename std::enable_if<!std::is_arithmetic<SizingField>::value, Quad_mesh_of_uv_domain_report>::type
make_quad_mesh_of_uv_domain(Surface_mesh<Point_3>& mesh, const std::vector<std::vector<Point_2>>& boundary_loops,
                            const SizingField& target_edge_length, const CapSurface& cap,
                            const Paired_boundary_angles& paired, std::size_t smoothing_iterations = 20,
                            const std::string& uv_property = "v:uv")
{
  using namespace internal::uv_quad;
  const auto fail = quad_mesh_failure;
  const auto size_at = [&](const Uv& p) { return double(target_edge_length(Point_2(p.u, p.v))); };
  CGAL_precondition(paired.angles.empty() || paired.angles.size() == boundary_loops.size());
  for(std::size_t k = 0; k < paired.angles.size(); ++k) CGAL_precondition(paired.angles[k].size() == boundary_loops[k].size());
  Oriented_domain d = oriented_domain(boundary_loops);
  check_loops_do_not_cross(d);
  mark_nodes_wanting_two_quads(d, paired.angles);
  Quad_mesh_of_uv_domain_report report;
  report.loop_first_vertex = d.loop_first_vertex;
  const Quad_builder best = best_quad_builder<Point_2>(d, size_at, smoothing_iterations, report.number_of_parity_paths);
  report.number_of_narrow_gap_quads = best.narrow_gap_quads;
  const std::size_t loop_count = boundary_loops.size(), total = d.total;

  // ---- The output mesh.
  const std::vector<Uv>& uv = best.nodes;
  const auto& quads = best.quads;
  const std::size_t node_count = uv.size();
  const double worst = best.quality_min, sum = best.quality_sum;

  mesh.clear();
  typedef typename Surface_mesh<Point_3>::Vertex_index Vertex_index;
  auto uv_map = mesh.template add_property_map<Vertex_index, Point_2>(uv_property).first;
  std::vector<Vertex_index> vertex(node_count);
  for(std::size_t k = 0; k < loop_count; ++k)
    for(std::size_t i = 0; i < boundary_loops[k].size(); ++i)
    {
      // Boundary nodes keep their input coordinates exactly.
      const Point_2& p = boundary_loops[k][i];
      vertex[report.loop_first_vertex[k] + i] = mesh.add_vertex(cap.point(p));
      uv_map[vertex[report.loop_first_vertex[k] + i]] = p;
    }
  for(std::size_t v = total; v < node_count; ++v)
  {
    const Point_2 p(uv[v].u, uv[v].v);
    vertex[v] = mesh.add_vertex(cap.point(p));
    uv_map[vertex[v]] = p;
  }
  for(const auto& q : quads)
    if(mesh.add_face(vertex[q[0]], vertex[q[1]], vertex[q[2]], vertex[q[3]]) == Surface_mesh<Point_3>::null_face())
      fail("quad mesh of a uv domain: internal error, the quads are not a manifold surface");
  report.number_of_quads = quads.size();
  report.number_of_interior_vertices = node_count - total;
  report.min_scaled_jacobian = worst;
  report.mean_scaled_jacobian = quads.empty() ? 0 : sum / double(quads.size());
  return report;
}

/// \ingroup PkgSweepMesher3CapMeshing
/// `make_quad_mesh_of_uv_domain()` with the same target edge length everywhere.
/// \tparam Point_3 the point type of the mesh
/// \tparam Point_2 a point type of a CGAL kernel
/// \tparam CapSurface a model with `Point_3 point(const Point_2&) const`
/// \param mesh the output mesh, cleared first
/// \param boundary_loops the boundary nodes in uv, one vector per loop; their total number must be even
/// \param target_edge_length the wanted quad edge length in uv
/// \param cap the surface that lifts a uv point to the mesh point `cap.point(uv)`
/// \param smoothing_iterations the number of passes of smoothing over the interior vertices
/// \param uv_property the name of the vertex property that receives the uv coordinates
/// \returns the counts and the quality of the mesh
template <class Point_3, class Point_2, class CapSurface>
Quad_mesh_of_uv_domain_report
make_quad_mesh_of_uv_domain(Surface_mesh<Point_3>& mesh, const std::vector<std::vector<Point_2>>& boundary_loops,
                            double target_edge_length, const CapSurface& cap, std::size_t smoothing_iterations = 20,
                            const std::string& uv_property = "v:uv")
{
  const auto constant = [target_edge_length](const Point_2&) { return target_edge_length; };
  return make_quad_mesh_of_uv_domain(mesh, boundary_loops, constant, cap, smoothing_iterations, uv_property);
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_MESH_OF_UV_DOMAIN_H
