// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_WRITE_MSH_H
#define CGAL_SWEEP_MESHER_3_IO_WRITE_MSH_H

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Number_text.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cstddef>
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

inline std::ostream& operator<<(std::ostream& os, const Msh_bounding_box& box)
{
  if(box.is_empty()) // an entity without nodes: any finite box will do
    return os << "0 0 0 0 0 0";
  return os << box.min[0] << ' ' << box.min[1] << ' ' << box.min[2] << ' '
            << box.max[0] << ' ' << box.max[1] << ' ' << box.max[2];
}

} // namespace internal

/// \ingroup PkgSweepMesher3Ref
/// Writes `mesh` in the Gmsh MSH 4.1 ASCII format.
///
/// - One discrete volume entity (tag 1, physical group 3D tag 1 "volume") holds all nodes and
///   the hexahedra (element type 5, node order of `Hexahedral_mesh_3`, which is Gmsh's).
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
template <class Point_3>
void write_MSH(const std::string& filename, const Hexahedral_mesh_3<Point_3>& mesh)
{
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

  internal::Atomic_output_file file(filename);
  std::ostream& os = file.stream();

  os << "$MeshFormat\n4.1 0 " << sizeof(double) << "\n$EndMeshFormat\n";

  // Only groups that have elements get a name: Gmsh would otherwise report empty groups.
  os << "$PhysicalNames\n" << present_surfaces.size() + 1 << '\n';
  for(int t : present_surfaces)
    os << "2 " << static_cast<int>(tags[t]) << " \"" << physical_names[t] << "\"\n";
  os << "3 1 \"volume\"\n$EndPhysicalNames\n";

  // numPoints numCurves numSurfaces numVolumes, then per entity:
  // tag box numPhysicalTags physicalTags... numBoundingEntities boundingTags...
  os << "$Entities\n0 0 " << present_surfaces.size() << " 1\n";
  for(int t : present_surfaces)
    os << static_cast<int>(tags[t]) << ' ' << surface_box[t] << " 1 " << static_cast<int>(tags[t])
       << " 0\n";
  os << "1 " << volume_box << " 1 1 " << present_surfaces.size();
  for(int t : present_surfaces)
    os << ' ' << static_cast<int>(tags[t]);
  os << "\n$EndEntities\n";

  // All nodes are classified on the volume entity; surface elements may refer to them.
  os << "$Nodes\n";
  if(number_of_vertices == 0)
    os << "0 0 0 0\n";
  else
  {
    os << "1 " << number_of_vertices << " 1 " << number_of_vertices << '\n'
       << "3 1 0 " << number_of_vertices << '\n';
    for(std::size_t v = 0; v < number_of_vertices; ++v)
      os << v + 1 << '\n';
    for(const auto& c : coordinates)
    {
      internal::write_number(os, double(c[0]));
      os.put(' ');
      internal::write_number(os, double(c[1]));
      os.put(' ');
      internal::write_number(os, double(c[2]));
      os.put('\n');
    }
  }
  os << "$EndNodes\n";

  const std::size_t number_of_hexahedra = mesh.number_of_hexahedra();
  const std::size_t number_of_elements = number_of_hexahedra + mesh.boundary_quads().size();
  const std::size_t number_of_blocks = (number_of_hexahedra > 0 ? 1 : 0) + present_surfaces.size();
  os << "$Elements\n" << number_of_blocks << ' ' << number_of_elements << ' '
     << (number_of_elements > 0 ? 1 : 0) << ' ' << number_of_elements << '\n';
  const int msh_hexahedron = 5;
  const int msh_quadrangle = 3;
  if(number_of_hexahedra > 0)
  {
    os << "3 1 " << msh_hexahedron << ' ' << number_of_hexahedra << '\n';
    for(std::size_t h = 0; h < number_of_hexahedra; ++h)
    {
      internal::write_number(os, h + 1);
      for(std::size_t v : mesh.hexahedra()[h])
      {
        os.put(' ');
        internal::write_number(os, v + 1);
      }
      os.put('\n');
    }
  }
  std::size_t element_tag = number_of_hexahedra + 1;
  for(int t : present_surfaces)
  {
    os << "2 " << static_cast<int>(tags[t]) << ' ' << msh_quadrangle << ' ' << quads_of_tag[t].size()
       << '\n';
    for(std::size_t q : quads_of_tag[t])
    {
      os << element_tag++;
      for(std::size_t v : mesh.boundary_quads()[q].vertices)
        os << ' ' << v + 1;
      os << '\n';
    }
  }
  os << "$EndElements\n";

  file.commit();
}

} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_WRITE_MSH_H
