// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_WRITE_SURFACE_FACES_H
#define CGAL_SWEEP_MESHER_3_IO_WRITE_SURFACE_FACES_H

#include <CGAL/license/Sweep_mesher_3.h>

// The faces a triangulated solid was split into, for a user to see what the recognition saw:
// the input triangles in a VTU file with the face of each triangle and its role in the sweep.
// Input: the solid and the face of each triangle (Surface_patches::face_patch). Output: an ASCII
// VTU file.

#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Number_text.h>

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace IO {

/// \ingroup PkgSweepMesher3IO
/// The role of a face of the solid's boundary in its sweep, as `write_surface_faces_VTU()` writes it.
enum class Surface_face_role : int
{
  UNASSIGNED = -1,  ///< no sweep was found (the faces at sharp edges)
  LINKING_FACE = 0, ///< a face of a band between the caps
  SOURCE_CAP = 1,   ///< the source cap
  TARGET_CAP = 2    ///< the target cap
};

/// \ingroup PkgSweepMesher3IO
/// Writes the triangles of `mesh` as a VTU file (ASCII, readable by ParaView, VTK and meshio) with
/// two integer cell arrays: `FaceId`, the face of each triangle ("face k" in the messages of
/// `find_sweep_topology()`), and `Role`, its `Surface_face_role`. Without `caps`
/// every role is `UNASSIGNED`. The file is replaced atomically: on failure an existing file of
/// that name is untouched.
///
/// \param filename the file to write
/// \param mesh the solid's boundary, without removed elements
/// \param face_of_triangle the face of each triangle, indexed by its index in `mesh`
///        (`Surface_patches::face_patch`, or `Solid_sweep_report::face_of_triangle`)
/// \param caps the source and target patches of the sweep, if one was found
/// \throws Sweep_error with code `Error_code::IO_ERROR` when the file cannot be written
/// \pre `mesh` has no removed elements and `face_of_triangle.size() == mesh.number_of_faces()`
///
/// \sa `write_VTU()`, `CGAL::Sweep_3::find_sweep_topology()`, `CGAL::Sweep_3::make_surface_patches()`
template <class Point_3>
void write_surface_faces_VTU(const std::string& filename, const Surface_mesh<Point_3>& mesh,
                             const std::vector<std::size_t>& face_of_triangle,
                             std::optional<std::pair<std::size_t, std::size_t>> caps = std::nullopt)
{
  CGAL_precondition(!mesh.has_garbage() && face_of_triangle.size() == mesh.number_of_faces());
  internal::Atomic_output_file file(filename);
  std::ostream& os = file.stream();
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <UnstructuredGrid>\n"
     << "    <Piece NumberOfPoints=\"" << mesh.number_of_vertices() << "\" NumberOfCells=\"" << mesh.number_of_faces()
     << "\">\n"
     << "      <Points>\n"
     << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(auto v : mesh.vertices())
  {
    os << "          ";
    internal::write_point(os, mesh.point(v));
    os.put('\n');
  }
  os << "        </DataArray>\n"
     << "      </Points>\n"
     << "      <Cells>\n"
     << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(auto f : mesh.faces())
  {
    os << "         ";
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
    {
      os.put(' ');
      internal::write_number(os, std::size_t(v));
    }
    os.put('\n');
  }
  os << "        </DataArray>\n"
     << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for(std::size_t k = 1; k <= mesh.number_of_faces(); ++k)
  {
    os << "          ";
    internal::write_number(os, 3 * k);
    os.put('\n');
  }
  os << "        </DataArray>\n"
     << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for(std::size_t k = 0; k < mesh.number_of_faces(); ++k) os << "          5\n"; // VTK_TRIANGLE
  os << "        </DataArray>\n"
     << "      </Cells>\n"
     << "      <CellData Scalars=\"FaceId\">\n"
     << "        <DataArray type=\"Int32\" Name=\"FaceId\" format=\"ascii\">\n";
  for(auto f : mesh.faces()) os << "          " << face_of_triangle[std::size_t(f)] << '\n';
  os << "        </DataArray>\n"
     << "        <DataArray type=\"Int32\" Name=\"Role\" format=\"ascii\">\n";
  for(auto f : mesh.faces())
  {
    Surface_face_role role = Surface_face_role::UNASSIGNED;
    if(caps)
    {
      const std::size_t p = face_of_triangle[std::size_t(f)];
      role = p == caps->first    ? Surface_face_role::SOURCE_CAP
             : p == caps->second ? Surface_face_role::TARGET_CAP
                                 : Surface_face_role::LINKING_FACE;
    }
    os << "          " << int(role) << '\n';
  }
  os << "        </DataArray>\n"
     << "      </CellData>\n"
     << "    </Piece>\n"
     << "  </UnstructuredGrid>\n"
     << "</VTKFile>\n";
  file.commit();
}

} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_WRITE_SURFACE_FACES_H
