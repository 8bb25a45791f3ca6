// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_WRITE_MSH_H
#define CGAL_SWEEP_MESHER_3_IO_WRITE_MSH_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/IO/File_encoding.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Binary_blocks.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Number_text.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace IO {

namespace internal {

struct Msh_bounding_box
{
  std::array<double, 3> min{{ std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::infinity() }};
  std::array<double, 3> max{{ -std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity() }};

  void add(const std::array<double, 3>& p)
  {
    for(int i = 0; i < 3; ++i)
    {
      min[i] = (std::min)(min[i], p[i]);
      max[i] = (std::max)(max[i], p[i]);
    }
  }
  bool is_empty() const { return min[0] > max[0]; }
};


// The numbers of the $Entities, $Nodes and $Elements sections, as text (separated by spaces and
// newlines) or as binary (size_t counts and tags, int entity tags and types, doubles: MSH 4.1
// binary with data size 8, no separators).
class Msh_fields
{
public:
  Msh_fields(std::ostream& os, bool binary) : os_(os), binary_(binary), sink_(os) {}
  void count(std::size_t v) { if(binary_) sink_.put(std::uint64_t(v)); else { space(); write_number(os_, v); } }
  void tag(int v) { if(binary_) sink_.put(std::int32_t(v)); else { space(); os_ << v; } }
  void real(double v) { if(binary_) sink_.put(v); else { space(); write_number(os_, v); } }
  void box(const Msh_bounding_box& b)
  {
    const bool empty = b.is_empty(); // an entity without nodes: any finite box will do
    for(int i = 0; i < 3; ++i) real(empty ? 0. : b.min[i]);
    for(int i = 0; i < 3; ++i) real(empty ? 0. : b.max[i]);
  }
  void end_line() { if(!binary_) os_.put('\n'); first_ = true; }
  // Before "$End...": the binary data ends with a newline.
  void end_section() { sink_.flush(); if(binary_) os_.put('\n'); first_ = true; }

private:
  void space() { if(!first_) os_.put(' '); first_ = false; }
  std::ostream& os_;
  bool binary_;
  Binary_sink sink_;
  bool first_ = true;
};

} // namespace internal

namespace internal {

// The file's bytes to `os`; `filename` names the output in messages.
template <class Point_3>
void write_MSH_to(std::ostream& os, const std::string& filename,
                  const Hexahedral_mesh_3<Point_3>& mesh,
                  File_encoding encoding)
{
  const bool binary = encoding == File_encoding::BINARY;
  internal::check_mesh_for_output(mesh, filename);

  const std::size_t number_of_vertices = mesh.number_of_vertices();
  std::vector<std::array<double, 3> > coordinates;
  coordinates.reserve(number_of_vertices);
  internal::Msh_bounding_box volume_box;
  for(const Point_3& p : mesh.points())
  {
    coordinates.push_back({{ CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) }});
    volume_box.add(coordinates.back());
  }

  // Boundary quads grouped by tag, so that each surface entity is one element block.
  const std::array<Boundary_tag, 3> tags{{ Boundary_tag::SOURCE_CAP, Boundary_tag::TARGET_CAP,
                                           Boundary_tag::LINKING_SIDE }};
  const std::array<const char*, 3> physical_names{{ "source_cap", "target_cap", "linking_sides" }};
  std::array<std::vector<std::size_t>, 3> quads_of_tag;
  std::array<internal::Msh_bounding_box, 3> surface_box;
  for(std::size_t q = 0; q < mesh.boundary_quads().size(); ++q)
  {
    const auto& quad = mesh.boundary_quads()[q];
    const int t = static_cast<int>(quad.tag) - 1;
    if(t < 0 || t > 2)
      throw internal::output_error(filename, "boundary quadrilateral " + std::to_string(q) +
                                             " has an invalid tag " + std::to_string(t + 1));
    quads_of_tag[t].push_back(q);
    for(std::size_t v : quad.vertices)
      surface_box[t].add(coordinates[v]);
  }
  std::vector<int> present_surfaces; // indices into `tags`
  for(int t = 0; t < 3; ++t)
    if(!quads_of_tag[t].empty())
      present_surfaces.push_back(t);


  os << "$MeshFormat\n4.1 " << (binary ? 1 : 0) << ' ' << sizeof(double) << '\n';
  if(binary)
  {
    const std::int32_t one = 1; // tells the reader the byte order
    os.write(reinterpret_cast<const char*>(&one), sizeof(one));
    os.put('\n');
  }
  os << "$EndMeshFormat\n";

  // Only groups that have elements get a name: Gmsh would otherwise report empty groups.
  // (Always text, in both encodings.)
  // An assembly's parts are volumes 1, 2, ... (the hexahedra's block ids), each its own
  // physical volume "part k"; one solid is the physical volume "volume".
  const std::size_t volumes = mesh.number_of_blocks();
  std::vector<std::vector<std::size_t>> hexahedra_of_volume(volumes);
  for(std::size_t h = 0; h < mesh.number_of_hexahedra(); ++h) hexahedra_of_volume[mesh.block_id(h) - 1].push_back(h);
  os << "$PhysicalNames\n" << present_surfaces.size() + volumes << '\n';
  for(int t : present_surfaces)
    os << "2 " << static_cast<int>(tags[t]) << " \"" << physical_names[t] << "\"\n";
  if(volumes == 1) os << "3 1 \"volume\"\n";
  else
    for(std::size_t b = 1; b <= volumes; ++b) os << "3 " << b << " \"part " << b << "\"\n";
  os << "$EndPhysicalNames\n";

  internal::Msh_fields out(os, binary);
  // numPoints numCurves numSurfaces numVolumes, then per entity:
  // tag box numPhysicalTags physicalTags... numBoundingEntities boundingTags...
  os << "$Entities\n";
  out.count(0); out.count(0); out.count(present_surfaces.size()); out.count(volumes); out.end_line();
  for(int t : present_surfaces)
  {
    out.tag(static_cast<int>(tags[t])); out.box(surface_box[t]);
    out.count(1); out.tag(static_cast<int>(tags[t])); out.count(0); out.end_line();
  }
  for(std::size_t b = 1; b <= volumes; ++b)
  {
    // Every volume is listed as bounded by every surface group: the groups are by tag, not by part.
    out.tag(int(b)); out.box(volume_box); out.count(1); out.tag(int(b)); out.count(present_surfaces.size());
    for(int t : present_surfaces) out.tag(static_cast<int>(tags[t]));
    out.end_line();
  }
  out.end_section();
  os << "$EndEntities\n";

  // All nodes are classified on the volume entity; surface elements may refer to them.
  os << "$Nodes\n";
  if(number_of_vertices == 0)
  {
    out.count(0); out.count(0); out.count(0); out.count(0); out.end_line();
  }
  else
  {
    out.count(1); out.count(number_of_vertices); out.count(1); out.count(number_of_vertices); out.end_line();
    out.tag(3); out.tag(1); out.tag(0); out.count(number_of_vertices); out.end_line();
    for(std::size_t v = 0; v < number_of_vertices; ++v) { out.count(v + 1); out.end_line(); }
    for(const auto& c : coordinates) { out.real(c[0]); out.real(c[1]); out.real(c[2]); out.end_line(); }
  }
  out.end_section();
  os << "$EndNodes\n";

  const std::size_t number_of_hexahedra = mesh.number_of_hexahedra();
  const std::size_t number_of_elements = number_of_hexahedra + mesh.boundary_quads().size();
  std::size_t volume_blocks = 0;
  for(const auto& cells : hexahedra_of_volume) volume_blocks += cells.empty() ? 0 : 1;
  const std::size_t number_of_blocks = volume_blocks + present_surfaces.size();
  os << "$Elements\n";
  out.count(number_of_blocks); out.count(number_of_elements); out.count(number_of_elements > 0 ? 1 : 0);
  out.count(number_of_elements); out.end_line();
  const int msh_hexahedron = 5;
  const int msh_quadrangle = 3;
  for(std::size_t b = 0; b < volumes; ++b)
  {
    if(hexahedra_of_volume[b].empty()) continue;
    out.tag(3); out.tag(int(b + 1)); out.tag(msh_hexahedron); out.count(hexahedra_of_volume[b].size()); out.end_line();
    for(std::size_t h : hexahedra_of_volume[b])
    {
      out.count(h + 1);
      for(std::size_t v : mesh.hexahedra()[h]) out.count(v + 1);
      out.end_line();
    }
  }
  std::size_t element_tag = number_of_hexahedra + 1;
  for(int t : present_surfaces)
  {
    out.tag(2); out.tag(static_cast<int>(tags[t])); out.tag(msh_quadrangle); out.count(quads_of_tag[t].size());
    out.end_line();
    for(std::size_t q : quads_of_tag[t])
    {
      out.count(element_tag++);
      for(std::size_t v : mesh.boundary_quads()[q].vertices) out.count(v + 1);
      out.end_line();
    }
  }
  out.end_section();
  os << "$EndElements\n";

}
} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` in the Gmsh MSH 4.1 format, binary (the default: counts and tags as 8-byte
/// size_t, entity tags and element types as 4-byte int, coordinates as doubles, in the machine's
/// byte order, which the format's header records) or ASCII.
///
/// - One discrete volume entity (tag 1, physical group 3D tag 1 "volume") holds all nodes and
///   the hexahedra (element type 5, node order of `Hexahedral_mesh_3`, which is Gmsh's). An
///   assembly's mesh (`Hexahedral_mesh_3::block_ids()` not empty) has one volume entity and one
///   physical volume "part k" per block k instead, each holding its hexahedra; all nodes are
///   still classified on volume 1.
/// - One discrete surface entity per boundary tag present in the mesh; its tag and its 2D
///   physical group tag are the `Boundary_tag` value: 1 "source_cap", 2 "target_cap",
///   3 "linking_sides". The boundary quadrilaterals (element type 3, outward oriented) go to
///   the entity of their tag.
/// - Node tags are vertex indices + 1; hexahedron `h` has element tag `h + 1`, the boundary
///   quadrilaterals follow, grouped by tag.
///
/// Cell fields are not written to MSH files (see `write_VTU()`).
/// The file is replaced atomically: on failure an existing file of that name is untouched.
///
/// \tparam Point_3 a point type whose coordinates `CGAL::to_double()` accepts
/// \throws Sweep_error with `Error_code::IO_ERROR` if the file cannot be written, or if the
///         mesh has an out-of-range vertex index or a non-finite coordinate.
///
/// \sa `write_hexahedral_mesh()`, `write_VTU()`, `write_MEDIT()`
template <class Point_3>
void write_MSH(const std::string& filename, const Hexahedral_mesh_3<Point_3>& mesh,
               File_encoding encoding = File_encoding::BINARY)
{
  internal::Atomic_output_file file(filename);
  internal::write_MSH_to(file.stream(), filename, mesh, encoding);
  file.commit();
}

/// \ingroup PkgSweepMesher3IO
/// The same to a stream, for example a `std::ostringstream` or a file the caller opened (in
/// binary mode for the binary encoding); the stream's state is checked at the end.
/// \throws Sweep_error with `Error_code::IO_ERROR` as the version on a file name, or when the
///         stream fails.
template <class Point_3>
void write_MSH(std::ostream& os, const Hexahedral_mesh_3<Point_3>& mesh,
               File_encoding encoding = File_encoding::BINARY)
{
  internal::write_MSH_to(os, "the output stream", mesh, encoding);
  os.flush();
  if(!os) throw Sweep_error(Error_code::IO_ERROR, "the output stream failed while write_MSH() wrote to it");
}

} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_WRITE_MSH_H
