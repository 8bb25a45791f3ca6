// Tests of Quad_mesh_of_uv_domain.h: all-quadrilateral meshes of planar uv domains with imposed
// boundary nodes (concave, with holes, uneven spacing, thin, odd loops, very few nodes), and the
// refusal of an odd total. Each case checks all-quad, the boundary nodes (coordinates, count,
// cyclic order), no inverted quad, the Euler characteristic and the lifted points. Also the
// public smoother of Quad_mesh_smoothing.h on a distorted grid (the target smoothing of
// Target_cap_smoothing.h is tested in test_target_cap_smoothing.cpp).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_of_uv_domain.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Rectangular_cap_grid.h>

#include "sweep_test_checks.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace SM = CGAL::Sweep_3;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef std::vector<std::vector<Point_2>> Loops;

namespace {

const double pi = std::acos(-1.);

// A curved cap, so that lifting is not the identity.
struct Bumpy_cap
{
  typedef ::Point_2 Point_2;
  typedef ::Point_3 Point_3;
  Point_3 point(const Point_2& p) const
  {
    return Point_3(p.x(), p.y(), 0.3 * p.x() * p.x() + 0.2 * std::sin(3 * p.y()));
  }
};

// Nodes on the segment [a, b), `count` of them, equally spaced.
void add_side(std::vector<Point_2>& loop, const Point_2& a, const Point_2& b, int count)
{
  for(int i = 0; i < count; ++i)
  {
    const double t = double(i) / count;
    loop.push_back(Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())));
  }
}

std::vector<Point_2> polygon(const std::vector<Point_2>& corners, const std::vector<int>& counts)
{
  std::vector<Point_2> loop;
  for(std::size_t i = 0; i < corners.size(); ++i) add_side(loop, corners[i], corners[(i + 1) % corners.size()], counts[i]);
  return loop;
}

std::vector<Point_2> circle(double cu, double cv, double r, int n, bool counterclockwise, double unevenness = 0)
{
  std::vector<Point_2> loop;
  for(int i = 0; i < n; ++i)
  {
    const double t = 2 * pi * i / n;
    const double a = (t + unevenness * std::sin(t)) * (counterclockwise ? 1 : -1);
    loop.push_back(Point_2(cu + r * std::cos(a), cv + r * std::sin(a)));
  }
  return loop;
}

struct Case_result
{
  double min_quality = 0, mean_quality = 0;
  std::size_t quads = 0, narrow_gap_quads = 0;
};

// Runs the mesher and checks every property the header promises.
template <class Sizing>
Case_result check_case(const std::string& name, const Loops& loops, const Sizing& sizing, double quality_floor)
{
  Mesh mesh;
  const Bumpy_cap cap;
  Case_result result;
  SM::Quad_mesh_of_uv_domain_report report;
  try
  {
    report = SM::make_quad_mesh_of_uv_domain(mesh, loops, sizing, cap);
  }
  catch(const std::exception& e)
  {
    sweep_test::report("make_quad_mesh_of_uv_domain succeeds", __FILE__, __LINE__, name + ": " + e.what());
    return result;
  }
  auto uv = mesh.property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
  const std::size_t holes = loops.size() - 1;
  std::size_t total = 0;
  for(const auto& loop : loops) total += loop.size();

  // All quads, each strictly convex and counterclockwise in uv.
  double worst = 1, sum = 0;
  std::size_t non_quads = 0;
  for(Mesh::Face_index f : mesh.faces())
  {
    std::vector<Point_2> corners;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(uv[v]);
    if(corners.size() != 4) { ++non_quads; continue; }
    const double j = SM::quad_scaled_jacobian_in_uv(corners[0], corners[1], corners[2], corners[3]);
    worst = (std::min)(worst, j);
    sum += j;
  }
  SWEEP_CHECK(non_quads == 0);
  SWEEP_CHECK(mesh.number_of_faces() > 0);
  result.quads = mesh.number_of_faces();
  result.narrow_gap_quads = report.number_of_narrow_gap_quads;
  result.min_quality = worst;
  result.mean_quality = sum / double((std::max)(std::size_t(1), std::size_t(mesh.number_of_faces())));
  SWEEP_CHECK(worst > 0);
  if(!(worst >= quality_floor))
    sweep_test::report("min quad scaled Jacobian >= floor", __FILE__, __LINE__,
                       name + ": " + std::to_string(worst) + " < " + std::to_string(quality_floor));
  SWEEP_CHECK_NEAR(report.min_scaled_jacobian, worst, 1e-12);
  SWEEP_CHECK_NEAR(report.mean_scaled_jacobian, result.mean_quality, 1e-12);
  SWEEP_CHECK(report.number_of_quads == mesh.number_of_faces());

  // Boundary: one border cycle per loop, visiting exactly its nodes, with their input
  // coordinates, in the input cyclic order (either direction).
  SWEEP_CHECK(report.loop_first_vertex.size() == loops.size());
  std::set<Mesh::Halfedge_index> seen;
  std::size_t cycles = 0, border_vertices = 0;
  std::vector<int> loop_matched(loops.size(), 0);
  for(Mesh::Halfedge_index h : mesh.halfedges())
  {
    if(!mesh.is_border(h) || seen.count(h)) continue;
    ++cycles;
    std::vector<std::size_t> cycle;
    Mesh::Halfedge_index g = h;
    do { seen.insert(g); cycle.push_back(std::size_t(mesh.source(g))); g = mesh.next(g); } while(g != h);
    border_vertices += cycle.size();
    std::size_t k = 0;
    while(k + 1 < loops.size() && cycle[0] >= report.loop_first_vertex[k + 1]) ++k;
    const std::size_t first = report.loop_first_vertex[k], n = loops[k].size();
    bool in_order = cycle.size() == n;
    int direction = 0;
    for(std::size_t i = 0; i < cycle.size() && in_order; ++i)
    {
      if(cycle[i] < first || cycle[i] >= first + n) { in_order = false; break; }
      const std::size_t a = cycle[i] - first, b = cycle[(i + 1) % cycle.size()] - first;
      const int step = (b == (a + 1) % n) ? 1 : ((a == (b + 1) % n) ? -1 : 0);
      if(step == 0 || (direction != 0 && step != direction)) in_order = false;
      direction = step;
      const Point_2& p = uv[Mesh::Vertex_index(Mesh::size_type(cycle[i]))];
      if(p != loops[k][a]) in_order = false;
    }
    if(!in_order)
      sweep_test::report("a border cycle visits one loop's nodes in order", __FILE__, __LINE__, name);
    ++loop_matched[k];
  }
  SWEEP_CHECK(cycles == loops.size());
  SWEEP_CHECK(border_vertices == total);
  for(int m : loop_matched) SWEEP_CHECK(m == 1);
  for(std::size_t k = 0; k < loops.size(); ++k)
    for(std::size_t i = 0; i < loops[k].size(); ++i)
    {
      const Mesh::Vertex_index v(Mesh::size_type(report.loop_first_vertex[k] + i));
      SWEEP_CHECK(uv[v] == loops[k][i]);
      SWEEP_CHECK(mesh.is_border(v));
    }

  // Euler characteristic of a disc with `holes` holes, no isolated vertex, lifted points.
  const long long chi = (long long)mesh.number_of_vertices() - (long long)mesh.number_of_edges() +
                        (long long)mesh.number_of_faces();
  SWEEP_CHECK(chi == 1 - (long long)holes);
  std::size_t lifted_wrong = 0, isolated = 0;
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    if(mesh.is_isolated(v)) ++isolated;
    if(mesh.point(v) != cap.point(uv[v])) ++lifted_wrong;
  }
  SWEEP_CHECK(isolated == 0);
  SWEEP_CHECK(lifted_wrong == 0);
  SWEEP_CHECK(report.number_of_interior_vertices == mesh.number_of_vertices() - total);

  std::cout << std::left << std::setw(34) << name << " nodes " << std::setw(5) << total << " quads "
            << std::setw(6) << result.quads << " interior " << std::setw(6) << report.number_of_interior_vertices
            << " parity paths " << report.number_of_parity_paths << " narrow-gap quads " << report.number_of_narrow_gap_quads << std::fixed << std::setprecision(3)
            << "  min SJ " << worst << "  mean SJ " << result.mean_quality << std::endl;
  return result;
}


// Narrow gaps (Narrow_gaps.h). The section of the revolved block of
// compare_sweep_with_gmsh_extrusion.py (a 1.5 x 1.2 rectangle, two holes of radius 0.25 and 18
// nodes whose bridge is `gap` wide, size 0.091), and a hole of radius 0.3 `gap` from the wall of
// a 1.2 square; `phase` turns the second hole's nodes by that fraction of their spacing.
Loops two_holes(double gap, int nodes, double phase)
{
  Loops loops(1);
  const double h = 0.091, r = 0.25;
  const int nx = int(std::round(1.5 / h)), nz = int(std::round(1.2 / h)) + (int(std::round(1.5 / h) + std::round(1.2 / h)) % 2);
  loops[0] = polygon({Point_2(1, 0), Point_2(2.5, 0), Point_2(2.5, 1.2), Point_2(1, 1.2)}, {nx, nz, nx, nz});
  for(int k = 0; k < 2; ++k)
  {
    const double c = 1.75 + (k == 0 ? -1 : 1) * (r + gap / 2), turn = k == 1 ? phase * 2 * pi / nodes : 0.;
    loops.emplace_back();
    for(int i = 0; i < nodes; ++i)
      loops.back().push_back(Point_2(c + r * std::cos(turn - 2 * pi * i / nodes), 0.6 + r * std::sin(turn - 2 * pi * i / nodes)));
  }
  return loops;
}
Loops hole_near_wall(double gap, int nodes, double phase)
{
  const int n = int(std::round(1.2 / 0.091));
  Loops loops{polygon({Point_2(0, 0), Point_2(1.2, 0), Point_2(1.2, 1.2), Point_2(0, 1.2)}, {n, n, n, n}), {}};
  const double c = 1.2 - gap - 0.3, turn = phase * 2 * pi / nodes;
  for(int i = 0; i < nodes; ++i)
    loops[1].push_back(Point_2(c + 0.3 * std::cos(turn - 2 * pi * i / nodes), 0.6 + 0.3 * std::sin(turn - 2 * pi * i / nodes)));
  return loops;
}

void check_narrow_gaps()
{
  namespace UQ = SM::internal::uv_quad;
  const auto uv_loops = [](const Loops& loops) {
    std::vector<std::vector<UQ::Uv>> uv;
    for(const auto& loop : loops)
    {
      uv.emplace_back();
      for(const Point_2& p : loop) uv.back().push_back({p.x(), p.y()});
    }
    return uv;
  };
  const auto flagged = [&](const Loops& loops, bool& any) {
    std::vector<std::pair<std::size_t, std::size_t>> nodes;
    const auto gap_nodes = UQ::narrow_gap_nodes(uv_loops(loops));
    any = false;
    for(std::size_t k = 0; k < gap_nodes.size(); ++k)
      for(std::size_t j = 0; j < gap_nodes[k].size(); ++j)
      {
        any = any || gap_nodes[k][j].narrow;
        if(gap_nodes[k][j].narrowest) nodes.push_back({k, j});
      }
    return nodes;
  };
  // Facing nodes at the narrowest point of the bridge: node 0 of the first hole (angle 0) and
  // node 9 of the second (angle 180); staggered by half a spacing, none; a disc has no narrow gap.
  bool any = false;
  const auto facing = flagged(two_holes(0.1, 18, 0), any);
  SWEEP_CHECK(any);
  SWEEP_CHECK(facing.size() == 2);
  if(facing.size() == 2)
  {
    SWEEP_CHECK(facing[0] == std::make_pair(std::size_t(1), std::size_t(0)));
    SWEEP_CHECK(facing[1] == std::make_pair(std::size_t(2), std::size_t(9)));
  }
  SWEEP_CHECK(flagged(two_holes(0.1, 18, 0.5), any).empty() && any);
  SWEEP_CHECK(flagged(Loops{circle(0, 0, 1, 64, true)}, any).empty() && !any);

  // Coarse nodes aligned across the bridge (the first hole's coarse edge centred on its node at
  // the narrowest point, the second hole's coarse nodes facing the first's): a symmetric bridge
  // of two rows. Measured: 0.726 and 0.728 (0.687 and 0.341 with the coarsening alone).
  for(double gap : {0.1, 0.04})
  {
    const Case_result r = check_case("bridge of " + std::to_string(gap).substr(0, 4) + " between two holes", two_holes(gap, 18, 0), 0.091, 0.72);
    SWEEP_CHECK(r.narrow_gap_quads == 0);
  }
  // A gap of 0.22 elements between a hole and the wall: one row of quadrilaterals across it
  // (quads with nodes on both the hole and the wall), min 0.558 (0.153 in two rows).
  {
    Mesh mesh;
    const Loops loops = hole_near_wall(0.02, 22, 0.75);
    const Case_result r = check_case("hole 0.02 from a wall", loops, 0.091, 0.55);
    SWEEP_CHECK(r.narrow_gap_quads >= 1);
    SM::make_quad_mesh_of_uv_domain(mesh, loops, 0.091, Bumpy_cap());
    auto uv = mesh.property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
    std::size_t across = 0;
    for(Mesh::Face_index f : mesh.faces())
    {
      bool on_wall = false, on_hole = false;
      for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      {
        on_wall = on_wall || uv[v].x() == 1.2;
        on_hole = on_hole || std::abs(std::hypot(uv[v].x() - 0.88, uv[v].y() - 0.6) - 0.3) < 1e-12;
      }
      across += on_wall && on_hole;
    }
    std::cout << "hole 0.02 from a wall: " << across << " quadrilaterals span the gap" << std::endl;
    SWEEP_CHECK(across >= 2);
  }
}

// A thin ring (a thin-walled tube's cap) whose loops have as many nodes each: one row of
// quadrilaterals, node i of the outer loop joined to the facing node of the hole
// (thin_ring_quads()). Walls of 0.22 to 1.32 elements at size 0.091, the hole's nodes facing the
// outer ones or turned by half a spacing; not for loops of different counts, nor for a wide ring.
void check_thin_rings()
{
  const int n = 68;
  const auto ring = [n](double wall, double turn, int inner_nodes) {
    Loops loops{circle(0, 0, 1, n, true)};
    loops.emplace_back();
    for(int i = 0; i < inner_nodes; ++i)
    {
      const double a = -2 * pi * (i + turn) / inner_nodes;
      loops.back().push_back(Point_2((1 - wall) * std::cos(a), (1 - wall) * std::sin(a)));
    }
    return loops;
  };
  for(double wall : {0.02, 0.06, 0.12})
  {
    const std::string name = "thin ring, wall " + std::to_string(wall).substr(0, 4);
    const Case_result facing = check_case(name, ring(wall, 0, n), 0.091, 0.99);
    SWEEP_CHECK(facing.quads == std::size_t(n) && facing.narrow_gap_quads == std::size_t(n));
    // Turned by half a spacing the row is sheared: measured 0.336, 0.758, 0.914.
    const Case_result turned = check_case(name + ", turned", ring(wall, 0.5, n), 0.091, wall < 0.05 ? 0.3 : 0.7);
    SWEEP_CHECK(turned.quads == std::size_t(n) && turned.narrow_gap_quads == std::size_t(n));
    std::cout << name << ": one row, min " << facing.min_quality << " (turned by half a node: " << turned.min_quality << ")"
              << std::endl;
  }
  const Case_result unequal = check_case("thin ring of 68 and 64 nodes", ring(0.06, 0, 64), 0.091, 0.3);
  SWEEP_CHECK(unequal.quads > std::size_t(n));
  const Case_result wide = check_case("wide ring of 68 and 68 nodes", ring(0.5, 0, n), 0.091, 0.3);
  SWEEP_CHECK(wide.quads > std::size_t(n) && wide.narrow_gap_quads == 0);
}

// The number of quads at each vertex of `mesh`, by vertex index.
std::vector<std::size_t> quads_at_vertices(const Mesh& mesh)
{
  std::vector<std::size_t> count(mesh.number_of_vertices(), 0);
  for(Mesh::Face_index f : mesh.faces())
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) ++count[std::size_t(v)];
  return count;
}

// Boundary nodes and the number of their quads (Paired_boundary_angles, prefers_two_quads()).
// A square swept to a circle: with the circle's angles (pi at every node) each corner of the
// square gets two quads of 45 degrees instead of one of 90 that would open to 180 on the
// circle; without them, one. And a family of discs and ellipses (fixed seeds): no boundary
// node whose angle is above 125 degrees is the corner of a single quad.
void check_quads_per_boundary_node()
{
  const Bumpy_cap cap;
  const std::vector<Point_2> square = polygon({Point_2(0, 0), Point_2(1, 0), Point_2(1, 1), Point_2(0, 1)}, {10, 10, 10, 10});
  const std::vector<std::size_t> corners = {0, 10, 20, 30};
  {
    Mesh mesh;
    SM::make_quad_mesh_of_uv_domain(mesh, Loops{square}, 0.1, cap);
    const std::vector<std::size_t> count = quads_at_vertices(mesh);
    for(std::size_t c : corners) SWEEP_CHECK(count[c] == 1);
  }
  {
    Mesh mesh;
    const SM::Paired_boundary_angles circle_angles{{std::vector<double>(square.size(), pi)}};
    const SM::Quad_mesh_of_uv_domain_report report =
      SM::make_quad_mesh_of_uv_domain(mesh, Loops{square}, [](const Point_2&) { return 0.1; }, cap, circle_angles);
    const std::vector<std::size_t> count = quads_at_vertices(mesh);
    for(std::size_t c : corners) SWEEP_CHECK(count[c] == 2);
    SWEEP_CHECK(report.min_scaled_jacobian > 0.6);
    std::cout << "square swept to a circle: corners with 2 quads, min SJ " << report.min_scaled_jacobian << std::endl;
  }
  // The interior angles helper: a square's corners are right angles whatever its orientation.
  {
    std::vector<Point_2> clockwise = square;
    std::reverse(clockwise.begin(), clockwise.end());
    const std::vector<std::vector<double>> angles = SM::interior_angles_of_uv_loops(Loops{clockwise, circle(0.5, 0.5, 0.2, 8, true)});
    SWEEP_CHECK_NEAR(angles[0][clockwise.size() - 1], pi / 2, 1e-12); // node 0 of the square, now last
    SWEEP_CHECK_NEAR(angles[0][0], pi, 1e-12);
    SWEEP_CHECK_NEAR(angles[1][0], pi + 2 * pi / 8, 1e-12); // a hole's nodes are re-entrant
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::size_t single_quads_at_flat_nodes = 0, flat_nodes = 0;
  double worst = 1;
  for(int k = 0; k < 40; ++k)
  {
    const int n = 2 * (6 + int(uniform(random) * 34));
    const double aspect = 1 + uniform(random), unevenness = 0.4 * uniform(random);
    std::vector<Point_2> loop;
    for(const Point_2& p : circle(0, 0, 1, n, true, unevenness)) loop.push_back(Point_2(aspect * p.x(), p.y()));
    Mesh mesh;
    const double h = 2 * pi * (1 + aspect) / 2 / n;
    const SM::Quad_mesh_of_uv_domain_report report = SM::make_quad_mesh_of_uv_domain(mesh, Loops{loop}, h, cap);
    worst = std::min(worst, report.min_scaled_jacobian);
    const std::vector<std::size_t> count = quads_at_vertices(mesh);
    const std::vector<double> angles = SM::interior_angles_of_uv_loops(Loops{loop})[0];
    for(int i = 0; i < n; ++i)
      if(angles[i] > 125 * pi / 180)
      {
        ++flat_nodes;
        if(count[i] == 1) ++single_quads_at_flat_nodes;
      }
  }
  std::cout << "40 discs and ellipses: " << single_quads_at_flat_nodes << " of " << flat_nodes
            << " boundary nodes above 125 degrees are the corner of a single quad; min SJ " << worst << std::endl;
  SWEEP_CHECK(single_quads_at_flat_nodes == 0);
  SWEEP_CHECK(worst >= 0.5);
}

// smooth_quad_mesh_in_uv() on a 6 x 6 grid of the unit square whose interior vertices are
// displaced (valid but distorted): border fixed, nothing inverted, the worst quad better, the
// points lifted; the same mesh given clockwise; a triangle refused.
void check_smoother()
{
  for(bool clockwise : {false, true})
  {
    Mesh mesh;
    auto uv = mesh.add_property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
    const int n = 6;
    std::vector<Mesh::Vertex_index> v;
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i)
      {
        double x = double(i) / n, y = double(j) / n;
        if(i > 0 && i < n && j > 0 && j < n) { x += 0.06 * std::sin(7. * i + 3. * j); y += 0.06 * std::cos(5. * i - 2. * j); }
        v.push_back(mesh.add_vertex(Bumpy_cap().point(Point_2(x, y))));
        uv[v.back()] = Point_2(x, y);
      }
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
      {
        const int a = j * (n + 1) + i;
        if(clockwise) mesh.add_face(v[a], v[a + n + 1], v[a + n + 2], v[a + 1]);
        else mesh.add_face(v[a], v[a + 1], v[a + n + 2], v[a + n + 1]);
      }
    const SM::Quad_smoothing_report report = SM::smooth_quad_mesh_in_uv(mesh, Bumpy_cap());
    std::cout << "smoother" << (clockwise ? " (clockwise)" : "") << ": min " << report.min_before << " -> " << report.min_after
              << ", mean " << report.mean_before << " -> " << report.mean_after << std::endl;
    SWEEP_CHECK(report.min_before > 0 && report.min_after > report.min_before);
    SWEEP_CHECK(report.mean_after > report.mean_before && report.mean_after >= 0.99);
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i)
      {
        const Mesh::Vertex_index w = v[j * (n + 1) + i];
        if(i == 0 || i == n || j == 0 || j == n) SWEEP_CHECK(uv[w] == Point_2(double(i) / n, double(j) / n));
        SWEEP_CHECK(mesh.point(w) == Bumpy_cap().point(uv[w]));
      }
  }
  Mesh triangle;
  triangle.add_property_map<Mesh::Vertex_index, Point_2>("v:uv");
  triangle.add_face(triangle.add_vertex(Point_3(0, 0, 0)), triangle.add_vertex(Point_3(1, 0, 0)), triangle.add_vertex(Point_3(0, 1, 0)));
  SWEEP_CHECK_THROWS_WITH(SM::smooth_quad_mesh_in_uv(triangle, Bumpy_cap()), "has 3 vertices, not 4");
  Mesh no_uv;
  SWEEP_CHECK_THROWS_WITH(SM::smooth_quad_mesh_in_uv(no_uv, Bumpy_cap()), "no vertex property v:uv");
}

} // namespace

// A cap of four sides with as many intervals on opposite sides, meshed as a grid: the loop's nodes
// first in loop order, a x b quadrilaterals counterclockwise in uv (for a loop in either turn),
// rectangles on a rectangle; refused with different counts on opposite sides, or when a side
// bulges so far in that the interpolated quadrilaterals fold.
void check_rectangular_grid()
{
  struct Flat
  {
    Point_3 point(const Point_2& p) const { return Point_3(p.x(), p.y(), 0); }
  };
  const std::vector<Point_2> corners{Point_2(0, 0), Point_2(0.73, 0), Point_2(0.73, 0.76), Point_2(0, 0.76)};
  for(const bool clockwise : {false, true})
  {
    std::vector<Point_2> loop = polygon(corners, {4, 6, 4, 6});
    std::array<std::size_t, 4> at{0, 4, 10, 14};
    if(clockwise)
    {
      // Reversed from node 0: the sides are then 6, 4, 6, 4 long.
      std::reverse(loop.begin() + 1, loop.end());
      at = {0, 6, 10, 16};
    }
    Mesh grid;
    SWEEP_CHECK(SM::internal::make_grid_of_uv_rectangle(grid, loop, at, Flat()));
    SWEEP_CHECK(grid.number_of_faces() == 24 && grid.number_of_vertices() == 35);
    for(std::size_t j = 0; j < loop.size(); ++j)
      SWEEP_CHECK(grid.point(Mesh::Vertex_index(Mesh::size_type(j))) == Point_3(loop[j].x(), loop[j].y(), 0));
    for(auto f : grid.faces())
    {
      std::vector<Point_2> q;
      for(auto v : vertices_around_face(grid.halfedge(f), grid)) q.push_back(Point_2(grid.point(v).x(), grid.point(v).y()));
      SWEEP_CHECK(std::abs(SM::quad_scaled_jacobian_in_uv(q[0], q[1], q[2], q[3]) - 1) < 1e-12);
    }
  }
  Mesh untouched;
  SWEEP_CHECK(!SM::internal::make_grid_of_uv_rectangle(untouched, polygon(corners, {4, 6, 6, 4}), {0, 4, 10, 16}, Flat()));
  SWEEP_CHECK(untouched.number_of_vertices() == 0);
  // Two bottom nodes out of order: the quadrilateral between them folds.
  std::vector<Point_2> notched = polygon(corners, {4, 6, 4, 6});
  notched[1] = Point_2(0.5, 0.);
  SWEEP_CHECK(!SM::internal::make_grid_of_uv_rectangle(untouched, notched, {0, 4, 10, 14}, Flat()));
}

int main()
{
  check_rectangular_grid();
  check_smoother();
  check_quads_per_boundary_node();
  check_narrow_gaps();
  check_thin_rings();
  // L-shaped domain with a re-entrant corner, nodes every 0.1.
  const std::vector<Point_2> l_corners = {Point_2(0, 0), Point_2(2, 0), Point_2(2, 1),
                                          Point_2(1, 1), Point_2(1, 2), Point_2(0, 2)};
  check_case("L-shape", Loops{polygon(l_corners, {20, 10, 10, 10, 10, 20})}, 0.1, 0.3);
  // The same, clockwise, with an odd number of nodes on every side (6 flipped coarse edges).
  {
    std::vector<Point_2> loop = polygon(l_corners, {15, 7, 7, 7, 7, 15});
    std::reverse(loop.begin(), loop.end());
    check_case("L-shape, odd sides, clockwise", Loops{loop}, 0.14, 0.2);
  }
  // Square with two circular holes of 19 nodes each (two odd loops: one parity path).
  check_case("square with 2 holes (19 + 19)",
             Loops{polygon({Point_2(0, 0), Point_2(4, 0), Point_2(4, 4), Point_2(0, 4)}, {20, 20, 20, 20}),
                   circle(1, 2, 0.6, 19, true), circle(3, 2, 0.6, 19, false)},
             0.2, 0.2);
  // Disc with boundary nodes spaced unevenly (ratio 3 between largest and smallest gaps).
  check_case("disc, uneven nodes", Loops{circle(0, 0, 1, 48, true, 0.5)}, 2 * pi / 48, 0.2);
  // Thin annulus: about 1.7 target lengths across.
  check_case("thin annulus", Loops{circle(0, 0, 1, 72, true), circle(0, 0, 0.85, 62, true)}, 2 * pi / 72, 0.2);
  // Odd loops: 13 outer nodes and a 7-node hole.
  check_case("odd loops (13 + 7)", Loops{circle(0, 0, 1, 13, true), circle(0.1, 0, 0.35, 7, false)},
             2 * pi / 13, 0.2);
  // Very few nodes.
  check_case("quad, 4 nodes", Loops{{Point_2(0, 0), Point_2(1, 0), Point_2(1.2, 0.9), Point_2(0.1, 1)}}, 0.3, 0.3);
  check_case("hexagon, 6 nodes", Loops{circle(0, 0, 1, 6, true)}, 1., 0.3);
  check_case("hexagon, 6 nodes, small h", Loops{circle(0, 0, 1, 6, true)}, 0.25, 0.1);
  // Small holes of 3, 4 and 5 nodes (coarse edges spanning one fine edge).
  check_case("square with 3-, 4-, 5-node holes",
             Loops{polygon({Point_2(0, 0), Point_2(3, 0), Point_2(3, 3), Point_2(0, 3)}, {12, 12, 12, 12}),
                   circle(0.8, 0.8, 0.3, 3, true), circle(2.2, 0.8, 0.3, 4, true), circle(1.5, 2.2, 0.3, 5, true)},
             0.25, 0.1);
  // Gear-like outer loop (12 teeth, re-entrant corners) with a central hole.
  {
    std::vector<Point_2> gear_corners;
    for(int t = 0; t < 12; ++t)
      for(int c = 0; c < 4; ++c)
      {
        const double a = 2 * pi * (t + c / 4.) / 12;
        const double r = (c == 1 || c == 2) ? 1.25 : 1.;
        gear_corners.push_back(Point_2(r * std::cos(a), r * std::sin(a)));
      }
    std::vector<int> counts(gear_corners.size());
    for(std::size_t i = 0; i < counts.size(); ++i) counts[i] = (i % 2 == 0) ? 2 : 3;
    counts[0] = 3; // 121 nodes: with the 21-node hole, two odd loops
    check_case("gear with a hole", Loops{polygon(gear_corners, counts), circle(0, 0, 0.4, 21, false)}, 0.1, 0.2);
  }
  // A graded sizing field.
  check_case("square, graded sizing",
             Loops{polygon({Point_2(0, 0), Point_2(2, 0), Point_2(2, 2), Point_2(0, 2)}, {20, 20, 20, 20})},
             [](const Point_2& p) { return 0.1 + 0.1 * p.x(); }, 0.2);

  // The cap mesher issue's caps, with its bounds: minimum scaled Jacobian >= 0.3 and mean >= 0.85.
  {
    // A re-entrant 90-degree corner, legs of different widths, turned by 30 degrees.
    std::vector<Point_2> l_turned;
    const double c = std::cos(pi / 6), s = std::sin(pi / 6);
    for(const Point_2& p : polygon({Point_2(0, 0), Point_2(2.3, 0), Point_2(2.3, 0.9), Point_2(0.9, 0.9), Point_2(0.9, 1.7),
                                    Point_2(0, 1.7)},
                                   {24, 10, 14, 8, 10, 18}))
      l_turned.push_back(Point_2(c * p.x() - s * p.y(), s * p.x() + c * p.y()));
    const Case_result l = check_case("re-entrant corner, turned 30 deg", Loops{l_turned}, 0.096, 0.3);
    SWEEP_CHECK(l.mean_quality >= 0.85);
    // Five holes in a square.
    Loops five{polygon({Point_2(0, 0), Point_2(4, 0), Point_2(4, 4), Point_2(0, 4)}, {44, 44, 44, 44})};
    for(const Point_2& centre : {Point_2(1, 1), Point_2(3, 1), Point_2(2, 2), Point_2(1, 3), Point_2(3, 3)})
      five.push_back(circle(centre.x(), centre.y(), 0.35, 24, false));
    const Case_result holes = check_case("square with five holes", five, 0.0916, 0.3);
    SWEEP_CHECK(holes.mean_quality >= 0.85);
    // A cube face graded towards its corner (0, 0) as in the paper's example 7: boundary nodes
    // and sizing field both h = min(0.125, 0.02 + 0.3 |p|).
    const auto size = [](const Point_2& p) { return std::min(0.125, 0.02 + 0.3 * std::sqrt(p.x() * p.x() + p.y() * p.y())); };
    std::vector<Point_2> graded;
    const Point_2 corners[4] = {Point_2(0, 0), Point_2(1, 0), Point_2(1, 1), Point_2(0, 1)};
    for(int side = 0; side < 4; ++side)
    {
      const Point_2 a = corners[side], b = corners[(side + 1) % 4];
      // Nodes where the integral of dt / size reaches equal parts (an even number of them).
      std::vector<double> count(1, 0.);
      const int samples = 4000;
      for(int i = 1; i <= samples; ++i)
      {
        const double t = (i - 0.5) / samples;
        count.push_back(count.back() + (1. / samples) / size(Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()))));
      }
      const int n = 2 * std::max(1, int(std::lround(count.back() / 2)));
      int i = 0;
      for(int k = 0; k < n; ++k)
      {
        const double wanted = count.back() * k / n;
        while(count[i + 1] < wanted) ++i;
        const double t = (i + (wanted - count[i]) / (count[i + 1] - count[i])) / samples;
        graded.push_back(Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())));
      }
    }
    const Case_result cube_face = check_case("graded cube face", Loops{graded}, size, 0.3);
    SWEEP_CHECK(cube_face.mean_quality >= 0.85);
  }

  // Refusals.
  {
    Mesh mesh;
    SWEEP_CHECK_THROWS_WITH(SM::make_quad_mesh_of_uv_domain(mesh, Loops{circle(0, 0, 1, 13, true)}, 0.5, Bumpy_cap()),
                            "odd number");
    try
    {
      SM::make_quad_mesh_of_uv_domain(mesh, Loops{circle(0, 0, 1, 12, true), circle(0, 0, 0.3, 5, true)}, 0.5, Bumpy_cap());
      sweep_test::report("odd total refused", __FILE__, __LINE__, "no exception");
    }
    catch(const SM::Sweep_error& e)
    {
      SWEEP_CHECK(e.code() == SM::Error_code::ODD_NUMBER_OF_BOUNDARY_NODES);
      SWEEP_CHECK(std::string(e.what()).find("17 nodes") != std::string::npos);
    }
    SWEEP_CHECK_THROWS_WITH(SM::make_quad_mesh_of_uv_domain(mesh, Loops{{Point_2(0, 0), Point_2(1, 0)}}, 0.5, Bumpy_cap()),
                            "at least 3");
    SWEEP_CHECK_THROWS_WITH(SM::make_quad_mesh_of_uv_domain(
                              mesh, Loops{circle(0, 0, 1, 12, true), circle(3, 0, 0.3, 6, true)}, 0.5, Bumpy_cap()),
                            "not inside the outer loop");
    std::vector<Point_2> crossing_hole = circle(0.8, 0, 0.3, 6, true); // sticks out of the outer loop
    std::rotate(crossing_hole.begin(), crossing_hole.begin() + 3, crossing_hole.end()); // node 0 inside
    SWEEP_CHECK_THROWS_WITH(
      SM::make_quad_mesh_of_uv_domain(mesh, Loops{circle(0, 0, 1, 12, true), crossing_hole}, 0.5, Bumpy_cap()),
      "cross or touch");
  }
  return sweep_test::finish("test_quad_mesh_of_uv_domain");
}
