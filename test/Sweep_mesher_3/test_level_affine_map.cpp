// Tests of Level_affine_map_3.h, the level maps of section 2.4 in Knupp's coordinates
// (eq. 16-26): exact on planar and non-planar loops, the paper's 9x9 system of eq. (23), and
// the refusals of degenerate and mismatched loops.
#include "sweep_test_checks.h"
#include "sweep_test_loops.h"

#include <CGAL/Sweep_mesher_3/internal/Sweep/Level_affine_map_3.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace SW = CGAL::Sweep_3;

namespace {

using sweep_test::pi;
using sweep_test::two_loops_uv;
using sweep_test::uniform;
using sweep_test::planar_loops;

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

} // namespace

int main()
{
  test_level_map_planar_loops();
  test_level_map_solves_nine_by_nine_system();
  test_level_map_nonplanar_loops();
  test_level_map_bad_input();
  return sweep_test::finish("test_level_affine_map");
}
