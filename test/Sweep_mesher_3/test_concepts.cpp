// The concepts are enough: the whole mesher runs with minimal archetypes of
// SweepMesherTraits_3 (only the documented types and functors) and ParametricSurface_3.
#include "sweep_test_checks.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/Periodic_band_sides.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>

#include <cmath>

namespace archetype {

// Model of SweepMesherTraits_3 with nothing but what the concept requires.
struct Traits
{
  typedef double FT;
  struct Point_2 { FT x = 0, y = 0; };
  struct Point_3 { FT x = 0, y = 0, z = 0; typedef archetype::Traits R; };

  struct Construct_point_2 { Point_2 operator()(FT x, FT y) const { return {x, y}; } };
  struct Construct_point_3 { Point_3 operator()(FT x, FT y, FT z) const { return {x, y, z}; } };
  struct Compute_x_2 { FT operator()(const Point_2& p) const { return p.x; } };
  struct Compute_y_2 { FT operator()(const Point_2& p) const { return p.y; } };
  struct Compute_x_3 { FT operator()(const Point_3& p) const { return p.x; } };
  struct Compute_y_3 { FT operator()(const Point_3& p) const { return p.y; } };
  struct Compute_z_3 { FT operator()(const Point_3& p) const { return p.z; } };

  Construct_point_2 construct_point_2_object() const { return {}; }
  Construct_point_3 construct_point_3_object() const { return {}; }
  Compute_x_2 compute_x_2_object() const { return {}; }
  Compute_y_2 compute_y_2_object() const { return {}; }
  Compute_x_3 compute_x_3_object() const { return {}; }
  Compute_y_3 compute_y_3_object() const { return {}; }
  Compute_z_3 compute_z_3_object() const { return {}; }
};

// Model of ParametricSurface_3: a cylinder of radius 1 seen as (angle, height) or a disc cap.
struct Cap_surface
{
  typedef Traits::Point_2 Point_2;
  typedef Traits::Point_3 Point_3;
  double height;
  Point_3 point(const Point_2& uv) const { return {uv.x, uv.y, height}; }
};

struct Band_surface
{
  typedef Traits::Point_2 Point_2;
  typedef Traits::Point_3 Point_3;
  Point_3 point(const Point_2& st) const
  {
    const double a = 2 * std::acos(-1.) * st.x;
    return {std::cos(a), std::sin(a), 2 * st.y};
  }
};

} // namespace archetype

int main()
{
  typedef archetype::Traits Traits;
  const Traits traits;
  CGAL::Surface_mesh<Traits::Point_3> source;
  CGAL::Sweep_3::make_disc_o_grid(source, archetype::Cap_surface{0.}, 3, 2, traits);

  CGAL::Sweep_mesher_3<archetype::Cap_surface, archetype::Band_surface, Traits> mesher(traits);
  mesher.set_source_cap(source);
  std::vector<double> s;
  std::vector<Traits::Point_2> target_loop;
  for(std::size_t v : mesher.source_boundary_loops().front())
  {
    const Traits::Point_2 uv = mesher.source_parameter(v);
    s.push_back(std::atan2(traits.compute_y_2_object()(uv), traits.compute_x_2_object()(uv)) / (2 * std::acos(-1.)));
    target_loop.push_back(uv);
  }
  mesher.set_target_cap(archetype::Cap_surface{2.}, {target_loop});
  mesher.add_linking_band(CGAL::Sweep_3::make_periodic_band_sides(archetype::Band_surface(), s, s,
                                                                  CGAL::Sweep_3::uniform_levels(5), 4, traits));
  const auto mesh = mesher.mesh();
  SWEEP_CHECK(mesh.number_of_hexahedra() == 5 * source.number_of_faces());
  SWEEP_CHECK(mesh.number_of_vertices() == 6 * source.number_of_vertices());
  const CGAL::Sweep_3::Quality_summary quality = CGAL::Sweep_3::compute_quality_summary(mesh, traits);
  SWEEP_CHECK(quality.number_of_inverted == 0);
  SWEEP_CHECK(quality.min_scaled_jacobian > 0.5);
  // A straight extrusion: layer k of node i lies at height 2k/5 above source node i.
  const std::size_t N = source.number_of_vertices();
  for(std::size_t k = 0; k <= 5; ++k)
    for(std::size_t i = 0; i < N; ++i)
    {
      const Traits::Point_3& p = mesh.points()[k * N + i];
      SWEEP_CHECK(std::abs(p.z - 0.4 * k) <= 1e-12);
      SWEEP_CHECK(std::abs(p.x - mesh.points()[i].x) <= 1e-12 && std::abs(p.y - mesh.points()[i].y) <= 1e-12);
    }
  return sweep_test::finish("test_concepts");
}
