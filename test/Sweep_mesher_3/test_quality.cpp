// Tests of Hexahedron_quality.h: hand-derived exact values, invariances, the summary, and a
// sample file (quality_samples.txt) that checks/quality_verdict.py compares with VTK's Verdict.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>

#include "sweep_test_checks.h"

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace SM = CGAL::Sweep_3;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef std::array<Point_3, 8> Hex;

namespace {

const double tol = 1e-12;

// The unit cube in VTK_HEXAHEDRON order.
const double cube[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
                            { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };

Hex box(double a, double b, double c)
{
  Hex h;
  for(int i = 0; i < 8; ++i)
    h[i] = Point_3(a * cube[i][0], b * cube[i][1], c * cube[i][2]);
  return h;
}

// Unit cube sheared by x' = x + t z.
Hex sheared(double t)
{
  Hex h;
  for(int i = 0; i < 8; ++i)
    h[i] = Point_3(cube[i][0] + t * cube[i][2], cube[i][1], cube[i][2]);
  return h;
}

// Square [-1,1]^2 at z = 0, the same square rotated by 90 degrees at z = height.
Hex twisted_90(double height)
{
  Hex h;
  for(int i = 0; i < 4; ++i)
  {
    const double x = 2 * cube[i][0] - 1, y = 2 * cube[i][1] - 1;
    h[i] = Point_3(x, y, 0);
    h[i + 4] = Point_3(-y, x, height); // rotation by +90 degrees about z
  }
  return h;
}

struct Sample
{
  std::string label;
  Hex hex;
};

std::vector<Sample>& samples()
{
  static std::vector<Sample> s;
  return s;
}

void record(const std::string& label, const Hex& h) { samples().push_back(Sample{ label, h }); }

void check_exact(const std::string& label, const Hex& h, double sj, double cond)
{
  record(label, h);
  const double got_sj = SM::hexahedron_scaled_jacobian(h);
  const double got_cond = SM::hexahedron_condition_number(h);
  if(!(std::abs(got_sj - sj) <= tol * (std::max)(1., std::abs(sj))))
    sweep_test::report(("scaled Jacobian of " + label).c_str(), __FILE__, __LINE__,
                       std::to_string(got_sj) + " vs " + std::to_string(sj));
  if(!(std::abs(got_cond - cond) <= tol * (std::max)(1., std::abs(cond))))
    sweep_test::report(("condition number of " + label).c_str(), __FILE__, __LINE__,
                       std::to_string(got_cond) + " vs " + std::to_string(cond));
}

// Rigid motion + uniform scaling: the metrics are invariant.
Hex transformed(const Hex& h, double angle, double scale, const K::Vector_3& shift)
{
  // rotation about the axis (1,2,2)/3 by angle (Rodrigues)
  const double n[3] = { 1. / 3, 2. / 3, 2. / 3 };
  const double c = std::cos(angle), s = std::sin(angle);
  Hex out;
  for(int i = 0; i < 8; ++i)
  {
    const double p[3] = { h[i].x(), h[i].y(), h[i].z() };
    const double d = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
    const double x[3] = { n[1] * p[2] - n[2] * p[1], n[2] * p[0] - n[0] * p[2],
                          n[0] * p[1] - n[1] * p[0] };
    double r[3];
    for(int k = 0; k < 3; ++k)
      r[k] = scale * (p[k] * c + x[k] * s + n[k] * d * (1 - c));
    out[i] = Point_3(r[0], r[1], r[2]) + shift;
  }
  return out;
}

void test_exact_values()
{
  // Unit cube: every frame is the identity.
  check_exact("unit_cube", box(1, 1, 1), 1., 1.);

  // Box a x b x c: every frame is diag(a,b,c) (up to a permutation and signs with
  // determinant +abc), so the scaled Jacobian is 1 and
  // |A|_F |A^-1|_F / 3 = sqrt(a^2+b^2+c^2) sqrt(1/a^2+1/b^2+1/c^2) / 3.
  {
    const double a = 1, b = 2, c = 3;
    const double cond = std::sqrt(a * a + b * b + c * c) *
                        std::sqrt(1 / (a * a) + 1 / (b * b) + 1 / (c * c)) / 3;
    check_exact("box_1_2_3", box(a, b, c), 1., cond); // = 7 sqrt(14) / 18
    check_exact("box_0.1_5_0.7", box(0.1, 5, 0.7),
                1., std::sqrt(0.01 + 25 + 0.49) * std::sqrt(100 + 1 / 25. + 1 / 0.49) / 3);
  }

  // Shear x' = x + t z of the unit cube, t = tan(theta). At every corner the frame is, up to
  // signs, the columns e_x, e_y, (t, 0, 1): determinant 1, lengths 1, 1, sqrt(1 + t^2). The
  // centre axes are 4 e_x, 4 e_y, 4 (t, 0, 1): the same ratio. So
  //   scaled Jacobian = 1 / sqrt(1 + t^2) = cos(theta).
  // A = [[1,0,t],[0,1,0],[0,0,1]], A^-1 = [[1,0,-t],[0,1,0],[0,0,1]]:
  // |A|_F^2 = |A^-1|_F^2 = 3 + t^2, so condition = (3 + t^2) / 3 = 1 + tan^2(theta) / 3.
  {
    const double pi = 3.14159265358979323846;
    const double thetas[3] = { pi / 6, pi / 4, 1.2 };
    const char* names[3] = { "shear_30deg", "shear_45deg", "shear_1.2rad" };
    for(int i = 0; i < 3; ++i)
    {
      const double t = std::tan(thetas[i]);
      check_exact(names[i], sheared(t), std::cos(thetas[i]), 1 + t * t / 3);
    }
  }

  // Top face rotated by 90 degrees: bottom (-1,-1,0) (1,-1,0) (1,1,0) (-1,1,0), top the same
  // rotated by +90 degrees at height h. At corner 0 the frame is (2,0,0), (0,2,0), (2,0,h):
  // det = 4h, lengths 2, 2, sqrt(4 + h^2); at corner 4 it is (-2,0,0), (0,2,0), (-2,0,-h):
  // the same numbers; the 4-fold symmetry gives the other corners. The centre axes are
  // (4,4,0), (-4,4,0), (0,0,4h): orthogonal, ratio 1. Hence
  //   scaled Jacobian = h / sqrt(4 + h^2);
  // cross products of the corner-0 columns: (0,0,4), (2h,0,-4), (0,2h,0), so
  //   condition = sqrt((12 + h^2)(32 + 8 h^2)) / (4h) / 3.
  // h = 2: 1/sqrt(2) and 4/3. (The centre frame would give sqrt(10)/3 < 4/3.)
  for(double h : { 2., 1., 0.5 })
    check_exact("twist90_h" + std::to_string(h), twisted_90(h), h / std::sqrt(4 + h * h),
                std::sqrt((12 + h * h) * (32 + 8 * h * h)) / (4 * h) / 3);

  // Node 4 pulled through the bottom face to (0,0,-1): at corner 0 the frame is e_x, e_y,
  // -e_z, normalized triple product -1, the lowest possible value. Corner 0's determinant is
  // negative, so the condition number is Verdict's 1e30 / 3.
  {
    Hex h = box(1, 1, 1);
    h[4] = Point_3(0, 0, -1);
    check_exact("node4_through_bottom", h, -1., SM::verdict_huge_value / 3);
  }

  // Flat hexahedron: top face = bottom face shifted by (0.5,0,0) in its own plane z = 0. The
  // vertical edges (0.5,0,0) are parallel to a bottom edge: every determinant is exactly 0
  // while no vector vanishes, so the scaled Jacobian is 0 (inverted) and the condition 1e30/3.
  {
    Hex h = box(1, 1, 1);
    for(int i = 4; i < 8; ++i)
      h[i] = Point_3(cube[i][0] + 0.5, cube[i][1], 0);
    check_exact("flat", h, 0., SM::verdict_huge_value / 3);
  }

  // Collapsed edge: node 1 on node 0. Verdict returns its "huge" value 1e30 for the scaled
  // Jacobian (zero-length edge) and 1e30/3 for the condition (zero determinant).
  {
    Hex h = box(1, 1, 1);
    h[1] = h[0];
    check_exact("collapsed_edge_0_1", h, SM::verdict_huge_value, SM::verdict_huge_value / 3);
  }

  // Node 6 pulled inside to (0.2,0.2,0.2): the corner frames at 6 turns over. Only the sign
  // is derived here; the value is compared with VTK by quality_verdict.py.
  {
    Hex h = box(1, 1, 1);
    h[6] = Point_3(0.2, 0.2, 0.2);
    record("node6_pulled_inside", h);
    SWEEP_CHECK(SM::hexahedron_scaled_jacobian(h) < 0);
    SWEEP_CHECK(SM::hexahedron_condition_number(h) == SM::verdict_huge_value / 3);
  }

  // Found by a numerical search: all 8 corner frames have a normalized triple product
  // >= 0.499, but the centre frame (principal axes) is turned over: -0.9957. Verdict's
  // scaled Jacobian sees it (negative), its condition number does not (corners only: finite,
  // 2.777). This sample shows VTK 9.1 uses the centre for one metric and not the other.
  {
    const double c[8][3] = { { 0.93, 0.45, 1.12 }, { 0.24, 1.08, 0.97 }, { 1.47, 0.33, -0.59 },
                             { 0.0, 0.74, -1.11 }, { 0.37, -0.55, 0.1 }, { -0.05, 0.66, 0.56 },
                             { 1.87, 0.95, 0.15 }, { 0.59, 1.33, -0.44 } };
    Hex h;
    for(int i = 0; i < 8; ++i)
      h[i] = Point_3(c[i][0], c[i][1], c[i][2]);
    record("centre_turned_over", h);
    SWEEP_CHECK(SM::hexahedron_scaled_jacobian(h) < -0.99);
    SWEEP_CHECK(SM::hexahedron_condition_number(h) > 1 && SM::hexahedron_condition_number(h) < 3);
  }
}

// Random perturbations of the unit cube (fixed seed), plus rigid motions of them.
void test_random_and_invariance()
{
  std::mt19937 gen(20260311u);
  std::uniform_real_distribution<double> noise(-1., 1.);
  const double amplitudes[4] = { 0.05, 0.2, 0.4, 0.7 };
  int inverted = 0, valid = 0;
  for(int a = 0; a < 4; ++a)
    for(int k = 0; k < 6; ++k)
    {
      Hex h;
      for(int i = 0; i < 8; ++i)
        h[i] = Point_3(cube[i][0] + amplitudes[a] * noise(gen), cube[i][1] + amplitudes[a] * noise(gen),
                       cube[i][2] + amplitudes[a] * noise(gen));
      record("random_a" + std::to_string(amplitudes[a]).substr(0, 4) + "_" + std::to_string(k), h);
      const double sj = SM::hexahedron_scaled_jacobian(h);
      const double cond = SM::hexahedron_condition_number(h);
      SWEEP_CHECK(sj >= -1 - tol && sj <= 1 + tol);
      if(sj > 0)
      {
        ++valid;
        SWEEP_CHECK(cond >= 1 - tol && cond < SM::verdict_huge_value / 3);
      }
      else
        ++inverted;

      // Invariance under rotation, translation and uniform scaling.
      const Hex t = transformed(h, 0.3 + k, 2.5, K::Vector_3(10, -3, 7));
      if(k == 0)
        record("random_a" + std::to_string(amplitudes[a]).substr(0, 4) + "_moved", t);
      SWEEP_CHECK_NEAR(SM::hexahedron_scaled_jacobian(t), sj, 1e-12);
      if(cond < 1e29)
        SWEEP_CHECK_NEAR(SM::hexahedron_condition_number(t) / cond, 1., 1e-12);
      else
        SWEEP_CHECK(SM::hexahedron_condition_number(t) == cond);
    }
  std::cout << "random hexahedra: " << valid << " valid, " << inverted << " inverted" << std::endl;
  SWEEP_CHECK(valid >= 10);
  SWEEP_CHECK(inverted >= 2); // the large amplitudes invert some: VTK must agree on those too
}

// Any kernel: Simple_cartesian<double> gives the same numbers as Epick.
void test_other_kernel()
{
  typedef CGAL::Simple_cartesian<double> SC;
  const Hex h = sheared(0.75);
  std::array<SC::Point_3, 8> q;
  for(int i = 0; i < 8; ++i)
    q[i] = SC::Point_3(h[i].x(), h[i].y(), h[i].z());
  SWEEP_CHECK(SM::hexahedron_scaled_jacobian(q) == SM::hexahedron_scaled_jacobian(h));
  SWEEP_CHECK(SM::hexahedron_condition_number(q, SC()) == SM::hexahedron_condition_number(h, K()));
  SWEEP_CHECK_NEAR(SM::hexahedron_scaled_jacobian(q), 0.8, 1e-15); // 1/sqrt(1 + 0.5625)

  SM::Hexahedral_mesh_3<SC::Point_3> mesh;
  mesh.points().assign(q.begin(), q.end());
  mesh.hexahedra().push_back({ { 0, 1, 2, 3, 4, 5, 6, 7 } });
  const SM::Quality_summary s = SM::compute_quality_summary(mesh);
  SWEEP_CHECK(s.number_of_hexahedra == 1);
  SWEEP_CHECK_NEAR(s.min_scaled_jacobian, 0.8, 1e-15);
  SWEEP_CHECK(s.scaled_jacobian_histogram[4] == 1);
}

void add_hex(SM::Hexahedral_mesh_3<Point_3>& mesh, const Hex& h)
{
  const std::size_t first = mesh.points().size();
  mesh.points().insert(mesh.points().end(), h.begin(), h.end());
  SM::Hexahedral_mesh_3<Point_3>::Hexahedron cell;
  for(std::size_t i = 0; i < 8; ++i)
    cell[i] = first + i;
  mesh.hexahedra().push_back(cell);
}

void test_summary()
{
  {
    SM::Hexahedral_mesh_3<Point_3> empty;
    const SM::Quality_summary s = SM::compute_quality_summary(empty);
    SWEEP_CHECK(s.number_of_hexahedra == 0 && s.number_of_inverted == 0 && !s.has_inverted());
    SWEEP_CHECK(std::isnan(s.min_scaled_jacobian) && std::isnan(s.mean_condition_number));
    std::ostringstream os;
    SM::print_quality_summary(os, s);
    SWEEP_CHECK(os.str().find("n/a") != std::string::npos);
  }

  // Seven cells with known values (see test_exact_values):
  //   cube               sj 1          cond 1              bin [0.8,1]
  //   box 1x2x3          sj 1          cond 7 sqrt(14)/18  bin [0.8,1]
  //   shear t=1          sj 1/sqrt(2)  cond 4/3            bin [0.5,0.8)
  //   shear t=3          sj 1/sqrt(10) cond 4              bin [0.2,0.5)
  //   shear t=5          sj 1/sqrt(26) cond 28/3           bin (0,0.2)
  //   node 4 at (0,0,-1) sj -1         (inverted)          bin <= 0
  //   collapsed edge     sj 0 (degenerate, Verdict's 1e30) bin <= 0
  SM::Hexahedral_mesh_3<Point_3> mesh;
  add_hex(mesh, box(1, 1, 1));
  add_hex(mesh, box(1, 2, 3));
  add_hex(mesh, sheared(1));
  add_hex(mesh, sheared(3));
  add_hex(mesh, sheared(5));
  Hex inv = box(1, 1, 1);
  inv[4] = Point_3(0, 0, -1);
  add_hex(mesh, inv);
  Hex deg = box(1, 1, 1);
  deg[1] = deg[0];
  add_hex(mesh, deg);

  const SM::Quality_summary s = SM::compute_quality_summary(mesh);
  SWEEP_CHECK(s.number_of_hexahedra == 7);
  SWEEP_CHECK(s.number_of_inverted == 2);
  SWEEP_CHECK(s.number_of_degenerate == 1);
  SWEEP_CHECK(s.has_inverted());
  SWEEP_CHECK_NEAR(s.min_scaled_jacobian, -1., tol);
  SWEEP_CHECK_NEAR(s.max_scaled_jacobian, 1., tol);
  SWEEP_CHECK_NEAR(s.mean_scaled_jacobian,
                   (1 + 1 + 1 / std::sqrt(2.) + 1 / std::sqrt(10.) + 1 / std::sqrt(26.) - 1 + 0) / 7,
                   tol);
  SWEEP_CHECK_NEAR(s.min_condition_number, 1., tol);
  SWEEP_CHECK_NEAR(s.max_condition_number, 28. / 3, tol);
  SWEEP_CHECK_NEAR(s.mean_condition_number,
                   (1 + 7 * std::sqrt(14.) / 18 + 4. / 3 + 4 + 28. / 3) / 5, tol);
  const std::array<std::size_t, 5> expected = { { 2, 1, 1, 1, 2 } };
  SWEEP_CHECK(s.scaled_jacobian_histogram == expected);

  const std::vector<double> sj = SM::scaled_jacobians(mesh);
  SWEEP_CHECK(sj.size() == 7);
  SWEEP_CHECK_NEAR(sj[3], 1 / std::sqrt(10.), tol);
  SWEEP_CHECK(sj[6] == SM::verdict_huge_value); // raw Verdict value for the degenerate cell
  const std::vector<double> cn = SM::condition_numbers(mesh);
  SWEEP_CHECK(cn.size() == 7);
  SWEEP_CHECK_NEAR(cn[4], 28. / 3, tol);

  std::ostringstream os;
  SM::print_quality_summary(os, s);
  const std::string text = os.str();
  std::cout << text;
  SWEEP_CHECK(text.find("Hexahedra:                   7") != std::string::npos);
  SWEEP_CHECK(text.find("Inverted (scaled Jac. <= 0): 2") != std::string::npos);
  SWEEP_CHECK(text.find("min -1") != std::string::npos);
  SWEEP_CHECK(text.find("[0.5, 0.8) ") != std::string::npos);
}

// One line per sample: label, 24 coordinates, our scaled Jacobian, our condition number.
void write_samples(const char* file_name)
{
  std::ofstream out(file_name);
  SWEEP_CHECK(out.good());
  out << "# label x0 y0 z0 ... x7 y7 z7 scaled_jacobian condition_number (VTK_HEXAHEDRON order)\n";
  out << std::setprecision(17);
  for(const Sample& s : samples())
  {
    out << s.label;
    for(const Point_3& p : s.hex)
      out << ' ' << p.x() << ' ' << p.y() << ' ' << p.z();
    out << ' ' << SM::hexahedron_scaled_jacobian(s.hex) << ' '
        << SM::hexahedron_condition_number(s.hex) << '\n';
  }
  SWEEP_CHECK(out.good());
  std::cout << "wrote " << samples().size() << " samples to " << file_name << std::endl;
  SWEEP_CHECK(samples().size() >= 20);
}

} // namespace

int main()
{
  test_exact_values();
  test_random_and_invariance();
  test_other_kernel();
  test_summary();
  write_samples("quality_samples.txt");
  return sweep_test::finish("test_quality");
}
