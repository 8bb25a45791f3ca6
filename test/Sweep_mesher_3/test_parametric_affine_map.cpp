// Tests of Parametric_affine_map_2.h, the parametric affine map psi of section 2.2 (eq. 4-14):
// exact for affine pairs of loops, the normal equations for non-affine ones, and the refusals of
// collinear, too small, mismatched and non-finite input.
#include "sweep_test_checks.h"
#include "sweep_test_loops.h"

#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace SW = CGAL::Sweep_3;

namespace {

using sweep_test::pi;
using sweep_test::two_loops_uv;
using sweep_test::uniform;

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

} // namespace

int main()
{
  test_parametric_map_exact();
  test_parametric_map_least_squares();
  test_parametric_map_bad_input();
  return sweep_test::finish("test_parametric_affine_map");
}
