// Tests of Inner_layers.h, the inner layers of section 2.4: the blend of eq. (27)-(28) with its
// fallbacks (the target side alone when the source system is singular, the least-squares
// similarities when both are), Boundary_residual_correction.h (the harmonic extension of the
// loop misfit), and Hexahedra_from_layers.h: assemble_hexahedra() on two layers of a unit square
// cap of 2 x 2 quads, counterclockwise and clockwise.
#include "sweep_test_checks.h"
#include "sweep_test_loops.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Boundary_residual_correction.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Hexahedra_from_layers.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Inner_layers.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <vector>

namespace SW = CGAL::Sweep_3;
typedef CGAL::Simple_cartesian<double> K;

namespace {

using sweep_test::pi;
using sweep_test::two_loops_uv;
using sweep_test::planar_loops;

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

typedef SW::Hexahedral_mesh_3<K::Point_3> Hex_mesh;

Eigen::Vector3d to_vector(const K::Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// The unit square [0, 1]^2 at z = 0 cut into 2 x 2 quads, node (i, j) at (i/2, j/2, 0), with its
// boundary loop in the order of a mesh's border halfedges (against the quads' order): clockwise
// for counterclockwise quads, each boundary edge its own linking side (patch j for edge j).
SW::Cap_quad_mesh square_cap(bool clockwise_quads)
{
  const auto node = [](std::size_t i, std::size_t j) { return 3 * j + i; };
  SW::Cap_quad_mesh cap;
  for(std::size_t j = 0; j <= 2; ++j)
    for(std::size_t i = 0; i <= 2; ++i)
    {
      cap.uv.emplace_back(0.5 * double(i), 0.5 * double(j));
      cap.points.emplace_back(0.5 * double(i), 0.5 * double(j), 0.);
    }
  for(std::size_t j = 0; j < 2; ++j)
    for(std::size_t i = 0; i < 2; ++i)
    {
      std::array<std::size_t, 4> q = {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
      if(clockwise_quads) std::swap(q[1], q[3]);
      cap.quads.push_back(q);
    }
  std::vector<std::size_t> loop = {node(0, 0), node(0, 1), node(0, 2), node(1, 2), node(2, 2), node(2, 1), node(2, 0), node(1, 0)};
  if(clockwise_quads) std::reverse(loop.begin(), loop.end());
  cap.boundary_loops.push_back(loop);
  return cap;
}

// Linking side of each loop edge: the geometric edge {a, b} keeps its patch whichever the loop's direction.
std::vector<std::vector<std::size_t>> side_patches(const SW::Cap_quad_mesh& cap)
{
  const std::vector<std::size_t> clockwise = square_cap(false).boundary_loops[0];
  const std::vector<std::size_t>& loop = cap.boundary_loops[0];
  std::vector<std::size_t> patches;
  for(std::size_t j = 0; j < loop.size(); ++j)
  {
    const std::size_t a = loop[j], b = loop[(j + 1) % loop.size()];
    for(std::size_t e = 0; e < clockwise.size(); ++e)
    {
      const std::size_t c = clockwise[e], d = clockwise[(e + 1) % clockwise.size()];
      if((a == c && b == d) || (a == d && b == c)) patches.push_back(e);
    }
  }
  return {patches};
}

// Two layers: node i of layer k at the cap's node i raised by k / 2.
Hex_mesh two_layers(const SW::Cap_quad_mesh& cap)
{
  Hex_mesh mesh;
  for(int k = 0; k <= 2; ++k)
    for(const Eigen::Vector3d& x : cap.points) mesh.points().emplace_back(x[0], x[1], x[2] + 0.5 * k);
  return mesh;
}

// The Jacobian (e1 x e2) . e3 at each of the 8 corners of a VTK_HEXAHEDRON.
std::array<double, 8> corner_jacobians(const Hex_mesh& mesh, const Hex_mesh::Hexahedron& h)
{
  std::array<double, 8> J;
  const auto p = [&](std::size_t c) { return to_vector(mesh.point(h[c])); };
  for(std::size_t i = 0; i < 4; ++i)
  {
    J[i] = (p((i + 1) % 4) - p(i)).cross(p((i + 3) % 4) - p(i)).dot(p(i + 4) - p(i));
    J[i + 4] = (p(4 + (i + 3) % 4) - p(i + 4)).cross(p(4 + (i + 1) % 4) - p(i + 4)).dot(p(i) - p(i + 4));
  }
  return J;
}

void check_square_sweep(const Hex_mesh& mesh)
{
  const Hex_mesh::Index N = 9;
  SWEEP_CHECK(mesh.number_of_hexahedra() == 8);
  // Cell k * 4 + f joins the counterclockwise quad f of layer k to the same quad of layer k + 1.
  const SW::Cap_quad_mesh ccw = square_cap(false);
  for(Hex_mesh::Index k = 0; k < 2; ++k)
    for(std::size_t f = 0; f < 4; ++f)
    {
      std::array<Hex_mesh::Index, 4> q;
      std::copy(ccw.quads[f].begin(), ccw.quads[f].end(), q.begin());
      const Hex_mesh::Hexahedron expected = {k * N + q[0], k * N + q[1], k * N + q[2], k * N + q[3],
                                             (k + 1) * N + q[0], (k + 1) * N + q[1], (k + 1) * N + q[2], (k + 1) * N + q[3]};
      SWEEP_CHECK(mesh.hexahedra()[k * 4 + f] == expected);
    }
  for(const auto& h : mesh.hexahedra())
    for(double J : corner_jacobians(mesh, h)) SWEEP_CHECK(J == 0.125); // a cube of side 1/2 at every corner

  std::size_t source = 0, target = 0, side = 0;
  std::vector<std::size_t> faces_of_patch(8, 0);
  for(const auto& b : mesh.boundary_quads())
  {
    // Outward: the right-hand normal points away from the centre of the unit cube.
    const Eigen::Vector3d p0 = to_vector(mesh.point(b.vertices[0])), p1 = to_vector(mesh.point(b.vertices[1])),
                          p2 = to_vector(mesh.point(b.vertices[2])), p3 = to_vector(mesh.point(b.vertices[3]));
    const Eigen::Vector3d normal = (p2 - p0).cross(p3 - p1), centre = (p0 + p1 + p2 + p3) / 4;
    SWEEP_CHECK(normal.dot(centre - Eigen::Vector3d(0.5, 0.5, 0.5)) > 0);
    SWEEP_CHECK(normal.norm() == 0.5); // |diagonal x diagonal| = 2 area = 2 / 4
    // The face is one of its cell's faces.
    SWEEP_CHECK(b.hexahedron < 8);
    const auto& h = mesh.hexahedra()[b.hexahedron];
    for(std::size_t v : b.vertices) SWEEP_CHECK(std::find(h.begin(), h.end(), v) != h.end());
    if(b.tag == SW::Boundary_tag::SOURCE_CAP)
    {
      ++source;
      SWEEP_CHECK(b.patch == 0 && b.hexahedron < 4 && normal[2] < 0);
    }
    else if(b.tag == SW::Boundary_tag::TARGET_CAP)
    {
      ++target;
      SWEEP_CHECK(b.patch == 0 && b.hexahedron >= 4 && normal[2] > 0);
    }
    else if(b.tag == SW::Boundary_tag::LINKING_SIDE)
    {
      ++side;
      SWEEP_CHECK(b.patch < 8 && normal[2] == 0);
      if(b.patch < 8) ++faces_of_patch[b.patch];
      // Patch e is the edge e of the clockwise loop, from node a to node b.
      const std::vector<std::size_t>& loop = ccw.boundary_loops[0];
      const Hex_mesh::Index a = Hex_mesh::Index(loop[b.patch % 8]), c = Hex_mesh::Index(loop[(b.patch + 1) % 8]),
                            layer = Hex_mesh::Index(b.hexahedron / 4);
      const std::array<Hex_mesh::Index, 4> expected = {layer * N + c, layer * N + a, (layer + 1) * N + a, (layer + 1) * N + c};
      SWEEP_CHECK(b.vertices == expected);
    }
    else SWEEP_CHECK(false);
  }
  SWEEP_CHECK(source == 4 && target == 4 && side == 16 && mesh.boundary_quads().size() == 24);
  for(std::size_t e = 0; e < 8; ++e) SWEEP_CHECK(faces_of_patch[e] == 2); // one face per layer
}

void test_assemble_hexahedra()
{
  {
    const SW::Cap_quad_mesh cap = square_cap(false);
    const std::vector<std::vector<std::size_t>> patches = side_patches(cap);
    SWEEP_CHECK((patches[0] == std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7}));
    Hex_mesh mesh = two_layers(cap);
    SWEEP_CHECK(mesh.points().size() == 27);
    SWEEP_CHECK(!SW::assemble_hexahedra(cap, 2, patches, mesh, K()));
    check_square_sweep(mesh);
  }
  { // Clockwise source quads (and a counterclockwise border): reversed, the same positive cells.
    const SW::Cap_quad_mesh cap = square_cap(true);
    const std::vector<std::vector<std::size_t>> patches = side_patches(cap);
    SWEEP_CHECK((patches[0] == std::vector<std::size_t>{6, 5, 4, 3, 2, 1, 0, 7}));
    Hex_mesh mesh = two_layers(cap);
    SWEEP_CHECK(SW::assemble_hexahedra(cap, 2, patches, mesh, K()));
    check_square_sweep(mesh);
  }
}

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

// The progress callback: the levels in rounds, fractions increasing to 1, the same layers.
void test_layers_progress()
{
  SW::Sweep_levels levels;
  const std::vector<Eigen::Vector3d> cap = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.4, 0.6, 0}};
  const std::vector<std::size_t> loop = {0, 1, 2, 3};
  levels.loop_nodes = loop.size();
  levels.intervals = 120;
  for(std::size_t k = 0; k <= levels.intervals; ++k)
  {
    const double t = double(k) / double(levels.intervals), angle = 0.8 * t, scale = 1 + 0.5 * t * t;
    for(std::size_t c : loop)
      levels.nodes.push_back(Eigen::Vector3d(scale * (std::cos(angle) * cap[c].x() - std::sin(angle) * cap[c].y()),
                                             scale * (std::sin(angle) * cap[c].x() + std::cos(angle) * cap[c].y()), 3 * t));
  }
  std::vector<Eigen::Vector3d> target;
  for(std::size_t c : loop) target.push_back(levels.node(levels.intervals, c));
  target.push_back(Eigen::Vector3d(0.5, 0.5, 3)); // not the affine image: the blend matters
  std::vector<K::Point_3> plain, reported;
  SW::compute_layers(levels, loop, cap, target, plain, K());
  std::vector<double> fractions;
  SW::compute_layers(levels, loop, cap, target, reported, K(), SW::default_min_reciprocal_condition, nullptr,
                     [&](double done) { fractions.push_back(done); });
  SWEEP_CHECK(plain == reported);
  SWEEP_CHECK(fractions.size() == 50 && fractions.back() == 1.);
  for(std::size_t i = 1; i < fractions.size(); ++i) SWEEP_CHECK(fractions[i] > fractions[i - 1]);
}

} // namespace

int main()
{
  test_boundary_residual_correction();
  test_layers_progress();
  test_layers_fallback();
  test_assemble_hexahedra();
  return sweep_test::finish("test_inner_layers");
}
