// Through the installed headers: the main entry on a triangulated cube, and a straight
// extrusion of a disc between two planes by the class on parametric caps.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3.h>
#include <CGAL/Sweep_mesher_3/Periodic_band_sides.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/make_sweep_mesh_3.h>

#include <cmath>
#include <functional>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Sweep_3::Plane_surface_3<K> Plane;
typedef CGAL::Sweep_3::Function_surface_3<K, std::function<K::Point_3(const K::Point_2&)>> Band;

int main()
{
  CGAL::Surface_mesh<K::Point_3> cube;
  CGAL::make_hexahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(1, 1, 0), K::Point_3(0, 1, 0),
                        K::Point_3(0, 1, 1), K::Point_3(0, 0, 1), K::Point_3(1, 0, 1), K::Point_3(1, 1, 1), cube);
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);
  const auto grid = CGAL::make_sweep_mesh_3(cube, CGAL::parameters::element_size(0.25));
  std::cout << grid.number_of_hexahedra() << " hexahedra in the cube" << std::endl;
  if(grid.number_of_hexahedra() != 64) return 1;

  const double pi = std::acos(-1.);
  const Plane source(K::Point_3(0, 0, 0), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0));
  const Plane target(K::Point_3(0, 0, 1), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0));
  const Band band([pi](const K::Point_2& st) {
    return K::Point_3(std::cos(2 * pi * st.x()), std::sin(2 * pi * st.x()), st.y());
  });
  CGAL::Surface_mesh<K::Point_3> disc;
  CGAL::Sweep_3::make_disc_o_grid(disc, source, 2, 1, K());
  CGAL::Sweep_mesher_3<Plane, Band> mesher;
  mesher.set_source_cap(disc);
  std::vector<double> s;
  std::vector<K::Point_2> loop;
  for(std::size_t v : mesher.source_boundary_loops().front())
  {
    const K::Point_2 uv = mesher.source_parameter(v);
    s.push_back(std::atan2(uv.y(), uv.x()) / (2 * pi));
    loop.push_back(uv);
  }
  mesher.set_target_cap(target, {loop});
  mesher.add_linking_band(CGAL::Sweep_3::make_periodic_band_sides(band, s, s, CGAL::Sweep_3::uniform_levels(3), 4, K()));
  const auto mesh = mesher.mesh();
  std::cout << mesh.number_of_hexahedra() << " hexahedra" << std::endl;
  return mesh.number_of_hexahedra() == 3 * disc.number_of_faces() ? 0 : 1;
}
