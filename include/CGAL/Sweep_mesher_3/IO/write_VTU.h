// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_WRITE_VTU_H
#define CGAL_SWEEP_MESHER_3_IO_WRITE_VTU_H

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Number_text.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace IO {

/// \ingroup PkgSweepMesher3Ref
/// One value per hexahedron (for example a quality measure such as "scaled_jacobian"),
/// written as cell data by the writers that support it.
struct Cell_scalar_field
{
  std::string name;           ///< the array name in the file
  std::vector<double> values; ///< `values[h]` belongs to hexahedron `h`
};

namespace internal {

/// Every field must have a name and exactly one finite value per hexahedron: a shorter array
/// would be silently misaligned by readers, and ASCII "nan" is rejected by VTK's reader.
inline void check_cell_fields(const std::vector<Cell_scalar_field>& cell_fields,
                              std::size_t number_of_hexahedra, const std::string& filename)
{
  for(const Cell_scalar_field& field : cell_fields)
  {
    if(field.name.empty())
      throw output_error(filename, "a cell field has an empty name");
    if(field.values.size() != number_of_hexahedra)
      throw output_error(filename, "cell field '" + field.name + "' has " +
                                   std::to_string(field.values.size()) + " values but the mesh has " +
                                   std::to_string(number_of_hexahedra) + " hexahedra");
    for(std::size_t h = 0; h < field.values.size(); ++h)
      if(!std::isfinite(field.values[h]))
        throw output_error(filename, "cell field '" + field.name + "' has a non-finite value at hexahedron " +
                                     std::to_string(h));
  }
}

inline std::string xml_escaped(const std::string& text)
{
  std::string escaped;
  for(char c : text)
  {
    switch(c)
    {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      case '\'': escaped += "&apos;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Ref
/// Writes `mesh` as an ASCII VTK XML UnstructuredGrid (`.vtu`): the hexahedra as
/// VTK_HEXAHEDRON cells (type 12, the node order of `Hexahedral_mesh_3`), the points in full
/// double precision, and one Float64 cell-data array per entry of `cell_fields`.
/// Boundary quadrilaterals are not written (use `write_MSH()` or `write_MEDIT()` for them).
///
/// The file is replaced atomically: on failure an existing file of that name is untouched.
///
/// \tparam Point_3 a point type whose coordinates `CGAL::to_double()` accepts
/// \throws Sweep_error with `Error_code::IO_ERROR` if the file cannot be written, if a field
///         does not have exactly one finite value per hexahedron, or if the mesh has an
///         out-of-range vertex index or a non-finite coordinate.
template <class Point_3>
void write_VTU(const std::string& filename,
               const Hexahedral_mesh_3<Point_3>& mesh,
               const std::vector<Cell_scalar_field>& cell_fields = {})
{
  internal::check_mesh_for_output(mesh, filename);
  internal::check_cell_fields(cell_fields, mesh.number_of_hexahedra(), filename);

  internal::Atomic_output_file file(filename);
  std::ostream& os = file.stream();

  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\""
        " header_type=\"UInt64\">\n"
     << "  <UnstructuredGrid>\n"
     << "    <Piece NumberOfPoints=\"" << mesh.number_of_vertices() << "\" NumberOfCells=\""
     << mesh.number_of_hexahedra() << "\">\n";

  os << "      <Points>\n"
     << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(const Point_3& p : mesh.points())
  {
    os << "          ";
    internal::write_point(os, p);
    os.put('\n');
  }
  os << "        </DataArray>\n"
     << "      </Points>\n";

  os << "      <Cells>\n"
     << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(const auto& hexahedron : mesh.hexahedra())
  {
    os << "         ";
    for(std::size_t v : hexahedron)
    {
      os.put(' ');
      internal::write_number(os, v);
    }
    os.put('\n');
  }
  os << "        </DataArray>\n"
     << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for(std::size_t h = 0; h < mesh.number_of_hexahedra(); ++h)
  {
    os << "          ";
    internal::write_number(os, 8 * (h + 1));
    os.put('\n');
  }
  os << "        </DataArray>\n"
     << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for(std::size_t h = 0; h < mesh.number_of_hexahedra(); ++h)
    os << "          12\n"; // VTK_HEXAHEDRON
  os << "        </DataArray>\n"
     << "      </Cells>\n";

  if(!cell_fields.empty())
  {
    os << "      <CellData Scalars=\"" << internal::xml_escaped(cell_fields.front().name) << "\">\n";
    for(const Cell_scalar_field& field : cell_fields)
    {
      os << "        <DataArray type=\"Float64\" Name=\"" << internal::xml_escaped(field.name)
         << "\" format=\"ascii\">\n";
      for(double value : field.values)
      {
        os << "          ";
        internal::write_number(os, value);
        os.put('\n');
      }
      os << "        </DataArray>\n";
    }
    os << "      </CellData>\n";
  }

  os << "    </Piece>\n"
     << "  </UnstructuredGrid>\n"
     << "</VTKFile>\n";

  file.commit();
}

} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_WRITE_VTU_H
