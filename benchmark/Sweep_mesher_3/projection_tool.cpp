// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The C++ side of compare_projection_with_aabb.py: the target cap step of a sweep by the paper's
// least-squares parametric projection (section 2.2, eq. 14-15) and by the classical orthogonal
// projection (3D least-squares affine placement, eq. 24-26, then the closest point of the
// triangulated target cap found with CGAL::AABB_tree).
//
//   projection_tool SOLID [--size h] [--layers m] [--size-at x,y,z,h]... [--size-grading g]
//                         [--sharp-angle a] [--source-near x,y,z] [--target-near x,y,z]
//                         [--min-time s] [--samples k]
//
// The solid is swept by make_sweep_mesh_3() with these options; its source cap nodes (layer 0), cap
// quads and target boundary nodes (layer m) are the input of both methods. The caps are
// parameterized again exactly as make_sweep_mesh_3() does (same topology, same options), and the
// parameters of the source nodes and of the target boundary nodes are recovered by inverting
// the piecewise-linear parameterizations (closest point in 3D, barycentric interpolation of the
// uv corners); the paper's result recomputed from them is checked against the sweep's own
// target layer. A third variant, the paper's method with the uv triangle found by an AABB
// closest-point query (as point() did before its bucket grid), shows where the speed comes from.
// Each method is timed as the best of `samples` batches of at least `min-time` seconds each.
// Prints one JSON line.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/make_sweep_mesh_3.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Level_affine_map_3.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Sweep_topology.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_projection.h>
#include <CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Face_index Face_index;
typedef CGAL::Sweep_3::Triangle_patch_surface_3<Point_3> Patch_surface;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
namespace SW = CGAL::Sweep_3;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

// The sweep's choices (0 size and layers: make_sweep_mesh_3()'s defaults).
struct Sweep_choices
{
  double element_size = 0;
  std::size_t layers = 0;
  std::vector<SW::Local_element_size<Point_3>> local_sizes;
  double size_grading = 0.25;
  double sharp_edge_angle = SW::default_sharp_edge_angle;
  std::optional<Point_3> source_near, target_near;
};

struct Options
{
  std::string input;
  Sweep_choices sweep;
  double min_time = 0.2;
  int samples = 5;
};

double parse_number(const std::string& option, const std::string& text)
{
  std::size_t used = 0;
  double value = 0;
  try { value = std::stod(text, &used); }
  catch(const std::exception&) { used = 0; }
  if(used != text.size() || !std::isfinite(value)) throw std::invalid_argument(option + " expects a number, not '" + text + "'");
  return value;
}

std::vector<double> parse_list(const std::string& option, const std::string& text, std::size_t size)
{
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while(std::getline(in, item, ',')) values.push_back(parse_number(option, item));
  if(values.size() != size) throw std::invalid_argument(option + ": wrong number of values in '" + text + "'");
  return values;
}

// The subset of sweep_mesh's options that changes the sweep.
Options parse_arguments(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if(arg == "--size") o.sweep.element_size = parse_number(arg, value());
    else if(arg == "--layers") o.sweep.layers = std::size_t(parse_number(arg, value()));
    else if(arg == "--size-at")
    {
      const std::vector<double> v = parse_list(arg, value(), 4);
      o.sweep.local_sizes.push_back({Point_3(v[0], v[1], v[2]), v[3]});
    }
    else if(arg == "--size-grading") o.sweep.size_grading = parse_number(arg, value());
    else if(arg == "--sharp-angle") o.sweep.sharp_edge_angle = parse_number(arg, value());
    else if(arg == "--source-near") { const auto v = parse_list(arg, value(), 3); o.sweep.source_near = Point_3(v[0], v[1], v[2]); }
    else if(arg == "--target-near") { const auto v = parse_list(arg, value(), 3); o.sweep.target_near = Point_3(v[0], v[1], v[2]); }
    else if(arg == "--min-time") o.min_time = parse_number(arg, value());
    else if(arg == "--samples") o.samples = std::max(1, int(parse_number(arg, value())));
    else if(arg == "--quiet") {}
    else if(!arg.empty() && arg[0] == '-') throw std::invalid_argument("unknown option " + arg);
    else if(o.input.empty()) o.input = arg;
    else throw std::invalid_argument("more than one input");
  }
  if(o.input.empty()) throw std::invalid_argument("no input file");
  return o;
}

typedef std::chrono::steady_clock Clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Best time of one call of each of `methods`: each is calibrated to batches of at least
// `min_time` seconds, then the batches of all methods run in turn, `samples` rounds in all
// (interleaved, so that a change of load on the shared machine hits every method alike), and
// the best batch of each is kept.
std::vector<double> best_seconds_per_call(const std::vector<std::function<void()>>& methods, double min_time, int samples)
{
  std::vector<std::size_t> calls(methods.size(), 1);
  std::vector<double> best(methods.size(), HUGE_VAL);
  const auto batch = [&](std::size_t m) {
    const auto start = Clock::now();
    for(std::size_t i = 0; i < calls[m]; ++i) methods[m]();
    const double t = seconds_since(start);
    best[m] = std::min(best[m], t / double(calls[m]));
    return t;
  };
  for(std::size_t m = 0; m < methods.size(); ++m)
    for(double t = batch(m); t < min_time; t = batch(m))
      calls[m] = t > 0 ? std::max(2 * calls[m], std::size_t(std::ceil(1.2 * min_time / t * double(calls[m])))) : 2 * calls[m];
  for(int s = 1; s < samples; ++s)
    for(std::size_t m = 0; m < methods.size(); ++m) batch(m);
  return best;
}

Eigen::Vector3d to_eigen(const Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
Point_3 to_point(const Eigen::Vector3d& p) { return Point_3(p[0], p[1], p[2]); }

// The parameter of a point of the patch: the piecewise-linear parameterization inverted at the
// closest point of its triangles (exact up to rounding for points of the patch).
Eigen::Vector2d uv_of_point(const Patch_surface& surface, const Tree& tree, const Point_3& p)
{
  const Mesh& mesh = surface.patch_mesh();
  const auto location = PMP::locate_with_AABB_tree(p, tree, mesh);
  const auto h = mesh.halfedge(location.first); // the vertex order of PMP's barycentric coordinates
  const std::array<Mesh::Vertex_index, 3> v = {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))};
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  for(int i = 0; i < 3; ++i)
  {
    const Point_2 c = surface.uv_of_copy(v[i]);
    uv += location.second[i] * Eigen::Vector2d(c.x(), c.y());
  }
  return uv;
}

struct Quality
{
  double min = 1, mean = 0;
  std::size_t folded = 0;
};

Quality quad_quality(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<std::size_t, 4>>& quads)
{
  Quality q;
  double sum = 0;
  for(const auto& quad : quads)
  {
    std::array<Point_3, 4> corners;
    for(int i = 0; i < 4; ++i) corners[i] = to_point(points[quad[i]]);
    const double j = SW::quadrilateral_scaled_jacobian(corners);
    q.min = std::min(q.min, j);
    sum += j;
    if(j <= 0) ++q.folded;
  }
  q.mean = quads.empty() ? 0 : sum / double(quads.size());
  return q;
}

// phi_T as Triangle_patch_surface_3::point() computed it before its bucket grid (commit
// 75d3846): the uv triangle found by a closest-point query in an AABB tree of the uv triangles,
// the same kind of query as the classical method's, to show where the paper's speed comes from.
class Uv_aabb_locator
{
public:
  explicit Uv_aabb_locator(const Patch_surface& surface) : surface_(surface), uv_mesh_(surface.patch_mesh())
  {
    for(Mesh::Vertex_index v : vertices(uv_mesh_))
    {
      const Point_2 c = surface.uv_of_copy(v);
      uv_mesh_.point(v) = Point_3(c.x(), c.y(), 0);
    }
    tree_.rebuild(faces(uv_mesh_).first, faces(uv_mesh_).second, uv_mesh_);
    tree_.accelerate_distance_queries();
  }

  std::optional<Eigen::Vector3d> point_if_in_domain(const Eigen::Vector2d& uv) const
  {
    const Point_3 query(uv[0], uv[1], 0);
    const auto location = PMP::locate_with_AABB_tree(query, tree_, uv_mesh_);
    if(!(std::sqrt(CGAL::squared_distance(PMP::construct_point(location, uv_mesh_), query)) <= 0.02))
      return std::nullopt; // the sweep's tolerance for the target cap
    return to_eigen(PMP::construct_point(location, surface_.patch_mesh())); // same face indices
  }

private:
  Patch_surface surface_;
  Mesh uv_mesh_;
  Tree tree_;
};

std::string json_string(const std::string& s)
{
  std::ostringstream out;
  out << '"';
  for(char c : s)
  {
    if(c == '"' || c == '\\') out << '\\' << c;
    else if(static_cast<unsigned char>(c) < 0x20) out << ' ';
    else out << c;
  }
  out << '"';
  return out.str();
}

int run(const Options& o)
{
  Mesh solid;
  SW::read_solid(o.input, solid);
  SW::Solid_sweep_report report;
  const Sweep_choices& c = o.sweep;
  const SW::Hexahedral_mesh_3<Point_3> hexahedra = CGAL::make_sweep_mesh_3(
    solid, CGAL::parameters::element_size(c.element_size).number_of_layers(c.layers).local_element_sizes(c.local_sizes)
             .size_grading(c.size_grading).sharp_edge_angle(c.sharp_edge_angle).source_near(c.source_near)
             .target_near(c.target_near).validate_input(false).sweep_report(report));
  const std::size_t m = report.layers, N = hexahedra.number_of_vertices() / (m + 1);
  if(N * (m + 1) != hexahedra.number_of_vertices()) throw std::runtime_error("the hexahedral mesh is not (m + 1) layers of nodes");

  // The caps' quads in source node numbers (target cap nodes are i + m N), and the cap border.
  std::vector<std::array<std::size_t, 4>> source_quads, target_quads;
  for(const auto& q : hexahedra.boundary_quads())
  {
    std::array<std::size_t, 4> quad = q.vertices;
    if(q.tag == SW::Boundary_tag::SOURCE_CAP) source_quads.push_back(quad);
    else if(q.tag == SW::Boundary_tag::TARGET_CAP)
    {
      for(auto& v : quad) v -= m * N;
      target_quads.push_back(quad);
    }
  }
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  for(const auto& quad : source_quads)
    for(int i = 0; i < 4; ++i) ++edges[{quad[i], quad[(i + 1) % 4]}];
  std::map<std::size_t, std::size_t> next;
  for(const auto& e : edges)
    if(!edges.count({e.first.second, e.first.first})) next[e.first.first] = e.first.second;
  std::vector<std::vector<std::size_t>> boundary_loops;
  std::vector<bool> on_boundary(N, false);
  for(const auto& n : next)
  {
    if(on_boundary[n.first]) continue;
    boundary_loops.emplace_back();
    for(std::size_t v = n.first; !on_boundary[v]; v = next.at(v))
    {
      on_boundary[v] = true;
      boundary_loops.back().push_back(v);
    }
  }
  std::vector<std::size_t> interior, boundary;
  for(std::size_t i = 0; i < N; ++i) (on_boundary[i] ? boundary : interior).push_back(i);

  std::vector<Eigen::Vector3d> source_points(N), sweep_target_points(N);
  for(std::size_t i = 0; i < N; ++i)
  {
    source_points[i] = to_eigen(hexahedra.point(i));
    sweep_target_points[i] = to_eigen(hexahedra.point(m * N + i));
  }

  // The caps as make_sweep_mesh_3() parameterizes them.
  SW::Sweep_topology_options<Point_3> topology_options;
  topology_options.sharp_edge_angle = o.sweep.sharp_edge_angle;
  topology_options.source_near = o.sweep.source_near;
  topology_options.target_near = o.sweep.target_near;
  const auto topology = SW::find_sweep_topology(solid, topology_options);
  const auto faces_of = [&](std::size_t patch) {
    return std::vector<Face_index>(topology.patches.patches[patch].faces.begin(), topology.patches.patches[patch].faces.end());
  };
  const std::vector<Face_index> source_faces = faces_of(topology.source_patch), target_faces = faces_of(topology.target_patch);
  SW::Triangle_patch_parameterization_options target_options;
  target_options.patch_name = "target cap";
  target_options.outside_tolerance = 0.02;
  const Patch_surface source_cap = SW::parameterize_cap_patch(solid, source_faces);

  // One-off setup of (a): the target cap's parameterization, with the first point() query that
  // builds its uv tree's search structure.
  std::optional<Patch_surface> target_cap;
  double paper_setup = HUGE_VAL;
  for(int s = 0; s < 3; ++s)
  {
    const auto start = Clock::now();
    target_cap.emplace(SW::parameterize_cap_patch(solid, target_faces, target_options));
    target_cap->point_if_in_domain(Point_2(0, 0)); // (0, 0) may be in a hole: the query is made all the same
    paper_setup = std::min(paper_setup, seconds_since(start));
  }

  // One-off setup of (b): the AABB tree of the target cap's triangles (3D), with its search
  // structure for distance queries.
  const Mesh& target_mesh = target_cap->patch_mesh();
  std::optional<Tree> target_tree;
  double classical_setup = HUGE_VAL;
  for(int s = 0; s < 3; ++s)
  {
    const auto start = Clock::now();
    target_tree.emplace(faces(target_mesh).first, faces(target_mesh).second, target_mesh);
    target_tree->accelerate_distance_queries();
    classical_setup = std::min(classical_setup, seconds_since(start));
  }

  // The inputs of both methods.
  const Mesh& source_mesh = source_cap.patch_mesh();
  Tree source_tree(faces(source_mesh).first, faces(source_mesh).second, source_mesh);
  source_tree.accelerate_distance_queries();
  SW::Cap_quad_mesh cap;
  cap.points = source_points;
  cap.quads = source_quads;
  cap.boundary_loops = boundary_loops;
  for(std::size_t i = 0; i < N; ++i) cap.uv.push_back(uv_of_point(source_cap, source_tree, hexahedra.point(i)));
  std::vector<std::vector<Eigen::Vector2d>> target_loops_uv;
  std::vector<Eigen::Vector2d> source_boundary_uv, target_boundary_uv;
  std::vector<Eigen::Vector3d> source_boundary_points, target_boundary_points;
  for(const auto& loop : boundary_loops)
  {
    target_loops_uv.emplace_back();
    for(std::size_t i : loop)
    {
      target_loops_uv.back().push_back(uv_of_point(*target_cap, *target_tree, hexahedra.point(m * N + i)));
      source_boundary_uv.push_back(cap.uv[i]);
      target_boundary_uv.push_back(target_loops_uv.back().back());
      source_boundary_points.push_back(source_points[i]);
      target_boundary_points.push_back(sweep_target_points[i]);
    }
  }
  std::vector<Eigen::Vector2d> interior_uv;
  std::vector<Eigen::Vector3d> interior_points;
  for(std::size_t i : interior) { interior_uv.push_back(cap.uv[i]); interior_points.push_back(source_points[i]); }

  // (a) The paper: psi_0 fitted on the boundary parameters (eq. 4-14), then phi_T(psi_0(u)) for
  // every interior node (eq. 15).
  // A node whose parameter falls outside the target's domain (beyond its tolerance) is counted
  // and keeps the sweep's point: the package then smooths the target parameters, not timed here.
  std::vector<Eigen::Vector3d> paper_interior(interior.size());
  std::size_t outside_nodes = 0;
  const auto paper = [&]() {
    const SW::Parametric_affine_map_2 psi = SW::fit_parametric_affine_map(source_boundary_uv, target_boundary_uv);
    outside_nodes = 0;
    for(std::size_t k = 0; k < interior_uv.size(); ++k)
    {
      const Eigen::Vector2d uv = psi(interior_uv[k]);
      const std::optional<Point_3> p = target_cap->point_if_in_domain(Point_2(uv[0], uv[1]));
      if(p) paper_interior[k] = to_eigen(*p);
      else { paper_interior[k] = sweep_target_points[interior[k]]; ++outside_nodes; }
    }
  };
  // The same with the former uv locator (its AABB tree is that variant's extra one-off cost).
  double uv_tree_setup = HUGE_VAL;
  std::optional<Uv_aabb_locator> uv_tree;
  for(int s = 0; s < 3; ++s)
  {
    const auto start = Clock::now();
    uv_tree.emplace(*target_cap);
    uv_tree_setup = std::min(uv_tree_setup, seconds_since(start));
  }
  std::vector<Eigen::Vector3d> uv_tree_interior(interior.size());
  const auto paper_uv_tree = [&]() {
    const SW::Parametric_affine_map_2 psi = SW::fit_parametric_affine_map(source_boundary_uv, target_boundary_uv);
    for(std::size_t k = 0; k < interior_uv.size(); ++k)
    {
      const std::optional<Eigen::Vector3d> p = uv_tree->point_if_in_domain(psi(interior_uv[k]));
      uv_tree_interior[k] = p ? *p : sweep_target_points[interior[k]];
    }
  };
  // The same as the package ships it: project_onto_target_cap() also lifts the boundary
  // parameters, so it evaluates phi_T at every node.
  SW::Target_cap_nodes shipped;
  const auto paper_shipped = [&]() {
    const SW::Parametric_affine_map_2 psi = SW::fit_parametric_affine_map(source_boundary_uv, target_boundary_uv);
    shipped = SW::project_onto_target_cap(cap, target_loops_uv, psi, *target_cap, K());
  };
  // (b) Classical: the 3D least-squares affine map of the loops (eq. 24-26), then the closest
  // point of the target cap. As in the inner layers, a singular fit (caps in one plane, as the
  // spring's) falls back to the least-squares similarity of the loops.
  std::vector<Eigen::Vector3d> classical_interior(interior.size());
  bool similarity_placement = false;
  const auto classical = [&]() {
    Eigen::Matrix3d L;
    Eigen::Vector3d b;
    const SW::Level_affine_map_3 A = SW::internal::fit_level_affine_map_unchecked(
      source_boundary_points, target_boundary_points, SW::default_min_reciprocal_condition);
    similarity_placement = !(A.reciprocal_condition >= SW::default_min_reciprocal_condition) || !std::isfinite(A.rms_residual);
    if(!similarity_placement) { L = A.linear_part; b = A.translation(); }
    else
    {
      const SW::Level_linear_map_3 S = SW::fit_level_similarity_map(source_boundary_points, target_boundary_points);
      if(!S.valid) throw std::runtime_error("classical method: neither the affine map nor a similarity fits the cap loops");
      L = S.linear_part;
      b = S.translation;
    }
    for(std::size_t k = 0; k < interior_points.size(); ++k)
      classical_interior[k] = to_eigen(target_tree->closest_point(to_point(L * interior_points[k] + b)));
  };

  paper(); // counts the nodes outside: project_onto_target_cap() refuses them
  std::vector<std::function<void()>> methods = {paper, paper_uv_tree, classical};
  if(outside_nodes == 0) methods.push_back(paper_shipped);
  else shipped.points = sweep_target_points;
  const std::vector<double> times = best_seconds_per_call(methods, o.min_time, o.samples);
  const double paper_time = times[0], uv_tree_time = times[1], classical_time = times[2];
  const double shipped_time = outside_nodes == 0 ? times[3] : HUGE_VAL;

  // Results: boundary nodes are the sweep's target boundary in both methods.
  std::vector<Eigen::Vector3d> paper_points = sweep_target_points, classical_points = sweep_target_points;
  for(std::size_t k = 0; k < interior.size(); ++k)
  {
    paper_points[interior[k]] = paper_interior[k];
    classical_points[interior[k]] = classical_interior[k];
  }
  Eigen::Vector3d lo = sweep_target_points.front(), hi = lo;
  for(const auto& p : sweep_target_points) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double cap_size = (hi - lo).norm();
  double reproduction = 0, shipped_reproduction = 0, between = 0, paper_distance = 0, classical_distance = 0;
  double uv_tree_difference = 0;
  std::vector<std::size_t> interior_index(N, 0);
  for(std::size_t k = 0; k < interior.size(); ++k) interior_index[interior[k]] = k;
  for(std::size_t i = 0; i < N; ++i)
  {
    reproduction = std::max(reproduction, (paper_points[i] - sweep_target_points[i]).norm());
    shipped_reproduction = std::max(shipped_reproduction, (shipped.points[i] - sweep_target_points[i]).norm());
    between = std::max(between, (paper_points[i] - classical_points[i]).norm());
    if(!on_boundary[i]) uv_tree_difference = std::max(uv_tree_difference, (paper_points[i] - uv_tree_interior[interior_index[i]]).norm());
    paper_distance = std::max(paper_distance, std::sqrt(target_tree->squared_distance(to_point(paper_points[i]))));
    classical_distance = std::max(classical_distance, std::sqrt(target_tree->squared_distance(to_point(classical_points[i]))));
  }
  const Quality source_quality = quad_quality(source_points, source_quads);
  const Quality paper_quality = quad_quality(paper_points, target_quads);
  const Quality classical_quality = quad_quality(classical_points, target_quads);
  const Quality sweep_quality = quad_quality(sweep_target_points, target_quads); // the package's own target cap

  const double ni = double(std::max<std::size_t>(1, interior.size()));
  const auto ns = [ni](double seconds) { return 1e9 * seconds / ni; };
  std::ostringstream out;
  out << std::setprecision(6);
  out << "{\"input\": " << json_string(o.input) << ", \"element_size\": " << report.element_size << ", \"layers\": " << m
      << ", \"nodes\": " << N << ", \"interior_nodes\": " << interior.size() << ", \"boundary_nodes\": " << boundary.size()
      << ", \"quads\": " << target_quads.size() << ", \"target_triangles\": " << target_mesh.number_of_faces()
      << ", \"target_parameterizer\": " << int(target_cap->parameterizer_used()) << ", \"cap_size\": " << cap_size
      << ", \"paper\": {\"setup_s\": " << paper_setup << ", \"run_s\": " << paper_time << ", \"ns_per_node\": " << ns(paper_time)
      << ", \"ns_per_node_with_setup\": " << ns(paper_time + paper_setup) << ", \"shipped_run_s\": " << (outside_nodes == 0 ? shipped_time : -1.)
      << ", \"shipped_ns_per_node\": " << (outside_nodes == 0 ? ns(shipped_time) : -1.)
      << ", \"outside_nodes\": " << outside_nodes << ", \"uv_tree_setup_s\": " << uv_tree_setup
      << ", \"uv_tree_ns_per_node\": " << ns(uv_tree_time) << ", \"uv_tree_ns_per_node_with_setup\": " << ns(uv_tree_time + paper_setup + uv_tree_setup)
      << ", \"uv_tree_difference_rel\": " << uv_tree_difference / cap_size << ", \"min_sj\": " << paper_quality.min
      << ", \"mean_sj\": " << paper_quality.mean << ", \"folded\": " << paper_quality.folded
      << ", \"max_distance_rel\": " << paper_distance / cap_size << "}"
      << ", \"classical\": {\"setup_s\": " << classical_setup << ", \"run_s\": " << classical_time
      << ", \"ns_per_node\": " << ns(classical_time) << ", \"ns_per_node_with_setup\": " << ns(classical_time + classical_setup)
      << ", \"min_sj\": " << classical_quality.min << ", \"mean_sj\": " << classical_quality.mean
      << ", \"folded\": " << classical_quality.folded << ", \"max_distance_rel\": " << classical_distance / cap_size
      << ", \"placement\": \"" << (similarity_placement ? "similarity" : "affine") << "\"}"
      << ", \"sweep_min_sj\": " << sweep_quality.min << ", \"sweep_mean_sj\": " << sweep_quality.mean
      << ", \"sweep_folded\": " << sweep_quality.folded << ", \"source_min_sj\": " << source_quality.min << ", \"source_mean_sj\": " << source_quality.mean
      << ", \"max_between_rel\": " << between / cap_size << ", \"reproduction_rel\": " << reproduction / cap_size
      << ", \"shipped_reproduction_rel\": " << shipped_reproduction / cap_size << "}";
  std::cout << out.str() << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    return run(parse_arguments(argc, argv));
  }
  catch(const std::invalid_argument& e)
  {
    std::cerr << "projection_tool: " << e.what()
              << "\nusage: projection_tool SOLID [--size h] [--layers m] [--size-at x,y,z,h]... [--size-grading g] "
                 "[--sharp-angle a] [--source-near x,y,z] [--target-near x,y,z] [--min-time s] [--samples k]\n";
    return 2;
  }
  catch(const std::exception& e)
  {
    std::cerr << "projection_tool: " << e.what() << "\n";
    return 1;
  }
}
