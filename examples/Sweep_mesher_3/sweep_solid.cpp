// A triangulated solid in, hexahedra out: the package's main entry, CGAL::make_sweep_mesh_3().
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3/IO/write_hexahedral_mesh.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/make_sweep_mesh_3.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace SW = CGAL::Sweep_3;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "data/toothed_prism.off";
  CGAL::Surface_mesh<K::Point_3> solid;
  if(!CGAL::IO::read_polygon_mesh(input, solid))
  {
    std::cerr << input << ": not a polygon mesh" << std::endl;
    return EXIT_FAILURE;
  }
  try
  {
    SW::Solid_sweep_report report;
    const SW::Hexahedral_mesh_3<K::Point_3> hexahedra =
      CGAL::make_sweep_mesh_3(solid, CGAL::parameters::element_size(0.25).sweep_report(report));
    // With each cell's scaled Jacobian, for ParaView.
    SW::IO::write_hexahedral_mesh("solid_hexahedra.vtu", hexahedra, {{"scaled_jacobian", SW::scaled_jacobians(hexahedra)}});
    std::cout << report.description << "\n" << hexahedra.number_of_hexahedra() << " hexahedra in " << report.layers
              << " layers, min scaled Jacobian " << SW::compute_quality_summary(hexahedra).min_scaled_jacobian << std::endl;
  }
  catch(const SW::Sweep_error& e) // not a solid, or not sweepable: the message says why
  {
    std::cerr << input << ": " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
