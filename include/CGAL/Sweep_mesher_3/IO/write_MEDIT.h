// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_WRITE_MEDIT_H
#define CGAL_SWEEP_MESHER_3_IO_WRITE_MEDIT_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Number_text.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/number_utils.h>

#include <cstddef>
#include <ostream>
#include <string>

namespace CGAL {
namespace Sweep_3 {
namespace IO {

namespace internal {

// The file's bytes to `os`; `filename` names the output in messages.
template <class Point_3>
void write_MEDIT_to(std::ostream& os, const std::string& filename, const Hexahedral_mesh_3<Point_3>& mesh)
{
  internal::check_mesh_for_output(mesh, filename);

  os << "MeshVersionFormatted 2\n\nDimension 3\n\n";

  os << "Vertices\n" << mesh.number_of_vertices() << '\n';
  for(const Point_3& p : mesh.points())
  {
    internal::write_point(os, p);
    os << " 0\n";
  }

  if(!mesh.boundary_quads().empty())
  {
    os << "\nQuadrilaterals\n" << mesh.boundary_quads().size() << '\n';
    for(const auto& quad : mesh.boundary_quads())
    {
      for(std::size_t v : quad.vertices)
        os << v + 1 << ' ';
      os << static_cast<int>(quad.tag) << '\n';
    }
  }

  if(mesh.number_of_hexahedra() > 0)
  {
    os << "\nHexahedra\n" << mesh.number_of_hexahedra() << '\n';
    for(std::size_t h = 0; h < mesh.number_of_hexahedra(); ++h)
    {
      for(std::size_t v : mesh.hexahedra()[h])
        os << v + 1 << ' ';
      os << mesh.block_id(h) << '\n'; // the part of an assembly, 1 for one solid
    }
  }

  os << "\nEnd\n";
}
} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` in the ASCII MEDIT format (`.mesh`, `MeshVersionFormatted 2`, i.e.\ double
/// precision coordinates): `Vertices` with reference 0, `Quadrilaterals` (the boundary
/// quadrilaterals, outward oriented) with the `Boundary_tag` value as reference (1 source cap,
/// 2 target cap, 3 linking sides), `Hexahedra` with their block id as reference (1 for one solid, the part's number in an
/// assembly). Indices are 1-based.
///
/// MEDIT lists the nodes of a hexahedron as one face, then the opposite face with node `i+4`
/// joined to node `i`: the same order as `Hexahedral_mesh_3` (VTK_HEXAHEDRON), so the cells
/// are written unpermuted; meshio reads them back into the same VTK-order cells.
/// The file is replaced atomically: on failure an existing file of that name is untouched.
///
/// \tparam Point_3 a point type whose coordinates `CGAL::to_double()` accepts
/// \throws Sweep_error with `Error_code::IO_ERROR` if the file cannot be written, or if the
///         mesh has an out-of-range vertex index or a non-finite coordinate.
///
/// \sa `write_hexahedral_mesh()`, `write_VTU()`, `write_MSH()`
template <class Point_3>
void write_MEDIT(const std::string& filename, const Hexahedral_mesh_3<Point_3>& mesh)
{
  internal::Atomic_output_file file(filename);
  internal::write_MEDIT_to(file.stream(), filename, mesh);
  file.commit();
}

/// \ingroup PkgSweepMesher3IO
/// The same to a stream, for example a `std::ostringstream` or a file the caller opened (in
/// binary mode for the binary encoding); the stream's state is checked at the end.
/// \throws Sweep_error with `Error_code::IO_ERROR` as the version on a file name, or when the
///         stream fails.
template <class Point_3>
void write_MEDIT(std::ostream& os, const Hexahedral_mesh_3<Point_3>& mesh)
{
  internal::write_MEDIT_to(os, "the output stream", mesh);
  os.flush();
  if(!os) throw Sweep_error(Error_code::IO_ERROR, "the output stream failed while write_MEDIT() wrote to it");
}

} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_WRITE_MEDIT_H
