// Tests of Loop_discretization.h: nodes by arc length and by element size along a polyline,
// the interval counts of the loops, and the element size field min(H, h_i + g |x - p_i|).
#include "sweep_test_checks.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Sweep_mesher_3/Element_size_field.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Loop_discretization.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Annular_correspondence.h>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <vector>

namespace SW = CGAL::Sweep_3;

namespace {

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

// A loop with a half-turn symmetry (a rounded rectangle) fits the source's affine map equally
// well at shifts 0 and 1/2; rounding noise must not choose between them: the shift nearest the
// closest correspondence in space is kept, whichever that is (before, both hints gave the same
// shift, and a float STL of the rounded slab was swept half a turn twisted).
void test_symmetric_annular_correspondence()
{
  const double pi = std::acos(-1.);
  const auto rounded_rectangle = [pi](double t) {
    const double c = std::cos(2 * pi * t), s = std::sin(2 * pi * t);
    return Eigen::Vector2d(2 * std::copysign(std::sqrt(std::abs(c)), c), std::copysign(std::sqrt(std::abs(s)), s));
  };
  std::vector<Eigen::Vector2d> source;
  const std::size_t n = 40;
  for(std::size_t k = 0; k < n; ++k) source.push_back(rounded_rectangle(double(k) / double(n)));
  for(unsigned seed : {1u, 2u, 3u})
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> noise(-1e-9, 1e-9);
    std::vector<Eigen::Vector2d> wobble(997);
    for(auto& w : wobble) w = Eigen::Vector2d(noise(random), noise(random));
    const auto target_uv_at = [&](double f) {
      f -= std::floor(f);
      return Eigen::Vector2d(rounded_rectangle(f) + wobble[std::size_t(f * 996.)]);
    };
    for(double hint : {0.01, 0.49})
    {
      const double shift = SW::internal::annular_correspondence_shift(source, target_uv_at, hint);
      const double off = std::abs(shift - hint - std::round(shift - hint));
      SWEEP_CHECK(off < 0.05);
    }
  }
  // A loop without the symmetry keeps its one best shift whatever the hint.
  const auto egg = [&](double t) {
    return Eigen::Vector2d(rounded_rectangle(t) + Eigen::Vector2d(0.6 * std::pow(std::sin(2 * pi * t), 2), 0));
  };
  std::vector<Eigen::Vector2d> egg_source;
  for(std::size_t k = 0; k < n; ++k) egg_source.push_back(egg(double(k) / double(n)));
  const auto egg_at = [&](double f) { return egg(f - std::floor(f) + 0.25); };
  for(double hint : {0.01, 0.49})
  {
    const double shift = SW::internal::annular_correspondence_shift(egg_source, egg_at, hint);
    SWEEP_CHECK(std::abs(shift - (-0.25) - std::round(shift + 0.25)) < 0.01);
  }
}

} // namespace

int main()
{
  test_loop_discretization();
  test_symmetric_annular_correspondence();
  return sweep_test::finish("test_loop_discretization");
}
