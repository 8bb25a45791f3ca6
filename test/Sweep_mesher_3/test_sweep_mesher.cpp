// The whole pipeline on analytic solids: exactness on affine families, the paper's examples 3, 4
// and 6 in spirit, a holed cap with a twist, orientation, and every bad input of the foundation.
#include "sweep_test_checks.h"
#include "sweep_test_conformity.h"
#include "sweep_test_lofts.h"

#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>

#include <iostream>
#include <map>
#include <set>

using namespace sweep_test;
namespace SW = CGAL::Sweep_3;

namespace {

Surface_mesh disc_mesh(const Surface_function& cap, std::size_t n, std::size_t rings)
{
  Surface_mesh mesh;
  SW::make_disc_o_grid(mesh, Surface(cap), n, rings, K());
  return mesh;
}

double bounding_diagonal(const Hex_mesh& mesh)
{
  Eigen::Vector3d lo = to_vector(mesh.points().front()), hi = lo;
  for(const Point_3& p : mesh.points()) { lo = lo.cwiseMin(to_vector(p)); hi = hi.cwiseMax(to_vector(p)); }
  return (hi - lo).norm();
}

void check_valid(const Hex_mesh& mesh, double min_scaled_jacobian, const char* name)
{
  const SW::Quality_summary q = SW::compute_quality_summary(mesh);
  std::cout << name << ": " << mesh.number_of_hexahedra() << " hexahedra, min scaled Jacobian "
            << q.min_scaled_jacobian << ", mean " << q.mean_scaled_jacobian << ", inverted " << q.number_of_inverted << std::endl;
  SWEEP_CHECK(q.number_of_inverted == 0);
  SWEEP_CHECK(q.min_scaled_jacobian >= min_scaled_jacobian);
  check_conformity(mesh);
}

// Exactness: when the target cap and every level are affine images of the planar source, every
// projected and inner node is the exact image (section 2.2 and 2.4 reproduce affine maps).
void test_affine_family(const Affine_family& family, const char* name)
{
  const Loft loft = family.loft();
  const Surface_mesh source = disc_mesh(loft.source, 6, 4);
  const std::size_t m = 7;
  Mesher mesher;
  // The optimization of the hexahedra (on by default where the minimum is below 0.5, as the
  // stretched and sheared families here are) moves nodes off the exact images.
  SW::Hexahedral_optimization_options exact;
  exact.policy = SW::Mesh_optimization::NEVER;
  mesher.set_mesh_optimization(exact);
  const Hex_mesh mesh = sweep(loft, source, m, mesher);
  const std::size_t N = source.number_of_vertices();
  SWEEP_CHECK(mesh.number_of_vertices() == (m + 1) * N);
  SWEEP_CHECK(mesh.number_of_hexahedra() == m * source.number_of_faces());
  const double tolerance = 1e-10 * bounding_diagonal(mesh);
  double worst = 0;
  for(std::size_t k = 0; k <= m; ++k)
    for(std::size_t i = 0; i < N; ++i)
    {
      const Eigen::Vector3d expected = family.image(to_vector(mesher.source_point(i)), double(k) / m);
      worst = std::max(worst, (to_vector(mesh.points()[k * N + i]) - expected).norm());
    }
  std::cout << name << ": worst node error " << worst << " (tolerance " << tolerance << ")" << std::endl;
  SWEEP_CHECK(worst <= tolerance);
  // Planar source loops: Knupp's coordinates keep the 9x9 systems well conditioned.
  for(std::size_t k = 1; k < m; ++k)
  {
    SWEEP_CHECK(mesher.level_reports()[k].source_reciprocal_condition > 1e-4);
    SWEEP_CHECK(mesher.level_reports()[k].target_reciprocal_condition > 1e-4);
  }
  SWEEP_CHECK(mesher.parametric_map_fit().rms_residual < 1e-12);
  check_valid(mesh, 0.1, name);
}

void test_exactness()
{
  const double height = 2.;
  const auto lift = [height](double t) { return Eigen::Vector3d(0, 0, height * t); };
  const auto identity = [](double) { return Eigen::Matrix3d::Identity().eval(); };

  Affine_family translation{identity, [=](double t) { return Eigen::Vector3d(0.3 * t, -0.2 * t, height * t); }};
  test_affine_family(translation, "translation");

  for(double degrees : {30., 90., 180., -90.})
  {
    const double angle = degrees * pi / 180;
    Affine_family rotation{[angle](double t) { return rotation_about_z(angle * t); }, lift};
    rotation.target_uv_rotation = 0.7; // target parameters rotated too: catches a transposed A
    test_affine_family(rotation, ("rotation by " + std::to_string(int(degrees))).c_str());
  }

  Affine_family scaling{[](double t) { return Eigen::Vector3d(1 + t, 1 - 0.4 * t, 1).asDiagonal().toDenseMatrix(); }, lift};
  test_affine_family(scaling, "scaling");

  Affine_family shear{[](double t) { Eigen::Matrix3d A = Eigen::Matrix3d::Identity(); A(0, 1) = 0.5 * t; A(0, 2) = 0.3 * t; return A; }, lift};
  shear.target_uv_rotation = -1.1;
  test_affine_family(shear, "shear");

  Affine_family composition{[](double t) {
                              Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
                              S(0, 1) = 0.4 * t;
                              return (rotation_about_z(pi / 2 * t) * S * Eigen::Vector3d(1 + 0.5 * t, 1, 1).asDiagonal()).eval();
                            },
                            [=](double t) { return Eigen::Vector3d(0.5 * t * t, 0.2 * t, height * t); }};
  composition.radius = 3.;
  composition.target_uv_rotation = 2.;
  test_affine_family(composition, "rotation, shear, scaling and curved translation");
}

// Paper example 4: 0 inverted, minimum scaled Jacobian >= 0.5.
void test_elliptic_loft()
{
  const Loft loft = elliptic_loft();
  Surface_mesh source;
  SW::make_ellipse_o_grid(source, Surface(loft.source), source_semi_axes[0], source_semi_axes[1], 8, 6, 3, 0.64, K());
  Mesher mesher;
  const Hex_mesh mesh = sweep(loft, source, 16, mesher);
  check_valid(mesh, 0.5, "paper example 4 (elliptic loft)");
}

// Target nodes on the target surface z = H + top(x, y) to 1e-12: checked implicitly, without uv.
void check_on_graph(const Hex_mesh& mesh, std::size_t first, std::size_t count,
                    const std::function<double(double, double)>& z_of, const char* name)
{
  double worst = 0;
  for(std::size_t i = first; i < first + count; ++i)
  {
    const Point_3& p = mesh.points()[i];
    worst = std::max(worst, std::abs(p.z() - z_of(p.x(), p.y())));
  }
  std::cout << name << ": worst distance of target nodes to the target surface " << worst << std::endl;
  SWEEP_CHECK(worst <= 1e-12);
}

// A cylinder between the graphs z = bottom(x, y) and z = height + top(x, y).
void test_cylinder_with_curved_caps(const std::function<double(double, double)>& bottom,
                                    const std::function<double(double, double)>& top, const char* name)
{
  const double height = 2.5;
  const std::size_t m = 12;
  const Loft loft = cylinder_between_graphs(bottom, top, height);
  const Surface_mesh source = disc_mesh(loft.source, 6, 4);
  Mesher mesher;
  const Hex_mesh mesh = sweep(loft, source, m, mesher);
  check_valid(mesh, 0.2, name);
  const std::size_t N = source.number_of_vertices();
  check_on_graph(mesh, m * N, N, [&](double x, double y) { return height + top(x, y); }, name);
}

void test_curved_caps()
{
  // Example 3 in spirit: caps of different curvature, a convex dome and a concave dish.
  test_cylinder_with_curved_caps([](double x, double y) { return -0.35 * (1 - x * x - y * y); },
                                 [](double x, double y) { return -0.2 * (1 - x * x - y * y); },
                                 "caps of different curvature");
  // Example 6 in spirit: curved caps whose boundary loops are not planar.
  test_cylinder_with_curved_caps([](double x, double y) { return 0.3 * x * x - 0.25 * y; },
                                 [](double x, double y) { return 0.25 * x * y + 0.15 * y * y + 0.2 * x; },
                                 "curved caps, non-planar loops");
}

void test_holed_cap_and_orientation()
{
  const Loft loft = twisted_annulus(0.5, 2., pi / 3);
  Surface_mesh source;
  SW::make_annulus_polar_grid(source, Surface(loft.source), 0.5, 1., 32, 4, K());
  std::size_t reference_hexahedra = 0;
  {
    Mesher mesher;
    const Hex_mesh mesh = sweep(loft, source, 10, mesher);
    check_valid(mesh, 0.2, "twisted annulus");
    SWEEP_CHECK(mesher.source_boundary_loops().size() == 2);
    SWEEP_CHECK(!mesher.source_orientation_reversed());
    reference_hexahedra = mesh.number_of_hexahedra();
    // Boundary quads carry their tags: 128 per cap, 4 sides x 2 loops, 10 layers around.
    std::map<SW::Boundary_tag, std::size_t> count;
    std::set<std::size_t> patches;
    for(const auto& q : mesh.boundary_quads())
    {
      ++count[q.tag];
      if(q.tag == SW::Boundary_tag::LINKING_SIDE) patches.insert(q.patch);
    }
    SWEEP_CHECK(count[SW::Boundary_tag::SOURCE_CAP] == 128);
    SWEEP_CHECK(count[SW::Boundary_tag::TARGET_CAP] == 128);
    SWEEP_CHECK(count[SW::Boundary_tag::LINKING_SIDE] == 2 * 32 * 10);
    SWEEP_CHECK(patches.size() == 8);
  }
  { // Orientation: the same case with the source faces reversed still gives positive Jacobians.
    Mesher mesher;
    const Hex_mesh mesh = sweep(loft, reversed_copy(source), 10, mesher);
    SWEEP_CHECK(mesher.source_orientation_reversed());
    SWEEP_CHECK(mesh.number_of_hexahedra() == reference_hexahedra);
    check_valid(mesh, 0.2, "twisted annulus, reversed source mesh");
  }
  { // and so does a source mesh reversed on a downward sweep (caps swapped in z).
    Loft down = twisted_annulus(0.5, -2., -pi / 3);
    Mesher mesher;
    Surface_mesh down_source;
    SW::make_annulus_polar_grid(down_source, Surface(down.source), 0.5, 1., 32, 4, K());
    const Hex_mesh mesh = sweep(down, down_source, 10, mesher);
    SWEEP_CHECK(mesher.source_orientation_reversed());
    check_valid(mesh, 0.2, "twisted annulus swept downwards");
  }
}

// Step 1 from the user: a hand-made quad mesh of the square [-1, 1]^2 whose parameters live in a
// property of another name, swept into a box of height 1.5. Every node is exact.
void test_user_supplied_source_mesh()
{
  Surface_mesh square;
  auto param = square.add_property_map<Surface_mesh::Vertex_index, Point_2>("v:param").first;
  const int n = 4;
  std::vector<Surface_mesh::Vertex_index> grid;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      const double u = -1 + 2. * i / n, v = -1 + 2. * j / n;
      grid.push_back(square.add_vertex(Point_3(u, v, 0)));
      param[grid.back()] = Point_2(u, v);
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      square.add_face(grid[j * (n + 1) + i], grid[j * (n + 1) + i + 1], grid[(j + 1) * (n + 1) + i + 1], grid[(j + 1) * (n + 1) + i]);

  // The box's four sides as one periodic band: s runs round the square's perimeter.
  const auto perimeter = [](double s) {
    const double q = 4 * (s - std::floor(s));
    if(q < 1) return Eigen::Vector2d(-1 + 2 * q, -1);
    if(q < 2) return Eigen::Vector2d(1, -1 + 2 * (q - 1));
    if(q < 3) return Eigen::Vector2d(1 - 2 * (q - 2), 1);
    return Eigen::Vector2d(-1, 1 - 2 * (q - 3));
  };
  const auto s_of = [](const Eigen::Vector2d& p) {
    if(p[1] == -1 && p[0] < 1) return (p[0] + 1) / 8;
    if(p[0] == 1 && p[1] < 1) return 0.25 + (p[1] + 1) / 8;
    if(p[1] == 1 && p[0] > -1) return 0.5 + (1 - p[0]) / 8;
    return 0.75 + (1 - p[1]) / 8;
  };
  const Surface band([=](const Point_2& st) {
    const Eigen::Vector2d p = perimeter(st.x());
    return Point_3(p[0], p[1], 1.5 * st.y());
  });
  const Surface target([](const Point_2& p) { return Point_3(p.x(), p.y(), 1.5); });

  for(bool generic_overload : {false, true})
  {
    Mesher mesher;
    if(generic_overload) mesher.set_source_cap(square, square.points(), param);
    else mesher.set_source_cap(square, "v:param");
    std::vector<double> s;
    std::vector<Point_2> target_loop;
    for(std::size_t v : mesher.source_boundary_loops().front())
    {
      const Point_2 uv = mesher.source_parameter(v);
      s.push_back(s_of(Eigen::Vector2d(uv.x(), uv.y())));
      target_loop.push_back(uv);
    }
    mesher.set_target_cap(target, {target_loop});
    mesher.add_linking_band(SW::make_periodic_band_sides(band, s, s, SW::uniform_levels(3), 4, K()));
    const Hex_mesh mesh = mesher.mesh();
    SWEEP_CHECK(mesh.number_of_hexahedra() == 48);
    const std::size_t N = square.number_of_vertices();
    double worst = 0;
    for(std::size_t k = 0; k <= 3; ++k)
      for(std::size_t i = 0; i < N; ++i)
        worst = std::max(worst, (to_vector(mesh.points()[k * N + i]) - (to_vector(square.point(Surface_mesh::Vertex_index(i))) + Eigen::Vector3d(0, 0, 0.5 * k))).norm());
    SWEEP_CHECK(worst <= 1e-14);
    const SW::Quality_summary q = SW::compute_quality_summary(mesh);
    SWEEP_CHECK_NEAR(q.min_scaled_jacobian, 1., 1e-14);
    check_conformity(mesh);
  }
}

// The band parameter of each node of the source mesh's (only) boundary loop, in loop order.
std::vector<double> outer_loop_band_parameters(const Surface_mesh& source)
{
  const auto uv = source.property_map<Surface_mesh::Vertex_index, Point_2>("v:uv").first;
  const SW::Cap_quad_mesh cap = SW::make_cap_quad_mesh(source, source.points(), uv, K());
  std::vector<double> s;
  for(std::size_t v : cap.boundary_loops[0]) s.push_back(band_parameter_of_uv(cap.uv[v]));
  return s;
}

// Bad input: a specific message and error code, never a crash or NaN output.
void test_bad_input()
{
  const auto flat = [](double, double) { return 0.; };
  const Loft loft = cylinder_between_graphs(flat, flat, 2.);
  const Surface_mesh source = disc_mesh(loft.source, 3, 2);

  { // m < 1
    Mesher mesher;
    SWEEP_CHECK_THROWS_WITH(sweep(loft, source, 0, mesher), "at least 2 (m >= 1 layer of hexahedra)");
  }
  { // all boundary nodes collinear in uv: the 4x4 system of eq. 13 is singular
    Surface_mesh collinear = source;
    auto uv = collinear.property_map<Surface_mesh::Vertex_index, Point_2>("v:uv").first;
    Mesher mesher;
    for(auto v : collinear.vertices()) uv[v] = Point_2(uv[v].x(), 2 * uv[v].x() + 1e-14 * uv[v].y());
    mesher.set_source_cap(collinear);
    // The sides must still match the loop in 3D, so build them from the true parameters.
    std::vector<Point_2> target_loop;
    const std::vector<double> s = outer_loop_band_parameters(source);
    for(double si : s) target_loop.push_back(unit_circle(si));
    mesher.set_target_cap(Surface(loft.target), {target_loop});
    mesher.add_linking_band(SW::make_periodic_band_sides(Surface(loft.loops[0].band), s, s, SW::uniform_levels(4), 4, K()));
    SWEEP_CHECK_THROWS_WITH(mesher.mesh(), "collinear in its parameter space");
  }
  { // source and target loops of different sizes
    Mesher mesher;
    mesher.set_source_cap(source);
    const std::vector<double> s = outer_loop_band_parameters(source);
    std::vector<Point_2> target_loop;
    for(double si : s) target_loop.push_back(unit_circle(si));
    target_loop.push_back(unit_circle(0.123));
    mesher.add_linking_band(SW::make_periodic_band_sides(Surface(loft.loops[0].band), s, s, SW::uniform_levels(4), 4, K()));
    mesher.set_target_cap(Surface(loft.target), {target_loop});
    try { mesher.mesh(); SWEEP_CHECK(false); }
    catch(const SW::Sweep_error& e)
    {
      SWEEP_CHECK(e.code() == SW::Error_code::LOOP_SIZE_MISMATCH);
      SWEEP_CHECK(std::string(e.what()).find("source 12 nodes, target 13 nodes") != std::string::npos);
    }
  }
  { // opposite linking sides with unequal counts
    Mesher mesher;
    mesher.set_source_cap(source);
    const std::vector<double> s = outer_loop_band_parameters(source);
    auto sides = SW::make_periodic_band_sides(Surface(loft.loops[0].band), s, s, SW::uniform_levels(4), 4, K());
    sides[2].top.pop_back();
    mesher.add_linking_band(sides);
    std::vector<Point_2> target_loop;
    for(double si : s) target_loop.push_back(unit_circle(si));
    mesher.set_target_cap(Surface(loft.target), {target_loop});
    SWEEP_CHECK_THROWS_WITH(mesher.mesh(), "band 0, linking side 2: opposite logical sides differ");
    sides[2].top.push_back(Point_2(0, 1));
    sides[1].right.pop_back();
    Mesher again;
    again.set_source_cap(source);
    again.add_linking_band(sides);
    again.set_target_cap(Surface(loft.target), {target_loop});
    SWEEP_CHECK_THROWS_WITH(again.mesh(), "the left linking side has 5 nodes but the right one has 4");
  }
  { // a band that does not sit on the source loop
    Mesher mesher;
    mesher.set_source_cap(source);
    std::vector<double> s;
    for(int i = 0; i < 12; ++i) s.push_back(i / 12. + 0.01);
    std::vector<Point_2> target_loop;
    for(double si : s) target_loop.push_back(unit_circle(si));
    mesher.add_linking_band(SW::make_periodic_band_sides(Surface(loft.loops[0].band), s, s, SW::uniform_levels(4), 4, K()));
    mesher.set_target_cap(Surface(loft.target), {target_loop});
    SWEEP_CHECK_THROWS_WITH(mesher.mesh(), "matches the bottom of no linking band");
  }
  { // a source mesh that is not all-quadrilateral
    Surface_mesh triangle;
    auto uv = triangle.add_property_map<Surface_mesh::Vertex_index, Point_2>("v:uv").first;
    auto a = triangle.add_vertex(Point_3(0, 0, 0)), b = triangle.add_vertex(Point_3(1, 0, 0)), c = triangle.add_vertex(Point_3(0, 1, 0));
    uv[a] = Point_2(0, 0); uv[b] = Point_2(1, 0); uv[c] = Point_2(0, 1);
    triangle.add_face(a, b, c);
    Mesher mesher;
    SWEEP_CHECK_THROWS_WITH(mesher.set_source_cap(triangle), "face 0 has 3 vertices");
    Surface_mesh no_uv;
    no_uv.add_vertex(Point_3(0, 0, 0));
    SWEEP_CHECK_THROWS_WITH(mesher.set_source_cap(no_uv), "no vertex property 'v:uv'");
  }
  { // degenerate 3D loops: every level centroid lies in the plane of both (planar) caps
    Loft sideways = loft;
    sideways.target = [](const Point_2& p) { return Point_3(p.x() + 5, p.y(), 0.); };
    sideways.loops[0].band = [](const Point_2& st) {
      return Point_3(std::cos(2 * pi * st.x()) + 5 * st.y(), std::sin(2 * pi * st.x()), 0.);
    };
    Mesher mesher;
    try { sweep(sideways, source, 4, mesher); SWEEP_CHECK(false); }
    catch(const SW::Sweep_error& e)
    {
      SWEEP_CHECK(e.code() == SW::Error_code::DEGENERATE_LOOPS_3);
      SWEEP_CHECK(std::string(e.what()).find("level 1 of 4: the 3D loops are degenerate") != std::string::npos);
      SWEEP_CHECK(std::string(e.what()).find("from both caps") != std::string::npos);
    }
  }
  { // a target surface returning NaN is reported, not written
    Loft broken = loft;
    broken.target = [](const Point_2& p) { return p.x() > 0.2 ? Point_3(std::nan(""), 0, 0) : Point_3(p.x(), p.y(), 3); };
    Mesher mesher;
    SWEEP_CHECK_THROWS_WITH(sweep(broken, source, 4, mesher), "non-finite");
  }
}

} // namespace

// Target nodes fixed by Sweep_mesher_3::fix_target_node() (a neighbour's mesh inside the target
// cap in an assembly) stay exactly where they were put through the target smoothing and the
// optimization, while the other inner nodes of the target cap move.
void test_fixed_target_nodes()
{
  Affine_family translation{[](double) { return Eigen::Matrix3d::Identity().eval(); },
                            [](double t) { return Eigen::Vector3d(0.3 * t, -0.2 * t, 2. * t); }};
  const Loft loft = translation.loft();
  const Surface_mesh source = disc_mesh(loft.source, 6, 4);
  const std::size_t m = 5, N = source.number_of_vertices();
  Mesher free_mesher;
  SW::Hexahedral_optimization_options never;
  never.policy = SW::Mesh_optimization::NEVER;
  free_mesher.set_mesh_optimization(never);
  sweep(loft, source, m, free_mesher);
  std::vector<bool> on_loop(N, false);
  for(const auto& loop : free_mesher.source_boundary_loops())
    for(std::size_t i : loop) on_loop[i] = true;
  // Two inner nodes moved in the target's parameter space, on the target cap.
  std::vector<std::pair<std::size_t, Point_3>> fixed;
  Mesher mesher;
  for(std::size_t i = 0; i < N && fixed.size() < 2; ++i)
  {
    if(on_loop[i] || i % 5 != 0) continue;
    const Point_2 uv(free_mesher.target_parameter(i).x() + 0.03, free_mesher.target_parameter(i).y() - 0.02);
    const Point_3 at = Surface(loft.target).point(uv);
    mesher.fix_target_node(i, uv, at);
    fixed.emplace_back(i, at);
  }
  SWEEP_CHECK(fixed.size() == 2);
  mesher.set_target_smoothing(SW::Target_smoothing::ALWAYS);
  SW::Hexahedral_optimization_options always;
  always.policy = SW::Mesh_optimization::ALWAYS;
  always.optimize_below = 1.0; // every cell below the bar: every free node may move
  mesher.set_mesh_optimization(always);
  const Hex_mesh mesh = sweep(loft, source, m, mesher);
  SWEEP_CHECK(mesher.target_smoothing_report().smoothed);
  for(const auto& f : fixed)
  {
    SWEEP_CHECK(mesh.points()[m * N + f.first] == f.second);
    SWEEP_CHECK(mesher.target_point(f.first) == f.second);
  }
  // The others were free to move: some target inner node is not where the free sweep has it.
  std::size_t moved = 0;
  for(std::size_t i = 0; i < N; ++i)
    if(!on_loop[i] && (to_vector(mesher.target_point(i)) - to_vector(free_mesher.target_point(i))).norm() > 1e-9) ++moved;
  std::cout << "fixed target nodes: " << fixed.size() << " kept exactly, " << moved << " other target nodes moved" << std::endl;
  SWEEP_CHECK(moved > fixed.size());
  check_valid(mesh, 0.3, "fixed target nodes");

  // A node that does not exist is named.
  Mesher bad;
  bad.fix_target_node(N + 3, Point_2(0, 0), Point_3(0, 0, 2));
  SWEEP_CHECK_THROWS_WITH(sweep(loft, source, m, bad), "which does not exist");
}

// mesh_layers() then optimize_mesh() (how a caller ranks several sweeps before optimizing one)
// gives exactly mesh()'s hexahedra and figures; mesh_layers() alone measures but moves nothing.
void test_layers_then_optimization()
{
  Affine_family turning{[](double t) { return Eigen::Matrix3d(Eigen::AngleAxisd(1.2 * t, Eigen::Vector3d::UnitZ())); },
                        [](double t) { return Eigen::Vector3d(0.2 * t, 0., 2. * t); }};
  const Loft loft = turning.loft();
  const Surface_mesh source = disc_mesh(loft.source, 6, 4);
  SW::Hexahedral_optimization_options always;
  always.policy = SW::Mesh_optimization::ALWAYS;
  always.optimize_below = 1.0; // every cell below the bar: nodes move
  Mesher whole, split;
  whole.set_mesh_optimization(always);
  split.set_mesh_optimization(always);
  const Hex_mesh optimized = sweep(loft, source, 5, whole);
  Hex_mesh layers = sweep(loft, source, 5, split, 4, true);
  const SW::Hexahedral_optimization_report measured = split.optimization_report();
  SWEEP_CHECK(!measured.optimized && measured.min_after == measured.min_before);
  SWEEP_CHECK(measured.min_before == whole.optimization_report().min_before);
  SWEEP_CHECK(whole.optimization_report().moved_nodes > 0 && layers.points() != optimized.points());
  split.optimize_mesh(layers);
  SWEEP_CHECK(split.optimization_report().optimized && layers.points() == optimized.points());
  SWEEP_CHECK(split.optimization_report().min_after == whole.optimization_report().min_after);
  std::cout << "layers then optimization: min " << measured.min_before << " -> " << split.optimization_report().min_after
            << ", " << split.optimization_report().moved_nodes << " node moves, as mesh()" << std::endl;
}

// The 32-bit indices number 2^32 - 1 vertices; one more is refused with its code and the way out.
void test_index_range()
{
  SWEEP_CHECK(sizeof(Hex_mesh::Index) == 4 && sizeof(Hex_mesh::Hexahedron) == 32);
  SWEEP_CHECK(Hex_mesh::max_number_of_vertices() == 4294967295u);
  CGAL::Sweep_3::internal::check_number_of_vertices_fits<Hex_mesh>(Hex_mesh::max_number_of_vertices());
  bool refused = false;
  try
  {
    CGAL::Sweep_3::internal::check_number_of_vertices_fits<Hex_mesh>(Hex_mesh::max_number_of_vertices() + 1);
  }
  catch(const CGAL::Sweep_3::Sweep_error& e)
  {
    refused = e.code() == CGAL::Sweep_3::Error_code::MESH_TOO_LARGE &&
              std::string(e.what()) == "the mesh would have 4294967296 vertices, more than the 4294967295 its 32-bit "
                                       "indices can number (use a larger element size, or define "
                                       "CGAL_SWEEP_MESHER_3_64_BIT_INDICES)";
    if(!refused) std::cout << "unexpected refusal: " << e.what() << std::endl;
  }
  SWEEP_CHECK(refused);
}

int main()
{
  test_index_range();
  test_exactness();
  test_elliptic_loft();
  test_curved_caps();
  test_holed_cap_and_orientation();
  test_user_supplied_source_mesh();
  test_fixed_target_nodes();
  test_layers_then_optimization();
  test_bad_input();
  return sweep_test::finish("test_sweep_mesher");
}
