// A disc swept round a quarter bend, written in every supported format and converted to a
// CGAL::Linear_cell_complex_for_combinatorial_map<3>.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3.h>
#include <CGAL/Sweep_mesher_3/IO/write_hexahedral_mesh.h>
#include <CGAL/Sweep_mesher_3/Linear_cell_complex_conversion.h>
#include <CGAL/Sweep_mesher_3/Periodic_band_sides.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>

#include <cmath>
#include <functional>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Sweep_3::Function_surface_3<K, std::function<Point_3(const Point_2&)>> Surface;
typedef CGAL::Linear_cell_complex_for_combinatorial_map<3> LCC;
namespace SW = CGAL::Sweep_3;

int main(int argc, char** argv)
{
  const std::string basename = argc > 1 ? argv[1] : "bent_rod";
  const double pi = std::acos(-1.), radius = 0.5, bend_radius = 1.5;

  // The section point (x, y) of the disc after turning by t * 90 degrees about the line
  // x = bend_radius, z = 0 (parallel to y).
  const auto bent = [=](double x, double y, double t) {
    const double a = pi / 2 * t;
    return Point_3(bend_radius + (x - bend_radius) * std::cos(a), y, (bend_radius - x) * std::sin(a));
  };
  const Surface source([=](const Point_2& p) { return bent(radius * p.x(), radius * p.y(), 0.); });
  const Surface target([=](const Point_2& p) { return bent(radius * p.x(), radius * p.y(), 1.); });
  const Surface band([=](const Point_2& st) {
    return bent(radius * std::cos(2 * pi * st.x()), radius * std::sin(2 * pi * st.x()), st.y());
  });

  CGAL::Surface_mesh<Point_3> disc;
  SW::make_disc_o_grid(disc, source, 4, 3, K());

  CGAL::Sweep_mesher_3<Surface> mesher;
  mesher.set_source_cap(disc);
  std::vector<double> s;
  std::vector<Point_2> target_loop;
  for(std::size_t v : mesher.source_boundary_loops().front())
  {
    const Point_2 uv = mesher.source_parameter(v);
    s.push_back(std::atan2(uv.y(), uv.x()) / (2 * pi));
    target_loop.push_back(uv);
  }
  mesher.set_target_cap(target, {target_loop});
  mesher.add_linking_band(SW::make_periodic_band_sides(band, s, s, SW::uniform_levels(12), 4, K()));

  try
  {
    const auto mesh = mesher.mesh();
    for(const char* extension : {".vtu", ".msh", ".mesh"})
    {
      SW::IO::write_hexahedral_mesh(basename + extension, mesh);
      std::cout << "wrote " << basename + extension << std::endl;
    }
    LCC lcc;
    const std::size_t volumes = SW::convert_to_linear_cell_complex(mesh, lcc);
    std::cout << mesh.number_of_hexahedra() << " hexahedra, " << mesh.number_of_vertices() << " vertices, "
              << mesh.boundary_quads().size() << " boundary quadrilaterals; the LCC has " << volumes
              << " volumes and " << lcc.number_of_vertex_attributes() << " vertices" << std::endl;
    return volumes == mesh.number_of_hexahedra() && lcc.is_valid() ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch(const SW::Sweep_error& e)
  {
    std::cerr << "sweep_write_formats: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
