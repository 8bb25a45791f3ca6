// Finding the sweep of closed triangle meshes built here: patches, loops, logical sides, the
// choice of the caps among several pairs, caps named by points, and the refusals with messages.
#undef NDEBUG
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Sweep_topology.h>

#include "sweep_test_checks.h"

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Halfedge_index Halfedge;
typedef CGAL::Sweep_3::Sweep_topology<Mesh> Topology;
typedef CGAL::Sweep_3::Sweep_topology_options<Point> Options;
typedef std::vector<std::array<double, 2>> Polygon_2;

namespace {

// Triangles added by coordinates; equal points (to 1e-9) are one vertex.
struct Mesh_builder
{
  Mesh mesh;
  std::map<std::array<long long, 3>, Mesh::Vertex_index> vertex_of;

  Mesh::Vertex_index vertex(const Point& p)
  {
    const std::array<long long, 3> key = {std::llround(p.x() * 1e9), std::llround(p.y() * 1e9),
                                          std::llround(p.z() * 1e9)};
    const auto it = vertex_of.find(key);
    if(it != vertex_of.end()) return it->second;
    return vertex_of[key] = mesh.add_vertex(p);
  }
  void triangle(const Point& a, const Point& b, const Point& c)
  {
    const Mesh::Face_index f = mesh.add_face(vertex(a), vertex(b), vertex(c));
    SWEEP_CHECK(f != Mesh::null_face());
  }
  void quad(const Point& a, const Point& b, const Point& c, const Point& d)
  {
    triangle(a, b, c);
    triangle(a, c, d);
  }
};

double signed_volume(const Mesh& mesh)
{
  double v = 0;
  for(const auto f : mesh.faces())
  {
    const auto h = mesh.halfedge(f);
    const K::Vector_3 a = mesh.point(mesh.source(h)) - CGAL::ORIGIN;
    const K::Vector_3 b = mesh.point(mesh.target(h)) - CGAL::ORIGIN;
    const K::Vector_3 c = mesh.point(mesh.target(mesh.next(h))) - CGAL::ORIGIN;
    v += a * CGAL::cross_product(b, c) / 6.;
  }
  return v;
}

Mesh finish(Mesh_builder& builder)
{
  SWEEP_CHECK(CGAL::is_closed(builder.mesh));
  SWEEP_CHECK(signed_volume(builder.mesh) > 0); // outward
  return builder.mesh;
}

Polygon_2 regular_polygon(std::size_t n, double radius, double phase = 0)
{
  Polygon_2 p;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double a = phase + 2 * CGAL_PI * double(i) / double(n);
    p.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return p;
}

// Each edge of the polygon cut into `k` edges.
Polygon_2 subdivided(const Polygon_2& polygon, std::size_t k)
{
  Polygon_2 p;
  for(std::size_t i = 0; i < polygon.size(); ++i)
  {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    for(std::size_t j = 0; j < k; ++j)
    {
      const double t = double(j) / double(k);
      p.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
  }
  return p;
}

// Extrudes a counterclockwise polygon along z over [0, height] in `layers` layers. Without
// hole the caps are fans from the vertex centroid (the polygon must be star-shaped from it);
// with a counterclockwise hole of as many vertices the caps join vertex i of both rings.
Mesh prism(const Polygon_2& outer, double height, std::size_t layers, const Polygon_2& hole = Polygon_2())
{
  Mesh_builder b;
  const auto at = [&](const std::array<double, 2>& q, double z) { return Point(q[0], q[1], z); };
  const auto z_of = [&](std::size_t j) { return height * double(j) / double(layers); };
  const auto side = [&](const Polygon_2& ring, bool reversed) {
    const std::size_t n = ring.size();
    for(std::size_t i = 0; i < n; ++i)
    {
      auto p = ring[i], q = ring[(i + 1) % n];
      if(reversed) std::swap(p, q);
      for(std::size_t j = 0; j < layers; ++j) b.quad(at(p, z_of(j)), at(q, z_of(j)), at(q, z_of(j + 1)), at(p, z_of(j + 1)));
    }
  };
  side(outer, false);
  const std::size_t n = outer.size();
  if(hole.empty())
  {
    std::array<double, 2> c = {0, 0};
    for(const auto& q : outer) { c[0] += q[0] / double(n); c[1] += q[1] / double(n); }
    for(std::size_t i = 0; i < n; ++i)
    {
      b.triangle(at(c, height), at(outer[i], height), at(outer[(i + 1) % n], height));
      b.triangle(at(c, 0), at(outer[(i + 1) % n], 0), at(outer[i], 0));
    }
  }
  else
  {
    SWEEP_CHECK(hole.size() == n);
    side(hole, true); // the hole's wall faces the hole
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t k = (i + 1) % n;
      b.quad(at(outer[i], height), at(outer[k], height), at(hole[k], height), at(hole[i], height));
      b.quad(at(outer[k], 0), at(outer[i], 0), at(hole[i], 0), at(hole[k], 0));
    }
  }
  return finish(b);
}

Mesh tetrahedron()
{
  Mesh_builder b;
  const Point p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0), p3(0, 0, 1);
  b.triangle(p0, p2, p1);
  b.triangle(p0, p1, p3);
  b.triangle(p0, p3, p2);
  b.triangle(p1, p2, p3);
  return finish(b);
}

// Latitude-longitude sphere: neighbouring triangles turn by less than 30 degrees.
Mesh uv_sphere(std::size_t latitudes, std::size_t longitudes)
{
  Mesh_builder b;
  const auto v = [&](std::size_t i, std::size_t j) {
    const double theta = CGAL_PI * double(i) / double(latitudes), phi = 2 * CGAL_PI * double(j % longitudes) / double(longitudes);
    if(i == 0) return Point(0, 0, 1);
    if(i == latitudes) return Point(0, 0, -1);
    return Point(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  for(std::size_t j = 0; j < longitudes; ++j)
  {
    b.triangle(v(0, 0), v(1, j), v(1, j + 1));
    b.triangle(v(latitudes, 0), v(latitudes - 1, j + 1), v(latitudes - 1, j));
    for(std::size_t i = 1; i + 1 < latitudes; ++i) b.quad(v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
  }
  return finish(b);
}

bool is_path(const Mesh& mesh, const std::vector<Halfedge>& chain)
{
  for(std::size_t k = 0; k + 1 < chain.size(); ++k)
    if(mesh.target(chain[k]) != mesh.source(chain[k + 1])) return false;
  return !chain.empty();
}
bool is_cycle(const Mesh& mesh, const std::vector<Halfedge>& chain)
{
  return is_path(mesh, chain) && mesh.target(chain.back()) == mesh.source(chain.front());
}
bool all_in_patch(const Mesh& mesh, const Topology& topo, const std::vector<Halfedge>& chain, std::size_t patch)
{
  for(const Halfedge h : chain)
    if(topo.patches.patch_of(mesh.face(h)) != patch) return false;
  return true;
}

// The documented directions and sharing of the output, whatever the solid.
void check_invariants(const Mesh& mesh, const Topology& topo)
{
  const std::size_t S = topo.source_patch, T = topo.target_patch;
  SWEEP_CHECK(S != T);
  SWEEP_CHECK(topo.bands.size() == topo.patches.patches[S].loops.size());
  SWEEP_CHECK(topo.patches.patches[S].loops.size() == topo.patches.patches[T].loops.size());
  SWEEP_CHECK(topo.number_of_linking_faces() == topo.patches.patches.size() - 2);
  SWEEP_CHECK(!topo.description.empty());
  std::vector<bool> target_loop_used(topo.bands.size(), false);
  for(const auto& band : topo.bands)
  {
    SWEEP_CHECK(is_cycle(mesh, band.source_loop));
    SWEEP_CHECK(is_cycle(mesh, band.target_loop));
    SWEEP_CHECK(all_in_patch(mesh, topo, band.source_loop, S));
    SWEEP_CHECK(band.source_loop.size() == topo.patches.patches[S].loops[band.source_loop_index].halfedges.size());
    SWEEP_CHECK(band.target_loop.size() == topo.patches.patches[T].loops[band.target_loop_index].halfedges.size());
    SWEEP_CHECK(!target_loop_used[band.target_loop_index]);
    target_loop_used[band.target_loop_index] = true;
    for(const Halfedge h : band.target_loop) SWEEP_CHECK(topo.patches.patch_of(mesh.face(mesh.opposite(h))) == T);
    if(band.is_annular())
    {
      const auto& a = *band.annular_face;
      SWEEP_CHECK(band.mappable_faces.empty() && band.source_corners.empty());
      SWEEP_CHECK(all_in_patch(mesh, topo, a.source_boundary, a.patch) && all_in_patch(mesh, topo, a.target_boundary, a.patch));
      SWEEP_CHECK(a.source_boundary.size() == band.source_loop.size());
      SWEEP_CHECK(a.target_boundary.size() == band.target_loop.size());
      continue;
    }
    const std::size_t n = band.mappable_faces.size();
    SWEEP_CHECK(band.source_corners.size() == n && band.target_corners.size() == n);
    std::size_t bottoms = 0, tops = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const auto& f = band.mappable_faces[i];
      const auto& g = band.mappable_faces[(i + 1) % n];
      SWEEP_CHECK(is_path(mesh, f.bottom) && is_path(mesh, f.left) && is_path(mesh, f.top) && is_path(mesh, f.right));
      SWEEP_CHECK(all_in_patch(mesh, topo, f.bottom, S));
      SWEEP_CHECK(all_in_patch(mesh, topo, f.left, f.patch) && all_in_patch(mesh, topo, f.top, f.patch));
      SWEEP_CHECK(all_in_patch(mesh, topo, f.right, g.patch));
      SWEEP_CHECK(f.right == g.left);
      // Corners: bottom and top run the same way, left and right from source to target.
      SWEEP_CHECK(mesh.source(f.bottom.front()) == band.source_corners[i]);
      SWEEP_CHECK(mesh.source(f.left.front()) == band.source_corners[i]);
      SWEEP_CHECK(mesh.target(f.left.back()) == band.target_corners[i]);
      SWEEP_CHECK(mesh.source(f.top.front()) == band.target_corners[i]);
      SWEEP_CHECK(mesh.source(f.right.front()) == mesh.target(f.bottom.back()));
      SWEEP_CHECK(mesh.target(f.right.back()) == mesh.target(f.top.back()));
      for(const Halfedge h : f.top) SWEEP_CHECK(topo.patches.patch_of(mesh.face(mesh.opposite(h))) == T);
      bottoms += f.bottom.size();
      tops += f.top.size();
    }
    SWEEP_CHECK(bottoms == band.source_loop.size() && tops == band.target_loop.size());
    SWEEP_CHECK(band.source_loop.front() == band.mappable_faces.front().bottom.front());
    SWEEP_CHECK(band.target_loop.front() == band.mappable_faces.front().top.front());
  }
}

// The message of the Sweep_error thrown by find_sweep_topology, or "" when none is thrown.
std::string refusal(const Mesh& mesh, const Options& options = Options())
{
  try
  {
    CGAL::Sweep_3::find_sweep_topology(mesh, options);
  }
  catch(const CGAL::Sweep_3::Sweep_error& e)
  {
    SWEEP_CHECK(e.code() == CGAL::Sweep_3::Error_code::NOT_SWEEPABLE);
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& needle)
{
  const bool found = text.find(needle) != std::string::npos;
  if(!found) std::cerr << "message \"" << text << "\" lacks \"" << needle << "\"" << std::endl;
  return found;
}

bool same_pair(const Topology& topo, std::size_t a, std::size_t b)
{
  return (topo.source_patch == a && topo.target_patch == b) || (topo.source_patch == b && topo.target_patch == a);
}

std::vector<std::size_t> side_lengths(const Topology::Loop_band& band, bool bottoms)
{
  std::vector<std::size_t> lengths;
  for(const auto& f : band.mappable_faces)
  {
    lengths.push_back(bottoms ? f.bottom.size() : f.left.size());
    SWEEP_CHECK(f.top.size() == f.bottom.size());
    SWEEP_CHECK(f.right.size() == f.left.size());
  }
  return lengths;
}

void test_box()
{
  // 1 x 2 x 4 box, 2 x 3 x 4 edges: three candidate pairs; the rule sweeps along z.
  const Mesh box =
    prism({{0, 0}, {0.5, 0}, {1, 0}, {1, 2. / 3}, {1, 4. / 3}, {1, 2}, {0.5, 2}, {0, 2}, {0, 4. / 3}, {0, 2. / 3}}, 4, 4);
  const Topology topo = CGAL::Sweep_3::find_sweep_topology(box);
  check_invariants(box, topo);
  SWEEP_CHECK(topo.patches.patches.size() == 6);
  SWEEP_CHECK(topo.candidates.size() == 3);
  const std::size_t bottom = CGAL::Sweep_3::nearest_patch(box, topo.patches, Point(0.5, 1, -0.1));
  const std::size_t top = CGAL::Sweep_3::nearest_patch(box, topo.patches, Point(0.5, 1, 4.1));
  SWEEP_CHECK(same_pair(topo, bottom, top));
  SWEEP_CHECK(topo.source_patch == (std::min)(bottom, top)); // equal areas: the lower id is the source
  SWEEP_CHECK(!topo.source_named && !topo.target_named);
  SWEEP_CHECK_NEAR(topo.candidates[0].score, 4 / std::sqrt(2.), 1e-9);
  SWEEP_CHECK_NEAR(topo.candidates[1].score, 2 / std::sqrt(4.), 1e-9);
  SWEEP_CHECK_NEAR(topo.candidates[2].score, 1 / std::sqrt(8.), 1e-9);
  SWEEP_CHECK(topo.bands.size() == 1);
  const auto& band = topo.bands[0];
  SWEEP_CHECK(!band.is_annular() && band.mappable_faces.size() == 4);
  SWEEP_CHECK(band.source_loop.size() == 10 && band.target_loop.size() == 10);
  std::vector<std::size_t> bottoms = side_lengths(band, true);
  std::sort(bottoms.begin(), bottoms.end());
  SWEEP_CHECK((bottoms == std::vector<std::size_t>{2, 2, 3, 3}));
  SWEEP_CHECK((side_lengths(band, false) == std::vector<std::size_t>{4, 4, 4, 4}));
  SWEEP_CHECK(contains(topo.description, "chosen as the longest sweep"));
  SWEEP_CHECK(contains(topo.description, "alternatives"));
  std::cout << "box: " << topo.description << std::endl;

  // Caps named by points: the x faces (2 x 4, 3 x 4 edges) swept across the box.
  Options x_caps;
  x_caps.source_near = Point(-0.1, 1, 2);
  x_caps.target_near = Point(1.1, 1, 2);
  const Topology across = CGAL::Sweep_3::find_sweep_topology(box, x_caps);
  check_invariants(box, across);
  SWEEP_CHECK(across.source_named && across.target_named);
  SWEEP_CHECK(across.source_patch == CGAL::Sweep_3::nearest_patch(box, across.patches, Point(0, 1, 2)));
  SWEEP_CHECK(across.target_patch == CGAL::Sweep_3::nearest_patch(box, across.patches, Point(1, 1, 2)));
  SWEEP_CHECK(across.bands.size() == 1 && across.bands[0].mappable_faces.size() == 4);
  SWEEP_CHECK(across.bands[0].source_loop.size() == 14);
  SWEEP_CHECK((side_lengths(across.bands[0], false) == std::vector<std::size_t>{2, 2, 2, 2}));
  SWEEP_CHECK(contains(across.description, "caps named by the user"));

  // Only the source named: the target is the opposite face.
  Options y_source;
  y_source.source_near = Point(0.5, -1, 2);
  const Topology along_y = CGAL::Sweep_3::find_sweep_topology(box, y_source);
  check_invariants(box, along_y);
  SWEEP_CHECK(along_y.source_patch == CGAL::Sweep_3::nearest_patch(box, along_y.patches, Point(0.5, 0, 2)));
  SWEEP_CHECK(along_y.target_patch == CGAL::Sweep_3::nearest_patch(box, along_y.patches, Point(0.5, 2, 2)));
  SWEEP_CHECK((side_lengths(along_y.bands[0], false) == std::vector<std::size_t>{3, 3, 3, 3}));

  // Two adjacent faces named: a linking face then has no side on one of the caps, or the caps touch.
  Options adjacent;
  adjacent.source_near = Point(0.5, 1, -1);
  adjacent.target_near = Point(-1, 1, 2);
  SWEEP_CHECK(contains(refusal(box, adjacent), "named as the caps, are not the caps of a sweep"));
  Options same;
  same.source_near = Point(0.5, 1, -1);
  same.target_near = Point(0.4, 1, -1);
  SWEEP_CHECK(contains(refusal(box, same), "both nearest to face"));
}

void test_hexagonal_prism()
{
  // Sides turn by 60 degrees: six mappable faces of 2 x 3 edges, one pair of caps.
  const Mesh hexagonal = prism(subdivided(regular_polygon(6, 1), 2), 1, 3);
  const Topology topo = CGAL::Sweep_3::find_sweep_topology(hexagonal);
  check_invariants(hexagonal, topo);
  SWEEP_CHECK(topo.patches.patches.size() == 8);
  SWEEP_CHECK(topo.candidates.size() == 1);
  SWEEP_CHECK(same_pair(topo, CGAL::Sweep_3::nearest_patch(hexagonal, topo.patches, Point(0, 0, 0)),
                        CGAL::Sweep_3::nearest_patch(hexagonal, topo.patches, Point(0, 0, 1))));
  SWEEP_CHECK(topo.bands.size() == 1 && topo.bands[0].mappable_faces.size() == 6);
  SWEEP_CHECK((side_lengths(topo.bands[0], true) == std::vector<std::size_t>(6, 2)));
  SWEEP_CHECK((side_lengths(topo.bands[0], false) == std::vector<std::size_t>(6, 3)));
  SWEEP_CHECK(contains(topo.description, "no alternative"));
  std::size_t hexagons = 0, rectangles = 0;
  for(const auto& patch : topo.patches.patches)
  {
    SWEEP_CHECK(patch.loops.size() == 1);
    if(patch.number_of_logical_sides() == 6) ++hexagons;
    if(patch.number_of_logical_sides() == 4) ++rectangles;
  }
  SWEEP_CHECK(hexagons == 2 && rectangles == 6);

  // With a sharp-edge angle above 60 degrees the sides are one smooth annular face.
  Options smooth;
  smooth.sharp_edge_angle = 70;
  const Topology annular = CGAL::Sweep_3::find_sweep_topology(hexagonal, smooth);
  check_invariants(hexagonal, annular);
  SWEEP_CHECK(annular.patches.patches.size() == 3 && annular.bands[0].is_annular());
}

void test_cylinder()
{
  // A 24-gon turns by 15 degrees: below the default angle the side is one annular face.
  const Mesh cylinder = prism(regular_polygon(24, 1), 2, 2);
  const Topology topo = CGAL::Sweep_3::find_sweep_topology(cylinder);
  check_invariants(cylinder, topo);
  SWEEP_CHECK(topo.patches.patches.size() == 3);
  SWEEP_CHECK(topo.candidates.size() == 1);
  SWEEP_CHECK(topo.bands.size() == 1 && topo.bands[0].is_annular());
  SWEEP_CHECK(topo.bands[0].source_loop.size() == 24 && topo.bands[0].target_loop.size() == 24);
  // The annular target loop starts above the start of the source loop.
  const Point s = cylinder.point(cylinder.source(topo.bands[0].source_loop.front()));
  const Point t = cylinder.point(cylinder.source(topo.bands[0].target_loop.front()));
  SWEEP_CHECK_NEAR(std::hypot(s.x() - t.x(), s.y() - t.y()), 0., 1e-12);
  const std::size_t side = topo.bands[0].annular_face->patch;
  SWEEP_CHECK(topo.patches.patches[side].loops.size() == 2);
  SWEEP_CHECK(contains(topo.description, "1 annular linking face"));

  // Below 15 degrees every side facet is a face: 24 mappable faces.
  Options fine;
  fine.sharp_edge_angle = 10;
  const Topology sides = CGAL::Sweep_3::find_sweep_topology(cylinder, fine);
  check_invariants(cylinder, sides);
  SWEEP_CHECK(sides.patches.patches.size() == 26 && sides.bands[0].mappable_faces.size() == 24);
}

// A sliver of the triangulation, as Gmsh leaves on lofts: one side triangle of the cylinder
// raised into a spike of 3 triangles, each at more than 40 degrees to all its neighbours. The
// spike is merged into the side round it, which stays one annular face (without the merge it
// was a face of its own, and the side had 3 boundary loops). A spike at the rim, bent 45 degrees
// off the side and square to the cap, joins the side too.
void test_triangle_islands()
{
  for(const bool at_rim : {false, true})
  {
    Mesh cylinder = prism(regular_polygon(24, 1), 2, 4);
    Mesh::Face_index spike_base;
    for(Mesh::Face_index f : cylinder.faces())
    {
      double z_min = 10, z_max = -10, r_min = 10;
      for(auto v : CGAL::vertices_around_face(cylinder.halfedge(f), cylinder))
      {
        const Point& p = cylinder.point(v);
        z_min = std::min(z_min, p.z()); z_max = std::max(z_max, p.z());
        r_min = std::min(r_min, std::hypot(p.x(), p.y()));
      }
      if(r_min > 0.99 && z_max - z_min > 0.4 && (at_rim ? z_max > 1.99 : z_min > 0.49 && z_max < 1.01))
      {
        spike_base = f;
        break;
      }
    }
    SWEEP_CHECK(spike_base != Mesh::null_face());
    Point centroid(0, 0, 0);
    for(auto v : CGAL::vertices_around_face(cylinder.halfedge(spike_base), cylinder))
      centroid = centroid + (cylinder.point(v) - CGAL::ORIGIN) / 3.;
    const Mesh::Halfedge_index h = CGAL::Euler::add_center_vertex(cylinder.halfedge(spike_base), cylinder);
    const double r = std::hypot(centroid.x(), centroid.y());
    const double out = at_rim ? 0.12 : 0.5;
    cylinder.point(cylinder.target(h)) = Point(centroid.x() * (1 + out / r), centroid.y() * (1 + out / r), centroid.z());
    const auto patches = CGAL::Sweep_3::make_surface_patches(cylinder);
    const Topology topo = CGAL::Sweep_3::find_sweep_topology(cylinder);
    std::cout << "spike " << (at_rim ? "at the rim" : "inside the side") << ": " << patches.patches.size() << " faces; "
              << topo.description << std::endl;
    SWEEP_CHECK(patches.patches.size() == 3);
    SWEEP_CHECK(topo.candidates.size() >= 1);
    SWEEP_CHECK(topo.bands.size() == 1 && topo.bands[0].is_annular());
    SWEEP_CHECK(contains(topo.description, "1 annular linking face"));
  }
}

void test_tube()
{
  // Hexagonal outside (6 mappable faces of 4 x 2 edges), smooth 24-gon hole (annular): two bands.
  const Mesh tube = prism(subdivided(regular_polygon(6, 2), 4), 1, 2, regular_polygon(24, 1));
  const Topology topo = CGAL::Sweep_3::find_sweep_topology(tube);
  check_invariants(tube, topo);
  SWEEP_CHECK(topo.patches.patches.size() == 9);
  SWEEP_CHECK(topo.candidates.size() == 1);
  SWEEP_CHECK(topo.patches.patches[topo.source_patch].loops.size() == 2);
  SWEEP_CHECK(topo.bands.size() == 2);
  const bool first_annular = topo.bands[0].is_annular();
  const auto& outer = topo.bands[first_annular ? 1 : 0];
  const auto& inner = topo.bands[first_annular ? 0 : 1];
  SWEEP_CHECK(!outer.is_annular() && inner.is_annular());
  SWEEP_CHECK(outer.mappable_faces.size() == 6 && outer.source_loop.size() == 24 && inner.source_loop.size() == 24);
  SWEEP_CHECK((side_lengths(outer, true) == std::vector<std::size_t>(6, 4)));
  SWEEP_CHECK((side_lengths(outer, false) == std::vector<std::size_t>(6, 2)));

  // An annular cap named with an outer side face.
  Options wrong;
  wrong.source_near = Point(1.5, 0, 1.1);
  wrong.target_near = Point(3 * std::cos(CGAL_PI / 6), 3 * std::sin(CGAL_PI / 6), 0.5);
  const std::string message = refusal(tube, wrong);
  SWEEP_CHECK(contains(message, "the two caps have 2 and 1 boundary loops"));
  std::cout << "refused: " << message << std::endl;
  std::cout << "tube: " << topo.description << std::endl;
}

void test_teardrop()
{
  // A smooth arc closed by a sharp tip: the side is one mappable face whose left and right
  // sides are the two halves of the crease along the tip, a band of one face.
  Polygon_2 teardrop;
  for(std::size_t i = 0; i <= 20; ++i)
  {
    const double a = (40. + 14. * double(i)) * CGAL_PI / 180.;
    teardrop.push_back({std::cos(a), std::sin(a)});
  }
  teardrop.push_back({1.6, 0});
  const Mesh drop = prism(teardrop, 1, 3);
  const Topology topo = CGAL::Sweep_3::find_sweep_topology(drop);
  check_invariants(drop, topo);
  SWEEP_CHECK(topo.patches.patches.size() == 3);
  SWEEP_CHECK(topo.bands.size() == 1 && topo.bands[0].mappable_faces.size() == 1);
  const auto& side = topo.bands[0].mappable_faces[0];
  SWEEP_CHECK(side.bottom.size() == 22 && side.left.size() == 3 && side.left == side.right);
  // The band starts at the tip, on whichever cap is the source.
  const Point tip = drop.point(drop.source(side.left.front()));
  SWEEP_CHECK(tip.x() == 1.6 && tip.y() == 0);
  SWEEP_CHECK(drop.point(drop.target(side.left.back())) == Point(1.6, 0, 1 - tip.z()));
}

void test_refused_solids()
{
  const std::string tetrahedron_message = refusal(tetrahedron());
  SWEEP_CHECK(contains(tetrahedron_message, "no pair of opposite faces is joined by mappable linking sides"));
  SWEEP_CHECK(contains(tetrahedron_message, "has 3 logical sides"));
  std::cout << "refused: " << tetrahedron_message << std::endl;

  const Mesh sphere = uv_sphere(12, 24);
  const auto patches = CGAL::Sweep_3::make_surface_patches(sphere);
  SWEEP_CHECK(patches.patches.size() == 1 && patches.patches[0].loops.empty());
  const std::string sphere_message = refusal(sphere);
  SWEEP_CHECK(contains(sphere_message, "no pair of opposite faces is joined by mappable linking sides"));
  SWEEP_CHECK(contains(sphere_message, "one smooth face"));
  std::cout << "refused: " << sphere_message << std::endl;
}

void test_pentagonal_prism()
{
  // A box whose x = 1 side is creased outward along its middle: along z the caps are
  // pentagons (5 mappable sides); named across y, the pentagons would be linking faces with
  // 5 logical sides.
  const Mesh creased = prism({{0, 0}, {1, 0}, {1.5, 1}, {1, 2}, {0, 2}}, 1, 2);
  const Topology topo = CGAL::Sweep_3::find_sweep_topology(creased);
  check_invariants(creased, topo);
  SWEEP_CHECK(topo.patches.patches.size() == 7);
  SWEEP_CHECK(topo.bands.size() == 1 && topo.bands[0].mappable_faces.size() == 5);
  const std::size_t pentagon_0 = CGAL::Sweep_3::nearest_patch(creased, topo.patches, Point(0.7, 1, -1));
  const std::size_t pentagon_1 = CGAL::Sweep_3::nearest_patch(creased, topo.patches, Point(0.7, 1, 2));
  SWEEP_CHECK(same_pair(topo, pentagon_0, pentagon_1));

  // Named across y, the pentagons have 5 logical sides at the sharp-edge pass; the crease runs
  // across that sweep, so the composite pass merges the two creased faces into one linking side
  // and the pentagons become mappable (the box is a loft along y as well).
  Options across;
  across.source_near = Point(0.5, -1, 0.5);
  across.target_near = Point(0.5, 3, 0.5);
  const Topology along_y = CGAL::Sweep_3::find_sweep_topology(creased, across);
  check_invariants(creased, along_y);
  SWEEP_CHECK(along_y.source_named && along_y.target_named && along_y.patches.stacked_faces_merged);
  SWEEP_CHECK(along_y.bands.size() == 1 && along_y.bands[0].mappable_faces.size() == 4);
  SWEEP_CHECK(contains(along_y.description, "(1 chain of edges across it)"));
  std::cout << "across: " << along_y.description << std::endl;
}

void test_corner_angle()
{
  // A block with a 45-degree chamfer. At a sharp-edge angle of 50 degrees the chamfer merges
  // with both neighbours into one bent (still mappable) face, and the cap loops turn by 45
  // degrees along it: corners for the default corner angle, not above 45 degrees.
  const Mesh chamfered = prism({{0, 0}, {2, 0}, {2, 0.5}, {1.5, 1}, {0, 1}}, 1, 1);
  const Topology sharp = CGAL::Sweep_3::find_sweep_topology(chamfered);
  check_invariants(chamfered, sharp);
  SWEEP_CHECK(sharp.patches.patches.size() == 7 && sharp.bands[0].mappable_faces.size() == 5);

  Options merged;
  merged.sharp_edge_angle = 50;
  const Topology bent = CGAL::Sweep_3::find_sweep_topology(chamfered, merged);
  check_invariants(chamfered, bent);
  SWEEP_CHECK(bent.patches.patches.size() == 5 && bent.bands[0].mappable_faces.size() == 3);
  const std::size_t cap = CGAL::Sweep_3::nearest_patch(chamfered, bent.patches, Point(1, 0.5, -1));
  SWEEP_CHECK(bent.patches.patches[cap].loops[0].corners.size() == 5);
  SWEEP_CHECK(bent.patches.patches[cap].number_of_logical_sides() == 5);
  merged.corner_angle = 50;
  const auto patches = CGAL::Sweep_3::make_surface_patches(chamfered, merged.sharp_edge_angle, merged.corner_angle);
  SWEEP_CHECK(patches.patches[cap].number_of_logical_sides() == 3);
}

} // namespace

// A flat frustum (radius 2 at z = 0 to radius 1 at z = 0.3): its side rises by 16.7 degrees, so
// at the default 40 degrees the top cap and the side are one face and no sweep is found at sharp
// edges; the retry with planar regions separates the top again (internal/Planar_regions.h).
void test_planar_faces()
{
  Mesh_builder b;
  const std::size_t n = 48;
  const Polygon_2 bottom = regular_polygon(n, 2), top = regular_polygon(n, 1);
  const auto at = [](const std::array<double, 2>& q, double z) { return Point(q[0], q[1], z); };
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t k = (i + 1) % n;
    b.quad(at(bottom[i], 0), at(bottom[k], 0), at(top[k], 0.3), at(top[i], 0.3));
    b.triangle(at({0, 0}, 0.3), at(top[i], 0.3), at(top[k], 0.3));
    b.triangle(at({0, 0}, 0), at(bottom[k], 0), at(bottom[i], 0));
  }
  const Mesh frustum = finish(b);
  SWEEP_CHECK(CGAL::Sweep_3::make_surface_patches(frustum).patches.size() == 2);
  const Topology topo = CGAL::Sweep_3::find_sweep_topology(frustum);
  check_invariants(frustum, topo);
  SWEEP_CHECK(topo.patches.planar_regions_separated);
  SWEEP_CHECK(topo.patches.patches.size() == 3);
  SWEEP_CHECK(topo.bands.size() == 1 && topo.bands[0].is_annular());
  SWEEP_CHECK(contains(topo.description, "planar faces separated where no sharp edge bounds them"));
  // A solid that sharp edges already split keeps its faces: no retry.
  const Mesh cylinder = prism(regular_polygon(24, 1), 2, 2);
  SWEEP_CHECK(!CGAL::Sweep_3::find_sweep_topology(cylinder).patches.planar_regions_separated);
  // Its side is a row of 24 exactly planar strips, each 4 % of the area, whose vertices all lie
  // on their borders: facets of a curved face, not planes; only the caps and the side are faces.
  const auto strips = CGAL::Sweep_3::make_surface_patches(cylinder, CGAL::Sweep_3::default_sharp_edge_angle,
                                                          CGAL::Sweep_3::default_corner_angle, true);
  SWEEP_CHECK(strips.patches.size() == 3);
}

// The cylinder fit of internal/Cylindrical_regions.h on a family of cylinders (random axes, radii
// and arcs of 30 to 180 degrees, seeds fixed): from an axis 3 degrees off, the fit finds the
// axis, the radius and every point on the cylinder to rounding; the normals' turning axis is
// found for a cylinder's normals and refused for a plane's and for a sphere's.
void test_cylinder_fit()
{
  namespace I = CGAL::Sweep_3::internal;
  std::mt19937 random(20261218);
  std::uniform_real_distribution<double> unit(-1, 1), in(0, 1);
  const auto random_direction = [&] {
    Eigen::Vector3d d(unit(random), unit(random), unit(random));
    return Eigen::Vector3d(d.normalized());
  };
  for(int k = 0; k < 20; ++k)
  {
    const Eigen::Vector3d axis = random_direction(), e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
    const Eigen::Vector3d origin(unit(random), unit(random), unit(random));
    const double radius = 0.2 + 3 * in(random), arc = (30 + 150 * in(random)) * CGAL_PI / 180, length = 0.5 + in(random);
    std::vector<Eigen::Vector3d> points, normals;
    for(int i = 0; i < 200; ++i)
    {
      const double t = arc * in(random), h = length * in(random);
      const Eigen::Vector3d radial = std::cos(t) * e1 + std::sin(t) * e2;
      points.push_back(origin + h * axis + radius * radial);
      normals.push_back(radial);
    }
    const std::vector<double> weights(normals.size(), 1.);
    const auto turning = I::turning_axis(normals, weights, 3 * CGAL_PI / 180);
    SWEEP_CHECK(turning && turning->cross(axis).norm() < 1e-9);
    const Eigen::Vector3d off = (axis + std::tan(3 * CGAL_PI / 180) * e1).normalized();
    const auto fitted = I::fit_cylinder(points, off);
    SWEEP_CHECK(fitted.has_value());
    SWEEP_CHECK(fitted->axis.cross(axis).norm() < 1e-8);
    SWEEP_CHECK(std::abs(fitted->radius - radius) < 1e-8 * radius);
    double worst = 0;
    for(const Eigen::Vector3d& p : points) worst = std::max(worst, fitted->distance(p));
    SWEEP_CHECK(worst < 1e-9);
    // a plane's normals (to 1e-3) do not turn; a sphere's turn about every axis
    std::vector<Eigen::Vector3d> plane, sphere;
    for(int i = 0; i < 200; ++i)
    {
      plane.push_back((axis + 1e-3 * random_direction()).normalized());
      sphere.push_back((axis + 0.3 * unit(random) * e1 + 0.3 * unit(random) * e2).normalized());
    }
    SWEEP_CHECK(!I::turning_axis(plane, weights, 3 * CGAL_PI / 180));
    SWEEP_CHECK(!I::turning_axis(sphere, weights, 3 * CGAL_PI / 180));
  }
}

// A prism of `polygon` whose section is scaled by `levels[k].second` at height `levels[k].first`:
// one band of side faces between consecutive levels, fan-triangulated caps.
Mesh stacked_prism(const Polygon_2& polygon, const std::vector<std::pair<double, double>>& levels)
{
  Mesh_builder b;
  const std::size_t n = polygon.size();
  const auto at = [&](std::size_t i, std::size_t level) {
    const double s = levels[level].second;
    return Point(s * polygon[i % n][0], s * polygon[i % n][1], levels[level].first);
  };
  const double bottom = levels.front().first, top = levels.back().first;
  for(std::size_t i = 0; i < n; ++i)
  {
    for(std::size_t l = 0; l + 1 < levels.size(); ++l) b.quad(at(i, l), at(i + 1, l), at(i + 1, l + 1), at(i, l + 1));
    b.triangle(Point(0, 0, top), at(i, levels.size() - 1), at(i + 1, levels.size() - 1));
    b.triangle(Point(0, 0, bottom), at(i + 1, 0), at(i, 0));
  }
  return finish(b);
}

// Side faces stacked along the sweep (internal/Composite_linking_sides.h): a V groove around a
// cylinder and around a square block gives three more side faces above one another; they are one
// composite linking side, found after the sharp-edge and planar passes fail. A step is not
// merged: its planar face parallel to both caps refuses the solid with its reason.
void test_composite_sides()
{
  const std::vector<std::pair<double, double>> groove{{0, 1}, {1, 1}, {1.25, 0.7}, {1.5, 1}, {2.5, 1}};
  const Mesh grooved = stacked_prism(regular_polygon(48, 1), groove);
  SWEEP_CHECK(CGAL::Sweep_3::make_surface_patches(grooved).patches.size() == 6);
  const Topology round = CGAL::Sweep_3::find_sweep_topology(grooved);
  check_invariants(grooved, round);
  SWEEP_CHECK(round.patches.stacked_faces_merged);
  SWEEP_CHECK(round.patches.patches.size() == 3);
  SWEEP_CHECK(round.bands.size() == 1 && round.bands[0].is_annular());
  SWEEP_CHECK(contains(round.description, "side faces stacked along the sweep merged (3 chains"));

  // The square block: the groove's loops run through the block's vertical edges, which stay.
  const Mesh block = stacked_prism({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, groove);
  const Topology square = CGAL::Sweep_3::find_sweep_topology(block);
  check_invariants(block, square);
  SWEEP_CHECK(square.patches.stacked_faces_merged);
  SWEEP_CHECK(square.bands.size() == 1 && square.bands[0].mappable_faces.size() == 4);
  SWEEP_CHECK(contains(square.description, "(12 chains"));
  // Named caps are honoured by the composite pass too, and a side face cannot be one.
  Options named;
  named.source_near = Point(0, 0, 2.6);
  const Topology upside = CGAL::Sweep_3::find_sweep_topology(block, named);
  SWEEP_CHECK(upside.source_named && upside.bands[0].mappable_faces.size() == 4);
  SWEEP_CHECK(CGAL::to_double(upside.patches.patches[upside.source_patch].centroid.z()) == 2.5);
  named.source_near = Point(1.1, 0, 0.5);
  SWEEP_CHECK(!refusal(block, named).empty());

  // A step (radius 1, then 0.6): the annulus at z = 1 faces the sweep.
  const Mesh stepped = stacked_prism(regular_polygon(48, 1), {{0, 1}, {1, 1}, {1, 0.6}, {2, 0.6}});
  const std::string why = refusal(stepped);
  SWEEP_CHECK(contains(why, "is a plane parallel to the caps"));
  SWEEP_CHECK(contains(why, "50 % of the way"));
  SWEEP_CHECK(contains(why, "caps at three heights"));
  SWEEP_CHECK(contains(why, "many-to-one sweep or a cut into pieces"));
}

int main()
{
  test_box();
  test_hexagonal_prism();
  test_cylinder();
  test_triangle_islands();
  test_tube();
  test_teardrop();
  test_refused_solids();
  test_pentagonal_prism();
  test_corner_angle();
  test_planar_faces();
  test_cylinder_fit();
  test_composite_sides();
  return sweep_test::finish("test_sweep_topology");
}
