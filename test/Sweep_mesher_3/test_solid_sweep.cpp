// Triangulated solids swept end to end (read, find the sweep, parameterize, discretize, mesh the
// source cap, project and sweep): every valid solid of data/solids/, checked against the input
// surface.
#include "sweep_test_checks.h"
#include "sweep_test_conformity.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>
#include <CGAL/Sweep_mesher_3/Solid_sweep.h>

#include <iostream>
#include <map>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>> Tree;
namespace SW = CGAL::Sweep_3;

namespace {

// Volume enclosed by the outward boundary quads, each split into two triangles.
double enclosed_volume(const SW::Hexahedral_mesh_3<Point_3>& mesh)
{
  double six_volume = 0;
  const auto& p = mesh.points();
  for(const auto& q : mesh.boundary_quads())
    for(int t = 0; t < 2; ++t)
    {
      const Point_3 &a = p[q.vertices[0]], &b = p[q.vertices[1 + t]], &c = p[q.vertices[2 + t]];
      six_volume += CGAL::scalar_product(a - CGAL::ORIGIN, CGAL::cross_product(b - CGAL::ORIGIN, c - CGAL::ORIGIN));
    }
  return six_volume / 6;
}

// Sweeps data/solids/<name> (or the file <name>, when it is a path) and checks the solid issue's properties; returns the report and,
// with `hexahedra`, the mesh.
SW::Solid_sweep_report check_solid(const std::string& name, double min_scaled_jacobian,
                                   const SW::Solid_sweep_options<Point_3>& options = SW::Solid_sweep_options<Point_3>(),
                                   SW::Hexahedral_mesh_3<Point_3>* hexahedra = nullptr)
{
  SW::Solid_sweep_report report;
  Mesh solid;
  const SW::Solid_input_report input =
    SW::read_solid(name.find('/') == std::string::npos ? "data/solids/" + name : name, solid);
  const SW::Hexahedral_mesh_3<Point_3> mesh = SW::sweep_solid(solid, options, report);
  const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
  std::cout << name << ": " << mesh.number_of_hexahedra() << " hexahedra, " << report.layers << " layers, min scaled Jacobian "
            << quality.min_scaled_jacobian << ", mean " << quality.mean_scaled_jacobian << ", inverted "
            << quality.number_of_inverted << std::endl;
  SWEEP_CHECK(quality.number_of_inverted == 0);
  SWEEP_CHECK(quality.min_scaled_jacobian >= min_scaled_jacobian);
  // The source cap's quadrilaterals (the cap mesher issue's bounds, in 3D).
  std::cout << "  source cap: " << report.source_quads << " quads, scaled Jacobian min "
            << report.source_cap_min_scaled_jacobian << ", mean " << report.source_cap_mean_scaled_jacobian << std::endl;
  SWEEP_CHECK(report.source_cap_min_scaled_jacobian >= 0.3);
  SWEEP_CHECK(report.source_cap_mean_scaled_jacobian >= 0.85);

  // Every boundary vertex lies on the input surface.
  Tree tree(faces(solid).first, faces(solid).second, solid);
  tree.accelerate_distance_queries();
  double worst = 0;
  for(const auto& q : mesh.boundary_quads())
    for(std::size_t v : q.vertices) worst = std::max(worst, std::sqrt(tree.squared_distance(mesh.points()[v])));
  std::cout << "  boundary vertices within " << worst << " of the input (diagonal " << input.bbox_diagonal << ")" << std::endl;
  SWEEP_CHECK(worst <= 1e-9 * input.bbox_diagonal);

  // The volume within 1% of the input's.
  const double volume = enclosed_volume(mesh), reference = CGAL::Polygon_mesh_processing::volume(solid);
  std::cout << "  volume " << volume << ", input " << reference << std::endl;
  SWEEP_CHECK(std::abs(volume - reference) <= 0.01 * reference);

  sweep_test::check_conformity(mesh);
  std::size_t source_quads = 0, target_quads = 0;
  for(const auto& q : mesh.boundary_quads())
  {
    source_quads += q.tag == SW::Boundary_tag::SOURCE_CAP;
    target_quads += q.tag == SW::Boundary_tag::TARGET_CAP;
  }
  SWEEP_CHECK(source_quads == target_quads && source_quads == report.source_quads);
  if(hexahedra) *hexahedra = mesh;
  return report;
}

// The shortest and longest edges of the source cap's quads within `radius` of `center`.
std::pair<double, double> source_edge_range_near(const SW::Hexahedral_mesh_3<Point_3>& mesh, const Point_3& center, double radius)
{
  double shortest = HUGE_VAL, longest = 0;
  for(const auto& q : mesh.boundary_quads())
  {
    if(q.tag != SW::Boundary_tag::SOURCE_CAP) continue;
    for(int i = 0; i < 4; ++i)
    {
      const Point_3 &a = mesh.points()[q.vertices[i]], &b = mesh.points()[q.vertices[(i + 1) % 4]];
      if(std::sqrt(CGAL::squared_distance(CGAL::midpoint(a, b), center)) > radius) continue;
      const double l = std::sqrt(CGAL::squared_distance(a, b));
      shortest = std::min(shortest, l);
      longest = std::max(longest, l);
    }
  }
  return {shortest, longest};
}

} // namespace

int main()
{
  // The solid issue asks for >= 0.2 everywhere and >= 0.5 on the disc and the loft; the floors
  // below are the measured minima less about 0.02, so that a change that makes a solid worse
  // fails here (measured: 0.807, 0.706, 1, 0.734, 0.729, 0.724, 0.687). The tilted tube and the
  // bent block get a finer default size since issue 11 (their holes' chords; 8762 and 7236
  // hexahedra instead of 3240 and 2628): the tube's minimum went from 0.764 to 0.724, the
  // block's from 0.652 to 0.687.
  check_solid("extruded_disc.off", 0.78);
  check_solid("toothed_prism.off", 0.68);
  check_solid("l_shaped_prism.off", 0.98);
  check_solid("curved_cap_cylinder.off", 0.70);
  check_solid("twisted_elliptic_loft.off", 0.71);
  check_solid("tilted_tube.off", 0.70);
  check_solid("bent_block_two_holes.off", 0.66);

  // Size control: the unit cube (the inward box, reoriented) with small elements at one corner of
  // its source cap, as in the paper's example 7. Uniform size 0.125: a structured 8 x 8 x 8 grid.
  {
    SW::Solid_sweep_options<Point_3> options;
    options.element_size = 0.125;
    options.source_near = Point_3(0.5, 0.5, 0);
    options.target_near = Point_3(0.5, 0.5, 1);
    const SW::Solid_sweep_report uniform = check_solid("inward_box.off", 0.999, options);
    SWEEP_CHECK(uniform.source_quads == 64 && uniform.layers == 8);
    options.local_sizes.push_back({Point_3(0, 0, 0), 0.02});
    options.size_grading = 0.3;
    SW::Hexahedral_mesh_3<Point_3> graded_mesh;
    const SW::Solid_sweep_report graded = check_solid("inward_box.off", 0.79, options, &graded_mesh); // measured 0.813
    SWEEP_CHECK(graded.source_quads > uniform.source_quads);
    // Near the corner the edges follow the size field (0.02 + 0.3 d): short; far away, 0.125.
    const auto near_corner = source_edge_range_near(graded_mesh, Point_3(0, 0, 0), 0.05);
    const auto far_corner = source_edge_range_near(graded_mesh, Point_3(1, 1, 0), 0.2);
    std::cout << "  graded cap edges: " << near_corner.first << " to " << near_corner.second << " near (0,0,0), "
              << far_corner.first << " to " << far_corner.second << " near (1,1,0)" << std::endl;
    SWEEP_CHECK(near_corner.second <= 0.05);
    SWEEP_CHECK(far_corner.first >= 0.08 && far_corner.second <= 0.17);
  }

  // The paper's examples 1 and 5 at the paper's sizes. Example 1, the spring (a disc screwed
  // round 2 turns): measured 23868 hexahedra, min 0.790. Example 5, a convex source and a
  // four-lobed target: the projection of eq. 14 folds target quads and leaves the target, the
  // target smoothing unfolds them (measured: 25 folded, 16 outside; 8265 hexahedra, min 0.716);
  // without it the solid is refused.
  {
    const std::string paper = SWEEP_MESHER_3_PAPER_DATA;
    SW::Solid_sweep_options<Point_3> options;
    options.element_size = 0.044;
    check_solid(paper + "spring.off", 0.77, options);
    options.element_size = 0.105;
    const SW::Solid_sweep_report smoothed = check_solid(paper + "convex_to_concave.off", 0.69, options);
    SWEEP_CHECK(smoothed.target_smoothing.smoothed);
    SWEEP_CHECK(smoothed.target_smoothing.folded_before > 0 && smoothed.target_smoothing.outside_before > 0);
    SWEEP_CHECK(smoothed.target_smoothing.folded_after == 0 && smoothed.target_smoothing.min_after > 0);
    options.target_smoothing = SW::Target_smoothing::NEVER;
    Mesh lobed;
    SW::read_solid(paper + "convex_to_concave.off", lobed);
    SW::Solid_sweep_report refused;
    SWEEP_CHECK_THROWS_WITH(SW::sweep_solid(lobed, options, refused), "outside the target cap");

    // Example 4 finer than the paper's size: the levels (ellipses turning into a circle) are not
    // affine images of the caps, and without the loop misfit correction the layers cross the wall
    // (measured: 5 inverted hexahedra); with it none (measured min 0.598).
    SW::Solid_sweep_options<Point_3> fine;
    fine.element_size = 0.111;
    check_solid(paper + "rotating_ellipses.off", 0.57, fine);
    fine.loop_misfit_correction = false;
    fine.optimization.policy = SW::Mesh_optimization::NEVER; // the layers as eq. (28) makes them
    Mesh ellipses;
    SW::read_solid(paper + "rotating_ellipses.off", ellipses);
    SW::Solid_sweep_report plain_report;
    const SW::Quality_summary plain = SW::compute_quality_summary(SW::sweep_solid(ellipses, fine, plain_report));
    std::cout << "  without the loop misfit correction: " << plain.number_of_inverted << " inverted" << std::endl;
    SWEEP_CHECK(plain.number_of_inverted > 0);
  }

  // A solid that is not sweepable is refused with the reason.
  Mesh sphere;
  SW::read_solid("data/solids/sphere.off", sphere);
  SW::Solid_sweep_options<Point_3> options;
  SW::Solid_sweep_report report;
  SWEEP_CHECK_THROWS_WITH(SW::sweep_solid(sphere, options, report), "no pair of opposite faces is joined by mappable linking sides");
  return sweep_test::finish("test_solid_sweep");
}
