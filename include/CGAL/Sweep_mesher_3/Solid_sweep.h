// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_SOLID_SWEEP_H
#define CGAL_SWEEP_MESHER_3_SOLID_SWEEP_H

// A triangulated solid swept end to end: find the caps and the linking faces, parameterize them,
// discretize the loops, mesh the source cap with quadrilaterals, then run the paper's projection
// and layers (CGAL::Sweep_mesher_3) on the parameterized patches. Each step is a stage of its own
// header; this one only connects them.

#include <CGAL/Sweep_mesher_3.h>
#include <CGAL/Sweep_mesher_3/Curvature_element_sizes.h>
#include <CGAL/Sweep_mesher_3/Element_size_field.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_optimization.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/Loop_discretization.h>
#include <CGAL/Sweep_mesher_3/Quad_mesh_of_uv_domain.h>
#include <CGAL/Sweep_mesher_3/Sweep_topology.h>
#include <CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Ref
/// The volume the default element size may lose to the chords of curved cap boundaries, as a
/// fraction (predicted, `curvature_element_size()`): 0.4 %, so that the mesh's volume is within
/// 1 % of the solid's with room for the other approximations (curved caps, bent sweeps).
constexpr double default_volume_budget = 0.004;

/// \ingroup PkgSweepMesher3Ref
/// Options of `sweep_solid()`.
template <class Point_3>
struct Solid_sweep_options
{
  /// Target element size; 0 chooses the bounding-box diagonal / 30, or less where the chords of
  /// curved cap boundaries would lose more than `default_volume_budget` of the volume
  /// (`curvature_element_size()`).
  double element_size = 0;
  /// Layers of hexahedra along the sweep; 0 chooses the mean length of the linking edges / size.
  std::size_t layers = 0;
  /// Dihedral angle (degrees) above which an edge separates two faces of the solid.
  double sharp_edge_angle = default_sharp_edge_angle;
  /// When set, the source (target) cap is the face nearest to this point.
  std::optional<Point_3> source_near, target_near;
  /// Smaller element sizes wanted at points (the size grows from each by `size_grading` per unit
  /// length up to `element_size`; see `Element_size_field_3`). They grade the cap loops of
  /// mappable linking faces and the source cap's quadrilaterals; the layers stay uniform.
  std::vector<Local_element_size<Point_3>> local_sizes;
  /// Growth of the element size per unit length away from each local size.
  double size_grading = 0.25;
  /// When the projected target cap mesh is smoothed (see `Sweep_mesher_3::set_target_smoothing()`).
  Target_smoothing target_smoothing = Target_smoothing::WHEN_NEEDED;
  /// Whether each level's loop misfit is spread over the layer (see
  /// `Sweep_mesher_3::set_loop_misfit_correction()`); `false` gives the paper's eq. (28) exactly.
  bool loop_misfit_correction = true;
  /// When the hexahedra are optimized after the sweep (see `optimize_hexahedral_mesh()`).
  Hexahedral_optimization_options optimization;
};

/// \ingroup PkgSweepMesher3Ref
/// What `sweep_solid()` chose and did.
struct Solid_sweep_report
{
  bool size_from_curvature = false; ///< whether the default size was lowered for curved cap boundaries
  std::string description;       ///< the caps and linking faces found, and why this pair
  bool input_reoriented = false; ///< set by the caller when the input surface was reversed
  double element_size = 0;       ///< the size used
  std::size_t layers = 0;        ///< m, the layers used
  std::size_t source_quads = 0;  ///< quadrilaterals of the source (and target) cap
  double source_cap_min_scaled_jacobian = 0;  ///< worst `quadrilateral_scaled_jacobian()` of the source cap
  double source_cap_mean_scaled_jacobian = 0; ///< mean of the same
  Target_smoothing_report target_smoothing;   ///< whether the target cap was smoothed, and why
  Hexahedral_optimization_report optimization; ///< whether the hexahedra were optimized, quality before and after
  /// the face (patch) of each input triangle, by its index, in the segmentation that gave the sweep
  std::vector<std::size_t> face_of_triangle;
  std::size_t source_face = 0; ///< the source cap's face id in `face_of_triangle`
  std::size_t target_face = 0; ///< the target cap's face id
};

/// \ingroup PkgSweepMesher3Ref
/// A linking face's surface as the sides of a sweep query it: for a band cut along a seam,
/// u is periodic (u and u + 1 are the same point), so that a side may cross the seam.
/// Model of `ParametricSurface_3`.
template <class PatchSurface>
class Linking_face_surface_3
{
public:
  typedef typename PatchSurface::Point_2 Point_2; ///< a parameter
  typedef typename PatchSurface::Point_3 Point_3; ///< a point

  /// \param surface the face's parameterization
  /// \param periodic_u whether u is periodic with period 1 (a band cut along a seam)
  Linking_face_surface_3(const PatchSurface& surface, bool periodic_u) : surface_(surface), periodic_u_(periodic_u) {}

  /// The point of parameter `uv`.
  /// \param uv the parameter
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

namespace internal {

// The shift (in arc-length fraction along the closed target loop) that makes corresponding
// source and target nodes closest in the least-squares sense. For a tube, straight, tilted or
// bent, that is the correspondence along the tube; a band's seam, a path of mesh edges that may
// lean by many edges, does not give it.
inline double closest_correspondence_shift(const std::vector<Eigen::Vector3d>& bottom_nodes,
                                           const std::vector<Eigen::Vector3d>& top_loop)
{
  const std::vector<double> length = cumulative_arc_lengths(top_loop);
  const std::size_t n = bottom_nodes.size(), samples = 8 * n;
  const auto cost = [&](double shift) {
    double sum = 0;
    for(std::size_t k = 0; k < n; ++k)
    {
      double f = double(k) / double(n) + shift;
      f -= std::floor(f);
      sum += (point_on_polyline(top_loop, position_at_arc_length_fraction(length, f)) - bottom_nodes[k]).squaredNorm();
    }
    return sum;
  };
  double best_shift = 0, best_cost = cost(0.);
  for(std::size_t i = 1; i < samples; ++i)
  {
    const double shift = double(i) / double(samples), c = cost(shift);
    if(c < best_cost) { best_cost = c; best_shift = shift; }
  }
  const double coarse = best_shift;
  for(int i = -20; i <= 20; ++i)
  {
    const double shift = coarse + i / (20. * double(samples)), c = cost(shift);
    if(c < best_cost) { best_cost = c; best_shift = shift; }
  }
  return best_shift - std::round(best_shift);
}

// Where the target nodes of an annular band start, as a shift of arc-length fraction along the
// target loop. For loops that are not circles (a twisted loft) the shift is the one whose cap
// parameters fit an affine map best (the misfit of eq. 9), searched round the whole loop. When
// no shift stands out, circular loops for which every rotation is affine, `closest_shift` (the
// closest correspondence in space) is kept.
template <class TargetUvAt>
double annular_correspondence_shift(const std::vector<Eigen::Vector2d>& source_uv, TargetUvAt target_uv_at,
                                    double closest_shift)
{
  const std::size_t n = source_uv.size(), samples = 4 * n;
  const auto misfit = [&](double shift) {
    std::vector<Eigen::Vector2d> target_uv;
    for(std::size_t k = 0; k < n; ++k) target_uv.push_back(target_uv_at(double(k) / double(n) + shift));
    try { return fit_parametric_affine_map(source_uv, target_uv).rms_residual; }
    catch(const Sweep_error&) { return HUGE_VAL; }
  };
  std::vector<double> values(samples);
  for(std::size_t i = 0; i < samples; ++i) values[i] = misfit(double(i) / double(samples));
  const std::size_t best = std::size_t(std::min_element(values.begin(), values.end()) - values.begin());
  std::vector<double> sorted(values);
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[samples / 2];
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for(const auto& p : source_uv) centroid += p;
  centroid /= double(n);
  double spread = 0;
  for(const auto& p : source_uv) spread += (p - centroid).squaredNorm();
  spread = std::sqrt(spread / double(n));
  if(!(median - values[best] > 0.02 * spread)) return closest_shift;
  // Refine around the best sample.
  double best_shift = double(best) / double(samples), best_value = values[best];
  for(int i = -20; i <= 20; ++i)
  {
    const double shift = (double(best) + i / 20.) / double(samples);
    const double value = misfit(shift);
    if(value < best_value) { best_value = value; best_shift = shift; }
  }
  // The equivalent shift nearest the closest correspondence's, so that the sides stay short.
  return best_shift - std::round(best_shift - closest_shift);
}

// The vertices of a chain of halfedges: source of the first, then every target.
template <class Mesh, class Chain>
std::vector<typename Mesh::Vertex_index> vertices_of_chain(const Mesh& mesh, const Chain& chain)
{
  std::vector<typename Mesh::Vertex_index> vertices;
  if(chain.empty()) return vertices;
  vertices.push_back(mesh.source(chain.front()));
  for(auto h : chain) vertices.push_back(mesh.target(h));
  return vertices;
}

template <class Mesh>
std::vector<Eigen::Vector3d> polyline_of(const Mesh& mesh, const std::vector<typename Mesh::Vertex_index>& vertices)
{
  std::vector<Eigen::Vector3d> points;
  for(auto v : vertices)
  {
    const auto& p = mesh.point(v);
    points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return points;
}

inline double polyline_length(const std::vector<Eigen::Vector3d>& p) { return cumulative_arc_lengths(p).back(); }

// A curve of the solid's edges, split into nodes; the parameter of each node in any
// piecewise-linear parameterization follows from its vertices' parameters.
template <class Mesh>
struct Discretized_curve
{
  typedef typename Mesh::Vertex_index Vertex_index;
  std::vector<Vertex_index> vertices;
  std::vector<Polyline_position> nodes;

  template <class Point_2, class UvOfVertex>
  std::vector<Point_2> parameters(UvOfVertex uv_of) const
  {
    std::vector<Point_2> uv;
    for(const Polyline_position& p : nodes)
    {
      const Point_2 a = uv_of(vertices[p.segment], p.segment), b = uv_of(vertices[p.segment + 1], p.segment + 1);
      uv.emplace_back((1 - p.t) * a.x() + p.t * b.x(), (1 - p.t) * a.y() + p.t * b.y());
    }
    return uv;
  }
};

template <class Mesh>
Discretized_curve<Mesh> discretize(const Mesh& mesh, std::vector<typename Mesh::Vertex_index> vertices,
                                   std::size_t intervals)
{
  Discretized_curve<Mesh> curve;
  curve.nodes = split_polyline_by_arc_length(polyline_of(mesh, vertices), intervals);
  curve.vertices = std::move(vertices);
  return curve;
}

// The same with nodes graded by an element size field.
template <class Mesh, class SizeField>
Discretized_curve<Mesh> discretize(const Mesh& mesh, std::vector<typename Mesh::Vertex_index> vertices,
                                   std::size_t intervals, const SizeField& size)
{
  Discretized_curve<Mesh> curve;
  curve.nodes = split_polyline_by_element_size(polyline_of(mesh, vertices), intervals, size);
  curve.vertices = std::move(vertices);
  return curve;
}

// Nodes of `vertices` at the arc-length fractions of the nodes of `model` (another curve).
template <class Mesh>
Discretized_curve<Mesh> discretize_like(const Mesh& mesh, std::vector<typename Mesh::Vertex_index> vertices,
                                        const Discretized_curve<Mesh>& model)
{
  const std::vector<Eigen::Vector3d> model_polyline = polyline_of(mesh, model.vertices);
  const std::vector<double> model_length = cumulative_arc_lengths(model_polyline);
  const std::vector<double> length = cumulative_arc_lengths(polyline_of(mesh, vertices));
  Discretized_curve<Mesh> curve;
  for(const Polyline_position& p : model.nodes)
  {
    const double at = (1 - p.t) * model_length[p.segment] + p.t * model_length[p.segment + 1];
    curve.nodes.push_back(position_at_arc_length_fraction(length, at / model_length.back()));
  }
  curve.nodes.front() = Polyline_position{0, 0.};
  curve.nodes.back() = Polyline_position{vertices.size() - 2, 1.};
  curve.vertices = std::move(vertices);
  return curve;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Ref
/// Meshes a closed, valid, outward-oriented triangulated solid with hexahedra by one-to-one
/// sweeping (see `read_solid()` for the validation). `progress(stage, what)` is called after
/// each stage, for a command line to print.
///
/// \param solid the solid's boundary, a closed triangle mesh without removed elements
/// \param options sizes, the sharp-edge angle and optionally the caps
/// \param report filled with the choices made
/// \param progress called with a stage name and a one-line description after each stage
/// \throws Sweep_error with `NOT_SWEEPABLE` (and the reason) when the solid is not one-to-one
///         sweepable, or the code of the stage that failed.
template <class Point_3>
Hexahedral_mesh_3<Point_3>
sweep_solid(const Surface_mesh<Point_3>& solid, const Solid_sweep_options<Point_3>& options,
            Solid_sweep_report& report,
            const std::function<void(const std::string&, const std::string&)>& progress =
              [](const std::string&, const std::string&) {})
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex_index;
  typedef typename Mesh::Face_index Face_index;
  typedef Triangle_patch_surface_3<Point_3> Patch_surface;
  typedef typename Patch_surface::Point_2 Point_2;
  typedef Sweep_topology<Mesh> Topology;

  // Finding the sweep.
  Sweep_topology_options<Point_3> topology_options;
  topology_options.sharp_edge_angle = options.sharp_edge_angle;
  topology_options.source_near = options.source_near;
  topology_options.target_near = options.target_near;
  const Topology topology = find_sweep_topology(solid, topology_options);
  report.description = topology.description;
  report.face_of_triangle = topology.patches.face_patch;
  report.source_face = topology.source_patch;
  report.target_face = topology.target_patch;
  progress("find sweep", topology.description);

  // Parameterizations of the caps and of every linking face.
  const auto faces_of = [&](std::size_t patch) {
    return std::vector<Face_index>(topology.patches.patches[patch].faces.begin(),
                                   topology.patches.patches[patch].faces.end());
  };
  const auto named = [](const std::string& what, std::size_t patch) {
    Triangle_patch_parameterization_options o;
    o.patch_name = what + " (face " + std::to_string(patch) + ")";
    return o;
  };
  // Each cap's loop longest in 3D goes on the unit circle: the outer loop of an ordinary cap.
  // Projected target nodes next to the border may fall just outside the triangulated cap (its
  // border is a polygon): up to 2% of the cap's size they take the closest point of the cap,
  // and the quality check shows any fold that this makes.
  Triangle_patch_parameterization_options target_options = named("target cap", topology.target_patch);
  target_options.outside_tolerance = 0.02;
  const Patch_surface source_cap = parameterize_cap_patch(solid, faces_of(topology.source_patch),
                                                          named("source cap", topology.source_patch));
  const Patch_surface target_cap = parameterize_cap_patch(solid, faces_of(topology.target_patch), target_options);
  std::vector<std::vector<Patch_surface>> face_surfaces(topology.bands.size());
  for(std::size_t b = 0; b < topology.bands.size(); ++b)
  {
    const auto& band = topology.bands[b];
    if(band.is_annular())
    {
      const Vertex_index on_source = solid.target(band.annular_face->source_boundary.front());
      face_surfaces[b].push_back(parameterize_band_patch(solid, faces_of(band.annular_face->patch),
                                                         named("linking face", band.annular_face->patch), on_source));
    }
    else
      for(const auto& face : band.mappable_faces)
      {
        // Counterclockwise seen from outside, from the source corner of its left side.
        const std::array<Vertex_index, 4> corners = {solid.source(face.left.front()), solid.target(face.left.back()),
                                                     solid.target(face.top.back()), solid.source(face.right.front())};
        face_surfaces[b].push_back(parameterize_linking_patch(solid, faces_of(face.patch), corners,
                                                              named("linking face", face.patch)));
      }
  }
  progress("parameterize", std::to_string(2 + topology.number_of_linking_faces()) + " faces");

  // Element size and interval counts: source and target sides of a face alike, an even total.
  Bbox_3 box;
  for(Vertex_index v : solid.vertices()) box += solid.point(v).bbox();
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  double h = options.element_size > 0 ? options.element_size : diagonal / 30;
  report.element_size = h;

  // The curves of every face: bottom, top (source to target direction of the loops) and the
  // linking edges, as vertex lists of the solid.
  struct Face_curves
  {
    std::vector<Vertex_index> bottom, top, left, right;
    bool annular = false;
  };
  std::vector<std::vector<Face_curves>> curves(topology.bands.size());
  std::vector<double> cap_side_lengths;
  double linking_length = 0;
  std::size_t linking_edges = 0;
  for(std::size_t b = 0; b < topology.bands.size(); ++b)
  {
    const auto& band = topology.bands[b];
    if(band.is_annular())
    {
      // The band's own border loops in s order (seam vertex first and last), and its seam.
      const Patch_surface& surface = face_surfaces[b].front();
      Face_curves c;
      c.annular = true;
      c.bottom = surface.border_loops()[0].vertices;
      c.top = surface.border_loops()[1].vertices;
      std::vector<std::pair<double, Vertex_index>> seam;
      for(auto v : surface.patch_mesh().vertices())
        if(surface.uv_of_copy(v).x() == 0.) seam.emplace_back(CGAL::to_double(surface.uv_of_copy(v).y()), surface.original_vertex(v));
      std::sort(seam.begin(), seam.end());
      for(const auto& s : seam) c.left.push_back(s.second);
      c.right = c.left;
      curves[b].push_back(c);
    }
    else
      for(const auto& face : band.mappable_faces)
      {
        Face_curves c;
        c.bottom = internal::vertices_of_chain(solid, face.bottom);
        c.top = internal::vertices_of_chain(solid, face.top);
        c.left = internal::vertices_of_chain(solid, face.left);
        c.right = internal::vertices_of_chain(solid, face.right);
        curves[b].push_back(c);
      }
  }

  // The default size resolves the caps' curved boundaries (Curvature_element_sizes.h); a size
  // the user gives is kept as it is.
  if(!(options.element_size > 0))
  {
    std::vector<std::pair<std::vector<Cap_curve>, double>> caps(2);
    for(const auto& band_curves : curves)
      for(const Face_curves& c : band_curves)
      {
        caps[0].first.push_back({internal::polyline_of(solid, c.bottom), c.annular});
        caps[1].first.push_back({internal::polyline_of(solid, c.top), c.annular});
      }
    caps[0].second = topology.patches.patches[topology.source_patch].area;
    caps[1].second = topology.patches.patches[topology.target_patch].area;
    h = curvature_element_size(caps, h, default_volume_budget);
    report.element_size = h;
    report.size_from_curvature = h < diagonal / 30;
  }
  const Element_size_field_3<Point_3> size_field(h, options.local_sizes, options.size_grading);
  const auto size_at = [&size_field](const Eigen::Vector3d& x) { return size_field(Point_3(x[0], x[1], x[2])); };
  for(std::size_t b = 0; b < topology.bands.size(); ++b)
    for(const Face_curves& c : curves[b])
    {
      // In elements of the local size: the counts below are then for a unit size. The finer
      // of the two caps decides (a target with lobes needs more nodes than a round source).
      const double along_source = element_count_along(internal::polyline_of(solid, c.bottom), size_at);
      const double along_target = element_count_along(internal::polyline_of(solid, c.top), size_at);
      cap_side_lengths.push_back(std::max(along_source, along_target));
      linking_length += internal::polyline_length(internal::polyline_of(solid, c.left));
      ++linking_edges;
    }
  // Each side of a linking face gets an even number of boundary edges, so every loop is even
  // too: an odd side forces the cap's quadrilateral mesher into a parity path across the cap
  // (measured: the toothed prism at size 0.2 goes from min 0.54 / mean 0.77 to 0.82 / 0.91).
  std::vector<std::size_t> counts;
  {
    std::size_t first = 0;
    for(std::size_t b = 0; b < topology.bands.size(); ++b)
    {
      const std::vector<double> lengths(cap_side_lengths.begin() + first, cap_side_lengths.begin() + first + curves[b].size());
      const std::vector<std::size_t> band_counts = even_interval_counts(lengths, 1.);
      counts.insert(counts.end(), band_counts.begin(), band_counts.end());
      first += curves[b].size();
    }
  }
  const std::size_t m = options.layers > 0
                          ? options.layers
                          : std::max<std::size_t>(1, std::size_t(std::llround(linking_length / double(linking_edges) / h)));
  report.layers = m;

  // Nodes of every curve, and their parameters in the caps and in the faces.
  typedef Linking_face_surface_3<Patch_surface> Side_surface;
  typedef CGAL::Sweep_mesher_3<Patch_surface, Side_surface> Mesher;
  Mesher mesher;
  std::vector<std::vector<Point_2>> source_loops_uv, target_loops_uv;
  std::size_t count_index = 0;
  for(std::size_t b = 0; b < topology.bands.size(); ++b)
  {
    std::vector<typename Mesher::Linking_side> sides;
    source_loops_uv.emplace_back();
    target_loops_uv.emplace_back();
    for(std::size_t q = 0; q < curves[b].size(); ++q)
    {
      const Face_curves& c = curves[b][q];
      const Patch_surface& face = face_surfaces[b][q];
      const std::size_t n = counts[count_index++];
      // Harmonic parameterizations distort lengths: levels are respaced by arc length.
      typename Mesher::Linking_side side{Side_surface(face, c.annular), {}, {}, {}, {},
                                         c.annular ? Level_spacing::ARC_LENGTH_CLOSED_BAND : Level_spacing::ARC_LENGTH};
      std::vector<Point_2> source_uv, target_uv;
      // Annular bands keep arc-length nodes: their correspondence is searched by fractions.
      const auto bottom = c.annular || size_field.is_uniform() ? internal::discretize(solid, c.bottom, n)
                                                               : internal::discretize(solid, c.bottom, n, size_at);
      source_uv = bottom.template parameters<Point_2>([&](Vertex_index v, std::size_t) { return source_cap.uv_of(v); });
      if(!c.annular)
      {
        // With local sizes the target side copies the source side's grading: the sweep carries
        // the source cap's mesh to every level, so straight columns need the same fractions.
        const auto top = size_field.is_uniform() ? internal::discretize(solid, c.top, n)
                                                 : internal::discretize_like(solid, c.top, bottom);
        const auto in_face = [&face](Vertex_index v, std::size_t) { return face.uv_of(v); };
        side.bottom = bottom.template parameters<Point_2>(in_face);
        side.top = top.template parameters<Point_2>(in_face);
        side.left = internal::discretize(solid, c.left, m).template parameters<Point_2>(in_face);
        side.right = internal::discretize(solid, c.right, m).template parameters<Point_2>(in_face);
        target_uv = top.template parameters<Point_2>([&](Vertex_index v, std::size_t) { return target_cap.uv_of(v); });
      }
      else
      {
        // The band's uv: s along the loops (the arc-length fraction), t across; the seam is s = 0
        // and s = 1. Source nodes start at the seam; target nodes at the seam shifted by `lean`.
        const auto bottom_uv = bottom.template parameters<Point_2>([&](Vertex_index v, std::size_t index) {
          return face.uv_of(v, index + 1 == c.bottom.size() ? Seam_copy::AT_S_1 : Seam_copy::AT_S_0);
        });
        std::vector<Eigen::Vector3d> bottom_points;
        const std::vector<Eigen::Vector3d> bottom_polyline = internal::polyline_of(solid, c.bottom);
        for(std::size_t k = 0; k < n; ++k) bottom_points.push_back(point_on_polyline(bottom_polyline, bottom.nodes[k]));
        const std::vector<Eigen::Vector3d> top_polyline = internal::polyline_of(solid, c.top);
        const std::vector<double> top_length = cumulative_arc_lengths(top_polyline);
        const auto target_uv_at = [&](double f) {
          const Polyline_position at = position_at_arc_length_fraction(top_length, f - std::floor(f));
          const Point_2 a = target_cap.uv_of(c.top[at.segment]), z = target_cap.uv_of(c.top[at.segment + 1]);
          return Point_2((1 - at.t) * a.x() + at.t * z.x(), (1 - at.t) * a.y() + at.t * z.y());
        };
        std::vector<Eigen::Vector2d> source_nodes_uv;
        for(std::size_t k = 0; k < n; ++k) source_nodes_uv.emplace_back(CGAL::to_double(source_uv[k].x()), CGAL::to_double(source_uv[k].y()));
        const double lean = internal::annular_correspondence_shift(
          source_nodes_uv, [&](double f) { const Point_2 p = target_uv_at(f); return Eigen::Vector2d(CGAL::to_double(p.x()), CGAL::to_double(p.y())); },
          internal::closest_correspondence_shift(bottom_points, top_polyline));
        for(std::size_t k = 0; k <= n; ++k)
        {
          const double f = double(k) / double(n) + lean;
          target_uv.push_back(target_uv_at(f));
          side.top.emplace_back(f, 1.);
          side.bottom.push_back(bottom_uv[k]);
        }
        const auto seam = internal::discretize(solid, c.left, m).template parameters<Point_2>(
          [&face](Vertex_index v, std::size_t) { return face.uv_of(v); });
        for(const Point_2& p : seam)
        {
          const double t = CGAL::to_double(p.y());
          side.left.emplace_back(t * lean, t);
          side.right.emplace_back(1 + t * lean, t);
        }
      }
      sides.push_back(std::move(side));
      // The caps' boundary nodes: each side's bottom (top) but its last node, which starts the next side.
      source_loops_uv.back().insert(source_loops_uv.back().end(), source_uv.begin(), source_uv.end() - 1);
      target_loops_uv.back().insert(target_loops_uv.back().end(), target_uv.begin(), target_uv.end() - 1);
    }
    mesher.add_linking_band(sides);
  }
  progress("discretize", "element size " + std::to_string(h) +
                           (report.size_from_curvature ? " (lowered for the caps' curved boundaries)" : "") + ", " +
                           std::to_string(m) + " layers");

  // Step 1: the source cap's quadrilaterals in its parameter space.
  double uv_length = 0, length_3 = 0;
  for(const auto& loop : source_cap.border_loops())
    for(std::size_t i = 0; i < loop.vertices.size(); ++i)
    {
      const std::size_t j = (i + 1) % loop.vertices.size();
      uv_length += std::sqrt(CGAL::to_double(CGAL::squared_distance(loop.uv[i], loop.uv[j])));
      length_3 += std::sqrt(CGAL::to_double(CGAL::squared_distance(solid.point(loop.vertices[i]), solid.point(loop.vertices[j]))));
    }
  // Sizes are wanted in 3D. In uv they are scaled by the local length ratio of the cap's
  // parameterization, 1 / sqrt(|phi_u x phi_v|) by finite differences (isotropic: the ratio of
  // areas), kept within 1/4 and 4 times the ratio of the loops' lengths; where phi cannot be
  // evaluated (outside the domain) that mean ratio is used.
  const double mean_ratio = uv_length / length_3;
  double uv_extent = 0;
  for(const auto& loop : source_loops_uv)
    for(const Point_2& p : loop)
      uv_extent = std::max(uv_extent, std::max(std::abs(CGAL::to_double(p.x() - source_loops_uv[0][0].x())),
                                               std::abs(CGAL::to_double(p.y() - source_loops_uv[0][0].y()))));
  const double step = 1e-5 * uv_extent;
  const auto size_in_uv = [&](const Point_2& p) {
    try
    {
      const Point_3 x = source_cap.point(p);
      double ratio = mean_ratio;
      for(double sign : {1., -1.})
        try
        {
          const auto du = source_cap.point(Point_2(p.x() + sign * step, p.y())) - x;
          const auto dv = source_cap.point(Point_2(p.x(), p.y() + sign * step)) - x;
          const double area = std::sqrt(CGAL::to_double(CGAL::cross_product(du, dv).squared_length())) / (step * step);
          if(area > 0) ratio = std::min(4 * mean_ratio, std::max(0.25 * mean_ratio, 1 / std::sqrt(area)));
          break;
        }
        catch(const std::out_of_range&) {}
      return size_field(x) * ratio;
    }
    catch(const std::out_of_range&)
    {
      return h * mean_ratio;
    }
  };
  Mesh source_mesh;
  make_quad_mesh_of_uv_domain(source_mesh, source_loops_uv, size_in_uv, source_cap);
  report.source_quads = source_mesh.number_of_faces();
  {
    double worst = 1, sum = 0;
    for(auto f : source_mesh.faces())
    {
      std::array<Point_3, 4> corners;
      std::size_t i = 0;
      for(auto v : vertices_around_face(source_mesh.halfedge(f), source_mesh)) corners[i++ % 4] = source_mesh.point(v);
      const double j = quadrilateral_scaled_jacobian(corners);
      worst = std::min(worst, j);
      sum += j;
    }
    report.source_cap_min_scaled_jacobian = worst;
    report.source_cap_mean_scaled_jacobian = report.source_quads > 0 ? sum / double(report.source_quads) : 0.;
  }
  std::ostringstream cap_line;
  cap_line << report.source_quads << " quadrilaterals, scaled Jacobian min " << std::fixed << std::setprecision(4)
           << report.source_cap_min_scaled_jacobian << " mean " << report.source_cap_mean_scaled_jacobian;
  progress("mesh source cap", cap_line.str());

  // Steps 2 and 4: the paper's projection and inner layers.
  mesher.set_source_cap(source_mesh);
  mesher.set_target_cap(target_cap, target_loops_uv);
  mesher.set_target_smoothing(options.target_smoothing);
  mesher.set_loop_misfit_correction(options.loop_misfit_correction);
  mesher.set_mesh_optimization(options.optimization);
  Hexahedral_mesh_3<Point_3> hexahedra = mesher.mesh();
  report.target_smoothing = mesher.target_smoothing_report();
  report.optimization = mesher.optimization_report();
  std::ostringstream sweep_line;
  sweep_line << hexahedra.number_of_hexahedra() << " hexahedra";
  if(report.target_smoothing.smoothed)
    sweep_line << "; target cap smoothed (" << report.target_smoothing.folded_before << " folded quadrilaterals, "
               << report.target_smoothing.outside_before << " nodes outside after the projection)";
  progress("project and sweep", sweep_line.str());
  if(report.optimization.optimized)
  {
    std::ostringstream line;
    line << std::fixed << std::setprecision(4) << "scaled Jacobian min " << report.optimization.min_before << " -> "
         << report.optimization.min_after << ", inverted " << report.optimization.inverted_before << " -> "
         << report.optimization.inverted_after << " (" << report.optimization.moved_nodes << " node moves, "
         << report.optimization.passes << " passes, " << std::setprecision(3) << report.optimization.seconds << " s"
         << (report.optimization.reverted ? "; not kept: worse" : "") << ")";
    progress("optimize", line.str());
  }
  return hexahedra;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_SOLID_SWEEP_H
