// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SOLID_SWEEP_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SOLID_SWEEP_H

// A validated triangulated solid swept end to end: find the caps and the linking faces,
// parameterize them, discretize the loops, mesh the source cap with quadrilaterals, then run the
// paper's projection and layers (CGAL::Sweep_mesher_3) on the parameterized patches. Each step is
// a stage of its own header; this one only connects them, one member function per stage.

#include <CGAL/Sweep_mesher_3.h>
#include <CGAL/Sweep_mesher_3/Band_correspondence.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Curvature_element_sizes.h>
#include <CGAL/Sweep_mesher_3/Element_size_field.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_optimization.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_of_uv_domain.h>
#include <CGAL/Sweep_mesher_3/Solid_sweep_report.h>
#include <CGAL/Sweep_mesher_3/Sweep_visitor.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Sweep_topology.h>
#include <CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Annular_correspondence.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Discretized_curve.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Enclosed_volume.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Rectangular_cap_grid.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Given_cap_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Given_side_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Quad_mesh_isomorphism.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// What `make_sweep_mesh_3()` reads from its named parameters.
template <class Point_3>
struct Solid_sweep_settings
{
  double element_size = 0; // 0: the bounding-box diagonal / 30, lowered for curved cap boundaries
  std::size_t layers = 0;  // 0: the mean length of the linking edges / size
  double sharp_edge_angle = default_sharp_edge_angle;
  std::optional<Point_3> source_near, target_near;
  std::vector<Local_element_size<Point_3>> local_sizes;
  double size_grading = 0.25;
  Target_smoothing target_smoothing = Target_smoothing::WHEN_NEEDED;
  bool loop_misfit_correction = true;
  Band_correspondence band_correspondence = Band_correspondence::BETTER_OF_BOTH;
  Hexahedral_optimization_options optimization;
  double length_unit = 1; // the length of one unit of the solid's coordinates, for the report
  // Quadrilaterals that neighbours in an assembly made on parts of the source cap (see
  // Given_cap_mesh.h): kept node for node; the rest of the cap is meshed around them.
  std::vector<Given_cap_mesh<Point_3>> given_source_meshes;
  // Quadrilaterals that neighbours made inside the target cap (a crank pin's end on an arm's far
  // face): brought to the source cap through the inverse of eq. 14 and meshed there too, so that
  // the projected target takes their nodes as they are.
  std::vector<Given_cap_mesh<Point_3>> given_target_meshes;
  // Quadrilaterals that a neighbour made on the whole target cap (the last bar of a mitred frame,
  // whose far end the first bar meshed): the projected source cap must be that mesh, node for
  // node (Quad_mesh_isomorphism.h), and its nodes stay where the neighbour put them.
  std::optional<Given_cap_mesh<Point_3>> given_target_cap;
  // Quadrilaterals that neighbours made on whole linking faces (the last box of four in a square,
  // whose side the box beside it meshed): each a structured grid (Given_side_mesh.h), kept node
  // for node; its rows are the layers, its columns the face's intervals.
  std::vector<Given_cap_mesh<Point_3>> given_side_meshes;
  double default_size_diagonal = 0; // the default size's diagonal (an assembly's); 0: the solid's
  Feature_edges<Point_3> feature_edges; // faces split here too (an assembly's shared surfaces)
  bool swap_caps = false; // the recognized caps swapped: the target as the source
  int first_recognition_pass = 0; // Sweep_topology_options::first_pass
  std::optional<std::pair<std::size_t, std::size_t>> composite_caps; // Sweep_topology_options::composite_caps
};

// A linking face's surface as the sides of a sweep query it: for a band cut along a seam,
// u is periodic (u and u + 1 are the same point), so that a side may cross the seam.
// Model of `ParametricSurface_3`.
template <class PatchSurface>
class Linking_face_surface_3
{
public:
  typedef typename PatchSurface::Point_2 Point_2;
  typedef typename PatchSurface::Point_3 Point_3;

  Linking_face_surface_3(const PatchSurface& surface, bool periodic_u) : surface_(surface), periodic_u_(periodic_u) {}

  Point_3 point(const Point_2& uv) const
  {
    if(!periodic_u_) return surface_.point(uv);
    const double u = CGAL::to_double(uv.x());
    return surface_.point(Point_2(u - std::floor(u), uv.y()));
  }

private:
  PatchSurface surface_;
  bool periodic_u_;
};

// Layers whose minimum scaled Jacobian reaches this, with none inverted, need no other sweep
// tried (the optimization's default threshold).
constexpr double good_layers_min_scaled_jacobian = 0.5;

// The figures that rank sweeps of a solid (band pairings, directions): fewer inverted or
// degenerate hexahedra, then the higher minimum; of the layers before the optimization
// (`before()`), or of the optimized mesh (`after()`).
struct Sweep_figures
{
  double min_scaled_jacobian = -1;
  std::size_t inverted = 0;

  static Sweep_figures before(const Hexahedral_optimization_report& o) { return {o.min_before, o.inverted_before}; }
  static Sweep_figures after(const Hexahedral_optimization_report& o) { return {o.min_after, o.inverted_after}; }
  bool good_enough() const { return inverted == 0 && min_scaled_jacobian >= good_layers_min_scaled_jacobian; }
  bool better_than(const Sweep_figures& other) const
  {
    if(inverted != other.inverted) return inverted < other.inverted;
    return min_scaled_jacobian > other.min_scaled_jacobian;
  }
};

// Whether an optimization fell short of its goal (every cell `polish_margin` above the
// threshold) by more than half the margin, boxed in by its layers: another sweep of the solid
// that was ranked lower, optimized too, may then give the better mesh (measured on the
// non-affine family: 12 of 200 would stay between 0.50 and 0.53 instead of about 0.60).
inline bool falls_short(const Hexahedral_optimization_report& o, const Hexahedral_optimization_options& options)
{
  return options.policy != Mesh_optimization::NEVER &&
         (o.inverted_after > 0 || o.min_after < options.optimize_below + 0.5 * hex_optimization::polish_margin);
}

// The stage line of an optimization.
inline std::string optimization_summary(const Hexahedral_optimization_report& o)
{
  std::ostringstream line;
  line << std::fixed << std::setprecision(4) << "scaled Jacobian min " << o.min_before << " -> " << o.min_after
       << ", inverted " << o.inverted_before << " -> " << o.inverted_after << " (" << o.moved_nodes << " node moves, "
       << o.passes << " passes, " << std::setprecision(3) << o.seconds << " s" << (o.reverted ? "; not kept: worse" : "")
       << ")";
  return line.str();
}

// The stage line's comparison of other layers with the first: "<what>: layers' scaled Jacobian
// min A, N inverted, against min B, M inverted" (or a failure on either side).
inline std::string other_layers_line(const std::string& what, bool second, const Sweep_figures& second_figures,
                                     const std::string& second_failure, bool first, const Sweep_figures& first_figures)
{
  std::ostringstream line;
  line << std::fixed << std::setprecision(4) << what << ": layers' ";
  if(second) line << "scaled Jacobian min " << second_figures.min_scaled_jacobian << ", " << second_figures.inverted << " inverted";
  else line << "failed (" << second_failure << ")";
  if(first) line << ", against min " << first_figures.min_scaled_jacobian << ", " << first_figures.inverted << " inverted";
  else line << ", against a failure";
  return line.str();
}

template <class Point_3>
double mesh_volume_ratio(const Surface_mesh<Point_3>& solid, const Hexahedral_mesh_3<Point_3>& mesh);

// A mesh made again for its quality (layers spaced by height, a composite alternative's caps) is
// kept over the first only when it loses at most this much more of the solid's volume (a
// fraction of it); twice as much when the first is poor (inverted, or a minimum below 0.2): such
// a mesh is of little use to an analysis, a fillet cut 1 % more is (the CAD family's filleted
// blocks 21 and 63: 0.19 and 0.14 with -1.3 and -1.0 %, 0.29 and 0.32 with -2.0 and -1.8 %).
constexpr double better_mesh_max_volume_loss = 0.005;
constexpr double poor_mesh_min_scaled_jacobian = 0.2;

inline double max_volume_loss_for_a_better_mesh(const Sweep_figures& first)
{
  const bool poor = first.inverted > 0 || first.min_scaled_jacobian < poor_mesh_min_scaled_jacobian;
  return poor ? 2 * better_mesh_max_volume_loss : better_mesh_max_volume_loss;
}

// The sweep of one solid; `run()` calls the stages in order, and the visitor after each.
template <class Point_3, class Visitor>
class Solid_sweep
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex_index;
  typedef typename Mesh::Face_index Face_index;
  typedef Triangle_patch_surface_3<Point_3> Patch_surface;
  typedef typename Patch_surface::Point_2 Point_2;
  typedef Sweep_topology<Mesh> Topology;
  typedef Linking_face_surface_3<Patch_surface> Side_surface;
  typedef CGAL::Sweep_mesher_3<Patch_surface, Side_surface> Mesher;

  // The curves of one linking face: bottom, top (source to target direction of the loops) and
  // the linking edges, as vertex lists of the solid.
  struct Face_curves
  {
    std::vector<Vertex_index> bottom, top, left, right;
    bool annular = false;
  };

  // A given mesh's border loop that lies inside the source cap.
  struct Given_loop
  {
    std::size_t mesh;
    std::vector<std::size_t> nodes;
  };

public:
  Solid_sweep(const Mesh& solid, const Solid_sweep_settings<Point_3>& settings, Solid_sweep_report& report,
              Visitor& visitor)
    : solid_(solid), settings_(settings), report_(report), visitor_(visitor),
      size_field_(1., {}, settings.size_grading)
  {}

  // The whole sweep: the layers, then the optimization.
  Hexahedral_mesh_3<Point_3> run()
  {
    Hexahedral_mesh_3<Point_3> hexahedra = sweep_layers();
    optimize(hexahedra);
    return hexahedra;
  }

  // The sweep the recognition found, once sweep_layers() has passed it.
  const std::optional<Topology>& topology() const { return topology_; }

  // Steps 1 to 4 without the optimization; `report().optimization` has the layers' figures, so
  // that a caller comparing sweeps (the caps swapped) optimizes only the one it keeps.
  Hexahedral_mesh_3<Point_3> sweep_layers()
  {
    find_sweep();
    stage_done("find sweep", topology_->description);
    parameterize_faces();
    stage_done("parameterize", std::to_string(2 + topology_->number_of_linking_faces()) + " faces");
    collect_face_curves();
    match_given_source_meshes();
    match_given_target_cap_border();
    match_given_side_meshes();
    choose_element_size();
    choose_interval_counts();
    // An annular band's nodes are paired across it by the shift that best fits an affine map of
    // the caps (annular_correspondence_shift()); where the caps are no affine images of each
    // other (lobes that move round a star loft), that shift can lean the band's columns by
    // tens of degrees, and the pairing closest in space gives the better mesh, or the other way
    // round (the measure is in RESULTS.md). When the first layers are poor, the other pairing is
    // tried and the better layers kept.
    levels_by_height_ = false;
    std::optional<Sweep_error> first_error;
    std::optional<Hexahedral_mesh_3<Point_3>> first;
    try
    {
      first = sweep_with_pairing();
    }
    catch(const Sweep_error& e)
    {
      if(e.code() == Error_code::CANCELLED || !parallel_caps_normal()) throw;
      first_error = e;
    }
    const Sweep_figures first_figures = first ? Sweep_figures::before(report_.optimization) : Sweep_figures();
    if(!parallel_caps_normal() || (first && first_figures.good_enough())) return std::move(*first);
    return sweep_with_levels_by_height(std::move(first), first_figures, first_error);
  }

  // Makes other layers (`make`, a sweep of the layers) with their stages not reported; a failure
  // other than a cancellation is kept as text.
  template <class Make>
  std::optional<Hexahedral_mesh_3<Point_3>> quietly(const Make& make, std::string& failure)
  {
    const bool was_quiet = quiet_stages_;
    quiet_stages_ = true;
    std::optional<Hexahedral_mesh_3<Point_3>> layers;
    try
    {
      layers = make();
    }
    catch(const Sweep_error& e)
    {
      quiet_stages_ = was_quiet;
      if(e.code() == Error_code::CANCELLED) throw;
      failure = e.what();
    }
    quiet_stages_ = was_quiet;
    return layers;
  }

  // The layers with the bands paired as the settings say (both ways and the better kept, by
  // default).
  Hexahedral_mesh_3<Point_3> sweep_with_pairing()
  {
    const Band_correspondence policy = settings_.band_correspondence;
    correspondence_ = policy == Band_correspondence::CLOSEST_IN_SPACE ? policy : Band_correspondence::AFFINE_CAPS;
    if(policy != Band_correspondence::BETTER_OF_BOTH)
    {
      report_.band_correspondence = !has_annular_band() ? "" : policy == Band_correspondence::AFFINE_CAPS ? "affine caps" : "closest in space";
      return sweep_with_bands();
    }
    return sweep_with_better_of_both_pairings();
  }

  // Between caps on parallel planes, poor layers (`first`) are made again with the linking sides'
  // levels spaced by height instead of arc length (Linking_side::height_direction): where a side
  // rounds a fillet into a cap, its columns by arc length crowd their last levels into the
  // fillet while the cap's inner nodes follow, and the last layer comes out thin and sheared
  // (a shaft with a round groove, CAD family case 137: 0.49 -> 0.67). Where the sides do not
  // round into the caps the two spacings differ little, and on lofts either may be the better,
  // so the better layers are kept (Sweep_figures).
  Hexahedral_mesh_3<Point_3> sweep_with_levels_by_height(std::optional<Hexahedral_mesh_3<Point_3>> first,
                                                         const Sweep_figures& first_figures,
                                                         const std::optional<Sweep_error>& first_error)
  {
    const Solid_sweep_report first_report = report_;
    Mesher first_mesher = std::move(mesher_);
    std::vector<Other_layers> first_others = std::move(other_layers_);
    other_layers_.clear();
    levels_by_height_ = true;
    std::string second_failure;
    std::optional<Hexahedral_mesh_3<Point_3>> second = quietly([this]() { return sweep_with_pairing(); }, second_failure);
    const Sweep_figures second_figures = second ? Sweep_figures::before(report_.optimization) : Sweep_figures();
    // Fewer nodes round a fillet cut more of it off: the better layers are kept only when they
    // fill the solid nearly as well (a bearing ring with filleted edges: minimum 0.434 -> 0.578
    // but 1.4 -> 2.6 % of its volume lost; refused for that).
    const double volume_loss = first && second ? std::abs(mesh_volume_ratio(solid_, *second) - 1) -
                                                   std::abs(mesh_volume_ratio(solid_, *first) - 1)
                                               : 0.;
    const double max_volume_loss = max_volume_loss_for_a_better_mesh(first_figures);
    const bool keep_second = second && (!first || (second_figures.better_than(first_figures) &&
                                                   volume_loss <= max_volume_loss));
    std::ostringstream line;
    line << other_layers_line("linking sides' levels spaced by height between the parallel caps", bool(second), second_figures,
                              second_failure, bool(first), first_figures);
    if(volume_loss > max_volume_loss)
      line << ", but " << std::fixed << std::setprecision(1) << 100 * volume_loss << " % more of the volume lost";
    line << (keep_second ? "; kept" : "; not kept");
    // The layers not kept, the other spacing's best first, then the pairings not kept.
    std::vector<Other_layers> others;
    if(!keep_second)
    {
      if(second && volume_loss <= max_volume_loss) // else no candidate for the optimization either
      {
        others.push_back(Other_layers{std::move(mesher_), std::move(*second), report_, "the levels spaced by height"});
        others.back().report.levels_by_height = true;
      }
      levels_by_height_ = false;
      report_ = first_report;
      mesher_ = std::move(first_mesher);
      for(Other_layers& o : first_others) others.push_back(std::move(o));
      for(Other_layers& o : other_layers_) others.push_back(std::move(o));
      other_layers_ = std::move(others);
      if(!first) throw *first_error;
    }
    else
    {
      if(first) others.push_back(Other_layers{std::move(first_mesher), std::move(*first), first_report, "the levels spaced by arc length"});
      for(Other_layers& o : other_layers_) others.push_back(std::move(o));
      for(Other_layers& o : first_others) others.push_back(std::move(o));
      other_layers_ = std::move(others);
    }
    report_.levels_by_height = keep_second;
    stage_done("retry", line.str());
    return keep_second ? std::move(*second) : std::move(*first);
  }

  // Optimizes the mesh that `sweep_layers()` returned (as the settings say; by default only when
  // needed) and reports it; while that falls short, optimizes the layers made and not kept (the
  // other band pairing, the other level spacing; the best ranked first, at most
  // max_other_layers_optimized) and keeps the better mesh.
  void optimize(Hexahedral_mesh_3<Point_3>& hexahedra)
  {
    mesher_.optimize_mesh(hexahedra);
    report_.optimization = mesher_.optimization_report();
    if(report_.optimization.optimized) stage_done("optimize", optimization_summary(report_.optimization));
    std::vector<Other_layers> others = std::move(other_layers_);
    other_layers_.clear();
    for(std::size_t k = 0; k < others.size() && k < max_other_layers_optimized; ++k)
    {
      if(!falls_short(report_.optimization, settings_.optimization)) return;
      Other_layers& other = others[k];
      other.mesher.optimize_mesh(other.mesh);
      other.report.optimization = other.mesher.optimization_report();
      const bool keep = Sweep_figures::after(other.report.optimization).better_than(Sweep_figures::after(report_.optimization));
      std::ostringstream line;
      line << std::fixed << std::setprecision(4) << "the mesh falls short of the optimization's goal; " << other.what
           << " optimized too: scaled Jacobian min " << other.report.optimization.min_after << ", "
           << other.report.optimization.inverted_after << " inverted, against min " << report_.optimization.min_after << ", "
           << report_.optimization.inverted_after << " inverted" << (keep ? "; kept" : "; not kept");
      if(keep)
      {
        hexahedra = std::move(other.mesh);
        mesher_ = std::move(other.mesher);
        report_ = other.report;
      }
      stage_done("retry", line.str());
    }
  }

  // For each node of the source cap (level 0 of the mesh `run()` returns), the given mesh and
  // its node that it is, or (-1, -1) for a node of this sweep's own.
  const std::vector<std::pair<std::size_t, std::size_t>>& given_node_of_source_node() const { return given_node_of_source_node_; }
  // For each node of the source cap, the given target mesh and its node that the node's image on
  // the target cap (level m of the mesh) is, or (-1, -1).
  const std::vector<std::pair<std::size_t, std::size_t>>& given_node_of_target_node() const { return given_node_of_target_node_; }
  // The mesh nodes on the linking faces that neighbours meshed (valid after run()): for each,
  // the node of the mesh `run()` returned, the given side mesh and its node. Node (i, k) of a
  // side is level k of loop node i of its bottom: mesh node k N + the source cap's vertex.
  std::vector<std::array<std::size_t, 3>> given_side_nodes() const
  {
    std::vector<std::array<std::size_t, 3>> nodes;
    if(given_sides_.empty()) return nodes;
    const std::vector<std::vector<std::size_t>> vertex_of = source_vertices_of_loop_nodes(given_side_error);
    const std::size_t N = source_mesh_.number_of_vertices();
    for(const Given_side_on_face& side : given_sides_)
    {
      std::size_t first = 0; // the side's first bottom node on its loop
      for(std::size_t q = 0; q < side.face; ++q) first += counts_[side.band][q];
      const std::vector<std::size_t>& loop = vertex_of[side.band];
      for(std::size_t i = 0; i <= side.grid.columns; ++i)
        for(std::size_t k = 0; k <= side.grid.rows; ++k)
          nodes.push_back({k * N + loop[(first + i) % loop.size()], side.mesh, side.grid.node(i, k)});
    }
    return nodes;
  }


private:
  // Band_correspondence::BETTER_OF_BOTH: the affine pairing first, the closest one when the
  // first layers are poor (or fail) and the pairings differ; the better layers are kept, with
  // their mesher, for the optimization. They are judged before the optimization, which costs
  // more than a sweep (10 times on 140k hexahedra of a star loft) and would otherwise run on both.
  Hexahedral_mesh_3<Point_3> sweep_with_better_of_both_pairings()
  {
    std::optional<Sweep_error> first_error;
    std::optional<Hexahedral_mesh_3<Point_3>> first;
    try
    {
      first = sweep_with_bands();
    }
    catch(const Sweep_error& e)
    {
      if(e.code() == Error_code::CANCELLED || !other_correspondence_differs_) throw;
      first_error = e;
    }
    report_.band_correspondence = has_annular_band() ? "affine caps" : "";
    const Sweep_figures first_figures = first ? Sweep_figures::before(report_.optimization) : Sweep_figures();
    if(!other_correspondence_differs_ || (first && first_figures.good_enough())) return std::move(*first);

    const Solid_sweep_report first_report = report_;
    Mesher first_mesher = std::move(mesher_);
    correspondence_ = Band_correspondence::CLOSEST_IN_SPACE;
    std::string second_failure;
    std::optional<Hexahedral_mesh_3<Point_3>> second = quietly([this]() { return sweep_with_bands(); }, second_failure);
    const Sweep_figures second_figures = second ? Sweep_figures::before(report_.optimization) : Sweep_figures();
    std::ostringstream line;
    line << other_layers_line("annular band nodes paired closest in space instead of by the caps' affine fit", bool(second),
                              second_figures, second_failure, bool(first), first_figures);
    const bool keep_second = second && (!first || second_figures.better_than(first_figures));
    line << (keep_second ? "; kept" : "; not kept");
    if(!keep_second)
    {
      if(second)
      {
        other_layers_.push_back(Other_layers{std::move(mesher_), std::move(*second), report_,
                                             "the other band pairing (closest in space)"});
        other_layers_.back().report.band_correspondence = "closest in space";
      }
      report_ = first_report;
      mesher_ = std::move(first_mesher);
      if(!first) throw *first_error;
    }
    else
    {
      report_.band_correspondence = "closest in space";
      if(first)
        other_layers_.push_back(Other_layers{std::move(first_mesher), std::move(*first), first_report,
                                             "the other band pairing (affine caps)"});
    }
    stage_done("retry", line.str());
    return keep_second ? std::move(*second) : std::move(*first);
  }

  bool has_annular_band() const
  {
    for(const auto& band : curves_)
      for(const Face_curves& c : band)
        if(c.annular) return true;
    return false;
  }

  // Steps 1 to 4 with the annular bands paired by `correspondence_`.
  Hexahedral_mesh_3<Point_3> sweep_with_bands()
  {
    mesher_ = Mesher();
    source_mesh_ = Mesh();
    add_linking_bands();
    stage_done("discretize", "element size " + std::to_string(report_.element_size) +
                               (report_.size_from_curvature ? " (lowered for the caps' curved boundaries)" : "") +
                               ", " + std::to_string(m_) + " layers" +
                               (thin_ring_bottom_ ? "; a thin ring: " + std::to_string(counts_[0][0]) + " nodes on each of its loops" : ""));
    mesh_source_cap();
    std::ostringstream cap_line;
    cap_line << report_.source_quads << " quadrilaterals, scaled Jacobian min " << std::fixed << std::setprecision(4)
             << report_.source_cap_min_scaled_jacobian << " mean " << report_.source_cap_mean_scaled_jacobian;
    stage_done("mesh source cap", cap_line.str());
    return project_and_sweep();
  }

  void stage_done(const std::string& stage, const std::string& summary)
  {
    if(quiet_stages_)
    {
      if(visitor_.stop_requested())
        throw Sweep_error(Error_code::CANCELLED, "stopped by the visitor during the retry, at the stage '" + stage + "'");
      return;
    }
    visitor_.after_stage(stage, summary);
    if(visitor_.stop_requested())
      throw Sweep_error(Error_code::CANCELLED, "stopped by the visitor after the stage '" + stage + "'");
  }

  std::vector<Face_index> faces_of(std::size_t patch) const
  {
    const auto& faces = topology_->patches.patches[patch].faces;
    return std::vector<Face_index>(faces.begin(), faces.end());
  }

  static Triangle_patch_parameterization_options named(const std::string& what, std::size_t patch)
  {
    Triangle_patch_parameterization_options o;
    o.patch_name = what + " (face " + std::to_string(patch) + ")";
    return o;
  }

  void find_sweep()
  {
    Sweep_topology_options<Point_3> options;
    options.sharp_edge_angle = settings_.sharp_edge_angle;
    options.source_near = settings_.source_near;
    options.target_near = settings_.target_near;
    options.feature_edges = settings_.feature_edges;
    options.first_pass = settings_.first_recognition_pass;
    options.composite_caps = settings_.composite_caps;
    try
    {
      topology_.emplace(find_sweep_topology(solid_, options));
      report_.recognition_pass = topology_->pass;
      if(settings_.swap_caps) topology_.emplace(reversed_sweep_topology(solid_, *topology_, options));
    }
    catch(const Sweep_error& e)
    {
      // What the recognition saw is most wanted when it found no sweep: the faces at sharp edges.
      if(e.code() == Error_code::NOT_SWEEPABLE)
        report_.face_of_triangle =
          make_surface_patches(solid_, settings_.sharp_edge_angle, default_corner_angle, false, settings_.feature_edges).face_patch;
      throw;
    }
    report_.description = topology_->description;
    report_.face_of_triangle = topology_->patches.face_patch;
    report_.source_face = topology_->source_patch;
    report_.target_face = topology_->target_patch;
  }

  // Parameterizations of the caps and of every linking face.
  void parameterize_faces()
  {
    const Topology& topology = *topology_;
    // Each cap's loop longest in 3D goes on the unit circle: the outer loop of an ordinary cap.
    // Projected target nodes next to the border may fall just outside the triangulated cap (its
    // border is a polygon): up to 2% of the cap's size they take the closest point of the cap,
    // and the quality check shows any fold that this makes.
    Triangle_patch_parameterization_options target_options = named("target cap", topology.target_patch);
    target_options.outside_tolerance = 0.02;
    source_cap_.emplace(parameterize_cap_patch(solid_, faces_of(topology.source_patch),
                                               named("source cap", topology.source_patch)));
    target_cap_.emplace(parameterize_cap_patch(solid_, faces_of(topology.target_patch), target_options));
    face_surfaces_.assign(topology.bands.size(), {});
    for(std::size_t b = 0; b < topology.bands.size(); ++b)
    {
      const auto& band = topology.bands[b];
      if(band.is_annular())
      {
        const Vertex_index on_source = solid_.target(band.annular_face->source_boundary.front());
        face_surfaces_[b].push_back(parameterize_band_patch(solid_, faces_of(band.annular_face->patch),
                                                            named("linking face", band.annular_face->patch), on_source));
        continue;
      }
      for(const auto& face : band.mappable_faces)
      {
        // Counterclockwise seen from outside, from the source corner of its left side.
        const std::array<Vertex_index, 4> corners = {solid_.source(face.left.front()), solid_.target(face.left.back()),
                                                     solid_.target(face.top.back()), solid_.source(face.right.front())};
        // A band of one face round a crease (a teardrop's tip) has its left side as its right.
        face_surfaces_[b].push_back(
          face.left == face.right
            ? parameterize_linking_patch_cut_along(solid_, faces_of(face.patch), face.left, named("linking face", face.patch))
            : parameterize_linking_patch(solid_, faces_of(face.patch), corners, named("linking face", face.patch)));
      }
    }
  }

  void collect_face_curves()
  {
    const Topology& topology = *topology_;
    curves_.assign(topology.bands.size(), {});
    for(std::size_t b = 0; b < topology.bands.size(); ++b)
    {
      const auto& band = topology.bands[b];
      if(band.is_annular())
      {
        // The band's own border loops in s order (seam vertex first and last), and its seam.
        const Patch_surface& surface = face_surfaces_[b].front();
        Face_curves c;
        c.annular = true;
        c.bottom = surface.border_loops()[0].vertices;
        c.top = surface.border_loops()[1].vertices;
        std::vector<std::pair<double, Vertex_index>> seam;
        for(auto v : surface.patch_mesh().vertices())
          if(surface.uv_of_copy(v).x() == 0.)
            seam.emplace_back(CGAL::to_double(surface.uv_of_copy(v).y()), surface.original_vertex(v));
        std::sort(seam.begin(), seam.end());
        for(const auto& s : seam) c.left.push_back(s.second);
        c.right = c.left;
        curves_[b].push_back(c);
        continue;
      }
      for(const auto& face : band.mappable_faces)
      {
        Face_curves c;
        c.bottom = vertices_of_chain(solid_, face.bottom);
        c.top = vertices_of_chain(solid_, face.top);
        c.left = vertices_of_chain(solid_, face.left);
        c.right = vertices_of_chain(solid_, face.right);
        curves_[b].push_back(c);
      }
    }
  }

  static Eigen::Vector2d to_eigen_2(const Point_2& p) { return Eigen::Vector2d(CGAL::to_double(p.x()), CGAL::to_double(p.y())); }

  static Eigen::Vector3d to_vector(const Point_3& p)
  {
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  double solid_diagonal() const
  {
    Bbox_3 box;
    for(Vertex_index v : solid_.vertices()) box += solid_.point(v).bbox();
    return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                     CGAL::square(box.zmax() - box.zmin()));
  }

  static Sweep_error given_mesh_error(const std::string& what)
  {
    return Sweep_error(Error_code::ASSEMBLY_MISMATCH, "the neighbour's quadrilaterals on the source cap " + what);
  }

  // The patch of linking face q of band b when it is mappable (for messages), else 0.
  std::size_t mappable_patch(std::size_t b, std::size_t q) const
  {
    return curves_[b][q].annular ? 0 : topology_->bands[b].mappable_faces[q].patch;
  }

  // A given mesh's node on a curve of a cap's border: its arc length, position, mesh and node.
  struct Given_node_on_curve
  {
    double s;
    Polyline_position x;
    std::size_t mesh, node;
  };

  // The given nodes found on one curve of a cap's border (`nodes`, returned sorted and distinct:
  // a corner is met from both of its faces), as the curve's discretization: on a closed loop
  // evenly spaced, as every annular band's nodes are (its node k is at s_0 + k / n,
  // annular_side()), and closed again at the first; on an open curve from corner to corner of the
  // linking face `patch`.
  template <class MakeError>
  static std::vector<Polyline_position> ordered_given_nodes_on_curve(std::vector<Given_node_on_curve>& nodes, double total,
                                                                     std::size_t segments, bool annular, std::size_t patch,
                                                                     double tolerance, const std::string& cap,
                                                                     const MakeError& error)
  {
    if(annular)
      for(Given_node_on_curve& n : nodes)
        if(n.s > total - tolerance) n = {0., Polyline_position{0, 0.}, n.mesh, n.node}; // the seam vertex at s = 1 is s = 0
    std::stable_sort(nodes.begin(), nodes.end(), [](const Given_node_on_curve& x, const Given_node_on_curve& y) { return x.s < y.s; });
    std::vector<Given_node_on_curve> distinct;
    for(const Given_node_on_curve& n : nodes)
      if(distinct.empty() || n.s - distinct.back().s > tolerance) distinct.push_back(n);
    nodes.swap(distinct);
    std::vector<Polyline_position> positions;
    for(const Given_node_on_curve& n : nodes) positions.push_back(n.x);
    if(annular)
    {
      const std::size_t n = nodes.size();
      if(n < 3) throw error("have fewer than 3 nodes on a boundary loop of " + cap);
      for(std::size_t k = 0; k < n; ++k)
        if(std::abs((nodes[k].s - nodes[0].s) / total - double(k) / double(n)) > 1e-6)
          throw error("are not evenly spaced along a closed boundary loop of " + cap + " (not supported yet)");
      positions.push_back(positions.front());
      return positions;
    }
    if(nodes.size() < 2 || nodes.front().s > tolerance || nodes.back().s < total - tolerance)
      throw error("have no node at a corner of the linking face " + std::to_string(patch) +
                  " (the neighbour's face is split elsewhere than this solid's)");
    positions.front() = Polyline_position{0, 0.};
    positions.back() = Polyline_position{segments - 1, 1.};
    return positions;
  }

  // Where the given meshes' border nodes lie on the source cap's boundary loops: each border
  // loop of a given mesh lies all on them (the shared face reaches the cap's border) or all
  // inside the cap (an imprint, around which the cap is meshed). A band's bottom curves that
  // carry given nodes take them as their nodes.
  void match_given_source_meshes()
  {
    given_bottoms_.assign(curves_.size(), {});
    for(std::size_t b = 0; b < curves_.size(); ++b) given_bottoms_[b].assign(curves_[b].size(), std::nullopt);
    imprint_loops_.clear();
    partial_given_ = false;
    partial_on_face_.clear();
    given_border_edges_.clear();
    bottom_given_nodes_.assign(curves_.size(), {});
    for(std::size_t b = 0; b < curves_.size(); ++b) bottom_given_nodes_[b].assign(curves_[b].size(), {});
    const auto& given = settings_.given_source_meshes;
    if(given.empty()) return;
    const double tolerance = 1e-7 * solid_diagonal();
    std::vector<std::vector<std::vector<Eigen::Vector3d>>> bottom(curves_.size());
    std::vector<std::vector<std::vector<double>>> length(curves_.size());
    std::vector<std::vector<std::vector<Given_node_on_curve>>> identified(curves_.size());
    for(std::size_t b = 0; b < curves_.size(); ++b)
      for(const Face_curves& c : curves_[b])
      {
        bottom[b].push_back(polyline_of(solid_, c.bottom));
        length[b].push_back(cumulative_arc_lengths(bottom[b].back()));
        identified[b].emplace_back();
      }
    for(std::size_t g = 0; g < given.size(); ++g)
    {
      const std::vector<std::vector<std::size_t>> loops = border_loops_of_quads(given[g].quads);
      if(loops.empty()) throw given_mesh_error("have no simple border");
      for(const std::vector<std::size_t>& loop : loops)
      {
        std::size_t on_border = 0;
        for(std::size_t node : loop)
        {
          const Eigen::Vector3d p = to_vector(given[g].points[node]);
          bool found = false;
          for(std::size_t b = 0; b < curves_.size(); ++b)
            for(std::size_t q = 0; q < curves_[b].size(); ++q)
            {
              const auto at = nearest_position_on_polyline(bottom[b][q], p);
              if(at.second > tolerance) continue;
              identified[b][q].push_back({arc_length_at(length[b][q], at.first), at.first, g, node});
              found = true;
            }
          on_border += found ? 1 : 0;
        }
        if(on_border == 0) imprint_loops_.push_back({g, loop});
        else if(on_border != loop.size()) partial_given_ = true;
        for(std::size_t i = 0; i < loop.size(); ++i)
          given_border_edges_.insert(border_edge_key(g, loop[i], loop[(i + 1) % loop.size()]));
      }
    }
    // A given mesh that reaches part of the cap's border (a pillar's top under a beam): the
    // cap's boundary nodes and the rest of the cap are made once the element size is known
    // (fill_partly_given_bottoms(), mesh_rest_of_partly_given_cap()).
    if(partial_given_)
    {
      imprint_loops_.clear();
      for(std::size_t b = 0; b < curves_.size(); ++b)
        for(std::size_t q = 0; q < curves_[b].size(); ++q)
          if(!identified[b][q].empty() && curves_[b][q].annular)
            throw given_mesh_error("reach part of a closed boundary loop of the cap (a shared face that reaches part of a "
                                   "cap's border is supported along mappable linking faces only)");
      for(auto& band : identified)
        for(auto& nodes : band)
        {
          std::sort(nodes.begin(), nodes.end(), [](const auto& x, const auto& y) { return x.s < y.s; });
          std::vector<Given_node_on_curve> distinct;
          for(const auto& node : nodes)
            if(distinct.empty() || node.s - distinct.back().s > tolerance) distinct.push_back(node);
          nodes.swap(distinct);
        }
      partial_on_face_ = std::move(identified);
      return;
    }
    for(std::size_t b = 0; b < curves_.size(); ++b)
    {
      std::size_t carrying = 0;
      for(const auto& nodes : identified[b]) carrying += nodes.empty() ? 0 : 1;
      if(carrying == 0) continue;
      if(carrying != curves_[b].size())
        throw given_mesh_error("cover part of a boundary loop of the cap only");
      for(std::size_t q = 0; q < curves_[b].size(); ++q)
      {
        given_bottoms_[b][q] =
          ordered_given_nodes_on_curve(identified[b][q], length[b][q].back(), bottom[b][q].size() - 1, curves_[b][q].annular,
                                       mappable_patch(b, q), tolerance, "the cap", given_mesh_error);
      }
    }
  }

  // The size given, or the bounding-box diagonal / 30 lowered so that the chords of the caps'
  // curved boundaries lose at most `default_volume_budget` of the volume (not below
  // `smallest_default_size()`).
  void choose_element_size()
  {
    const double diagonal = settings_.default_size_diagonal > 0 ? settings_.default_size_diagonal : solid_diagonal();
    h_ = settings_.element_size > 0 ? settings_.element_size : diagonal / 30;
    if(!(settings_.element_size > 0))
    {
      std::vector<std::pair<std::vector<Cap_curve>, double>> caps(2);
      for(const auto& band_curves : curves_)
        for(const Face_curves& c : band_curves)
        {
          caps[0].first.push_back({polyline_of(solid_, c.bottom), c.annular});
          caps[1].first.push_back({polyline_of(solid_, c.top), c.annular});
        }
      caps[0].second = topology_->patches.patches[topology_->source_patch].area;
      caps[1].second = topology_->patches.patches[topology_->target_patch].area;
      h_ = curvature_element_size(caps, h_, default_volume_budget,
                                  smallest_default_size(h_, enclosed_volume(solid_)));
      report_.size_from_curvature = h_ < diagonal / 30;
    }
    report_.element_size = h_ * settings_.length_unit;
    size_field_ = Element_size_field_3<Point_3>(h_, settings_.local_sizes, settings_.size_grading);
  }

  double local_size(const Eigen::Vector3d& x) const { return size_field_(Point_3(x[0], x[1], x[2])); }

  // Interval counts of the cap sides (source and target sides of a face alike) and the layers.
  void choose_interval_counts()
  {
    const auto size_at = [this](const Eigen::Vector3d& x) { return local_size(x); };
    double linking_length = 0;
    std::size_t linking_edges = 0;
    counts_.clear();
    if(partial_given_) fill_partly_given_bottoms();
    for(const auto& band_curves : curves_)
    {
      // In elements of the local size: the counts below are then for a unit size. The finer
      // of the two caps decides (a target with lobes needs more nodes than a round source).
      std::vector<double> lengths;
      for(const Face_curves& c : band_curves)
      {
        lengths.push_back(std::max(element_count_along(polyline_of(solid_, c.bottom), size_at),
                                   element_count_along(polyline_of(solid_, c.top), size_at)));
        linking_length += polyline_length(polyline_of(solid_, c.left));
        ++linking_edges;
      }
      // Each side of a linking face gets an even number of boundary edges, so every loop is even
      // too: an odd side forces the cap's quadrilateral mesher into a parity path across the cap
      // (measured: the toothed prism at size 0.2 goes from min 0.54 / mean 0.77 to 0.82 / 0.91).
      std::vector<std::size_t> band_counts = even_interval_counts(lengths, 1.);
      // Sides that carry a neighbour's nodes keep them.
      const std::size_t b = counts_.size();
      for(std::size_t q = 0; q < band_counts.size(); ++q)
      {
        if(given_bottoms_[b][q]) band_counts[q] = given_bottoms_[b][q]->size() - 1;
        if(!given_tops_[b][q]) continue;
        const std::size_t top_count = given_tops_[b][q]->size() - 1;
        if(given_bottoms_[b][q] && top_count != band_counts[q])
          throw given_target_cap_error("have " + std::to_string(top_count) + " intervals along the top of " +
                                       (curves_[b][q].annular ? std::string("an annular linking face")
                                                              : "linking face " + std::to_string(mappable_patch(b, q))) +
                                       ", where the source cap's "
                                       "neighbour has " + std::to_string(band_counts[q]) + " along its bottom (the two neighbours "
                                       "meshed the curves differently; an interval assignment over the assembly is not written yet)");
        band_counts[q] = top_count;
      }
      for(std::size_t q = 0; q < band_counts.size(); ++q)
        if(given_side_of_face_[b][q]) band_counts[q] = given_sides_[*given_side_of_face_[b][q]].grid.columns;
      make_loop_even_beside_given_sides(b, lengths, band_counts);
      counts_.push_back(band_counts);
    }
    m_ = settings_.layers > 0
           ? settings_.layers
           : std::max<std::size_t>(1, std::size_t(std::llround(linking_length / double(linking_edges) / h_)));
    // At the default size a bent sweep (a torus sector) also gets the layers its bend needs. The
    // bend is the angle between the caps, not the linking edges' turn: fillets that round every
    // side into a cap turn every linking edge (a shell swept through its thickness, whose outer
    // face is filleted all round, was refined for nothing, down to a minimum of 0.12), and an
    // annular face's seam may zigzag.
    if(!given_sides_.empty())
    {
      // The neighbours' sides have the layers already.
      const std::size_t rows = given_sides_.front().grid.rows;
      if(settings_.layers > 0 && settings_.layers != rows)
        throw given_side_error("have " + std::to_string(rows) + " rows across the sweep, where " +
                               std::to_string(settings_.layers) + " layers were asked");
      m_ = rows;
    }
    else if(settings_.layers == 0 && !(settings_.element_size > 0))
      m_ = layers_for_bend(angle_between_caps(), m_, default_bend_volume_budget);
    report_.layers = m_;
    choose_ring_strip();
    equalize_thin_ring_counts();
  }

  // A thin-walled tube's cap (two loops, each one annular face, everywhere closer than
  // narrow_gap_width elements on both caps) gets as many nodes on both loops, those of the loop
  // that had fewer starting where it faces the other's first node, so that the cap mesher gives
  // it one row of quadrilaterals (thin_ring_quads()). By their own lengths the loops would get
  // different counts and the cap two squeezed rows (0.21 at a wall of 0.22 elements).
  void equalize_thin_ring_counts()
  {
    thin_ring_bottom_.reset();
    if(curves_.size() != 2 || curves_[0].size() != 1 || curves_[1].size() != 1 || !curves_[0][0].annular ||
       !curves_[1][0].annular || given_bottoms_[0][0] || given_bottoms_[1][0] || !imprint_loops_.empty() ||
       !settings_.given_source_meshes.empty() || !settings_.given_target_meshes.empty() || settings_.given_target_cap)
      return;
    const std::size_t n = std::max(counts_[0][0], counts_[1][0]);
    // Every one of n evenly spaced points of `a` is nearer to `b` than narrow_gap_width elements.
    const auto near = [this, n](const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
      const std::vector<double> length = cumulative_arc_lengths(a);
      for(std::size_t k = 0; k < n; ++k)
      {
        const Eigen::Vector3d x = point_on_polyline(a, position_at_arc_length_fraction(length, double(k) / double(n)));
        if(!(nearest_position_on_polyline(b, x).second < uv_quad::narrow_gap_width * local_size(x))) return false;
      }
      return true;
    };
    for(const bool top : {false, true})
    {
      const auto curve = [&](std::size_t b) { return polyline_of(solid_, top ? curves_[b][0].top : curves_[b][0].bottom); };
      if(!near(curve(0), curve(1)) || !near(curve(1), curve(0))) return;
    }
    const std::size_t raised = counts_[0][0] < counts_[1][0] ? 0 : 1;
    counts_[0][0] = counts_[1][0] = n;
    const std::vector<Eigen::Vector3d> other = polyline_of(solid_, curves_[1 - raised][0].bottom);
    const std::vector<Eigen::Vector3d> own = polyline_of(solid_, curves_[raised][0].bottom);
    const std::vector<double> length = cumulative_arc_lengths(own);
    const Polyline_position facing = nearest_position_on_polyline(own, other.front()).first;
    const double facing_at = arc_length_at(length, facing) / length.back();
    // The same nodes from the one nearest the seam on, as annular_side() wants given nodes.
    const double start = facing_at - std::floor(facing_at * double(n)) / double(n);
    std::vector<Polyline_position> nodes;
    for(std::size_t k = 0; k < n; ++k)
      nodes.push_back(position_at_arc_length_fraction(length, (std::min)(1., start + double(k) / double(n))));
    nodes.push_back(nodes.front());
    thin_ring_bottom_ = std::make_pair(raised, std::move(nodes));
  }

  // The bottom nodes of the linking faces where given meshes reach part of the cap's border:
  // the given nodes where the given meshes' border runs along the face, and between them (and
  // to the face's corners) nodes of this sweep's own, as many as the local size asks. Each loop
  // that will bound the rest of the cap must have an even number of edges (a quad mesh needs
  // it): where one is odd, its longest gap gets one more node.
  void fill_partly_given_bottoms()
  {
    const double tolerance = 1e-7 * solid_diagonal();
    struct Face_stops
    {
      std::vector<Given_node_on_curve> stops;
      std::vector<std::size_t> gap_nodes; // own intervals of each run between stops; 0: a given run
      std::vector<double> length;
    };
    std::vector<std::vector<Face_stops>> faces(curves_.size());
    for(std::size_t b = 0; b < curves_.size(); ++b)
      for(std::size_t q = 0; q < curves_[b].size(); ++q)
      {
        faces[b].emplace_back();
        const std::vector<Given_node_on_curve>& nodes = partial_on_face_[b][q];
        if(nodes.empty()) continue;
        Face_stops& f = faces[b].back();
        const std::vector<Eigen::Vector3d> polyline = polyline_of(solid_, curves_[b][q].bottom);
        f.length = cumulative_arc_lengths(polyline);
        const double total = f.length.back();
        const Given_node_on_curve corner{0., Polyline_position{0, 0.}, std::size_t(-1), std::size_t(-1)};
        if(nodes.front().s > tolerance) f.stops.push_back(corner);
        f.stops.insert(f.stops.end(), nodes.begin(), nodes.end());
        if(nodes.back().s < total - tolerance) f.stops.push_back({total, corner.x, std::size_t(-1), std::size_t(-1)});
        f.stops.front().x = Polyline_position{0, 0.};
        f.stops.back().x = Polyline_position{polyline.size() - 2, 1.};
        f.gap_nodes.assign(f.stops.size() - 1, 0);
        for(std::size_t k = 0; k + 1 < f.stops.size(); ++k)
        {
          const Given_node_on_curve &a = f.stops[k], &c = f.stops[k + 1];
          if(a.mesh != std::size_t(-1) && a.mesh == c.mesh && given_border_edges_.count(border_edge_key(a.mesh, a.node, c.node)))
            continue;
          const Polyline_position at = position_at_arc_length_fraction(f.length, 0.5 * (a.s + c.s) / total);
          const Eigen::Vector3d x = (1 - at.t) * polyline[at.segment] + at.t * polyline[at.segment + 1];
          f.gap_nodes[k] = std::max<std::size_t>(1, std::size_t(std::llround((c.s - a.s) / local_size(x))));
        }
      }
    make_rest_loops_even(faces);
    for(std::size_t b = 0; b < curves_.size(); ++b)
      for(std::size_t q = 0; q < curves_[b].size(); ++q)
      {
        const Face_stops& f = faces[b][q];
        if(f.stops.empty()) continue;
        std::vector<Polyline_position> positions;
        std::vector<std::pair<std::size_t, std::size_t>> identities;
        for(std::size_t k = 0; k < f.stops.size(); ++k)
        {
          positions.push_back(f.stops[k].x);
          identities.emplace_back(f.stops[k].mesh, f.stops[k].node);
          if(k + 1 == f.stops.size()) break;
          for(std::size_t i = 1; i < f.gap_nodes[k]; ++i)
          {
            const double at = f.stops[k].s + (f.stops[k + 1].s - f.stops[k].s) * double(i) / double(f.gap_nodes[k]);
            positions.push_back(position_at_arc_length_fraction(f.length, at / f.length.back()));
            identities.emplace_back(std::size_t(-1), std::size_t(-1));
          }
        }
        given_bottoms_[b][q] = positions;
        bottom_given_nodes_[b][q] = identities;
      }
  }

  // The loops of the rest of the cap as a graph before its own nodes exist: given nodes and the
  // faces' corners, joined by the faces' gaps (as many edges as their own intervals), by the faces
  // without given nodes (even counts, so that they do not change a loop's parity) and by the
  // given meshes' border edges that do not run along the cap's boundary. Each cycle with an odd
  // number of edges gets one more node in its longest gap.
  template <class FaceStops>
  void make_rest_loops_even(std::vector<std::vector<FaceStops>>& faces) const
  {
    typedef std::pair<std::size_t, std::size_t> Node; // (given mesh, node), or (own_base, solid vertex)
    const std::size_t own_base = std::size_t(-1) / 2;
    struct Edge
    {
      Node a, c;
      std::size_t edges;        // its number of mesh edges (parity only, for the even faces)
      std::size_t b, q, k;      // the gap it is, or b = -1
      double length;
    };
    std::vector<Edge> edges;
    std::set<std::array<std::size_t, 3>> along_border;
    for(std::size_t b = 0; b < curves_.size(); ++b)
      for(std::size_t q = 0; q < curves_[b].size(); ++q)
      {
        const Face_curves& c = curves_[b][q];
        const Node first(own_base, std::size_t(c.bottom.front())), last(own_base, std::size_t(c.bottom.back()));
        const auto& f = faces[b][q];
        if(f.stops.empty())
        {
          edges.push_back({first, last, 0, std::size_t(-1), 0, 0, 0.});
          continue;
        }
        const auto node_of = [&](std::size_t k) {
          const Given_node_on_curve& s = f.stops[k];
          return s.mesh != std::size_t(-1) ? Node(s.mesh, s.node) : (k == 0 ? first : last);
        };
        for(std::size_t k = 0; k + 1 < f.stops.size(); ++k)
        {
          if(f.gap_nodes[k] == 0)
            along_border.insert(border_edge_key(f.stops[k].mesh, f.stops[k].node, f.stops[k + 1].node));
          else
            edges.push_back({node_of(k), node_of(k + 1), f.gap_nodes[k], b, q, k, f.stops[k + 1].s - f.stops[k].s});
        }
      }
    for(const std::array<std::size_t, 3>& e : given_border_edges_)
      if(!along_border.count(e)) edges.push_back({Node(e[0], e[1]), Node(e[0], e[2]), 1, std::size_t(-1), 0, 0, 0.});
    std::map<Node, std::vector<std::size_t>> at;
    for(std::size_t e = 0; e < edges.size(); ++e)
    {
      at[edges[e].a].push_back(e);
      at[edges[e].c].push_back(e);
    }
    for(const auto& entry : at)
      if(entry.second.size() != 2)
        throw given_mesh_error("meet the cap's border, or each other, at single nodes (not supported yet)");
    std::vector<bool> used(edges.size(), false);
    for(std::size_t start = 0; start < edges.size(); ++start)
    {
      if(used[start]) continue;
      std::size_t total = 0, longest = std::size_t(-1), e = start;
      Node node = edges[start].a;
      do
      {
        used[e] = true;
        total += edges[e].edges;
        if(edges[e].b != std::size_t(-1) && (longest == std::size_t(-1) || edges[e].length > edges[longest].length)) longest = e;
        node = edges[e].a == node ? edges[e].c : edges[e].a;
        const std::vector<std::size_t>& next = at.at(node);
        e = next[0] == e ? next[1] : next[0];
      } while(e != start);
      if(total % 2 == 0) continue;
      if(longest == std::size_t(-1))
        throw given_mesh_error("leave a region of the cap with an odd number of boundary edges and no free side to fix it");
      ++faces[edges[longest].b][edges[longest].q].gap_nodes[edges[longest].k];
    }
  }

  // A single imprint inside a round cap (a shaft's end disc on a slightly wider one) leaves a
  // ring narrower than the cap mesher can fill well: it would squeeze two rows of quads into it
  // (measured: 0.037 for a ring 0.007 wide at size 0.1), and every part that starts from this
  // cap inherits them. Such a ring (narrower than 1.5 elements) gets as many nodes on its outer
  // loop as the imprint has and one row of quads between the two.
  void choose_ring_strip()
  {
    ring_strip_band_.reset();
    if(imprint_loops_.size() != 1 || curves_.size() != 1 || curves_[0].size() != 1 || !curves_[0][0].annular ||
       given_bottoms_[0][0])
      return;
    const std::vector<Eigen::Vector3d> outer = polyline_of(solid_, curves_[0][0].bottom);
    const Given_loop& imprint = imprint_loops_.front();
    double widest = 0;
    for(std::size_t node : imprint.nodes)
      widest = std::max(widest, nearest_position_on_polyline(outer, to_vector(settings_.given_source_meshes[imprint.mesh].points[node])).second);
    if(!(widest < 1.5 * h_)) return;
    ring_strip_band_ = 0;
    counts_[0][0] = imprint.nodes.size();
  }

  // The normal of the caps when both are planar and parallel (planar_patch_normal(), the two
  // within planar_face_max_angle of each other).
  std::optional<std::array<double, 3>> parallel_caps_normal() const
  {
    if(parallel_caps_normal_) return *parallel_caps_normal_;
    const auto plane_normal = [&](std::size_t patch) {
      return planar_patch_normal(solid_, topology_->patches.patches[patch].faces);
    };
    const Eigen::Vector3d source = plane_normal(topology_->source_patch), target = plane_normal(topology_->target_patch);
    std::optional<std::array<double, 3>> normal;
    if(source.norm() > 0 && target.norm() > 0 &&
       std::abs(source.dot(target)) >= std::cos(planar_face_max_angle * CGAL_PI / 180.))
      normal = std::array<double, 3>{source.x(), source.y(), source.z()};
    parallel_caps_normal_ = normal;
    return normal;
  }

  // The angle between the source cap's inward and the target cap's outward mean normal: 0 for
  // an extrusion, the sector's angle for a torus sector of up to half a turn. A cap whose
  // normals mostly cancel (a cylinder's wall as the cap of a ring swept through its thickness)
  // has no direction: 0.
  double angle_between_caps() const
  {
    const auto mean_normal = [&](std::size_t patch) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double area = 0;
      for(auto f : topology_->patches.patches[patch].faces)
      {
        const Eigen::Vector3d n = doubled_area_normal(solid_, f);
        sum += n;
        area += n.norm();
      }
      return sum.norm() > 0.5 * area ? sum : Eigen::Vector3d::Zero();
    };
    const Eigen::Vector3d source = mean_normal(topology_->source_patch), target = mean_normal(topology_->target_patch);
    if(!(source.norm() > 0) || !(target.norm() > 0)) return 0.;
    return std::acos(std::max(-1., std::min(1., -source.normalized().dot(target.normalized()))));
  }

  // The direction the levels are spaced along when they are spaced by height.
  std::optional<std::array<double, 3>> height_direction() const
  {
    return levels_by_height_ ? parallel_caps_normal() : std::nullopt;
  }

  // A linking edge's m_ + 1 nodes: by height between parallel planar caps, else by arc length.
  Discretized_curve<Mesh> linking_edge(const std::vector<Vertex_index>& vertices) const
  {
    const auto given = given_linking_edges_.find({vertices.front(), vertices.back()});
    if(given != given_linking_edges_.end()) return Discretized_curve<Mesh>{vertices, given->second};
    const std::optional<std::array<double, 3>> d = height_direction();
    if(!d) return discretize(solid_, vertices, m_);
    return discretize_by_height(solid_, vertices, m_, Eigen::Vector3d((*d)[0], (*d)[1], (*d)[2]));
  }

  // The nodes of one mappable linking face with their parameters in the face and in the caps.
  typename Mesher::Linking_side mappable_side(const Face_curves& c, const Patch_surface& face, std::size_t n,
                                               const std::optional<std::vector<Polyline_position>>& given_bottom,
                                               const std::optional<std::vector<Polyline_position>>& given_top,
                                               std::vector<Point_2>& source_uv, std::vector<Point_2>& target_uv) const
  {
    const auto size_at = [this](const Eigen::Vector3d& x) { return local_size(x); };
    // Harmonic parameterizations distort lengths: levels are respaced by arc length.
    typename Mesher::Linking_side side{Side_surface(face, false), {}, {}, {}, {}, Level_spacing::ARC_LENGTH};
    Discretized_curve<Mesh> bottom;
    if(given_bottom) bottom = Discretized_curve<Mesh>{c.bottom, *given_bottom};
    else bottom = size_field_.is_uniform() ? discretize(solid_, c.bottom, n) : discretize(solid_, c.bottom, n, size_at);
    // With local sizes (or a neighbour's nodes) the target side copies the source side's
    // grading: the sweep carries the source cap's mesh to every level, so straight columns
    // need the same fractions.
    const auto top = given_top ? Discretized_curve<Mesh>{c.top, *given_top}
                     : size_field_.is_uniform() && !given_bottom ? discretize(solid_, c.top, n) : discretize_like(solid_, c.top, bottom);
    // A face cut along its crease (parameterize_linking_patch_cut_along()) has two parameters for
    // each crease vertex: its left side, and the first node of its bottom and top, take the
    // copy on the left of the crease (AT_S_1), the rest the other one; other faces have one.
    const auto in_face = [&face](Seam_copy first, Seam_copy rest) {
      return [&face, first, rest](Vertex_index v, std::size_t index) { return face.uv_of(v, index == 0 ? first : rest); };
    };
    source_uv = bottom.template parameters<Point_2>([this](Vertex_index v, std::size_t) { return source_cap_->uv_of(v); });
    target_uv = top.template parameters<Point_2>([this](Vertex_index v, std::size_t) { return target_cap_->uv_of(v); });
    side.bottom = bottom.template parameters<Point_2>(in_face(Seam_copy::AT_S_1, Seam_copy::AT_S_0));
    side.top = top.template parameters<Point_2>(in_face(Seam_copy::AT_S_1, Seam_copy::AT_S_0));
    side.left = linking_edge(c.left).template parameters<Point_2>(in_face(Seam_copy::AT_S_1, Seam_copy::AT_S_1));
    side.right = linking_edge(c.right).template parameters<Point_2>(in_face(Seam_copy::AT_S_0, Seam_copy::AT_S_0));
    side.height_direction = height_direction();
    return side;
  }

  // The same for an annular band. Its uv: s along the loops (the arc-length fraction), t across;
  // the seam is s = 0 and s = 1. Source nodes start at the seam; target nodes at the seam shifted
  // by `lean` (annular_correspondence_shift()). Annular bands keep arc-length nodes: their
  // correspondence is searched by fractions.
  // With `given_top` (a target cap given whole, its nodes evenly spaced) the lean moves to the
  // nearest of those nodes, and `first_given_top` is the one that target node 0 is.
  typename Mesher::Linking_side annular_side(const Face_curves& c, const Patch_surface& face, std::size_t n,
                                              const std::optional<std::vector<Polyline_position>>& given_bottom,
                                              const std::optional<std::vector<Polyline_position>>& given_top,
                                              std::size_t& first_given_top,
                                              std::vector<Point_2>& source_uv, std::vector<Point_2>& target_uv)
  {
    typename Mesher::Linking_side side{Side_surface(face, true), {}, {}, {}, {}, Level_spacing::ARC_LENGTH_CLOSED_BAND};
    // Given nodes (a neighbour's, or a thin ring's that face the other loop's) start anywhere on
    // the loop (at s_0), evenly spaced; ours at the seam.
    const auto bottom = given_bottom ? Discretized_curve<Mesh>{c.bottom, *given_bottom} : discretize(solid_, c.bottom, n);
    source_uv = bottom.template parameters<Point_2>([this](Vertex_index v, std::size_t) { return source_cap_->uv_of(v); });
    auto bottom_uv = bottom.template parameters<Point_2>([&](Vertex_index v, std::size_t index) {
      return face.uv_of(v, index + 1 == c.bottom.size() ? Seam_copy::AT_S_1 : Seam_copy::AT_S_0);
    });
    if(given_bottom) bottom_uv.back() = Point_2(bottom_uv.front().x() + 1, bottom_uv.front().y());
    const double s0 = given_bottom ? CGAL::to_double(bottom_uv.front().x()) : 0.;
    std::vector<Eigen::Vector3d> bottom_points;
    const std::vector<Eigen::Vector3d> bottom_polyline = polyline_of(solid_, c.bottom);
    for(std::size_t k = 0; k < n; ++k) bottom_points.push_back(point_on_polyline(bottom_polyline, bottom.nodes[k]));
    const std::vector<Eigen::Vector3d> top_polyline = polyline_of(solid_, c.top);
    const std::vector<double> top_length = cumulative_arc_lengths(top_polyline);
    const auto target_uv_at = [&](double f) {
      const Polyline_position at = position_at_arc_length_fraction(top_length, f - std::floor(f));
      const Point_2 a = target_cap_->uv_of(c.top[at.segment]), z = target_cap_->uv_of(c.top[at.segment + 1]);
      return Point_2((1 - at.t) * a.x() + at.t * z.x(), (1 - at.t) * a.y() + at.t * z.y());
    };
    std::vector<Eigen::Vector2d> source_nodes_uv;
    for(std::size_t k = 0; k < n; ++k)
      source_nodes_uv.emplace_back(CGAL::to_double(source_uv[k].x()), CGAL::to_double(source_uv[k].y()));
    const double closest = closest_correspondence_shift(bottom_points, top_polyline);
    const double affine = annular_correspondence_shift(
      source_nodes_uv,
      [&](double f) {
        const Point_2 p = target_uv_at(f);
        return Eigen::Vector2d(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      },
      closest);
    // Shifts closer than half a node apart pair the nodes alike.
    if(std::abs(affine - closest - std::round(affine - closest)) > 0.5 / double(n)) other_correspondence_differs_ = true;
    // Target node k at k / n + shift; node k's column leans from s_0 + k / n by `lean`.
    // (The shortest lean for the closest pairing; the affine one within half a turn of it.
    // With s_0 = 0 these are the shifts as found.)
    const double closest_lean = given_bottom ? closest - s0 - std::round(closest - s0) : closest;
    double lean = correspondence_ != Band_correspondence::AFFINE_CAPS ? closest_lean
                  : given_bottom ? (affine - s0) - std::round(affine - s0 - closest_lean) : affine;
    first_given_top = 0;
    if(given_top)
    {
      const double g0 = arc_length_at(top_length, given_top->front()) / top_length.back();
      const double j = std::round((s0 + lean - g0) * double(n));
      lean = g0 + j / double(n) - s0;
      const long long count = static_cast<long long>(n);
      first_given_top = std::size_t(((static_cast<long long>(j) % count) + count) % count);
    }
    target_uv.clear();
    for(std::size_t k = 0; k <= n; ++k)
    {
      const double f = s0 + double(k) / double(n) + lean;
      target_uv.push_back(target_uv_at(f));
      side.top.emplace_back(f, 1.);
      side.bottom.push_back(bottom_uv[k]);
    }
    const auto seam = linking_edge(c.left).template parameters<Point_2>(
      [&face](Vertex_index v, std::size_t) { return face.uv_of(v); });
    side.height_direction = height_direction();
    for(const Point_2& p : seam)
    {
      const double t = CGAL::to_double(p.y());
      side.left.emplace_back(s0 + t * lean, t);
      side.right.emplace_back(s0 + 1 + t * lean, t);
    }
    return side;
  }

  // Every band's sides to the mesher, and the caps' boundary nodes in the caps' parameters.
  void add_linking_bands()
  {
    source_loops_uv_.clear();
    target_loops_uv_.clear();
    source_loop_given_nodes_.clear();
    target_loop_given_nodes_.clear();
    for(std::size_t b = 0; b < curves_.size(); ++b)
    {
      std::vector<typename Mesher::Linking_side> sides;
      source_loops_uv_.emplace_back();
      target_loops_uv_.emplace_back();
      source_loop_given_nodes_.emplace_back();
      target_loop_given_nodes_.emplace_back();
      for(std::size_t q = 0; q < curves_[b].size(); ++q)
      {
        const Face_curves& c = curves_[b][q];
        std::vector<Point_2> source_uv, target_uv;
        const auto& given = given_bottoms_[b][q];
        const std::optional<std::vector<Polyline_position>> own_start =
          thin_ring_bottom_ && thin_ring_bottom_->first == b ? std::optional<std::vector<Polyline_position>>(thin_ring_bottom_->second)
                                                             : std::nullopt;
        std::size_t first_given_top = 0;
        const Given_side_on_face* on_side = given_side_of_face_[b][q] ? &given_sides_[*given_side_of_face_[b][q]] : nullptr;
        const auto bottom = given ? given : on_side ? std::optional<std::vector<Polyline_position>>(on_side->bottom) : std::nullopt;
        const auto top = given_tops_[b][q] ? given_tops_[b][q]
                         : on_side         ? std::optional<std::vector<Polyline_position>>(on_side->top)
                                           : std::nullopt;
        sides.push_back(c.annular ? annular_side(c, face_surfaces_[b][q], counts_[b][q], given ? given : own_start, given_tops_[b][q],
                                                 first_given_top, source_uv, target_uv)
                                  : mappable_side(c, face_surfaces_[b][q], counts_[b][q], bottom, top, source_uv, target_uv));
        if(on_side)
          for(std::size_t node : on_side->grid.nodes) sides.back().fixed_points.push_back(settings_.given_side_meshes[on_side->mesh].points[node]);
        // Each side's bottom (top) but its last node, which starts the next side.
        source_loops_uv_.back().insert(source_loops_uv_.back().end(), source_uv.begin(), source_uv.end() - 1);
        target_loops_uv_.back().insert(target_loops_uv_.back().end(), target_uv.begin(), target_uv.end() - 1);
        const auto& identities = bottom_given_nodes_.empty() ? std::vector<std::pair<std::size_t, std::size_t>>() : bottom_given_nodes_[b][q];
        for(std::size_t i = 0; i + 1 < source_uv.size(); ++i)
          source_loop_given_nodes_.back().push_back(i < identities.size() ? identities[i]
                                                                          : std::make_pair(std::size_t(-1), std::size_t(-1)));
        if(given_tops_[b][q])
        {
          const std::vector<std::size_t>& ids = given_top_nodes_[b][q];
          const std::size_t count = ids.size() - 1;
          for(std::size_t k = 0; k < count; ++k) target_loop_given_nodes_.back().push_back(ids[(first_given_top + k) % count]);
        }
      }
      mesher_.add_linking_band(sides);
    }
  }

  // Sizes are wanted in 3D. In uv they are scaled by the local length ratio of the cap's
  // parameterization, 1 / sqrt(|phi_u x phi_v|) by finite differences (isotropic: the ratio of
  // areas), kept within 1/4 and 4 times `mean_ratio`, the ratio of the loops' lengths; where phi
  // is not defined (outside the domain) that mean ratio is used.
  double size_in_uv(const Point_2& p, double mean_ratio, double step) const
  {
    const Patch_surface& cap = *source_cap_;
    const std::optional<Point_3> x = cap.point_if_in_domain(p);
    if(!x) return h_ * mean_ratio;
    double ratio = mean_ratio;
    for(double sign : {1., -1.})
    {
      const std::optional<Point_3> xu = cap.point_if_in_domain(Point_2(p.x() + sign * step, p.y()));
      const std::optional<Point_3> xv = cap.point_if_in_domain(Point_2(p.x(), p.y() + sign * step));
      if(!xu || !xv) continue;
      const double area = std::sqrt(CGAL::to_double(CGAL::cross_product(*xu - *x, *xv - *x).squared_length())) / (step * step);
      if(area > 0) ratio = std::min(4 * mean_ratio, std::max(0.25 * mean_ratio, 1 / std::sqrt(area)));
      break;
    }
    return (cap_size_field_ ? *cap_size_field_ : size_field_)(*x) * ratio;
  }

  // Step 1: the source cap's quadrilaterals in its parameter space, and their quality.
  void mesh_source_cap()
  {
    double uv_length = 0, length_3 = 0;
    for(const auto& loop : source_cap_->border_loops())
      for(std::size_t i = 0; i < loop.vertices.size(); ++i)
      {
        const std::size_t j = (i + 1) % loop.vertices.size();
        uv_length += std::sqrt(CGAL::to_double(CGAL::squared_distance(loop.uv[i], loop.uv[j])));
        length_3 += std::sqrt(CGAL::to_double(CGAL::squared_distance(solid_.point(loop.vertices[i]), solid_.point(loop.vertices[j]))));
      }
    const double mean_ratio = uv_length / length_3;
    double uv_extent = 0;
    const Point_2 first = source_loops_uv_[0][0];
    for(const auto& loop : source_loops_uv_)
      for(const Point_2& p : loop)
        uv_extent = std::max(uv_extent, std::max(std::abs(CGAL::to_double(p.x() - first.x())),
                                                 std::abs(CGAL::to_double(p.y() - first.y()))));
    const double step = 1e-5 * uv_extent;
    // Each boundary node gets one quad or two to suit both caps (a square's corner swept to a circle).
    const Paired_boundary_angles target_angles{interior_angles_of_uv_loops(target_loops_uv_)};
    const auto size_at = [&](const Point_2& p) { return size_in_uv(p, mean_ratio, step); };
    given_node_of_source_node_.clear();
    given_node_of_target_node_.clear();
    bring_given_target_meshes_to_source();
    if(source_given_.empty())
    {
      make_quad_mesh_of_uv_domain(source_mesh_, source_loops_uv_, size_at, *source_cap_, target_angles);
      keep_grid_of_rectangular_cap_if_better(target_angles);
    }
    else
      mesh_source_cap_around_given_meshes(size_at, target_angles);
    given_node_of_source_node_.resize(source_mesh_.number_of_vertices(), {std::size_t(-1), std::size_t(-1)});
    given_node_of_target_node_.resize(source_mesh_.number_of_vertices(), {std::size_t(-1), std::size_t(-1)});
    match_source_cap_to_given_target_cap();
    report_.source_quads = source_mesh_.number_of_faces();
    std::tie(report_.source_cap_min_scaled_jacobian, report_.source_cap_mean_scaled_jacobian) = scaled_jacobians_of(source_mesh_);
  }

  // The minimum and the mean scaled Jacobian of a quadrilateral mesh.
  static std::pair<double, double> scaled_jacobians_of(const Mesh& quads)
  {
    double worst = 1, sum = 0;
    for(auto f : quads.faces())
    {
      std::array<Point_3, 4> corners;
      std::size_t i = 0;
      for(auto v : vertices_around_face(quads.halfedge(f), quads)) corners[i++ % 4] = quads.point(v);
      const double j = quadrilateral_scaled_jacobian(corners);
      worst = std::min(worst, j);
      sum += j;
    }
    return {worst, quads.number_of_faces() > 0 ? sum / double(quads.number_of_faces()) : 0.};
  }

  // A cap bounded by the bottoms of four mappable faces with as many intervals on opposite sides
  // is meshed as a grid too (Rectangular_cap_grid.h), kept when it is better (a higher minimum,
  // or as high and a mean at least as high), and when
  // its single quadrilateral at each corner and two elsewhere suit the target cap's angles as
  // the cap mesher's choice would (prefers_two_quads(): a square swept to a circle keeps the
  // cap mesher's mesh, whose corners take two quadrilaterals each).
  void keep_grid_of_rectangular_cap_if_better(const Paired_boundary_angles& target_angles)
  {
    if(curves_.size() != 1 || curves_[0].size() != 4 || curves_[0][0].annular || ring_strip_band_) return;
    const std::vector<std::size_t>& counts = counts_[0];
    if(counts[0] != counts[2] || counts[1] != counts[3]) return;
    const std::array<std::size_t, 4> corners{0, counts[0], counts[0] + counts[1], 2 * counts[0] + counts[1]};
    const std::vector<double> own = interior_angles_of_uv_loops(source_loops_uv_).front();
    const std::vector<double>& paired = target_angles.angles.front();
    for(std::size_t j = 0; j < own.size(); ++j)
    {
      const bool corner = std::find(corners.begin(), corners.end(), j) != corners.end();
      if(uv_quad::prefers_two_quads(own[j], paired[j]) == corner) return;
    }
    Mesh grid;
    if(!make_grid_of_uv_rectangle(grid, source_loops_uv_.front(), corners, *source_cap_)) return;
    const std::pair<double, double> grid_figures = scaled_jacobians_of(grid), own_figures = scaled_jacobians_of(source_mesh_);
    if(grid_figures.first > own_figures.first + 1e-9 ||
       (grid_figures.first > own_figures.first - 1e-9 && grid_figures.second >= own_figures.second))
      source_mesh_ = std::move(grid);
  }

  static double signed_area(const std::vector<Point_2>& loop)
  {
    double a = 0;
    for(std::size_t i = 0; i < loop.size(); ++i)
    {
      const Point_2& p = loop[i];
      const Point_2& q = loop[(i + 1) % loop.size()];
      a += CGAL::to_double(p.x() * q.y() - q.x() * p.y());
    }
    return 0.5 * a;
  }

  // One row of quads between the two loops of a narrow ring with as many nodes each
  // (choose_ring_strip()): node i of the outer loop joined to the inner node nearest in turn,
  // the shift that makes the pairs closest in uv. The vertices are the loops' nodes in order,
  // as make_quad_mesh_of_uv_domain() numbers them.
  Quad_mesh_of_uv_domain_report mesh_ring_strip(const std::vector<std::vector<Point_2>>& loops)
  {
    CGAL_assertion(loops.size() == 2 && loops[0].size() == loops[1].size());
    const std::size_t n = loops[0].size();
    auto uv = source_mesh_.template add_property_map<Vertex_index, Point_2>("v:uv", Point_2(0, 0)).first;
    Quad_mesh_of_uv_domain_report report;
    for(const auto& loop : loops)
    {
      report.loop_first_vertex.push_back(source_mesh_.number_of_vertices());
      for(const Point_2& p : loop) uv[source_mesh_.add_vertex(source_cap_->point(p))] = p;
    }
    const bool same_turn = (signed_area(loops[0]) > 0) == (signed_area(loops[1]) > 0);
    const auto inner = [&](std::size_t i, std::size_t shift) { return same_turn ? (i + shift) % n : (shift + n - i % n) % n; };
    std::size_t best_shift = 0;
    double best = HUGE_VAL;
    for(std::size_t shift = 0; shift < n; ++shift)
    {
      double sum = 0;
      for(std::size_t i = 0; i < n; ++i) sum += CGAL::to_double(CGAL::squared_distance(loops[0][i], loops[1][inner(i, shift)]));
      if(sum < best) { best = sum; best_shift = shift; }
    }
    const auto outer_vertex = [&](std::size_t i) { return Vertex_index(i % n); };
    const auto inner_vertex = [&](std::size_t i) { return Vertex_index(n + inner(i, best_shift)); };
    for(std::size_t i = 0; i < n; ++i)
    {
      std::array<Vertex_index, 4> q{outer_vertex(i), outer_vertex(i + 1), inner_vertex(i + 1), inner_vertex(i)};
      const std::array<Point_2, 4> corners{uv[q[0]], uv[q[1]], uv[q[2]], uv[q[3]]};
      if(uv_area(corners) < 0) std::swap(q[1], q[3]);
      if(source_mesh_.add_face(q[0], q[1], q[2], q[3]) == Mesh::null_face())
        throw given_mesh_error("leave a ring whose quads could not be joined");
    }
    report.number_of_quads = n;
    return report;
  }

  static double uv_area(const std::array<Point_2, 4>& q)
  {
    const double ax = CGAL::to_double(q[2].x() - q[0].x()), ay = CGAL::to_double(q[2].y() - q[0].y());
    const double bx = CGAL::to_double(q[3].x() - q[1].x()), by = CGAL::to_double(q[3].y() - q[1].y());
    return 0.5 * (ax * by - ay * bx);
  }

  // Step 1 in an assembly: the given meshes as they are, and the rest of the cap (bounded by
  // the loops that carry no given node and by the imprints' loops) meshed around them, its
  // nodes on the imprints being the given ones.
  template <class SizeAt>
  void mesh_source_cap_around_given_meshes(const SizeAt& size_at, const Paired_boundary_angles& target_angles)
  {
    const auto& given = source_given_;
    const std::size_t own_meshes = settings_.given_source_meshes.size(); // the others come from the target
    std::vector<std::vector<Point_2>> given_uv(given.size());
    for(std::size_t g = 0; g < own_meshes; ++g)
      for(const Point_3& p : given[g].points) given_uv[g].push_back(uv_of_given_node(*source_cap_, p, given_mesh_error));
    for(std::size_t g = own_meshes; g < given.size(); ++g) given_uv[g] = target_meshes_source_uv_[g - own_meshes];
    std::vector<Given_loop> imprints = imprint_loops_;
    imprints.insert(imprints.end(), target_imprint_loops_.begin(), target_imprint_loops_.end());
    // The loops that bound the rest of the cap, and the given node (mesh, node) that each of
    // their nodes is, or (-1, -1) for a node of the cap's own.
    std::vector<std::vector<Point_2>> loops;
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> loop_nodes;
    Paired_boundary_angles paired;
    if(partial_given_)
    {
      rest_loops_of_partly_given_cap(given_uv, imprints, loops, loop_nodes);
      paired.angles = interior_angles_of_uv_loops(loops);
    }
    else
    {
      for(std::size_t b = 0; b < curves_.size(); ++b)
        if(!given_bottoms_[b].front())
        {
          loops.push_back(source_loops_uv_[b]);
          loop_nodes.emplace_back(loops.back().size(), std::make_pair(std::size_t(-1), std::size_t(-1)));
          paired.angles.push_back(target_angles.angles[b]);
        }
      const std::size_t band_loops = loops.size();
      if(imprints.empty() && band_loops > 0 && band_loops < curves_.size())
        throw given_mesh_error("cover some of the cap's boundary loops and leave others: they would cover a hole of the cap");
      append_given_loops(imprints, given_uv, loops, loop_nodes);
      if(!imprints.empty())
      {
        const std::vector<std::vector<double>> own = interior_angles_of_uv_loops(loops);
        paired.angles.insert(paired.angles.end(), own.begin() + band_loops, own.end());
      }
    }
    source_mesh_ = Mesh();
    Quad_mesh_of_uv_domain_report rest;
    if(ring_strip_band_) rest = mesh_ring_strip(loops);
    else if(partial_given_ && !loops.empty()) rest = mesh_pieces_of_rest(loops, size_at, paired);
    else if(!loops.empty()) rest = make_quad_mesh_of_uv_domain(source_mesh_, loops, size_at, *source_cap_, paired);
    auto uv = source_mesh_.template add_property_map<Vertex_index, Point_2>("v:uv", Point_2(0, 0)).first;
    given_node_of_source_node_.assign(source_mesh_.number_of_vertices(), {std::size_t(-1), std::size_t(-1)});
    std::vector<std::vector<Vertex_index>> vertex_of(given.size());
    for(std::size_t g = 0; g < given.size(); ++g) vertex_of[g].assign(given[g].points.size(), Mesh::null_vertex());
    for(std::size_t k = 0; k < loops.size(); ++k)
      for(std::size_t i = 0; i < loop_nodes[k].size(); ++i)
      {
        const auto [mesh, node] = loop_nodes[k][i];
        if(mesh == std::size_t(-1)) continue;
        const Vertex_index v(Vertex_index(rest.loop_first_vertex[k] + i));
        vertex_of[mesh][node] = v;
        source_mesh_.point(v) = given[mesh].points[node];
        given_node_of_source_node_[std::size_t(v)] = {mesh, node};
      }
    // The given quads turn the way the cap's own do (counterclockwise in uv when there are none).
    double own_sign = 1;
    for(auto f : source_mesh_.faces())
    {
      std::array<Point_2, 4> q;
      std::size_t i = 0;
      for(auto v : vertices_around_face(source_mesh_.halfedge(f), source_mesh_)) q[i++ % 4] = uv[v];
      own_sign = uv_area(q) < 0 ? -1 : 1;
      break;
    }
    for(std::size_t g = 0; g < given.size(); ++g)
    {
      for(std::size_t j = 0; j < given[g].points.size(); ++j)
        if(vertex_of[g][j] == Mesh::null_vertex())
        {
          vertex_of[g][j] = source_mesh_.add_vertex(given[g].points[j]);
          uv[vertex_of[g][j]] = given_uv[g][j];
          given_node_of_source_node_.emplace_back(g, j);
        }
      for(std::array<std::size_t, 4> quad : given[g].quads)
      {
        const std::array<Point_2, 4> q{given_uv[g][quad[0]], given_uv[g][quad[1]], given_uv[g][quad[2]], given_uv[g][quad[3]]};
        if(uv_area(q) * own_sign < 0) std::swap(quad[1], quad[3]);
        if(source_mesh_.add_face(vertex_of[g][quad[0]], vertex_of[g][quad[1]], vertex_of[g][quad[2]], vertex_of[g][quad[3]]) ==
           Mesh::null_face())
          throw given_mesh_error("overlap the cap's other quadrilaterals");
      }
    }
    // The quads must cover the cap: shared faces that overlap, or that are not where the cap
    // is, show here.
    double area = 0;
    for(auto f : source_mesh_.faces())
    {
      std::array<Eigen::Vector3d, 4> x;
      std::size_t i = 0;
      for(auto v : vertices_around_face(source_mesh_.halfedge(f), source_mesh_)) x[i++ % 4] = to_vector(source_mesh_.point(v));
      area += 0.5 * (x[2] - x[0]).cross(x[3] - x[1]).norm();
    }
    const double cap_area = topology_->patches.patches[topology_->source_patch].area;
    if(std::abs(area - cap_area) > 0.02 * cap_area)
    {
      std::ostringstream msg;
      msg << "and the cap's own cover " << area / cap_area << " of the cap's area (they overlap or leave a gap)";
      throw given_mesh_error(msg.str());
    }
    // The nodes brought from the target are this sweep's own on the source cap; their images on
    // the target are the neighbours' nodes.
    given_node_of_target_node_.assign(given_node_of_source_node_.size(), {std::size_t(-1), std::size_t(-1)});
    for(std::size_t v = 0; v < given_node_of_source_node_.size(); ++v)
    {
      auto& at = given_node_of_source_node_[v];
      if(at.first == std::size_t(-1) || at.first < own_meshes) continue;
      given_node_of_target_node_[v] = {at.first - own_meshes, at.second};
      at = {std::size_t(-1), std::size_t(-1)};
    }
  }

  // The rest of a cap that given meshes cover in part, reaching its border (two pillars' tops
  // under a beam): it is bounded by the cap's boundary edges that no given mesh runs along and by
  // the given meshes' border edges that do not run along the cap's boundary, chained into loops
  // (in any direction: the cap mesher orients them); the images of the target's given meshes
  // are holes of it. It must be one region: the largest loop holds the others.
  void rest_loops_of_partly_given_cap(const std::vector<std::vector<Point_2>>& given_uv, const std::vector<Given_loop>& images,
                                      std::vector<std::vector<Point_2>>& loops,
                                      std::vector<std::vector<std::pair<std::size_t, std::size_t>>>& loop_nodes) const
  {
    typedef std::pair<std::size_t, std::size_t> Node; // (given mesh, node), or (own_base + band, index on its loop)
    const std::size_t own_base = std::size_t(-1) / 2;
    const auto node_of = [&](std::size_t b, std::size_t i) {
      const Node& given = source_loop_given_nodes_[b][i];
      return given.first != std::size_t(-1) ? given : Node(own_base + b, i);
    };
    const auto uv_of = [&](const Node& n) {
      return n.first < own_base ? given_uv[n.first][n.second] : source_loops_uv_[n.first - own_base][n.second];
    };
    std::map<Node, std::vector<Node>> neighbours;
    const auto add_edge = [&](const Node& a, const Node& c) {
      neighbours[a].push_back(c);
      neighbours[c].push_back(a);
    };
    std::set<std::array<std::size_t, 3>> along_border;
    for(std::size_t b = 0; b < source_loops_uv_.size(); ++b)
      for(std::size_t i = 0; i < source_loops_uv_[b].size(); ++i)
      {
        const Node a = node_of(b, i), c = node_of(b, (i + 1) % source_loops_uv_[b].size());
        if(a.first < own_base && a.first == c.first && given_border_edges_.count(border_edge_key(a.first, a.second, c.second)))
          along_border.insert(border_edge_key(a.first, a.second, c.second));
        else
          add_edge(a, c);
      }
    for(const std::array<std::size_t, 3>& e : given_border_edges_)
      if(!along_border.count(e)) add_edge(Node(e[0], e[1]), Node(e[0], e[2]));
    for(const auto& entry : neighbours)
      if(entry.second.size() != 2)
        throw given_mesh_error("meet the cap's border, or each other, at single nodes (not supported yet)");
    std::set<Node> visited;
    for(const auto& entry : neighbours)
    {
      if(visited.count(entry.first)) continue;
      loops.emplace_back();
      loop_nodes.emplace_back();
      Node previous = entry.first, at = entry.first;
      do
      {
        visited.insert(at);
        loops.back().push_back(uv_of(at));
        loop_nodes.back().push_back(at.first < own_base ? at : Node(std::size_t(-1), std::size_t(-1)));
        const std::vector<Node>& next = neighbours.at(at);
        const Node step = (loops.back().size() > 1 && next[0] == previous) ? next[1] : next[0];
        previous = at;
        at = step;
      } while(at != entry.first);
    }
    append_given_loops(images, given_uv, loops, loop_nodes);
  }

  // Appends given meshes' border loops inside the cap (imprints, or the images of the target's
  // given meshes) to the loops of the cap's rest, their nodes being the given ones.
  static void append_given_loops(const std::vector<Given_loop>& given_loops, const std::vector<std::vector<Point_2>>& given_uv,
                                 std::vector<std::vector<Point_2>>& loops,
                                 std::vector<std::vector<std::pair<std::size_t, std::size_t>>>& loop_nodes)
  {
    for(const Given_loop& loop : given_loops)
    {
      loops.emplace_back();
      loop_nodes.emplace_back();
      for(std::size_t node : loop.nodes)
      {
        loops.back().push_back(given_uv[loop.mesh][node]);
        loop_nodes.back().emplace_back(loop.mesh, node);
      }
    }
  }

  // The pieces of the rest of a cap (a pillar under the middle of a beam leaves two): each outer
  // loop (inside no other) with the loops that lie inside it and in no smaller outer loop.
  static std::vector<std::vector<std::size_t>> pieces_of_rest(const std::vector<std::vector<Point_2>>& loops)
  {
    std::vector<std::size_t> outers;
    for(std::size_t k = 0; k < loops.size(); ++k)
    {
      bool inside_another = false;
      for(std::size_t l = 0; l < loops.size() && !inside_another; ++l)
        inside_another = l != k && is_inside_uv_loop(loops[k].front(), loops[l]);
      if(!inside_another) outers.push_back(k);
    }
    std::vector<std::vector<std::size_t>> pieces;
    for(std::size_t k : outers) pieces.push_back({k});
    for(std::size_t k = 0; k < loops.size(); ++k)
    {
      if(std::count(outers.begin(), outers.end(), k)) continue;
      std::size_t best = outers.size();
      for(std::size_t o = 0; o < outers.size(); ++o)
        if(is_inside_uv_loop(loops[k].front(), loops[outers[o]]) &&
           (best == outers.size() || std::abs(signed_area(loops[outers[o]])) < std::abs(signed_area(loops[outers[best]]))))
          best = o;
      if(best == outers.size()) throw given_mesh_error("leave loops of the cap's rest inside each other (not supported)");
      pieces[best].push_back(k);
    }
    return pieces;
  }

  // The cap mesher on each piece of the rest, into the source mesh; the report's loop k is loop k
  // of `loops`.
  template <class SizeAt>
  Quad_mesh_of_uv_domain_report mesh_pieces_of_rest(const std::vector<std::vector<Point_2>>& loops, const SizeAt& size_at,
                                                    const Paired_boundary_angles& paired)
  {
    const std::vector<std::vector<std::size_t>> pieces = pieces_of_rest(loops);
    if(pieces.size() == 1 && pieces.front().size() == loops.size() && pieces.front().front() == 0)
      return make_quad_mesh_of_uv_domain(source_mesh_, loops, size_at, *source_cap_, paired);
    Quad_mesh_of_uv_domain_report all;
    all.loop_first_vertex.assign(loops.size(), 0);
    auto uv = source_mesh_.template add_property_map<Vertex_index, Point_2>("v:uv", Point_2(0, 0)).first;
    for(const std::vector<std::size_t>& piece : pieces)
    {
      std::vector<std::vector<Point_2>> piece_loops;
      Paired_boundary_angles piece_paired;
      for(std::size_t k : piece)
      {
        piece_loops.push_back(loops[k]);
        piece_paired.angles.push_back(paired.angles[k]);
      }
      Mesh part;
      const Quad_mesh_of_uv_domain_report r = make_quad_mesh_of_uv_domain(part, piece_loops, size_at, *source_cap_, piece_paired);
      const auto part_uv = part.template property_map<Vertex_index, Point_2>("v:uv").first;
      const std::size_t offset = source_mesh_.number_of_vertices();
      for(Vertex_index v : part.vertices()) uv[source_mesh_.add_vertex(part.point(v))] = part_uv[v];
      for(auto f : part.faces())
      {
        std::vector<Vertex_index> corners;
        for(Vertex_index v : vertices_around_face(part.halfedge(f), part)) corners.push_back(Vertex_index(offset + std::size_t(v)));
        if(source_mesh_.add_face(corners) == Mesh::null_face()) throw given_mesh_error("leave pieces whose quads could not be joined");
      }
      for(std::size_t i = 0; i < piece.size(); ++i) all.loop_first_vertex[piece[i]] = offset + r.loop_first_vertex[i];
      all.number_of_quads += r.number_of_quads;
    }
    return all;
  }

  static std::array<std::size_t, 3> border_edge_key(std::size_t mesh, std::size_t a, std::size_t b)
  {
    return {mesh, (std::min)(a, b), (std::max)(a, b)};
  }

  // The parameter of a given node on a cap; a node that is not on it is refused with `error`.
  template <class MakeError>
  Point_2 uv_of_given_node(const Patch_surface& cap, const Point_3& p, const MakeError& error) const
  {
    const auto at = uv_of_point_on_patch(cap, p);
    if(at.second > 1e-6 * solid_diagonal())
    {
      std::ostringstream msg;
      msg << "do not lie on it (a node is " << at.second / solid_diagonal() << " of the part's diagonal away)";
      throw error(msg.str());
    }
    return at.first;
  }

  static Sweep_error given_target_cap_error(const std::string& what)
  {
    return Sweep_error(Error_code::ASSEMBLY_MISMATCH, "the neighbour's quadrilaterals on the whole target cap " + what);
  }

  // The index of the whole given target cap among the given target meshes, in
  // given_node_of_target_node() (after those inside the target cap, of which it has none).
  std::size_t whole_target_cap_mesh() const { return settings_.given_target_meshes.size(); }

  // A target cap given whole: its border nodes on the linking faces' top curves, which then keep
  // them (mappable_side()), as the bottoms keep a neighbour's nodes on the source cap; the
  // intervals along each face follow (choose_interval_counts()).
  void match_given_target_cap_border()
  {
    given_tops_.assign(curves_.size(), {});
    given_top_nodes_.assign(curves_.size(), {});
    for(std::size_t b = 0; b < curves_.size(); ++b)
    {
      given_tops_[b].assign(curves_[b].size(), std::nullopt);
      given_top_nodes_[b].assign(curves_[b].size(), {});
    }
    given_target_cap_uv_.clear();
    if(!settings_.given_target_cap) return;
    const Given_cap_mesh<Point_3>& given = *settings_.given_target_cap;
    if(!settings_.given_target_meshes.empty())
      throw given_target_cap_error("come with other neighbours' quadrilaterals inside it: not supported");
    const std::vector<std::vector<std::size_t>> loops = border_loops_of_quads(given.quads);
    if(loops.empty()) throw given_target_cap_error("have no simple border");
    if(loops.size() != curves_.size())
      throw given_target_cap_error("have " + std::to_string(loops.size()) + " border loops where the target cap has " +
                                   std::to_string(curves_.size()));
    for(const Point_3& p : given.points) given_target_cap_uv_.push_back(uv_of_given_node(*target_cap_, p, given_target_cap_error));
    const double tolerance = 1e-7 * solid_diagonal();
    std::vector<std::vector<std::vector<Eigen::Vector3d>>> top(curves_.size());
    std::vector<std::vector<std::vector<double>>> length(curves_.size());
    std::vector<std::vector<std::vector<Given_node_on_curve>>> on_top(curves_.size());
    for(std::size_t b = 0; b < curves_.size(); ++b)
      for(const Face_curves& c : curves_[b])
      {
        top[b].push_back(polyline_of(solid_, c.top));
        length[b].push_back(cumulative_arc_lengths(top[b].back()));
        on_top[b].emplace_back();
      }
    for(const std::vector<std::size_t>& loop : loops)
      for(std::size_t node : loop)
      {
        const Eigen::Vector3d p = to_vector(given.points[node]);
        bool found = false;
        for(std::size_t b = 0; b < curves_.size(); ++b)
          for(std::size_t q = 0; q < curves_[b].size(); ++q)
          {
            const auto at = nearest_position_on_polyline(top[b][q], p);
            if(at.second > tolerance) continue;
            on_top[b][q].push_back({arc_length_at(length[b][q], at.first), at.first, 0, node});
            found = true;
          }
        if(!found) throw given_target_cap_error("have a border node off the target cap's border (they are not the whole cap)");
      }
    for(std::size_t b = 0; b < curves_.size(); ++b)
      for(std::size_t q = 0; q < curves_[b].size(); ++q)
      {
        std::vector<Given_node_on_curve>& nodes = on_top[b][q];
        given_tops_[b][q] = ordered_given_nodes_on_curve(nodes, length[b][q].back(), top[b][q].size() - 1, curves_[b][q].annular,
                                                         mappable_patch(b, q), tolerance, "the target cap", given_target_cap_error);
        std::vector<std::size_t> ids;
        for(const Given_node_on_curve& n : nodes) ids.push_back(n.node);
        if(curves_[b][q].annular) ids.push_back(ids.front());
        given_top_nodes_[b][q] = ids;
      }
  }

  // The source cap's mesh against the neighbour's on the target cap: each border node's
  // counterpart is the given node at its linking column's top, the rest follows from the
  // quadrilaterals (match_quad_meshes()); the projection then keeps every inner node at its
  // counterpart (project_and_sweep()).
  void match_source_cap_to_given_target_cap()
  {
    if(!settings_.given_target_cap) return;
    const Given_cap_mesh<Point_3>& given = *settings_.given_target_cap;
    const std::vector<std::vector<std::size_t>> vertex_of = source_vertices_of_loop_nodes(given_target_cap_error);
    std::vector<std::pair<std::size_t, std::size_t>> seeds;
    for(std::size_t b = 0; b < source_loops_uv_.size(); ++b)
    {
      CGAL_assertion(target_loop_given_nodes_[b].size() == source_loops_uv_[b].size());
      for(std::size_t j = 0; j < source_loops_uv_[b].size(); ++j) seeds.emplace_back(vertex_of[b][j], target_loop_given_nodes_[b][j]);
    }
    std::vector<std::array<std::size_t, 4>> quads;
    for(auto f : source_mesh_.faces())
    {
      std::array<std::size_t, 4> q;
      std::size_t i = 0;
      for(auto v : vertices_around_face(source_mesh_.halfedge(f), source_mesh_)) q[i++ % 4] = std::size_t(v);
      quads.push_back(q);
    }
    const Quad_mesh_isomorphism match =
      match_quad_meshes(quads, source_mesh_.number_of_vertices(), given.quads, given.points.size(), seeds);
    if(!match.found())
      throw given_target_cap_error("are not the source cap's mesh: they have " + match.failure +
                                   " (the neighbours on the two caps meshed them differently)");
    for(std::size_t v = 0; v < match.image.size(); ++v) given_node_of_target_node_[v] = {whole_target_cap_mesh(), match.image[v]};
  }

  // The source cap mesh's vertex that each loop node is (by band, node), found by position among
  // its border vertices: the cap mesher numbers them its own way, and given meshes bring theirs.
  template <class MakeError>
  std::vector<std::vector<std::size_t>> source_vertices_of_loop_nodes(const MakeError& error) const
  {
    std::vector<std::pair<double, std::size_t>> border; // by x
    for(Vertex_index v : source_mesh_.vertices())
      if(source_mesh_.is_border(v, false)) border.emplace_back(CGAL::to_double(source_mesh_.point(v).x()), std::size_t(v));
    std::sort(border.begin(), border.end());
    const double tolerance = 1e-6 * solid_diagonal();
    std::vector<std::vector<std::size_t>> vertex_of(source_loops_uv_.size());
    for(std::size_t b = 0; b < source_loops_uv_.size(); ++b)
      for(const Point_2& uv : source_loops_uv_[b])
      {
        const Point_3 p = source_cap_->point(uv);
        const double x = CGAL::to_double(p.x());
        auto it = std::lower_bound(border.begin(), border.end(), std::make_pair(x - tolerance, std::size_t(0)));
        for(; it != border.end() && it->first <= x + tolerance; ++it)
          if(CGAL::to_double(CGAL::squared_distance(source_mesh_.point(Vertex_index(typename Mesh::size_type(it->second))), p)) <=
             tolerance * tolerance)
            break;
        if(it == border.end() || it->first > x + tolerance)
          throw error("cannot be matched: a node of the source cap's border is not in its mesh");
        vertex_of[b].push_back(it->second);
      }
    return vertex_of;
  }

  static Sweep_error given_side_error(const std::string& what)
  {
    return Sweep_error(Error_code::ASSEMBLY_MISMATCH, "the neighbour's quadrilaterals on a linking side " + what);
  }

  // Neighbours' meshes on whole linking faces: each a structured grid whose rows are this
  // sweep's layers and whose columns are the face's intervals along the caps; its border columns
  // are the nodes of the linking edges, for the faces beside it too (linking_edge()), and its
  // bottom and top rows the face's nodes on the caps' borders.
  void match_given_side_meshes()
  {
    given_sides_.clear();
    given_linking_edges_.clear();
    given_side_of_face_.assign(curves_.size(), {});
    for(std::size_t b = 0; b < curves_.size(); ++b) given_side_of_face_[b].assign(curves_[b].size(), std::nullopt);
    const auto& given = settings_.given_side_meshes;
    if(given.empty()) return;
    if(partial_given_)
      throw given_side_error("come with a neighbour's mesh on part of the source cap's border: not supported yet");
    std::vector<std::vector<Face_polylines>> faces(curves_.size());
    for(std::size_t b = 0; b < curves_.size(); ++b)
      for(std::size_t q = 0; q < curves_[b].size(); ++q)
      {
        const Face_curves& c = curves_[b][q];
        faces[b].push_back({polyline_of(solid_, c.bottom), polyline_of(solid_, c.top), polyline_of(solid_, c.left),
                            polyline_of(solid_, c.right), c.annular, mappable_patch(b, q)});
      }
    const double tolerance = 1e-7 * solid_diagonal();
    for(std::size_t g = 0; g < given.size(); ++g)
    {
      Given_side_on_face side = find_given_side_face(given[g], g, faces, tolerance, given_side_error);
      const std::size_t b = side.band, q = side.face;
      const std::string face = "linking face " + std::to_string(mappable_patch(b, q));
      if(given_side_of_face_[b][q]) throw given_side_error("of two neighbours lie on one " + face);
      if(!given_sides_.empty() && given_sides_.front().grid.rows != side.grid.rows)
        throw given_side_error("have " + std::to_string(side.grid.rows) + " rows across the sweep on " + face + " and " +
                               std::to_string(given_sides_.front().grid.rows) + " on linking face " +
                               std::to_string(mappable_patch(given_sides_.front().band, given_sides_.front().face)) +
                               ": the neighbours swept different layers (an interval assignment over the assembly is not written yet)");
      for(const bool top : {false, true})
      {
        const auto& cap_nodes = top ? given_tops_[b][q] : given_bottoms_[b][q];
        if(cap_nodes && cap_nodes->size() != side.grid.columns + 1)
          throw given_side_error("have " + std::to_string(side.grid.columns) + " intervals along " + face + ", where the " +
                                 (top ? "target" : "source") + " cap's neighbour has " + std::to_string(cap_nodes->size() - 1));
      }
      given_linking_edges_[{curves_[b][q].left.front(), curves_[b][q].left.back()}] = side.left;
      given_linking_edges_[{curves_[b][q].right.front(), curves_[b][q].right.back()}] = side.right;
      given_side_of_face_[b][q] = given_sides_.size();
      given_sides_.push_back(std::move(side));
    }
  }

  // A band whose given sides leave its loop odd gets one more interval on its longest face that
  // carries no given node (a quadrilateral mesh of the cap needs an even boundary).
  void make_loop_even_beside_given_sides(std::size_t b, const std::vector<double>& lengths, std::vector<std::size_t>& counts) const
  {
    std::size_t total = 0;
    for(std::size_t c : counts) total += c;
    if(total % 2 == 0) return;
    std::optional<std::size_t> longest;
    for(std::size_t q = 0; q < counts.size(); ++q)
      if(!given_bottoms_[b][q] && !given_tops_[b][q] && !given_side_of_face_[b][q] &&
         (!longest || lengths[q] / double(counts[q]) > lengths[*longest] / double(counts[*longest])))
        longest = q;
    if(!longest)
      throw given_side_error("leave " + std::to_string(total) + " intervals round a boundary loop of the caps, an odd number, "
                             "and no face of it is free to take one more");
    ++counts[*longest];
  }

  static Sweep_error given_target_mesh_error(const std::string& what)
  {
    return Sweep_error(Error_code::ASSEMBLY_MISMATCH, "the neighbour's quadrilaterals on the target cap " + what);
  }

  // A neighbour's mesh inside the target cap is brought to the source cap through the inverse of
  // the map of eq. 14, fitted as the mesher fits it (on the caps' boundary nodes), and the source
  // cap is meshed around that image as around an imprint of its own: the projection of eq. 14
  // then takes the image back onto the neighbour's mesh, whose nodes the target cap keeps exactly
  // (Sweep_mesher_3::fix_target_node()). An affine image of the neighbour's quads is as good as
  // they are wherever eq. 14 fits the caps well (an extruded or tapered arm).
  void bring_given_target_meshes_to_source()
  {
    source_given_ = settings_.given_source_meshes;
    cap_size_field_.reset();
    target_imprint_loops_.clear();
    target_meshes_source_uv_.clear();
    target_meshes_target_uv_.clear();
    const auto& given = settings_.given_target_meshes;
    if(given.empty()) return;
    if(ring_strip_band_) throw given_target_mesh_error("fall into the narrow ring around the source cap's imprint");
    std::vector<Eigen::Vector2d> source_uv, target_uv;
    for(std::size_t l = 0; l < source_loops_uv_.size(); ++l)
      for(std::size_t j = 0; j < source_loops_uv_[l].size(); ++j)
      {
        source_uv.push_back(to_eigen_2(source_loops_uv_[l][j]));
        target_uv.push_back(to_eigen_2(target_loops_uv_[l][j]));
      }
    const Parametric_affine_map_2 psi = fit_parametric_affine_map(source_uv, target_uv); // eq. (14)
    const Eigen::Matrix2d inverse = psi.linear_part.inverse();
    const double tolerance = 1e-6 * solid_diagonal();
    std::vector<std::vector<Eigen::Vector3d>> target_border;
    for(const auto& band : curves_)
      for(const Face_curves& c : band) target_border.push_back(polyline_of(solid_, c.top));
    std::vector<std::vector<Point_2>> other_loops = source_loops_uv_; // what the images must not cross
    for(const Given_loop& imprint : imprint_loops_)
    {
      other_loops.emplace_back();
      for(std::size_t node : imprint.nodes)
        other_loops.back().push_back(uv_of_point_on_patch(*source_cap_, settings_.given_source_meshes[imprint.mesh].points[node]).first);
    }
    for(std::size_t g = 0; g < given.size(); ++g)
    {
      const std::vector<std::vector<std::size_t>> loops = border_loops_of_quads(given[g].quads);
      if(loops.empty()) throw given_target_mesh_error("have no simple border");
      Given_cap_mesh<Point_3> image;
      image.quads = given[g].quads;
      target_meshes_source_uv_.emplace_back();
      target_meshes_target_uv_.emplace_back();
      for(const Point_3& p : given[g].points)
      {
        const Point_2 target_uv_of_node = uv_of_given_node(*target_cap_, p, given_target_mesh_error);
        const Eigen::Vector2d back = inverse * (to_eigen_2(target_uv_of_node) - psi.target_centroid) + psi.source_centroid;
        const Point_2 su(back[0], back[1]);
        const std::optional<Point_3> x = source_cap_->point_if_in_domain(su);
        if(!x)
          throw given_target_mesh_error("come outside the source cap when brought there through the inverse of eq. 14 "
                                        "(the caps are too far from affine images of each other there)");
        image.points.push_back(*x);
        target_meshes_source_uv_.back().push_back(su);
        target_meshes_target_uv_.back().push_back(target_uv_of_node);
      }
      for(const std::vector<std::size_t>& loop : loops)
      {
        for(std::size_t node : loop)
          for(const auto& border : target_border)
            if(nearest_position_on_polyline(border, to_vector(given[g].points[node])).second < tolerance)
              throw given_target_mesh_error("reach the target cap's border (a neighbour's face there must be the whole "
                                            "target cap or inside it; not supported yet)");
        std::vector<Point_2> uv_loop;
        for(std::size_t node : loop) uv_loop.push_back(target_meshes_source_uv_.back()[node]);
        for(std::size_t k = 0; k < other_loops.size(); ++k)
        {
          // The image may lie inside a border loop of the cap (its outer one) but contain none.
          const bool border = k < source_loops_uv_.size();
          const bool overlap = uv_loops_cross(uv_loop, other_loops[k]) || is_inside_uv_loop(other_loops[k].front(), uv_loop) ||
                               (!border && is_inside_uv_loop(uv_loop.front(), other_loops[k]));
          if(!overlap) continue;
          throw given_target_mesh_error(border ? "cross or cover the source cap's border when brought there through the "
                                                 "inverse of eq. 14"
                                               : "overlap the neighbour's quadrilaterals on the source cap when brought there "
                                                 "through the inverse of eq. 14 (their imprints overlap across the sweep: "
                                                 "not supported yet)");
        }
        other_loops.push_back(uv_loop);
        target_imprint_loops_.push_back({source_given_.size(), loop});
      }
      source_given_.push_back(std::move(image));
    }
    // The cap grades from the images' edges, as from a neighbour's face on it.
    std::vector<Local_element_size<Point_3>> sizes = settings_.local_sizes;
    for(std::size_t g = settings_.given_source_meshes.size(); g < source_given_.size(); ++g)
      add_border_edge_sizes(source_given_[g], sizes);
    cap_size_field_.emplace(h_, sizes, settings_.size_grading);
  }

  // Steps 2 and 4: the paper's projection and inner layers, then the optimization.
  Hexahedral_mesh_3<Point_3> project_and_sweep()
  {
    mesher_.set_source_cap(source_mesh_);
    // A source cap shared with parts meshed before keeps their nodes: only a cap of its own
    // may have its inner nodes moved by the optimization.
    if(settings_.given_source_meshes.empty()) mesher_.set_source_cap_surface(*source_cap_);
    for(std::size_t v = 0; v < given_node_of_target_node_.size(); ++v)
    {
      const auto& at = given_node_of_target_node_[v];
      if(at.first == std::size_t(-1)) continue;
      if(at.first == whole_target_cap_mesh())
      {
        // The border nodes are the linking sides' tops, at the given nodes already.
        if(!source_mesh_.is_border(Vertex_index(typename Mesh::size_type(v)), false))
          mesher_.fix_target_node(v, given_target_cap_uv_[at.second], settings_.given_target_cap->points[at.second]);
        continue;
      }
      mesher_.fix_target_node(v, target_meshes_target_uv_[at.first][at.second], settings_.given_target_meshes[at.first].points[at.second]);
    }
    mesher_.set_target_cap(*target_cap_, target_loops_uv_);
    mesher_.set_target_smoothing(settings_.target_smoothing);
    mesher_.set_loop_misfit_correction(settings_.loop_misfit_correction);
    mesher_.set_mesh_optimization(settings_.optimization);
    if(Has_progress<Visitor>::value && !quiet_stages_)
      mesher_.set_layers_progress([this](double done) { report_progress(visitor_, "project and sweep", done); });
    Hexahedral_mesh_3<Point_3> hexahedra = mesher_.mesh_layers();
    report_.target_smoothing = mesher_.target_smoothing_report();
    report_.optimization = mesher_.optimization_report();
    std::ostringstream sweep_line;
    sweep_line << hexahedra.number_of_hexahedra() << " hexahedra";
    const Target_smoothing_report& smoothing = report_.target_smoothing;
    if(smoothing.smoothed)
      sweep_line << "; target cap smoothed (" << smoothing.folded_before << " folded quadrilaterals, "
                 << smoothing.outside_before << " nodes outside after the projection)";
    stage_done("project and sweep", sweep_line.str());
    return hexahedra;
  }

  const Mesh& solid_;
  const Solid_sweep_settings<Point_3>& settings_;
  Solid_sweep_report& report_;
  Visitor& visitor_;
  std::optional<Topology> topology_;
  mutable std::optional<std::optional<std::array<double, 3>>> parallel_caps_normal_; // computed once
  bool levels_by_height_ = false; // linking sides' levels spaced by height (parallel_caps_normal())
  std::optional<Patch_surface> source_cap_, target_cap_;
  std::vector<std::vector<Patch_surface>> face_surfaces_;
  std::vector<std::vector<Face_curves>> curves_;
  double h_ = 0;
  Element_size_field_3<Point_3> size_field_;
  std::optional<Element_size_field_3<Point_3>> cap_size_field_; // with the target's given meshes' images
  std::vector<std::vector<std::size_t>> counts_; // intervals of each face's cap sides, by band
  std::size_t m_ = 0;
  Band_correspondence correspondence_ = Band_correspondence::AFFINE_CAPS;
  bool other_correspondence_differs_ = false; // some annular band pairs its nodes otherwise closest in space
  bool quiet_stages_ = false;                 // the retry's stages are not reported to the visitor
  // Layers made and not kept (the other band pairing, the other level spacing), with their mesher
  // and report, best ranked first: optimized in turn when the kept ones' optimization falls short
  // (optimize()).
  struct Other_layers
  {
    Mesher mesher;
    Hexahedral_mesh_3<Point_3> mesh;
    Solid_sweep_report report;
    std::string what; // for the stage line: "the other band pairing (closest in space)"
  };
  std::vector<Other_layers> other_layers_;
  // At most this many of them are optimized: each optimization of poor layers can cost more than
  // a sweep.
  static constexpr std::size_t max_other_layers_optimized = 2;
  Mesher mesher_;
  std::vector<std::vector<Point_2>> source_loops_uv_, target_loops_uv_;
  Mesh source_mesh_;
  std::vector<std::vector<std::optional<std::vector<Polyline_position>>>> given_bottoms_; // by band and face
  // A target cap given whole: its nodes on each face's top curve, which node each is, and each
  // given node's target parameter.
  std::vector<std::vector<std::optional<std::vector<Polyline_position>>>> given_tops_;
  std::vector<std::vector<std::vector<std::size_t>>> given_top_nodes_;
  std::vector<std::vector<std::size_t>> target_loop_given_nodes_; // by band: the given node of each target loop node
  std::vector<Point_2> given_target_cap_uv_;
  std::vector<Given_loop> imprint_loops_;
  // Given meshes that reach part of the cap's border: their nodes on each face's bottom curve
  // (Given_node_on_curve), their border edges, and the given node of each bottom node and of
  // each source loop node ((-1, -1) for the sweep's own).
  bool partial_given_ = false;
  std::vector<std::vector<std::vector<Given_node_on_curve>>> partial_on_face_;
  std::set<std::array<std::size_t, 3>> given_border_edges_;
  std::vector<std::vector<std::vector<std::pair<std::size_t, std::size_t>>>> bottom_given_nodes_;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> source_loop_given_nodes_;
  std::optional<std::size_t> ring_strip_band_; // the band whose ring to the imprint is one row of quads
  // A thin ring's band whose nodes start facing the other band's first node, and its nodes
  // (equalize_thin_ring_counts()).
  std::optional<std::pair<std::size_t, std::vector<Polyline_position>>> thin_ring_bottom_;
  std::vector<std::pair<std::size_t, std::size_t>> given_node_of_source_node_, given_node_of_target_node_;
  // The neighbours' meshes on linking faces (match_given_side_meshes()), the one on each face,
  // and the nodes of their border columns on the linking edges (by the edge's end vertices).
  std::vector<Given_side_on_face> given_sides_;
  std::vector<std::vector<std::optional<std::size_t>>> given_side_of_face_;
  std::map<std::pair<Vertex_index, Vertex_index>, std::vector<Polyline_position>> given_linking_edges_;
  // The source cap's given meshes: the neighbours' on it, then the images of those on the target.
  std::vector<Given_cap_mesh<Point_3>> source_given_;
  std::vector<Given_loop> target_imprint_loops_; // the images' border loops, as imprints
  std::vector<std::vector<Point_2>> target_meshes_source_uv_, target_meshes_target_uv_; // by given target mesh
};

// Forwards `stop_requested()` but not the stages: a retry's stages are not reported.
template <class Visitor>
struct Quiet_visitor
{
  Visitor& visitor;
  void after_stage(const std::string&, const std::string&) {}
  bool stop_requested() const { return visitor.stop_requested(); }
};

// Hexahedra that fill much less (or more) than the solid are no mesh of it, whatever their
// quality: the caps found bound no one-to-one sweep of the solid, though its faces joined them
// (a box with filleted top edges swept from one wall to its top: 186 good hexahedra, 44 % of its
// volume; a ring whose top fillet joins its top to its outer wall swept from its bottom to its
// bore: 84 %), or a size given by hand is too coarse for its curved faces (a circle as a square
// keeps 64 %). Off by more than the first, a later pass of the recognition is tried; off by more
// than the second, the solid is refused. The default size keeps the volume within a few per
// cent (RESULTS.md).
constexpr double mesh_volume_retry_mismatch = 0.05;
constexpr double max_mesh_volume_mismatch = 0.25;

// The volume enclosed by the mesh's boundary quadrilaterals (each as four triangles about its
// centroid) over the solid's, both about the centre of the solid's box.
template <class Point_3>
double mesh_volume_ratio(const Surface_mesh<Point_3>& solid, const Hexahedral_mesh_3<Point_3>& mesh)
{
  const Point_3 origin = box_centre(solid);
  const double solid_six = 6 * enclosed_volume(solid);
  double mesh_six = 0;
  const auto& p = mesh.points();
  for(const auto& q : mesh.boundary_quads())
  {
    const Point_3 centre = CGAL::centroid(p[q.vertices[0]], p[q.vertices[1]], p[q.vertices[2]], p[q.vertices[3]]);
    for(int k = 0; k < 4; ++k) mesh_six += six_signed_volume(origin, centre, p[q.vertices[k]], p[q.vertices[(k + 1) % 4]]);
  }
  return mesh_six / solid_six;
}

// NOT_SWEEPABLE, naming the caps found, when the volume ratio is off by more than max_mesh_volume_mismatch.
inline void check_mesh_fills_solid(double ratio, const Solid_sweep_report& report)
{
  if(std::abs(ratio - 1) <= max_mesh_volume_mismatch) return;
  std::ostringstream why;
  why << "the hexahedra fill " << std::lround(100 * ratio) << " % of the solid's volume: the sweep found from face "
      << report.source_face << " to face " << report.target_face
      << " does not fill the solid, so these faces are no caps of a one-to-one sweep of it (name the caps if it has "
         "another), or the element size is too coarse for its curved faces";
  throw Sweep_error(Error_code::NOT_SWEEPABLE, why.str());
}

// Sweeps the solid; when the layers are poor (an inverted hexahedron, or a minimum scaled
// Jacobian below good_layers_min_scaled_jacobian before the optimization) or a stage after the
// recognition fails, and the user named neither cap and no neighbour gave one, sweeps it again
// with the caps swapped. The better layers are optimized; when that mesh falls short of the
// optimization's goal (falls_short()), the other layers are optimized too and the better mesh is
// kept (Sweep_figures). The direction matters where the caps differ: the target cap is the
// projection of the source cap's mesh, so a source with reflex corners hands its three or four
// quadrilaterals per boundary node to a target that is straight there (measured on a six-lobed
// star lofted to an ellipse, case 14 of the non-affine family: minimum 0.28 from the star, 0.51
// from the ellipse). Ranking before the optimization keeps its cost to one run in most cases (RESULTS.md,
// "Cost of the hexahedral mesh optimization").
// `composite_alternatives`, when given, receives the recognition's
// Sweep_topology::composite_alternatives (pairs of caps to try when this one does not fill).
template <class Point_3, class Visitor>
Hexahedral_mesh_3<Point_3> sweep_solid_either_way(const Surface_mesh<Point_3>& solid, const Solid_sweep_settings<Point_3>& settings,
                                                  Solid_sweep_report& report, Visitor& visitor,
                                                  std::vector<std::pair<std::size_t, std::size_t>>* composite_alternatives = nullptr)
{
  const bool may_swap = !settings.source_near && !settings.target_near && settings.given_source_meshes.empty() &&
                        settings.given_target_meshes.empty() && !settings.given_target_cap && !settings.swap_caps;
  const Solid_sweep_report before = report;
  Solid_sweep<Point_3, Visitor> first_sweep(solid, settings, report, visitor);
  std::optional<Hexahedral_mesh_3<Point_3>> first;
  std::optional<Sweep_error> first_error;
  const auto give_alternatives = [&]() {
    if(composite_alternatives && first_sweep.topology()) *composite_alternatives = first_sweep.topology()->composite_alternatives;
  };
  try
  {
    first = first_sweep.sweep_layers();
    give_alternatives();
  }
  catch(const Sweep_error& e)
  {
    give_alternatives();
    if(!may_swap || e.code() == Error_code::CANCELLED || e.code() == Error_code::NOT_SWEEPABLE) throw;
    first_error = e;
  }
  const Sweep_figures first_layers = first ? Sweep_figures::before(report.optimization) : Sweep_figures();
  if(!may_swap || (first && first_layers.good_enough()))
  {
    first_sweep.optimize(*first);
    return std::move(*first);
  }

  Solid_sweep_settings<Point_3> swapped_settings = settings;
  swapped_settings.swap_caps = true;
  if(first_sweep.topology()) // the same recognition, without the passes and pairs that failed
  {
    swapped_settings.first_recognition_pass = first_sweep.topology()->pass;
    swapped_settings.composite_caps = first_sweep.topology()->composite_caps;
  }
  Solid_sweep_report swapped = before;
  Quiet_visitor<Visitor> quiet{visitor};
  Solid_sweep<Point_3, Quiet_visitor<Visitor>> second_sweep(solid, swapped_settings, swapped, quiet);
  std::optional<Hexahedral_mesh_3<Point_3>> second;
  std::string second_failure;
  try
  {
    second = second_sweep.sweep_layers();
  }
  catch(const Sweep_error& e)
  {
    if(e.code() == Error_code::CANCELLED) throw;
    second_failure = e.what();
  }
  if(!first && !second) throw *first_error;
  const Sweep_figures second_layers = second ? Sweep_figures::before(swapped.optimization) : Sweep_figures();
  const bool second_ranks_first = second && (!first || second_layers.better_than(first_layers));
  const auto announce = [&visitor](const std::string& line) {
    visitor.after_stage("retry", line);
    if(visitor.stop_requested()) throw Sweep_error(Error_code::CANCELLED, "stopped by the visitor after the stage 'retry'");
  };
  std::ostringstream line;
  line << std::fixed << std::setprecision(4) << "caps swapped (source face " << swapped.source_face << "): ";
  if(second) line << "layers' scaled Jacobian min " << second_layers.min_scaled_jacobian << ", " << second_layers.inverted << " inverted";
  else line << "failed (" << second_failure << ")";
  if(first) line << ", against min " << first_layers.min_scaled_jacobian << ", " << first_layers.inverted << " inverted";
  else line << ", against a failure (" << first_error->what() << ")";
  line << (second_ranks_first ? "; kept for the optimization" : "; not kept");
  announce(line.str());

  // The swapped sweep's visitor is quiet: its optimization is announced here.
  const auto optimize_second = [&]() {
    second_sweep.optimize(*second);
    if(swapped.optimization.optimized) visitor.after_stage("optimize", optimization_summary(swapped.optimization));
  };
  const auto optimize_direction = [&](bool swapped_caps) {
    if(swapped_caps) optimize_second();
    else first_sweep.optimize(*first);
  };
  bool keep_second = second_ranks_first;
  optimize_direction(second_ranks_first);
  const bool other_exists = second_ranks_first ? bool(first) : bool(second);
  if(other_exists && falls_short((second_ranks_first ? swapped : report).optimization, settings.optimization))
  {
    optimize_direction(!second_ranks_first);
    keep_second = Sweep_figures::after(swapped.optimization).better_than(Sweep_figures::after(report.optimization));
    std::ostringstream both;
    both << std::fixed << std::setprecision(4) << "the mesh falls short of the optimization's goal; the other direction optimized too: caps swapped min "
         << swapped.optimization.min_after << ", " << swapped.optimization.inverted_after << " inverted, against min "
         << report.optimization.min_after << ", " << report.optimization.inverted_after << " inverted; "
         << (keep_second ? "caps swapped kept" : "caps as found kept");
    announce(both.str());
  }
  if(!keep_second) return std::move(*first);
  report = swapped;
  report.caps_swapped = true;
  return std::move(*second);
}

// sweep_solid_either_way(); when the hexahedra do not fill the solid (mesh_volume_ratio() off by
// more than mesh_volume_retry_mismatch) or a stage after the recognition fails, and no neighbour
// gave meshes, again from the next pass of the recognition (planar regions, then composite
// sides: a ring whose top fillet made its top and outer wall one face at sharp edges, swept from
// its bottom to its bore there, has its top found with the planar regions), then with the
// composite pass's alternative pairs of caps, keeping the mesh that fills it best; refused when
// even that one is off by more than max_mesh_volume_mismatch. A composite mesh that fills but
// falls short of the optimization's goal is compared with the remaining alternatives too.
// Another pair of caps is another sweep of the solid: kept for its quality only when its minimum
// is this much higher (the filleted slab, data/cad_parts/slab_filleted_top.off, would take twice
// the hexahedra, a mean of 0.851 instead of 0.934, for 0.3832 instead of 0.3819).
constexpr double composite_alternative_min_gain = 0.05;

// What the patches of a recognition pass from 2 on separate, for the stage lines.
inline const char* regions_separated(int pass) { return pass >= 3 ? "planar and cylindrical regions" : "planar regions"; }

template <class Point_3, class Visitor>
Hexahedral_mesh_3<Point_3> sweep_solid(const Surface_mesh<Point_3>& solid, const Solid_sweep_settings<Point_3>& settings,
                                       Solid_sweep_report& report, Visitor& visitor)
{
  typedef std::pair<std::size_t, std::size_t> Caps;
  const Solid_sweep_report before = report;
  const bool may_retry = settings.given_source_meshes.empty() && settings.given_target_meshes.empty() && !settings.given_target_cap;
  std::optional<Hexahedral_mesh_3<Point_3>> mesh;
  std::optional<Sweep_error> first_error;
  std::vector<Caps> alternatives; // of the first sweep that reached the composite pass
  int alternatives_pass = 2;       // the pass whose patches number them (3: cylinders separated)
  double ratio = 1;
  try
  {
    mesh = sweep_solid_either_way(solid, settings, report, visitor, &alternatives);
    ratio = mesh_volume_ratio(solid, *mesh);
  }
  catch(const Sweep_error& e)
  {
    // NOT_SWEEPABLE from the recognition: every pass was tried already
    if(!may_retry || e.code() == Error_code::CANCELLED || e.code() == Error_code::NOT_SWEEPABLE) throw;
    first_error = e;
  }
  if(report.recognition_pass == 3) alternatives_pass = 3;
  const auto fills = [](double r) { return std::abs(r - 1) <= mesh_volume_retry_mismatch; };
  // One retry, swept quietly with `later`: `keep_it(retry, its volume ratio, line)` completes the
  // stage line and says whether its mesh replaces the kept one; the stage line is announced.
  // Returns whether the sweep succeeded, and its report.
  const auto retry_with = [&](const Solid_sweep_settings<Point_3>& later, std::ostringstream& line,
                              std::vector<Caps>* more_alternatives, const auto& keep_it) {
    Solid_sweep_report retry = before;
    Quiet_visitor<Visitor> quiet{visitor};
    bool succeeded = false;
    try
    {
      Hexahedral_mesh_3<Point_3> other = sweep_solid_either_way(solid, later, retry, quiet, more_alternatives);
      succeeded = true;
      const double other_ratio = mesh_volume_ratio(solid, other);
      const bool keep = keep_it(retry, other_ratio, line);
      line << (keep ? "; kept" : "; not kept");
      if(keep)
      {
        mesh = std::move(other);
        report = retry;
        ratio = other_ratio;
      }
    }
    catch(const Sweep_error& e)
    {
      if(e.code() == Error_code::CANCELLED) throw;
      line << "failed (" << e.what() << ")";
    }
    visitor.after_stage("retry", line.str());
    if(visitor.stop_requested()) throw Sweep_error(Error_code::CANCELLED, "stopped by the visitor after the stage 'retry'");
    return std::make_pair(succeeded, retry);
  };

  int pass = report.recognition_pass + 1;
  std::size_t next_alternative = 0;
  // Last, the recognition with cylindrical regions separated, which no earlier pass reaches when
  // it finds caps (a curved cover without holes: the composite sides give a sweep that fails).
  bool cylinders_tried = report.recognition_pass == 3;
  while(may_retry && !(mesh && fills(ratio)))
  {
    Solid_sweep_settings<Point_3> later = settings;
    std::ostringstream line;
    if(mesh) line << "the hexahedra fill " << std::lround(100 * ratio) << " % of the solid's volume";
    else line << "the sweep failed (" << first_error->what() << ")";
    const bool alternative = pass > 2;
    if(!alternative)
    {
      later.first_recognition_pass = pass;
      line << "; recognition from pass " << pass << " (" << (pass == 1 ? "planar regions" : "composite sides") << "): ";
    }
    else if(next_alternative < alternatives.size())
    {
      const Caps caps = alternatives[next_alternative++];
      later.first_recognition_pass = alternatives_pass;
      later.composite_caps = caps;
      line << "; the composite sides' next plausible caps (faces " << caps.first << " and " << caps.second
           << " with " << regions_separated(alternatives_pass) << " separated): ";
    }
    else if(!cylinders_tried)
    {
      later.first_recognition_pass = 3;
      line << "; recognition from pass 3 (cylindrical regions): ";
    }
    else break;
    const bool first_alternatives = alternatives.empty();
    const auto [succeeded, retry] = retry_with(later, line, first_alternatives ? &alternatives : nullptr,
                                               [&](const Solid_sweep_report& r, double other_ratio, std::ostringstream& l) {
      l << "faces " << r.source_face << "-" << r.target_face << ", " << std::lround(100 * other_ratio) << " %";
      return !mesh || std::abs(other_ratio - 1) < std::abs(ratio - 1);
    });
    // A recognition that fails has tried the later passes too; after one that succeeds, the
    // pass after the one it reached.
    if(first_alternatives && !alternatives.empty() && retry.recognition_pass == 3) alternatives_pass = 3;
    cylinders_tried = cylinders_tried || later.first_recognition_pass == 3 || retry.recognition_pass == 3;
    if(!alternative) pass = succeeded || retry.recognition_pass >= pass ? retry.recognition_pass + 1 : 3;
  }
  // A composite sweep that fills the solid and still falls short of the optimization's goal may
  // be a sweep across the part (the CAD family's case 15, an extruded profile swept from wall to
  // wall: 0.36); the remaining alternatives are tried too, and one that fills and is better kept
  // (from its ends: 0.79).
  while(may_retry && mesh && fills(ratio) && next_alternative < alternatives.size() &&
        falls_short(report.optimization, settings.optimization))
  {
    const Caps caps = alternatives[next_alternative++];
    Solid_sweep_settings<Point_3> later = settings;
    later.first_recognition_pass = alternatives_pass;
    later.composite_caps = caps;
    std::ostringstream line;
    line << std::fixed << std::setprecision(4) << "the mesh falls short of the optimization's goal (min "
         << report.optimization.min_after << ", " << report.optimization.inverted_after
         << " inverted); the composite sides' next plausible caps (faces " << caps.first << " and " << caps.second
         << " with " << regions_separated(alternatives_pass) << " separated): ";
    retry_with(later, line, nullptr, [&](const Solid_sweep_report& r, double other_ratio, std::ostringstream& l) {
      // Quality is not bought with volume: a filleted ring (the CAD family's case 122) swept
      // radially has 0.36 and -1.1 %, axially 0.53 but -3.9 %. But an optimized mesh that is
      // still inverted is of no use: one without, that fills the solid, replaces it (a curved
      // panel whose inner edges are filleted, swept along its axis with 9 inverted, through its
      // thickness with none, 0.295, 97.9 % of the volume).
      const double volume_loss = std::abs(other_ratio - 1) - std::abs(ratio - 1);
      const Sweep_figures kept = Sweep_figures::after(report.optimization), tried = Sweep_figures::after(r.optimization);
      const double max_volume_loss =
        kept.inverted > 0 && tried.inverted == 0 ? HUGE_VAL : max_volume_loss_for_a_better_mesh(kept);
      l << "faces " << r.source_face << "-" << r.target_face << ", min " << r.optimization.min_after << ", "
        << r.optimization.inverted_after << " inverted, " << std::setprecision(1) << 100 * other_ratio << " %"
        << (volume_loss > max_volume_loss ? " (too much of the volume lost)" : "");
      return fills(other_ratio) && volume_loss <= max_volume_loss &&
             (tried.inverted < kept.inverted ||
              (tried.inverted == kept.inverted &&
               tried.min_scaled_jacobian >= kept.min_scaled_jacobian + composite_alternative_min_gain));
    });
  }
  if(!mesh) throw *first_error;
  check_mesh_fills_solid(ratio, report);
  return std::move(*mesh);
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SOLID_SWEEP_H
