// Paper example 4: a loft between elliptical sections that vary in size, become circular half
// way and end rotated by 90 degrees. Meshed without any smoothing; prints the quality summary
// and writes the mesh (default elliptic_loft.vtu; .msh and .mesh also work).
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
  const std::string output = argc > 1 ? argv[1] : "elliptic_loft.vtu";
  const double pi = std::acos(-1.), height = 4.;
  const double a0 = 1.2, b0 = 0.8, a1 = 1.05, b1 = 0.7, r_half = 0.9; // semi-axes, middle radius
  const std::size_t m = 16;                                           // layers of hexahedra

  // Semi-axes along the sweep: quadratic through the source, the circular middle and the target.
  const auto through = [](double v0, double v_half, double v1, double t) {
    return v0 * (1 - t) * (1 - 2 * t) + 4 * v_half * t * (1 - t) + v1 * t * (2 * t - 1);
  };
  const auto section = [=](double s, double t) { // point s in [0,1) of the section at t in [0,1]
    const double a = through(a0, r_half, a1, t), b = through(b0, r_half, b1, t);
    const double x = a * std::cos(2 * pi * s), y = b * std::sin(2 * pi * s), turn = pi / 2 * t;
    return Point_3(x * std::cos(turn) - y * std::sin(turn), x * std::sin(turn) + y * std::cos(turn), height * t);
  };

  // Source cap z = 0 parameterized by (x, y); target cap at z = height, rotated and shrunk.
  const Surface source([](const Point_2& p) { return Point_3(p.x(), p.y(), 0.); });
  const Surface target([=](const Point_2& p) { // the source ellipse scaled to (a1, b1), turned by 90 degrees
    return Point_3(-b1 / b0 * p.y(), a1 / a0 * p.x(), height);
  });
  const Surface band([=](const Point_2& st) { return section(st.x(), st.y()); });

  // Step 1: an O-grid of the source ellipse (8 x 6 central block, 3 rings).
  CGAL::Surface_mesh<Point_3> source_mesh;
  SW::make_ellipse_o_grid(source_mesh, source, a0, b0, 8, 6, 3, 0.64, K());

  // The boundary loop's band parameter s and its target parameters.
  CGAL::Sweep_mesher_3<Surface> mesher;
  mesher.set_source_cap(source_mesh);
  std::vector<double> s;
  std::vector<Point_2> target_loop;
  for(std::size_t v : mesher.source_boundary_loops().front())
  {
    const Point_2 uv = mesher.source_parameter(v);
    s.push_back(std::atan2(uv.y() / b0, uv.x() / a0) / (2 * pi));
    target_loop.push_back(Point_2(a0 * std::cos(2 * pi * s.back()), b0 * std::sin(2 * pi * s.back())));
  }
  mesher.set_target_cap(target, {target_loop});
  mesher.add_linking_band(SW::make_periodic_band_sides(band, s, s, SW::uniform_levels(m), 4, K()));

  try
  {
    const auto mesh = mesher.mesh();
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    std::cout << "Paper example 4: elliptic loft with caps rotated by 90 degrees\n";
    SW::print_quality_summary(std::cout, quality);
    SW::IO::write_hexahedral_mesh(output, mesh, {{"scaled_jacobian", SW::scaled_jacobians(mesh)}});
    std::cout << "wrote " << output << " (" << mesh.number_of_vertices() << " vertices)" << std::endl;
    return quality.number_of_inverted == 0 ? EXIT_SUCCESS : 3;
  }
  catch(const SW::Sweep_error& e)
  {
    std::cerr << "sweep_elliptic_loft: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
