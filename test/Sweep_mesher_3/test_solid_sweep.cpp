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
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/make_assembly_sweep_mesh_3.h>
#include <CGAL/make_sweep_mesh_3.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Quad_mesh_isomorphism.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Structured_quad_grid.h>

#include <iostream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <limits>
#include <set>
#include <tuple>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>> Tree;
namespace SW = CGAL::Sweep_3;

namespace {

// What a test chooses; 0 sizes and layers are the entry's defaults.
struct Choices
{
  double element_size = 0;
  std::vector<SW::Local_element_size<Point_3>> local_sizes;
  double size_grading = 0.25;
  std::optional<Point_3> source_near, target_near;
  SW::Target_smoothing target_smoothing = SW::Target_smoothing::WHEN_NEEDED;
  bool loop_misfit_correction = true;
  SW::Mesh_optimization optimization = SW::Mesh_optimization::WHEN_NEEDED;
  SW::Band_correspondence band_correspondence = SW::Band_correspondence::BETTER_OF_BOTH;
};

SW::Hexahedral_mesh_3<Point_3> sweep(const Mesh& solid, const Choices& c, SW::Solid_sweep_report& report)
{
  return CGAL::make_sweep_mesh_3(solid, CGAL::parameters::element_size(c.element_size)
                                          .local_element_sizes(c.local_sizes)
                                          .size_grading(c.size_grading)
                                          .source_near(c.source_near)
                                          .target_near(c.target_near)
                                          .target_smoothing(c.target_smoothing)
                                          .loop_misfit_correction(c.loop_misfit_correction)
                                          .mesh_optimization(c.optimization)
                                          .band_correspondence(c.band_correspondence)
                                          .sweep_report(report));
}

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
                                   const Choices& options = Choices(),
                                   SW::Hexahedral_mesh_3<Point_3>* hexahedra = nullptr)
{
  SW::Solid_sweep_report report;
  Mesh solid;
  const SW::Solid_input_report input =
    SW::read_solid(name.find('/') == std::string::npos ? "data/solids/" + name : name, solid);
  const SW::Hexahedral_mesh_3<Point_3> mesh = sweep(solid, options, report);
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


// The unit cube, its squares split into triangles.
Mesh unit_cube()
{
  Mesh cube;
  CGAL::make_hexahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0), Point_3(0, 1, 1),
                        Point_3(0, 0, 1), Point_3(1, 0, 1), Point_3(1, 1, 1), cube);
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);
  return cube;
}

// Records the stages it is told of; asks to stop after `stop_after`.
struct Stage_recorder
{
  std::vector<std::string> stages;
  std::string stop_after;
  void after_stage(const std::string& stage, const std::string&) { stages.push_back(stage); }
  bool stop_requested() const { return !stages.empty() && stages.back() == stop_after; }
};

SW::Error_code code_of_refusal(const std::function<void()>& run)
{
  try { run(); }
  catch(const SW::Sweep_error& e) { return e.code(); }
  SWEEP_CHECK(!"a Sweep_error was thrown");
  return SW::Error_code::IO_ERROR;
}

// make_sweep_mesh_3() itself: its defaults, each named parameter, another model of FaceListGraph.
void test_entry_parameters()
{
  const Mesh cube = unit_cube();
  // Size 0.25: the structured 4 x 4 x 4 grid, perfect hexahedra.
  SW::Solid_sweep_report report;
  const SW::Hexahedral_mesh_3<Point_3> grid =
    CGAL::make_sweep_mesh_3(cube, CGAL::parameters::element_size(0.25).sweep_report(report));
  SWEEP_CHECK(grid.number_of_hexahedra() == 64 && grid.number_of_vertices() == 125);
  SWEEP_CHECK(report.layers == 4 && report.source_quads == 16 && report.element_size == 0.25);
  SWEEP_CHECK(report.input.number_of_faces == 12 && !report.input_reoriented);
  SWEEP_CHECK(report.face_of_triangle.size() == 12 && report.source_face != report.target_face);
  SWEEP_CHECK(SW::compute_quality_summary(grid).min_scaled_jacobian >= 0.999);

  // No parameter at all: the default size, the bounding-box diagonal / 30 (no curved boundary).
  SW::Solid_sweep_report default_report;
  const SW::Hexahedral_mesh_3<Point_3> by_default =
    CGAL::make_sweep_mesh_3(cube, CGAL::parameters::sweep_report(default_report));
  SWEEP_CHECK(std::abs(default_report.element_size - std::sqrt(3.) / 30) <= 1e-12);
  SWEEP_CHECK(!default_report.size_from_curvature);
  SWEEP_CHECK(by_default.number_of_hexahedra() == default_report.source_quads * default_report.layers);
  // CGAL's own parameters alone, and no parameters: the same mesh.
  SWEEP_CHECK(CGAL::make_sweep_mesh_3(cube, CGAL::parameters::geom_traits(K())).number_of_hexahedra() ==
              by_default.number_of_hexahedra());
  SWEEP_CHECK(CGAL::make_sweep_mesh_3(cube).number_of_hexahedra() == by_default.number_of_hexahedra());

  // Layers, and an inward-oriented input (reversed, the input untouched).
  Mesh inward = cube;
  CGAL::Polygon_mesh_processing::reverse_face_orientations(inward);
  const Point_3 first_before = inward.point(*inward.vertices().begin());
  SW::Solid_sweep_report layered;
  const SW::Hexahedral_mesh_3<Point_3> three =
    CGAL::make_sweep_mesh_3(inward, CGAL::parameters::number_of_layers(3).element_size(0.25).sweep_report(layered));
  SWEEP_CHECK(three.number_of_hexahedra() == 48 && layered.layers == 3);
  SWEEP_CHECK(layered.input_reoriented && layered.input.reoriented);
  SWEEP_CHECK(SW::compute_quality_summary(three).number_of_inverted == 0);
  SWEEP_CHECK(inward.point(*inward.vertices().begin()) == first_before);
  SWEEP_CHECK(!CGAL::Polygon_mesh_processing::is_outward_oriented(inward));

  // Another FaceListGraph model, and a vertex point map: the mesh of the points it gives.
  CGAL::Polyhedron_3<K> polyhedron;
  CGAL::copy_face_graph(cube, polyhedron);
  SWEEP_CHECK(CGAL::make_sweep_mesh_3(polyhedron, CGAL::parameters::element_size(0.25)).number_of_hexahedra() == 64);
  Mesh shifted_cube = cube;
  auto shifted = shifted_cube.add_property_map<Mesh::Vertex_index, Point_3>("v:shifted").first;
  for(auto v : shifted_cube.vertices()) shifted[v] = shifted_cube.point(v) + K::Vector_3(10, 0, 0);
  const SW::Hexahedral_mesh_3<Point_3> moved =
    CGAL::make_sweep_mesh_3(shifted_cube, CGAL::parameters::element_size(0.25).vertex_point_map(shifted));
  SWEEP_CHECK(moved.number_of_hexahedra() == 64);
  for(const Point_3& p : moved.points()) SWEEP_CHECK(p.x() >= 10 - 1e-12 && p.x() <= 11 + 1e-12);

  // Caps by hints: the faces nearest to the points, whatever the score says.
  SW::Solid_sweep_report across;
  CGAL::make_sweep_mesh_3(cube, CGAL::parameters::element_size(0.25).source_near(Point_3(0, 0.5, 0.5))
                                  .target_near(Point_3(1, 0.5, 0.5)).sweep_report(across));
  const auto face_containing = [&](const Point_3& p) {
    std::size_t i = 0;
    for(auto f : cube.faces())
    {
      const auto h = cube.halfedge(f);
      const Point_3 c = CGAL::centroid(cube.point(cube.source(h)), cube.point(cube.target(h)),
                                       cube.point(cube.target(cube.next(h))));
      if(std::abs(c.x() - p.x()) < 1e-9) return across.face_of_triangle[i];
      ++i;
    }
    return std::size_t(-1);
  };
  SWEEP_CHECK(across.source_face == face_containing(Point_3(0, 0.5, 0.5)));
  SWEEP_CHECK(across.target_face == face_containing(Point_3(1, 0.5, 0.5)));

  // The optimization policy, alone or with its bounds.
  SW::Solid_sweep_report optimized;
  SW::Hexahedral_optimization_options always;
  always.policy = SW::Mesh_optimization::ALWAYS;
  CGAL::make_sweep_mesh_3(cube, CGAL::parameters::element_size(0.25).mesh_optimization(always).sweep_report(optimized));
  SWEEP_CHECK(optimized.optimization.optimized);
  CGAL::make_sweep_mesh_3(cube, CGAL::parameters::mesh_optimization(SW::Mesh_optimization::NEVER)
                                  .element_size(0.25).sweep_report(optimized));
  SWEEP_CHECK(!optimized.optimization.optimized);

  // The visitor: every stage in order; copied unless passed by std::ref; a stop is a refusal.
  Stage_recorder recorder;
  CGAL::make_sweep_mesh_3(cube, CGAL::parameters::element_size(0.25).visitor(std::ref(recorder)));
  const std::vector<std::string> expected = {"validate", "find sweep", "parameterize", "discretize",
                                             "mesh source cap", "project and sweep"};
  SWEEP_CHECK(recorder.stages == expected);
  Stage_recorder copied;
  CGAL::make_sweep_mesh_3(cube, CGAL::parameters::element_size(0.25).visitor(copied));
  SWEEP_CHECK(copied.stages.empty());
  Stage_recorder stopping;
  stopping.stop_after = "parameterize";
  SWEEP_CHECK(code_of_refusal([&] {
                CGAL::make_sweep_mesh_3(cube, CGAL::parameters::element_size(0.25).visitor(std::ref(stopping)));
              }) == SW::Error_code::CANCELLED);
  SWEEP_CHECK(stopping.stages.size() == 3 && stopping.stages.back() == "parameterize");

  // The sharp-edge angle: above 90 degrees no edge of the cube is sharp, and its six faces are
  // found as planar regions instead.
  SW::Solid_sweep_report blunt;
  CGAL::make_sweep_mesh_3(cube, CGAL::parameters::sharp_edge_angle(100.).element_size(0.25).sweep_report(blunt));
  SWEEP_CHECK(blunt.description.find("planar faces separated") != std::string::npos);
  SWEEP_CHECK(report.description.find("planar faces separated") == std::string::npos);
  // Input that is not a solid: refused by the validation, with its code.
  Mesh open = cube;
  CGAL::Euler::remove_face(open.halfedge(*open.faces().begin()), open);
  open.collect_garbage();
  SWEEP_CHECK(code_of_refusal([&] { CGAL::make_sweep_mesh_3(open); }) == SW::Error_code::OPEN_BOUNDARY);
  std::cout << "make_sweep_mesh_3: parameters checked" << std::endl;
}

} // namespace

std::vector<Mesh> assembly_parts(const std::string& name, std::size_t parts)
{
  std::vector<Mesh> meshes(parts);
  for(std::size_t p = 0; p < parts; ++p)
    SW::read_solid(std::string(SWEEP_MESHER_3_ASSEMBLY_DATA) + name + "/part" + std::to_string(p + 1) + ".off", meshes[p]);
  return meshes;
}

// make_assembly_sweep_mesh_3() on the bundled assemblies (made by make_assemblies.py with OCC's
// fragment): one conformal mesh, nodes on shared surfaces made once, block ids per part; and the
// refusals, with their reasons.
void test_assemblies()
{
  // Two pins standing on a plate: the pins' end discs are imprinted on the plate's top, so the
  // pins are meshed first and the plate's source cap is meshed around their quadrilaterals.
  {
    const std::vector<Mesh> parts = assembly_parts("pins_on_plate", 3);
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh); // the faces on the discs are inside: not boundary quads
    SWEEP_CHECK(mesh.block_ids().size() == mesh.number_of_hexahedra() && mesh.number_of_blocks() == 3);
    SWEEP_CHECK((report.meshing_order == std::vector<std::size_t>{1, 2, 0}));
    SWEEP_CHECK(report.interfaces.size() == 2);
    std::size_t interface_quads = 0;
    for(const auto& i : report.interfaces)
    {
      SWEEP_CHECK(i.role == "cap imprinted on a cap" && i.first_part == 0);
      interface_quads += i.quadrilaterals;
    }
    std::vector<std::size_t> per_block(3, 0);
    for(std::size_t h = 0; h < mesh.number_of_hexahedra(); ++h) ++per_block[mesh.block_id(h) - 1];
    SWEEP_CHECK(per_block == report.hexahedra_of_part);
    SWEEP_CHECK(interface_quads == report.parts[1].source_quads + report.parts[2].source_quads);
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    std::cout << "  pins on a plate: " << mesh.number_of_hexahedra() << " hexahedra, min " << quality.min_scaled_jacobian
              << ", " << interface_quads << " quadrilaterals on the discs" << std::endl;
    // Measured 0.790 before the plate's cap was graded from the pins' edges, 0.749 since (the
    // randomized pins of make_assemblies.py --family: a median of 0.489 before, 0.694 since).
    SWEEP_CHECK(quality.number_of_inverted == 0 && quality.min_scaled_jacobian > 0.72);
    double volume = 0;
    for(const Mesh& part : parts) volume += CGAL::Polygon_mesh_processing::volume(part);
    SWEEP_CHECK(std::abs(enclosed_volume(mesh) / volume - 1) < 0.01);
  }
  // A tube cut into three segments: annular caps shared whole ("cap of both"); each later
  // segment starts from the earlier one's target nodes, which need not start at its own seam.
  {
    const std::vector<Mesh> parts = assembly_parts("segmented_tube", 3);
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    SWEEP_CHECK(report.interfaces.size() == 2 && report.interfaces[0].role == "cap of both");
    // The three segments carry the first one's cap mesh: (layers + 1) levels of N nodes each, a
    // shared level counted once; and no two nodes at one point.
    std::size_t levels = 1;
    for(const auto& part : report.parts) levels += part.layers;
    SWEEP_CHECK(report.parts[1].source_quads == report.parts[0].source_quads &&
                report.parts[2].source_quads == report.parts[0].source_quads);
    SWEEP_CHECK(mesh.number_of_vertices() % levels == 0);
    std::set<Point_3> distinct(mesh.points().begin(), mesh.points().end());
    SWEEP_CHECK(distinct.size() == mesh.number_of_vertices());
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    SWEEP_CHECK(quality.number_of_inverted == 0 && quality.min_scaled_jacobian > 0.7); // measured 0.730
  }
  // A box with neighbours on two adjacent faces: the corner box, which shares the most, goes
  // first; one neighbour starts from its target cap, the other from one of its linking sides.
  {
    const std::vector<Mesh> corner = assembly_parts("boxes_around_a_corner", 3);
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(corner, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    SWEEP_CHECK(report.meshing_order.front() == 0 && report.interfaces.size() == 2);
    SWEEP_CHECK(SW::compute_quality_summary(mesh).min_scaled_jacobian > 0.99);
  }
  // A crank (the paper's example 9): journal, arm, pin, arm, journal. Each arm carries a
  // journal's disc on its source cap and the pin's inside its target cap; the pin's mesh is
  // brought to the arm's source through the inverse of eq. 14, so that the arm's projected
  // target takes the pin's nodes as they are: no two nodes at one point, the discs inside.
  {
    const std::vector<Mesh> parts = assembly_parts("crank", 5);
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    // Each arm (parts 2 and 4) goes after its journal and the pin.
    SWEEP_CHECK(report.meshing_order.size() == 5);
    std::vector<std::size_t> position(5);
    for(std::size_t k = 0; k < 5; ++k) position[report.meshing_order[k]] = k;
    SWEEP_CHECK(position[1] > position[0] && position[1] > position[2] && position[3] > position[2] && position[3] > position[4]);
    SWEEP_CHECK(report.interfaces.size() == 4);
    std::size_t interface_quads = 0;
    for(const auto& i : report.interfaces)
    {
      SWEEP_CHECK(i.role == "cap imprinted on a cap");
      interface_quads += i.quadrilaterals;
    }
    // Each disc is a cap of its journal or pin: the journals' source caps and the pin's two caps.
    SWEEP_CHECK(interface_quads == report.parts[0].source_quads + report.parts[4].source_quads + 2 * report.parts[2].source_quads);
    std::set<Point_3> distinct(mesh.points().begin(), mesh.points().end());
    SWEEP_CHECK(distinct.size() == mesh.number_of_vertices());
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    std::cout << "  crank: " << mesh.number_of_hexahedra() << " hexahedra, min " << quality.min_scaled_jacobian << ", "
              << interface_quads << " quadrilaterals on the discs" << std::endl;
    SWEEP_CHECK(quality.number_of_inverted == 0 && quality.min_scaled_jacobian > 0.65); // measured 0.698
    double volume = 0;
    for(const Mesh& part : parts) volume += CGAL::Polygon_mesh_processing::volume(part);
    SWEEP_CHECK(std::abs(enclosed_volume(mesh) / volume - 1) < 0.01);
    // A pin whose disc overlaps the journal's across the arm cannot be brought to its source.
    SWEEP_CHECK_THROWS_WITH(CGAL::make_assembly_sweep_mesh_3(assembly_parts("crank_with_overlapping_discs", 3)),
                            "their imprints overlap across the sweep");
  }
  // Neighbours' faces that reach part of a cap's border: two pillars apart under a beam. The
  // beam's source cap takes both pillars' tops as they are and meshes the rest between them;
  // a pillar under the middle leaves the rest in two pieces, each meshed on its own.
  for(const auto& [name, parts_count] : {std::make_pair("pillars_and_beam", 3), std::make_pair("pillar_under_the_middle", 2)})
  {
    const std::vector<Mesh> parts = assembly_parts(name, std::size_t(parts_count));
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    std::set<Point_3> distinct(mesh.points().begin(), mesh.points().end());
    SWEEP_CHECK(distinct.size() == mesh.number_of_vertices());
    // The beam (the last part) is meshed last; its source cap holds the pillars' top quads.
    SWEEP_CHECK(report.meshing_order.back() == parts.size() - 1);
    std::size_t interface_quads = 0;
    for(const auto& i : report.interfaces) interface_quads += i.quadrilaterals;
    SWEEP_CHECK(report.parts.back().source_quads > interface_quads);
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    std::cout << "  " << name << ": " << mesh.number_of_hexahedra() << " hexahedra, min " << quality.min_scaled_jacobian << std::endl;
    SWEEP_CHECK(quality.number_of_inverted == 0 && quality.min_scaled_jacobian > 0.6); // measured 0.667 for both
    double volume = 0;
    for(const Mesh& part : parts) volume += CGAL::Polygon_mesh_processing::volume(part);
    SWEEP_CHECK(std::abs(enclosed_volume(mesh) / volume - 1) < 1e-6);
  }
  // Refused, with the parts named: touching along curved faces without sharing triangles; a
  // part that meets meshed parts on two faces; a part given twice (its triangles bound both on
  // the same side); two boxes that overlap.
  {
    const std::vector<Mesh> apart = assembly_parts("gear_not_imprinted", 13);
    SWEEP_CHECK_THROWS_WITH(CGAL::make_assembly_sweep_mesh_3(apart), "touch along a curved surface");
    SWEEP_CHECK(code_of_refusal([&] { CGAL::make_assembly_sweep_mesh_3(apart); }) == SW::Error_code::ASSEMBLY_MISMATCH);
    const std::vector<Mesh> square = assembly_parts("boxes_2x2", 4);
    const std::vector<Mesh> twice{square[0], square[0]};
    SWEEP_CHECK_THROWS_WITH(CGAL::make_assembly_sweep_mesh_3(twice), "parts 1 and 2 overlap");
    const std::vector<Mesh> overlapping = assembly_parts("overlapping_boxes", 2);
    SWEEP_CHECK_THROWS_WITH(CGAL::make_assembly_sweep_mesh_3(overlapping), "overlap");
  }
}

// match_quad_meshes() (Quad_mesh_isomorphism.h): a grid against itself renumbered at random and
// turned the other way round, seeded with two border nodes; and its refusals.
void test_quad_mesh_isomorphism()
{
  typedef std::array<std::size_t, 4> Quad;
  const std::size_t n = 5; // 5 x 4 quads on (n + 1) x 5 nodes
  const auto node = [n](std::size_t i, std::size_t j) { return j * (n + 1) + i; };
  std::vector<Quad> grid;
  for(std::size_t j = 0; j < 4; ++j)
    for(std::size_t i = 0; i < n; ++i) grid.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  const std::size_t nodes = (n + 1) * 5;
  std::vector<std::size_t> renumbered(nodes);
  for(std::size_t v = 0; v < nodes; ++v) renumbered[v] = v;
  std::mt19937 random(7);
  std::shuffle(renumbered.begin(), renumbered.end(), random);
  std::vector<Quad> given;
  for(const Quad& q : grid) given.push_back({renumbered[q[0]], renumbered[q[3]], renumbered[q[2]], renumbered[q[1]]});
  std::shuffle(given.begin(), given.end(), random);
  const std::vector<std::pair<std::size_t, std::size_t>> seeds{{node(0, 0), renumbered[node(0, 0)]},
                                                               {node(1, 0), renumbered[node(1, 0)]}};
  const SW::internal::Quad_mesh_isomorphism found = SW::internal::match_quad_meshes(grid, nodes, given, nodes, seeds);
  SWEEP_CHECK(found.found() && found.image == renumbered);
  // Seeds along the border the other way round name the mirror image: a map too, the grid being symmetric.
  const std::vector<std::pair<std::size_t, std::size_t>> mirrored{{node(0, 0), renumbered[node(n, 0)]},
                                                                  {node(1, 0), renumbered[node(n - 1, 0)]}};
  SWEEP_CHECK(SW::internal::match_quad_meshes(grid, nodes, given, nodes, mirrored).found()); // a symmetric grid: also a map
  const std::vector<std::pair<std::size_t, std::size_t>> shifted{{node(0, 0), renumbered[node(1, 0)]},
                                                                 {node(1, 0), renumbered[node(2, 0)]}};
  const SW::internal::Quad_mesh_isomorphism wrong = SW::internal::match_quad_meshes(grid, nodes, given, nodes, shifted);
  SWEEP_CHECK(!wrong.found() && wrong.image.empty());
  // One quad split into... fewer quads: another mesh.
  std::vector<Quad> fewer(given.begin(), given.end() - 1);
  SWEEP_CHECK(SW::internal::match_quad_meshes(grid, nodes, fewer, nodes, seeds).failure.find("19 quadrilaterals") == 0);
  // Two quads swapping a diagonal pair of nodes: the same counts, no map.
  std::vector<Quad> twisted = given;
  std::swap(twisted[0][0], twisted[0][2]);
  SWEEP_CHECK(!SW::internal::match_quad_meshes(grid, nodes, twisted, nodes, seeds).found());
}

// A neighbour's mesh on a linking side is read as a structured grid from one corner along one
// border edge: rows and columns whatever the numbering and the quads' turn; a grid with a quad
// missing, a band closed on itself and a corner inside are refused.
void test_structured_quad_grid()
{
  typedef std::array<std::size_t, 4> Quad;
  const std::size_t n = 5, rows = 3; // 5 x 3 quads on 6 x 4 nodes
  const auto node = [n](std::size_t i, std::size_t k) { return k * (n + 1) + i; };
  std::vector<Quad> grid;
  for(std::size_t k = 0; k < rows; ++k)
    for(std::size_t i = 0; i < n; ++i) grid.push_back({node(i, k), node(i + 1, k), node(i + 1, k + 1), node(i, k + 1)});
  std::vector<std::size_t> renumbered((n + 1) * (rows + 1));
  for(std::size_t v = 0; v < renumbered.size(); ++v) renumbered[v] = v;
  std::mt19937 random(11);
  std::shuffle(renumbered.begin(), renumbered.end(), random);
  std::vector<Quad> given;
  for(std::size_t f = 0; f < grid.size(); ++f)
  {
    const Quad& q = grid[f];
    // Half of them turned the other way.
    given.push_back(f % 2 ? Quad{renumbered[q[0]], renumbered[q[3]], renumbered[q[2]], renumbered[q[1]]}
                          : Quad{renumbered[q[1]], renumbered[q[2]], renumbered[q[3]], renumbered[q[0]]});
  }
  std::shuffle(given.begin(), given.end(), random);
  const SW::internal::Structured_quad_grid along =
    SW::internal::structured_grid_of_quads(given, renumbered[node(0, 0)], renumbered[node(1, 0)]);
  SWEEP_CHECK(along.found() && along.columns == n && along.rows == rows);
  for(std::size_t k = 0; k <= rows; ++k)
    for(std::size_t i = 0; i <= n; ++i) SWEEP_CHECK(along.node(i, k) == renumbered[node(i, k)]);
  // From the far corner up its right edge: the grid transposed.
  const SW::internal::Structured_quad_grid up =
    SW::internal::structured_grid_of_quads(given, renumbered[node(n, 0)], renumbered[node(n, 1)]);
  SWEEP_CHECK(up.found() && up.columns == rows && up.rows == n && up.node(rows, n) == renumbered[node(0, rows)]);
  std::vector<Quad> missing = given;
  missing.erase(missing.begin() + 4);
  SWEEP_CHECK(!SW::internal::structured_grid_of_quads(missing, renumbered[node(0, 0)], renumbered[node(1, 0)]).found());
  // Not a corner: its edge (node(2, 0), node(2, 1)) is shared by two quads.
  SWEEP_CHECK(SW::internal::structured_grid_of_quads(given, renumbered[node(2, 0)], renumbered[node(2, 1)]).failure ==
              "no border edge at the corner");
  // A band closed on itself: the last column is the first.
  std::vector<Quad> band;
  for(std::size_t i = 0; i < n; ++i) band.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  SWEEP_CHECK(!SW::internal::structured_grid_of_quads(band, 0, 1).found());
}

// Boxes in arrays: a box meets meshed boxes on up to three faces round a corner; the first is
// its source cap and the others linking sides taken as the neighbours made them (rows = its
// layers). Random arrays of grid-triangulated boxes (imprinted by construction: shared faces have
// the same grid and diagonals), seeds fixed, in random input order: conformal, no node twice,
// cuboids, the volume kept.
Mesh grid_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::array<int, 3>& divisions);

// The distance between the two closest points (sorted by x, each compared with those within
// `at_most` of it in x): no two nodes of a conformal mesh are closer than its edges.
double closest_points_distance(std::vector<Point_3> points, double at_most)
{
  std::sort(points.begin(), points.end());
  double closest = at_most;
  for(std::size_t i = 0; i < points.size(); ++i)
    for(std::size_t j = i + 1; j < points.size() && points[j].x() - points[i].x() < closest; ++j)
      closest = std::min(closest, std::sqrt(CGAL::squared_distance(points[i], points[j])));
  return closest;
}

void test_given_linking_sides()
{
  {
    const std::vector<Mesh> square = assembly_parts("boxes_2x2", 4);
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(square, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    // Four boxes of 10 x 10 x 10: one grid of 20 x 20 x 10 intervals, each node once.
    SWEEP_CHECK(mesh.number_of_hexahedra() == 4000 && mesh.number_of_vertices() == 21 * 21 * 11);
    std::size_t given_sides = 0;
    for(const auto& i : report.interfaces) given_sides += i.role == "a linking side of part 4, given" ? 1 : 0;
    SWEEP_CHECK(given_sides == 1 && report.parts[3].layers == 10);
  }
  std::mt19937 random(20261218);
  std::size_t meshed = 0, with_three = 0, made_twice = 0;
  for(int trial = 0; trial < 12; ++trial)
  {
    std::array<std::vector<double>, 3> lines;
    std::array<std::vector<int>, 3> divisions;
    std::array<int, 3> count;
    for(int axis = 0; axis < 3; ++axis)
    {
      count[axis] = 1 + int(random() % 3);
      lines[axis] = {0.};
      for(int k = 0; k < count[axis]; ++k)
      {
        const double width = 0.3 + 0.9 * double(random() % 1000) / 1000.;
        lines[axis].push_back(lines[axis].back() + width);
        divisions[axis].push_back(1 + int(width * 4));
      }
    }
    if(count[0] * count[1] * count[2] < 4 || (count[0] == 1) + (count[1] == 1) + (count[2] == 1) > 1) continue;
    with_three += count[0] > 1 && count[1] > 1 && count[2] > 1 ? 1 : 0;
    std::vector<Mesh> parts;
    double volume = 0;
    for(int x = 0; x < count[0]; ++x)
      for(int y = 0; y < count[1]; ++y)
        for(int z = 0; z < count[2]; ++z)
        {
          parts.push_back(grid_box({lines[0][x], lines[1][y], lines[2][z]}, {lines[0][x + 1], lines[1][y + 1], lines[2][z + 1]},
                                   {divisions[0][x], divisions[1][y], divisions[2][z]}));
          volume += (lines[0][x + 1] - lines[0][x]) * (lines[1][y + 1] - lines[1][y]) * (lines[2][z + 1] - lines[2][z]);
        }
    std::shuffle(parts.begin(), parts.end(), random);
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    // Boxes diagonal to each other, meshed apart, each made the nodes of their common edge; the
    // box between them that took both meshes made them one (measured: 11 nodes in the 8 arrays).
    made_twice += report.nodes_made_twice;
    SWEEP_CHECK(closest_points_distance(mesh.points(), 1e-6) >= 1e-6 && mesh.number_of_blocks() == parts.size());
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    SWEEP_CHECK(quality.number_of_inverted == 0 && quality.min_scaled_jacobian > 0.999);
    SWEEP_CHECK(std::abs(enclosed_volume(mesh) / volume - 1) < 1e-9);
    ++meshed;
  }
  std::cout << "  " << meshed << " random block arrays meshed, " << with_three << " of them with boxes that meet three; "
            << made_twice << " nodes made twice taken as one" << std::endl;
  SWEEP_CHECK(meshed >= 6 && with_three >= 1 && made_twice > 0);
}

// Rings of parts that close on a part meeting meshed parts on both caps (a target cap given
// whole): the neighbour's quadrilaterals there must be the source cap's mesh swept round, and the
// last part takes their nodes as they are.
void test_closed_rings()
{
  // The torus' caps are round: annular bands, whose top nodes are the neighbour's evenly spaced
  // ones, the band's lean moved to the nearest of them.
  for(const auto& [name, parts_count, floor] : {std::make_tuple("mitred_frame", 4, 0.70), std::make_tuple("sectored_ring", 6, 0.99),
                                                std::make_tuple("torus_in_sectors", 4, 0.72)})
  {
    const std::vector<Mesh> parts = assembly_parts(name, std::size_t(parts_count));
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    SWEEP_CHECK(mesh.number_of_blocks() == parts.size() && report.interfaces.size() == parts.size());
    // Each part goes next to a meshed one: the mesh grows round the ring from part 1.
    SWEEP_CHECK(report.meshing_order.front() == 0);
    std::set<Point_3> distinct(mesh.points().begin(), mesh.points().end());
    SWEEP_CHECK(distinct.size() == mesh.number_of_vertices());
    // Every part carries part 1's cap mesh: its levels are (layers + 1) x N nodes, the shared
    // levels counted once, the ring closed (as many levels as layers).
    std::size_t levels = 0;
    for(const auto& part : report.parts)
    {
      SWEEP_CHECK(part.source_quads == report.parts[0].source_quads);
      levels += part.layers;
    }
    SWEEP_CHECK(mesh.number_of_vertices() % levels == 0);
    for(const auto& i : report.interfaces) SWEEP_CHECK(i.role == "cap of both" && i.quadrilaterals == report.parts[0].source_quads);
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    std::cout << "  " << name << ": " << mesh.number_of_hexahedra() << " hexahedra, min " << quality.min_scaled_jacobian << std::endl;
    SWEEP_CHECK(quality.number_of_inverted == 0 && quality.min_scaled_jacobian > floor); // measured 0.707, 0.998, 0.741
    double volume = 0;
    for(const Mesh& part : parts) volume += CGAL::Polygon_mesh_processing::volume(part);
    SWEEP_CHECK(std::abs(enclosed_volume(mesh) / volume - 1) < 0.01);
  }
}

// A box [lo, hi] whose faces are grids of `divisions` squares along each axis, each split in two.
Mesh grid_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::array<int, 3>& divisions)
{
  std::vector<std::array<double, 3>> points;
  std::map<std::array<int, 3>, std::size_t> index_of;
  std::vector<std::array<std::size_t, 3>> triangles;
  const auto point = [&](std::array<int, 3> g) {
    const auto found = index_of.find(g);
    if(found != index_of.end()) return found->second;
    std::array<double, 3> x;
    for(int k = 0; k < 3; ++k) x[k] = g[k] == divisions[k] ? hi[k] : lo[k] + (hi[k] - lo[k]) * g[k] / divisions[k];
    points.push_back(x);
    return index_of[g] = points.size() - 1;
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3; // (u, v, axis) is right-handed
      for(int i = 0; i < divisions[u]; ++i)
        for(int j = 0; j < divisions[v]; ++j)
        {
          std::array<std::size_t, 4> c;
          const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
          for(int k = 0; k < 4; ++k)
          {
            std::array<int, 3> g;
            g[axis] = side * divisions[axis];
            g[u] = i + corner[k][0];
            g[v] = j + corner[k][1];
            c[k] = point(g);
          }
          if(side == 1) triangles.insert(triangles.end(), {{c[0], c[1], c[2]}, {c[0], c[2], c[3]}});
          else triangles.insert(triangles.end(), {{c[0], c[2], c[1]}, {c[0], c[3], c[2]}});
        }
    }
  Mesh box;
  std::vector<Mesh::Vertex_index> vertex;
  for(const auto& x : points) vertex.push_back(box.add_vertex(Point_3(x[0], x[1], x[2])));
  for(const auto& t : triangles) box.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]);
  return box;
}

// Parts triangulated one by one that touch over a plane, imprinted (Imprint_parts.h): a box on a
// box, inside its top, on all of it, or overhanging it, each with grids of its own, turned and
// moved at random (the seeds are fixed). The shared triangles cover the overlap exactly, the
// parts keep their volumes, and the two that a sweep supports mesh conformally.
void test_imprinting()
{
  std::mt19937 random(2026);
  const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
  const auto grid = [&] { return std::array<int, 3>{int(random() % 7) + 3, int(random() % 7) + 3, int(random() % 7) + 3}; };
  const char* const kinds[] = {"inside the top", "the whole top", "overhanging"};
  double worst_area = 0, worst_volume = 0, worst_quality = 1;
  std::size_t meshed = 0;
  for(int trial = 0; trial < 18; ++trial)
  {
    const int kind = trial % 3;
    const double a = uniform(1, 2), b = uniform(1, 2), c = uniform(0.3, 1), h = uniform(0.3, 1);
    std::array<double, 3> lo{0, 0, c}, hi{a, b, c + h};
    if(kind == 0) { lo[0] = uniform(0.1, 0.4) * a; hi[0] = uniform(0.6, 0.9) * a; lo[1] = uniform(0.1, 0.4) * b; hi[1] = uniform(0.6, 0.9) * b; }
    if(kind == 2) { lo[0] = uniform(0.3, 0.6) * a; hi[0] = a + uniform(0.3, 0.8); }
    const double overlap = ((std::min)(hi[0], a) - lo[0]) * ((std::min)(hi[1], b) - lo[1]);
    std::vector<Mesh> parts{grid_box({0, 0, 0}, {a, b, c}, grid()), grid_box(lo, hi, grid())};
    // a random rotation (unit quaternion) and move
    Eigen::Quaterniond q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    q.normalize();
    const Eigen::Vector3d move(uniform(-3, 3), uniform(-3, 3), uniform(-3, 3));
    for(Mesh& part : parts)
      for(auto v : part.vertices())
      {
        const Eigen::Vector3d x = q * Eigen::Vector3d(part.point(v).x(), part.point(v).y(), part.point(v).z()) + move;
        part.point(v) = Point_3(x.x(), x.y(), x.z());
      }
    const std::vector<Mesh> apart = parts;
    std::vector<double> volumes;
    for(const Mesh& part : parts) volumes.push_back(CGAL::Polygon_mesh_processing::volume(part));
    const auto imprinted = SW::internal::imprint_parts(parts);
    SWEEP_CHECK(imprinted.size() == 1);
    const std::vector<SW::internal::Shared_surface> shared = SW::internal::find_shared_surfaces(parts);
    SWEEP_CHECK(shared.size() == 1);
    double area = 0;
    for(std::size_t f : shared.front().first_faces)
    {
      const auto h = parts[0].halfedge(Mesh::Face_index(f));
      area += std::sqrt(CGAL::to_double(CGAL::squared_area(parts[0].point(parts[0].source(h)), parts[0].point(parts[0].target(h)),
                                                           parts[0].point(parts[0].target(parts[0].next(h))))));
    }
    worst_area = (std::max)(worst_area, std::abs(area / overlap - 1));
    for(std::size_t p = 0; p < 2; ++p)
    {
      SWEEP_CHECK(CGAL::is_closed(parts[p]) && CGAL::is_valid_polygon_mesh(parts[p]));
      worst_volume = (std::max)(worst_volume, std::abs(CGAL::Polygon_mesh_processing::volume(parts[p]) / volumes[p] - 1));
    }
    if(kind == 2)
    {
      // The overlap is a whole face of neither box: not supported yet, and said so.
      SWEEP_CHECK_THROWS_WITH(CGAL::make_assembly_sweep_mesh_3(apart), "a whole face of neither");
      continue;
    }
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(apart, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    SWEEP_CHECK(report.interfaces.size() == 1 && report.interfaces.front().imprinted);
    SWEEP_CHECK(report.interfaces.front().role == (kind == 0 ? "cap imprinted on a cap" : "cap of both"));
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    SWEEP_CHECK(quality.number_of_inverted == 0);
    worst_quality = (std::min)(worst_quality, quality.min_scaled_jacobian);
    SWEEP_CHECK(std::abs(enclosed_volume(mesh) / (volumes[0] + volumes[1]) - 1) < 1e-6);
    ++meshed;
    (void)kinds;
  }
  std::cout << "  imprinting 18 random box pairs (" << kinds[0] << ", " << kinds[1] << ", " << kinds[2]
            << "): shared area off by at most " << worst_area << ", volumes by " << worst_volume << "; " << meshed
            << " meshed, minimum scaled Jacobian " << worst_quality << std::endl;
  SWEEP_CHECK(worst_area < 1e-9 && worst_volume < 1e-9 && meshed == 12);
  SWEEP_CHECK(worst_quality > 0.5);

  // The bundled stacked cylinders, each triangulated on its own (at sizes 0.8, 1 and 1.2 of the
  // imprinted ones): imprinted, then meshed as the imprinted ones are.
  {
    const std::vector<Mesh> parts = assembly_parts("stacked_cylinders_not_imprinted", 3);
    SW::Assembly_sweep_report report;
    const SW::Hexahedral_mesh_3<Point_3> mesh = CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::sweep_report(report));
    sweep_test::check_conformity(mesh);
    SWEEP_CHECK(report.interfaces.size() == 2 && report.interfaces[0].imprinted && report.interfaces[1].imprinted);
    SWEEP_CHECK((report.meshing_order == std::vector<std::size_t>{2, 1, 0}));
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh);
    std::cout << "  stacked cylinders, not imprinted: " << mesh.number_of_hexahedra() << " hexahedra, min "
              << quality.min_scaled_jacobian << std::endl;
    SWEEP_CHECK(quality.number_of_inverted == 0 && quality.min_scaled_jacobian > 0.6);
    double volume = 0;
    for(const Mesh& part : parts) volume += CGAL::Polygon_mesh_processing::volume(part);
    SWEEP_CHECK(std::abs(enclosed_volume(mesh) / volume - 1) < 0.01);
  }
}

// The highest z of a solid's vertices, and whether every vertex of a patch of it lies at height z.
double highest_z(const Mesh& solid)
{
  double top = -std::numeric_limits<double>::infinity();
  for(auto v : vertices(solid)) top = std::max(top, CGAL::to_double(solid.point(v).z()));
  return top;
}

template <class Topology>
bool patch_at_height(const Mesh& solid, const Topology& topology, std::size_t patch, double z)
{
  for(auto f : topology.patches.patches[patch].faces)
    for(auto v : vertices_around_face(halfedge(f, solid), solid))
      if(std::abs(CGAL::to_double(solid.point(v).z()) - z) > 1e-9) return false;
  return true;
}

// An extruded profile whose end edges are chamfered and four of its vertical edges filleted (the
// CAD family's case 120 in its CAD frame, data/cad_parts/chamfered_profile.off: ends at z = 0 and
// z = top). No sweep at sharp edges or with planar regions; with the side faces stacked along
// the sweep merged, its ends are the composite pass's first pair (20 chains). A pair of walls
// merges fewer (12) but has a wall parallel to a cap: before the pairs were ranked by such planes
// it came first, its hexahedra filled 6 % of the solid and the volume check walked to the ends.
// Named by `composite_caps`, a pair is merged alone and has no alternatives.
void test_composite_alternatives()
{
  const std::string file = "data/cad_parts/chamfered_profile.off";
  Mesh part;
  SW::read_solid(file, part);
  const double top = highest_z(part);
  const auto at_end = [&](double z) { return std::abs(z) <= 1e-9 || std::abs(z - top) <= 1e-9; };
  const auto is_end = [&](const auto& topology, std::size_t patch) {
    return patch_at_height(part, topology, patch, 0) || patch_at_height(part, topology, patch, top);
  };
  const auto first = SW::find_sweep_topology(part);
  std::cout << "chamfered profile: pass " << first.pass << ", " << first.composite_alternatives.size() << " alternatives"
            << std::endl;
  SWEEP_CHECK(first.pass == 2 && first.composite_caps);
  SWEEP_CHECK(is_end(first, first.source_patch) && is_end(first, first.target_patch));
  SWEEP_CHECK(first.composite_alternatives.size() <= 3);
  for(const auto& alternative : first.composite_alternatives) SWEEP_CHECK(alternative != *first.composite_caps);
  SW::Sweep_topology_options<Point_3> options;
  options.first_pass = 2;
  options.composite_caps = first.composite_caps;
  const auto named = SW::find_sweep_topology(part, options);
  SWEEP_CHECK(named.source_patch == first.source_patch && named.target_patch == first.target_patch);
  SWEEP_CHECK(named.composite_caps == first.composite_caps && named.composite_alternatives.empty());

  // Swept end to end; every cap node on an end.
  SW::Hexahedral_mesh_3<Point_3> mesh;
  const SW::Solid_sweep_report report = check_solid(file, 0.69, Choices(), &mesh); // measured 0.712
  SWEEP_CHECK(report.recognition_pass == 2);
  std::size_t cap_nodes_off_the_ends = 0;
  for(const auto& q : mesh.boundary_quads())
    if(q.tag == SW::Boundary_tag::SOURCE_CAP || q.tag == SW::Boundary_tag::TARGET_CAP)
      for(auto v : q.vertices) cap_nodes_off_the_ends += !at_end(CGAL::to_double(mesh.points()[v].z()));
  SWEEP_CHECK(cap_nodes_off_the_ends == 0);
}

// The composite pass ranks the pairs of caps by the planar side faces parallel to a planar cap
// before the chains merged: a nut whose top's outer edges are filleted
// (data/cad_parts/nut_filleted_top.off) is swept from its bottom to its top plane (5 chains
// merged), not to its top's fillet band with the top made a linking face (2 chains; its layers
// crossed the top level, min 0.073 after the optimization; now 0.590).
void test_planar_sides_parallel_to_a_cap()
{
  const std::string file = "data/cad_parts/nut_filleted_top.off";
  Mesh part;
  SW::read_solid(file, part);
  const double top = highest_z(part);
  const auto found = SW::find_sweep_topology(part);
  SWEEP_CHECK(found.pass == 2);
  const auto at = [&](std::size_t patch, double z) { return patch_at_height(part, found, patch, z); };
  const bool bottom_to_top = at(found.source_patch, 0) && at(found.target_patch, top);
  const bool top_to_bottom = at(found.source_patch, top) && at(found.target_patch, 0);
  SWEEP_CHECK(bottom_to_top || top_to_bottom);
  check_solid(file, 0.57);
}

// Whether all the vertices of the patch lie at `radius` from the z axis.
template <class Topology>
bool patch_at_radius(const Mesh& solid, const Topology& topology, std::size_t patch, double radius)
{
  for(auto f : topology.patches.patches[patch].faces)
    for(auto v : vertices_around_face(halfedge(f, solid), solid))
    {
      const Point_3& p = solid.point(v);
      if(std::abs(std::hypot(CGAL::to_double(p.x()), CGAL::to_double(p.y())) - radius) > 1e-6) return false;
    }
  return true;
}

// A curved cover (data/cad_parts/curved_cover.off: a quarter of a cylindrical shell of radii 1.5
// and 2 about the z axis, a radial hole, the edges of its outer face filleted): its outer cap is
// one face with its fillets and sides at sharp edges and is no plane, so no sweep is found before
// cylindrical regions are separated (pass 3); then it is swept through its thickness, between
// its two cylinders. Refused before with "caps 2 and 1 share an edge".
void test_cylindrical_caps()
{
  const std::string file = "data/cad_parts/curved_cover.off";
  Mesh part;
  SW::read_solid(file, part);
  const auto planar = SW::make_surface_patches(part, SW::default_sharp_edge_angle, SW::default_corner_angle, true);
  const auto cylindrical =
    SW::make_surface_patches(part, SW::default_sharp_edge_angle, SW::default_corner_angle, true, {}, true);
  SWEEP_CHECK(cylindrical.cylindrical_regions_separated && !planar.cylindrical_regions_separated);
  SWEEP_CHECK(cylindrical.patches.size() > planar.patches.size());
  const auto found = SW::find_sweep_topology(part);
  SWEEP_CHECK(found.pass == 3);
  SWEEP_CHECK(found.patches.cylindrical_regions_separated);
  const auto at = [&](std::size_t patch, double r) { return patch_at_radius(part, found, patch, r); };
  SWEEP_CHECK((at(found.source_patch, 2.0) && at(found.target_patch, 1.5)) ||
              (at(found.source_patch, 1.5) && at(found.target_patch, 2.0)));
  std::cout << file << ": " << found.description << std::endl;
  const SW::Solid_sweep_report report = check_solid(file, 0.22); // measured 0.2396
  SWEEP_CHECK(report.recognition_pass == 3);
}

// Levels spaced by height (Linking_side::height_direction): a hexagonal nut whose bore edges are
// filleted (data/cad_parts/hex_nut_filleted.off) is swept between its planar ends; by arc length
// its bore's columns crowd their last levels into the fillets (layers' minimum 0.360, 0.520 after
// the optimization), by height they keep level with the caps' inner nodes (0.411; 0.567). A
// bearing ring with filleted edges has better layers by height too (0.326 against 0.253) but
// loses 1.2 % more of its volume so, and keeps its levels by arc length. Layers that are good by
// arc length are kept as they are (the toothed prism).
void test_levels_by_height()
{
  const SW::Solid_sweep_report nut = check_solid("data/cad_parts/hex_nut_filleted.off", 0.55);
  SWEEP_CHECK(nut.levels_by_height);
  Mesh ring;
  SW::read_solid("data/cad_parts/bearing_ring.off", ring);
  SW::Solid_sweep_report ring_report;
  const SW::Quality_summary ring_quality = SW::compute_quality_summary(sweep(ring, Choices(), ring_report));
  std::cout << "bearing ring: min " << ring_quality.min_scaled_jacobian << std::endl;
  SWEEP_CHECK(!ring_report.levels_by_height && ring_quality.number_of_inverted == 0);
  SWEEP_CHECK(!check_solid("toothed_prism.off", 0.68).levels_by_height);
}

int main()
{
  test_entry_parameters();
  test_assemblies();
  test_quad_mesh_isomorphism();
  test_structured_quad_grid();
  test_given_linking_sides();
  test_closed_rings();
  test_imprinting();
  test_composite_alternatives();
  test_planar_sides_parallel_to_a_cap();
  test_cylindrical_caps();
  test_levels_by_height();
  // The solid issue asks for >= 0.2 everywhere and >= 0.5 on the disc and the loft; the floors
  // below are the measured minima less about 0.02, so that a change that makes a solid worse
  // fails here (measured: 0.807, 0.706, 1, 0.734, 0.729, 0.724, 0.687). The tilted tube and the
  // bent block get a finer default size since issue 11 (their holes' chords; 8762 and 7236
  // hexahedra instead of 3240 and 2628): the tube's minimum went from 0.764 to 0.724, the
  // block's from 0.652 to 0.687.
  check_solid("extruded_disc.off", 0.78);
  check_solid("toothed_prism.off", 0.68);
  // A prism's faces are mappable: no annular band to pair, so no band correspondence.
  SWEEP_CHECK(check_solid("l_shaped_prism.off", 0.98).band_correspondence.empty());
  check_solid("curved_cap_cylinder.off", 0.70);
  // The loft's band is paired by the caps' affine fit, and its mesh is good: no retry.
  SWEEP_CHECK(check_solid("twisted_elliptic_loft.off", 0.71).band_correspondence == "affine caps");
  check_solid("tilted_tube.off", 0.70);
  // A thin-walled tube (wall 0.05): at sizes of 1 to 4 walls both loops get as many nodes and
  // the cap one row of quadrilaterals (measured: min 0.996 and 0.993; before, 129 and 248 quads
  // in squeezed rows, 0.42 and 0.16); at the default size (0.034) two rows, 0.772.
  check_solid("thin_tube.off", 0.75);
  for(const auto& [size, quads, floor] : {std::make_tuple(0.1, 62, 0.99), std::make_tuple(0.2, 32, 0.99)})
  {
    Choices sized;
    sized.element_size = size;
    SWEEP_CHECK(check_solid("thin_tube.off", floor, sized).source_quads == std::size_t(quads));
  }
  // Since the local frame (issue 15) the block measures 0.631; moved by 1e-12 to 1e-9 of its size
  // its minimum moves by up to 0.031 (benchmark/Sweep_mesher_3/perturbation_sensitivity.py): the
  // cap mesher's discrete choices, not the frame. The floor is the lowest of those less 0.02.
  check_solid("bent_block_two_holes.off", 0.58);

  // Size control: the unit cube (the inward box, reoriented) with small elements at one corner of
  // its source cap, as in the paper's example 7. Uniform size 0.125: a structured 8 x 8 x 8 grid.
  {
    Choices options;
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
    Choices options;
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
    SWEEP_CHECK_THROWS_WITH(sweep(lobed, options, refused), "outside the target cap");

    // Example 4 finer than the paper's size: the levels (ellipses turning into a circle) are not
    // affine images of the caps, and without the loop misfit correction the layers cross the wall
    // (measured: 5 inverted hexahedra, with the band paired by the caps' affine fit as the paper
    // does); with it none (measured min 0.598). Without the correction but with the default
    // pairing, the poor mesh makes the sweep try the band paired closest in space, whose mesh
    // has no inverted hexahedron and is kept.
    Choices fine;
    fine.element_size = 0.111;
    // Measured 0.598 before closed bands were meshed two ways (Linking_side_mesh.h), 0.561 since:
    // its band's grid with the top's turn shared alone has the larger worst corner, and worse hexahedra.
    check_solid(paper + "rotating_ellipses.off", 0.54, fine);
    fine.loop_misfit_correction = false;
    fine.optimization = SW::Mesh_optimization::NEVER; // the layers as eq. (28) makes them
    Mesh ellipses;
    SW::read_solid(paper + "rotating_ellipses.off", ellipses);
    // Unless a cap is named, a poor mesh makes the solid be swept the other way round too: with
    // the band paired by the caps' affine fit, the larger cap as the source gives inverted
    // hexahedra (measured: 20) and the other way none (min 0.458).
    fine.band_correspondence = SW::Band_correspondence::AFFINE_CAPS;
    SW::Solid_sweep_report swapped_report;
    const SW::Quality_summary swapped = SW::compute_quality_summary(sweep(ellipses, fine, swapped_report));
    std::cout << "  without the loop misfit correction, affine pairing, either direction: " << swapped.number_of_inverted
              << " inverted, min " << swapped.min_scaled_jacobian << (swapped_report.caps_swapped ? ", caps swapped" : "") << std::endl;
    SWEEP_CHECK(swapped_report.caps_swapped);
    SWEEP_CHECK(swapped.number_of_inverted == 0);
    // The pairing retry alone: the source named (the larger cap, the default source).
    SWEEP_CHECK(swapped_report.target_face != swapped_report.source_face);
    Point_3 source_centroid = CGAL::ORIGIN;
    {
      double x = 0, y = 0, z = 0;
      std::size_t n = 0;
      std::size_t t = 0;
      for(auto f : faces(ellipses))
      {
        if(swapped_report.face_of_triangle[t++] != swapped_report.target_face) continue; // the swapped run's target
        for(auto v : vertices_around_face(halfedge(f, ellipses), ellipses))
        {
          x += ellipses.point(v).x(); y += ellipses.point(v).y(); z += ellipses.point(v).z();
          ++n;
        }
      }
      SWEEP_CHECK(n > 0);
      source_centroid = Point_3(x / double(n), y / double(n), z / double(n));
    }
    fine.source_near = source_centroid;
    fine.band_correspondence = SW::Band_correspondence::BETTER_OF_BOTH;
    SW::Solid_sweep_report retried_report;
    const SW::Quality_summary retried = SW::compute_quality_summary(sweep(ellipses, fine, retried_report));
    std::cout << "  without the loop misfit correction, better of both pairings: " << retried.number_of_inverted
              << " inverted, min " << retried.min_scaled_jacobian << ", " << retried_report.band_correspondence << std::endl;
    SWEEP_CHECK(retried.number_of_inverted == 0);
    SWEEP_CHECK(retried_report.band_correspondence == "closest in space");
    fine.band_correspondence = SW::Band_correspondence::AFFINE_CAPS;
    SW::Solid_sweep_report plain_report;
    const SW::Quality_summary plain = SW::compute_quality_summary(sweep(ellipses, fine, plain_report));
    std::cout << "  without the loop misfit correction: " << plain.number_of_inverted << " inverted (source face "
              << plain_report.source_face << "; swapped: " << swapped_report.source_face << ")" << std::endl;
    SWEEP_CHECK(plain_report.source_face == swapped_report.target_face);
    SWEEP_CHECK(plain.number_of_inverted > 0);
    SWEEP_CHECK(plain_report.band_correspondence == "affine caps");
    SWEEP_CHECK(!plain_report.caps_swapped && !retried_report.caps_swapped);
  }

  // A solid that is not sweepable is refused with the reason.
  Mesh sphere;
  SW::read_solid("data/solids/sphere.off", sphere);
  Choices options;
  SW::Solid_sweep_report report;
  SWEEP_CHECK_THROWS_WITH(sweep(sphere, options, report), "no pair of opposite faces is joined by mappable linking sides");
  return sweep_test::finish("test_solid_sweep");
}
