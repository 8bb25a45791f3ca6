// Tests of Triangle_patch_parameterization.h: caps onto the unit disc (with and without holes),
// linking faces onto the unit square, a band cut along a seam, and the fallback between
// parameterizers. Every patch is built here, from analytic surfaces.
#undef NDEBUG
#include <CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include "sweep_test_checks.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
typedef std::vector<Face> Faces;
typedef CGAL::Sweep_3::Triangle_patch_surface_3<Point_3> Surface;
namespace S3 = CGAL::Sweep_3;

// The disc parameterizers, for planar test patches that would otherwise get their plane coordinates.
S3::Triangle_patch_parameterization_options disc_options()
{
  S3::Triangle_patch_parameterization_options options;
  options.planar_tolerance = 0;
  return options;
}

const double pi = 3.14159265358979323846;

void add_triangle(Mesh& m, Faces& out, Vertex a, Vertex b, Vertex c, bool reversed)
{
  const Face f = reversed ? m.add_face(a, c, b) : m.add_face(a, b, c);
  SWEEP_CHECK(f != Mesh::null_face());
  out.push_back(f);
}

// Quads (L_k, L_k+1, U_k+1, U_k) split in two; closed rings when `periodic`. Counterclockwise
// seen from the side where L -> U is "up" and k increases to the right.
void add_strip(Mesh& m, Faces& out, const std::vector<Vertex>& lower, const std::vector<Vertex>& upper,
               bool periodic, bool reversed)
{
  const std::size_t n = lower.size(), quads = periodic ? n : n - 1;
  for(std::size_t k = 0; k < quads; ++k)
  {
    const std::size_t k1 = (k + 1) % n;
    // alternate the diagonal, so that the triangulation is not a uniform shear
    if(k % 2 == 0)
    {
      add_triangle(m, out, lower[k], lower[k1], upper[k1], reversed);
      add_triangle(m, out, lower[k], upper[k1], upper[k], reversed);
    }
    else
    {
      add_triangle(m, out, lower[k], lower[k1], upper[k], reversed);
      add_triangle(m, out, lower[k1], upper[k1], upper[k], reversed);
    }
  }
}

void add_fan(Mesh& m, Faces& out, Vertex center, const std::vector<Vertex>& ring, bool reversed)
{
  for(std::size_t k = 0; k < ring.size(); ++k)
    add_triangle(m, out, center, ring[k], ring[(k + 1) % ring.size()], reversed);
}

// A polar patch: rings of n vertices at radii rho (increasing, the last is the outer loop),
// a center vertex when rho[0] == 0; position(rho, theta) places them. Counterclockwise around
// the normal of increasing theta x increasing rho... i.e. seen from +z for the plane.
Faces add_polar_patch(Mesh& m, const std::vector<double>& rho, std::size_t n,
                      const std::function<Point_3(double, double)>& position, bool reversed = false,
                      std::vector<Vertex>* outer_ring = nullptr)
{
  Faces faces;
  std::vector<std::vector<Vertex>> rings;
  Vertex center;
  for(double r : rho)
  {
    if(r == 0) { center = m.add_vertex(position(0, 0)); rings.emplace_back(); continue; }
    rings.emplace_back();
    for(std::size_t k = 0; k < n; ++k)
      rings.back().push_back(m.add_vertex(position(r, 2 * pi * double(k) / double(n))));
  }
  for(std::size_t i = 0; i + 1 < rings.size(); ++i)
  {
    if(rings[i].empty()) add_fan(m, faces, center, rings[i + 1], reversed);
    else add_strip(m, faces, rings[i + 1], rings[i], true, reversed);
  }
  if(outer_ring) *outer_ring = rings.back();
  return faces;
}

std::vector<double> radii(double from, double to, int count)
{
  std::vector<double> r;
  for(int i = 0; i <= count; ++i) r.push_back(from + (to - from) * double(i) / double(count));
  return r;
}

double distance(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;

double signed_area(const Point_2& a, const Point_2& b, const Point_2& c)
{
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

// Checks shared by every patch: bijective counterclockwise uv, vertices reproduced, random
// interior parameters land on the patch triangles (within `surface_tolerance`).
// Caps have the disc or their plane as domain, linking faces and bands the unit square.
bool is_cap(const Surface& s)
{
  return s.domain() == S3::Patch_domain::UNIT_DISC || s.domain() == S3::Patch_domain::PLANAR_CAP;
}

void check_common(const std::string& name, const Surface& surface, const Mesh& mesh, const Faces& faces,
                  double surface_tolerance,
                  const std::function<double(const Point_3&)>& analytic_error = nullptr,
                  double analytic_tolerance = 0)
{
  std::cout << name << ": " << faces.size() << " triangles, parameterizer used: "
            << S3::to_string(surface.parameterizer_used()) << std::endl;
  for(const auto& attempt : surface.attempts()) std::cout << "  tried " << attempt.summary() << std::endl;
  SWEEP_CHECK(surface.attempts().back().accepted);

  // every uv triangle counterclockwise and not degenerate, total area = area of the domain
  const Mesh& copy = surface.patch_mesh();
  SWEEP_CHECK(copy.number_of_faces() == faces.size());
  std::size_t bad = 0;
  double area = 0;
  for(Face f : copy.faces())
  {
    auto h = copy.halfedge(f);
    const double a = signed_area(surface.uv_of_copy(copy.source(h)), surface.uv_of_copy(copy.target(h)),
                                 surface.uv_of_copy(copy.target(copy.next(h))));
    if(!(a > 1e-12)) ++bad;
    area += a;
  }
  SWEEP_CHECK(bad == 0);
  double domain_area = is_cap(surface) ? 0 : 1;
  if(is_cap(surface))
  {
    std::vector<Point_2> outer = surface.border_loops()[0].uv;
    domain_area = CGAL::polygon_area_2(outer.begin(), outer.end(), K());
    for(std::size_t i = 1; i < surface.border_loops().size(); ++i)
    {
      const auto& hole = surface.border_loops()[i].uv;
      const double hole_area = CGAL::polygon_area_2(hole.begin(), hole.end(), K());
      SWEEP_CHECK(hole_area < 0); // holes are clockwise in uv
      domain_area += hole_area;
    }
  }
  SWEEP_CHECK_NEAR(area, domain_area, 1e-9);

  // point(uv_of(v)) == v for every vertex of the patch (both copies of a seam vertex)
  double worst = 0;
  for(Face f : faces)
    for(Vertex v : vertices_around_face(mesh.halfedge(f), mesh))
    {
      worst = (std::max)(worst, distance(surface.point(surface.uv_of(v)), mesh.point(v)));
      worst = (std::max)(worst, distance(surface.point(surface.uv_of(v, S3::Seam_copy::AT_S_1)), mesh.point(v)));
    }
  SWEEP_CHECK(worst <= 1e-12);
  std::cout << "  max |point(uv_of(v)) - v| = " << worst << std::endl;

  // random parameters inside the domain (and outside the holes) land on the triangles
  Tree tree(faces.begin(), faces.end(), mesh);
  tree.accelerate_distance_queries();
  CGAL::Random random(7);
  double worst_off = 0, worst_analytic = 0;
  int samples = 0;
  std::vector<Point_2> outer_uv = surface.border_loops()[0].uv;
  while(samples < 500)
  {
    Point_2 uv(random.get_double(-1, 1), random.get_double(-1, 1));
    if(!is_cap(surface))
      uv = Point_2(random.get_double(0, 1), random.get_double(0, 1));
    else
    {
      if(CGAL::bounded_side_2(outer_uv.begin(), outer_uv.end(), uv, K()) != CGAL::ON_BOUNDED_SIDE) continue;
      bool in_hole = false;
      for(std::size_t i = 1; i < surface.border_loops().size(); ++i)
      {
        const auto& hole = surface.border_loops()[i].uv;
        in_hole = in_hole || CGAL::bounded_side_2(hole.begin(), hole.end(), uv, K()) != CGAL::ON_UNBOUNDED_SIDE;
      }
      if(in_hole) continue;
    }
    ++samples;
    const Point_3 p = surface.point(uv);
    worst_off = (std::max)(worst_off, std::sqrt(tree.squared_distance(p)));
    if(analytic_error) worst_analytic = (std::max)(worst_analytic, analytic_error(p));
  }
  std::cout << "  random uv: max distance to the patch triangles " << worst_off;
  if(analytic_error) std::cout << ", max analytic error " << worst_analytic << " (bound " << analytic_tolerance << ")";
  std::cout << std::endl;
  SWEEP_CHECK(worst_off <= surface_tolerance);
  if(analytic_error) SWEEP_CHECK(worst_analytic <= analytic_tolerance);

  // far outside the domain: refused; a round-off outside a border vertex: accepted
  SWEEP_CHECK_THROWS_WITH(surface.point(Point_2(3, 3)), "outside the uv domain");
  const Point_2 b = surface.border_loops()[0].uv[0];
  const Vertex bv = surface.border_loops()[0].vertices[0];
  const double len = std::sqrt(b.x() * b.x() + b.y() * b.y());
  const Point_2 just_out = is_cap(surface)
                             ? Point_2(b.x() * (1 + 1e-12 / len), b.y() * (1 + 1e-12 / len))
                             : Point_2(b.x() - 1e-12, b.y() - 1e-12);
  SWEEP_CHECK(distance(surface.point(just_out), mesh.point(bv)) <= 1e-9);
}

void check_on_unit_circle(const Surface& surface)
{
  double worst = 0;
  for(const Point_2& uv : surface.border_loops()[0].uv)
    worst = (std::max)(worst, std::abs(std::sqrt(uv.x() * uv.x() + uv.y() * uv.y()) - 1));
  SWEEP_CHECK(worst <= 1e-12);
  // and the hole loops strictly inside
  for(std::size_t i = 1; i < surface.border_loops().size(); ++i)
    for(const Point_2& uv : surface.border_loops()[i].uv)
      SWEEP_CHECK(uv.x() * uv.x() + uv.y() * uv.y() < 1 - 1e-9);
}

// --- caps -------------------------------------------------------------------------------

void test_planar_disc()
{
  Mesh mesh;
  const Faces faces = add_polar_patch(mesh, radii(0, 1, 5), 24, [](double r, double t) {
    return Point_3(2 * r * std::cos(t), 2 * r * std::sin(t), 0); // radius 2: uv is rescaled
  });
  const Surface s = S3::parameterize_cap_patch(mesh, faces, disc_options());
  SWEEP_CHECK(s.domain() == S3::Patch_domain::UNIT_DISC);
  SWEEP_CHECK(s.parameterizer_used() == S3::Patch_parameterizer::MEAN_VALUE);
  SWEEP_CHECK(s.border_loops().size() == 1 && s.border_loops()[0].vertices.size() == 24);
  check_on_unit_circle(s);
  check_common("planar disc", s, mesh, faces, 1e-12,
               [](const Point_3& p) { return std::abs(p.z()) + (std::max)(0., std::hypot(p.x(), p.y()) - 2); }, 1e-12);
  // a copy shares the data and answers the same
  const Surface copy = s;
  SWEEP_CHECK(copy.point(Point_2(0.1, 0.2)) == s.point(Point_2(0.1, 0.2)));
  SWEEP_CHECK(!s.is_seam_vertex(*mesh.vertices().begin()));
}

void test_spherical_cap()
{
  Mesh mesh;
  const double phi_max = 1.0; // about 57 degrees from the pole
  const int rings = 8;
  const std::size_t n = 32;
  const Faces faces = add_polar_patch(mesh, radii(0, 1, rings), n, [phi_max](double r, double t) {
    const double phi = r * phi_max;
    return Point_3(std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), std::cos(phi));
  });
  const Surface s = S3::parameterize_cap_patch(mesh, faces, disc_options());
  check_on_unit_circle(s);
  // chord error of the triangles: a triangle of circumradius rc is at most R - sqrt(R^2 - rc^2)
  // below the sphere; the longest edges here are the outer ring's, 2 sin(phi_max) sin(pi / n).
  const double edge = (std::max)(2 * std::sin(phi_max) * std::sin(pi / double(n)), phi_max / rings * 1.01);
  const double chord_error = 1 - std::sqrt(1 - edge * edge); // generous: circumradius <= edge
  check_common("spherical cap", s, mesh, faces, 1e-12,
               [](const Point_3& p) { return std::abs(std::sqrt(CGAL::squared_distance(p, Point_3(0, 0, 0))) - 1); },
               chord_error);
}

Faces annulus(Mesh& mesh, double hole_radius, int rings, std::size_t n, double cx = 0)
{
  return add_polar_patch(mesh, radii(hole_radius, 1, rings), n, [cx, hole_radius](double r, double t) {
    // the hole's center moves to cx while the outer circle stays at the origin
    const double w = (1 - r) / (1 - hole_radius);
    return Point_3(r * std::cos(t) + w * cx, r * std::sin(t), 0);
  });
}

void test_annulus_cap()
{
  Mesh mesh;
  const Faces faces = annulus(mesh, 0.4, 4, 32);
  const Surface s = S3::parameterize_cap_patch(mesh, faces, disc_options());
  SWEEP_CHECK(s.border_loops().size() == 2);
  check_on_unit_circle(s);
  check_common("annulus cap", s, mesh, faces, 1e-12,
               [](const Point_3& p) {
                 const double r = std::hypot(p.x(), p.y());
                 return std::abs(p.z()) + (std::max)(0., r - 1) + (std::max)(0., 0.4 - r - 1e-3);
               }, 1e-12);
  // naming the outer loop by a vertex of the hole puts the hole on the unit circle and leaves
  // the real outer loop free: a valid, inverted, parameterization of the annulus
  const Vertex on_hole = *mesh.vertices().begin(); // the first ring made is the hole's
  const Surface inverted = S3::parameterize_cap_patch(mesh, faces, disc_options(), on_hole);
  SWEEP_CHECK(inverted.border_loops()[0].vertices[0] == on_hole);
  check_on_unit_circle(inverted);
  check_common("annulus cap, hole as the outer loop", inverted, mesh, faces, 1e-12);
}

// A planar cap keeps its shape: uv distances are 3D distances over one scale factor.
void test_planar_cap_projection()
{
  Mesh mesh;
  const Faces faces = annulus(mesh, 0.4, 4, 32);
  const Surface s = S3::parameterize_cap_patch(mesh, faces);
  SWEEP_CHECK(s.domain() == S3::Patch_domain::PLANAR_CAP);
  SWEEP_CHECK(s.parameterizer_used() == S3::Patch_parameterizer::PLANE_PROJECTION);
  SWEEP_CHECK(s.border_loops().size() == 2);
  double lo = 1e300, hi = 0;
  for(auto e : mesh.edges())
  {
    const Vertex a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
    const double ratio = std::sqrt(CGAL::squared_distance(s.uv_of(a), s.uv_of(b)) / CGAL::squared_distance(mesh.point(a), mesh.point(b)));
    lo = (std::min)(lo, ratio);
    hi = (std::max)(hi, ratio);
  }
  SWEEP_CHECK(hi - lo <= 1e-12 * hi);
  check_common("planar annulus cap", s, mesh, faces, 1e-12);
  // A curved cap is not planar: the disc parameterizers take over.
  Mesh bent;
  const Faces bent_faces = annulus(bent, 0.4, 4, 32);
  for(auto v : bent.vertices()) bent.point(v) = Point_3(bent.point(v).x(), bent.point(v).y(), 0.1 * bent.point(v).x() * bent.point(v).x());
  SWEEP_CHECK(S3::parameterize_cap_patch(bent, bent_faces).domain() == S3::Patch_domain::UNIT_DISC);
}

double min_uv_area(const Surface& s)
{
  const Mesh& copy = s.patch_mesh();
  double smallest = 1e300;
  for(Face f : copy.faces())
  {
    auto h = copy.halfedge(f);
    smallest = (std::min)(smallest, signed_area(s.uv_of_copy(copy.source(h)), s.uv_of_copy(copy.target(h)),
                                                s.uv_of_copy(copy.target(copy.next(h)))));
  }
  return smallest;
}

// The fallback: the first parameterizer of the list fails the check and the next one is kept.
// No mesh made here folds mean value, Tutte, discrete authalic or even discrete conformal
// (see the report), so the check is made to fail by a quality bound between the smallest uv
// triangle of mean value and of Tutte on a disc with strongly graded rings (Tutte ignores the
// geometry and spaces the rings evenly).
void test_fallback()
{
  Mesh mesh;
  std::vector<double> rho;
  for(int i = 0; i <= 5; ++i) rho.push_back(std::pow(i / 5., 3));
  const Faces faces = add_polar_patch(mesh, rho, 16, [](double r, double t) {
    return Point_3(r * std::cos(t), r * std::sin(t), 0);
  });
  S3::Triangle_patch_parameterization_options options = disc_options();
  options.parameterizers = {S3::Patch_parameterizer::MEAN_VALUE};
  const double mean_value = min_uv_area(S3::parameterize_cap_patch(mesh, faces, options));
  options.parameterizers = {S3::Patch_parameterizer::TUTTE_BARYCENTRIC};
  const double tutte = min_uv_area(S3::parameterize_cap_patch(mesh, faces, options));
  std::cout << "graded disc: smallest uv triangle " << mean_value << " (mean value), " << tutte << " (Tutte)" << std::endl;
  SWEEP_CHECK(mean_value > 0 && tutte > 0);
  SWEEP_CHECK((std::max)(mean_value, tutte) > 1.5 * (std::min)(mean_value, tutte));
  const S3::Patch_parameterizer worse = mean_value < tutte ? S3::Patch_parameterizer::MEAN_VALUE
                                                           : S3::Patch_parameterizer::TUTTE_BARYCENTRIC;
  const S3::Patch_parameterizer better = mean_value < tutte ? S3::Patch_parameterizer::TUTTE_BARYCENTRIC
                                                            : S3::Patch_parameterizer::MEAN_VALUE;
  options.parameterizers = {worse, better};
  options.min_relative_uv_area = std::sqrt(mean_value * tutte) / pi;
  const Surface s = S3::parameterize_cap_patch(mesh, faces, options);
  SWEEP_CHECK(s.attempts().size() == 2);
  SWEEP_CHECK(!s.attempts()[0].accepted && s.attempts()[0].degenerate_triangles > 0 &&
              s.attempts()[0].flipped_triangles == 0);
  SWEEP_CHECK(s.attempts()[1].accepted && s.parameterizer_used() == better);
  check_on_unit_circle(s);
  check_common("graded disc (fallback)", s, mesh, faces, 1e-12);

  // nothing passes: refused, naming the patch and the flipped and degenerate counts
  options.parameterizers = S3::Triangle_patch_parameterization_options().parameterizers;
  options.min_relative_uv_area = 1;
  options.patch_name = "face 12";
  SWEEP_CHECK_THROWS_WITH(S3::parameterize_cap_patch(mesh, faces, options),
                          "face 12 has no bijective uv map: mean value: 0 flipped, 144 degenerate uv triangles, 0 crossing border edges; Tutte barycentric: 0 flipped");
  try { S3::parameterize_cap_patch(mesh, faces, options); }
  catch(const S3::Sweep_error& e)
  {
    std::cout << "all rejected: " << e.what() << std::endl;
    SWEEP_CHECK(e.code() == S3::Error_code::PARAMETERIZATION_FAILED);
  }
}

// --- linking faces ----------------------------------------------------------------------

// The unit cube, each face a grid of n x n quads split in two; patch id by face.
struct Box
{
  Mesh mesh;
  std::vector<Faces> faces; // by box face
  std::vector<std::array<Vertex, 4>> corners; // counterclockwise seen from outside
};

Box make_box(int n)
{
  Box box;
  std::map<std::array<int, 3>, Vertex> made;
  const int o[6][3] = {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {0, 0, 0}};
  const int e1[6][3] = {{0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const int e2[6][3] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  for(int f = 0; f < 6; ++f)
  {
    std::vector<std::vector<Vertex>> grid(n + 1);
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i)
      {
        std::array<int, 3> key;
        for(int c = 0; c < 3; ++c) key[c] = o[f][c] * n + e1[f][c] * i + e2[f][c] * j;
        auto it = made.find(key);
        if(it == made.end())
          it = made.emplace(key, box.mesh.add_vertex(Point_3(double(key[0]) / n, double(key[1]) / n, double(key[2]) / n))).first;
        grid[j].push_back(it->second);
      }
    box.faces.emplace_back();
    for(int j = 0; j < n; ++j) add_strip(box.mesh, box.faces.back(), grid[j], grid[j + 1], false, false);
    box.corners.push_back({{grid[0][0], grid[0][n], grid[n][n], grid[n][0]}});
  }
  return box;
}

void check_corners(const Surface& s, const std::array<Vertex, 4>& corners)
{
  const double expected[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for(int k = 0; k < 4; ++k)
  {
    const Point_2 uv = s.uv_of(corners[k]);
    SWEEP_CHECK(uv.x() == expected[k][0] && uv.y() == expected[k][1]);
    SWEEP_CHECK(s.corners()[k] == corners[k]);
  }
}

void test_box_face()
{
  Box box = make_box(5);
  SWEEP_CHECK(CGAL::is_closed(box.mesh) && box.mesh.number_of_faces() == 6 * 50);
  for(int f = 0; f < 6; ++f)
  {
    S3::Triangle_patch_parameterization_options options = disc_options();
    options.patch_name = "box face " + std::to_string(f);
    const Surface s = S3::parameterize_linking_patch(box.mesh, box.faces[f], box.corners[f], options);
    SWEEP_CHECK(s.domain() == S3::Patch_domain::UNIT_SQUARE);
    check_corners(s, box.corners[f]);
    SWEEP_CHECK(s.border_loops().size() == 1 && s.border_loops()[0].vertices.front() == box.corners[f][0]);
    if(f == 0) check_common(options.patch_name, s, box.mesh, box.faces[f], 1e-12);
    else SWEEP_CHECK(s.attempts().back().accepted);
  }
  // the box face as a cap (a disc)
  const Surface cap = S3::parameterize_cap_patch(box.mesh, box.faces[0], disc_options());
  check_on_unit_circle(cap);
  check_common("box face as a cap", cap, box.mesh, box.faces[0], 1e-12);
  // corners given clockwise: refused
  std::array<Vertex, 4> cw = box.corners[0];
  std::swap(cw[1], cw[3]);
  SWEEP_CHECK_THROWS_WITH(S3::parameterize_linking_patch(box.mesh, box.faces[0], cw), "counterclockwise");
  // the faces of a patch from a patch id map
  auto patch_id = box.mesh.add_property_map<Face, int>("f:patch", -1).first;
  for(int f = 0; f < 6; ++f) for(Face t : box.faces[f]) patch_id[t] = f;
  SWEEP_CHECK(S3::faces_of_patch(box.mesh, patch_id, 3).size() == box.faces[3].size());
  // a band asked of a disc: refused
  SWEEP_CHECK_THROWS_WITH(S3::parameterize_band_patch(box.mesh, box.faces[2]), "has 1 boundary loops, a band needs 2");
}

void test_curved_quad()
{
  // half a cylinder of radius 1: theta in [0, pi], z in [0, 2]
  Mesh mesh;
  const int nt = 12, nz = 6;
  std::vector<std::vector<Vertex>> grid(nz + 1);
  for(int j = 0; j <= nz; ++j)
    for(int i = 0; i <= nt; ++i)
    {
      const double t = pi * i / nt;
      grid[j].push_back(mesh.add_vertex(Point_3(std::cos(t), std::sin(t), 2. * j / nz)));
    }
  Faces faces;
  for(int j = 0; j < nz; ++j) add_strip(mesh, faces, grid[j], grid[j + 1], false, false);
  const std::array<Vertex, 4> corners = {{grid[0][0], grid[0][nt], grid[nz][nt], grid[nz][0]}};
  const Surface s = S3::parameterize_linking_patch(mesh, faces, corners);
  check_corners(s, corners);
  const double chord_error = 1 - std::cos(pi / nt / 2);
  check_common("curved quad patch", s, mesh, faces, 1e-12,
               [](const Point_3& p) { return std::abs(std::hypot(p.x(), p.y()) - 1); }, chord_error);
  // a vertex of the patch's bottom side has v = 0, of its right side u = 1
  for(int i = 0; i <= nt; ++i) SWEEP_CHECK(s.uv_of(grid[0][i]).y() == 0);
  for(int j = 0; j <= nz; ++j) SWEEP_CHECK(s.uv_of(grid[j][nt]).x() == 1);
}

// --- a closed cylinder: two caps and a smooth band ------------------------------------------

// The vertices of a unit cylinder of the given height: levels + 1 rings of n, and the band of
// triangles between them (counterclockwise seen from outside) added to `band`.
std::vector<std::vector<Vertex>> add_cylinder_band(Mesh& mesh, Faces& band, std::size_t n, int levels, double height)
{
  std::vector<std::vector<Vertex>> rings(levels + 1);
  for(int j = 0; j <= levels; ++j)
    for(std::size_t k = 0; k < n; ++k)
    {
      const double t = 2 * pi * double(k) / double(n);
      rings[j].push_back(mesh.add_vertex(Point_3(std::cos(t), std::sin(t), height * j / levels)));
    }
  for(int j = 0; j < levels; ++j) add_strip(mesh, band, rings[j], rings[j + 1], true, false);
  return rings;
}

void test_cylinder_band()
{
  Mesh mesh;
  const std::size_t n = 24;
  const int levels = 5;
  const double height = 1.5;
  Faces band, bottom, top;
  const std::vector<std::vector<Vertex>> rings = add_cylinder_band(mesh, band, n, levels, height);
  // caps: one inner ring and a center; the top seen from +z, the bottom from -z
  for(int side = 0; side < 2; ++side)
  {
    const double z = side == 0 ? 0 : height;
    std::vector<Vertex> inner;
    for(std::size_t k = 0; k < n; ++k)
    {
      const double t = 2 * pi * double(k) / double(n);
      inner.push_back(mesh.add_vertex(Point_3(0.5 * std::cos(t), 0.5 * std::sin(t), z)));
    }
    const Vertex center = mesh.add_vertex(Point_3(0, 0, z));
    Faces& cap = side == 0 ? bottom : top;
    add_strip(mesh, cap, side == 0 ? rings[0] : rings[levels], inner, true, side == 0);
    add_fan(mesh, cap, center, inner, side == 0);
  }
  SWEEP_CHECK(CGAL::is_closed(mesh));

  S3::Triangle_patch_parameterization_options options = disc_options();
  options.patch_name = "face 2";
  const Surface s = S3::parameterize_band_patch(mesh, band, options, rings[0][3]);
  SWEEP_CHECK(s.domain() == S3::Patch_domain::SEAMED_BAND);
  const double chord_error = 1 - std::cos(pi / double(n));
  check_common("cylinder band", s, mesh, band, 1e-12,
               [](const Point_3& p) { return std::abs(std::hypot(p.x(), p.y()) - 1); }, chord_error);
  // the seam: its vertices have two copies, at s = 0 and s = 1 and the same t
  std::size_t seam_vertices = 0;
  for(const auto& ring : rings)
    for(Vertex v : ring)
      if(s.is_seam_vertex(v))
      {
        ++seam_vertices;
        const Point_2 a = s.uv_of(v, S3::Seam_copy::AT_S_0), b = s.uv_of(v, S3::Seam_copy::AT_S_1);
        SWEEP_CHECK(a.x() == 0 && b.x() == 1);
        SWEEP_CHECK_NEAR(a.y(), b.y(), 1e-12);
      }
  SWEEP_CHECK(seam_vertices == std::size_t(levels) + 1); // the shortest seam goes straight up
  // the loops: t = 0 is the loop through rings[0][3]; both from s = 0 to s = 1
  SWEEP_CHECK(s.border_loops().size() == 2);
  for(int l = 0; l < 2; ++l)
  {
    const auto& loop = s.border_loops()[l];
    SWEEP_CHECK(loop.vertices.size() == n + 1);
    SWEEP_CHECK(loop.vertices.front() == loop.vertices.back());
    SWEEP_CHECK(loop.uv.front().x() == 0 && loop.uv.back().x() == 1);
    for(std::size_t i = 0; i < loop.uv.size(); ++i)
    {
      SWEEP_CHECK(loop.uv[i].y() == double(l));
      if(i > 0) SWEEP_CHECK(loop.uv[i].x() > loop.uv[i - 1].x());
      SWEEP_CHECK_NEAR(mesh.point(loop.vertices[i]).z(), l == 0 ? 0 : height, 1e-15);
    }
  }
  // s increases along the first loop's halfedges of the band (counterclockwise seen from
  // outside, i.e. increasing theta on the bottom loop seen from +r with z up)
  const auto& bottom_loop = s.border_loops()[0];
  const Point_3 p0 = mesh.point(bottom_loop.vertices[0]), p1 = mesh.point(bottom_loop.vertices[1]);
  SWEEP_CHECK(p0.x() * p1.y() - p0.y() * p1.x() > 0);
  // the seam copies reproduce the same points: a parameter at s = 0 and at s = 1 meet
  SWEEP_CHECK(distance(s.point(Point_2(0, 0.37)), s.point(Point_2(1, 0.37))) <= 1e-12);

  // the other loop first
  const Surface flipped = S3::parameterize_band_patch(mesh, band, options, rings[levels][0]);
  SWEEP_CHECK(mesh.point(flipped.border_loops()[0].vertices[0]).z() == height);
  SWEEP_CHECK(flipped.attempts().back().accepted);

  // the caps of the same solid (bottom reversed: outward is -z) are counterclockwise in uv
  const Surface bottom_cap = S3::parameterize_cap_patch(mesh, bottom, disc_options());
  check_on_unit_circle(bottom_cap);
  check_common("cylinder bottom cap", bottom_cap, mesh, bottom, 1e-12);
  // a cap asked of the band: the band is an annulus, so it is a cap with one hole
  const Surface band_as_cap = S3::parameterize_cap_patch(mesh, band, disc_options());
  SWEEP_CHECK(band_as_cap.border_loops().size() == 2);
  std::cout << "band as a cap: " << S3::to_string(band_as_cap.parameterizer_used()) << std::endl;
}


// A linking face round one crease (a teardrop's side): the cylinder band of the test above cut
// along its vertical line at theta = 0, its left side (v = 0) running up the copy on the left of
// the crease, its right side (v = 1) the other copy.
void test_band_cut_along_a_crease()
{
  Mesh mesh;
  const std::size_t n = 16;
  const int levels = 4;
  Faces band;
  const std::vector<std::vector<Vertex>> rings = add_cylinder_band(mesh, band, n, levels, 1.2);
  std::vector<Mesh::Halfedge_index> crease;
  for(int j = 0; j < levels; ++j) crease.push_back(mesh.halfedge(rings[j][0], rings[j + 1][0]));
  SWEEP_CHECK(std::find(crease.begin(), crease.end(), Mesh::null_halfedge()) == crease.end());

  S3::Triangle_patch_parameterization_options options = disc_options();
  options.patch_name = "face 0";
  SWEEP_CHECK_THROWS_WITH(S3::parameterize_linking_patch(mesh, band, {rings[0][0], rings[levels][0], rings[levels][0], rings[0][0]}, options),
                          "boundary loops");
  const Surface s = S3::parameterize_linking_patch_cut_along(mesh, band, crease, options);
  SWEEP_CHECK(s.domain() == S3::Patch_domain::UNIT_SQUARE);
  check_common("band cut along a crease", s, mesh, band, 1e-12);
  const std::array<Vertex, 4> ends = {rings[0][0], rings[levels][0], rings[levels][0], rings[0][0]};
  for(int k = 0; k < 4; ++k) SWEEP_CHECK(s.corners()[k] == ends[k]);
  // the crease's copies: u = z / height on both, v = 0 on the left copy, 1 on the other
  for(int j = 0; j <= levels; ++j)
  {
    const Vertex v = rings[j][0];
    SWEEP_CHECK(s.is_seam_vertex(v));
    const Point_2 left = s.uv_of(v, S3::Seam_copy::AT_S_1), right = s.uv_of(v, S3::Seam_copy::AT_S_0);
    SWEEP_CHECK_NEAR(left.x(), double(j) / levels, 1e-12);
    SWEEP_CHECK_NEAR(right.x(), double(j) / levels, 1e-12);
    SWEEP_CHECK(left.y() == 0 && right.y() == 1);
  }
  // the crease's halfedges going up have the k = n - 1 side on their left (the strip is
  // counterclockwise seen from outside with k to the right): that side is at v near 0
  SWEEP_CHECK(s.uv_of(rings[2][n - 1]).y() < 0.2 && s.uv_of(rings[2][1]).y() > 0.8);
  SWEEP_CHECK(distance(s.point(Point_2(0.37, 0)), s.point(Point_2(0.37, 1))) <= 1e-12);
  // one border loop from corner 0: up the left copy, round the top, down, round the bottom
  SWEEP_CHECK(s.border_loops().size() == 1 && s.border_loops()[0].vertices.front() == rings[0][0]);
  SWEEP_CHECK(s.border_loops()[0].vertices.size() == 2 * std::size_t(levels) + 2 * n);
}

} // namespace

int main()
{
  test_planar_disc();
  test_spherical_cap();
  test_annulus_cap();
  test_planar_cap_projection();
  test_fallback();
  test_box_face();
  test_curved_quad();
  test_cylinder_band();
  test_band_cut_along_a_crease();
  return sweep_test::finish("test_triangle_patch_parameterization");
}
