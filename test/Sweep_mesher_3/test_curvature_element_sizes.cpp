// Tests of Curvature_element_sizes.h: the default size's refinement along curved cap
// boundaries, checked against the predicted chord loss h^2 kappa / 12 per unit length.
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Curvature_element_sizes.h>

#include "sweep_test_checks.h"

#include <cmath>
#include <iostream>
#include <vector>

namespace SM = CGAL::Sweep_3;

namespace {

const double pi = 3.14159265358979323846;

SM::Cap_curve circle(double r, int n, double z = 0)
{
  SM::Cap_curve c;
  for(int i = 0; i <= n; ++i) c.points.emplace_back(r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n), z);
  c.closed = true;
  return c;
}

// A thin tube's cap: with H = 0.5 r the chords would cut off H^2 / (6 r^2) = 4.2 % of the
// area; the budget 0.4 % needs h^2 / (6 r^2) = 0.004, h = sqrt(0.024) r = 0.155 r (40 elements
// round the circle). The hole of an annulus counts as much as its outer loop. The size is never
// lowered below the smallest size given.
void check_thin_circle()
{
  const double r = 0.5, H = 0.5 * r;
  const double h = SM::curvature_element_size({{{circle(r, 400)}, pi * r * r}}, H, 0.004, H / 4);
  std::cout << "thin circle: size " << h / r << " r" << std::endl;
  SWEEP_CHECK_NEAR(h, std::sqrt(0.024) * r, 1e-3 * r);
  const double annulus = SM::curvature_element_size({{{circle(r, 400), circle(0.5 * r, 200)}, 0.75 * pi * r * r}}, 0.3 * r, 0.004, 0.075 * r);
  SWEEP_CHECK_NEAR(annulus, std::sqrt(12 * 0.004 * 0.75 * pi * r * r / (4 * pi)), 1e-3 * r);
  SWEEP_CHECK_NEAR(SM::curvature_element_size({{{circle(r, 400)}, pi * r * r}}, 2 * r, 0.004, 0.5 * r), 0.5 * r, 1e-12);
  // A finely zigzagging circle (the facets of a spline edge) turns like the circle.
  SM::Cap_curve zigzag = circle(r, 2000);
  for(std::size_t i = 1; i + 1 < zigzag.points.size(); i += 2) zigzag.points[i] *= 1.0005;
  SWEEP_CHECK_NEAR(SM::curvature_element_size({{{zigzag}, pi * r * r}}, H, 0.004, H / 4), std::sqrt(0.024) * r, 2e-3 * r);
  // The size the user asks for is never raised.
  SWEEP_CHECK(SM::curvature_element_size({{{circle(r, 400)}, pi * r * r}}, 0.01 * r, 0.004, 0.0025 * r) == 0.01 * r);
}

// A large square cap with rounded corners of radius 0.05: at H = 0.3 the corners' chords lose
// 0.3^2 2 pi / 12 / 16 = 0.29 % of the area, within the budget, so the size stays.
void check_large_square_with_fillets()
{
  SM::Cap_curve square;
  const double a = 2, f = 0.05;
  for(int corner = 0; corner < 4; ++corner)
  {
    const double cx = (corner == 0 || corner == 3) ? a - f : -a + f, cy = corner < 2 ? a - f : -a + f;
    const double start = corner * pi / 2;
    for(int i = 0; i <= 8; ++i)
      square.points.emplace_back(cx + f * std::cos(start + i * pi / 16), cy + f * std::sin(start + i * pi / 16), 0.);
  }
  square.points.push_back(square.points.front());
  square.closed = true;
  SWEEP_CHECK(SM::curvature_element_size({{{square}, 4 * a * a}}, 0.3, 0.004, 0.075) == 0.3);
  // A straight open curve has no curvature at all.
  SM::Cap_curve line;
  for(int i = 0; i <= 10; ++i) line.points.emplace_back(0.1 * i, 0., 0.);
  SWEEP_CHECK(SM::curvature_element_size({{{line}, 1.}}, 0.3, 0.004, 0.075) == 0.3);
}


// The floor: H / 4 always, lower only while volume / h^3 stays within max_default_hexahedra. A
// thin tube (radius 0.01, length 10, H = 0.35, the diagonal / 30) needs 0.155 r = 0.00155, 225
// times finer than H: its volume allows h = (pi 0.01^2 10 / 2e5)^(1/3) = 0.00250, the size it
// gets. A massive cylinder (radius 5, length 10, H = 0.577) whose cap has 100 holes of radius 0.1
// would need sqrt(0.048 25 pi / (200 pi)) = 0.077; its volume allows only 0.158, so H / 4 = 0.144
// holds.
void check_smallest_default_size()
{
  const double r = 0.01, length = 10, H = 0.35;
  const double tube_floor = SM::smallest_default_size(H, pi * r * r * length);
  SWEEP_CHECK_NEAR(tube_floor, std::cbrt(pi * r * r * length / SM::max_default_hexahedra), 1e-12);
  SWEEP_CHECK_NEAR(tube_floor, 0.00250, 1e-5);
  SWEEP_CHECK_NEAR(SM::curvature_element_size({{{circle(r, 400)}, pi * r * r}}, H, 0.004, tube_floor), tube_floor, 1e-15);
  // A tube ten times thicker reaches its own curvature size, 0.155 of its radius.
  const double R = 0.1;
  const double thicker = SM::curvature_element_size({{{circle(R, 400)}, pi * R * R}}, H, 0.004,
                                                    SM::smallest_default_size(H, pi * R * R * length));
  SWEEP_CHECK_NEAR(thicker, std::sqrt(0.024) * R, 1e-3 * R);
  // The massive cylinder: the floor is H / 4.
  const double massive_H = 0.577, massive_volume = pi * 25 * length;
  SWEEP_CHECK_NEAR(SM::smallest_default_size(massive_H, massive_volume), massive_H / 4, 1e-15);
  std::vector<SM::Cap_curve> holes{circle(5., 400)};
  for(int i = 0; i < 100; ++i) holes.push_back(circle(0.1, 100));
  SWEEP_CHECK_NEAR(SM::curvature_element_size({{holes, pi * 25 - 100 * pi * 0.01}}, massive_H, 0.004,
                                              SM::smallest_default_size(massive_H, massive_volume)),
                   massive_H / 4, 1e-15);
}

// layers_for_bend(): at most sqrt(6 * budget) radians per layer, never fewer layers than from the
// size, never more than 4 times those; and the volume a layer's chord keeps, sin(a) / a, within the
// budget there.
void check_layers_for_bend()
{
  const double pi = 3.14159265358979323846, budget = 0.004, per_layer = std::sqrt(6 * budget);
  SWEEP_CHECK(SM::layers_for_bend(0., 5, budget) == 5);
  SWEEP_CHECK(SM::layers_for_bend(pi / 2, 5, budget) == 11); // ceil(1.5708 / 0.1549)
  SWEEP_CHECK(SM::layers_for_bend(pi / 2, 5, SM::default_bend_volume_budget) == 15); // ceil(1.5708 / 0.1095)
  SWEEP_CHECK(SM::layers_for_bend(pi / 2, 20, budget) == 20);
  SWEEP_CHECK(SM::layers_for_bend(pi, 2, budget) == 8); // 21 wanted, 4 x 2 at most
  for(double bend : {0.3, 1.0, 1.7453, 3.0})
  {
    const std::size_t layers = SM::layers_for_bend(bend, 10, budget); // the cap (40) not reached
    const double alpha = bend / double(layers);
    SWEEP_CHECK(layers >= 10 && alpha <= per_layer && 1 - std::sin(alpha) / alpha <= budget);
    SWEEP_CHECK(layers == 10 || bend / double(layers - 1) > per_layer); // the fewest
  }
}

} // namespace

int main()
{
  check_thin_circle();
  check_large_square_with_fillets();
  check_smallest_default_size();
  check_layers_for_bend();
  return sweep_test::finish("test_curvature_element_sizes");
}
