// The boundary loops the stage tests share: an outer loop and one hole in uv (the caps of
// section 2.2), the same loops as a planar level in space, and seeded random numbers.
#ifndef SWEEP_TEST_LOOPS_H
#define SWEEP_TEST_LOOPS_H

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <vector>

namespace sweep_test {

const double pi = std::acos(-1.);

// Uniform in [a, b), from one generator seeded 12345 per test program.
inline double uniform(double a, double b)
{
  static std::mt19937 rng(12345);
  return std::uniform_real_distribution<double>(a, b)(rng);
}

// An outer loop and one hole, as the caps of section 2.2 have.
inline std::vector<Eigen::Vector2d> two_loops_uv()
{
  std::vector<Eigen::Vector2d> uv;
  for(int i = 0; i < 24; ++i) uv.emplace_back(2 * std::cos(2 * pi * i / 24), 1.5 * std::sin(2 * pi * i / 24));
  for(int i = 0; i < 10; ++i) uv.emplace_back(0.3 + 0.4 * std::cos(-2 * pi * i / 10), 0.4 * std::sin(-2 * pi * i / 10));
  return uv;
}

// The same loops in the plane at height z.
inline std::vector<Eigen::Vector3d> planar_loops(double z)
{
  std::vector<Eigen::Vector3d> x;
  for(const auto& u : two_loops_uv()) x.emplace_back(u[0], u[1], z);
  return x;
}

} // namespace sweep_test

#endif
