// Each stage alone: the parametric affine map (eq. 4-14), the level maps in Knupp's coordinates
// (eq. 24-26), the blend with its fallback (eq. 27-28), and transfinite interpolation (2.3).
#include "sweep_test_checks.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Boundary_residual_correction.h>
#include <CGAL/Sweep_mesher_3/Element_size_field.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Inner_layers.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Level_affine_map_3.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Linking_side_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/Parametric_surfaces_3.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace SW = CGAL::Sweep_3;
typedef CGAL::Simple_cartesian<double> K;

namespace {

const double pi = std::acos(-1.);
std::mt19937 rng(12345);
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

// An outer loop and one hole, as the caps of section 2.2 have.
std::vector<Eigen::Vector2d> two_loops_uv()
{
  std::vector<Eigen::Vector2d> uv;
  for(int i = 0; i < 24; ++i) uv.emplace_back(2 * std::cos(2 * pi * i / 24), 1.5 * std::sin(2 * pi * i / 24));
  for(int i = 0; i < 10; ++i) uv.emplace_back(0.3 + 0.4 * std::cos(-2 * pi * i / 10), 0.4 * std::sin(-2 * pi * i / 10));
  return uv;
}

void test_parametric_map_exact()
{
  const std::vector<Eigen::Vector2d> source = two_loops_uv();
  for(int trial = 0; trial < 20; ++trial)
  {
    // A non-symmetric linear part: a transposed matrix would fail.
    Eigen::Matrix2d A = Eigen::Rotation2Dd(uniform(-pi, pi)).toRotationMatrix();
    A = A * (Eigen::Matrix2d() << uniform(0.5, 2), uniform(-1, 1), 0, uniform(0.5, 2)).finished();
    const Eigen::Vector2d b(uniform(-5, 5), uniform(-5, 5));
    std::vector<Eigen::Vector2d> target;
    for(const auto& u : source) target.push_back(A * u + b);
    const SW::Parametric_affine_map_2 psi = SW::fit_parametric_affine_map(source, target);
    SWEEP_CHECK((psi.linear_part - A).norm() <= 1e-12);
    SWEEP_CHECK(psi.rms_residual <= 1e-12);
    const Eigen::Vector2d interior(uniform(-1, 1), uniform(-1, 1));
    SWEEP_CHECK((psi(interior) - (A * interior + b)).norm() <= 1e-12);
    // Eq. (6): the translation is the target centroid, the origin the source centroid.
    SWEEP_CHECK((psi(psi.source_centroid) - psi.target_centroid).norm() <= 1e-13);
  }
}

void test_parametric_map_least_squares()
{
  // With non-affine data, the fit satisfies the normal equations: sum (t^ - A s^) s^T = 0.
  const std::vector<Eigen::Vector2d> source = two_loops_uv();
  std::vector<Eigen::Vector2d> target;
  for(const auto& u : source) target.emplace_back(u[0] + 0.3 * u[1] * u[1], u[1] - 0.2 * u[0] * u[1] + 0.1 * std::sin(5 * u[0]));
  const SW::Parametric_affine_map_2 psi = SW::fit_parametric_affine_map(source, target);
  Eigen::Matrix2d gradient = Eigen::Matrix2d::Zero();
  for(std::size_t i = 0; i < source.size(); ++i)
    gradient += (target[i] - psi(source[i])) * (source[i] - psi.source_centroid).transpose();
  SWEEP_CHECK(gradient.norm() <= 1e-12);
  SWEEP_CHECK(psi.rms_residual > 1e-3);
}

void test_parametric_map_bad_input()
{
  std::vector<Eigen::Vector2d> line, target;
  for(int i = 0; i < 12; ++i) { line.emplace_back(0.5 * i, 1.0 + 0.25 * i); target.emplace_back(std::cos(i), std::sin(i)); }
  SWEEP_CHECK_THROWS_WITH(SW::fit_parametric_affine_map(line, target), "collinear in its parameter space");
  // Nearly collinear, beyond what double precision can resolve: still refused (a conditioning test, not == 0).
  std::vector<Eigen::Vector2d> almost = line;
  for(std::size_t i = 0; i < almost.size(); ++i) almost[i][1] += (i % 2 ? 1e-9 : -1e-9);
  try { SW::fit_parametric_affine_map(almost, target); SWEEP_CHECK(false); }
  catch(const SW::Sweep_error& e) { SWEEP_CHECK(e.code() == SW::Error_code::COLLINEAR_BOUNDARY_UV); }
  // A thin but genuine domain passes.
  std::vector<Eigen::Vector2d> thin = line;
  for(std::size_t i = 0; i < thin.size(); ++i) thin[i][1] += (i % 2 ? 1e-3 : -1e-3);
  SWEEP_CHECK(SW::fit_parametric_affine_map(thin, target).reciprocal_condition > 1e-10);

  const std::vector<Eigen::Vector2d> two = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)};
  SWEEP_CHECK_THROWS_WITH(SW::fit_parametric_affine_map(two, two), "at least 3 are needed");
  const std::vector<Eigen::Vector2d> three = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  SWEEP_CHECK_THROWS_WITH(SW::fit_parametric_affine_map(three, two), "the source cap has 3 boundary nodes but the target cap has 2");
  std::vector<Eigen::Vector2d> nan_target = three;
  nan_target[1][0] = std::nan("");
  SWEEP_CHECK_THROWS_WITH(SW::fit_parametric_affine_map(three, nan_target), "non-finite");
}

std::vector<Eigen::Vector3d> planar_loops(double z)
{
  std::vector<Eigen::Vector3d> x;
  for(const auto& u : two_loops_uv()) x.emplace_back(u[0], u[1], z);
  return x;
}

Eigen::Matrix3d random_linear_map()
{
  Eigen::Matrix3d R = Eigen::AngleAxisd(uniform(-pi, pi), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  S(0, 0) = uniform(0.5, 2); S(1, 1) = uniform(0.5, 2); S(0, 1) = uniform(-0.5, 0.5); S(0, 2) = uniform(-0.5, 0.5);
  return R * S;
}

void test_level_map_planar_loops()
{
  const std::vector<Eigen::Vector3d> source = planar_loops(0.);
  // In the centred coordinates of eq. (18) planar loops make N singular...
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d c = SW::internal::centroid_of_nodes(source);
  for(const auto& x : source) scatter += (x - c) * (x - c).transpose();
  SWEEP_CHECK(SW::internal::reciprocal_condition_number(scatter) < 1e-15);
  // ...while Knupp's coordinates (eq. 24) keep it regular, and the map is exact on the plane.
  for(int trial = 0; trial < 20; ++trial)
  {
    const Eigen::Matrix3d M = random_linear_map();
    const Eigen::Vector3d t(uniform(-1, 1), uniform(-1, 1), uniform(0.5, 3));
    std::vector<Eigen::Vector3d> level;
    for(const auto& x : source) level.push_back(M * x + t);
    const SW::Level_affine_map_3 phi = SW::fit_level_affine_map(source, level);
    SWEEP_CHECK(phi.reciprocal_condition > 1e-3);
    SWEEP_CHECK(phi.rms_residual <= 1e-12);
    const Eigen::Vector3d on_plane(uniform(-1, 1), uniform(-1, 1), 0.);
    SWEEP_CHECK((phi(on_plane) - (M * on_plane + t)).norm() <= 1e-12);
    // The affine form used for many nodes is the same map.
    SWEEP_CHECK((phi.linear_part * on_plane + phi.translation() - phi(on_plane)).norm() <= 1e-12);
  }
}

// The decoupled solution solves the paper's 9x9 system of eq. (23), assembled here explicitly
// from the basis of eq. (22) and the scalar product of eq. (12) in Knupp's coordinates.
void test_level_map_solves_nine_by_nine_system()
{
  std::vector<Eigen::Vector3d> cap, level;
  for(int i = 0; i < 25; ++i)
  {
    cap.emplace_back(uniform(-1, 1), uniform(-1, 1), uniform(-0.2, 0.2));
    level.emplace_back(uniform(-1, 1), uniform(-1, 1), 2 + uniform(-0.2, 0.2));
  }
  const SW::Level_affine_map_3 phi = SW::fit_level_affine_map(cap, level);
  const Eigen::Vector3d shift = 2 * phi.cap_centroid - phi.level_centroid;
  const auto basis = [](int i, const Eigen::Vector3d& x) { Eigen::Vector3d r = Eigen::Vector3d::Zero(); r[i / 3] = x[i % 3]; return r; };
  Eigen::Matrix<double, 9, 9> N = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> d = Eigen::Matrix<double, 9, 1>::Zero(), lambda;
  for(std::size_t k = 0; k < cap.size(); ++k)
    for(int i = 0; i < 9; ++i)
    {
      d[i] += basis(i, cap[k] - shift).dot(level[k] - phi.cap_centroid);
      for(int j = 0; j < 9; ++j) N(i, j) += basis(i, cap[k] - shift).dot(basis(j, cap[k] - shift));
    }
  for(int i = 0; i < 9; ++i) lambda[i] = phi.linear_part(i / 3, i % 3);
  SWEEP_CHECK((N * lambda - d).norm() <= 1e-12 * d.norm());
}

void test_level_map_nonplanar_loops()
{
  // Non-planar loops: exact for a rotation about the sweep axis combined with a translation along
  // it, the case (M - I)(x_k^c - x_0^c) = 0 in which Knupp's shift keeps affine maps exact.
  std::vector<Eigen::Vector3d> source;
  for(int i = 0; i < 30; ++i)
  {
    const double a = 2 * pi * i / 30;
    source.emplace_back(std::cos(a), std::sin(a), 0.3 * std::cos(2 * a) + 0.1 * std::sin(a));
  }
  const Eigen::Matrix3d M = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t(0, 0, 2.);
  std::vector<Eigen::Vector3d> level;
  for(const auto& x : source) level.push_back(M * x + t);
  const SW::Level_affine_map_3 phi = SW::fit_level_affine_map(source, level);
  const Eigen::Vector3d anywhere(0.2, -0.4, 0.25);
  SWEEP_CHECK((phi(anywhere) - (M * anywhere + t)).norm() <= 1e-12);
}

void test_level_map_bad_input()
{
  std::vector<Eigen::Vector3d> line, level;
  for(int i = 0; i < 10; ++i) { line.emplace_back(i, 2. * i, 0); level.emplace_back(i, 2. * i, 1); }
  SWEEP_CHECK_THROWS_WITH(SW::fit_level_affine_map(line, level), "the 3D loops are degenerate");
  // Planar loops whose level centroid lies in the cap plane: no normal direction to fit.
  const std::vector<Eigen::Vector3d> source = planar_loops(0.);
  std::vector<Eigen::Vector3d> shifted;
  for(const auto& x : source) shifted.push_back(x + Eigen::Vector3d(3, 1, 0));
  try { SW::fit_level_affine_map(source, shifted); SWEEP_CHECK(false); }
  catch(const SW::Sweep_error& e) { SWEEP_CHECK(e.code() == SW::Error_code::DEGENERATE_LOOPS_3); }
  SWEEP_CHECK_THROWS_WITH(SW::fit_level_affine_map(source, line), "every level must have as many loop nodes");
  const std::vector<Eigen::Vector3d> two(line.begin(), line.begin() + 2);
  SWEEP_CHECK_THROWS_WITH(SW::fit_level_affine_map(two, two), "at least 3 are needed");
}

// Eq. (27): when the source-side system of a level is singular, the level relies on the target.
void test_layers_fallback()
{
  const std::vector<Eigen::Vector3d> source = planar_loops(0.);
  SW::Sweep_levels levels;
  levels.loop_nodes = source.size();
  levels.intervals = 2;
  for(const auto& x : source) levels.nodes.push_back(x);
  for(const auto& x : source) levels.nodes.push_back(x + Eigen::Vector3d(2, 0, 0)); // in the source plane
  for(const auto& x : source) levels.nodes.push_back(x + Eigen::Vector3d(2, 0, 1.5));
  std::vector<std::size_t> loop_to_cap(source.size());
  for(std::size_t j = 0; j < source.size(); ++j) loop_to_cap[j] = j;
  std::vector<Eigen::Vector3d> cap = source, target;
  cap.emplace_back(0.1, 0.2, 0.); // one interior node
  for(const auto& x : cap) target.push_back(x + Eigen::Vector3d(2, 0, 1.5));
  std::vector<K::Point_3> points;
  const auto reports = SW::compute_layers(levels, loop_to_cap, cap, target, points, K());
  SWEEP_CHECK(points.size() == 3 * cap.size());
  SWEEP_CHECK(reports[1].target_weight == 1.);
  SWEEP_CHECK(reports[1].source_reciprocal_condition < 1e-10);
  SWEEP_CHECK(reports[1].target_reciprocal_condition > 1e-3);
  const K::Point_3& inner = points[cap.size() + source.size()];
  SWEEP_CHECK(std::abs(inner.x() - 2.1) < 1e-12 && std::abs(inner.y() - 0.2) < 1e-12 && std::abs(inner.z()) < 1e-12);

  levels.intervals = 0;
  levels.nodes.resize(source.size());
  SWEEP_CHECK_THROWS_WITH(SW::compute_layers(levels, loop_to_cap, cap, target, points, K()), "m = 0");

  // A full turn of a helix whose caps contain its axis (the plane y = 0): half way, the level
  // is that plane again, with its centroid in both cap planes, so both affine fits are singular
  // and the least-squares similarities take over. Levels that are rigid motions of the source
  // loop are reproduced exactly, interior node included.
  {
    const std::size_t m = 4;
    std::vector<Eigen::Vector3d> loop;
    for(int i = 0; i < 8; ++i)
    {
      const double a = 2 * CGAL_PI * i / 8;
      loop.emplace_back(1 + 0.25 * std::cos(a), 0., 0.25 * std::sin(a)); // a circle in the plane y = 0
    }
    const auto turned = [](const Eigen::Vector3d& x, std::size_t k, std::size_t m) {
      return Eigen::Vector3d(Eigen::AngleAxisd(2 * CGAL_PI * double(k) / double(m), Eigen::Vector3d::UnitZ()) * x +
                             Eigen::Vector3d(0, 0, 1.2 * double(k) / double(m)));
    };
    SW::Sweep_levels helix;
    helix.loop_nodes = loop.size();
    helix.intervals = m;
    for(std::size_t k = 0; k <= m; ++k)
      for(const auto& x : loop) helix.nodes.push_back(turned(x, k, m));
    std::vector<std::size_t> to_cap(loop.size());
    for(std::size_t j = 0; j < loop.size(); ++j) to_cap[j] = j;
    std::vector<Eigen::Vector3d> helix_source = loop, helix_target;
    helix_source.emplace_back(1.05, 0., 0.1);
    for(const auto& x : helix_source) helix_target.push_back(turned(x, m, m));
    std::vector<K::Point_3> layer_points;
    const auto helix_reports = SW::compute_layers(helix, to_cap, helix_source, helix_target, layer_points, K());
    SWEEP_CHECK(helix_reports[2].similarity_fallback && !helix_reports[1].similarity_fallback);
    for(std::size_t k = 0; k <= m; ++k)
    {
      const K::Point_3& p = layer_points[k * helix_source.size() + loop.size()];
      SWEEP_CHECK((Eigen::Vector3d(p.x(), p.y(), p.z()) - turned(helix_source.back(), k, m)).norm() <= 1e-12);
    }
  }
}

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

void test_loop_discretization()
{
  const std::vector<Eigen::Vector3d> polyline = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 3, 0)};
  const std::vector<SW::Polyline_position> nodes = SW::split_polyline_by_arc_length(polyline, 4);
  SWEEP_CHECK(nodes.size() == 5);
  const Eigen::Vector3d expected[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 2, 0}, {1, 3, 0}};
  for(int k = 0; k < 5; ++k) SWEEP_CHECK((SW::point_on_polyline(polyline, nodes[k]) - expected[k]).norm() <= 1e-15);
  SWEEP_CHECK(nodes.back().segment == 1 && nodes.back().t == 1.);
  SWEEP_CHECK_THROWS_WITH(SW::split_polyline_by_arc_length({polyline[0], polyline[0]}, 3), "zero length");
  SWEEP_CHECK_THROWS_WITH(SW::split_polyline_by_arc_length(polyline, 0), "at least two vertices and one interval");

  // Counts nearest to length / h; an odd total is made even where it costs least.
  SWEEP_CHECK((SW::interval_counts({1.0, 2.2, 0.4}, 0.5, false) == std::vector<std::size_t>{2, 4, 1}));
  SWEEP_CHECK((SW::interval_counts({1.0, 2.2, 0.4}, 0.5, true) == std::vector<std::size_t>{2, 5, 1}));
  SWEEP_CHECK((SW::interval_counts({0.01}, 0.5, true) == std::vector<std::size_t>{2}));
  SWEEP_CHECK((SW::interval_counts({3.0, 3.0}, 1.0, true) == std::vector<std::size_t>{3, 3}));
  SWEEP_CHECK_THROWS_WITH(SW::interval_counts({1.0}, 0., true), "element size must be positive");

  // Graded nodes: with size(x) = 0.1 + 0.2 x on [0, 1] the k-th of n nodes is at
  // x_k = 0.5 (3^(k/n) - 1), where the integral of dx / size reaches k/n of 5 ln 3.
  const std::vector<Eigen::Vector3d> unit = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)};
  const auto linear_size = [](const Eigen::Vector3d& x) { return 0.1 + 0.2 * x[0]; };
  SWEEP_CHECK(std::abs(SW::element_count_along(unit, linear_size) - 5 * std::log(3.)) <= 1e-3);
  const std::vector<SW::Polyline_position> graded = SW::split_polyline_by_element_size(unit, 6, linear_size);
  SWEEP_CHECK(graded.size() == 7 && graded.front().t == 0. && graded.back().t == 1.);
  for(int k = 0; k <= 6; ++k)
    SWEEP_CHECK(std::abs(SW::point_on_polyline(unit, graded[k])[0] - 0.5 * (std::pow(3., k / 6.) - 1)) <= 1e-3);
  // A constant size gives the arc-length nodes.
  const std::vector<SW::Polyline_position> uniform =
    SW::split_polyline_by_element_size(polyline, 4, [](const Eigen::Vector3d&) { return 0.3; });
  for(int k = 0; k < 5; ++k) SWEEP_CHECK((SW::point_on_polyline(polyline, uniform[k]) - expected[k]).norm() <= 1e-12);

  // The size field: min(H, h_i + g |x - p_i|).
  typedef CGAL::Simple_cartesian<double>::Point_3 P3;
  const SW::Element_size_field_3<P3> field(1., {{P3(0, 0, 0), 0.1}, {P3(4, 0, 0), 0.2}}, 0.5);
  SWEEP_CHECK(field(P3(0, 0, 0)) == 0.1 && std::abs(field(P3(1, 0, 0)) - 0.6) <= 1e-15);
  SWEEP_CHECK(field(P3(2, 0, 0)) == 1. && std::abs(field(P3(4, 1, 0)) - 0.7) <= 1e-15);
  SWEEP_CHECK(field.smallest_size() == 0.1 && !field.is_uniform() && SW::Element_size_field_3<P3>(1.).is_uniform());
  SWEEP_CHECK_THROWS_WITH(SW::Element_size_field_3<P3>(1., {{P3(0, 0, 0), -1.}}), "local element size must be positive");
  SWEEP_CHECK_THROWS_WITH(SW::Element_size_field_3<P3>(1., {}, 0.), "size grading must be positive");
}

} // namespace

// Boundary_residual_correction: the harmonic extension on a 6 x 6 node grid reproduces constant
// and linear values exactly; in compute_layers it leaves an affine family of levels unchanged and
// moves the inner nodes next to a loop node that leaves the affine image the same way.
void test_boundary_residual_correction()
{
  const int n = 5; // intervals per side
  const auto node = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  std::vector<Eigen::Vector3d> cap;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) cap.emplace_back(double(i) / n, double(j) / n, 0.);
  std::vector<std::array<std::size_t, 4>> quads;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) quads.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  std::vector<std::size_t> loop;
  for(int i = 0; i < n; ++i) loop.push_back(node(i, 0));
  for(int j = 0; j < n; ++j) loop.push_back(node(n, j));
  for(int i = n; i > 0; --i) loop.push_back(node(i, n));
  for(int j = n; j > 0; --j) loop.push_back(node(0, j));
  const SW::Boundary_residual_correction correction(quads, cap.size(), loop);
  SWEEP_CHECK(correction.valid());
  std::vector<Eigen::Vector3d> values;
  for(std::size_t c : loop) values.push_back(Eigen::Vector3d(0.3, -0.2, 0.1) + 0.5 * cap[c]);
  std::vector<Eigen::Vector3d> layer(cap.size(), Eigen::Vector3d::Zero());
  correction.add_extension(values, layer.data());
  double worst = 0;
  for(int j = 1; j < n; ++j)
    for(int i = 1; i < n; ++i)
      worst = std::max(worst, (layer[node(i, j)] - (Eigen::Vector3d(0.3, -0.2, 0.1) + 0.5 * cap[node(i, j)])).norm());
  SWEEP_CHECK(worst < 1e-12);
  for(std::size_t c : loop) SWEEP_CHECK(layer[c].norm() == 0.); // loop nodes are not touched

  // Levels: the cap translated up by 1 and 2 (an affine family), then the same with one loop node
  // of level 1, the middle of the side y = 0, pushed outwards (-y) by 0.05.
  SW::Sweep_levels levels;
  levels.loop_nodes = loop.size();
  levels.intervals = 2;
  for(int k = 0; k <= 2; ++k)
    for(std::size_t c : loop) levels.nodes.push_back(cap[c] + Eigen::Vector3d(0, 0, k));
  std::vector<Eigen::Vector3d> target;
  for(const auto& x : cap) target.push_back(x + Eigen::Vector3d(0, 0, 2));
  std::vector<K::Point_3> plain, corrected;
  SW::compute_layers(levels, loop, cap, target, plain, K());
  SW::compute_layers(levels, loop, cap, target, corrected, K(), SW::default_min_reciprocal_condition, &correction);
  double change = 0;
  for(std::size_t i = 0; i < plain.size(); ++i) change = std::max(change, std::sqrt(CGAL::squared_distance(plain[i], corrected[i])));
  SWEEP_CHECK(change < 1e-12);
  const std::size_t pushed = 2; // loop node 2 is node(2, 0)
  levels.node(1, pushed) += Eigen::Vector3d(0, -0.05, 0);
  SW::compute_layers(levels, loop, cap, target, plain, K());
  const auto reports = SW::compute_layers(levels, loop, cap, target, corrected, K(), SW::default_min_reciprocal_condition, &correction);
  SWEEP_CHECK(reports[1].max_loop_misfit > 0.03);
  const std::size_t N = cap.size(), above = N + node(2, 1); // the inner node next to the pushed one, layer 1
  const double moved = CGAL::to_double(corrected[above].y() - plain[above].y());
  std::cout << "residual correction: misfit " << reports[1].max_loop_misfit << ", inner neighbour moved " << moved << std::endl;
  SWEEP_CHECK(moved < 0 && moved > -0.05); // towards the pushed node, by less than its push
}

int main()
{
  test_boundary_residual_correction();
  test_parametric_map_exact();
  test_parametric_map_least_squares();
  test_parametric_map_bad_input();
  test_level_map_planar_loops();
  test_level_map_solves_nine_by_nine_system();
  test_level_map_nonplanar_loops();
  test_level_map_bad_input();
  test_layers_fallback();
  test_transfinite_interpolation();
  test_loop_discretization();
  return sweep_test::finish("test_stages");
}
