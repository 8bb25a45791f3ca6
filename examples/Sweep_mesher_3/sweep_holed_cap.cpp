// A tube: the source cap is an annulus (a cap with one hole), swept upwards while turning by
// 60 degrees. Each of the two loops gets its own band of linking sides.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/IO/write_hexahedral_mesh.h>
#include <CGAL/Sweep_mesher_3/Periodic_band_sides.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>

#include <cmath>
#include <functional>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Sweep_3::Function_surface_3<K, std::function<Point_3(const Point_2&)>> Surface;
namespace SW = CGAL::Sweep_3;

int main(int argc, char** argv)
{
  const std::string output = argc > 1 ? argv[1] : "twisted_tube.vtu";
  const double pi = std::acos(-1.), inner_radius = 0.5, height = 2., twist = pi / 3;
  const std::size_t m = 10;

  // (x, y) at height t of the sweep, turned by t * twist.
  const auto turned = [=](double x, double y, double t) {
    const double a = twist * t;
    return Point_3(x * std::cos(a) - y * std::sin(a), x * std::sin(a) + y * std::cos(a), height * t);
  };
  const Surface source([=](const Point_2& p) { return turned(p.x(), p.y(), 0.); });
  const Surface target([=](const Point_2& p) { return turned(p.x(), p.y(), 1.); });

  CGAL::Surface_mesh<Point_3> annulus;
  SW::make_annulus_polar_grid(annulus, source, inner_radius, 1., 32, 4, K());

  CGAL::Sweep_mesher_3<Surface> mesher;
  mesher.set_source_cap(annulus);
  std::vector<std::vector<Point_2>> target_loops;
  for(const auto& loop : mesher.source_boundary_loops()) // outer loop and hole
  {
    const Point_2 first = mesher.source_parameter(loop.front());
    const double radius = std::hypot(first.x(), first.y());
    const Surface band([=](const Point_2& st) {
      return turned(radius * std::cos(2 * pi * st.x()), radius * std::sin(2 * pi * st.x()), st.y());
    });
    std::vector<double> s;
    target_loops.emplace_back();
    for(std::size_t v : loop)
    {
      const Point_2 uv = mesher.source_parameter(v);
      s.push_back(std::atan2(uv.y(), uv.x()) / (2 * pi));
      target_loops.back().push_back(uv); // the target shares the source's parameters
    }
    mesher.add_linking_band(SW::make_periodic_band_sides(band, s, s, SW::uniform_levels(m), 4, K()));
  }
  mesher.set_target_cap(target, target_loops);

  try
  {
    const auto mesh = mesher.mesh();
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    std::cout << "Annulus swept with a twist of 60 degrees: " << mesher.source_boundary_loops().size()
              << " boundary loops\n";
    SW::print_quality_summary(std::cout, quality);
    SW::IO::write_hexahedral_mesh(output, mesh, {{"scaled_jacobian", SW::scaled_jacobians(mesh)}});
    std::cout << "wrote " << output << std::endl;
    return quality.number_of_inverted == 0 ? EXIT_SUCCESS : 3;
  }
  catch(const SW::Sweep_error& e)
  {
    std::cerr << "sweep_holed_cap: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
