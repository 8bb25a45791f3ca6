// Tests of Target_cap_projection.h, the target cap mesh of section 2.2 (eq. 14-15), stage by
// stage: target_cap_parameters() (psi_0 on the interior, the given parameters on the boundary),
// lift_target_cap_nodes() on unbounded surfaces and on a surface defined on the unit disc only,
// projection_outside_target_error(), and project_onto_target_cap() on an O-grid of the unit disc.
#include "sweep_test_checks.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Sweep_mesher_3/Parametric_surfaces_3.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_projection.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace SW = CGAL::Sweep_3;
typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef SW::Plane_surface_3<K> Plane;

namespace {

// A surface defined on the closed unit disc only: point_if_in_domain() is empty outside, as
// internal/Sweep/Point_in_domain.h detects it.
struct Unit_disc_surface
{
  typedef ::Point_2 Point_2;
  typedef ::Point_3 Point_3;
  Point_3 point(const Point_2& uv) const { return Point_3(uv.x(), uv.y(), 2 - uv.x() * uv.x() - uv.y() * uv.y()); }
  std::optional<Point_3> point_if_in_domain(const Point_2& uv) const
  {
    if(uv.x() * uv.x() + uv.y() * uv.y() > 1) return std::nullopt;
    return point(uv);
  }
};
static_assert(SW::internal::Has_bounded_domain<Unit_disc_surface>::value, "the test model has a bounded domain");
static_assert(!SW::internal::Has_bounded_domain<Plane>::value, "a plane is defined everywhere");

Eigen::Vector3d to_vector(const Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// The source cap: the O-grid of the unit disc (2 x 2 block, 2 rings) in the plane z = 0 of its uv.
SW::Cap_quad_mesh disc_cap()
{
  Mesh mesh;
  SW::make_disc_o_grid(mesh, Plane(Point_3(0, 0, 0), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0)), 2, 2, K());
  const auto uv = mesh.property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
  return SW::make_cap_quad_mesh(mesh, mesh.points(), uv, K());
}

// A known affine map of the parameter space, non-symmetric.
const Eigen::Matrix2d& map_A()
{
  static const Eigen::Matrix2d A = (Eigen::Matrix2d() << 0.5, 0.25, -0.125, 0.375).finished();
  return A;
}
const Eigen::Vector2d map_b(0.25, -0.125);

std::vector<std::vector<Eigen::Vector2d>> mapped_boundary(const SW::Cap_quad_mesh& cap, const Eigen::Matrix2d& A,
                                                          const Eigen::Vector2d& b)
{
  std::vector<std::vector<Eigen::Vector2d>> loops;
  for(const auto& loop : cap.boundary_loops)
  {
    loops.emplace_back();
    for(std::size_t v : loop) loops.back().push_back(A * cap.uv[v] + b);
  }
  return loops;
}

SW::Parametric_affine_map_2 fit(const SW::Cap_quad_mesh& cap, const std::vector<std::vector<Eigen::Vector2d>>& target)
{
  std::vector<Eigen::Vector2d> s, t;
  for(std::size_t l = 0; l < cap.boundary_loops.size(); ++l)
    for(std::size_t j = 0; j < cap.boundary_loops[l].size(); ++j)
    {
      s.push_back(cap.uv[cap.boundary_loops[l][j]]);
      t.push_back(target[l][j]);
    }
  return SW::fit_parametric_affine_map(s, t);
}

std::vector<bool> boundary_flags(const SW::Cap_quad_mesh& cap)
{
  std::vector<bool> on_boundary(cap.number_of_nodes(), false);
  for(const auto& loop : cap.boundary_loops)
    for(std::size_t v : loop) on_boundary[v] = true;
  return on_boundary;
}

// Eq. (14): interior nodes at psi_0(u_S), boundary nodes at the parameters given for them.
void test_target_cap_parameters()
{
  const SW::Cap_quad_mesh cap = disc_cap();
  SWEEP_CHECK(cap.number_of_nodes() == 25 && cap.quads.size() == 20);
  SWEEP_CHECK(cap.boundary_loops.size() == 1 && cap.boundary_loops[0].size() == 8);
  std::vector<std::vector<Eigen::Vector2d>> target = mapped_boundary(cap, map_A(), map_b);
  const SW::Parametric_affine_map_2 psi = fit(cap, target);
  SWEEP_CHECK((psi.linear_part - map_A()).norm() <= 1e-12);
  // The boundary parameters are taken as given, not from psi: move one of them off the affine image.
  target[0][5] += Eigen::Vector2d(0.01, -0.02);
  const std::vector<Eigen::Vector2d> uv = SW::target_cap_parameters(cap, target, psi);
  SWEEP_CHECK(uv.size() == 25);
  const std::vector<bool> on_boundary = boundary_flags(cap);
  std::size_t interior = 0;
  for(std::size_t i = 0; i < cap.number_of_nodes(); ++i)
    if(!on_boundary[i])
    {
      ++interior;
      SWEEP_CHECK((uv[i] - (map_A() * cap.uv[i] + map_b)).norm() <= 1e-12);
    }
  SWEEP_CHECK(interior == 17);
  for(std::size_t j = 0; j < 8; ++j) SWEEP_CHECK(uv[cap.boundary_loops[0][j]] == target[0][j]);
  SWEEP_CHECK(uv[cap.boundary_loops[0][5]] == map_A() * cap.uv[cap.boundary_loops[0][5]] + map_b + Eigen::Vector2d(0.01, -0.02));
}

// Eq. (15) on surfaces defined everywhere: no node flagged, every point phi(uv) exactly.
void test_lift_unbounded()
{
  const std::vector<Eigen::Vector2d> uv = {{0, 0}, {0.5, -0.25}, {3, 4}, {-7.5, 0.125}, {1e3, -1e3}};
  {
    const Plane plane(Point_3(0, 0, 1), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0));
    SW::Target_cap_nodes target;
    target.uv = uv;
    const std::vector<bool> outside = SW::lift_target_cap_nodes(target, plane, K());
    SWEEP_CHECK(outside.size() == uv.size() && target.points.size() == uv.size());
    for(std::size_t i = 0; i < uv.size(); ++i)
    {
      SWEEP_CHECK(!outside[i]);
      SWEEP_CHECK(target.points[i] == Eigen::Vector3d(uv[i][0], uv[i][1], 1.));
    }
  }
  {
    const auto phi = [](const Point_2& p) { return Point_3(p.x(), p.y(), p.x() * p.x() + 0.5 * p.y()); };
    const auto paraboloid = SW::make_function_surface<K>(phi);
    SW::Target_cap_nodes target;
    target.uv = uv;
    const std::vector<bool> outside = SW::lift_target_cap_nodes(target, paraboloid, K());
    SWEEP_CHECK(outside.size() == uv.size() && target.points.size() == uv.size());
    for(std::size_t i = 0; i < uv.size(); ++i)
    {
      SWEEP_CHECK(!outside[i]);
      SWEEP_CHECK(target.points[i] == to_vector(phi(Point_2(uv[i][0], uv[i][1]))));
    }
    SWEEP_CHECK(target.points[2] == Eigen::Vector3d(3, 4, 11));
  }
}

// Eq. (15) on a surface defined on the unit disc: nodes outside it flagged, their points unchanged.
void test_lift_bounded()
{
  SW::Target_cap_nodes target;
  target.uv = {{0, 0}, {0.5, 0.5}, {0.75, 0}, {1.25, 0}, {0.75, 0.75}, {0, -1}};
  const Eigen::Vector3d unset(7, 8, 9);
  target.points.assign(target.uv.size(), unset);
  const std::vector<bool> outside = SW::lift_target_cap_nodes(target, Unit_disc_surface(), K());
  const std::vector<bool> expected_outside = {false, false, false, true, true, false};
  SWEEP_CHECK(outside == expected_outside);
  SWEEP_CHECK(target.points[0] == Eigen::Vector3d(0, 0, 2));
  SWEEP_CHECK(target.points[1] == Eigen::Vector3d(0.5, 0.5, 1.5));
  SWEEP_CHECK(target.points[2] == Eigen::Vector3d(0.75, 0, 1.4375));
  SWEEP_CHECK(target.points[3] == unset);
  SWEEP_CHECK(target.points[4] == unset);
  SWEEP_CHECK(target.points[5] == Eigen::Vector3d(0, -1, 1)); // on the unit circle: inside

  // The error for a flagged node: its code, its parameter and the caller's advice.
  const SW::Sweep_error e = SW::projection_outside_target_error(3, target, Unit_disc_surface(), K(), "some advice");
  SWEEP_CHECK(e.code() == SW::Error_code::PROJECTION_OUTSIDE_TARGET);
  SWEEP_CHECK(std::string(e.what()) == "source node 3 maps to the target parameter (1.25, 0), outside the target cap: some advice");
}

// Eq. (14) then (15) on the O-grid of the unit disc, to a plane at z = 1.
void test_project_onto_target_cap()
{
  const SW::Cap_quad_mesh cap = disc_cap();
  const std::vector<std::vector<Eigen::Vector2d>> boundary = mapped_boundary(cap, map_A(), map_b);
  const SW::Parametric_affine_map_2 psi = fit(cap, boundary);
  const Plane plane(Point_3(0, 0, 1), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0));
  const SW::Target_cap_nodes target = SW::project_onto_target_cap(cap, boundary, psi, plane, K());
  SWEEP_CHECK(target.uv.size() == 25 && target.points.size() == 25);
  const std::vector<bool> on_boundary = boundary_flags(cap);
  for(std::size_t i = 0; i < cap.number_of_nodes(); ++i)
  {
    SWEEP_CHECK(target.points[i] == Eigen::Vector3d(target.uv[i][0], target.uv[i][1], 1.));
    if(!on_boundary[i]) SWEEP_CHECK((target.uv[i] - (map_A() * cap.uv[i] + map_b)).norm() <= 1e-12);
  }
  for(std::size_t j = 0; j < 8; ++j)
  {
    const std::size_t v = cap.boundary_loops[0][j];
    SWEEP_CHECK(target.uv[v] == boundary[0][j]);
    SWEEP_CHECK(target.points[v] == Eigen::Vector3d(boundary[0][j][0], boundary[0][j][1], 1.));
  }
  // The disc's centre (the middle node of the 2 x 2 block, node 4) goes to b.
  SWEEP_CHECK(cap.uv[4].norm() <= 1e-15);
  SWEEP_CHECK((target.points[4] - Eigen::Vector3d(0.25, -0.125, 1)).norm() <= 1e-12);

  // A non-finite point from the surface: NON_FINITE_RESULT, with the parameter and the node.
  const auto holed = SW::make_function_surface<K>([](const Point_2& p) {
    return Point_3(p.x(), p.y(), p.x() > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.);
  });
  SWEEP_CHECK_THROWS_WITH(SW::project_onto_target_cap(cap, boundary, psi, holed, K()),
                          "the target surface returned a non-finite point at parameter");
  try { SW::project_onto_target_cap(cap, boundary, psi, holed, K()); SWEEP_CHECK(false); }
  catch(const SW::Sweep_error& e) { SWEEP_CHECK(e.code() == SW::Error_code::NON_FINITE_RESULT); }

  // A target cap on the unit disc smaller than the image: the first node outside is refused.
  const Eigen::Matrix2d grow = 1.5 * Eigen::Matrix2d::Identity();
  const std::vector<std::vector<Eigen::Vector2d>> grown = mapped_boundary(cap, grow, Eigen::Vector2d::Zero());
  const SW::Parametric_affine_map_2 psi_grown = fit(cap, grown);
  std::size_t first_outside = cap.number_of_nodes();
  for(std::size_t i = 0; i < cap.number_of_nodes() && first_outside == cap.number_of_nodes(); ++i)
    if((grow * cap.uv[i]).squaredNorm() > 1) first_outside = i;
  SWEEP_CHECK(first_outside < cap.number_of_nodes());
  try { SW::project_onto_target_cap(cap, grown, psi_grown, Unit_disc_surface(), K()); SWEEP_CHECK(false); }
  catch(const SW::Sweep_error& e)
  {
    SWEEP_CHECK(e.code() == SW::Error_code::PROJECTION_OUTSIDE_TARGET);
    const std::string message = e.what();
    SWEEP_CHECK(message.find("source node " + std::to_string(first_outside) + " maps to the target parameter (") == 0);
    SWEEP_CHECK(message.find("the caps differ too much for the affine projection of eq. 14; the target needs smoothing") !=
                std::string::npos);
  }
}

} // namespace

int main()
{
  test_target_cap_parameters();
  test_lift_unbounded();
  test_lift_bounded();
  test_project_onto_target_cap();
  return sweep_test::finish("test_target_cap_projection");
}
