// Tests of Target_cap_smoothing.h: the target smoothing of the paper's example 5 kind on a grid
// whose top side dips, then two families of synthetic caps in uv generated with fixed seeds (a
// disc or annulus source; a target boundary that is a star, the unit circle spaced as a star's
// arc length, an annulus whose hole moves and resizes, or a strongly anisotropic affine image
// with a non-affine perturbation; the target interior is eq. 14's projection), within the issue's
// ranges and beyond them. Every case must end without a folded quad, above a measured quality
// floor, with its boundary nodes unchanged bit for bit, and the fallback alone must unfold every
// case too. Targets that cannot be meshed without folds (a loop that crosses itself, a hole
// reversed or outside, a corner fixed by the boundary) are refused with the reason, and the
// class throws FOLDED_TARGET_CAP; the class sweeps the issue's solids (stars, a moving hole).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_of_uv_domain.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_projection.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_smoothing.h>

#include "sweep_test_checks.h"
#include "sweep_test_lofts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace SM = CGAL::Sweep_3;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef std::vector<std::vector<Eigen::Vector2d>> Uv_loops;

namespace {

const double pi = std::acos(-1.);

struct Flat_cap
{
  typedef ::Point_2 Point_2;
  typedef ::Point_3 Point_3;
  Point_3 point(const Point_2& p) const { return Point_3(p.x(), p.y(), 0.); }
};

// Reproducible across standard libraries: mt19937's output is specified, the distributions are not.
struct Random
{
  explicit Random(std::uint32_t seed) : engine(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * (double(engine()) / 4294967296.); }
  int integer(int lo, int hi) { return lo + int(engine() % std::uint32_t(hi - lo + 1)); }
  std::mt19937 engine;
};

SM::Cap_quad_mesh cap_of(const Mesh& mesh)
{
  const auto uv = mesh.property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
  return SM::make_cap_quad_mesh(mesh, mesh.points(), uv, K());
}

std::vector<Point_2> circle(const Eigen::Vector2d& centre, double radius, int nodes)
{
  std::vector<Point_2> loop;
  for(int i = 0; i < nodes; ++i)
  {
    const double a = 2 * pi * i / nodes;
    loop.push_back(Point_2(centre[0] + radius * std::cos(a), centre[1] + radius * std::sin(a)));
  }
  return loop;
}

// The source caps, in the plane z = 0 of their uv: structured (O-grid, polar grid) and
// unstructured (the cap mesher, with the unit circle's node spacing).
SM::Cap_quad_mesh disc_o_grid(std::size_t n, std::size_t layers)
{
  Mesh mesh;
  SM::make_disc_o_grid(mesh, Flat_cap(), n, layers, K());
  return cap_of(mesh);
}
Mesh unstructured_disc_mesh(int nodes)
{
  Mesh mesh;
  SM::make_quad_mesh_of_uv_domain(mesh, std::vector<std::vector<Point_2>>{circle({0, 0}, 1, nodes)}, 2 * pi / nodes, Flat_cap());
  return mesh;
}
SM::Cap_quad_mesh unstructured_disc(int nodes) { return cap_of(unstructured_disc_mesh(nodes)); }
SM::Cap_quad_mesh annulus_polar_grid(double inner_radius, std::size_t angular, std::size_t radial)
{
  Mesh mesh;
  SM::make_annulus_polar_grid(mesh, Flat_cap(), inner_radius, 1., angular, radial, K());
  return cap_of(mesh);
}
Mesh unstructured_annulus_mesh(const Eigen::Vector2d& hole_centre, double hole_radius, int outer_nodes, int hole_nodes)
{
  Mesh mesh;
  std::vector<Point_2> hole = circle(hole_centre, hole_radius, hole_nodes);
  std::reverse(hole.begin(), hole.end());
  SM::make_quad_mesh_of_uv_domain(mesh, std::vector<std::vector<Point_2>>{circle({0, 0}, 1, outer_nodes), hole},
                                  2 * pi / outer_nodes, Flat_cap());
  return mesh;
}
SM::Cap_quad_mesh unstructured_annulus(const Eigen::Vector2d& hole_centre, double hole_radius, int outer_nodes, int hole_nodes)
{
  return cap_of(unstructured_annulus_mesh(hole_centre, hole_radius, outer_nodes, hole_nodes));
}

double signed_area(const std::vector<Eigen::Vector2d>& loop)
{
  double twice = 0;
  for(std::size_t i = 0; i < loop.size(); ++i)
  {
    const Eigen::Vector2d &a = loop[i], &b = loop[(i + 1) % loop.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return twice / 2;
}

Eigen::Vector2d loop_centre(const std::vector<Eigen::Vector2d>& loop)
{
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for(const Eigen::Vector2d& p : loop) sum += p;
  return sum / double(loop.size());
}

// A target boundary node from its source parameter: `outer` says which loop it is on, `centre`
// is its source loop's centre.
typedef std::function<Eigen::Vector2d(const Eigen::Vector2d& uv, bool outer, const Eigen::Vector2d& centre)> Boundary_map;

struct Target_case
{
  std::string name;
  SM::Cap_quad_mesh source;
  Uv_loops target_boundary; // target_boundary[l][j] for source.boundary_loops[l][j]
};

std::vector<Eigen::Vector2d> loop_uv(const SM::Cap_quad_mesh& cap, std::size_t l)
{
  std::vector<Eigen::Vector2d> uv;
  for(std::size_t v : cap.boundary_loops[l]) uv.push_back(cap.uv[v]);
  return uv;
}

std::size_t outer_loop(const SM::Cap_quad_mesh& cap)
{
  std::size_t outer = 0;
  for(std::size_t l = 1; l < cap.boundary_loops.size(); ++l)
    if(std::abs(signed_area(loop_uv(cap, l))) > std::abs(signed_area(loop_uv(cap, outer)))) outer = l;
  return outer;
}

Target_case make_case(const std::string& name, const SM::Cap_quad_mesh& source, const Boundary_map& map)
{
  Target_case c{name, source, {}};
  const std::size_t outer = outer_loop(source);
  for(std::size_t l = 0; l < source.boundary_loops.size(); ++l)
  {
    const std::vector<Eigen::Vector2d> uv = loop_uv(source, l);
    const Eigen::Vector2d centre = loop_centre(uv);
    c.target_boundary.emplace_back();
    for(const Eigen::Vector2d& p : uv) c.target_boundary.back().push_back(map(p, l == outer, centre));
  }
  return c;
}

// The angle of p about `centre`, moved by a monotone jitter: the boundary nodes of a real target
// are spaced differently from the source's (a cap parameterized with its outer loop on the unit
// circle by arc length spaces them as the arc length of its lobes, at twice the lobes'
// frequency). `steepness` < 1 is the largest relative change of the spacing.
double jittered_angle(const Eigen::Vector2d& p, const Eigen::Vector2d& centre, double steepness, int mode, double phase)
{
  const double a = std::atan2(p[1] - centre[1], p[0] - centre[0]);
  return a + steepness / mode * std::sin(mode * a + phase);
}

Eigen::Vector2d polar(const Eigen::Vector2d& centre, double radius, double angle)
{
  return centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

// (i) a star r = R (1 + a cos(k theta + phi)) for the outer loop; holes keep their shape.
Boundary_map star(int k, double a, double phase, double jitter)
{
  return [=](const Eigen::Vector2d& p, bool outer, const Eigen::Vector2d& centre) -> Eigen::Vector2d {
    if(!outer) return p;
    const double angle = jittered_angle(p, centre, jitter, 2 * k, phase);
    return polar(centre, 1 + a * std::cos(k * angle + phase), angle);
  };
}

// (i') what a real star-shaped target looks like in its parameterization (outer loop on the unit
// circle by arc length): the circle, with the nodes at the star's normalized arc length.
Boundary_map star_spacing_on_circle(int k, double a, double phase)
{
  const int samples = 4096;
  std::vector<double> length(samples + 1, 0.);
  for(int i = 1; i <= samples; ++i)
  {
    const double t = 2 * pi * (i - 0.5) / samples;
    const double r = 1 + a * std::cos(k * t + phase), dr = -a * k * std::sin(k * t + phase);
    length[i] = length[i - 1] + std::hypot(r, dr) * 2 * pi / samples;
  }
  return [=](const Eigen::Vector2d& p, bool outer, const Eigen::Vector2d& centre) -> Eigen::Vector2d {
    if(!outer) return p;
    double angle = std::atan2(p[1] - centre[1], p[0] - centre[0]);
    if(angle < 0) angle += 2 * pi;
    const double x = angle / (2 * pi) * samples;
    const int i = std::min(samples - 1, int(x));
    const double s = length[i] + (x - i) * (length[i + 1] - length[i]);
    return polar(centre, (p - centre).norm(), 2 * pi * s / length[samples]);
  };
}

// (ii) the outer circle kept (its nodes jittered), the hole moved by `shift` and scaled by `scale`.
Boundary_map moved_hole(const Eigen::Vector2d& shift, double scale, double jitter, double phase)
{
  return [=](const Eigen::Vector2d& p, bool outer, const Eigen::Vector2d& centre) -> Eigen::Vector2d {
    const double angle = jittered_angle(p, centre, jitter, 4, phase);
    const double radius = (p - centre).norm();
    return outer ? polar(centre, radius, angle) : polar(centre + shift, scale * radius, angle);
  };
}

// (iii) an affine image x -> A x + t of the boundary perturbed radially by
// 1 + e cos(m theta + phase) about each loop's centre.
Boundary_map perturbed_affine(const Eigen::Matrix2d& A, double e, int m, double phase)
{
  return [=](const Eigen::Vector2d& p, bool, const Eigen::Vector2d& centre) -> Eigen::Vector2d {
    const double angle = std::atan2(p[1] - centre[1], p[0] - centre[0]);
    const Eigen::Vector2d q = centre + (1 + e * std::cos(m * angle + phase)) * (p - centre);
    return A * q + Eigen::Vector2d(0.3, -0.2);
  };
}

Eigen::Matrix2d anisotropic_map(double stretch, double shear, double turn, bool mirrored)
{
  Eigen::Matrix2d rotation, scale, skew;
  rotation << std::cos(turn), -std::sin(turn), std::sin(turn), std::cos(turn);
  scale << stretch, 0, 0, (mirrored ? -1. : 1.) / stretch;
  skew << 1, shear, 0, 1;
  return rotation * scale * skew;
}

// The ranges a family draws from.
struct Family_ranges
{
  std::string name;
  std::uint32_t seed;
  double lobe_min, lobe_max;             // star amplitude a of r = 1 + a cos(k theta + phi)
  double spacing_steepness;              // largest relative change of the boundary nodes' spacing
  double hole_shift_min, hole_shift_max; // in outer radii
  double hole_scale_min, hole_scale_max;
  double stretch_max, perturbation_max;  // affine images: singular value ratio stretch^2, radial perturbation
};
// The issue's ranges: k 3-7, a up to 0.35; holes moving up to 0.3 (from 0.3 on one side of the
// axis to 0.3 on the other for the off-centre ones) and resizing by 25 %.
const Family_ranges issue_ranges = {"issue's ranges", 2024, 0.15, 0.35, 0.6, 0.1, 0.3, 0.75, 1.25, 3., 0.2};
const Family_ranges beyond_ranges = {"beyond the issue's ranges", 2025, 0.35, 0.55, 0.9, 0.3, 0.45, 0.6, 1.3, 4., 0.3};

std::string fixed_digits(double x, int digits = 2)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

// 24 stars: O-grids, unstructured discs, annuli with a small hole near the centre.
void add_star_cases(const Family_ranges& r, Random& random, std::vector<Target_case>& cases)
{
  for(int i = 0; i < 24; ++i)
  {
    const int k = 3 + i % 5;
    const double a = random.uniform(r.lobe_min, r.lobe_max), phase = random.uniform(0, 2 * pi);
    const double jitter = random.uniform(0, r.spacing_steepness);
    SM::Cap_quad_mesh source;
    std::string kind;
    switch(i % 4)
    {
      case 0: source = disc_o_grid(6 + 2 * (i % 3), 3 + i % 4); kind = "O-grid"; break;
      case 1: source = unstructured_disc(40 + 4 * random.integer(0, 8)); kind = "disc"; break;
      case 2: source = disc_o_grid(10, 5); kind = "O-grid"; break;
      default: source = unstructured_annulus({random.uniform(-0.05, 0.05), 0.}, 0.25, 64, 20); kind = "annulus"; break;
    }
    cases.push_back(make_case("star k=" + std::to_string(k) + " a=" + fixed_digits(a) + " " + kind, source, star(k, a, phase, jitter)));
  }
}

// 8 unit circles spaced as a star's arc length.
void add_star_spacing_cases(const Family_ranges& r, Random& random, std::vector<Target_case>& cases)
{
  for(int i = 0; i < 8; ++i)
  {
    const int k = 3 + i % 5;
    const double a = random.uniform(r.lobe_min, r.lobe_max), phase = random.uniform(0, 2 * pi);
    const SM::Cap_quad_mesh source = i % 2 == 0 ? disc_o_grid(8 + i % 3, 4) : unstructured_disc(48 + 8 * (i % 3));
    cases.push_back(make_case("circle spaced as star k=" + std::to_string(k) + " a=" + fixed_digits(a) + (i % 2 == 0 ? " O-grid" : " disc"),
                              source, star_spacing_on_circle(k, a, phase)));
  }
}

// 24 annuli whose hole moves and resizes, kept 0.08 inside the outer circle.
void add_moved_hole_cases(const Family_ranges& r, Random& random, std::vector<Target_case>& cases)
{
  for(int i = 0; i < 24; ++i)
  {
    const double direction = random.uniform(0, 2 * pi), distance = random.uniform(r.hole_shift_min, r.hole_shift_max);
    const double scale = random.uniform(r.hole_scale_min, r.hole_scale_max), jitter = random.uniform(0, r.spacing_steepness);
    const double phase = random.uniform(0, 2 * pi);
    SM::Cap_quad_mesh source;
    Eigen::Vector2d shift;
    std::string kind;
    switch(i % 3)
    {
      case 0:
      {
        const double inner = random.uniform(0.35, 0.5);
        source = annulus_polar_grid(inner, 32 + 8 * (i % 4), 4 + i % 3);
        shift = std::min(distance, 0.92 - scale * inner) * Eigen::Vector2d(std::cos(direction), std::sin(direction));
        kind = "polar";
        break;
      }
      case 1:
        source = unstructured_annulus({0., 0.}, 0.4, 56, 28);
        shift = std::min(distance, 0.92 - scale * 0.4) * Eigen::Vector2d(std::cos(direction), std::sin(direction));
        kind = "annulus";
        break;
      default: // the hole crosses the axis, from `distance` on one side to `distance` on the other
        source = unstructured_annulus({-distance, 0.}, 0.25, 60, 20);
        shift = Eigen::Vector2d(2 * distance, 0);
        kind = "off-centre";
    }
    cases.push_back(make_case("hole moved " + fixed_digits(shift.norm()) + " x" + fixed_digits(scale) + " " + kind, source,
                              moved_hole(shift, scale, jitter, phase)));
  }
}

// 16 strongly anisotropic, sheared (every fourth mirrored) affine images with a radial perturbation.
void add_affine_cases(const Family_ranges& r, Random& random, std::vector<Target_case>& cases)
{
  for(int i = 0; i < 16; ++i)
  {
    const double stretch = random.uniform(1.5, r.stretch_max), shear = random.uniform(0, 1.5), turn = random.uniform(0, pi);
    const double e = random.uniform(0.05, r.perturbation_max), phase = random.uniform(0, 2 * pi);
    const int m = random.integer(2, 5);
    const SM::Cap_quad_mesh source = i % 2 == 0 ? disc_o_grid(8, 4) : annulus_polar_grid(0.4, 40, 5);
    cases.push_back(make_case("affine x" + fixed_digits(stretch * stretch, 1) + " shear " + fixed_digits(shear) +
                                (i % 2 == 0 ? " O-grid" : " polar") + (i % 4 == 3 ? " mirrored" : ""),
                              source, perturbed_affine(anisotropic_map(stretch, shear, turn, i % 4 == 3), e, m, phase)));
  }
}

std::vector<Target_case> target_case_family(const Family_ranges& ranges)
{
  std::vector<Target_case> cases;
  Random random(ranges.seed);
  add_star_cases(ranges, random, cases);
  add_star_spacing_cases(ranges, random, cases);
  add_moved_hole_cases(ranges, random, cases);
  add_affine_cases(ranges, random, cases);
  return cases;
}

// Eq. (14): the least-squares affine map of the boundary nodes applied to the interior.
std::vector<Eigen::Vector2d> projection_of_eq_14(const Target_case& c)
{
  std::vector<Eigen::Vector2d> source_boundary, target_boundary;
  for(std::size_t l = 0; l < c.source.boundary_loops.size(); ++l)
    for(std::size_t j = 0; j < c.source.boundary_loops[l].size(); ++j)
    {
      source_boundary.push_back(c.source.uv[c.source.boundary_loops[l][j]]);
      target_boundary.push_back(c.target_boundary[l][j]);
    }
  return SM::target_cap_parameters(c.source, c.target_boundary, SM::fit_parametric_affine_map(source_boundary, target_boundary));
}

// Worst scaled Jacobian in uv and number of folded quads, computed here independently (quads
// taken in the orientation of the target's boundary).
std::pair<double, std::size_t> quality_in_uv(const SM::Cap_quad_mesh& source, const std::vector<Eigen::Vector2d>& uv)
{
  double area = 0;
  for(const auto& q : source.quads)
    for(int c = 0; c < 4; ++c)
    {
      const Eigen::Vector2d &a = uv[q[c]], &b = uv[q[(c + 1) % 4]];
      area += a[0] * b[1] - a[1] * b[0];
    }
  double worst = 1;
  std::size_t folded = 0;
  for(auto q : source.quads)
  {
    if(area < 0) std::swap(q[1], q[3]);
    const auto p = [&](int c) { return Point_2(uv[q[c]][0], uv[q[c]][1]); };
    const double j = SM::quad_scaled_jacobian_in_uv(p(0), p(1), p(2), p(3));
    worst = std::min(worst, j);
    folded += !(j > 0);
  }
  return {worst, folded};
}

std::size_t moved_boundary_nodes(const SM::Cap_quad_mesh& source, const std::vector<Eigen::Vector2d>& before,
                                 const std::vector<Eigen::Vector2d>& after)
{
  std::size_t moved = 0;
  for(const auto& loop : source.boundary_loops)
    for(std::size_t v : loop) moved += !(after[v][0] == before[v][0] && after[v][1] == before[v][1]);
  return moved;
}

std::string method_name(SM::Target_smoothing_method method)
{
  switch(method)
  {
    case SM::Target_smoothing_method::NONE: return "projection kept";
    case SM::Target_smoothing_method::LAPLACIAN_UNTANGLING: return "Laplacian untangling";
    case SM::Target_smoothing_method::HARMONIC_MAP: return "harmonic map";
    default: return "optimization untangling";
  }
}

// Min, 5 % and median of the worst quads of a set of cases; returns the min.
double print_distribution(const std::string& what, std::vector<double> worst)
{
  if(worst.empty()) return 1.;
  std::sort(worst.begin(), worst.end());
  std::cout << "  " << std::left << std::setw(44) << what << std::right << std::setw(3) << worst.size() << " cases, worst quad in uv: min "
            << fixed_digits(worst.front(), 3) << ", 5% " << fixed_digits(worst[worst.size() / 20], 3) << ", median "
            << fixed_digits(worst[worst.size() / 2], 3) << std::endl;
  return worst.front();
}

// The fallback alone (harmonic map, Knupp's untangling, guarded smoother) on the projection of
// eq. 14: returns the worst quad, or -1 if a quad stays folded.
double fallback_alone(const Target_case& c, const std::vector<Eigen::Vector2d>& projected, bool& untangled)
{
  namespace QS = SM::internal::quad_smoothing;
  std::vector<QS::Point> uv(projected.size()), source_uv(projected.size());
  for(std::size_t i = 0; i < uv.size(); ++i)
  {
    uv[i] = {projected[i][0], projected[i][1]};
    source_uv[i] = {c.source.uv[i][0], c.source.uv[i][1]};
  }
  const auto quads = QS::counterclockwise_quads(uv, c.source.quads);
  std::vector<bool> fixed(uv.size(), false);
  for(const auto& loop : c.source.boundary_loops)
    for(std::size_t v : loop) fixed[v] = true;
  SM::Target_smoothing_report report;
  SM::internal::target_smoothing::untangle_from_harmonic_map(source_uv, uv, quads, fixed, report);
  untangled = report.folded_after_harmonic_map > 0;
  return SM::internal::target_untangling::folded_quads(uv, quads).empty() ? SM::internal::target_untangling::worst_quad(uv, quads)
                                                                          : -1.;
}

struct Family_figures
{
  double smoothed_min = 1, fallback_min = 1, fallback_alone_min = 1;
  std::size_t fallback_cases = 0, optimization_cases = 0;
};

// Every case of the family through smooth_target_cap_parameters(), and through the fallback alone.
Family_figures check_family(const Family_ranges& ranges)
{
  const std::vector<Target_case> cases = target_case_family(ranges);
  std::cout << "target cap family, " << ranges.name << " (seed " << ranges.seed << "):" << std::endl;
  SWEEP_CHECK(cases.size() >= 50);
  std::vector<double> all, smoothed, fallback, alone, alone_untangled;
  Family_figures figures;
  for(const Target_case& c : cases)
  {
    const std::vector<Eigen::Vector2d> projected = projection_of_eq_14(c);
    std::vector<Eigen::Vector2d> uv = projected;
    const SM::Target_smoothing_report report =
      SM::smooth_target_cap_parameters(c.source, uv, std::vector<bool>(uv.size(), false), SM::Target_smoothing::WHEN_NEEDED);
    const auto after = quality_in_uv(c.source, uv);
    bool untangled = false;
    const double alone_worst = fallback_alone(c, projected, untangled);
    std::cout << "  " << std::left << std::setw(36) << c.name << std::right << " quads " << std::setw(3) << c.source.quads.size()
              << " folded " << std::setw(2) << report.folded_before << " -> first try " << std::setw(2) << report.folded_after_first_try
              << ", harmonic " << std::setw(2) << report.folded_after_harmonic_map << ", sweeps " << std::setw(3)
              << report.optimization_sweeps << " -> " << report.folded_after << "; min " << std::setw(6) << fixed_digits(report.min_before, 3)
              << " -> " << fixed_digits(after.first, 3) << " (" << method_name(report.method) << "); fallback alone "
              << fixed_digits(alone_worst, 3) << std::endl;
    SWEEP_CHECK(after.second == 0 && report.folded_after == 0 && report.failure_reason.empty());
    SWEEP_CHECK(moved_boundary_nodes(c.source, projected, uv) == 0); // bit for bit
    SWEEP_CHECK_NEAR(report.min_after, after.first, 1e-12);
    SWEEP_CHECK(alone_worst > 0);
    // The method: the projection when it does not fold, the first try when it unfolds it, the
    // fallback where the first try leaves folds.
    if(report.folded_before == 0) SWEEP_CHECK(report.method == SM::Target_smoothing_method::NONE && uv == projected);
    else if(report.folded_after_first_try == 0) SWEEP_CHECK(report.method == SM::Target_smoothing_method::LAPLACIAN_UNTANGLING);
    else
    {
      SWEEP_CHECK(report.method == (report.folded_after_harmonic_map > 0 ? SM::Target_smoothing_method::OPTIMIZATION_UNTANGLING
                                                                         : SM::Target_smoothing_method::HARMONIC_MAP));
      SWEEP_CHECK((report.optimization_sweeps > 0) == (report.folded_after_harmonic_map > 0));
      fallback.push_back(after.first);
      ++figures.fallback_cases;
      figures.optimization_cases += report.folded_after_harmonic_map > 0;
    }
    all.push_back(after.first);
    if(report.smoothed) smoothed.push_back(after.first);
    alone.push_back(alone_worst);
    if(untangled) alone_untangled.push_back(alone_worst);
  }
  print_distribution("all (unsmoothed ones: eq. 14 as it is)", all);
  figures.smoothed_min = print_distribution("smoothed (eq. 14 folds)", smoothed);
  figures.fallback_min = print_distribution("ended by the fallback", fallback);
  figures.fallback_alone_min = print_distribution("the fallback alone, every case", alone);
  print_distribution("the fallback alone, harmonic map folded", alone_untangled);
  return figures;
}

// An n x n grid of the unit square, counterclockwise, its boundary loop from (0, 0).
SM::Cap_quad_mesh unit_square_grid(int n)
{
  SM::Cap_quad_mesh grid;
  const auto node = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      grid.uv.emplace_back(double(i) / n, double(j) / n);
      grid.points.emplace_back(double(i) / n, double(j) / n, 0.);
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) grid.quads.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  grid.boundary_loops.emplace_back();
  for(int i = 0; i < n; ++i) grid.boundary_loops[0].push_back(node(i, 0));
  for(int j = 0; j < n; ++j) grid.boundary_loops[0].push_back(node(n, j));
  for(int i = n; i > 0; --i) grid.boundary_loops[0].push_back(node(i, n));
  for(int j = n; j > 0; --j) grid.boundary_loops[0].push_back(node(0, j));
  return grid;
}

// The target smoothing on a 10 x 10 grid of the unit square (the source) whose target keeps the
// interior nodes (psi = identity) while the top side dips to y = 1 - 0.35 sin(pi x): the rows
// above the dip fold, as near the concavities of the paper's example 5; the first try unfolds it.
void check_dipped_grid()
{
  const int n = 10;
  const SM::Cap_quad_mesh grid = unit_square_grid(n);
  const auto node = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  std::vector<Eigen::Vector2d> dipped = grid.uv;
  for(int i = 0; i <= n; ++i) dipped[node(i, n)][1] = 1 - 0.35 * std::sin(pi * i / n);
  const std::vector<bool> none_outside(grid.uv.size(), false);

  std::vector<Eigen::Vector2d> uv = dipped;
  SM::Target_smoothing_report kept = SM::smooth_target_cap_parameters(grid, uv, none_outside, SM::Target_smoothing::NEVER);
  SWEEP_CHECK(!kept.smoothed && kept.method == SM::Target_smoothing_method::NONE);
  SWEEP_CHECK(kept.folded_before > 0);
  SWEEP_CHECK(uv == dipped);

  SM::Target_smoothing_report fixed = SM::smooth_target_cap_parameters(grid, uv, none_outside, SM::Target_smoothing::WHEN_NEEDED);
  std::cout << "target smoothing: " << fixed.folded_before << " folded, min " << fixed.min_before << " -> " << fixed.min_after
            << " after " << fixed.untangling_passes << " untangling passes" << std::endl;
  SWEEP_CHECK(fixed.smoothed);
  SWEEP_CHECK(fixed.folded_after == 0 && fixed.folded_after_first_try == 0);
  SWEEP_CHECK(fixed.method == SM::Target_smoothing_method::LAPLACIAN_UNTANGLING && fixed.optimization_sweeps == 0);
  SWEEP_CHECK(fixed.min_after >= 0.6); // measured 0.679
  SWEEP_CHECK(moved_boundary_nodes(grid, dipped, uv) == 0); // boundary nodes exactly kept

  // A node flagged outside the target is moved even when nothing folds; without folds or
  // outside nodes WHEN_NEEDED leaves the projection exactly as it is.
  uv = grid.uv;
  SM::Target_smoothing_report clean = SM::smooth_target_cap_parameters(grid, uv, none_outside, SM::Target_smoothing::WHEN_NEEDED);
  SWEEP_CHECK(!clean.smoothed && clean.folded_before == 0 && uv == grid.uv);
  std::vector<bool> one_outside(grid.uv.size(), false);
  one_outside[node(5, 5)] = true;
  uv[node(5, 5)] = Eigen::Vector2d(0.58, 0.52);
  SM::Target_smoothing_report moved = SM::smooth_target_cap_parameters(grid, uv, one_outside, SM::Target_smoothing::WHEN_NEEDED);
  SWEEP_CHECK(moved.smoothed && moved.outside_before == 1 && moved.folded_after == 0);
  SWEEP_CHECK((uv[node(5, 5)] - Eigen::Vector2d(0.5, 0.5)).norm() < 1e-6); // back to its neighbours' mean
}

// Targets no mesh with these boundary nodes can fill without folds: refused with the reason.
void check_impossible_target(const std::string& name, const Target_case& c, const std::string& reason)
{
  std::vector<Eigen::Vector2d> uv = projection_of_eq_14(c);
  const std::vector<Eigen::Vector2d> projected = uv;
  const SM::Target_smoothing_report report =
    SM::smooth_target_cap_parameters(c.source, uv, std::vector<bool>(uv.size(), false), SM::Target_smoothing::WHEN_NEEDED);
  std::cout << name << ": " << report.folded_before << " folded -> " << report.folded_after << " (" << method_name(report.method)
            << "): " << report.failure_reason << std::endl;
  SWEEP_CHECK(report.folded_after > 0 && report.folded_after == quality_in_uv(c.source, uv).second);
  SWEEP_CHECK(moved_boundary_nodes(c.source, projected, uv) == 0);
  if(report.failure_reason.find(reason) == std::string::npos)
    sweep_test::report("the failure reason names the cause", __FILE__, __LINE__, name + ": " + report.failure_reason);
}

void check_impossible_targets()
{
  // The outer loop's nodes go back and forth along the circle: the loop crosses itself.
  const Boundary_map back_and_forth = [](const Eigen::Vector2d& p, bool, const Eigen::Vector2d& centre) {
    return polar(centre, 1., jittered_angle(p, centre, 1.8, 3, 0.));
  };
  check_impossible_target("self-crossing outer loop", make_case("", disc_o_grid(8, 4), back_and_forth), "crosses itself");
  // The hole mirrored: it runs the other way round than the outer loop.
  const Boundary_map reversed_hole = [](const Eigen::Vector2d& p, bool outer, const Eigen::Vector2d& centre) {
    return outer ? p : Eigen::Vector2d(p[0], 2 * centre[1] - p[1]);
  };
  check_impossible_target("reversed hole", make_case("", annulus_polar_grid(0.4, 32, 4), reversed_hole), "runs the other way round");
  check_impossible_target("hole outside the outer loop",
                          make_case("", annulus_polar_grid(0.4, 32, 4), moved_hole(Eigen::Vector2d(1.6, 0.), 1., 0., 0.)),
                          "lies outside the target's outer loop");
  // The corner node of a square grid, alone in its quad, pushed in: that corner turns reflex.
  Target_case corner{"", unit_square_grid(10), {}};
  corner.target_boundary.assign(1, {});
  for(std::size_t v : corner.source.boundary_loops[0]) corner.target_boundary[0].push_back(corner.source.uv[v]);
  corner.target_boundary[0][0] = Eigen::Vector2d(0.06, 0.06);
  check_impossible_target("reflex corner of a single quad", corner, "cannot be convex");
}

// Sweeps `source` (the plane z = 0 of its uv) to the plane z = 2 whose boundary nodes are `map`
// of the source's; each loop's band blends the two loops linearly, a loft that is not affine.
sweep_test::Hex_mesh sweep_to_target(const Mesh& source, const Boundary_map& map, sweep_test::Mesher& mesher)
{
  const double height = 2.;
  const std::size_t layers = 8;
  const SM::Cap_quad_mesh cap = cap_of(source);
  const std::size_t outer = outer_loop(cap);
  mesher.set_source_cap(source);
  std::vector<std::vector<Point_2>> target_loops;
  for(std::size_t l = 0; l < cap.boundary_loops.size(); ++l)
  {
    const std::vector<Eigen::Vector2d> uv = loop_uv(cap, l);
    const Eigen::Vector2d centre = loop_centre(uv);
    const double radius = (uv.front() - centre).norm();
    const bool is_outer = l == outer;
    std::vector<double> s;
    target_loops.emplace_back();
    for(const Eigen::Vector2d& p : uv)
    {
      const double angle = std::atan2(p[1] - centre[1], p[0] - centre[0]) / (2 * pi);
      s.push_back(angle < 0 ? angle + 1 : angle);
      const Eigen::Vector2d q = map(p, is_outer, centre);
      target_loops.back().push_back(Point_2(q[0], q[1]));
    }
    const sweep_test::Surface_function band = [=](const Point_2& st) {
      const Eigen::Vector2d p = polar(centre, radius, 2 * pi * st.x());
      const Eigen::Vector2d x = (1 - st.y()) * p + st.y() * map(p, is_outer, centre);
      return Point_3(x[0], x[1], height * st.y());
    };
    mesher.add_linking_band(SM::make_periodic_band_sides(sweep_test::Surface(band), s, s, SM::uniform_levels(layers), 4, K()));
  }
  const sweep_test::Surface_function plane = [height](const Point_2& p) { return Point_3(p.x(), p.y(), height); };
  mesher.set_target_cap(sweep_test::Surface(plane), target_loops);
  return mesher.mesh();
}

// The issue's solids through the class: a circle to stars, holes that move and resize.
void check_class_sweeps()
{
  struct Solid
  {
    std::string name;
    Mesh source;
    Boundary_map map;
    double min_scaled_jacobian; // the measured minimum less 0.03
  };
  const std::vector<Solid> solids = {
    {"circle to a seven-lobed star (+-25 %)", unstructured_disc_mesh(64), star(7, 0.25, 0.3, 0.), 0.58},  // measured 0.615
    {"circle to a five-lobed star (+-35 %)", unstructured_disc_mesh(64), star(5, 0.35, 0.3, 0.), 0.58},   // 0.613
    {"hole shrinking by 25 % while it moves", unstructured_annulus_mesh({0.2, 0.}, 0.35, 64, 24),
     moved_hole(Eigen::Vector2d(-0.35, 0.1), 0.75, 0., 0.), 0.47},                                         // 0.503
    {"hole across the axis (0.3 to each side), growing by 25 %", unstructured_annulus_mesh({-0.3, 0.}, 0.3, 64, 24),
     moved_hole(Eigen::Vector2d(0.6, 0.), 1.25, 0., 0.), 0.42}};                                           // 0.446
  for(const Solid& solid : solids)
  {
    sweep_test::Mesher mesher;
    try
    {
      const SM::Quality_summary quality = SM::compute_quality_summary(sweep_to_target(solid.source, solid.map, mesher));
      const SM::Target_smoothing_report& r = mesher.target_smoothing_report();
      std::cout << solid.name << ": target cap " << r.folded_before << " folded -> first try " << r.folded_after_first_try << " -> "
                << r.folded_after << " (" << method_name(r.method) << "), min in uv " << fixed_digits(r.min_after, 3) << "; "
                << quality.number_of_hexahedra << " hexahedra, min scaled Jacobian " << fixed_digits(quality.min_scaled_jacobian, 3)
                << ", inverted " << quality.number_of_inverted << std::endl;
      SWEEP_CHECK(r.folded_after == 0 && r.min_after > 0);
      SWEEP_CHECK(quality.number_of_inverted == 0 && quality.min_scaled_jacobian >= solid.min_scaled_jacobian);
    }
    catch(const std::exception& e)
    {
      sweep_test::report("the class sweeps the solid", __FILE__, __LINE__, solid.name + ": " + e.what());
    }
  }
  // A target whose outer loop crosses itself cannot be swept: FOLDED_TARGET_CAP.
  sweep_test::Mesher mesher;
  const Boundary_map back_and_forth = [](const Eigen::Vector2d& p, bool, const Eigen::Vector2d& centre) {
    return polar(centre, 1., jittered_angle(p, centre, 1.8, 3, 0.));
  };
  try
  {
    sweep_to_target(unstructured_disc_mesh(64), back_and_forth, mesher);
    sweep_test::report("a self-crossing target is refused", __FILE__, __LINE__, "no exception");
  }
  catch(const SM::Sweep_error& e)
  {
    std::cout << "self-crossing target refused: " << e.what() << std::endl;
    SWEEP_CHECK(e.code() == SM::Error_code::FOLDED_TARGET_CAP);
    SWEEP_CHECK(mesher.target_smoothing_report().failure_reason.find("crosses itself") != std::string::npos);
  }
}

} // namespace

int main()
{
  check_dipped_grid();
  // Floors: the measured worst quads less a margin (measured: smoothed 0.106, ended by the
  // fallback 0.445, the fallback alone 0.080; beyond the issue's ranges 0.061, 0.224, 0.062).
  // The first try unfolds most caps of the issue's ranges; the fallback alone unfolds them all.
  const Family_figures issue = check_family(issue_ranges);
  SWEEP_CHECK(issue.fallback_cases >= 4 && issue.optimization_cases >= 4); // measured 4 and 4
  SWEEP_CHECK(issue.smoothed_min >= 0.09 && issue.fallback_min >= 0.42 && issue.fallback_alone_min >= 0.07);
  const Family_figures beyond = check_family(beyond_ranges);
  SWEEP_CHECK(beyond.fallback_cases >= 25 && beyond.optimization_cases >= 25); // measured 27 and 27
  SWEEP_CHECK(beyond.smoothed_min >= 0.05 && beyond.fallback_min >= 0.2 && beyond.fallback_alone_min >= 0.05);
  check_impossible_targets();
  check_class_sweeps();
  return sweep_test::finish("test_target_cap_smoothing");
}
