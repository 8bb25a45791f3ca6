// Several solids that touch, one conformal hexahedral mesh: CGAL::make_assembly_sweep_mesh_3().
// Two pins stand on a plate; their end discs are imprinted on the plate's top (the parts were
// exported from a CAD kernel's fragment, so the touching faces have the same triangles).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/IO/write_hexahedral_mesh.h>
#include <CGAL/make_assembly_sweep_mesh_3.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace SW = CGAL::Sweep_3;

int main(int argc, char** argv)
{
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty())
    for(const char* part : {"part1.off", "part2.off", "part3.off"}) files.push_back(std::string("data/assemblies/pins_on_plate/") + part);
  std::vector<CGAL::Surface_mesh<K::Point_3>> parts(files.size());
  for(std::size_t p = 0; p < files.size(); ++p)
    if(!CGAL::IO::read_polygon_mesh(files[p], parts[p]))
    {
      std::cerr << files[p] << ": not a polygon mesh" << std::endl;
      return EXIT_FAILURE;
    }
  try
  {
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<K::Point_3> hexahedra =
      CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::sweep_report(report));
    // The VTU file has each cell's part as BlockId (1, 2, 3), for ParaView's "Color by".
    SW::IO::write_hexahedral_mesh("assembly_hexahedra.vtu", hexahedra, {{"scaled_jacobian", SW::scaled_jacobians(hexahedra)}});
    std::cout << hexahedra.number_of_hexahedra() << " hexahedra, " << hexahedra.number_of_vertices() << " vertices, min scaled Jacobian "
              << SW::compute_quality_summary(hexahedra).min_scaled_jacobian << "\nmeshing order:";
    for(std::size_t p : report.meshing_order) std::cout << " part " << p + 1;
    std::cout << std::endl;
    for(const SW::Assembly_interface_report& shared : report.interfaces)
      std::cout << "parts " << shared.first_part + 1 << " and " << shared.second_part + 1 << ": " << shared.role << ", "
                << shared.quadrilaterals << " quadrilaterals inside the mesh" << std::endl;
  }
  catch(const SW::Sweep_error& e) // a part is invalid, or the parts do not fit together: the message names them
  {
    std::cerr << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
