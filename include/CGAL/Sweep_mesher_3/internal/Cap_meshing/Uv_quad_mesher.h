// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_UV_QUAD_MESHER_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_UV_QUAD_MESHER_H

// The phases of the cap mesher (Quad_mesh_of_uv_domain.h) for one choice of the coarsening
// costs, one member function each: coarse loops, interior points, coarse constrained Delaunay
// triangulation, quads across narrow gaps, parity paths, pairing of triangles, fine nodes,
// templates, smoothing, validity.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_smoothing.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Coarse_triangulation.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Narrow_gaps.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_templates.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Triangle_pairing.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Uv_loop_coarsening.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {
namespace uv_quad {

// Tuned distances, in coarse edge lengths d (boundary layer) or lattice lengths H = 2 h:
// - a boundary-layer point closer than 0.68 d to the previous one of its loop replaces it by
//   their midpoint: a ring any denser leaves a small inner region with one lattice point joined
//   to the whole ring (the spring's disc of 32 nodes got an interior vertex of valence 10, min
//   0.58; with 0.68 it gets 0.83, and the other caps of compare_cap_mesher_with_gmsh.py stay
//   within 0.01 of their minimum and mean);
constexpr double ring_merge_distance = 0.68;
// - lattice points are kept 0.5 H from the boundary and 0.7 H from other points: with 0.6 and
//   0.8 the gaps left along the boundary became larger, irregular cells (measured on the caps of
//   benchmark/Sweep_mesher_3/compare_cap_mesher_with_gmsh.py);
constexpr double lattice_boundary_clearance = 0.5;
constexpr double lattice_point_clearance = 0.7;
// - boundary-layer points are kept 0.6 d from the boundary and from each other.
constexpr double layer_clearance = 0.6;
// Two triangles merge into a coarse quad when its quality (merged_quad_quality()) is at least
// this: the corners of its four sub-quads are then at least 0.4 in sine (about 24 degrees).
constexpr double minimum_pair_quality = 0.4;
// Boundary corners turning more than 0.6 pi keep their own triangles (no layer point).
constexpr double sharp_corner_turn = 0.6;
// Ears whose boundary angle is above this (degrees) get a point at their missing square corner;
// an interior point closer to it than `ear_point_snap` d is moved there instead.
constexpr double flat_ear_angle = 140.;
constexpr double ear_point_snap = 0.6;
// The single quad of a triangle with sides 1, 1, 2 has its interior midpoint pushed off the
// coarse edge by this fraction of the distance to the opposite corner.
constexpr double ear_midpoint_push = 0.35;

// The mesher of one uv domain for one choice of the coarsening costs; `run()` throws
// Sweep_error when it cannot produce valid quads.
template <class Point_2, class SizeAt>
class Uv_quad_mesher
{
  typedef typename Kernel_traits<Point_2>::Kernel K;
  typedef Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef Triangulation_face_base_with_info_2<Face_info, K> Fbb;
  typedef Constrained_triangulation_face_base_2<K, Fbb> Fb;
  typedef Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef Constrained_Delaunay_triangulation_2<K, Tds, No_constraint_intersection_tag> CDT;
  typedef typename CDT::Vertex_handle Vertex_handle;
  typedef typename CDT::Face_handle Face_handle;

public:
  // `two_quads_wanted` (by node id, may be empty) marks the boundary nodes that must not be the
  // corner of a single quad; `narrow` says what to do at narrow gaps (Narrow_gaps.h).
  Uv_quad_mesher(const std::vector<std::vector<std::size_t>>& oriented, std::vector<Uv> positions,
                 const std::vector<bool>& two_quads_wanted, const SizeAt& size_at, const Coarsening_costs& costs,
                 std::size_t smoothing_iterations, Narrow_gap_choice narrow = {})
    : oriented(oriented), positions(std::move(positions)), two_quads_wanted(two_quads_wanted), size_at(size_at), costs(costs),
      smoothing_iterations(smoothing_iterations), loop_count(oriented.size()), total(this->positions.size()),
      single_quad(loop_count == 1 && total == 4), narrow(std::move(narrow)), first_interior(total)
  {}

  // The quads, their nodes and their quality; `parity_paths` receives the number of paths.
  Quad_builder run(std::size_t& parity_paths)
  {
    coarsen_loops();
    if(!single_quad) place_interior_points();
    triangulate();
    if(!single_quad && add_points_at_flat_ears()) triangulate();
    positions.insert(positions.end(), lattice.begin(), lattice.end());
    collect_inside_faces();
    if(narrow.split_across && !single_quad) find_narrow_gap_quads();
    parity_paths = join_odd_edges();
    pair_triangles();
    add_fine_nodes();
    apply_templates();
    smooth_and_check();
    return builder;
  }

  // After run(): at each end of a chain of quads across a narrow gap, a boundary node of its
  // cross edge (on the loop of lower index) and whether the span of 3 fine edges should start
  // there (true) or end there (false), leaving the chain: meshed again with these spans, the
  // loop's odd coarse edge is next to the odd cross edge, and the parity path between them
  // stays in one face instead of going round a hole.
  std::map<std::size_t, bool> narrow_gap_span3_requests() const
  {
    std::map<std::size_t, std::pair<std::size_t, std::size_t>> at; // boundary node -> (loop, position)
    for(std::size_t k = 0; k < loop_count; ++k)
      for(std::size_t j = 0; j < oriented[k].size(); ++j) at[oriented[k][j]] = {k, j};
    std::map<std::size_t, bool> requests;
    for(const auto& end : narrow_gap_end_bridge)
    {
      const Edge_key rung = end.first;
      const auto first = at.find(rung.first), second = at.find(rung.second);
      if(first == at.end() || second == at.end()) continue;
      const std::size_t x = first->second <= second->second ? rung.first : rung.second;
      const std::size_t k = at[x].first, n = oriented[k].size();
      // The bridge's boundary edge at x: from x to y or from y to x along the loop.
      const Face_handle f = inside[std::size_t(end.second)], g = inside[narrow_gap_mate[std::size_t(end.second)]];
      for(Face_handle h : {f, g})
        for(int i = 0; i < 3; ++i)
        {
          const Edge_key e = face_edge_key(h, i);
          if(!cdt.is_constrained(typename CDT::Edge(h, i)) || (e.first != x && e.second != x)) continue;
          const std::size_t y = e.first == x ? e.second : e.first;
          requests[x] = !(at[y].first == k && (at[x].second + 2) % n == at[y].second);
        }
    }
    return requests;
  }

private:
  static void fail(const std::string& what) { throw Sweep_error(Error_code::INVALID_SOURCE_MESH, what); }

  // Narrow gaps (narrow_gap_alignment_cost): loop k's coarsening aligned to the loops coarsened
  // before it, its own narrowest nodes centred where the loop across comes later; spans of 3
  // where `narrow.span3_at` asks for them. `coarse` and `midpoints` are the boundary nodes that
  // the loops coarsened so far kept and skipped (the middle of a span of 2).
  Coarsening_preferences coarsening_preferences(std::size_t k, const std::set<std::size_t>& coarse,
                                                const std::set<std::size_t>& midpoints) const
  {
    Coarsening_preferences p;
    if(single_quad) return p;
    const std::size_t n = oriented[k].size();
    if(narrow.aligned)
    {
      p.midpoint_bonus.assign(n, 0.);
      for(std::size_t j = 0; j < n; ++j)
      {
        const Gap_node& g = (*narrow.aligned)[k][j];
        if(!g.facing) continue;
        if(g.facing_loop >= k) p.midpoint_bonus[j] = g.narrowest ? narrow_gap_alignment_cost : 0.;
        else
        {
          const std::size_t across = oriented[g.facing_loop][g.facing_position];
          p.midpoint_bonus[j] = coarse.count(across) ? -narrow_gap_alignment_cost
                                : midpoints.count(across) ? narrow_gap_alignment_cost : 0.;
        }
      }
    }
    if(narrow.span3_at.empty()) return p;
    p.span3_bonus.assign(n, 0.);
    p.span3_bonus_ending.assign(n, 0.);
    for(std::size_t j = 0; j < n; ++j)
    {
      const auto it = narrow.span3_at.find(oriented[k][j]);
      if(it != narrow.span3_at.end())
        (it->second ? p.span3_bonus : p.span3_bonus_ending)[j] = costs.span3_penalty + narrow_gap_span3_bonus_cost;
    }
    return p;
  }

  // Every loop coarsened; each coarse boundary edge keeps its fine nodes.
  void coarsen_loops()
  {
    coarse_loops.assign(loop_count, {});
    std::set<std::size_t> kept, midpoints;
    for(std::size_t k = 0; k < loop_count; ++k)
    {
      const std::size_t n = oriented[k].size();
      std::vector<Uv> loop;
      for(std::size_t id : oriented[k]) loop.push_back(positions[id]);
      const Coarse_loop coarse = coarsen_loop(loop, costs, coarsening_preferences(k, kept, midpoints));
      for(std::size_t i = 0; i < coarse.positions.size(); ++i)
      {
        const std::size_t a = oriented[k][coarse.positions[i]];
        const std::size_t b = oriented[k][(coarse.positions[i] + coarse.spans[i]) % n];
        kept.insert(a);
        if(coarse.spans[i] == 2) midpoints.insert(oriented[k][(coarse.positions[i] + 1) % n]);
        Coarse_edge e;
        e.on_boundary = true;
        for(std::size_t m = 1; m < coarse.spans[i]; ++m) e.inner_nodes.push_back(oriented[k][(coarse.positions[i] + m) % n]);
        if(a > b) std::reverse(e.inner_nodes.begin(), e.inner_nodes.end());
        e.flipped = e.inner_nodes.size() % 2 == 0;
        edges[edge_key(a, b)] = e;
        coarse_loops[k].push_back(a);
        coarse_segments.push_back({positions[a], positions[b]});
        coarse_segment_length.push_back(length(positions[b] - positions[a]));
      }
    }
  }

  // Interior points at twice the target length (a coarse edge becomes two quad edges): a layer
  // along the boundary, then a square lattice.
  void place_interior_points()
  {
    umin = positions[0].u, umax = umin, vmin = positions[0].v, vmax = vmin;
    for(const Uv& p : positions)
    {
      umin = (std::min)(umin, p.u); umax = (std::max)(umax, p.u);
      vmin = (std::min)(vmin, p.v); vmax = (std::max)(vmax, p.v);
    }
    const double diagonal = std::hypot(umax - umin, vmax - vmin);
    double h_min = std::numeric_limits<double>::infinity();
    for(const Uv& p : positions) h_min = (std::min)(h_min, size_at(p));
    for(int i = 0; i <= 32; ++i)
      for(int j = 0; j <= 32; ++j)
        h_min = (std::min)(h_min, size_at({umin + (umax - umin) * i / 32., vmin + (vmax - vmin) * j / 32.}));
    if(!(h_min > 0) || !std::isfinite(h_min))
      fail("quad mesh of a uv domain: the target edge length must be positive and finite");
    spacing = 2 * (std::max)(h_min, diagonal * 1e-3);
    for(std::size_t k = 0; k < loop_count; ++k) add_boundary_layer(coarse_loops[k]);
    Point_cells cells(umin, vmin, spacing);
    for(std::size_t s = 0; s < lattice.size(); ++s) cells.insert(lattice[s], s);
    add_square_lattice(cells);
  }

  // A layer of points one coarse edge inside each coarse boundary node of `loop`, on the
  // bisector (at the corner of the square a straight or right-angled boundary would have there):
  // the boundary then gets quads standing on it rather than ear triangles with an angle near 180
  // degrees at a boundary node. Points too close to another boundary part or to an earlier point
  // are skipped (thin parts, sharp corners).
  void add_boundary_layer(const std::vector<std::size_t>& loop)
  {
    const std::size_t n = loop.size(), loop_start = lattice.size();
    for(std::size_t i = 0; i < n; ++i)
    {
      const Uv previous = positions[loop[(i + n - 1) % n]], here = positions[loop[i]], next = positions[loop[(i + 1) % n]];
      const Uv in = here - previous, out = next - here;
      const double turn = std::atan2(cross(in, out), dot(in, out));
      if(std::abs(turn) > sharp_corner_turn * std::acos(-1.)) continue;
      const Uv normal_in = {-in.v / length(in), in.u / length(in)}, normal_out = {-out.v / length(out), out.u / length(out)};
      const Uv bisector = (1. / length(normal_in + normal_out)) * (normal_in + normal_out);
      const double d = 0.5 * (length(in) + length(out));
      const Uv p = here + (d / std::cos(0.5 * turn)) * bisector;
      if(!inside_segments(p, coarse_segments)) continue;
      bool keep = true;
      for(std::size_t s = 0; s < coarse_segments.size() && keep; ++s)
        if(distance_to_segment(p, coarse_segments[s].first, coarse_segments[s].second) < layer_clearance * d) keep = false;
      if(!keep) continue;
      // Where the boundary curves inwards the bisectors converge: a point too close to the
      // previous one of the loop replaces it by their midpoint (no ear triangle is left).
      if(lattice.size() > loop_start && length(lattice.back() - p) < ring_merge_distance * d)
      {
        lattice.back() = 0.5 * (lattice.back() + p);
        continue;
      }
      for(std::size_t s = 0; s < lattice.size() && keep; ++s)
        if(length(lattice[s] - p) < layer_clearance * d) keep = false;
      if(!keep) continue;
      lattice.push_back(p);
    }
    // The ring's last point too close to its first (0.3 of the last step): merged.
    if(lattice.size() > loop_start + 1 &&
       length(lattice.back() - lattice[loop_start]) < 0.3 * length(lattice.back() - lattice[lattice.size() - 2]))
    {
      lattice[loop_start] = 0.5 * (lattice[loop_start] + lattice.back());
      lattice.pop_back();
    }
  }

  // A square lattice: its Delaunay triangles are right isosceles, and pairs of them make squares.
  // It is turned to the boundary's dominant direction (the mean of the coarse edge directions
  // modulo 90 degrees, weighted by length) and passes through a coarse boundary node, so that a
  // rectangle, turned or not, gets a structured grid.
  void add_square_lattice(Point_cells& cells)
  {
    double c4 = 0, s4 = 0;
    for(const auto& segment : coarse_segments)
    {
      const Uv d = segment.second - segment.first;
      const double phi = std::atan2(d.v, d.u);
      c4 += length(d) * std::cos(4 * phi);
      s4 += length(d) * std::sin(4 * phi);
    }
    const double theta = (c4 == 0 && s4 == 0) ? 0. : 0.25 * std::atan2(s4, c4);
    const Uv axis_u = {std::cos(theta), std::sin(theta)}, axis_v = {-std::sin(theta), std::cos(theta)};
    const Uv origin = positions[coarse_loops[0][0]];
    double a_min = HUGE_VAL, a_max = -HUGE_VAL, b_min = HUGE_VAL, b_max = -HUGE_VAL;
    for(const Uv& p : positions)
    {
      const double a = dot(p - origin, axis_u), b = dot(p - origin, axis_v);
      a_min = (std::min)(a_min, a); a_max = (std::max)(a_max, a);
      b_min = (std::min)(b_min, b); b_max = (std::max)(b_max, b);
    }
    const long long i_min = (long long)std::floor(a_min / spacing), i_max = (long long)std::ceil(a_max / spacing);
    const long long j_min = (long long)std::floor(b_min / spacing), j_max = (long long)std::ceil(b_max / spacing);
    for(long long j = j_min; j <= j_max; ++j)
      for(long long i = i_min; i <= i_max; ++i)
      {
        const Uv p = origin + (double(i) * spacing) * axis_u + (double(j) * spacing) * axis_v;
        if(p.u < umin || p.u > umax || p.v < vmin || p.v > vmax) continue;
        if(!inside_segments(p, coarse_segments) || !lattice_point_is_clear(p, cells)) continue;
        cells.insert(p, lattice.size());
        lattice.push_back(p);
      }
  }

  bool lattice_point_is_clear(const Uv& p, const Point_cells& cells) const
  {
    const double H = 2 * size_at(p);
    for(std::size_t s = 0; s < coarse_segments.size(); ++s)
      if(distance_to_segment(p, coarse_segments[s].first, coarse_segments[s].second) <
         lattice_boundary_clearance * (std::max)(H, coarse_segment_length[s]))
        return false;
    for(std::size_t s = 0; s < positions.size(); ++s)
      if(length(p - positions[s]) < lattice_boundary_clearance * H) return false;
    const long long reach = (long long)std::ceil(lattice_point_clearance * H / spacing);
    for(long long di = -reach; di <= reach; ++di)
      for(long long dj = -reach; dj <= reach; ++dj)
        if(const std::vector<std::size_t>* near = cells.near(p, di, dj))
          for(std::size_t other : *near)
            if(length(lattice[other] - p) < lattice_point_clearance * H) return false;
    return true;
  }

  // The coarse constrained Delaunay triangulation (never refined: boundary edges stay whole).
  void triangulate()
  {
    cdt.clear();
    coarse_vertex.clear();
    for(std::size_t k = 0; k < loop_count; ++k)
      for(std::size_t id : coarse_loops[k])
      {
        Vertex_handle v = cdt.insert(typename K::Point_2(positions[id].u, positions[id].v));
        v->info() = id;
        coarse_vertex[id] = v;
      }
    if(cdt.number_of_vertices() != coarse_vertex.size()) fail("quad mesh of a uv domain: two boundary nodes coincide");
    try
    {
      for(std::size_t k = 0; k < loop_count; ++k)
        for(std::size_t i = 0; i < coarse_loops[k].size(); ++i)
          cdt.insert_constraint(coarse_vertex[coarse_loops[k][i]],
                                coarse_vertex[coarse_loops[k][(i + 1) % coarse_loops[k].size()]]);
    }
    catch(const std::exception&) // CGAL's No_constraint_intersection_tag throws on crossing constraints
    {
      fail("quad mesh of a uv domain: the coarsened boundary loops cross (loops too close for their node spacing)");
    }
    for(std::size_t j = 0; j < lattice.size(); ++j)
    {
      Vertex_handle v = cdt.insert(typename K::Point_2(lattice[j].u, lattice[j].v));
      v->info() = first_interior + j;
    }
    if(cdt.number_of_vertices() != coarse_vertex.size() + lattice.size())
      fail("quad mesh of a uv domain: an interior point fell on a boundary node");
    for(std::size_t k = 0; k < loop_count; ++k)
      for(std::size_t i = 0; i < coarse_loops[k].size(); ++i)
        if(!cdt.is_edge(coarse_vertex[coarse_loops[k][i]], coarse_vertex[coarse_loops[k][(i + 1) % coarse_loops[k].size()]]))
          fail("quad mesh of a uv domain: a coarse boundary edge was split in the triangulation");
    mark_nesting_levels(cdt);
  }

  Uv point_of(Vertex_handle v) const
  {
    return v->info() < first_interior ? positions[v->info()] : lattice[v->info() - first_interior];
  }

  // Ears (a triangle on two boundary edges) at a boundary angle above `flat_ear_angle`, or at a
  // node that wants two quads, would give a single quad with that angle: a point is put where the ear's missing square corner is, moving
  // the nearest interior point there if it is close. Returns whether a point moved or was added
  // (the domain is then triangulated again).
  bool add_points_at_flat_ears()
  {
    bool changed = false;
    for(Face_handle f : cdt.finite_face_handles())
    {
      if(f->info().nesting_level % 2 != 1) continue;
      for(int i = 0; i < 3; ++i)
      {
        if(!cdt.is_constrained(typename CDT::Edge(f, (i + 1) % 3)) || !cdt.is_constrained(typename CDT::Edge(f, (i + 2) % 3)))
          continue;
        const Uv A = point_of(f->vertex(i)), B = point_of(f->vertex((i + 1) % 3)), C = point_of(f->vertex((i + 2) % 3));
        const double angle = std::acos((std::max)(-1., (std::min)(1., dot(B - A, C - A) / (length(B - A) * length(C - A)))));
        if(angle < flat_ear_angle * std::acos(-1.) / 180. && !wants_two_quads(f->vertex(i)->info())) continue;
        const Uv toward = 0.5 * (B + C) - A;
        if(!(length(toward) > 0)) continue;
        const double d = 0.5 * (length(B - A) + length(C - A));
        const Uv p = A + (d / length(toward)) * toward;
        if(!inside_segments(p, coarse_segments)) continue;
        std::size_t nearest = lattice.size();
        double nearest_distance = HUGE_VAL;
        for(std::size_t j = 0; j < lattice.size(); ++j)
          if(length(lattice[j] - p) < nearest_distance) { nearest_distance = length(lattice[j] - p); nearest = j; }
        if(nearest < lattice.size() && nearest_distance < ear_point_snap * d) lattice[nearest] = p;
        else lattice.push_back(p);
        changed = true;
      }
    }
    return changed;
  }

  void collect_inside_faces()
  {
    for(Face_handle f : cdt.finite_face_handles())
      if(f->info().nesting_level % 2 == 1)
      {
        f->info().index = int(inside.size());
        inside.push_back(f);
      }
      else f->info().index = -1;
    if(inside.empty()) fail("quad mesh of a uv domain: the domain has no triangle");
  }

  static Edge_key face_edge_key(Face_handle f, int i)
  {
    return edge_key(f->vertex((i + 1) % 3)->info(), f->vertex((i + 2) % 3)->info());
  }

  // The coarse quad a b c d (counterclockwise) of face f and its neighbour across edge i, whose
  // diagonal b d is that edge.
  static std::array<std::size_t, 4> quad_across(Face_handle f, int i)
  {
    const Face_handle g = f->neighbor(i);
    return {f->vertex(i)->info(), f->vertex((i + 1) % 3)->info(), g->vertex(g->index(f))->info(), f->vertex((i + 2) % 3)->info()};
  }

  // The worse of the two quads of the coarse quad p (counterclockwise) split across a narrow
  // gap, its sides p0 p1 and p2 p3 on the boundary (2 fine segments each), p1 p2 and p3 p0
  // across; -1 if it is no such quad.
  double narrow_gap_quality(const std::array<std::size_t, 4>& p) const
  {
    const auto boundary_midpoint = [&](std::size_t a, std::size_t b) -> const Coarse_edge* {
      const auto it = edges.find(edge_key(a, b));
      return it != edges.end() && it->second.on_boundary && it->second.inner_nodes.size() == 1 ? &it->second : nullptr;
    };
    const auto across = [&](std::size_t a, std::size_t b) {
      const auto it = edges.find(edge_key(a, b));
      return it == edges.end() || !it->second.on_boundary;
    };
    const Coarse_edge *first = boundary_midpoint(p[0], p[1]), *second = boundary_midpoint(p[2], p[3]);
    if(!first || !second || !across(p[1], p[2]) || !across(p[3], p[0])) return -1;
    return narrow_gap_split_quality(positions[p[0]], positions[first->inner_nodes[0]], positions[p[1]], positions[p[2]],
                                    positions[second->inner_nodes[0]], positions[p[3]]);
  }

  // Narrow gaps (Narrow_gaps.h): the best set of disjoint pairs of triangles that span a gap
  // narrower than `narrow_gap_width` fine edges become coarse quads split in two across it.
  // Their cross edges keep one fine segment; one to a face outside them is an odd edge that a
  // parity path joins to another (join_odd_edges()).
  void find_narrow_gap_quads()
  {
    const auto only_two_at = nodes_with_only_two_triangles();
    std::vector<Triangle_pair> candidates;
    for(Face_handle f : inside)
      for(int i = 0; i < 3; ++i)
      {
        Face_handle g = f->neighbor(i);
        const int fi = f->info().index, gi = g->info().index;
        if(cdt.is_constrained(typename CDT::Edge(f, i)) || gi <= fi) continue;
        const auto [a, b, c, d] = quad_across(f, i);
        if(only_two_at(b) || only_two_at(d)) continue;
        // The quad a b c d (diagonal b d): its boundary sides are a b and c d, or b c and d a.
        const double q = (std::max)(narrow_gap_quality({a, b, c, d}), narrow_gap_quality({b, c, d, a}));
        if(q >= minimum_narrow_gap_quality) candidates.push_back({std::size_t(fi), std::size_t(gi), q});
      }
    if(candidates.empty()) return;
    narrow_gap_mate = Triangle_pairing::match(inside.size(), candidates);
    for(Face_handle f : inside)
      for(int i = 0; i < 3; ++i)
      {
        const int gi = f->neighbor(i)->info().index;
        if(narrow_gap_mate[f->info().index] == Triangle_pairing::unpaired || gi == int(narrow_gap_mate[f->info().index]) ||
           cdt.is_constrained(typename CDT::Edge(f, i)))
          continue;
        const Edge_key key = face_edge_key(f, i);
        single_segment.insert(key);
        if(narrow_gap_mate[gi] == Triangle_pairing::unpaired)
        {
          narrow_gap_ends[key] = gi;
          narrow_gap_end_bridge[key] = f->info().index;
        }
      }
  }

  bool in_narrow_gap_quad(int face) const
  {
    return !narrow_gap_mate.empty() && narrow_gap_mate[face] != Triangle_pairing::unpaired;
  }

  // Parity paths: the flipped boundary edges and the ends of the narrow-gap quads joined in pairs
  // through the dual graph (outside the narrow-gap quads); each crossed interior edge toggles
  // between 1 and 2 inner nodes. Returns the number of paths.
  std::size_t join_odd_edges()
  {
    std::size_t paths = 0;
    std::map<Edge_key, int> unpaired(narrow_gap_ends); // odd edge -> the face a path starts from
    for(Face_handle f : inside)
      for(int i = 0; i < 3; ++i)
        if(cdt.is_constrained(typename CDT::Edge(f, i)))
        {
          const auto it = edges.find(face_edge_key(f, i));
          if(it == edges.end()) fail("quad mesh of a uv domain: internal error, unknown boundary edge");
          if(it->second.flipped) unpaired[it->first] = f->info().index;
        }
    while(!unpaired.empty())
    {
      const int start = unpaired.begin()->second;
      unpaired.erase(unpaired.begin());
      std::vector<int> parent(inside.size(), -2);
      std::vector<Edge_key> crossed(inside.size());
      std::deque<int> queue(1, start);
      parent[start] = -1;
      int reached = -1;
      Edge_key end_edge;
      while(!queue.empty() && reached < 0)
      {
        const int fi = queue.front();
        queue.pop_front();
        Face_handle f = inside[fi];
        for(int i = 0; i < 3 && reached < 0; ++i)
        {
          const Edge_key key = face_edge_key(f, i);
          if(cdt.is_constrained(typename CDT::Edge(f, i)) || single_segment.count(key))
          {
            if(unpaired.count(key)) { reached = fi; end_edge = key; }
            continue;
          }
          const int gi = f->neighbor(i)->info().index;
          if(gi < 0 || parent[gi] != -2 || in_narrow_gap_quad(gi)) continue;
          parent[gi] = fi;
          crossed[gi] = key;
          queue.push_back(gi);
        }
      }
      if(reached < 0)
        fail(single_segment.empty() ? "quad mesh of a uv domain: an odd loop cannot be paired (the domain is not connected)"
                                    : "quad mesh of a uv domain: the quads across narrow gaps leave an end that no parity "
                                      "path reaches");
      unpaired.erase(end_edge);
      ++paths;
      for(int fi = reached; parent[fi] >= 0; fi = parent[fi])
        if(!toggled.insert(crossed[fi]).second) toggled.erase(crossed[fi]);
    }
    return paths;
  }

  bool has_flipped_side(Face_handle f) const
  {
    for(int i = 0; i < 3; ++i)
    {
      const Edge_key key = face_edge_key(f, i);
      const auto it = edges.find(key);
      if((it != edges.end() && it->second.flipped) || toggled.count(key) || single_segment.count(key)) return true;
    }
    return false;
  }

  Uv first_fine_node(std::size_t from, std::size_t to) const
  {
    const auto it = edges.find(edge_key(from, to));
    if(it == edges.end() || it->second.inner_nodes.empty()) return 0.5 * (positions[from] + positions[to]);
    return positions[from < to ? it->second.inner_nodes.front() : it->second.inner_nodes.back()];
  }

  // The quality of a merged quad, taken at its corners between the first fine nodes of its
  // sides (on boundary edges the real nodes, which bulge out of the coarse chord on curved
  // boundaries), so that a pair is refused when a corner of its four sub-quads would be flat.
  double merged_quad_quality(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const
  {
    const std::array<std::size_t, 4> corner = {a, b, c, d};
    double worst = scaled_jacobian(positions[a], positions[b], positions[c], positions[d]);
    for(int i = 0; i < 4; ++i)
    {
      const Uv here = positions[corner[i]];
      const Uv next = first_fine_node(corner[i], corner[(i + 1) % 4]) - here;
      const Uv previous = first_fine_node(corner[i], corner[(i + 3) % 4]) - here;
      worst = (std::min)(worst, cross(next, previous) / (length(next) * length(previous)));
    }
    return worst;
  }

  bool wants_two_quads(std::size_t id) const { return id < two_quads_wanted.size() && two_quads_wanted[id]; }

  // Whether a node wants two quads and has only two triangles (merged, they would be its single quad).
  std::function<bool(std::size_t)> nodes_with_only_two_triangles() const
  {
    std::map<std::size_t, int> triangles_at_node;
    for(Face_handle f : inside)
      for(int i = 0; i < 3; ++i)
        if(wants_two_quads(f->vertex(i)->info())) ++triangles_at_node[f->vertex(i)->info()];
    return [this, triangles_at_node](std::size_t id) {
      const auto it = triangles_at_node.find(id);
      return wants_two_quads(id) && it != triangles_at_node.end() && it->second == 2;
    };
  }

  // Pairing of triangles into coarse quads (Blossom-quad idea): acceptable pairs share an
  // interior edge, have no flipped side and merge into a convex quad of quality at least
  // `minimum_pair_quality`; the only two triangles at a node that wants two quads are not paired
  // (their quad would be its single one).
  void pair_triangles()
  {
    const auto only_two_at = nodes_with_only_two_triangles();
    std::vector<Triangle_pair> candidate_pairs;
    for(Face_handle f : inside)
    {
      if(has_flipped_side(f)) continue;
      for(int i = 0; i < 3; ++i)
      {
        Face_handle g = f->neighbor(i);
        if(cdt.is_constrained(typename CDT::Edge(f, i)) || g->info().index <= f->info().index || has_flipped_side(g))
          continue;
        const auto [a, b, c, d] = quad_across(f, i);
        if(only_two_at(b) || only_two_at(d)) continue;
        const double q = merged_quad_quality(a, b, c, d);
        if(q >= minimum_pair_quality) candidate_pairs.push_back({std::size_t(f->info().index), std::size_t(g->info().index), q});
      }
    }
    mate = Triangle_pairing::match(inside.size(), candidate_pairs);
    for(std::size_t fi = 0; fi < narrow_gap_mate.size(); ++fi)
      if(narrow_gap_mate[fi] != Triangle_pairing::unpaired) mate[fi] = narrow_gap_mate[fi];
    for(Face_handle f : inside)
      for(int i = 0; i < 3; ++i)
      {
        const int gi = f->neighbor(i)->info().index;
        if(gi >= 0 && mate[f->info().index] == std::size_t(gi)) merged_diagonals.insert(face_edge_key(f, i));
      }
  }

  // Fine nodes on interior coarse edges: one, two on a parity path, none across a narrow gap.
  void add_fine_nodes()
  {
    builder.nodes = positions;
    for(Face_handle f : inside)
      for(int i = 0; i < 3; ++i)
      {
        const Edge_key key = face_edge_key(f, i);
        if(edges.count(key) || merged_diagonals.count(key)) continue;
        Coarse_edge e;
        const std::size_t segments = single_segment.count(key) ? 1 : toggled.count(key) ? 3 : 2;
        e.flipped = segments != 2;
        for(std::size_t m = 1; m < segments; ++m)
        {
          const double t = double(m) / double(segments);
          e.inner_nodes.push_back(builder.add((1 - t) * positions[key.first] + t * positions[key.second]));
        }
        edges[key] = e;
      }
  }

  // The node ids of the coarse edge from `a` to `b`, both ends included.
  std::vector<std::size_t> side(std::size_t a, std::size_t b)
  {
    std::vector<std::size_t> nodes(1, a);
    std::vector<std::size_t> inner = edges[edge_key(a, b)].inner_nodes;
    if(a > b) std::reverse(inner.begin(), inner.end());
    nodes.insert(nodes.end(), inner.begin(), inner.end());
    return nodes;
  }

  // Templates (Quad_templates.h). Triangles with sides 1, 1, 2 come first: their single quad
  // needs the interior midpoint pushed off the coarse edge (away from the opposite corner).
  void apply_templates()
  {
    std::vector<std::array<std::vector<std::size_t>, 3>> triangles;
    for(Face_handle f : inside)
    {
      const std::size_t fi = std::size_t(f->info().index);
      if(mate[fi] != Triangle_pairing::unpaired)
      {
        if(mate[fi] < fi) continue; // the pair was split from its other triangle
        int i = 0;
        while(f->neighbor(i)->info().index != int(mate[fi])) ++i;
        const auto [a, b, c, d] = quad_across(f, i);
        const std::vector<std::size_t> ab = side(a, b), bc = side(b, c), cd = side(c, d), da = side(d, a);
        if(bc.size() == 1 && da.size() == 1) builder.split_2121(ab, bc, cd, da);
        else if(ab.size() == 1 && cd.size() == 1) builder.split_2121(bc, cd, da, ab);
        else builder.split_2222(ab, bc, cd, da);
        builder.narrow_gap_quads += bc.size() == 1 || ab.size() == 1;
        continue;
      }
      std::array<std::size_t, 3> corner = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
      std::array<std::vector<std::size_t>, 3> sides;
      for(int i = 0; i < 3; ++i) sides[i] = side(corner[i], corner[(i + 1) % 3]);
      // Rotate so that the side with 2 segments is the last one (the only one if any is flipped).
      for(int r = 0; r < 3 && !(sides[2].size() == 2); ++r) std::rotate(sides.begin(), sides.begin() + 1, sides.end());
      if(sides[2].size() != 2) fail("quad mesh of a uv domain: internal error, a triangle has no side with one midpoint");
      triangles.push_back(sides);
    }
    for(const auto& s : triangles)
      if(s[0].size() == 1 && s[1].size() == 1 && s[2][1] >= total)
      {
        const Uv middle = 0.5 * (builder.at(s[2][0]) + builder.at(s[0][0]));
        builder.nodes[s[2][1]] = middle + ear_midpoint_push * (middle - builder.at(s[1][0]));
      }
    for(const auto& s : triangles)
    {
      const std::size_t ab = s[0].size(), bc = s[1].size();
      if(ab == 2 && bc == 2) builder.split_222(s);
      else if(ab == 3 && bc == 3) builder.split_332(s);
      else if(ab == 1 && bc == 3) builder.split_132(s[0][0], s[1][0], s[1][1], s[1][2], s[2][0], s[2][1], false);
      else if(ab == 3 && bc == 1) // mirror: (C, B, a2, a1, A, c1) is a 1, 3, 2 triangle clockwise
        builder.split_132(s[2][0], s[1][0], s[0][2], s[0][1], s[0][0], s[2][1], true);
      else if(ab == 1 && bc == 1) builder.quad(s[0][0], s[1][0], s[2][0], s[2][1]);
      else fail("quad mesh of a uv domain: internal error, a triangle has an unexpected side division");
    }
  }

  // Smoothing of the interior vertices in uv (Quad_mesh_smoothing.h), then every quad must be
  // strictly convex.
  void smooth_and_check()
  {
    std::vector<Uv>& uv = builder.nodes;
    const auto& quads = builder.quads;
    std::vector<bool> fixed(uv.size(), false);
    for(std::size_t v = 0; v < total; ++v) fixed[v] = true;
    Quad_smoothing_options options;
    options.smoothing_passes = smoothing_iterations;
    options.optimization_passes = smoothing_iterations > 0 ? 8 : 0;
    quad_smoothing::smooth(uv, quads, fixed, options);
    double sum = 0, worst = 1.;
    for(std::size_t q = 0; q < quads.size(); ++q)
    {
      const double j = scaled_jacobian(uv[quads[q][0]], uv[quads[q][1]], uv[quads[q][2]], uv[quads[q][3]]);
      if(!(j > 0))
      {
        std::ostringstream message;
        message << "quad mesh of a uv domain: quad " << q << " is inverted or degenerate (scaled Jacobian " << j
                << ", first corner at uv " << uv[quads[q][0]].u << " " << uv[quads[q][0]].v << ")";
        fail(message.str());
      }
      sum += j;
      worst = (std::min)(worst, j);
    }
    builder.quality_min = worst;
    builder.quality_sum = sum;
  }

  // Input.
  const std::vector<std::vector<std::size_t>>& oriented;
  std::vector<Uv> positions; // the boundary nodes, then (after the triangulation) the interior points
  const std::vector<bool>& two_quads_wanted;
  const SizeAt& size_at;
  const Coarsening_costs costs;
  const std::size_t smoothing_iterations, loop_count, total;
  const bool single_quad;
  const Narrow_gap_choice narrow;
  const std::size_t first_interior;
  // Coarse loops and edges.
  std::map<Edge_key, Coarse_edge> edges;
  std::vector<std::pair<Uv, Uv>> coarse_segments;
  std::vector<double> coarse_segment_length;
  std::vector<std::vector<std::size_t>> coarse_loops;
  // Interior points and their bounding box and spacing.
  std::vector<Uv> lattice;
  double umin = 0, umax = 0, vmin = 0, vmax = 0, spacing = 0;
  // The coarse triangulation, its triangles in the domain, the parity paths and the pairs.
  CDT cdt;
  std::map<std::size_t, Vertex_handle> coarse_vertex;
  std::vector<Face_handle> inside;
  std::set<Edge_key> toggled;
  // The quads across narrow gaps: each triangle's mate, their cross edges, and those of them
  // that end a chain (-> the face outside).
  std::vector<std::size_t> narrow_gap_mate;
  std::set<Edge_key> single_segment;
  std::map<Edge_key, int> narrow_gap_ends, narrow_gap_end_bridge; // -> the face outside, inside
  std::vector<std::size_t> mate;
  std::set<Edge_key> merged_diagonals;
  Quad_builder builder;
};

} // namespace uv_quad
} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_UV_QUAD_MESHER_H
