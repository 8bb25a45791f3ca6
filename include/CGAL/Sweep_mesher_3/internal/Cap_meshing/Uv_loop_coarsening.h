// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_UV_LOOP_COARSENING_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_UV_LOOP_COARSENING_H

// The uv geometry of the cap mesher (Quad_mesh_of_uv_domain.h) and its first phase: each
// boundary loop coarsened to every second node, odd loops with one span of 1 or 3 edges.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_smoothing.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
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

// Where one loop should be coarsened otherwise (by node of the loop; empty: nowhere): skipping
// node j costs `midpoint_bonus[j]` less, and a span of 3 fine edges costs `span3_bonus[j]` less
// when it starts at node j and `span3_bonus_ending[j]` less when it ends there.
struct Coarsening_preferences
{
  std::vector<double> midpoint_bonus, span3_bonus, span3_bonus_ending;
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
inline Coarse_loop coarsen_loop(const std::vector<Uv>& loop, const Coarsening_costs& costs,
                                const Coarsening_preferences& preferences = {})
{
  const auto bonus = [](const std::vector<double>& b, std::size_t j) { return j < b.size() ? b[j] : 0.; };
  const std::size_t n = loop.size();
  const double pi = std::acos(-1.);
  std::vector<double> skip_cost(n);
  for(std::size_t j = 0; j < n; ++j)
  {
    const Uv in = loop[j] - loop[(j + n - 1) % n], out = loop[(j + 1) % n] - loop[j];
    const double turn = std::atan2(cross(in, out), dot(in, out));
    const double r = turn / (pi / 6);
    skip_cost[j] = r * r * (turn < 0 ? costs.reflex_factor : 1.) - bonus(preferences.midpoint_bonus, j);
  }
  auto span_cost = [&](std::size_t start, std::size_t span) {
    double c = span == 1 ? costs.span1_penalty : (span == 3 ? costs.span3_penalty : 0.);
    if(span == 3)
      c -= bonus(preferences.span3_bonus, start % n) + bonus(preferences.span3_bonus_ending, (start + 3) % n);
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

} // namespace uv_quad
} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_UV_LOOP_COARSENING_H
