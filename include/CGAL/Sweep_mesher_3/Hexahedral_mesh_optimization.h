// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_HEXAHEDRAL_MESH_OPTIMIZATION_H
#define CGAL_SWEEP_MESHER_3_HEXAHEDRAL_MESH_OPTIMIZATION_H

#include <CGAL/license/Sweep_mesher_3.h>

// The paper's second smoothing (section 3, example 7), as a guarded local optimization: where
// the layers of a non-affine sweep leave poor or inverted hexahedra, each inner node around them
// moves to raise the worst scaled Jacobian of its own hexahedra (the max-min problem of
// Freitag and Plassmann's local optimization, solved per node by a line search along the active
// corner's gradient, a pattern search and the centroid of its cells). A move is kept only when
// the node's worst cell gets strictly better, or (for an inner node) stays while its other cells
// improve, so the mesh minimum never decreases and inverted cells are untangled from the worst one up. Nodes on
// the boundary quadrilaterals stay where they are, but for those given as sliding nodes, which
// move in their surface's parameters: so every node stays on the input surface.

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>

#include <CGAL/Kernel_traits.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <limits>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Sweep
/// When the hexahedral mesh is optimized after the sweep.
enum class Mesh_optimization
{
  NEVER,       ///< keep the sweep's nodes (the paper's layers exactly)
  WHEN_NEEDED, ///< optimize when a hexahedron is inverted or the minimum scaled Jacobian is below the threshold
  ALWAYS       ///< always optimize the nodes of the hexahedra below the threshold
};

/// \ingroup PkgSweepMesher3Sweep
/// Options of `optimize_hexahedral_mesh()`.
struct Hexahedral_optimization_options
{
  /// when to optimize
  Mesh_optimization policy = Mesh_optimization::WHEN_NEEDED;
  /// the hexahedra whose scaled Jacobian is below this are improved (and `WHEN_NEEDED` runs
  /// only when the minimum is below it)
  double optimize_below = 0.5;
  /// passes over the nodes of the poor hexahedra; a pass that improves nothing ends the work
  std::size_t max_passes = 40;
};

/// \ingroup PkgSweepMesher3Sweep
/// What `optimize_hexahedral_mesh()` found and did (scaled Jacobians as
/// `hexahedron_scaled_jacobian()`; degenerate hexahedra count as inverted).
struct Hexahedral_optimization_report
{
  bool optimized = false;                 ///< whether nodes were optimized
  double min_before = 0, min_after = 0;   ///< worst scaled Jacobian before and after
  double mean_before = 0, mean_after = 0; ///< mean scaled Jacobian before and after
  std::size_t inverted_before = 0, inverted_after = 0; ///< hexahedra with a scaled Jacobian <= 0
  std::size_t free_nodes = 0;             ///< inner nodes (not on a boundary quadrilateral)
  std::size_t moved_nodes = 0;            ///< accepted node moves, all passes together
  std::size_t passes = 0;                 ///< passes made (untangling and optimization)
  bool reverted = false;                  ///< the result had a lower minimum or more inverted cells: the input was kept
  double seconds = 0;                     ///< time spent, measuring included
};

/// \ingroup PkgSweepMesher3Sweep
/// A boundary node that `optimize_hexahedral_mesh()` may move on its surface, in the surface's
/// parameter space, so that it never leaves the surface (a node inside a linking side).
struct Surface_sliding_node
{
  std::size_t node = 0;             ///< the mesh node
  std::array<double, 2> uv = {0, 0}; ///< its parameter now
  double uv_step = 0;               ///< about the parameter distance to its neighbours: the scale of its moves
  /// the surface's point at a parameter; returns `false` outside the surface's domain
  std::function<bool(const std::array<double, 2>&, std::array<double, 3>&)> point_at;
};

namespace internal {
namespace hex_optimization {

typedef std::array<double, 3> Vec;
inline Vec operator+(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec operator-(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec operator*(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
inline Vec cross(const Vec& a, const Vec& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// A degenerate cell (a zero-length edge or axis) is as bad as an inverted one.
constexpr double degenerate_quality = -1.;
// Steps of the max-min search, in units of the node's mean edge length: the largest trial step,
// and the step below which a node's search stops (1e-2 edge changes a scaled Jacobian in its
// third digit), and a bound on its iterations.
constexpr double initial_step = 0.25, smallest_step = 1e-2;
constexpr int max_search_iterations = 30;
// The cells within this of the minimum are optimized (the worst ones and those that would take
// their place).
constexpr double polish_margin = 0.1;
// The smooth minimum's sharpness: frames within about 1/40 of the minimum share its gradient.
constexpr double soft_min_sharpness = 40.;
// A move counts as an improvement only above rounding noise of the metric.
constexpr double improvement_tolerance = 1e-6;
// The untangling stops after this many passes that did not lower the inverted count.
constexpr std::size_t stalled_passes = 2;
// A cell that `passes_before_stuck` passes of the max-min search in a row raised by less than
// `minimum_rise` is stuck, and left out after (on the non-affine family, 1 pass stopped too
// early: 22 of 200 meshes came out lower than with 3, by up to 0.07).
constexpr double minimum_rise = 1e-3;
constexpr unsigned char passes_before_stuck = 3;

// The optimizer's measure of a cell from its corners: the scaled Jacobian, a degenerate cell
// counting as inverted.
inline double corner_quality(const double (&corners)[8][3])
{
  const Hex_quality_values q = hex_quality_values(corners, false);
  return q.degenerate ? degenerate_quality : q.scaled_jacobian;
}

// What a node's move changes: the worst cell around it, and how far its cells fall short of the
// pass's goal. A move is better when it raises the worst cell, or keeps it and lowers the
// shortfall: so a node next to a cell it cannot improve (one on a fixed cap) still improves the
// others, and the mesh minimum never drops.
struct Node_measure
{
  double worst = std::numeric_limits<double>::infinity();
  double shortfall = 0;

  bool better_than(const Node_measure& other) const
  {
    if(worst > other.worst + improvement_tolerance) return true;
    return worst >= other.worst && shortfall < other.shortfall - improvement_tolerance * improvement_tolerance;
  }
};

// The hexahedra's nodes and the cells around each node (compressed rows).
class Optimized_mesh
{
public:
  template <class Point_3, class Traits>
  Optimized_mesh(const Hexahedral_mesh_3<Point_3>& mesh, const Traits& traits)
    : hexahedra_(mesh.hexahedra()), x_(mesh.number_of_vertices()), first_(mesh.number_of_vertices() + 1, 0)
  {
    for(std::size_t v = 0; v < x_.size(); ++v) hex_coordinates(mesh.points()[v], traits, x_[v].data());
    for(const auto& h : hexahedra_)
      for(std::size_t v : h) ++first_[v + 1];
    for(std::size_t v = 0; v < x_.size(); ++v) first_[v + 1] += first_[v];
    cells_.resize(first_.back());
    std::vector<std::size_t> fill(first_.begin(), first_.end() - 1);
    for(std::size_t c = 0; c < hexahedra_.size(); ++c)
      for(std::size_t v : hexahedra_[c]) cells_[fill[v]++] = c;
  }

  std::size_t number_of_nodes() const { return x_.size(); }
  std::size_t number_of_cells() const { return hexahedra_.size(); }
  const Vec& position(std::size_t v) const { return x_[v]; }
  void move(std::size_t v, const Vec& p) { x_[v] = p; }
  const std::vector<Vec>& positions() const { return x_; }
  void set_positions(const std::vector<Vec>& x) { x_ = x; }
  const std::array<Hexahedral_mesh_index, 8>& cell(std::size_t c) const { return hexahedra_[c]; }
  const std::size_t* cells_begin(std::size_t v) const { return cells_.data() + first_[v]; }
  const std::size_t* cells_end(std::size_t v) const { return cells_.data() + first_[v + 1]; }

  // Scaled Jacobian of cell c with node v placed at p (v = none: as it is).
  double quality(std::size_t c, std::size_t v = none, const Vec* p = nullptr) const
  {
    double corners[8][3];
    for(int i = 0; i < 8; ++i)
    {
      const std::size_t w = hexahedra_[c][i];
      const Vec& at = (w == v && p != nullptr) ? *p : x_[w];
      for(int d = 0; d < 3; ++d) corners[i][d] = at[d];
    }
    return corner_quality(corners);
  }

  // The worst cell around node v placed at p.
  double worst_around(std::size_t v, const Vec& p) const
  {
    double worst = std::numeric_limits<double>::infinity();
    for(const std::size_t* c = cells_begin(v); c != cells_end(v); ++c) worst = (std::min)(worst, quality(*c, v, &p));
    return worst;
  }

  // The worst cell around node v placed at p, and the cells' shortfall below `goal`
  // (sum of (goal - q)^2 over those below it): what a guarded move compares.
  // With `give_up_below`, it stops at the first cell below that (a trial that cannot be better
  // than a measure whose worst cell is that).
  Node_measure measure_around(std::size_t v, const Vec& p, double goal,
                              double give_up_below = -std::numeric_limits<double>::infinity()) const
  {
    Node_measure m;
    for(const std::size_t* c = cells_begin(v); c != cells_end(v); ++c)
    {
      const double q = quality(*c, v, &p);
      m.worst = (std::min)(m.worst, q);
      if(q < give_up_below) return m;
      if(q < goal) m.shortfall += (goal - q) * (goal - q);
    }
    return m;
  }

  // A smooth minimum of the nine frames' scaled Jacobians of all v's cells, with v at p:
  // -log(sum exp(-s q)) / s. Its gradient weighs every frame near the minimum, so that where two
  // cells' worst corners pull against each other (a kink of the true minimum) it points where
  // both improve. With `gradient`, also its gradient in p, exactly: each frame's columns are
  // affine in v's position (+-1 times it, or free of it).
  double soft_worst_around(std::size_t v, const Vec& p, double sharpness, Vec* gradient = nullptr) const
  {
    std::vector<double>& values = frame_values_;
    std::vector<Vec>& gradients = frame_gradients_;
    values.clear();
    gradients.clear();
    for(const std::size_t* c = cells_begin(v); c != cells_end(v); ++c)
    {
      double corners[8][3], frames[9][3][3];
      int corner_of_v = 0;
      for(int i = 0; i < 8; ++i)
      {
        const std::size_t w = hexahedra_[*c][i];
        if(w == v) corner_of_v = i;
        const Vec& at = w == v ? p : x_[w];
        for(int d = 0; d < 3; ++d) corners[i][d] = at[d];
      }
      hex_jacobian_frames(corners, frames);
      for(int k = 0; k < 9; ++k)
      {
        const auto& f = frames[k];
        const Vec u = {f[0][0], f[0][1], f[0][2]}, s = {f[1][0], f[1][1], f[1][2]}, w = {f[2][0], f[2][1], f[2][2]};
        const double lengths = norm(u) * norm(s) * norm(w);
        const double q = lengths > 0 ? dot(u, cross(s, w)) / lengths : degenerate_quality;
        values.push_back(q);
        if(gradient == nullptr) continue;
        if(!(lengths > 0))
        {
          gradients.push_back({0, 0, 0});
          continue;
        }
        // d q / d u = (s x w) / lengths - q u / |u|^2, and so on for s and w; each column moves
        // with v by a coefficient of -1, 0 or +1 (hex_jacobian_frames).
        const std::array<double, 3> a = frame_coefficients(k, corner_of_v);
        const Vec du = (1. / lengths) * cross(s, w) - (q / dot(u, u)) * u;
        const Vec ds = (1. / lengths) * cross(w, u) - (q / dot(s, s)) * s;
        const Vec dw = (1. / lengths) * cross(u, s) - (q / dot(w, w)) * w;
        gradients.push_back(a[0] * du + a[1] * ds + a[2] * dw);
      }
    }
    const double lowest = *std::min_element(values.begin(), values.end());
    double sum = 0;
    Vec weighted = {0, 0, 0};
    for(std::size_t i = 0; i < values.size(); ++i)
    {
      const double weight = std::exp(-sharpness * (values[i] - lowest));
      sum += weight;
      if(gradient != nullptr) weighted = weighted + weight * gradients[i];
    }
    if(gradient != nullptr) *gradient = (1. / sum) * weighted;
    return lowest - std::log(sum) / sharpness;
  }

  // Mean length of the edges of v's cells that leave v: the scale of its moves.
  double edge_scale(std::size_t v) const
  {
    static constexpr int neighbours[8][3] = {{1, 3, 4}, {0, 2, 5}, {1, 3, 6}, {0, 2, 7},
                                             {0, 5, 7}, {1, 4, 6}, {2, 5, 7}, {3, 4, 6}};
    double sum = 0;
    std::size_t n = 0;
    for(const std::size_t* c = cells_begin(v); c != cells_end(v); ++c)
      for(int i = 0; i < 8; ++i)
        if(hexahedra_[*c][i] == v)
          for(int k : neighbours[i])
          {
            sum += norm(x_[hexahedra_[*c][k]] - x_[v]);
            ++n;
          }
    return n > 0 ? sum / double(n) : 0.;
  }

  // The mean of the centroids of v's cells: a smoothing step that pulls a node back among its
  // neighbours when it has crossed them (a folded cell).
  Vec centroid_of_cells(std::size_t v) const
  {
    Vec sum = {0, 0, 0};
    for(const std::size_t* c = cells_begin(v); c != cells_end(v); ++c)
      for(std::size_t w : hexahedra_[*c]) sum = sum + x_[w];
    const double n = 8. * double(cells_end(v) - cells_begin(v));
    return (1. / n) * sum;
  }

  // Only the nodes that moved are written, so that the others keep their exact points.
  template <class Point_3, class Traits>
  void write_back(Hexahedral_mesh_3<Point_3>& mesh, const std::vector<bool>& moved, const Traits& traits) const
  {
    const auto construct = traits.construct_point_3_object();
    for(std::size_t v = 0; v < x_.size(); ++v)
      if(moved[v]) mesh.points()[v] = construct(x_[v][0], x_[v][1], x_[v][2]);
  }

  static constexpr std::size_t none = std::size_t(-1);

private:
  const std::vector<std::array<Hexahedral_mesh_index, 8>>& hexahedra_;
  std::vector<Vec> x_;
  std::vector<std::size_t> first_, cells_;
  // How the columns of frame k (hex_jacobian_frames) move with corner i: -1, 0 or +1 times it.
  static std::array<double, 3> frame_coefficients(int k, int i)
  {
    if(k == 0)
    {
      const auto sign = [i](std::initializer_list<int> plus) {
        return std::find(plus.begin(), plus.end(), i) != plus.end() ? 1. : -1.;
      };
      return {sign({1, 2, 5, 6}), sign({2, 3, 6, 7}), sign({4, 5, 6, 7})};
    }
    const int* f = hex_corner_frames[k - 1];
    std::array<double, 3> a;
    for(int j = 0; j < 3; ++j) a[j] = (f[j + 1] == i ? 1. : 0.) - (f[0] == i ? 1. : 0.);
    return a;
  }

  mutable std::vector<double> frame_values_; // soft_worst_around's buffers
  mutable std::vector<Vec> frame_gradients_;
};

// A corner Jacobian of a cell around a moving node v: its determinant at v's current place and
// its gradient in v's position. With one node moving, every corner determinant is an affine
// function of that node (a triple product of edge vectors of which v ends one or all three), so
// value + gradient describe it exactly.
struct Corner_term
{
  double det;       // the corner's triple product now
  Vec gradient;     // d det / d x_v, constant
  double wanted;    // the determinant of a corner with scaled Jacobian `untangling_goal` and these edges
};

// Knupp's untangling aims every corner at a small positive scaled Jacobian, not at a perfect one
// (that is the optimization's work): 0.1 lets the corners open without pulling the node across
// the mesh.
constexpr double untangling_goal = 0.1;
// The same objective aimed higher proposes moves to the guarded optimization (measured on the
// random tangles of the test: 0.3 lifts their worst result from 0.17 to ...).
constexpr double shaping_goal = 0.3;

inline std::vector<Corner_term> corner_terms(const Optimized_mesh& mesh, std::size_t v, double goal)
{
  std::vector<Corner_term> terms;
  for(const std::size_t* c = mesh.cells_begin(v); c != mesh.cells_end(v); ++c)
  {
    const auto& cell = mesh.cell(*c);
    for(int i = 0; i < 8; ++i)
    {
      const int* frame = hex_corner_frames[i];
      int role = -1; // 0: v is the corner, 1..3: v ends that edge
      for(int k = 0; k < 4; ++k)
        if(cell[frame[k]] == v) role = k;
      if(role < 0) continue;
      const Vec& o = mesh.position(cell[frame[0]]);
      const Vec e1 = mesh.position(cell[frame[1]]) - o, e2 = mesh.position(cell[frame[2]]) - o,
                e3 = mesh.position(cell[frame[3]]) - o;
      Corner_term t;
      t.det = dot(e1, cross(e2, e3));
      const Vec g1 = cross(e2, e3), g2 = cross(e3, e1), g3 = cross(e1, e2);
      t.gradient = role == 1 ? g1 : role == 2 ? g2 : role == 3 ? g3 : -1. * (g1 + g2 + g3);
      t.wanted = goal * norm(e1) * norm(e2) * norm(e3);
      terms.push_back(t);
    }
  }
  return terms;
}

// Knupp's untangling objective sum max(0, wanted - det)^2 over v's corners, moved by d.
inline double untangling_objective(const std::vector<Corner_term>& terms, const Vec& d)
{
  double sum = 0;
  for(const Corner_term& t : terms)
  {
    const double gap = t.wanted - (t.det + dot(t.gradient, d));
    if(gap > 0) sum += gap * gap;
  }
  return sum;
}

// The displacement of node v that minimizes Knupp's objective for corners aimed at `goal`:
// Newton's method on the (convex, piecewise quadratic) objective, with a backtracking line
// search and steps of at most one edge. Zero when nothing improves it.
inline Vec knupp_displacement(const Optimized_mesh& mesh, std::size_t v, double goal)
{
  const std::vector<Corner_term> terms = corner_terms(mesh, v, goal);
  const double scale = mesh.edge_scale(v);
  Vec d = {0, 0, 0};
  if(!(scale > 0)) return d;
  double f = untangling_objective(terms, d);
  for(int iteration = 0; iteration < 10 && f > 0; ++iteration)
  {
    Vec gradient = {0, 0, 0};
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    for(const Corner_term& t : terms)
    {
      const double gap = t.wanted - (t.det + dot(t.gradient, d));
      if(!(gap > 0)) continue;
      gradient = gradient + (-2 * gap) * t.gradient;
      const Eigen::Vector3d g(t.gradient[0], t.gradient[1], t.gradient[2]);
      hessian += 2 * g * g.transpose();
    }
    // A small Levenberg term keeps the step defined when the active corners span less than 3D.
    hessian += (1e-9 * hessian.trace() + std::numeric_limits<double>::min()) * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d step = -hessian.ldlt().solve(Eigen::Vector3d(gradient[0], gradient[1], gradient[2]));
    Vec s = {step[0], step[1], step[2]};
    if(!(norm(s) > 0) || !std::isfinite(norm(s))) break;
    if(norm(s) > scale) s = (scale / norm(s)) * s;
    bool improved = false;
    for(int halving = 0; halving < 12 && !improved; ++halving, s = 0.5 * s)
    {
      const double trial = untangling_objective(terms, d + s);
      if(trial < f) { d = d + s; f = trial; improved = true; }
    }
    if(!improved) break;
  }
  return d;
}

// One node's untangling step (not guarded: it may trade a valid corner for an inverted one).
inline bool untangle_node(Optimized_mesh& mesh, std::size_t v)
{
  const Vec d = knupp_displacement(mesh, v, untangling_goal);
  if(!(norm(d) > 0)) return false;
  mesh.move(v, mesh.position(v) + d);
  return true;
}

// One node's local max-min optimization, the cells below `goal` improved as a tie-break
// (`Node_measure`). Returns whether the node moved.
inline bool optimize_node(Optimized_mesh& mesh, std::size_t v, double goal)
{
  Vec best = mesh.position(v);
  Node_measure best_measure = mesh.measure_around(v, best, goal);
  const double scale = mesh.edge_scale(v);
  if(!(scale > 0)) return false;
  const auto try_position = [&](const Vec& p) {
    const Node_measure measure = mesh.measure_around(v, p, goal, best_measure.worst);
    if(!measure.better_than(best_measure)) return false;
    best = p;
    best_measure = measure;
    return true;
  };
  // Two long moves first: back among the neighbours, and Knupp's step towards corners of a
  // fair quality (which sees every corner at once, where the search below sees the worst).
  bool moved = try_position(mesh.centroid_of_cells(v));
  moved = try_position(best + knupp_displacement(mesh, v, shaping_goal)) || moved;
  static const Vec axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  double step = initial_step * scale;
  for(int iteration = 0; iteration < max_search_iterations && step > smallest_step * scale; ++iteration)
  {
    // The gradient of the smooth minimum, then a short halving line search along it, judged
    // by the true minimum.
    Vec gradient;
    mesh.soft_worst_around(v, best, soft_min_sharpness, &gradient);
    bool improved = false;
    const double length = norm(gradient);
    if(length > 0)
      for(double t = step; t > 0.1 * step && !improved; t *= 0.5) improved = try_position(best + (t / length) * gradient);
    // Where the worst cells pull against each other, the gradient of one does not help: a
    // pattern search over the axes does.
    for(int a = 0; a < 6 && !improved; ++a) improved = try_position(best + step * axes[a]);
    if(improved) moved = true;
    else step *= 0.5;
  }
  if(moved) mesh.move(v, best);
  return moved;
}

// The max-min search of a boundary node in its surface's parameter space: the same guarded
// moves as optimize_node, each trial parameter lifted onto the surface.
inline bool optimize_sliding_node(Optimized_mesh& mesh, Surface_sliding_node& node, double goal)
{
  typedef std::array<double, 2> Uv;
  const std::size_t v = node.node;
  Uv best_uv = node.uv;
  Vec best = mesh.position(v);
  Node_measure best_measure = mesh.measure_around(v, best, goal);
  if(!(node.uv_step > 0)) return false;
  const auto lift = [&](const Uv& uv, Vec& p) {
    try { return node.point_at(uv, p); }
    catch(...) { return false; } // a parameter the surface cannot evaluate is outside it
  };
  const auto try_uv = [&](const Uv& uv) {
    Vec p;
    if(!lift(uv, p)) return false;
    const Node_measure measure = mesh.measure_around(v, p, goal, best_measure.worst);
    if(!measure.better_than(best_measure)) return false;
    best_uv = uv;
    best = p;
    best_measure = measure;
    return true;
  };
  const auto soft_at = [&](const Uv& uv, double& value) {
    Vec p;
    if(!lift(uv, p)) return false;
    value = mesh.soft_worst_around(v, p, soft_min_sharpness);
    return true;
  };
  static const Uv axes[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  bool moved = false;
  double step = initial_step * node.uv_step;
  for(int iteration = 0; iteration < max_search_iterations && step > smallest_step * node.uv_step; ++iteration)
  {
    const double h = 1e-3 * step;
    Uv gradient = {0, 0};
    bool have_gradient = true;
    for(int d = 0; d < 2 && have_gradient; ++d)
    {
      Uv plus = best_uv, minus = best_uv;
      plus[d] += h;
      minus[d] -= h;
      double f_plus = 0, f_minus = 0;
      have_gradient = soft_at(plus, f_plus) && soft_at(minus, f_minus);
      gradient[d] = (f_plus - f_minus) / (2 * h);
    }
    bool improved = false;
    const double length = std::sqrt(gradient[0] * gradient[0] + gradient[1] * gradient[1]);
    if(have_gradient && length > 0)
      for(double t = step; t > 0.1 * step && !improved; t *= 0.5)
        improved = try_uv({best_uv[0] + t * gradient[0] / length, best_uv[1] + t * gradient[1] / length});
    for(int a = 0; a < 4 && !improved; ++a) improved = try_uv({best_uv[0] + step * axes[a][0], best_uv[1] + step * axes[a][1]});
    if(improved) moved = true;
    else step *= 0.5;
  }
  if(!moved) return false;
  mesh.move(v, best);
  node.uv = best_uv;
  return true;
}

// The measure of `Optimized_mesh::quality()`, on the mesh itself (the same value: the copy holds
// the same doubles), so that a mesh that needs no optimization is never copied.
template <class Point_3, class Traits>
double cell_quality(const Hexahedral_mesh_3<Point_3>& mesh, std::size_t c, const Traits& traits)
{
  double corners[8][3];
  for(int i = 0; i < 8; ++i) hex_coordinates(mesh.points()[mesh.hexahedra()[c][i]], traits, corners[i]);
  return corner_quality(corners);
}

// Whether `options` optimize a mesh whose figures before are those of `measured`.
inline bool optimization_runs(const Hexahedral_optimization_options& options, const Hexahedral_optimization_report& measured)
{
  if(options.policy == Mesh_optimization::NEVER) return false;
  return options.policy == Mesh_optimization::ALWAYS || measured.inverted_before > 0 ||
         measured.min_before < options.optimize_below;
}

// The body of `optimize_hexahedral_mesh()`: `make_sliding_nodes()` is called only when the mesh
// is optimized (finding them costs a search over the linking sides' nodes).
template <class Point_3, class MakeSlidingNodes, class Traits>
Hexahedral_optimization_report optimize(Hexahedral_mesh_3<Point_3>& mesh, const Hexahedral_optimization_options& options,
                                        const MakeSlidingNodes& make_sliding_nodes, const Traits& traits)
{
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<double> quality(mesh.number_of_hexahedra());
  const auto measure = [&](double& worst, double& mean, std::size_t& inverted) {
    parallel_for_blocks(quality.size(), quality_block_size, [&](std::size_t first, std::size_t last) {
      for(std::size_t c = first; c < last; ++c) quality[c] = cell_quality(mesh, c, traits);
    });
    worst = 1;
    mean = 0;
    inverted = 0;
    for(std::size_t c = 0; c < quality.size(); ++c)
    {
      worst = (std::min)(worst, quality[c]);
      mean += quality[c];
      if(!(quality[c] > 0)) ++inverted;
    }
    if(!quality.empty()) mean /= double(quality.size());
  };

  Hexahedral_optimization_report report;
  measure(report.min_before, report.mean_before, report.inverted_before);
  report.min_after = report.min_before;
  report.mean_after = report.mean_before;
  report.inverted_after = report.inverted_before;
  if(!optimization_runs(options, report))
  {
    report.seconds = elapsed();
    return report;
  }
  report.optimized = true;
  Optimized_mesh work(mesh, traits);
  std::vector<Surface_sliding_node> sliding_nodes = make_sliding_nodes();

  std::vector<bool> fixed(work.number_of_nodes(), false);
  for(const auto& face : mesh.boundary_quads())
    for(std::size_t v : face.vertices) fixed[v] = true;
  // Boundary nodes that slide on their surface take part in the max-min search only: the
  // untangling's long unguarded moves would leave the surface.
  std::vector<std::size_t> sliding_index(work.number_of_nodes(), std::size_t(-1));
  for(std::size_t i = 0; i < sliding_nodes.size(); ++i)
    if(sliding_nodes[i].node < work.number_of_nodes() && sliding_nodes[i].point_at) sliding_index[sliding_nodes[i].node] = i;
  report.free_nodes = std::size_t(std::count(fixed.begin(), fixed.end(), false));
  std::vector<bool> ever_moved(work.number_of_nodes(), false);

  // A cell is left out of the search when no node of it can move, or once passes over its nodes
  // could not raise it (boxed in by its other cells), so that it does not hold the goal down for
  // the cells that can still rise.
  std::vector<bool> stuck(quality.size(), false);
  for(std::size_t c = 0; c < quality.size(); ++c)
  {
    const auto& cell = work.cell(c);
    stuck[c] = std::none_of(cell.begin(), cell.end(), [&](std::size_t v) { return !fixed[v] || sliding_index[v] != std::size_t(-1); });
  }
  std::vector<unsigned char> passes_without_rise(quality.size(), 0);
  // The movable nodes of the cells below `goal` that are not stuck, worst first, so that an
  // inverted cell's nodes move before their neighbours are tuned around them.
  const auto nodes_of_cells_below = [&](double goal, bool with_sliding) {
    std::vector<std::pair<double, std::size_t>> nodes;
    std::vector<bool> listed(work.number_of_nodes(), false);
    for(std::size_t c = 0; c < quality.size(); ++c)
      if(quality[c] < goal && !stuck[c])
        for(std::size_t v : work.cell(c))
          if(!listed[v] && (!fixed[v] || (with_sliding && sliding_index[v] != std::size_t(-1))))
          {
            listed[v] = true;
            nodes.emplace_back(work.worst_around(v, work.position(v)), v);
          }
    std::sort(nodes.begin(), nodes.end());
    return nodes;
  };
  // One pass of `move_node(v)` over the nodes of the cells below `goal` (with the sliding nodes,
  // moved by their own search, when `with_sliding`); returns the moves made. A sliding node moves
  // only to raise its worst cell, without the shortfall's tie-break: on a curved side each move
  // trades the chords' fit for quality (measured with the tie-break: the filleted bearing ring
  // lost 2.8 % of its volume instead of 1.7 %).
  const double no_tie_break = -std::numeric_limits<double>::infinity();
  const auto pass_over_cells_below = [&](double goal, const auto& move_node, bool with_sliding) {
    std::size_t moved = 0;
    for(const auto& node : nodes_of_cells_below(goal, with_sliding))
      if(fixed[node.second] ? optimize_sliding_node(work, sliding_nodes[sliding_index[node.second]], no_tie_break)
                            : move_node(node.second))
      {
        ++moved;
        ever_moved[node.second] = true;
        for(const std::size_t* c = work.cells_begin(node.second); c != work.cells_end(node.second); ++c)
          quality[*c] = work.quality(*c);
      }
    ++report.passes;
    report.moved_nodes += moved;
    return moved;
  };
  const auto worst_cell = [&]() { return *std::min_element(quality.begin(), quality.end()); };

  // First untangle (Knupp's objective, which sees how far each corner is from valid), then
  // raise the worst cells (the max-min search, which only accepts improvements).
  // Untangling passes stop when the inverted count has not dropped for `stalled_passes` passes.
  const auto inverted_count = [&]() {
    return std::size_t(std::count_if(quality.begin(), quality.end(), [](double q) { return !(q > 0); }));
  };
  std::size_t fewest = inverted_count(), untangling_stalled = 0;
  const auto untangle = [&work](std::size_t v) { return untangle_node(work, v); };
  const std::vector<Vec> untangled_from = fewest > 0 ? work.positions() : std::vector<Vec>();
  for(std::size_t pass = 0; pass < options.max_passes && fewest > 0 && untangling_stalled < stalled_passes; ++pass)
  {
    if(pass_over_cells_below(untangling_goal, untangle, false) == 0) break;
    const std::size_t now = inverted_count();
    untangling_stalled = now < fewest ? 0 : untangling_stalled + 1;
    fewest = (std::min)(fewest, now);
  }
  // An untangling that left more inverted cells or a lower minimum than it found is undone
  // before the max-min search, which then starts from the sweep's nodes (it can untangle too,
  // from the worst cell up): otherwise its work would be spent on a mesh that is thrown away
  // (measured on a star loft with 1,146 inverted hexahedra: 9.8 s).
  if(!untangled_from.empty() && (inverted_count() > report.inverted_before || worst_cell() < report.min_before))
  {
    work.set_positions(untangled_from);
    std::fill(ever_moved.begin(), ever_moved.end(), false);
    for(std::size_t c = 0; c < quality.size(); ++c) quality[c] = work.quality(c);
  }
  // The max-min search works on the cells within `polish_margin` of the lowest cell that is not
  // stuck (or of the threshold), until every such cell is `polish_margin` above the threshold or
  // a pass moves nothing.
  for(std::size_t pass = 0; pass < options.max_passes; ++pass)
  {
    double worst = std::numeric_limits<double>::infinity();
    for(std::size_t c = 0; c < quality.size(); ++c)
      if(!stuck[c]) worst = (std::min)(worst, quality[c]);
    const double goal = (std::min)(options.optimize_below, worst) + polish_margin;
    if(!(worst < goal)) break;
    std::vector<std::pair<std::size_t, double>> before; // the cells this pass works for
    for(std::size_t c = 0; c < quality.size(); ++c)
      if(!stuck[c] && quality[c] < goal) before.emplace_back(c, quality[c]);
    const auto optimize = [&work, goal](std::size_t v) { return optimize_node(work, v, goal); };
    const std::size_t moved = pass_over_cells_below(goal, optimize, true);
    for(const auto& cell : before)
    {
      if(quality[cell.first] > cell.second + minimum_rise) passes_without_rise[cell.first] = 0;
      else if(++passes_without_rise[cell.first] >= passes_before_stuck) stuck[cell.first] = true;
    }
    if(moved == 0) break;
  }
  // The untangling may trade a valid cell's quality for an inverted one's; whatever happened,
  // the mesh never comes out worse than it went in: neither a lower minimum nor more inverted
  // cells (measured: a star loft's untangling that stalled went from 515 to 1467 inverted).
  if(worst_cell() < report.min_before || inverted_count() > report.inverted_before)
  {
    report.reverted = true;
    report.seconds = elapsed();
    return report;
  }
  work.write_back(mesh, ever_moved, traits);
  measure(report.min_after, report.mean_after, report.inverted_after);
  report.seconds = elapsed();
  return report;
}

} // namespace hex_optimization
} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Raises the worst hexahedra of a mesh by moving its inner nodes (those on no boundary
/// quadrilateral), the volume smoothing a non-affine sweep needs (the paper's example 7 smooths
/// its hexahedra too). Only the nodes of hexahedra whose scaled Jacobian is below
/// `options.optimize_below` move; each node goes where the worst of its own hexahedra is best
/// (a local max-min optimization, from the worst node up), and a move is kept only when that
/// worst hexahedron gets strictly better, or, for an inner node, stays as it is while the node's
/// other poor hexahedra get better. So the minimum scaled Jacobian of the mesh never
/// decreases, and inverted hexahedra are untangled where moving inner nodes can do it. Nodes on
/// the boundary (caps and linking sides) stay exactly where they are, but for the
/// `sliding_nodes`, which move in their surface's parameter space and so stay on the surface.
///
/// \tparam Point_3 the mesh's point type
/// \param mesh the mesh, changed in place
/// \param options when to optimize, which hexahedra, how many passes
/// \param sliding_nodes boundary nodes that may move on their surface (their `uv` is updated)
/// \param traits provides `Compute_x_3`, `Compute_y_3`, `Compute_z_3` and `Construct_point_3` for `Point_3`
template <class Point_3, class Traits = typename CGAL::Kernel_traits<Point_3>::Kernel>
Hexahedral_optimization_report optimize_hexahedral_mesh(Hexahedral_mesh_3<Point_3>& mesh,
                                                        const Hexahedral_optimization_options& options = {},
                                                        std::vector<Surface_sliding_node> sliding_nodes = {},
                                                        const Traits& traits = Traits())
{
  return internal::hex_optimization::optimize(mesh, options, [&sliding_nodes]() { return std::move(sliding_nodes); }, traits);
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_HEXAHEDRAL_MESH_OPTIMIZATION_H
