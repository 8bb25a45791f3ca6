// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_WRITE_VTU_H
#define CGAL_SWEEP_MESHER_3_IO_WRITE_VTU_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/IO/File_encoding.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Binary_blocks.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Number_text.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace IO {

/// \ingroup PkgSweepMesher3IO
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

namespace internal {

// Whether the connectivity and offsets fit VTK's Int32 (half the bytes of Int64): vertex
// indices below 2^31 and 8 h offsets below 2^31, true of every mesh of fewer than 268 million
// hexahedra.
template <class Point_3>
bool VTU_indices_fit_Int32(const Hexahedral_mesh_3<Point_3>& mesh)
{
  const std::size_t largest = std::size_t(std::numeric_limits<std::int32_t>::max());
  return mesh.number_of_vertices() <= largest && 8 * mesh.number_of_hexahedra() <= largest;
}

// The index `v` as the VTU file's integer type.
template <class Sink>
void put_VTU_index(Sink& sink, std::size_t v, bool int32)
{
  if(int32)
    sink.put(std::int32_t(v));
  else
    sink.put(std::int64_t(v));
}

// The raw appended blocks of a binary VTU file, in the order of the DataArrays' offsets: each a
// UInt64 byte count, then the bytes.
template <class Point_3>
void write_VTU_appended_data(std::ostream& os, const Hexahedral_mesh_3<Point_3>& mesh,
                             const std::vector<Cell_scalar_field>& cell_fields)
{
  const std::size_t n = mesh.number_of_vertices(), h = mesh.number_of_hexahedra();
  os << "  <AppendedData encoding=\"raw\">\n   _";
  {
    internal::Binary_sink sink(os);
    sink.put(std::uint64_t(24 * n));
    for(const Point_3& p : mesh.points())
    {
      sink.put(double(CGAL::to_double(p.x())));
      sink.put(double(CGAL::to_double(p.y())));
      sink.put(double(CGAL::to_double(p.z())));
    }
    const bool int32 = VTU_indices_fit_Int32(mesh);
    const std::size_t index_bytes = int32 ? 4 : 8;
    sink.put(std::uint64_t(8 * index_bytes * h));
    for(const auto& hexahedron : mesh.hexahedra())
      for(std::size_t v : hexahedron) put_VTU_index(sink, v, int32);
    sink.put(std::uint64_t(index_bytes * h));
    for(std::size_t k = 0; k < h; ++k) put_VTU_index(sink, 8 * (k + 1), int32);
    sink.put(std::uint64_t(h));
    for(std::size_t k = 0; k < h; ++k) sink.put(std::uint8_t(12)); // VTK_HEXAHEDRON
    for(const Cell_scalar_field& field : cell_fields)
    {
      sink.put(std::uint64_t(8 * h));
      for(double value : field.values) sink.put(value);
    }
    if(!mesh.block_ids().empty())
    {
      sink.put(std::uint64_t(4 * h));
      for(std::size_t b : mesh.block_ids()) sink.put(std::int32_t(b));
    }
  }
  os << "\n  </AppendedData>\n";
}

// The file's bytes to `os`; `filename` names the output in messages.
template <class Point_3>
void write_VTU_to(std::ostream& os, const std::string& filename,
                  const Hexahedral_mesh_3<Point_3>& mesh,
                  const std::vector<Cell_scalar_field>& cell_fields,
                  File_encoding encoding)
{
  internal::check_mesh_for_output(mesh, filename);
  internal::check_cell_fields(cell_fields, mesh.number_of_hexahedra(), filename);

  const bool binary = encoding == File_encoding::BINARY;
  const std::size_t n = mesh.number_of_vertices(), h = mesh.number_of_hexahedra();

  // Appended blocks, in order: each a UInt64 byte count, then the bytes.
  std::size_t next_offset = 0;
  const auto array = [&](const char* type, const std::string& name, int components, std::size_t bytes) {
    os << "<DataArray type=\"" << type << "\" Name=\"" << internal::xml_escaped(name) << "\"";
    if(components > 1) os << " NumberOfComponents=\"" << components << "\"";
    if(binary)
    {
      os << " format=\"appended\" offset=\"" << next_offset << "\"/>\n";
      next_offset += sizeof(std::uint64_t) + bytes;
    }
    else
      os << " format=\"ascii\">\n";
  };
  const char* const end_ascii_array = "        </DataArray>\n";

  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
     << (binary && !internal::is_little_endian() ? "BigEndian" : "LittleEndian") << "\" header_type=\"UInt64\">\n"
     << "  <UnstructuredGrid>\n"
     << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << h << "\">\n";

  os << "      <Points>\n        ";
  array("Float64", "Points", 3, 24 * n);
  if(!binary)
  {
    for(const Point_3& p : mesh.points())
    {
      os << "          ";
      internal::write_point(os, p);
      os.put('\n');
    }
    os << end_ascii_array;
  }
  os << "      </Points>\n";

  const bool int32 = internal::VTU_indices_fit_Int32(mesh);
  const char* const index_type = int32 ? "Int32" : "Int64";
  const std::size_t index_bytes = int32 ? 4 : 8;
  os << "      <Cells>\n        ";
  array(index_type, "connectivity", 1, 8 * index_bytes * h);
  if(!binary)
  {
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
    os << end_ascii_array;
  }
  os << "        ";
  array(index_type, "offsets", 1, index_bytes * h);
  if(!binary)
  {
    for(std::size_t k = 0; k < h; ++k)
    {
      os << "          ";
      internal::write_number(os, 8 * (k + 1));
      os.put('\n');
    }
    os << end_ascii_array;
  }
  os << "        ";
  array("UInt8", "types", 1, h);
  if(!binary)
  {
    for(std::size_t k = 0; k < h; ++k)
      os << "          12\n"; // VTK_HEXAHEDRON
    os << end_ascii_array;
  }
  os << "      </Cells>\n";

  const bool has_blocks = !mesh.block_ids().empty();
  if(!cell_fields.empty() || has_blocks)
  {
    os << "      <CellData Scalars=\"" << internal::xml_escaped(cell_fields.empty() ? std::string("BlockId") : cell_fields.front().name) << "\">\n";
    for(const Cell_scalar_field& field : cell_fields)
    {
      os << "        ";
      array("Float64", field.name, 1, 8 * h);
      if(binary) continue;
      for(double value : field.values)
      {
        os << "          ";
        internal::write_number(os, value);
        os.put('\n');
      }
      os << end_ascii_array;
    }
    if(has_blocks)
    {
      // An assembly's part of each hexahedron (1 + its position in the input).
      os << "        ";
      array("Int32", "BlockId", 1, 4 * h);
      if(!binary)
      {
        for(std::size_t b : mesh.block_ids())
        {
          os << "          ";
          internal::write_number(os, b);
          os.put('\n');
        }
        os << end_ascii_array;
      }
    }
    os << "      </CellData>\n";
  }

  os << "    </Piece>\n"
     << "  </UnstructuredGrid>\n";
  if(binary) write_VTU_appended_data(os, mesh, cell_fields);
  os << "</VTKFile>\n";

}
} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` as a VTK XML UnstructuredGrid (`.vtu`): the hexahedra as VTK_HEXAHEDRON cells
/// (type 12, the node order of `Hexahedral_mesh_3`; connectivity and offsets as Int32, or Int64
/// for meshes of more than 2^31 - 1 vertices or 2^28 hexahedra), the points as doubles, and one Float64
/// cell-data array per entry of `cell_fields`, then, for an assembly's mesh, the Int32 array
/// `BlockId` (`Hexahedral_mesh_3::block_ids()`). `File_encoding::BINARY` (the default) puts the
/// arrays in one raw appended block (UInt64 sizes, the machine's byte order, as VTK, ParaView and
/// meshio read it); `File_encoding::ASCII` writes them as text in full double precision.
/// Boundary quadrilaterals are not written (use `write_MSH()` or `write_MEDIT()` for them).
///
/// The file is replaced atomically: on failure an existing file of that name is untouched.
///
/// \tparam Point_3 a point type whose coordinates `CGAL::to_double()` accepts
/// \throws Sweep_error with `Error_code::IO_ERROR` if the file cannot be written, if a field
///         does not have exactly one finite value per hexahedron, or if the mesh has an
///         out-of-range vertex index or a non-finite coordinate.
///
/// \sa `write_hexahedral_mesh()`, `write_MSH()`, `write_MEDIT()`, `Cell_scalar_field`
template <class Point_3>
void write_VTU(const std::string& filename,
               const Hexahedral_mesh_3<Point_3>& mesh,
               const std::vector<Cell_scalar_field>& cell_fields = {},
               File_encoding encoding = File_encoding::BINARY)
{
  internal::Atomic_output_file file(filename);
  internal::write_VTU_to(file.stream(), filename, mesh, cell_fields, encoding);
  file.commit();
}

/// \ingroup PkgSweepMesher3IO
/// The same to a stream, for example a `std::ostringstream` or a file the caller opened (in
/// binary mode for the binary encoding); the stream's state is checked at the end.
/// \throws Sweep_error with `Error_code::IO_ERROR` as the version on a file name, or when the
///         stream fails.
template <class Point_3>
void write_VTU(std::ostream& os, const Hexahedral_mesh_3<Point_3>& mesh,
               const std::vector<Cell_scalar_field>& cell_fields = {},
               File_encoding encoding = File_encoding::BINARY)
{
  internal::write_VTU_to(os, "the output stream", mesh, cell_fields, encoding);
  os.flush();
  if(!os) throw Sweep_error(Error_code::IO_ERROR, "the output stream failed while write_VTU() wrote to it");
}

} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_WRITE_VTU_H
