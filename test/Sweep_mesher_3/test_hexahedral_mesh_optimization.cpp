// Tests of Hexahedral_mesh_optimization.h: the guarded local optimization of inner nodes never
// lowers the minimum scaled Jacobian, untangles inverted hexahedra that inner nodes can fix,
// keeps the boundary nodes exactly, and leaves good meshes alone by default.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_optimization.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>

#include "sweep_test_checks.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace SM = CGAL::Sweep_3;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef SM::Hexahedral_mesh_3<Point_3> Mesh;

namespace {

// An n x n x n block of unit-spaced hexahedra whose node (i, j, k) is at place(i, j, k), with
// its boundary quadrilaterals (tags are irrelevant here: only which nodes they hold).
template <class Place>
Mesh make_block(int n, Place place)
{
  Mesh mesh;
  const auto node = [n](int i, int j, int k) { return Mesh::Index((k * (n + 1) + j) * (n + 1) + i); };
  for(int k = 0; k <= n; ++k)
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i) mesh.points().push_back(place(i, j, k));
  for(int k = 0; k < n; ++k)
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
      {
        mesh.hexahedra().push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                                    node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                                    node(i, j + 1, k + 1)});
        const std::size_t h = mesh.hexahedra().size() - 1;
        const auto face = [&](Mesh::Index a, Mesh::Index b, Mesh::Index c, Mesh::Index d) {
          mesh.boundary_quads().push_back({{a, b, c, d}, SM::Boundary_tag::LINKING_SIDE, 0, h});
        };
        if(k == 0) face(node(i, j, 0), node(i, j + 1, 0), node(i + 1, j + 1, 0), node(i + 1, j, 0));
        if(k == n - 1) face(node(i, j, n), node(i + 1, j, n), node(i + 1, j + 1, n), node(i, j + 1, n));
        if(j == 0) face(node(i, 0, k), node(i + 1, 0, k), node(i + 1, 0, k + 1), node(i, 0, k + 1));
        if(j == n - 1) face(node(i, n, k), node(i, n, k + 1), node(i + 1, n, k + 1), node(i + 1, n, k));
        if(i == 0) face(node(0, j, k), node(0, j, k + 1), node(0, j + 1, k + 1), node(0, j + 1, k));
        if(i == n - 1) face(node(n, j, k), node(n, j + 1, k), node(n, j + 1, k + 1), node(n, j, k + 1));
      }
  return mesh;
}

std::vector<bool> boundary_nodes(const Mesh& mesh)
{
  std::vector<bool> on(mesh.number_of_vertices(), false);
  for(const auto& f : mesh.boundary_quads())
    for(std::size_t v : f.vertices) on[v] = true;
  return on;
}

// A good mesh is left exactly as it is by WHEN_NEEDED; NEVER never moves anything.
void check_policies()
{
  Mesh cube = make_block(4, [](int i, int j, int k) { return Point_3(i, j, k); });
  const std::vector<Point_3> before = cube.points();
  const SM::Hexahedral_optimization_report kept = SM::optimize_hexahedral_mesh(cube);
  SWEEP_CHECK(!kept.optimized && cube.points() == before);
  SWEEP_CHECK_NEAR(kept.min_before, 1., 1e-15);

  Mesh tangled = make_block(4, [](int i, int j, int k) { return Point_3(i, j, k); });
  tangled.points()[1 + 5 * (1 + 5 * 1)] = Point_3(3.2, 2.9, 3.1); // node (1,1,1) thrown across its cells
  const std::vector<Point_3> tangled_before = tangled.points();
  SM::Hexahedral_optimization_options never;
  never.policy = SM::Mesh_optimization::NEVER;
  const SM::Hexahedral_optimization_report untouched = SM::optimize_hexahedral_mesh(tangled, never);
  SWEEP_CHECK(!untouched.optimized && untouched.inverted_before > 0 && tangled.points() == tangled_before);

  const SM::Hexahedral_optimization_report fixed = SM::optimize_hexahedral_mesh(tangled);
  std::cout << "one thrown node: " << fixed.inverted_before << " inverted, min " << fixed.min_before << " -> "
            << fixed.inverted_after << " inverted, min " << fixed.min_after << " (" << fixed.passes << " passes)" << std::endl;
  SWEEP_CHECK(fixed.optimized && fixed.inverted_after == 0);
  SWEEP_CHECK(fixed.min_after >= 0.6); // the work stops once every cell is 0.1 above the threshold
  SWEEP_CHECK(fixed.free_nodes == 27);
}

// Random perturbations of the inner nodes of a twisted block (a sweep-like mesh: each level
// turned by a further angle), fixed seeds: the minimum never decreases, every tangle is
// undone, the boundary is kept bit for bit.
void check_random_tangles()
{
  const int n = 6, cases = 30;
  std::vector<double> after;
  for(int seed = 0; seed < cases; ++seed)
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1., 1.);
    const double twist = 0.5 * (seed % 5) / double(n); // up to 1 radian over the block
    Mesh mesh = make_block(n, [&](int i, int j, int k) {
      const double x = i - n / 2., y = j - n / 2., a = twist * k;
      return Point_3(std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y, double(k));
    });
    const std::vector<bool> on_boundary = boundary_nodes(mesh);
    const double amplitude = 0.25 + 0.2 * (seed % 3) / 2.; // 0.25 to 0.45 edge lengths
    for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
      if(!on_boundary[v])
      {
        const Point_3& p = mesh.points()[v];
        mesh.points()[v] = Point_3(p.x() + amplitude * unit(random), p.y() + amplitude * unit(random),
                                   p.z() + amplitude * unit(random));
      }
    const std::vector<Point_3> before = mesh.points();
    const SM::Quality_summary quality_before = SM::compute_quality_summary(mesh);
    const SM::Hexahedral_optimization_report report = SM::optimize_hexahedral_mesh(mesh);
    const SM::Quality_summary quality_after = SM::compute_quality_summary(mesh);
    // The report's figures are the quality module's.
    SWEEP_CHECK_NEAR(report.min_before, quality_before.min_scaled_jacobian, 1e-12);
    SWEEP_CHECK_NEAR(report.min_after, quality_after.min_scaled_jacobian, 1e-12);
    SWEEP_CHECK(report.inverted_before == quality_before.number_of_inverted);
    SWEEP_CHECK(report.inverted_after == quality_after.number_of_inverted);
    SWEEP_CHECK(report.min_after >= report.min_before);
    SWEEP_CHECK(report.inverted_after == 0);
    for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
      if(on_boundary[v]) SWEEP_CHECK(mesh.points()[v] == before[v]);
    after.push_back(report.min_after);
    if(seed % 10 == 0 || report.min_after < 0.5)
      std::cout << "seed " << seed << ": min " << report.min_before << " (" << report.inverted_before << " inverted) -> "
                << report.min_after << ", " << report.moved_nodes << " moves in " << report.passes << " passes" << std::endl;
  }
  std::sort(after.begin(), after.end());
  std::cout << "random tangles: min after optimization " << after.front() << ", median " << after[after.size() / 2]
            << std::endl;
  // Measured: worst 0.171, median 0.606 (the work stops once every cell is 0.1 above the
  // threshold 0.5). Where many neighbouring nodes were thrown across each other, one-node moves
  // end in a local optimum: the untangled cells stay valid but poor.
  SWEEP_CHECK(after.front() >= 0.15);
  SWEEP_CHECK(after[after.size() / 2] >= 0.6);
}

// The smooth minimum's gradient (the optimizer's search direction) agrees with central
// differences of its value, at every inner node of randomly perturbed blocks (fixed seeds),
// inverted cells included.
void check_soft_minimum_gradient()
{
  namespace HO = SM::internal::hex_optimization;
  double worst_error = 0;
  for(int seed = 0; seed < 5; ++seed)
  {
    std::mt19937 random(100 + seed);
    std::uniform_real_distribution<double> unit(-0.45, 0.45);
    Mesh mesh = make_block(3, [&](int i, int j, int k) { return Point_3(i + unit(random), j + unit(random), k + unit(random)); });
    const HO::Optimized_mesh work(mesh, K());
    for(std::size_t v = 0; v < work.number_of_nodes(); ++v)
    {
      const HO::Vec p = work.position(v);
      HO::Vec gradient;
      const double value = work.soft_worst_around(v, p, HO::soft_min_sharpness, &gradient);
      SWEEP_CHECK_NEAR(value, work.soft_worst_around(v, p, HO::soft_min_sharpness), 0.);
      const double h = 1e-6;
      for(int d = 0; d < 3; ++d)
      {
        HO::Vec plus = p, minus = p;
        plus[d] += h;
        minus[d] -= h;
        const double difference = (work.soft_worst_around(v, plus, HO::soft_min_sharpness) -
                                   work.soft_worst_around(v, minus, HO::soft_min_sharpness)) / (2 * h);
        worst_error = (std::max)(worst_error, std::abs(difference - gradient[d]) / (1 + std::abs(difference)));
      }
    }
  }
  std::cout << "soft minimum gradient: largest relative difference to central differences " << worst_error << std::endl;
  SWEEP_CHECK(worst_error < 1e-5);
}

} // namespace

int main()
{
  check_soft_minimum_gradient();
  check_policies();
  check_random_tangles();
  return sweep_test::finish("test_hexahedral_mesh_optimization");
}
