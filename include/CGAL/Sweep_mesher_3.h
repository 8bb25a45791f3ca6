// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_H
#define CGAL_SWEEP_MESHER_3_H

#include <CGAL/license/Sweep_mesher_3.h>

// The entry point: one-to-one sweeping after Roca, Sarrate and Huerta, "Surface mesh projection
// for hexahedral mesh generation by sweeping" (IMR 2004). Each stage lives in its own header
// under CGAL/Sweep_mesher_3/; this class runs them in order.

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_optimization.h>
#include <CGAL/Sweep_mesher_3/Parametric_surfaces_3.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/Sweep_fit_reports.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Hexahedra_from_layers.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Inner_layers.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Linking_side_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Point_in_domain.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Sweep_levels_assembly.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_projection.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_smoothing.h>

#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

namespace CGAL {

/// \ingroup PkgSweepMesher3Main
/// Generates an all-hexahedral mesh of a one-to-one sweepable volume.
///
/// The input is
/// - a quadrilateral mesh of the source cap, with the parameter of every node (step 1),
/// - the target cap surface and its boundary loops in its parameter space,
/// - the mappable linking sides, one band of sides per cap loop (step 3, meshed here by TFI).
///
/// The target cap mesh comes from the least-squares projection in parameter space (section 2.2)
/// and the inner layers from the blended least-squares affine maps (section 2.4).
///
/// \tparam TargetSurface model of `ParametricSurface_3`, the target cap
/// \tparam SideSurface model of `ParametricSurface_3`, the linking sides
/// \tparam Traits_ model of `SweepMesherTraits_3`; defaults to the kernel of the surfaces' points
template <class TargetSurface, class SideSurface = TargetSurface, class Traits_ = Default>
class Sweep_mesher_3
{
public:
  typedef typename Default::Get<
    Traits_, typename Kernel_traits<typename TargetSurface::Point_3>::Kernel>::type Traits;
  typedef typename Traits::Point_2 Point_2;
  typedef typename Traits::Point_3 Point_3;
  typedef Sweep_3::Linking_side<SideSurface> Linking_side;
  typedef Sweep_3::Hexahedral_mesh_3<Point_3> Hexahedral_mesh;

  explicit Sweep_mesher_3(const Traits& traits = Traits()) : traits_(traits) {}

  /// Sets the source cap mesh: an all-quadrilateral `FaceGraph` with its points and the
  /// parameter (`Point_2`) of every vertex.
  template <class FaceGraph, class VertexPointMap, class VertexUVMap>
  void set_source_cap(const FaceGraph& mesh, VertexPointMap point_map, VertexUVMap uv_map)
  {
    source_ = Sweep_3::make_cap_quad_mesh(mesh, point_map, uv_map, traits_);
  }

  /// Sets the source cap mesh from a `CGAL::Surface_mesh` and the name of its uv property.
  template <class SurfaceMesh>
  void set_source_cap(const SurfaceMesh& mesh, const std::string& uv_property = "v:uv")
  {
    typedef typename SurfaceMesh::Vertex_index Vertex_index;
    const auto uv = mesh.template property_map<Vertex_index, Point_2>(uv_property);
    if(!uv.second)
      throw Sweep_3::Sweep_error(Sweep_3::Error_code::INVALID_SOURCE_MESH,
                                 "invalid source cap mesh: it has no vertex property '" + uv_property + "' of Point_2");
    set_source_cap(mesh, mesh.points(), uv.first);
  }

  /// Sets the target cap: its surface and its boundary loops as parameters, one loop per source
  /// loop, with as many nodes. Loops may be given in any order, start and direction: they are
  /// matched to the tops of the linking bands.
  void set_target_cap(const TargetSurface& surface, const std::vector<std::vector<Point_2>>& boundary_loops_uv)
  {
    target_surface_.emplace(surface);
    target_loops_uv_.clear();
    for(const auto& loop : boundary_loops_uv)
    {
      target_loops_uv_.emplace_back();
      for(const Point_2& p : loop) target_loops_uv_.back().push_back(Sweep_3::internal::to_eigen(p, traits_));
    }
  }

  /// Adds the linking sides around one cap loop, in order along the loop.
  void add_linking_band(const std::vector<Linking_side>& sides) { bands_.push_back(sides); }

  /// Relative tolerance (times the source cap's bounding-box diagonal) within which the side
  /// meshes must meet each other and the caps. Default 1e-7.
  void set_matching_tolerance(double relative_tolerance) { relative_tolerance_ = relative_tolerance; }

  /// When the projected target cap mesh is smoothed in the target's parameter space (the paper's
  /// target smoothing, for caps that are not affine images of each other): by default when a
  /// projected quad folds or a node falls outside the target, or when the worst quad's scaled
  /// Jacobian in uv is below `smooth_below` (default 0: folds only).
  void set_target_smoothing(Sweep_3::Target_smoothing policy, double smooth_below = 0.)
  {
    target_smoothing_ = policy;
    smooth_target_below_ = smooth_below;
  }

  /// Whether the misfit of each level's blended map at its loop nodes is spread over the layer's
  /// inner nodes (`Sweep_3::Boundary_residual_correction`; default `true`). With `false` the
  /// layers are the paper's eq. (28) exactly. Either way an affine family of levels is reproduced
  /// exactly, since its misfit is zero.
  void set_loop_misfit_correction(bool correct) { correct_loop_misfit_ = correct; }

  /// When and how the hexahedral mesh is optimized after the layers (the volume smoothing of
  /// `Sweep_3::optimize_hexahedral_mesh()`: inner nodes in space, the nodes inside the linking
  /// sides and the target cap on their surfaces, the source cap's too when
  /// `set_source_cap_surface()` gave its surface; the minimum scaled Jacobian never decreases). By default when a hexahedron is inverted or the minimum is below 0.5; with
  /// `Sweep_3::Mesh_optimization::NEVER` the nodes are the layers' exactly.
  void set_mesh_optimization(const Sweep_3::Hexahedral_optimization_options& options) { optimization_ = options; }

  /// Sets a function that `mesh()` calls with the fraction of the inner layers computed (about
  /// 50 times, in the calling thread), for a progress display; the mesh does not depend on it.
  void set_layers_progress(std::function<void(double)> progress) { layers_progress_ = std::move(progress); }

  /// Sets the source cap's surface (optional). With it, the optimization may move the source
  /// cap's inner nodes on that surface, as it moves the target cap's on the target surface;
  /// without it they stay where the source cap mesh has them (for instance because a neighbour
  /// shares that mesh).
  void set_source_cap_surface(const TargetSurface& surface) { source_surface_.emplace(surface); }

  /// Fixes the target node of source node `i` (an inner node of the source cap) at `point`, whose
  /// target parameter is `uv`: the projection of eq.\ (14), the target smoothing and the
  /// optimization leave it there. For a target cap that carries a neighbour's mesh in an
  /// assembly: the source cap is meshed with that mesh brought through the inverse of eq.\ (14),
  /// so that the projection lands on it, and these nodes then are the neighbour's exactly.
  void fix_target_node(std::size_t i, const Point_2& uv, const Point_3& point)
  {
    fixed_target_nodes_.push_back({i, Sweep_3::internal::to_eigen(uv, traits_), Sweep_3::internal::to_eigen(point, traits_)});
  }

  /// Runs the stages and returns the hexahedral mesh: `mesh_layers()`, then `optimize_mesh()`.
  /// \throws Sweep_3::Sweep_error with a message naming the problem when the input is invalid.
  Hexahedral_mesh mesh()
  {
    Hexahedral_mesh hexahedra = sweep_layers();
    optimize_mesh(hexahedra);
    return hexahedra;
  }

  /// Runs the stages up to the layers' hexahedra, without the optimization, and measures them:
  /// `optimization_report()` has their figures, not optimized. A caller that compares several
  /// sweeps of a solid (band pairings, directions) ranks them so and optimizes only the one it
  /// keeps, with `optimize_mesh()`.
  /// \throws Sweep_3::Sweep_error as `mesh()`.
  Hexahedral_mesh mesh_layers()
  {
    Hexahedral_mesh hexahedra = sweep_layers();
    Sweep_3::Hexahedral_optimization_options measure_only = optimization_;
    measure_only.policy = Sweep_3::Mesh_optimization::NEVER;
    optimization_report_ = Sweep_3::internal::hex_optimization::optimize(
      hexahedra, measure_only, []() { return std::vector<Sweep_3::Surface_sliding_node>(); }, traits_);
    layers_measured_ = true;
    return hexahedra;
  }

  /// Optimizes `hexahedra`, the mesh that this mesher's last `mesh_layers()` returned, as
  /// `set_mesh_optimization()` says; `optimization_report()` then has its figures before and after.
  void optimize_mesh(Hexahedral_mesh& hexahedra)
  {
    // Layers just measured that need no optimization keep their figures: no second quality pass.
    const bool measured = layers_measured_;
    layers_measured_ = false;
    if(measured && !Sweep_3::internal::hex_optimization::optimization_runs(optimization_, optimization_report_)) return;
    optimization_report_ = Sweep_3::internal::hex_optimization::optimize(
      hexahedra, optimization_,
      [&]() {
        std::vector<Sweep_3::Surface_sliding_node> sliding = sliding_side_nodes(grids_, hexahedra);
        add_sliding_cap_nodes(sliding);
        return sliding;
      },
      traits_);
  }

  /// \name The caps
  /// The source cap's nodes as the stages number them (valid once the source cap is set), and the
  /// target cap's nodes in the same order (valid after `mesh()`).
  /// @{
  /// The number of nodes of each cap.
  std::size_t number_of_cap_nodes() const { return source_ ? source_->points.size() : 0; }
  /// The source nodes of each boundary loop (the outer loop, then the holes), in loop order.
  const std::vector<std::vector<std::size_t>>& source_boundary_loops() const { return source_->boundary_loops; }
  /// The parameter \f$ u_S \f$ of source node `i`.
  Point_2 source_parameter(std::size_t i) const { return Sweep_3::internal::to_point_2(source_->uv[i], traits_); }
  /// The point of source node `i`.
  Point_3 source_point(std::size_t i) const { return Sweep_3::internal::to_point_3(source_->points[i], traits_); }
  /// The parameter of target node `i` (eq.\ 14, then the target smoothing when it ran; before
  /// the optimization, which may move the inner nodes of both caps on their surfaces: the mesh
  /// has the final points).
  Point_2 target_parameter(std::size_t i) const { return Sweep_3::internal::to_point_2(target_.uv[i], traits_); }
  /// The point of target node `i` (eq.\ 15, before the optimization as `target_parameter()`).
  Point_3 target_point(std::size_t i) const { return Sweep_3::internal::to_point_3(target_.points[i], traits_); }
  /// @}

  /// \name Results of the stages, valid after `mesh()`
  /// @{
  /// \f$ \psi_0(u_S) \f$: the fitted map between the caps' parameter spaces (eq.\ 14) at `source_uv`.
  Point_2 parametric_map(const Point_2& source_uv) const
  {
    return Sweep_3::internal::to_point_2(psi_(Sweep_3::internal::to_eigen(source_uv, traits_)), traits_);
  }
  /// How the fit of \f$ \psi_0 \f$ went: its conditioning and residual.
  Sweep_3::Parametric_map_fit parametric_map_fit() const { return {psi_.reciprocal_condition, psi_.rms_residual}; }
  /// Whether the target cap mesh was smoothed, and why (folds, nodes outside).
  const Sweep_3::Target_smoothing_report& target_smoothing_report() const { return target_smoothing_report_; }
  /// Whether the hexahedral mesh was optimized, and its quality before and after.
  const Sweep_3::Hexahedral_optimization_report& optimization_report() const { return optimization_report_; }
  /// How each level was computed (conditioning, residuals, blend weight).
  const std::vector<Sweep_3::Level_fit_report>& level_reports() const { return level_reports_; }
  /// m, the number of layers of hexahedra.
  std::size_t number_of_intervals() const { return boundary_.levels.intervals; }
  /// `true` when the source quads were reversed to give positive Jacobians.
  bool source_orientation_reversed() const { return source_reversed_; }
  /// @}

private:
  // Steps 1 to 4: the hexahedra of the layers, not optimized.
  Hexahedral_mesh sweep_layers()
  {
    layers_measured_ = false;
    if(!source_)
      throw Sweep_3::Sweep_error(Sweep_3::Error_code::INVALID_SOURCE_MESH, "no source cap mesh was set");
    if(!target_surface_)
      throw Sweep_3::Sweep_error(Sweep_3::Error_code::LOOP_MISMATCH, "no target cap was set: call set_target_cap() before mesh()");

    // Step 3: structured meshes of the linking sides (section 2.3).
    grids_.assign(bands_.size(), {});
    for(std::size_t b = 0; b < bands_.size(); ++b)
      for(std::size_t s = 0; s < bands_[b].size(); ++s)
      {
        try { grids_[b].push_back(Sweep_3::mesh_linking_side(bands_[b][s], traits_)); }
        catch(const Sweep_3::Sweep_error& e)
        {
          std::ostringstream msg;
          msg << "band " << b << ", linking side " << s << ": " << e.what();
          throw Sweep_3::Sweep_error(e.code(), msg.str());
        }
      }

    std::vector<std::vector<Eigen::Vector3d>> target_loops_points;
    for(const auto& loop : target_loops_uv_)
    {
      target_loops_points.emplace_back();
      for(const Eigen::Vector2d& uv : loop)
      {
        target_loops_points.back().push_back(
          Sweep_3::internal::to_eigen(target_surface_->point(Sweep_3::internal::to_point_2(uv, traits_)), traits_));
        if(!Sweep_3::internal::is_finite(target_loops_points.back().back()))
        {
          std::ostringstream msg;
          msg << "the target surface returned a non-finite point at boundary parameter (" << uv[0] << ", " << uv[1] << ")";
          throw Sweep_3::Sweep_error(Sweep_3::Error_code::NON_FINITE_RESULT, msg.str());
        }
      }
    }
    boundary_ = Sweep_3::assemble_sweep_boundary(*source_, grids_, target_loops_uv_, target_loops_points,
                                                 relative_tolerance_ * source_diagonal());

    // Step 2: the target cap mesh (section 2.2).
    std::vector<Eigen::Vector2d> source_boundary_uv, target_boundary_uv;
    for(std::size_t l = 0; l < source_->boundary_loops.size(); ++l)
      for(std::size_t j = 0; j < source_->boundary_loops[l].size(); ++j)
      {
        source_boundary_uv.push_back(source_->uv[source_->boundary_loops[l][j]]);
        target_boundary_uv.push_back(boundary_.target_uv[l][j]);
      }
    psi_ = Sweep_3::fit_parametric_affine_map(source_boundary_uv, target_boundary_uv); // eq. (4)-(14)
    target_ = Sweep_3::Target_cap_nodes();
    target_.uv = Sweep_3::target_cap_parameters(*source_, boundary_.target_uv, psi_); // eq. (14)
    std::vector<std::size_t> fixed_nodes;
    for(const Fixed_target_node& f : fixed_target_nodes_)
    {
      if(f.node >= target_.uv.size())
        throw Sweep_3::Sweep_error(Sweep_3::Error_code::INVALID_SOURCE_MESH, "a fixed target node names source node " +
                                                                                std::to_string(f.node) + ", which does not exist");
      target_.uv[f.node] = f.uv;
      fixed_nodes.push_back(f.node);
    }
    std::vector<bool> outside = Sweep_3::lift_target_cap_nodes(target_, *target_surface_, traits_); // eq. (15)
    target_smoothing_report_ = Sweep_3::smooth_target_cap_parameters(*source_, target_.uv, outside, target_smoothing_,
                                                                     smooth_target_below_, fixed_nodes);
    if(target_smoothing_report_.smoothed) outside = Sweep_3::lift_target_cap_nodes(target_, *target_surface_, traits_);
    for(const Fixed_target_node& f : fixed_target_nodes_)
    {
      target_.points[f.node] = f.point;
      outside[f.node] = false;
    }
    for(std::size_t i = 0; i < outside.size(); ++i)
      if(outside[i])
        throw Sweep_3::projection_outside_target_error(
          i, target_, *target_surface_, traits_,
          target_smoothing_report_.smoothed ? "it stays outside after the target smoothing"
                                            : "the caps differ too much for the affine projection of eq. 14; the target needs smoothing");
    if(target_smoothing_report_.folded_after > 0)
    {
      std::ostringstream msg;
      msg << target_smoothing_report_.folded_after << " target cap quadrilaterals stay folded after the target smoothing ("
          << target_smoothing_report_.folded_before << " folded after the projection of eq. 14)";
      if(!target_smoothing_report_.failure_reason.empty()) msg << ": " << target_smoothing_report_.failure_reason;
      throw Sweep_3::Sweep_error(Sweep_3::Error_code::FOLDED_TARGET_CAP, msg.str());
    }

    // Step 4: inner layers and hexahedra (section 2.4).
    std::vector<std::size_t> loop_node_to_cap_node;
    for(const auto& loop : source_->boundary_loops)
      loop_node_to_cap_node.insert(loop_node_to_cap_node.end(), loop.begin(), loop.end());
    Sweep_3::internal::check_number_of_vertices_fits<Hexahedral_mesh>((boundary_.levels.intervals + 1) *
                                                                      source_->number_of_nodes());
    Hexahedral_mesh hexahedra;
    std::optional<Sweep_3::Boundary_residual_correction> correction;
    if(correct_loop_misfit_)
      correction.emplace(source_->quads, source_->number_of_nodes(), loop_node_to_cap_node);
    level_reports_ = Sweep_3::compute_layers(boundary_.levels, loop_node_to_cap_node, source_->points,
                                             target_.points, hexahedra.points(), traits_,
                                             Sweep_3::default_min_reciprocal_condition,
                                             correction ? &*correction : nullptr, layers_progress_); // eq. (27)-(28)
    source_reversed_ = Sweep_3::assemble_hexahedra(*source_, boundary_.levels.intervals,
                                                   boundary_.side_patch_of_edge, hexahedra, traits_);
    return hexahedra;
  }

  // The nodes strictly inside each linking side's structured grid, which the optimization may
  // move in the side's parameter space: the mesh's node is found by its point, which the layers
  // copy exactly from the side grids.
  std::vector<Sweep_3::Surface_sliding_node>
  sliding_side_nodes(const std::vector<std::vector<Sweep_3::Structured_side_grid>>& grids, const Hexahedral_mesh& hexahedra) const
  {
    typedef std::array<double, 3> Key;
    // Per linking side (patch), its band and side, and its inner grid nodes by point.
    std::vector<std::pair<std::size_t, std::size_t>> side_of_patch;
    std::vector<std::map<Key, std::size_t>> grid_node;
    for(std::size_t b = 0; b < grids.size(); ++b)
      for(std::size_t s = 0; s < grids[b].size(); ++s)
      {
        const Sweep_3::Structured_side_grid& grid = grids[b][s];
        side_of_patch.emplace_back(b, s);
        grid_node.emplace_back();
        if(!bands_[b][s].fixed_points.empty()) continue; // a neighbour's nodes stay
        for(std::size_t k = 1; k + 1 < grid.levels; ++k)
          for(std::size_t i = 1; i + 1 < grid.columns; ++i)
          {
            const Eigen::Vector3d& p = grid.point(i, k);
            grid_node.back()[{p[0], p[1], p[2]}] = grid.index(i, k);
          }
      }
    std::vector<Sweep_3::Surface_sliding_node> sliding;
    std::vector<bool> taken(hexahedra.number_of_vertices(), false);
    const Traits traits = traits_;
    for(const auto& face : hexahedra.boundary_quads())
    {
      if(face.tag != Sweep_3::Boundary_tag::LINKING_SIDE || face.patch >= grid_node.size()) continue;
      const std::size_t patch = face.patch;
      const Sweep_3::Structured_side_grid& grid = grids[side_of_patch[patch].first][side_of_patch[patch].second];
      const SideSurface* surface = &bands_[side_of_patch[patch].first][side_of_patch[patch].second].surface;
        for(std::size_t v : face.vertices)
        {
          if(taken[v]) continue;
          const Eigen::Vector3d p = Sweep_3::internal::to_eigen(hexahedra.point(v), traits_);
          const auto found = grid_node[patch].find({p[0], p[1], p[2]});
          if(found == grid_node[patch].end()) continue;
          taken[v] = true;
          const std::size_t g = found->second;
          double step = std::numeric_limits<double>::infinity();
          for(std::size_t neighbour : {g - 1, g + 1, g - grid.columns, g + grid.columns})
            step = (std::min)(step, (grid.uv[neighbour] - grid.uv[g]).norm());
          Sweep_3::Surface_sliding_node node;
          node.node = v;
          node.uv = {grid.uv[g][0], grid.uv[g][1]};
          node.uv_step = step;
          node.point_at = [surface, traits](const std::array<double, 2>& uv, std::array<double, 3>& out) {
            const Eigen::Vector3d q = Sweep_3::internal::to_eigen(
              surface->point(Sweep_3::internal::to_point_2(Eigen::Vector2d(uv[0], uv[1]), traits)), traits);
            out = {q[0], q[1], q[2]};
            return Sweep_3::internal::is_finite(q);
          };
          sliding.push_back(std::move(node));
        }
    }
    return sliding;
  }

  // The caps' inner nodes (on no boundary loop), which the optimization may move on their cap's
  // surface: the target cap's always, the source cap's when its surface was given. Cap node i is
  // mesh node i on the source cap and m N + i on the target cap (the layers' numbering).
  void add_sliding_cap_nodes(std::vector<Sweep_3::Surface_sliding_node>& sliding) const
  {
    const std::size_t N = source_->number_of_nodes(), m = boundary_.levels.intervals;
    std::vector<bool> on_loop(N, false);
    for(const auto& loop : source_->boundary_loops)
      for(std::size_t i : loop) on_loop[i] = true;
    // The parameter distance to the nearest neighbour along a quad edge, in each cap's uv.
    std::vector<double> source_step(N, std::numeric_limits<double>::infinity()), target_step = source_step;
    for(const auto& quad : source_->quads)
      for(int k = 0; k < 4; ++k)
      {
        const std::size_t a = quad[k], b = quad[(k + 1) % 4];
        const double s = (source_->uv[a] - source_->uv[b]).norm(), t = (target_.uv[a] - target_.uv[b]).norm();
        for(std::size_t v : {a, b})
        {
          source_step[v] = (std::min)(source_step[v], s);
          target_step[v] = (std::min)(target_step[v], t);
        }
      }
    const Traits traits = traits_;
    const auto add = [&](const TargetSurface* surface, std::size_t node, const Eigen::Vector2d& uv, double step) {
      if(!(step > 0) || !std::isfinite(step)) return;
      Sweep_3::Surface_sliding_node s;
      s.node = node;
      s.uv = {uv[0], uv[1]};
      s.uv_step = step;
      s.point_at = [surface, traits](const std::array<double, 2>& at, std::array<double, 3>& out) {
        const auto p = Sweep_3::internal::point_if_in_domain(*surface, Sweep_3::internal::to_point_2(Eigen::Vector2d(at[0], at[1]), traits));
        if(!p) return false;
        const Eigen::Vector3d q = Sweep_3::internal::to_eigen(*p, traits);
        out = {q[0], q[1], q[2]};
        return Sweep_3::internal::is_finite(q);
      };
      sliding.push_back(std::move(s));
    };
    std::vector<bool> target_fixed(N, false);
    for(const Fixed_target_node& f : fixed_target_nodes_) target_fixed[f.node] = true;
    for(std::size_t i = 0; i < N; ++i)
    {
      if(on_loop[i]) continue;
      if(!target_fixed[i]) add(&*target_surface_, m * N + i, target_.uv[i], target_step[i]);
      if(source_surface_) add(&*source_surface_, i, source_->uv[i], source_step[i]);
    }
  }

  double source_diagonal() const
  {
    Eigen::Vector3d lo = source_->points.front(), hi = lo;
    for(const Eigen::Vector3d& p : source_->points) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    return std::max((hi - lo).norm(), std::numeric_limits<double>::min());
  }

  struct Fixed_target_node
  {
    std::size_t node;
    Eigen::Vector2d uv;
    Eigen::Vector3d point;
  };

  Traits traits_;
  std::optional<Sweep_3::Cap_quad_mesh> source_;
  std::vector<Fixed_target_node> fixed_target_nodes_;
  std::optional<TargetSurface> target_surface_, source_surface_;
  std::vector<std::vector<Eigen::Vector2d>> target_loops_uv_;
  std::vector<std::vector<Linking_side>> bands_;
  double relative_tolerance_ = 1e-7;
  Sweep_3::Target_smoothing target_smoothing_ = Sweep_3::Target_smoothing::WHEN_NEEDED;
  double smooth_target_below_ = 0.;
  bool correct_loop_misfit_ = true;
  Sweep_3::Hexahedral_optimization_options optimization_;
  std::function<void(double)> layers_progress_;

  std::vector<std::vector<Sweep_3::Structured_side_grid>> grids_; // step 3's, kept for the optimization's sliding nodes
  bool layers_measured_ = false; // optimization_report_ measures the layers mesh_layers() returned
  Sweep_3::Sweep_boundary boundary_;
  Sweep_3::Parametric_affine_map_2 psi_;
  Sweep_3::Target_cap_nodes target_;
  Sweep_3::Target_smoothing_report target_smoothing_report_;
  Sweep_3::Hexahedral_optimization_report optimization_report_;
  std::vector<Sweep_3::Level_fit_report> level_reports_;
  bool source_reversed_ = false;
};

} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_H
