// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_MAKE_SWEEP_MESH_3_H
#define CGAL_MAKE_SWEEP_MESH_3_H

#include <CGAL/license/Sweep_mesher_3.h>

// The package's main entry: a triangulated solid in, hexahedra out.

#include <CGAL/Sweep_mesher_3/Band_correspondence.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>
#include <CGAL/Sweep_mesher_3/Solid_sweep_report.h>
#include <CGAL/Sweep_mesher_3/Sweep_visitor.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Local_frame.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Solid_sweep.h>
#include <CGAL/Sweep_mesher_3/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <functional>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

template <class T> T& unwrap_visitor(T& visitor) { return visitor; }
template <class T> T& unwrap_visitor(std::reference_wrapper<T>& visitor) { return visitor.get(); }

inline void set_optimization(Hexahedral_optimization_options& options, Mesh_optimization policy) { options.policy = policy; }
inline void set_optimization(Hexahedral_optimization_options& options, const Hexahedral_optimization_options& given)
{
  options = given;
}

// The settings named by `np`, each at its default when it is not.
template <class Point_3, class NamedParameters>
Solid_sweep_settings<Point_3> solid_sweep_settings(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Solid_sweep_settings<Point_3> s;
  s.element_size = choose_parameter(get_parameter(np, internal_np::element_size), s.element_size);
  s.local_sizes = choose_parameter(get_parameter(np, internal_np::local_element_sizes), s.local_sizes);
  s.size_grading = choose_parameter(get_parameter(np, internal_np::size_grading), s.size_grading);
  s.layers = choose_parameter(get_parameter(np, internal_np::number_of_layers), s.layers);
  s.sharp_edge_angle = choose_parameter(get_parameter(np, internal_np::sharp_edge_angle), s.sharp_edge_angle);
  s.source_near = choose_parameter(get_parameter(np, internal_np::source_near), s.source_near);
  s.target_near = choose_parameter(get_parameter(np, internal_np::target_near), s.target_near);
  s.target_smoothing = choose_parameter(get_parameter(np, internal_np::target_smoothing), s.target_smoothing);
  s.loop_misfit_correction = choose_parameter(get_parameter(np, internal_np::loop_misfit_correction), s.loop_misfit_correction);
  s.band_correspondence = choose_parameter(get_parameter(np, internal_np::band_correspondence), s.band_correspondence);
  set_optimization(s.optimization, choose_parameter(get_parameter(np, internal_np::mesh_optimization), s.optimization));
  return s;
}

// The settings with their lengths and points in the frame's local coordinates.
template <class Point_3>
void settings_to_local(Solid_sweep_settings<Point_3>& s, const Local_frame& frame)
{
  s.element_size = frame.length_to_local(s.element_size);
  for(Local_element_size<Point_3>& local : s.local_sizes)
    local = {frame.to_local(local.point), frame.length_to_local(local.size)};
  if(s.source_near) s.source_near = frame.to_local(*s.source_near);
  if(s.target_near) s.target_near = frame.to_local(*s.target_near);
  s.length_unit = frame.unit();
}

// The solid as a Surface_mesh of the traits' points, validated (and reoriented if inward) unless
// the caller says it already is.
template <class Point_3, class TriangleMesh, class VertexPointMap>
Surface_mesh<Point_3> copy_of_solid(const TriangleMesh& tmesh, VertexPointMap vpm, bool validate,
                                    Solid_input_report& input)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const auto index = get_initialized_vertex_index_map(tmesh);
  std::vector<Point_3> points(num_vertices(tmesh));
  for(vertex_descriptor v : vertices(tmesh)) points[get(index, v)] = get(vpm, v);
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(num_faces(tmesh));
  for(face_descriptor f : faces(tmesh))
  {
    polygons.emplace_back();
    for(vertex_descriptor v : vertices_around_face(halfedge(f, tmesh), tmesh)) polygons.back().push_back(get(index, v));
  }
  Surface_mesh<Point_3> solid;
  if(validate)
  {
    input = solid_from_polygon_soup(std::move(points), polygons, solid);
    return solid;
  }
  std::vector<typename Surface_mesh<Point_3>::Vertex_index> vertex;
  for(const Point_3& p : points) vertex.push_back(solid.add_vertex(p));
  for(const auto& polygon : polygons)
  {
    CGAL_precondition_msg(polygon.size() == 3, "make_sweep_mesh_3(): validate_input(false) needs a triangle mesh");
    solid.add_face(vertex[polygon[0]], vertex[polygon[1]], vertex[polygon[2]]);
  }
  return solid;
}

} // namespace internal
} // namespace Sweep_3

/// \ingroup PkgSweepMesher3Main
/// Meshes a solid with hexahedra by one-to-one sweeping: the solid's boundary is split into
/// faces at its sharp edges, a source cap, a target cap and linking faces between them are
/// found, the source cap is meshed with quadrilaterals, its mesh is projected onto the target
/// cap (Roca, Sarrate and Huerta, IMR 2004, eq. 14-15) and onto every inner level (eq. 28),
/// and the layers are joined into hexahedra. Each stage is described in the user manual.
///
/// The triangle mesh is first validated and repaired as `Sweep_3::solid_from_polygon_soup()`
/// does for a file (equal points merged, an inward-oriented surface reversed; a surface that is
/// not the boundary of one solid is refused); `tmesh` itself is never modified.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tmesh the boundary of the solid: closed, without self-intersections, one component
/// \param np an optional sequence of named parameters among the ones
///        listed below; start the chain with one of the package's own (see `Sweep_3::Named_parameters`)
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{element_size}
///     \cgalParamDescription{the target edge length of the hexahedra; 0 chooses the default}
///     \cgalParamType{`double`}
///     \cgalParamDefault{the bounding-box diagonal / 30, lowered where the chords of the caps'
///       curved boundaries would lose more than `Sweep_3::default_volume_budget` of the volume}
///   \cgalParamNEnd
///   \cgalParamNBegin{local_element_sizes}
///     \cgalParamDescription{smaller sizes wanted at points; the size grows from each by
///       `size_grading` per unit length up to `element_size` (`Sweep_3::Element_size_field_3`);
///       they grade the cap loops of mappable linking faces and the source cap's quadrilaterals}
///     \cgalParamType{`std::vector<Sweep_3::Local_element_size<Point_3>>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{size_grading}
///     \cgalParamDescription{the growth of the element size per unit length away from each local size}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.25}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_layers}
///     \cgalParamDescription{m, the layers of hexahedra along the sweep; 0 chooses the default}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{the mean length of the linking edges / the element size, at least 1}
///   \cgalParamNEnd
///   \cgalParamNBegin{sharp_edge_angle}
///     \cgalParamDescription{the dihedral angle, in degrees, above which an edge separates two
///       faces of the solid (`Sweep_3::make_surface_patches()`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{40 (`Sweep_3::default_sharp_edge_angle`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{source_near}
///     \cgalParamDescription{when given, the source cap is the face nearest to this point}
///     \cgalParamType{`std::optional<Point_3>` or `Point_3`}
///     \cgalParamDefault{the caps are chosen by `Sweep_3::find_sweep_topology()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{target_near}
///     \cgalParamDescription{when given, the target cap is the face nearest to this point}
///     \cgalParamType{`std::optional<Point_3>` or `Point_3`}
///     \cgalParamDefault{as `source_near`}
///   \cgalParamNEnd
///   \cgalParamNBegin{target_smoothing}
///     \cgalParamDescription{when the projected target cap mesh is smoothed (see
///       `Sweep_mesher_3::set_target_smoothing()`)}
///     \cgalParamType{`Sweep_3::Target_smoothing`}
///     \cgalParamDefault{`Sweep_3::Target_smoothing::WHEN_NEEDED`}
///   \cgalParamNEnd
///   \cgalParamNBegin{loop_misfit_correction}
///     \cgalParamDescription{whether each level's loop misfit is spread over the layer; `false`
///       gives the paper's eq. (28) exactly (see `Sweep_mesher_3::set_loop_misfit_correction()`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{band_correspondence}
///     \cgalParamDescription{how the source and target nodes of annular linking bands are
///       paired (`Sweep_3::Band_correspondence`); the pairing used is in the report}
///     \cgalParamType{`Sweep_3::Band_correspondence`}
///     \cgalParamDefault{`Sweep_3::Band_correspondence::BETTER_OF_BOTH`}
///   \cgalParamNEnd
///   \cgalParamNBegin{mesh_optimization}
///     \cgalParamDescription{when the hexahedra are optimized after the sweep
///       (`Sweep_3::optimize_hexahedral_mesh()`): a policy, or the policy with its bounds}
///     \cgalParamType{`Sweep_3::Mesh_optimization` or `Sweep_3::Hexahedral_optimization_options`}
///     \cgalParamDefault{`Sweep_3::Mesh_optimization::WHEN_NEEDED`}
///   \cgalParamNEnd
///   \cgalParamNBegin{validate_input}
///     \cgalParamDescription{whether `tmesh` is validated; `false` only for a mesh already
///       validated (by `Sweep_3::read_solid()`, as the command line program does)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{sweep_report}
///     \cgalParamDescription{filled with what was found and chosen (kept by address)}
///     \cgalParamType{`Sweep_3::Solid_sweep_report&`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{told after each stage, and asked whether to stop; it is copied,
///       pass `std::ref(v)` to keep your own}
///     \cgalParamType{a model of `SweepMesherVisitor_3`}
///     \cgalParamDefault{`Sweep_3::Default_sweep_visitor`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with
///       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel whose `Point_3` the hexahedral mesh uses}
///     \cgalParamType{a CGAL kernel}
///     \cgalParamDefault{the kernel of the point type of the vertex point map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the hexahedra, their nodes and their boundary quadrilaterals, tagged by face
/// \throws Sweep_3::Sweep_error with the code and a message a user can act on: the validation's
///         codes (`Sweep_3::solid_from_polygon_soup()`), `NOT_SWEEPABLE` with the reason when the
///         solid is not one-to-one sweepable, `CANCELLED` when the visitor stopped the work, or
///         the code of the stage that failed
///
/// \sa `Sweep_3::read_solid()` reads a solid from a file; `Sweep_3::IO::write_hexahedral_mesh()` writes the result
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Sweep_3::Hexahedral_mesh_3<typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3>
make_sweep_mesh_3(const TriangleMesh& tmesh, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename Geom_traits::Point_3 Point_3;

  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tmesh));
  Sweep_3::Solid_sweep_report own_report;
  Sweep_3::Solid_sweep_report& report =
    *choose_parameter(get_parameter(np, Sweep_3::internal_np::sweep_report), &own_report);
  report = Sweep_3::Solid_sweep_report();
  auto visitor_parameter = choose_parameter(get_parameter(np, internal_np::visitor), Sweep_3::Default_sweep_visitor());
  auto& visitor = Sweep_3::internal::unwrap_visitor(visitor_parameter);
  const bool validate = choose_parameter(get_parameter(np, Sweep_3::internal_np::validate_input), true);

  Surface_mesh<Point_3> solid = Sweep_3::internal::copy_of_solid<Point_3>(tmesh, vpm, validate, report.input);
  report.input_reoriented = report.input.reoriented;
  if(validate)
  {
    visitor.after_stage("validate", report.input.summary());
    if(visitor.stop_requested()) throw Sweep_3::Sweep_error(Sweep_3::Error_code::CANCELLED, "stopped by the visitor after the stage 'validate'");
  }
  // Meshed in the solid's local frame, so that the mesh does not depend on the unit or the place.
  const Sweep_3::internal::Local_frame frame = Sweep_3::internal::move_to_local_frame(solid);
  Sweep_3::internal::Solid_sweep_settings<Point_3> settings = Sweep_3::internal::solid_sweep_settings<Point_3>(np);
  Sweep_3::internal::settings_to_local(settings, frame);
  Sweep_3::Hexahedral_mesh_3<Point_3> hexahedra = Sweep_3::internal::sweep_solid(solid, settings, report, visitor);
  for(Point_3& p : hexahedra.points()) p = frame.to_world(p);
  return hexahedra;
}

} // namespace CGAL

#endif // CGAL_MAKE_SWEEP_MESH_3_H
