// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_UNTANGLING_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_UNTANGLING_H

// The fallback of the target smoothing (Target_cap_smoothing.h), for targets that the affine
// projection of eq. (14) folds beyond what Laplacian untangling repairs (stars, holes that move
// and resize). All in the target's uv plane, boundary nodes fixed exactly:
// (a) Harmonic map. Each free node is the mean-value combination (Floater 2003) of its edge
//     neighbours, the weights computed once on the SOURCE mesh, the boundary nodes at their
//     target parameters: one sparse linear system (Eigen SparseLU, factorized once for u and v).
//     It maps the source mesh onto the target as a discrete harmonic map: the composition of
//     Cai and Tautges's (2013) two harmonic maps (source to disc, disc to target) in one solve.
//     The weights are positive, so on a convex target without holes every quad comes out convex
//     (Tutte, Floater; Gortler, Gotsman and Thurston 2006 for polygonal faces).
// (b) Untangling by optimization, where (a) still folds (concave or multiply connected targets):
//     Knupp's untangling function (Knupp 2001, "Hexahedral and tetrahedral mesh untangling"),
//     f = sum over the quad corners c of max(0, beta_c - alpha_c)^2, with alpha_c the signed area
//     of corner c (cross product of its two edges) and beta_c a small fraction of the corner's
//     expected area, minimized node by node (Gauss-Seidel sweeps). Every alpha_c is affine in
//     the position of any one node, so each node's part of f is a convex piecewise quadratic,
//     minimized by Newton steps with a backtracking line search: f never increases. f = 0
//     means every corner is convex, i.e. no quad folds.
// (c) The guarded smoother of Quad_mesh_smoothing.h then raises the worst quads without folding
//     any (Target_cap_smoothing.h calls it).
// When folds remain, why_target_stays_folded() names what makes the target impossible to fill
// (a boundary loop that crosses itself, loops in the wrong places or directions, a corner fixed
// by the boundary alone) or, failing that, where the untangling stopped.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_smoothing.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {
namespace target_untangling {

using quad_smoothing::cross;
using quad_smoothing::dot;
using quad_smoothing::norm;
using quad_smoothing::Point;
typedef std::array<std::size_t, 4> Quad;

inline double scaled_jacobian(const std::vector<Point>& uv, const Quad& q)
{
  return quad_smoothing::quad_scaled_jacobian(uv[q[0]], uv[q[1]], uv[q[2]], uv[q[3]]);
}

// The quads with a non-positive scaled Jacobian in uv (folded, or with a zero-length edge).
inline std::vector<std::size_t> folded_quads(const std::vector<Point>& uv, const std::vector<Quad>& quads)
{
  std::vector<std::size_t> folded;
  for(std::size_t q = 0; q < quads.size(); ++q)
    if(!(scaled_jacobian(uv, quads[q]) > 0)) folded.push_back(q);
  return folded;
}

inline double worst_quad(const std::vector<Point>& uv, const std::vector<Quad>& quads)
{
  double worst = 1.;
  for(const Quad& q : quads) worst = (std::min)(worst, scaled_jacobian(uv, q));
  return worst;
}

inline double quad_area(const std::vector<Point>& uv, const Quad& q)
{
  return 0.5 * (cross(uv[q[0]], uv[q[1]]) + cross(uv[q[1]], uv[q[2]]) + cross(uv[q[2]], uv[q[3]]) + cross(uv[q[3]], uv[q[0]]));
}

// ---- (a) The harmonic map

// The edge neighbours of every node, each once.
inline std::vector<std::vector<std::size_t>> edge_neighbours(std::size_t number_of_nodes, const std::vector<Quad>& quads)
{
  std::vector<std::vector<std::size_t>> neighbours(number_of_nodes);
  for(const Quad& q : quads)
    for(int c = 0; c < 4; ++c)
    {
      neighbours[q[c]].push_back(q[(c + 1) % 4]);
      neighbours[q[c]].push_back(q[(c + 3) % 4]);
    }
  for(auto& list : neighbours)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbours;
}

// Floater's mean-value weights of the edge neighbours of an interior node at `centre`,
// w_j = (tan(a_{j-1} / 2) + tan(a_j / 2)) / |p_j - centre| with a_j the angle between the
// directions to consecutive neighbours (sorted by angle, so either orientation of the source
// works); positive whenever every a_j is below pi. A node whose neighbours leave a gap of pi or
// more (a flat or reflex source corner) gets Tutte's uniform weights, positive too.
inline std::vector<double> mean_value_weights(const Point& centre, const std::vector<Point>& neighbours)
{
  const std::size_t d = neighbours.size();
  const double pi = std::acos(-1.);
  std::vector<std::pair<double, std::size_t>> by_angle;
  for(std::size_t j = 0; j < d; ++j)
  {
    const Point e = neighbours[j] - centre;
    by_angle.emplace_back(std::atan2(e.v, e.u), j);
  }
  std::sort(by_angle.begin(), by_angle.end());
  std::vector<double> half_angle_tangent(d), weights(d, 1.);
  for(std::size_t k = 0; k < d; ++k)
  {
    const double gap = (k + 1 < d ? by_angle[k + 1].first : by_angle[0].first + 2 * pi) - by_angle[k].first;
    if(!(gap < pi - 1e-9) || d < 3) return weights;
    half_angle_tangent[k] = std::tan(gap / 2);
  }
  for(std::size_t k = 0; k < d; ++k)
  {
    const std::size_t j = by_angle[k].second;
    const double length = norm(neighbours[j] - centre);
    if(!(length > 0)) return std::vector<double>(d, 1.);
    weights[j] = (half_angle_tangent[(k + d - 1) % d] + half_angle_tangent[k]) / length;
  }
  return weights;
}

// Moves every free node of `uv` to the discrete harmonic map of the source mesh with the fixed
// nodes where `uv` has them. Returns false (uv unchanged) when the system cannot be solved.
inline bool harmonic_map(const std::vector<Point>& source_uv, const std::vector<Quad>& quads, const std::vector<bool>& fixed,
                         std::vector<Point>& uv)
{
  const std::size_t n = uv.size();
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> unknown(n, none);
  std::size_t unknowns = 0;
  for(std::size_t v = 0; v < n; ++v)
    if(!fixed[v]) unknown[v] = unknowns++;
  if(unknowns == 0) return true;
  const std::vector<std::vector<std::size_t>> neighbours = edge_neighbours(n, quads);
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd right_hand_side = Eigen::MatrixXd::Zero(Eigen::Index(unknowns), 2);
  for(std::size_t v = 0; v < n; ++v)
  {
    if(fixed[v]) continue;
    std::vector<Point> ring;
    for(std::size_t w : neighbours[v]) ring.push_back(source_uv[w]);
    const std::vector<double> weights = mean_value_weights(source_uv[v], ring);
    double total = 0;
    for(double w : weights) total += w;
    const Eigen::Index row = Eigen::Index(unknown[v]);
    entries.emplace_back(row, row, 1.);
    for(std::size_t j = 0; j < ring.size(); ++j) // row: x_v - sum_j (w_j / total) x_j = 0
    {
      const std::size_t w = neighbours[v][j];
      const double weight = weights[j] / total;
      if(fixed[w])
      {
        right_hand_side(row, 0) += weight * uv[w].u;
        right_hand_side(row, 1) += weight * uv[w].v;
      }
      else entries.emplace_back(row, Eigen::Index(unknown[w]), -weight);
    }
  }
  Eigen::SparseMatrix<double> system{Eigen::Index(unknowns), Eigen::Index(unknowns)};
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
  solver.compute(system); // mean-value weights are not symmetric: LU, not Cholesky
  if(solver.info() != Eigen::Success) return false;
  const Eigen::MatrixXd solution = solver.solve(right_hand_side);
  if(solver.info() != Eigen::Success || !solution.allFinite()) return false;
  for(std::size_t v = 0; v < n; ++v)
    if(!fixed[v]) uv[v] = {solution(Eigen::Index(unknown[v]), 0), solution(Eigen::Index(unknown[v]), 1)};
  return true;
}

// ---- (b) Knupp's untangling

// beta_c as a fraction of the corner's expected area: its quad's source area scaled by the ratio
// of the target's area to the source's (a global beta would be out of reach for the small quads
// of a graded mesh or of a shrinking hole). Every fraction from 0.1 to 0.5 untangles all the
// valid caps of test_target_cap_smoothing; after the guarded smoother (40 passes) the worst quad
// of those whose harmonic map folds is 0.09 / 0.30 / 0.40 / 0.24 / 0.31 for 0.1 / 0.2 / 0.3 /
// 0.4 / 0.5 in the ranges, 0.08 / 0.07 / 0.14 / 0.04 / 0.03 beyond them, in at most
// 1091 / 1227 / 324 / 5000 / 5000 sweeps: too small a margin leaves slivers, too large a one is
// out of reach in the squeezed parts and distorts the rest.
constexpr double untangling_area_fraction = 0.3;

inline std::vector<double> corner_area_floors(const std::vector<Point>& source_uv, const std::vector<Point>& uv,
                                              const std::vector<Quad>& quads)
{
  double source_area = 0, target_area = 0;
  for(std::size_t q = 0; q < quads.size(); ++q)
  {
    source_area += std::abs(quad_area(source_uv, quads[q]));
    target_area += quad_area(uv, quads[q]);
  }
  const double ratio = source_area > 0 ? std::abs(target_area) / source_area : 0.;
  std::vector<double> floors(quads.size());
  for(std::size_t q = 0; q < quads.size(); ++q)
    floors[q] = untangling_area_fraction * ratio * std::abs(quad_area(source_uv, quads[q]));
  return floors;
}

class Corner_untangler
{
public:
  // `floors[q]` is beta for the corners of quad q.
  Corner_untangler(std::vector<Point>& uv, const std::vector<Quad>& quads, const std::vector<bool>& fixed,
                   const std::vector<double>& floors)
    : uv_(uv), quads_(quads), fixed_(fixed), floors_(floors), incident_(uv.size())
  {
    for(std::size_t q = 0; q < quads.size(); ++q)
      for(int c = 0; c < 4; ++c) incident_[quads[q][c]].push_back({q, c});
  }

  // Gauss-Seidel sweeps over the free nodes until no quad folds, f = 0, or f stops decreasing;
  // returns the number of sweeps. The guarded smoother does the rest: going on to f = 0 takes
  // 109341 sweeps instead of 1613 on test_target_cap_smoothing's caps (f = 0 is out of reach on
  // some) and leaves worse quads (worst 0.37 and 0.14 instead of 0.41 and 0.16).
  std::size_t untangle(std::size_t max_sweeps)
  {
    double previous = total_penalty();
    std::size_t sweeps = 0, stalled = 0;
    while(sweeps < max_sweeps && previous > 0)
    {
      ++sweeps;
      for(std::size_t v = 0; v < uv_.size(); ++v)
        if(!fixed_[v]) minimize_at(v);
      if(folded_quads(uv_, quads_).empty()) break;
      const double current = total_penalty();
      // Slow progress is still progress: stop only after many sweeps without a real decrease.
      stalled = current < previous * (1 - 1e-6) ? 0 : stalled + 1;
      previous = current;
      if(stalled >= 20) break;
    }
    return sweeps;
  }

  double total_penalty() const
  {
    double f = 0;
    for(std::size_t q = 0; q < quads_.size(); ++q)
      for(int c = 0; c < 4; ++c)
      {
        const Quad& quad = quads_[q];
        const double alpha = cross(uv_[quad[(c + 1) % 4]] - uv_[quad[c]], uv_[quad[(c + 3) % 4]] - uv_[quad[c]]);
        f += hinge(floors_[q] - alpha);
      }
    return f;
  }

private:
  // alpha(x) = dot(gradient, x) + offset for the position x of the node being moved.
  struct Affine_corner
  {
    Point gradient;
    double offset, floor;
  };

  static double hinge(double shortfall) { return shortfall > 0 ? shortfall * shortfall : 0.; }
  static Point perpendicular(const Point& a) { return {-a.v, a.u}; } // cross(a, x) = dot(perpendicular(a), x)

  // The three corners of each incident quad whose signed area depends on node v (the corner at
  // v and its two neighbours' corners; the opposite corner does not move with v).
  void corners_at(std::size_t v, std::vector<Affine_corner>& corners) const
  {
    corners.clear();
    for(const auto& [q, c] : incident_[v])
    {
      const Quad& quad = quads_[q];
      const Point& next = uv_[quad[(c + 1) % 4]];
      const Point& opposite = uv_[quad[(c + 2) % 4]];
      const Point& previous = uv_[quad[(c + 3) % 4]];
      const double floor = floors_[q];
      corners.push_back({perpendicular(previous - next), cross(next, previous), floor}); // cross(next - x, previous - x)
      corners.push_back({perpendicular(opposite - next), cross(next, opposite), floor}); // cross(opposite - next, x - next)
      corners.push_back({-1. * perpendicular(opposite - previous), cross(opposite, previous), floor}); // cross(x - previous, opposite - previous)
    }
  }

  static double penalty(const std::vector<Affine_corner>& corners, const Point& x)
  {
    double f = 0;
    for(const Affine_corner& a : corners) f += hinge(a.floor - (dot(a.gradient, x) + a.offset));
    return f;
  }

  // Newton steps on node v's convex piecewise quadratic, with a backtracking line search.
  void minimize_at(std::size_t v)
  {
    corners_at(v, corners_);
    Point x = uv_[v];
    double f = penalty(corners_, x);
    for(int iteration = 0; iteration < 20 && f > 0; ++iteration)
    {
      Point gradient = {0, 0};
      double h_uu = 0, h_uv = 0, h_vv = 0;
      for(const Affine_corner& a : corners_)
      {
        const double shortfall = a.floor - (dot(a.gradient, x) + a.offset);
        if(!(shortfall > 0)) continue;
        gradient = gradient - (2 * shortfall) * a.gradient;
        h_uu += 2 * a.gradient.u * a.gradient.u;
        h_uv += 2 * a.gradient.u * a.gradient.v;
        h_vv += 2 * a.gradient.v * a.gradient.v;
      }
      // One active corner gives a rank-one Hessian whose null direction the gradient does not
      // have: a tiny ridge keeps the solve defined without changing the step.
      const double ridge = 1e-9 * (h_uu + h_vv);
      h_uu += ridge;
      h_vv += ridge;
      const double determinant = h_uu * h_vv - h_uv * h_uv;
      if(!(determinant > 0)) break;
      const Point step = {-(h_vv * gradient.u - h_uv * gradient.v) / determinant,
                          -(h_uu * gradient.v - h_uv * gradient.u) / determinant};
      const double slope = dot(gradient, step);
      bool decreased = false;
      for(double t = 1.; t > 1e-6; t *= 0.5)
      {
        const Point y = x + t * step;
        const double fy = penalty(corners_, y);
        if(fy < f + 1e-4 * t * slope)
        {
          x = y;
          f = fy;
          decreased = true;
          break;
        }
      }
      if(!decreased) break;
    }
    uv_[v] = x;
  }

  std::vector<Point>& uv_;
  const std::vector<Quad>& quads_;
  const std::vector<bool>& fixed_;
  const std::vector<double>& floors_;
  std::vector<std::vector<std::pair<std::size_t, int>>> incident_; // (quad, corner) at each node
  std::vector<Affine_corner> corners_;                              // scratch for minimize_at()
};

// ---- Why folds remain

inline double loop_signed_area(const std::vector<Point>& uv, const std::vector<std::size_t>& loop)
{
  double twice = 0;
  for(std::size_t j = 0; j < loop.size(); ++j) twice += cross(uv[loop[j]], uv[loop[(j + 1) % loop.size()]]);
  return twice / 2;
}

// Whether the closed segments [a, b] and [c, d] meet (touching counts).
inline bool segments_meet(const Point& a, const Point& b, const Point& c, const Point& d)
{
  const auto side = [](const Point& p, const Point& q, const Point& r) {
    const double s = cross(q - p, r - p);
    return (s > 0) - (s < 0);
  };
  const auto within = [](const Point& p, const Point& q, const Point& r) { // r on line pq: inside [p, q]?
    return (std::min)(p.u, q.u) <= r.u && r.u <= (std::max)(p.u, q.u) && (std::min)(p.v, q.v) <= r.v && r.v <= (std::max)(p.v, q.v);
  };
  const int s1 = side(a, b, c), s2 = side(a, b, d), s3 = side(c, d, a), s4 = side(c, d, b);
  if(s1 * s2 < 0 && s3 * s4 < 0) return true;
  return (s1 == 0 && within(a, b, c)) || (s2 == 0 && within(a, b, d)) || (s3 == 0 && within(c, d, a)) ||
         (s4 == 0 && within(c, d, b));
}

inline bool inside_loop(const std::vector<Point>& uv, const std::vector<std::size_t>& loop, const Point& p)
{
  bool inside = false;
  for(std::size_t j = 0, k = loop.size() - 1; j < loop.size(); k = j++)
  {
    const Point &a = uv[loop[j]], &b = uv[loop[k]];
    if((a.v > p.v) != (b.v > p.v) && p.u < a.u + (p.v - a.v) * (b.u - a.u) / (b.v - a.v)) inside = !inside;
  }
  return inside;
}

// A pair of boundary edges that meet without being consecutive on one loop, as a sentence.
inline std::string crossing_boundary_edges(const std::vector<Point>& uv, const std::vector<std::vector<std::size_t>>& loops)
{
  for(std::size_t l = 0; l < loops.size(); ++l)
    for(std::size_t m = l; m < loops.size(); ++m)
      for(std::size_t i = 0; i < loops[l].size(); ++i)
        for(std::size_t j = (l == m ? i + 1 : 0); j < loops[m].size(); ++j)
        {
          const std::size_t n = loops[l].size();
          if(l == m && (j == i + 1 || (i == 0 && j == n - 1))) continue; // consecutive edges share a node
          const std::size_t a = loops[l][i], b = loops[l][(i + 1) % n];
          const std::size_t c = loops[m][j], d = loops[m][(j + 1) % loops[m].size()];
          if(!segments_meet(uv[a], uv[b], uv[c], uv[d])) continue;
          std::ostringstream msg;
          if(l == m) msg << "the target boundary loop " << l << " crosses itself";
          else msg << "the target boundary loops " << l << " and " << m << " cross each other";
          msg << " in the target's parameter space (its edge between nodes " << a << " and " << b << " meets the edge between nodes "
              << c << " and " << d << "): no mesh fills a boundary that crosses itself; check that the target's boundary nodes "
              << "follow its boundary loops in order";
          return msg.str();
        }
  return std::string();
}

// A loop in the wrong place or running the wrong way compared with the source, as a sentence.
inline std::string misplaced_loop(const std::vector<Point>& source_uv, const std::vector<Point>& uv,
                                  const std::vector<std::vector<std::size_t>>& loops)
{
  std::size_t outer = 0;
  for(std::size_t l = 1; l < loops.size(); ++l)
    if(std::abs(loop_signed_area(source_uv, loops[l])) > std::abs(loop_signed_area(source_uv, loops[outer]))) outer = l;
  const double outer_turn = loop_signed_area(source_uv, loops[outer]) * loop_signed_area(uv, loops[outer]);
  std::ostringstream msg;
  for(std::size_t l = 0; l < loops.size(); ++l)
  {
    if(l == outer) continue;
    if(!inside_loop(uv, loops[outer], uv[loops[l].front()]))
      msg << "the target hole loop " << l << " lies outside the target's outer loop " << outer
          << " in the target's parameter space: give the target the same holes as the source, inside its outer loop";
    else if(loop_signed_area(source_uv, loops[l]) * loop_signed_area(uv, loops[l]) * outer_turn < 0)
      msg << "the target hole loop " << l << " runs the other way round than in the source, relative to the outer loop "
          << outer << ": target node i must correspond to source node i, in the same direction along every loop";
    for(std::size_t m = 0; m < loops.size() && msg.str().empty(); ++m)
      if(m != outer && m != l && inside_loop(uv, loops[m], uv[loops[l].front()]))
        msg << "the target hole loop " << l << " lies inside the target hole loop " << m
            << ": give the target the same holes as the source, side by side";
    if(!msg.str().empty()) return msg.str();
  }
  return std::string();
}

// A quad corner that only boundary nodes define (a boundary node with a single quad, say) and
// that the target boundary makes reflex or flat: no interior move can make that quad convex.
inline std::string corner_fixed_by_the_boundary(const std::vector<Point>& uv, const std::vector<Quad>& quads,
                                                const std::vector<bool>& fixed)
{
  for(std::size_t q = 0; q < quads.size(); ++q)
    for(int c = 0; c < 4; ++c)
    {
      const std::size_t at = quads[q][c], next = quads[q][(c + 1) % 4], previous = quads[q][(c + 3) % 4];
      if(!fixed[at] || !fixed[next] || !fixed[previous] || cross(uv[next] - uv[at], uv[previous] - uv[at]) > 0) continue;
      const Point a = uv[next] - uv[at], b = uv[previous] - uv[at];
      const double degrees = std::atan2(cross(a, b), dot(a, b)) * 180 / std::acos(-1.);
      std::ostringstream msg;
      msg << "the corner of quadrilateral " << q << " at boundary node " << at << " lies between the boundary nodes " << next
          << " and " << previous << " and the target boundary turns it to " << (degrees < 0 ? degrees + 360 : degrees)
          << " degrees: with the boundary nodes fixed that quadrilateral cannot be convex; mesh the source cap so that this "
          << "node has more than one quadrilateral, or match the target's boundary nodes differently";
      return msg.str();
    }
  return std::string();
}

// Why the quads `folded` of the target stay folded, in words a user can act on.
inline std::string why_target_stays_folded(const std::vector<Point>& source_uv, const std::vector<Point>& uv,
                                           const std::vector<Quad>& quads, const std::vector<std::vector<std::size_t>>& loops,
                                           const std::vector<bool>& fixed, const std::vector<std::size_t>& folded)
{
  for(const std::string& reason :
      {crossing_boundary_edges(uv, loops), misplaced_loop(source_uv, uv, loops), corner_fixed_by_the_boundary(uv, quads, fixed)})
    if(!reason.empty()) return reason;
  std::ostringstream msg;
  const Quad& first = quads[folded.front()];
  msg << "the untangling did not converge: quadrilateral " << folded.front() << " (nodes " << first[0] << ", " << first[1]
      << ", " << first[2] << ", " << first[3] << ") stays folded near the target parameter (" << uv[first[0]].u << ", "
      << uv[first[0]].v << "); the source cap mesh is too coarse there for the target's shape: refine it";
  return msg.str();
}

} // namespace target_untangling
} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_TARGET_CAP_UNTANGLING_H
