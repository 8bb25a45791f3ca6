// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_QUAD_MESH_OF_UV_DOMAIN_H
#define CGAL_SWEEP_MESHER_3_QUAD_MESH_OF_UV_DOMAIN_H

#include <CGAL/license/Sweep_mesher_3.h>

// Step 1 for general caps: an unstructured all-quadrilateral mesh of a planar (uv) domain with
// holes whose boundary nodes are imposed. Method (details at make_quad_mesh_of_uv_domain()):
// coarsen each loop to every second node, triangulate the coarse domain with an offset layer
// and a square lattice of interior points, carry the parity of odd loops along dual paths whose
// edges get two nodes instead of one, pair triangles into quads, split every coarse face into
// quadrilaterals, smooth in uv (Quad_mesh_smoothing.h).

#include <CGAL/Sweep_mesher_3/Quad_mesh_smoothing.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Triangle_pairing.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <list>
#include <map>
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
  double min_scaled_jacobian = 0;              ///< min over quads of `quad_scaled_jacobian_in_uv()`
  double mean_scaled_jacobian = 0;             ///< mean over quads of `quad_scaled_jacobian_in_uv()`
  std::vector<std::size_t> loop_first_vertex;  ///< index of the vertex of node 0 of each loop
};

namespace internal {
namespace uv_quad {

typedef quad_smoothing::Point Uv;
using quad_smoothing::cross;
using quad_smoothing::dot;
inline double length(const Uv& a) { return quad_smoothing::norm(a); }

// Min over the four corners of sin(corner angle), signed: > 0 iff the quad is strictly convex
// and counterclockwise; a zero-length edge counts as -1 (degenerate).
inline double scaled_jacobian(const Uv& p0, const Uv& p1, const Uv& p2, const Uv& p3)
{
  return quad_smoothing::quad_scaled_jacobian(p0, p1, p2, p3);
}

inline double signed_area(const std::vector<Uv>& loop)
{
  double area = 0;
  for(std::size_t i = 0; i < loop.size(); ++i)
    area += cross(loop[i], loop[(i + 1) % loop.size()]);
  return area / 2;
}

inline double distance_to_segment(const Uv& p, const Uv& a, const Uv& b)
{
  const Uv ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? (std::max)(0., (std::min)(1., dot(p - a, ab) / l2)) : 0.;
  return length(p - (a + t * ab));
}

// Even-odd rule over all segments: inside the outer loop and outside every hole.
inline bool inside_segments(const Uv& p, const std::vector<std::pair<Uv, Uv>>& segments)
{
  bool inside = false;
  for(const auto& s : segments)
  {
    const Uv& a = s.first;
    const Uv& b = s.second;
    if((a.v > p.v) != (b.v > p.v))
    {
      const double u_at = a.u + (p.v - a.v) / (b.v - a.v) * (b.u - a.u);
      if(p.u < u_at) inside = !inside;
    }
  }
  return inside;
}

// Whether two segments share a point (crossing, touching or overlapping).
inline bool segments_meet(const Uv& a, const Uv& b, const Uv& c, const Uv& d)
{
  const auto sign = [](double x) { return (x > 0) - (x < 0); };
  const auto within = [](const Uv& p, const Uv& q, const Uv& r) { // r collinear with pq: on it?
    return (std::min)(p.u, q.u) <= r.u && r.u <= (std::max)(p.u, q.u) && (std::min)(p.v, q.v) <= r.v &&
           r.v <= (std::max)(p.v, q.v);
  };
  const int d1 = sign(cross(b - a, c - a)), d2 = sign(cross(b - a, d - a));
  const int d3 = sign(cross(d - c, a - c)), d4 = sign(cross(d - c, b - c));
  if(d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(a, b, c)) || (d2 == 0 && within(a, b, d)) || (d3 == 0 && within(c, d, a)) ||
         (d4 == 0 && within(c, d, b));
}

// Costs of the loop coarsening: skipping a re-entrant node costs `reflex_factor` times more
// than skipping a convex one turning as much; spans of 3 and of 1 fine edges have a penalty.
struct Coarsening_costs
{
  double reflex_factor, span3_penalty, span1_penalty;
};

// One coarse boundary loop: positions (in the oriented fine loop) of its coarse nodes; the
// span from coarse node i to i+1 covers span[i] fine edges (1, 2 or 3).
struct Coarse_loop
{
  std::vector<std::size_t> positions;
  std::vector<std::size_t> spans;
};

// Chooses the coarse nodes of one oriented loop (domain on the left). A span of 2 fine edges is
// the normal case: its middle node becomes the coarse edge's midpoint. Odd loops need an odd
// number of spans of 1 or 3 edges ("flipped" spans); spans of 3 are preferred because their
// triangles get better templates. Skipping a node costs more the sharper it turns, most for
// re-entrant corners, so that corners stay coarse nodes. At least 3 coarse nodes are kept.
inline Coarse_loop coarsen_loop(const std::vector<Uv>& loop, const Coarsening_costs& costs)
{
  const std::size_t n = loop.size();
  const double pi = std::acos(-1.);
  std::vector<double> skip_cost(n);
  for(std::size_t j = 0; j < n; ++j)
  {
    const Uv in = loop[j] - loop[(j + n - 1) % n], out = loop[(j + 1) % n] - loop[j];
    const double turn = std::atan2(cross(in, out), dot(in, out));
    const double r = turn / (pi / 6);
    skip_cost[j] = r * r * (turn < 0 ? costs.reflex_factor : 1.);
  }
  auto span_cost = [&](std::size_t start, std::size_t span) {
    double c = span == 1 ? costs.span1_penalty : (span == 3 ? costs.span3_penalty : 0.);
    for(std::size_t k = 1; k < span; ++k) c += skip_cost[(start + k) % n];
    return c;
  };
  // Starting nodes to try: the most expensive nodes to skip, and 0 and 1 for smooth loops.
  std::vector<std::size_t> order(n);
  for(std::size_t j = 0; j < n; ++j) order[j] = j;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return skip_cost[a] > skip_cost[b]; });
  std::set<std::size_t> starts = {0, 1 % n};
  for(std::size_t j = 0; j < (std::min)(n, std::size_t(6)); ++j) starts.insert(order[j]);

  const double infinity = std::numeric_limits<double>::infinity();
  Coarse_loop best;
  double best_cost = infinity;
  for(std::size_t s : starts)
  {
    // cost[t][c]: best cost to reach relative position t with c coarse edges (c capped at 3).
    std::vector<std::array<double, 4>> cost(n + 1);
    std::vector<std::array<std::pair<std::size_t, std::size_t>, 4>> from(n + 1);
    for(auto& c : cost) c.fill(infinity);
    cost[0][0] = 0;
    for(std::size_t t = 0; t < n; ++t)
      for(std::size_t c = 0; c < 4; ++c)
      {
        if(cost[t][c] == infinity) continue;
        for(std::size_t span = 1; span <= 3 && t + span <= n; ++span)
        {
          const std::size_t c2 = (std::min)(c + 1, std::size_t(3));
          const double value = cost[t][c] + span_cost(s + t, span);
          if(value < cost[t + span][c2])
          {
            cost[t + span][c2] = value;
            from[t + span][c2] = {t, c};
          }
        }
      }
    if(cost[n][3] < best_cost)
    {
      best_cost = cost[n][3];
      Coarse_loop candidate;
      std::size_t t = n, c = 3;
      std::vector<std::size_t> ends;
      while(t > 0)
      {
        ends.push_back(t);
        const auto previous = from[t][c];
        t = previous.first;
        c = previous.second;
      }
      std::reverse(ends.begin(), ends.end());
      std::size_t previous_end = 0;
      for(std::size_t e : ends)
      {
        candidate.positions.push_back((s + previous_end) % n);
        candidate.spans.push_back(e - previous_end);
        previous_end = e;
      }
      best = candidate;
    }
  }
  return best;
}

// A coarse edge and the fine nodes inside it, listed from its smaller to its larger end id.
struct Coarse_edge
{
  std::vector<std::size_t> inner_nodes;
  bool on_boundary = false;
  bool flipped = false; // an even number of inner nodes: carries parity
  std::size_t segments() const { return inner_nodes.size() + 1; }
};

typedef std::pair<std::size_t, std::size_t> Edge_key;
inline Edge_key edge_key(std::size_t a, std::size_t b) { return a < b ? Edge_key(a, b) : Edge_key(b, a); }

struct Face_info
{
  int nesting_level = -1;
  int index = -1;
};

template <class CDT>
void mark_nesting_levels(CDT& cdt)
{
  typedef typename CDT::Face_handle Face_handle;
  typedef typename CDT::Edge Edge;
  for(Face_handle f : cdt.all_face_handles()) f->info().nesting_level = -1;
  std::list<Edge> border;
  auto flood = [&](Face_handle start, int level) {
    if(start->info().nesting_level != -1) return;
    std::list<Face_handle> queue(1, start);
    while(!queue.empty())
    {
      Face_handle f = queue.front();
      queue.pop_front();
      if(f->info().nesting_level != -1) continue;
      f->info().nesting_level = level;
      for(int i = 0; i < 3; ++i)
      {
        Face_handle g = f->neighbor(i);
        if(g->info().nesting_level != -1) continue;
        if(cdt.is_constrained(Edge(f, i))) border.push_back(Edge(f, i));
        else queue.push_back(g);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while(!border.empty())
  {
    const Edge e = border.front();
    border.pop_front();
    Face_handle g = e.first->neighbor(e.second);
    if(g->info().nesting_level == -1) flood(g, e.first->info().nesting_level + 1);
  }
}

// Node positions and quads under construction; a side of a coarse triangle is its list of
// node ids from one corner to the next (corners included).
struct Quad_builder
{
  std::vector<Uv> nodes;
  std::vector<std::array<std::size_t, 4>> quads;
  double quality_min = -1, quality_sum = 0;
  std::size_t add(const Uv& p)
  {
    nodes.push_back(p);
    return nodes.size() - 1;
  }
  void quad(std::size_t a, std::size_t b, std::size_t c, std::size_t d) { quads.push_back({a, b, c, d}); }
  void quad_reversed(std::size_t a, std::size_t b, std::size_t c, std::size_t d) { quads.push_back({d, c, b, a}); }
  Uv at(std::size_t i) const { return nodes[i]; }

  // Sides with 2, 2, 2 segments: centroid and three midpoints (three quads).
  void split_222(const std::array<std::vector<std::size_t>, 3>& s)
  {
    const std::size_t A = s[0][0], mAB = s[0][1], B = s[1][0], mBC = s[1][1], C = s[2][0], mCA = s[2][1];
    const Uv corners = (1. / 3.) * (at(A) + at(B) + at(C));
    const Uv middles = (1. / 3.) * (at(mAB) + at(mBC) + at(mCA));
    const std::size_t G = add(0.5 * (corners + middles));
    quad(A, mAB, G, mCA);
    quad(B, mBC, G, mAB);
    quad(C, mCA, G, mBC);
  }
  // A coarse quad with 2 segments per side: centre and four midpoints (four quads).
  void split_2222(const std::vector<std::size_t>& ab, const std::vector<std::size_t>& bc,
                  const std::vector<std::size_t>& cd, const std::vector<std::size_t>& da)
  {
    const std::size_t A = ab[0], mAB = ab[1], B = bc[0], mBC = bc[1], C = cd[0], mCD = cd[1], D = da[0], mDA = da[1];
    const Uv corners = 0.25 * (at(A) + at(B) + at(C) + at(D));
    const Uv middles = 0.25 * (at(mAB) + at(mBC) + at(mCD) + at(mDA));
    const std::size_t G = add(0.5 * (corners + middles));
    quad(A, mAB, G, mDA);
    quad(B, mBC, G, mAB);
    quad(C, mCD, G, mBC);
    quad(D, mDA, G, mCD);
  }
  // Sides with 3, 3, 2 segments (AB, BC, CA): three structured blocks meeting at G, near B.
  void split_332(const std::array<std::vector<std::size_t>, 3>& s)
  {
    const std::size_t A = s[0][0], a1 = s[0][1], a2 = s[0][2], B = s[1][0], b1 = s[1][1], b2 = s[1][2];
    const std::size_t C = s[2][0], c1 = s[2][1];
    const Uv centroid = (1. / 3.) * (at(A) + at(B) + at(C));
    const std::size_t G = add(0.5 * (at(a2) + at(b1) - at(B)) + 0.5 * centroid);
    const std::size_t R = add(0.5 * (at(G) + at(c1)));
    quad(A, a1, R, c1);
    quad(a1, a2, G, R);
    quad(a2, B, b1, G);
    quad(b1, b2, R, G);
    quad(b2, C, c1, R);
  }
  // Sides with 1, 3, 2 segments (AB, BC, CA): four quads. With mirror, the triangle is given
  // clockwise as (C, B, A) of the counterclockwise one, and quads are reversed.
  void split_132(std::size_t A, std::size_t B, std::size_t b1, std::size_t b2, std::size_t C, std::size_t c1,
                 bool mirror)
  {
    const std::size_t P = add((1. / 3.) * (at(A) + at(B) + at(C)));
    const std::size_t Q = add((1. / 3.) * (at(P) + at(b2) + at(c1)));
    const std::array<std::array<std::size_t, 4>, 4> q = {{{A, B, b1, P}, {P, b1, b2, Q}, {Q, b2, C, c1}, {A, P, Q, c1}}};
    for(const auto& f : q)
      if(mirror) quad_reversed(f[0], f[1], f[2], f[3]);
      else quad(f[0], f[1], f[2], f[3]);
  }
};

template <class Point_2>
Uv to_uv(const Point_2& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

// The coarsening, triangulation, parity paths, templates and smoothing, for one choice of the
// coarsening costs; throws Sweep_error when it cannot produce valid quads.
template <class Point_2, class SizeAt>
Quad_builder build_uv_quads(const std::vector<std::vector<std::size_t>>& oriented, std::vector<Uv> positions,
                            const SizeAt& size_at, const Coarsening_costs& costs, std::size_t smoothing_iterations,
                            std::size_t& parity_paths)
{
  typedef typename Kernel_traits<Point_2>::Kernel K;
  typedef Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef Triangulation_face_base_with_info_2<Face_info, K> Fbb;
  typedef Constrained_triangulation_face_base_2<K, Fbb> Fb;
  typedef Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef Constrained_Delaunay_triangulation_2<K, Tds, No_constraint_intersection_tag> CDT;
  typedef typename CDT::Vertex_handle Vertex_handle;
  typedef typename CDT::Face_handle Face_handle;

  const auto fail = [](const std::string& what) { throw Sweep_error(Error_code::INVALID_SOURCE_MESH, what); };
  const std::size_t loop_count = oriented.size();
  const std::size_t total = positions.size();
  parity_paths = 0;

  // ---- Coarse loops.
  std::map<Edge_key, Coarse_edge> edges;
  std::vector<std::pair<Uv, Uv>> coarse_segments;
  std::vector<double> coarse_segment_length;
  std::vector<std::vector<std::size_t>> coarse_loops(loop_count);
  for(std::size_t k = 0; k < loop_count; ++k)
  {
    const std::size_t n = oriented[k].size();
    const Coarse_loop coarse = coarsen_loop([&] {
      std::vector<Uv> loop;
      for(std::size_t id : oriented[k]) loop.push_back(positions[id]);
      return loop;
    }(), costs);
    for(std::size_t i = 0; i < coarse.positions.size(); ++i)
    {
      const std::size_t a = oriented[k][coarse.positions[i]];
      const std::size_t b = oriented[k][(coarse.positions[i] + coarse.spans[i]) % n];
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

  // ---- Interior lattice points at twice the target length (a coarse edge becomes two quad edges).
  std::vector<Uv> lattice;
  const bool single_quad = loop_count == 1 && total == 4;
  if(!single_quad)
  {
    double umin = positions[0].u, umax = umin, vmin = positions[0].v, vmax = vmin;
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
    const double spacing = 2 * (std::max)(h_min, diagonal * 1e-3);
    // Accepted points hashed in cells of `spacing`, to test the distance to earlier ones.
    std::unordered_map<long long, std::vector<std::size_t>> cells;
    const auto cell_of = [&](const Uv& p, long long di, long long dj) {
      const long long i = (long long)std::floor((p.u - umin) / spacing) + di;
      const long long j = (long long)std::floor((p.v - vmin) / spacing) + dj;
      return i * 1000003LL + j;
    };
    // First a layer of points one coarse edge inside each coarse boundary node, on the bisector
    // (at the corner of the square a straight or right-angled boundary would have there): the
    // boundary then gets quads standing on it rather than ear triangles with an angle near 180
    // degrees at a boundary node. Points too close to another boundary part or to an earlier
    // point are skipped (thin parts, sharp corners).
    for(std::size_t k = 0; k < loop_count; ++k)
    {
      const std::vector<std::size_t>& loop = coarse_loops[k];
      const std::size_t n = loop.size(), loop_start = lattice.size();
      for(std::size_t i = 0; i < n; ++i)
      {
        const Uv previous = positions[loop[(i + n - 1) % n]], here = positions[loop[i]], next = positions[loop[(i + 1) % n]];
        const Uv in = here - previous, out = next - here;
        const double turn = std::atan2(cross(in, out), dot(in, out));
        if(std::abs(turn) > 0.6 * std::acos(-1.)) continue; // sharp corners keep their own triangles
        const Uv normal_in = {-in.v / length(in), in.u / length(in)}, normal_out = {-out.v / length(out), out.u / length(out)};
        const Uv bisector = (1. / length(normal_in + normal_out)) * (normal_in + normal_out);
        const double d = 0.5 * (length(in) + length(out));
        const Uv p = here + (d / std::cos(0.5 * turn)) * bisector;
        if(!inside_segments(p, coarse_segments)) continue;
        bool keep = true;
        for(std::size_t s = 0; s < coarse_segments.size() && keep; ++s)
          if(distance_to_segment(p, coarse_segments[s].first, coarse_segments[s].second) < 0.6 * d) keep = false;
        if(!keep) continue;
        // Where the boundary curves inwards the bisectors converge: a point too close to the
        // previous one of the loop replaces it by their midpoint (no ear triangle is left). Closer
        // than 0.68 of a coarse edge: a ring any denser leaves a small inner region one lattice
        // point joined to the whole ring (the spring's disc of 32 nodes got an interior vertex of
        // valence 10, min 0.58; with 0.68 it gets 0.83, and the other caps of
        // compare_cap_mesher_with_gmsh.py stay within 0.01 of their minimum and mean).
        if(lattice.size() > loop_start && length(lattice.back() - p) < 0.68 * d)
        {
          lattice.back() = 0.5 * (lattice.back() + p);
          continue;
        }
        for(std::size_t s = 0; s < lattice.size() && keep; ++s)
          if(length(lattice[s] - p) < 0.6 * d) keep = false;
        if(!keep) continue;
        lattice.push_back(p);
      }
      if(lattice.size() > loop_start + 1 && length(lattice.back() - lattice[loop_start]) < 0.3 * length(lattice.back() - lattice[lattice.size() - 2]))
      {
        lattice[loop_start] = 0.5 * (lattice[loop_start] + lattice.back());
        lattice.pop_back();
      }
    }
    for(std::size_t s = 0; s < lattice.size(); ++s) cells[cell_of(lattice[s], 0, 0)].push_back(s);
    // A square lattice: its Delaunay triangles are right isosceles, and pairs of them make squares.
    // It is turned to the boundary's dominant direction (the mean of the coarse edge directions
    // modulo 90 degrees, weighted by length) and passes through a coarse boundary node, so that a
    // rectangle, turned or not, gets a structured grid.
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
        if(!inside_segments(p, coarse_segments)) continue;
        // Kept at half a coarse length from the boundary and 0.7 of one from other points: with
        // 0.6 and 0.8 the gaps left along the boundary became larger, irregular cells (measured
        // on the caps of benchmark/Sweep_mesher_3/compare_cap_mesher_with_gmsh.py).
        const double H = 2 * size_at(p);
        bool keep = true;
        for(std::size_t s = 0; s < coarse_segments.size() && keep; ++s)
          if(distance_to_segment(p, coarse_segments[s].first, coarse_segments[s].second) <
             0.5 * (std::max)(H, coarse_segment_length[s]))
            keep = false;
        for(std::size_t s = 0; s < positions.size() && keep; ++s)
          if(length(p - positions[s]) < 0.5 * H) keep = false;
        const long long reach = (long long)std::ceil(0.7 * H / spacing);
        for(long long di = -reach; di <= reach && keep; ++di)
          for(long long dj = -reach; dj <= reach && keep; ++dj)
          {
            const auto it = cells.find(cell_of(p, di, dj));
            if(it == cells.end()) continue;
            for(std::size_t other : it->second)
              if(length(lattice[other] - p) < 0.7 * H) { keep = false; break; }
          }
        if(!keep) continue;
        cells[cell_of(p, 0, 0)].push_back(lattice.size());
        lattice.push_back(p);
      }
  }

  // ---- Coarse constrained Delaunay triangulation (never refined: boundary edges stay whole).
  const std::size_t first_interior = positions.size();
  CDT cdt;
  std::map<std::size_t, Vertex_handle> coarse_vertex;
  const auto triangulate = [&]() {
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
    catch(const std::exception&)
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
  };
  const auto point_of = [&](Vertex_handle v) {
    return v->info() < first_interior ? positions[v->info()] : lattice[v->info() - first_interior];
  };
  // Ears (a triangle on two boundary edges) at a boundary angle above 140 degrees would give a
  // quad with that angle: a point is put where the ear's missing square corner is, moving the
  // nearest interior point there if it is close, and the domain is triangulated again.
  triangulate();
  if(!single_quad)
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
        if(angle < 140. * std::acos(-1.) / 180.) continue;
        const Uv toward = 0.5 * (B + C) - A;
        if(!(length(toward) > 0)) continue;
        const double d = 0.5 * (length(B - A) + length(C - A));
        const Uv p = A + (d / length(toward)) * toward;
        if(!inside_segments(p, coarse_segments)) continue;
        std::size_t nearest = lattice.size();
        double nearest_distance = HUGE_VAL;
        for(std::size_t j = 0; j < lattice.size(); ++j)
          if(length(lattice[j] - p) < nearest_distance) { nearest_distance = length(lattice[j] - p); nearest = j; }
        if(nearest < lattice.size() && nearest_distance < 0.6 * d) lattice[nearest] = p;
        else lattice.push_back(p);
        changed = true;
      }
    }
    if(changed) triangulate();
  }
  positions.insert(positions.end(), lattice.begin(), lattice.end());
  std::vector<Face_handle> inside;
  for(Face_handle f : cdt.finite_face_handles())
    if(f->info().nesting_level % 2 == 1)
    {
      f->info().index = int(inside.size());
      inside.push_back(f);
    }
    else f->info().index = -1;
  if(inside.empty()) fail("quad mesh of a uv domain: the domain has no triangle");

  // ---- Parity paths: join flipped boundary edges in pairs through the dual graph; each
  // crossed interior edge toggles between 1 and 2 inner nodes.
  const auto face_edge_key = [](Face_handle f, int i) {
    return edge_key(f->vertex((i + 1) % 3)->info(), f->vertex((i + 2) % 3)->info());
  };
  std::map<Edge_key, int> unpaired; // flipped boundary edge -> its inside face
  for(Face_handle f : inside)
    for(int i = 0; i < 3; ++i)
      if(cdt.is_constrained(typename CDT::Edge(f, i)))
      {
        const auto it = edges.find(face_edge_key(f, i));
        if(it == edges.end()) fail("quad mesh of a uv domain: internal error, unknown boundary edge");
        if(it->second.flipped) unpaired[it->first] = f->info().index;
      }
  std::set<Edge_key> toggled;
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
        if(cdt.is_constrained(typename CDT::Edge(f, i)))
        {
          const auto it = unpaired.find(key);
          if(it != unpaired.end()) { reached = fi; end_edge = key; }
          continue;
        }
        const int gi = f->neighbor(i)->info().index;
        if(gi < 0 || parent[gi] != -2) continue;
        parent[gi] = fi;
        crossed[gi] = key;
        queue.push_back(gi);
      }
    }
    if(reached < 0) fail("quad mesh of a uv domain: an odd loop cannot be paired (the domain is not connected)");
    unpaired.erase(end_edge);
    ++parity_paths;
    for(int fi = reached; parent[fi] >= 0; fi = parent[fi])
      if(!toggled.insert(crossed[fi]).second) toggled.erase(crossed[fi]);
  }

  // ---- Pairing of triangles into coarse quads (Blossom-quad idea): acceptable pairs share an
  // interior edge, have no flipped side and merge into a convex quad of quality >= 0.3.
  const auto has_flipped_side = [&](Face_handle f) {
    for(int i = 0; i < 3; ++i)
    {
      const Edge_key key = face_edge_key(f, i);
      const auto it = edges.find(key);
      if((it != edges.end() && it->second.flipped) || toggled.count(key)) return true;
    }
    return false;
  };
  // The quality of a merged quad is taken at its corners between the first fine nodes of its
  // sides (on boundary edges the real nodes, which bulge out of the coarse chord on curved
  // boundaries), so that a pair is refused when a corner of its four sub-quads would be flat.
  const auto first_fine_node = [&](std::size_t from, std::size_t to) {
    const auto it = edges.find(edge_key(from, to));
    if(it == edges.end() || it->second.inner_nodes.empty()) return 0.5 * (positions[from] + positions[to]);
    return positions[from < to ? it->second.inner_nodes.front() : it->second.inner_nodes.back()];
  };
  const auto merged_quad_quality = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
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
  };
  std::vector<Triangle_pair> candidate_pairs;
  for(Face_handle f : inside)
  {
    if(has_flipped_side(f)) continue;
    for(int i = 0; i < 3; ++i)
    {
      Face_handle g = f->neighbor(i);
      if(cdt.is_constrained(typename CDT::Edge(f, i)) || g->info().index <= f->info().index || has_flipped_side(g))
        continue;
      const std::size_t a = f->vertex(i)->info(), b = f->vertex((i + 1) % 3)->info(), d = f->vertex((i + 2) % 3)->info();
      const std::size_t c = g->vertex(g->index(f))->info();
      const double q = merged_quad_quality(a, b, c, d);
      if(q >= 0.4) candidate_pairs.push_back({std::size_t(f->info().index), std::size_t(g->info().index), q});
    }
  }
  const std::vector<std::size_t> mate = Triangle_pairing::match(inside.size(), candidate_pairs);
  std::set<Edge_key> merged_diagonals;
  for(Face_handle f : inside)
    for(int i = 0; i < 3; ++i)
    {
      const int gi = f->neighbor(i)->info().index;
      if(gi >= 0 && mate[f->info().index] == std::size_t(gi)) merged_diagonals.insert(face_edge_key(f, i));
    }

  // ---- Fine nodes on interior coarse edges.
  Quad_builder builder;
  builder.nodes = positions;
  for(Face_handle f : inside)
    for(int i = 0; i < 3; ++i)
    {
      const Edge_key key = face_edge_key(f, i);
      if(edges.count(key) || merged_diagonals.count(key)) continue;
      Coarse_edge e;
      e.flipped = toggled.count(key) > 0;
      const std::size_t segments = e.flipped ? 3 : 2;
      for(std::size_t m = 1; m < segments; ++m)
      {
        const double t = double(m) / double(segments);
        e.inner_nodes.push_back(builder.add((1 - t) * positions[key.first] + t * positions[key.second]));
      }
      edges[key] = e;
    }
  const auto side = [&](std::size_t a, std::size_t b) {
    std::vector<std::size_t> nodes(1, a);
    std::vector<std::size_t> inner = edges[edge_key(a, b)].inner_nodes;
    if(a > b) std::reverse(inner.begin(), inner.end());
    nodes.insert(nodes.end(), inner.begin(), inner.end());
    return nodes;
  };

  // ---- Templates. Triangles with sides 1, 1, 2 come first: their single quad needs the
  // interior midpoint pushed off the coarse edge (away from the opposite corner).
  std::vector<std::array<std::vector<std::size_t>, 3>> triangles;
  for(Face_handle f : inside)
  {
    const std::size_t fi = std::size_t(f->info().index);
    if(mate[fi] != Triangle_pairing::unpaired)
    {
      if(mate[fi] < fi) continue; // the pair was split from its other triangle
      int i = 0;
      while(f->neighbor(i)->info().index != int(mate[fi])) ++i;
      Face_handle g = f->neighbor(i);
      const std::size_t a = f->vertex(i)->info(), b = f->vertex((i + 1) % 3)->info(), d = f->vertex((i + 2) % 3)->info();
      const std::size_t c = g->vertex(g->index(f))->info();
      builder.split_2222(side(a, b), side(b, c), side(c, d), side(d, a));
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
      builder.nodes[s[2][1]] = middle + 0.35 * (middle - builder.at(s[1][0]));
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

  // ---- Smoothing of interior vertices in uv (Quad_mesh_smoothing.h).
  std::vector<Uv>& uv = builder.nodes;
  const auto& quads = builder.quads;
  {
    std::vector<bool> fixed(uv.size(), false);
    for(std::size_t v = 0; v < total; ++v) fixed[v] = true;
    Quad_smoothing_options options;
    options.smoothing_passes = smoothing_iterations;
    options.optimization_passes = smoothing_iterations > 0 ? 8 : 0;
    quad_smoothing::smooth(uv, quads, fixed, options);
  }
  const auto quality = [&](std::size_t q) {
    return scaled_jacobian(uv[quads[q][0]], uv[quads[q][1]], uv[quads[q][2]], uv[quads[q][3]]);
  };

  // ---- Validity.
  double sum = 0, worst = 1.;
  for(std::size_t q = 0; q < quads.size(); ++q)
  {
    const double j = quality(q);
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
  return builder;
}


} // namespace uv_quad
} // namespace internal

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
/// mesh is returned. A single loop of 4 nodes gives a single quad.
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
  using namespace internal::uv_quad;

  const auto fail = [](const std::string& what) { throw Sweep_error(Error_code::INVALID_SOURCE_MESH, what); };
  const auto size_at = [&](const Uv& p) { return double(target_edge_length(Point_2(p.u, p.v))); };

  // ---- Input checks and orientation: outer loop counterclockwise, holes clockwise.
  const std::size_t loop_count = boundary_loops.size();
  if(loop_count == 0) throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, "quad mesh of a uv domain: no boundary loop");
  std::size_t total = 0;
  Quad_mesh_of_uv_domain_report report;
  std::vector<std::vector<Uv>> input_loops(loop_count);
  for(std::size_t k = 0; k < loop_count; ++k)
  {
    const auto& loop = boundary_loops[k];
    if(loop.size() < 3)
      throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, "quad mesh of a uv domain: boundary loop " + std::to_string(k) +
                                                                " has " + std::to_string(loop.size()) + " nodes (at least 3 needed)");
    report.loop_first_vertex.push_back(total);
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
  std::size_t outer = 0;
  std::vector<double> areas(loop_count);
  for(std::size_t k = 0; k < loop_count; ++k)
  {
    areas[k] = signed_area(input_loops[k]);
    if(!(std::abs(areas[k]) > 0)) fail("quad mesh of a uv domain: boundary loop " + std::to_string(k) + " has zero area");
    if(std::abs(areas[k]) > std::abs(areas[outer])) outer = k;
  }
  // oriented[k][j] is the global id (input order) of the j-th node along the oriented loop.
  std::vector<std::vector<std::size_t>> oriented(loop_count);
  std::vector<Uv> positions;
  for(std::size_t k = 0; k < loop_count; ++k)
  {
    const std::size_t n = input_loops[k].size();
    const bool reverse = (k == outer) ? areas[k] < 0 : areas[k] > 0;
    for(std::size_t j = 0; j < n; ++j)
      oriented[k].push_back(report.loop_first_vertex[k] + (reverse ? (n - j) % n : j));
    for(const Uv& p : input_loops[k]) positions.push_back(p);
  }
  {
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

  // Coarsening costs, tried in turn until the worst quad reaches 0.2 (else the best valid mesh
  // is kept): the first gives the best meshes on the tests; keeping all re-entrant nodes, then
  // skipping them freely, rescue domains where it inverts a quad; the last keeps every node
  // coarse (spans of 1), for loops so coarse that their chords would cross other loops.
  const std::array<Coarsening_costs, 4> attempts = {{{2., 1.5, 4.}, {10., 1.5, 4.}, {1., 1.5, 4.}, {10., 1.5, 0.}}};
  Quad_builder best;
  bool found = false;
  std::string first_error;
  for(const Coarsening_costs& costs : attempts)
  {
    try
    {
      std::size_t paths = 0;
      Quad_builder attempt =
        build_uv_quads<Point_2>(oriented, positions, size_at, costs, smoothing_iterations, paths);
      if(!found || attempt.quality_min > best.quality_min)
      {
        best = std::move(attempt);
        report.number_of_parity_paths = paths;
        found = true;
      }
      if(best.quality_min >= 0.2) break;
    }
    catch(const Sweep_error& e)
    {
      if(first_error.empty()) first_error = e.what();
    }
  }
  if(!found) fail(first_error);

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

#endif // CGAL_SWEEP_MESHER_3_QUAD_MESH_OF_UV_DOMAIN_H
