// Tests of Linking_side_mesh.h, the structured meshes of the linking sides (section 2.3):
// transfinite interpolation (its sides reproduced, affine invariance, the refusals) and
// mesh_linking_side() lifting by phi; and of Sweep_levels_assembly.h, which chains the side
// grids of a band into the level loops of section 2.4 and matches them to the caps' loops:
// assemble_sweep_boundary() on the band of a straight cylinder, given from another start node
// and in the other direction than the source loop, and its refusals.
#include "sweep_test_checks.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Sweep_mesher_3/Linking_side.h>
#include <CGAL/Sweep_mesher_3/Parametric_surfaces_3.h>
#include <CGAL/Sweep_mesher_3/Periodic_band_sides.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Linking_side_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Sweep_levels_assembly.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace SW = CGAL::Sweep_3;
typedef CGAL::Simple_cartesian<double> K;

namespace {

std::vector<Eigen::Vector2d> polyline(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::vector<double>& s)
{
  std::vector<Eigen::Vector2d> p;
  for(double x : s) p.push_back((1 - x) * a + x * b);
  return p;
}

void test_transfinite_interpolation()
{
  const Eigen::Vector2d c00(0, 0), c10(2, 0), c01(0, 1), c11(2, 1);
  const std::vector<double> even = {0, 0.25, 0.5, 0.75, 1}, graded = {0, 0.1, 0.3, 0.6, 1}, levels = {0, 0.5, 1};
  { // equal spacing: the bilinear grid
    const auto grid = SW::transfinite_interpolation(polyline(c00, c10, even), polyline(c10, c11, levels),
                                                    polyline(c01, c11, even), polyline(c00, c01, levels));
    SWEEP_CHECK(grid.size() == 15);
    for(std::size_t k = 0; k < 3; ++k)
      for(std::size_t i = 0; i < 5; ++i)
        SWEEP_CHECK((grid[k * 5 + i] - Eigen::Vector2d(2 * even[i], levels[k])).norm() <= 1e-15);
  }
  { // different spacing on opposite sides: sides reproduced, interior between them
    const auto bottom = polyline(c00, c10, even), top = polyline(c01, c11, graded);
    const auto grid = SW::transfinite_interpolation(bottom, polyline(c10, c11, levels), top, polyline(c00, c01, levels));
    for(std::size_t i = 0; i < 5; ++i)
    {
      SWEEP_CHECK(grid[i] == bottom[i]);
      SWEEP_CHECK(grid[10 + i] == top[i]);
      SWEEP_CHECK(std::abs(grid[5 + i][0] - (bottom[i][0] + top[i][0]) / 2) <= 1e-14);
    }
  }
  { // affine invariance: TFI of an affine image of the sides is the affine image of the TFI
    Eigen::Matrix2d A;
    A << 1.2, 0.4, -0.3, 0.9;
    const Eigen::Vector2d b(5, -2);
    const auto image = [&](std::vector<Eigen::Vector2d> p) { for(auto& x : p) x = A * x + b; return p; };
    const auto sides = std::vector<std::vector<Eigen::Vector2d>>{polyline(c00, c10, graded), polyline(c10, c11, levels),
                                                                 polyline(c01, c11, even), polyline(c00, c01, levels)};
    const auto grid = SW::transfinite_interpolation(sides[0], sides[1], sides[2], sides[3]);
    const auto mapped = SW::transfinite_interpolation(image(sides[0]), image(sides[1]), image(sides[2]), image(sides[3]));
    for(std::size_t n = 0; n < grid.size(); ++n) SWEEP_CHECK((mapped[n] - (A * grid[n] + b)).norm() <= 1e-13);
  }
  // Opposite sides with unequal counts, sides that do not meet, too few levels.
  SWEEP_CHECK_THROWS_WITH(SW::transfinite_interpolation(polyline(c00, c10, even), polyline(c10, c11, levels),
                                                        polyline(c01, c11, {0, 0.5, 1}), polyline(c00, c01, levels)),
                          "the bottom (source) side has 5 nodes but the top (target) side has 3");
  SWEEP_CHECK_THROWS_WITH(SW::transfinite_interpolation(polyline(c00, c10, even), polyline(c10, c11, levels),
                                                        polyline(c01, c11 + Eigen::Vector2d(0, 0.1), even), polyline(c00, c01, levels)),
                          "do not meet at its target-right corner");
  SWEEP_CHECK_THROWS_WITH(SW::transfinite_interpolation(polyline(c00, c10, even), {c10}, polyline(c00, c10, even), {c00}),
                          "m >= 1");

  // Lifting by phi: a side on a tilted plane.
  typedef SW::Plane_surface_3<K> Plane;
  const Plane plane(K::Point_3(1, 2, 3), K::Vector_3(1, 0, 1), K::Vector_3(0, 2, 0));
  SW::Linking_side<Plane> side{plane, {}, {}, {}, {}};
  for(double s : even) { side.bottom.push_back(K::Point_2(s, 0)); side.top.push_back(K::Point_2(s, 1)); }
  for(double t : levels) { side.left.push_back(K::Point_2(0, t)); side.right.push_back(K::Point_2(1, t)); }
  const SW::Structured_side_grid grid = SW::mesh_linking_side(side, K());
  SWEEP_CHECK(grid.columns == 5 && grid.levels == 3);
  SWEEP_CHECK((grid.point(4, 2) - Eigen::Vector3d(2, 4, 4)).norm() <= 1e-15);
  SWEEP_CHECK((grid.point(2, 1) - Eigen::Vector3d(1.5, 3, 3.5)).norm() <= 1e-15);
}

const double pi = std::acos(-1.);
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

// The band phi(s, t) = (cos 2 pi s, sin 2 pi s, z0 + 2 t) of the straight cylinder over the unit
// circle, from z = z0 to z = z0 + 2.
auto cylinder_band(double z0)
{
  return SW::make_function_surface<K>([z0](const Point_2& st) {
    return Point_3(std::cos(2 * pi * st.x()), std::sin(2 * pi * st.x()), z0 + 2 * st.y());
  });
}
typedef decltype(cylinder_band(0.)) Band;

// The source cap: the O-grid of the unit disc (2 x 2 block, 2 rings, 8 boundary nodes) in the plane z = 0.
SW::Cap_quad_mesh disc_cap()
{
  Mesh mesh;
  SW::make_disc_o_grid(mesh, SW::Plane_surface_3<K>(Point_3(0, 0, 0), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0)),
                       2, 2, K());
  const auto uv = mesh.property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
  return SW::make_cap_quad_mesh(mesh, mesh.points(), uv, K());
}

// The grids of the 4 sides of a cylinder band whose column c is source loop node loop_node(c), m = 3.
template <class Loop_node>
std::vector<SW::Structured_side_grid> band_grids(const SW::Cap_quad_mesh& cap, double z0, Loop_node loop_node)
{
  const std::vector<std::size_t>& loop = cap.boundary_loops[0];
  std::vector<double> s;
  for(std::size_t c = 0; c < loop.size(); ++c)
  {
    const Eigen::Vector2d& uv = cap.uv[loop[loop_node(c)]];
    s.push_back(std::atan2(uv[1], uv[0]) / (2 * pi));
  }
  std::vector<SW::Structured_side_grid> grids;
  for(const SW::Linking_side<Band>& side : SW::make_periodic_band_sides(cylinder_band(z0), s, s, SW::uniform_levels(3), 4, K()))
    grids.push_back(SW::mesh_linking_side(side, K()));
  return grids;
}

void test_assemble_sweep_boundary()
{
  const SW::Cap_quad_mesh cap = disc_cap();
  SWEEP_CHECK(cap.boundary_loops.size() == 1 && cap.boundary_loops[0].size() == 8);
  const std::vector<std::size_t>& loop = cap.boundary_loops[0];
  const std::size_t n = loop.size();
  // The target cap at z = 2, its loop given from source node 5 backwards.
  std::vector<std::vector<Eigen::Vector2d>> target_uv(1);
  std::vector<std::vector<Eigen::Vector3d>> target_points(1);
  for(std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d& uv = cap.uv[loop[(5 + n - i) % n]];
    target_uv[0].push_back(uv);
    target_points[0].push_back(Eigen::Vector3d(uv[0], uv[1], 2));
  }
  const double tolerance = 1e-9;

  struct Case
  {
    const char* name;
    std::vector<SW::Structured_side_grid> grids;
    std::vector<std::size_t> expected_side_of_edge;
  };
  const std::vector<Case> cases = {
    // column c is loop node (c + 3) mod 8: edge j is segment (j + 5) mod 8, sides of 2 segments each
    {"rotated", band_grids(cap, 0., [n](std::size_t c) { return (c + 3) % n; }), {2, 3, 3, 0, 0, 1, 1, 2}},
    // column c is loop node (8 - c) mod 8: edge j is segment (7 - j) mod 8
    {"reversed", band_grids(cap, 0., [n](std::size_t c) { return (n - c) % n; }), {3, 3, 2, 2, 1, 1, 0, 0}}};
  for(const Case& c : cases)
  {
    SWEEP_CHECK(c.grids.size() == 4 && c.grids[0].columns == 3 && c.grids[0].levels == 4);
    const SW::Sweep_boundary boundary = SW::assemble_sweep_boundary(cap, {c.grids}, target_uv, target_points, tolerance);
    SWEEP_CHECK(boundary.levels.intervals == 3 && boundary.levels.loop_nodes == 8 && boundary.levels.nodes.size() == 32);
    SWEEP_CHECK(boundary.target_uv.size() == 1 && boundary.target_uv[0].size() == 8);
    SWEEP_CHECK(boundary.side_patch_of_edge.size() == 1 && boundary.side_patch_of_edge[0] == c.expected_side_of_edge);
    double worst = 0;
    for(std::size_t j = 0; j < n; ++j)
    {
      const Eigen::Vector2d& uv = cap.uv[loop[j]];
      // Level 0 is the source mesh's boundary, level m the target's, both exactly; the target
      // parameter of source node j is the target loop's node (5 - j) mod 8.
      SWEEP_CHECK(boundary.levels.node(0, j) == cap.points[loop[j]]);
      SWEEP_CHECK(boundary.levels.node(3, j) == Eigen::Vector3d(uv[0], uv[1], 2));
      SWEEP_CHECK(boundary.target_uv[0][j] == target_uv[0][(5 + n - j) % n]);
      SWEEP_CHECK(boundary.target_uv[0][j] == uv);
      for(std::size_t k = 1; k < 3; ++k)
        worst = std::max(worst, (boundary.levels.node(k, j) - Eigen::Vector3d(uv[0], uv[1], 2. * double(k) / 3.)).norm());
    }
    SWEEP_CHECK(worst <= 1e-12);
    if(!(worst <= 1e-12)) std::cerr << c.name << ": inner level nodes off by " << worst << std::endl;
  }

  // Refusals: a band whose bottom is not the source loop, a target loop not at the band's top,
  // and more bands than loops.
  const std::vector<SW::Structured_side_grid> raised = band_grids(cap, 0.5, [](std::size_t c) { return c; });
  try { SW::assemble_sweep_boundary(cap, {raised}, target_uv, target_points, tolerance); SWEEP_CHECK(false); }
  catch(const SW::Sweep_error& e)
  {
    SWEEP_CHECK(e.code() == SW::Error_code::LOOP_MISMATCH);
    SWEEP_CHECK(std::string(e.what()).find("boundary loop 0 of the source cap (8 nodes) matches the bottom of no linking band") == 0);
  }
  const std::vector<SW::Structured_side_grid> straight = band_grids(cap, 0., [](std::size_t c) { return c; });
  std::vector<std::vector<Eigen::Vector3d>> higher = target_points;
  for(auto& x : higher[0]) x[2] = 2.5;
  try { SW::assemble_sweep_boundary(cap, {straight}, target_uv, higher, tolerance); SWEEP_CHECK(false); }
  catch(const SW::Sweep_error& e)
  {
    SWEEP_CHECK(e.code() == SW::Error_code::LOOP_MISMATCH);
    SWEEP_CHECK(std::string(e.what()).find("the top of linking band 0 (8 nodes) matches no boundary loop of the target cap") == 0);
  }
  SWEEP_CHECK_THROWS_WITH(SW::assemble_sweep_boundary(cap, {straight, straight}, target_uv, target_points, tolerance),
                          "the source cap has 1 boundary loop(s), the target cap 1, and 2 linking band(s) were given");
}

// Levels spaced by height (Linking_side::height_direction): a side between the planes z = 0 and
// z = 1 whose profile is a wall rounded into the top by a fillet of radius r = u (none at u = 0,
// a quarter circle at u = 1). Its left and right edges have their nodes at the heights k / m; respaced by arc length
// the inner columns blend the two edges' arc-length fractions and leave those heights, by height
// they keep them.
void test_levels_by_height()
{
  const auto height_of = [](double r, double s) { // along the profile, by arc length s
    return s <= 1 - r ? s : 1 - r + r * std::sin((s - (1 - r)) / r);
  };
  const auto length = [](double r) { return 1 - r + pi / 2 * r; };
  const auto side_surface = SW::make_function_surface<K>([&](const Point_2& uv) {
    const double r = uv.x(), s = uv.y() * length(r);
    const double y = s <= 1 - r ? 0. : -r + r * std::cos((s - (1 - r)) / r);
    return Point_3(uv.x(), y, height_of(r, s));
  });
  const auto v_at_height = [&](double r, double z) { // the inverse of height_of, as a fraction
    const double s = z <= 1 - r ? z : 1 - r + r * std::asin((z - (1 - r)) / r);
    return s / length(r);
  };
  const std::size_t columns = 5, m = 4;
  SW::Linking_side<decltype(side_surface)> side{side_surface, {}, {}, {}, {}, SW::Level_spacing::ARC_LENGTH};
  for(std::size_t i = 0; i < columns; ++i)
  {
    side.bottom.push_back(Point_2(double(i) / (columns - 1), 0));
    side.top.push_back(Point_2(double(i) / (columns - 1), 1));
  }
  for(std::size_t k = 0; k <= m; ++k)
  {
    side.left.push_back(Point_2(0, v_at_height(0, double(k) / m)));
    side.right.push_back(Point_2(1, v_at_height(1, double(k) / m)));
  }
  const auto worst_height_error = [&](const SW::Structured_side_grid& grid) {
    double worst = 0;
    for(std::size_t k = 0; k <= m; ++k)
      for(std::size_t i = 0; i < columns; ++i) worst = std::max(worst, std::abs(grid.point(i, k).z() - double(k) / m));
    return worst;
  };
  const double by_arc_length = worst_height_error(SW::mesh_linking_side(side, K()));
  side.height_direction = std::array<double, 3>{0, 0, 1};
  const double by_height = worst_height_error(SW::mesh_linking_side(side, K()));
  std::cout << "levels off their heights: by arc length " << by_arc_length << ", by height " << by_height << std::endl;
  SWEEP_CHECK(by_arc_length > 0.02);
  SWEEP_CHECK(by_height <= 0.002);
}

} // namespace

int main()
{
  test_transfinite_interpolation();
  test_assemble_sweep_boundary();
  test_levels_by_height();
  return sweep_test::finish("test_linking_side_mesh");
}
