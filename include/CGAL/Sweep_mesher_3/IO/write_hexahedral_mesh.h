// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_WRITE_HEXAHEDRAL_MESH_H
#define CGAL_SWEEP_MESHER_3_IO_WRITE_HEXAHEDRAL_MESH_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/write_MEDIT.h>
#include <CGAL/Sweep_mesher_3/IO/write_MSH.h>
#include <CGAL/Sweep_mesher_3/IO/write_VTU.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace IO {

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` in the format given by the extension of `filename` (case-insensitive):
/// `.vtu` (`write_VTU()`), `.msh` (`write_MSH()`, Gmsh 4.1) or `.mesh` (`write_MEDIT()`).
///
/// `cell_fields` are checked in every case (one finite value per hexahedron) but only the
/// `.vtu` format stores them; `.msh` and `.mesh` files are written without them. `encoding`
/// applies to `.vtu` and `.msh` (binary by default); `.mesh` is always text.
///
/// \throws Sweep_error with `Error_code::IO_ERROR` for an unknown extension and for any failure
///         of the chosen writer; an existing file of that name is then left untouched.
///
/// \sa `write_VTU()`, `write_MSH()`, `write_MEDIT()`
template <class Point_3>
void write_hexahedral_mesh(const std::string& filename,
                           const Hexahedral_mesh_3<Point_3>& mesh,
                           const std::vector<Cell_scalar_field>& cell_fields = {},
                           File_encoding encoding = File_encoding::BINARY)
{
  std::string extension = std::filesystem::path(filename).extension().string();
  for(char& c : extension)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));

  if(extension == ".vtu")
    write_VTU(filename, mesh, cell_fields, encoding);
  else if(extension == ".msh")
  {
    internal::check_cell_fields(cell_fields, mesh.number_of_hexahedra(), filename);
    write_MSH(filename, mesh, encoding);
  }
  else if(extension == ".mesh")
  {
    internal::check_cell_fields(cell_fields, mesh.number_of_hexahedra(), filename);
    write_MEDIT(filename, mesh);
  }
  else if(extension.empty())
    throw Sweep_error(Error_code::IO_ERROR,
                      "no output format for file '" + filename +
                      "': it has no extension; use .vtu, .msh or .mesh");
  else
    throw Sweep_error(Error_code::IO_ERROR,
                      "unknown output format '" + extension + "' for file '" + filename +
                      "'; use .vtu, .msh or .mesh");
}

} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_WRITE_HEXAHEDRAL_MESH_H
