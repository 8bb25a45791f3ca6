// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_LINEAR_CELL_COMPLEX_CONVERSION_H
#define CGAL_SWEEP_MESHER_3_LINEAR_CELL_COMPLEX_CONVERSION_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

namespace internal {

template <class Target_point, class Source_point>
Target_point convert_point_for_lcc(const Source_point& p)
{
  if constexpr(std::is_convertible<Source_point, Target_point>::value)
    return Target_point(p);
  else
  {
    typedef typename CGAL::Kernel_traits<Source_point>::Kernel Source_kernel;
    typedef typename CGAL::Kernel_traits<Target_point>::Kernel Target_kernel;
    return CGAL::Cartesian_converter<Source_kernel, Target_kernel>()(p);
  }
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Adds the hexahedra of `mesh` to the 3D linear cell complex `lcc` (for example a
/// `CGAL::Linear_cell_complex_for_combinatorial_map<3,3>`), one 3-cell per hexahedron, and
/// 3-sews every face shared by two hexahedra, so that the boundary quadrilaterals of the
/// mesh are exactly the 3-free faces. `lcc` is not cleared first; its previous content is not
/// sewn to the new cells.
///
/// One vertex attribute is created per mesh vertex and shared by all the cells around it.
/// Each hexahedron goes through `lcc.make_hexahedron()`, whose vertex order differs from
/// VTK's: with mesh cell `c` (VTK order, `c[i+4]` above `c[i]`) the call is
/// `make_hexahedron(c[0], c[1], c[2], c[3], c[7], c[4], c[5], c[6])`. The faces then have the
/// orientation CGAL gives a positively oriented tetrahedron in `import_from_triangulation_3()`:
/// the face `(c[0], c[1], c[2], c[3])` keeps its order (its right-hand normal points into the
/// cell).
///
/// Shared faces are found from the vertex indices of `mesh`, not by comparing coordinates,
/// so coincident but distinct vertices are never sewn.
///
/// \pre `mesh` is conforming and consistently oriented: every face is shared by at most two
///      hexahedra, which traverse it in opposite directions, and every vertex index is valid.
/// \returns the number of 3-cells created, i.e. `mesh.number_of_hexahedra()`.
template <class Point_3, class LCC>
std::size_t convert_to_linear_cell_complex(const Hexahedral_mesh_3<Point_3>& mesh, LCC& lcc)
{
  static_assert(LCC::dimension == 3 && LCC::ambient_dimension == 3,
                "convert_to_linear_cell_complex() needs a 3D linear cell complex embedded in 3D");
  typedef typename LCC::Dart_handle Dart_handle;
  typedef typename LCC::Vertex_attribute_handle Vertex_attribute_handle;
  typedef typename LCC::Point LCC_point;

  std::vector<Vertex_attribute_handle> vertex_handles;
  vertex_handles.reserve(mesh.number_of_vertices());
  for(const Point_3& p : mesh.points())
    vertex_handles.push_back(lcc.create_vertex_attribute(internal::convert_point_for_lcc<LCC_point>(p)));

  // A face waiting for its second cell: one of its darts and the mesh vertices at both ends.
  struct Unsewn_face
  {
    Dart_handle dart;
    std::size_t from, to;
    bool sewn;
  };
  std::map<std::array<std::size_t, 4>, Unsewn_face> faces; // key: sorted vertex indices

  for(const auto& c : mesh.hexahedra())
  {
    CGAL_precondition(std::all_of(c.begin(), c.end(),
                                  [&](std::size_t v) { return v < vertex_handles.size(); }));

    const Dart_handle cell = lcc.make_hexahedron(vertex_handles[c[0]], vertex_handles[c[1]],
                                                 vertex_handles[c[2]], vertex_handles[c[3]],
                                                 vertex_handles[c[7]], vertex_handles[c[4]],
                                                 vertex_handles[c[5]], vertex_handles[c[6]]);

    // Mesh index of the vertex a dart starts from: one of the 8 vertices of this cell.
    auto mesh_vertex = [&](Dart_handle d) -> std::size_t {
      const Vertex_attribute_handle a = lcc.vertex_attribute(d);
      for(std::size_t v : c)
        if(vertex_handles[v] == a)
          return v;
      CGAL_assertion(false);
      return c[0];
    };

    // Collect first: sewing while iterating over the cell would disturb the iterator's marks.
    std::vector<Dart_handle> face_darts;
    for(auto it = lcc.template one_dart_per_incident_cell<2, 3>(cell).begin(),
             end = lcc.template one_dart_per_incident_cell<2, 3>(cell).end(); it != end; ++it)
      face_darts.push_back(it);
    CGAL_assertion(face_darts.size() == 6);

    for(Dart_handle f : face_darts)
    {
      std::array<Dart_handle, 4> darts{{ f, lcc.next(f), lcc.next(lcc.next(f)), lcc.previous(f) }};
      std::array<std::size_t, 4> key;
      for(int i = 0; i < 4; ++i)
        key[i] = mesh_vertex(darts[i]);
      std::sort(key.begin(), key.end());

      auto inserted = faces.insert(std::make_pair(key, Unsewn_face{ f, mesh_vertex(f), mesh_vertex(lcc.next(f)), false }));
      if(inserted.second)
        continue;

      Unsewn_face& other = inserted.first->second;
      CGAL_precondition_msg(!other.sewn, "a face is shared by more than two hexahedra");
      // The two cells traverse the face in opposite directions: sew the dart running
      // other.to -> other.from to other.dart, as CGAL's import_from_triangulation_3() does.
      bool found = false;
      for(Dart_handle d : darts)
        if(mesh_vertex(d) == other.to && mesh_vertex(lcc.next(d)) == other.from)
        {
          lcc.template topo_sew<3>(other.dart, d);
          found = true;
          break;
        }
      CGAL_precondition_msg(found, "two hexahedra traverse a shared face in the same direction");
      CGAL_USE(found);
      other.sewn = true;
    }
  }
  return mesh.number_of_hexahedra();
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_LINEAR_CELL_COMPLEX_CONVERSION_H
