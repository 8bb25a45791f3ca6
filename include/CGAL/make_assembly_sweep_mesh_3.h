// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_MAKE_ASSEMBLY_SWEEP_MESH_3_H
#define CGAL_MAKE_ASSEMBLY_SWEEP_MESH_3_H

#include <CGAL/license/Sweep_mesher_3.h>

// The entry for assemblies: several triangulated solids that touch along shared surfaces in,
// one conformal hexahedral mesh out.

#include <CGAL/make_sweep_mesh_3.h>
#include <CGAL/Sweep_mesher_3/Assembly_sweep_report.h>
#include <CGAL/Sweep_mesher_3/internal/Assembly/Assembly_sweep.h>

#include <iterator>
#include <string>
#include <vector>

namespace CGAL {

/// \ingroup PkgSweepMesher3Main
/// Meshes an assembly of solids with hexahedra, one sweep per solid, into one conformal mesh:
/// the nodes on a surface that two solids share are made once and used by both, the
/// quadrilaterals there are inside the mesh (not among its boundary quadrilaterals), and each
/// hexahedron's block id (`Sweep_3::Hexahedral_mesh_3::block_ids()`) is 1 + its solid's position
/// in `parts`.
///
/// Where two solids touch, their boundaries have the same triangles (the same three points,
/// turned the other way round), as a CAD kernel's fragment, or imprint and merge, exports them;
/// or they touch over planes, each triangulated on its own: they are then imprinted first (the
/// plane triangulated once for both, see the user manual). Supported today: each shared surface is a whole cap of at least one
/// of its two solids (the end face of a shaft on the face of a larger one: "cap imprinted on a
/// cap"; two shafts end to end: "cap of both"). The solid whose whole cap it is is meshed first;
/// the other takes those quadrilaterals into its source cap as they are and meshes the rest of
/// the cap around them. Surfaces shared by linking sides, caps imprinted on a target cap, and
/// solids that touch along curved faces without shared triangles are refused with
/// `Sweep_3::Error_code::ASSEMBLY_MISMATCH` and a message naming the parts.
///
/// Each solid is validated as by `make_sweep_mesh_3()`, and all are meshed in the local frame
/// of their common bounding box. The named parameters are those of `make_sweep_mesh_3()`
/// (applied to every solid; the default size is the assembly's bounding-box diagonal / 30,
/// lowered per solid for curved cap boundaries) but `source_near` and `target_near`, which the
/// shared surfaces decide; `sweep_report` takes a `Sweep_3::Assembly_sweep_report`.
///
/// \tparam TriangleMeshRange a range of models of `FaceListGraph` whose faces are triangles
/// \throws Sweep_3::Sweep_error naming the part ("part k", 1-based) when a part is invalid or
///         not sweepable, or the parts do not fit together as described
template <class TriangleMeshRange, class NamedParameters = parameters::Default_named_parameters>
Sweep_3::Hexahedral_mesh_3<typename GetGeomTraits<
  typename std::iterator_traits<typename TriangleMeshRange::const_iterator>::value_type, NamedParameters>::type::Point_3>
make_assembly_sweep_mesh_3(const TriangleMeshRange& parts, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename std::iterator_traits<typename TriangleMeshRange::const_iterator>::value_type TriangleMesh;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename Geom_traits::Point_3 Point_3;

  Sweep_3::Assembly_sweep_report own_report;
  Sweep_3::Assembly_sweep_report& report =
    *choose_parameter(get_parameter(np, Sweep_3::internal_np::sweep_report), &own_report);
  report = Sweep_3::Assembly_sweep_report();
  auto visitor_parameter = choose_parameter(get_parameter(np, internal_np::visitor), Sweep_3::Default_sweep_visitor());
  auto& visitor = Sweep_3::internal::unwrap_visitor(visitor_parameter);
  const bool validate = choose_parameter(get_parameter(np, Sweep_3::internal_np::validate_input), true);

  std::vector<Surface_mesh<Point_3>> solids;
  std::vector<Sweep_3::Solid_input_report> inputs;
  for(const TriangleMesh& tmesh : parts)
  {
    const auto vpm = get_const_property_map(vertex_point, tmesh);
    inputs.emplace_back();
    try { solids.push_back(Sweep_3::internal::copy_of_solid<Point_3>(tmesh, vpm, validate, inputs.back())); }
    catch(const Sweep_3::Sweep_error& e)
    {
      throw Sweep_3::Sweep_error(e.code(), "part " + std::to_string(solids.size() + 1) + ": " + e.what());
    }
  }
  if(solids.empty()) throw Sweep_3::Sweep_error(Sweep_3::Error_code::EMPTY_MESH, "an assembly needs at least one part");

  const Sweep_3::internal::Local_frame frame = Sweep_3::internal::move_to_local_frame(solids.begin(), solids.end());
  Sweep_3::internal::Solid_sweep_settings<Point_3> settings = Sweep_3::internal::solid_sweep_settings<Point_3>(np);
  Sweep_3::internal::settings_to_local(settings, frame);
  Bbox_3 box;
  for(const auto& solid : solids)
    for(auto v : solid.vertices()) box += solid.point(v).bbox();
  settings.default_size_diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                             CGAL::square(box.zmax() - box.zmin()));
  Sweep_3::internal::Assembly_sweep<Point_3, std::remove_reference_t<decltype(visitor)>> sweep(std::move(solids), settings, report, visitor);
  Sweep_3::Hexahedral_mesh_3<Point_3> hexahedra = sweep.run();
  for(std::size_t p = 0; p < inputs.size(); ++p)
  {
    report.parts[p].input = inputs[p];
    report.parts[p].input_reoriented = inputs[p].reoriented;
  }
  for(Point_3& p : hexahedra.points()) p = frame.to_world(p);
  return hexahedra;
}

} // namespace CGAL

#endif // CGAL_MAKE_ASSEMBLY_SWEEP_MESH_3_H
