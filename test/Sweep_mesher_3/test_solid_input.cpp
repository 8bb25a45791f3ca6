// Reading and validating a solid (issue 3, first stage): every format on the same solid, the
// repairs and their report, and one refusal per Error_code with its message. The test writes
// its own inputs into solid_input_work/ (so it does not depend on the bundled data) and, when
// they are there, also checks the bundled solids of data/solids/. Malformed files (issue 15) are
// refused with the line or byte and the problem; tiny files with huge counts stay under 64 MB.
#undef NDEBUG
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "sweep_test_checks.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace S3 = CGAL::Sweep_3;
namespace PMP = CGAL::Polygon_mesh_processing;
using S3::Error_code;

namespace {

const std::string work = "solid_input_work/";

struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

// ---------------------------------------------------------------- solids

// [0,a]x[0,b]x[0,c], outward triangles; the first two are the z=0 face, the next two z=c.
Soup box(double a = 2, double b = 3, double c = 4, double x0 = 0)
{
  Soup s;
  s.points = {{x0, 0, 0}, {x0 + a, 0, 0}, {x0 + a, b, 0}, {x0, b, 0},
              {x0, 0, c}, {x0 + a, 0, c}, {x0 + a, b, c}, {x0, b, c}};
  s.faces = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
             {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return s;
}

Soup quad_box(double a = 2, double b = 3, double c = 4)
{
  Soup s = box(a, b, c);
  s.faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  return s;
}

Soup reversed(Soup s)
{
  for(auto& f : s.faces) std::reverse(f.begin(), f.end());
  return s;
}

Soup merged(const Soup& a, const Soup& b)
{
  Soup s = a;
  for(const auto& p : b.points) s.points.push_back(p);
  for(auto f : b.faces)
  {
    for(auto& v : f) v += a.points.size();
    s.faces.push_back(f);
  }
  return s;
}

// Rounds to the nearest float. Through a volatile: g++ 12.2 at -O2 drops the rounding of
// double(float(1.5 * std::cos(t))) in a loop, which would make the binary STL differ.
double to_float(double x)
{
  volatile float f = static_cast<float>(x);
  return f;
}

const std::size_t prism_sides = 16;
const double prism_radius = 1.5, prism_height = 2.0;

// A regular 16-gon of radius 1.5 extruded by 2 along z. The coordinates are rounded to float,
// so that every format (binary STL included) carries exactly the same points. With
// polygonal_faces, the caps are 16-gons and the sides quads (OBJ/OFF only), otherwise the caps
// are fans around their centres: 2n+2 vertices, 4n triangles.
Soup prism(bool polygonal_faces = false)
{
  const std::size_t n = prism_sides;
  Soup s;
  for(int level = 0; level < 2; ++level)
    for(std::size_t i = 0; i < n; ++i)
    {
      const double t = 2 * CGAL_PI * double(i) / double(n);
      s.points.push_back({to_float(prism_radius * std::cos(t)), to_float(prism_radius * std::sin(t)),
                          level * prism_height});
    }
  if(polygonal_faces)
  {
    std::vector<std::size_t> bottom, top;
    for(std::size_t i = 0; i < n; ++i) { bottom.push_back(n - 1 - i); top.push_back(n + i); }
    s.faces.push_back(bottom);
    s.faces.push_back(top);
    for(std::size_t i = 0; i < n; ++i)
      s.faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
    return s;
  }
  s.points.push_back({0, 0, 0});
  s.points.push_back({0, 0, prism_height});
  const std::size_t cb = 2 * n, ct = 2 * n + 1;
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t j = (i + 1) % n;
    s.faces.push_back({cb, j, i});
    s.faces.push_back({ct, n + i, n + j});
    s.faces.push_back({i, j, n + j});
    s.faces.push_back({i, n + j, n + i});
  }
  return s;
}

// The volume of prism(): height times the shoelace area of the rounded polygon.
double prism_volume()
{
  const Soup s = prism();
  long double area = 0;
  for(std::size_t i = 0; i < prism_sides; ++i)
  {
    const auto& p = s.points[i];
    const auto& q = s.points[(i + 1) % prism_sides];
    area += (long double)p[0] * q[1] - (long double)q[0] * p[1];
  }
  return double(area / 2 * prism_height);
}

// Figure-8 immersion of a Klein bottle: closed, 2-manifold, non-orientable (and self-intersecting).
Soup klein_bottle()
{
  const std::size_t nu = 24, nv = 12;
  Soup s;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      const double u = 2 * CGAL_PI * double(i) / double(nu), v = 2 * CGAL_PI * (double(j) + 0.5) / double(nv);
      const double a = 3 + std::cos(u / 2) * std::sin(v) - std::sin(u / 2) * std::sin(2 * v);
      s.points.push_back({a * std::cos(u), a * std::sin(u),
                          std::sin(u / 2) * std::sin(v) + std::cos(u / 2) * std::sin(2 * v)});
    }
  // (u + 2 pi, v) is the point (u, -v): column nu is column 0 with j -> nv - 1 - j.
  auto id = [&](std::size_t i, std::size_t j) {
    j %= nv;
    return i < nu ? i * nv + j : nv - 1 - j;
  };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      s.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

// ---------------------------------------------------------------- writers

std::string number(double x)
{
  if(std::isnan(x)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}

// The body shared by OFF and ASCII PLY: one line per point, then "count i j k ..." per face.
void write_points_and_counted_faces(std::ostream& out, const Soup& s)
{
  for(const auto& p : s.points) out << number(p[0]) << " " << number(p[1]) << " " << number(p[2]) << "\n";
  for(const auto& f : s.faces)
  {
    out << f.size();
    for(std::size_t v : f) out << " " << v;
    out << "\n";
  }
}

std::string off_text(const Soup& s)
{
  std::ostringstream out;
  out << "OFF\n" << s.points.size() << " " << s.faces.size() << " 0\n";
  write_points_and_counted_faces(out, s);
  return out.str();
}

std::string obj_text(const Soup& s)
{
  std::ostringstream out;
  out << "# written by test_solid_input\n";
  for(const auto& p : s.points) out << "v " << number(p[0]) << " " << number(p[1]) << " " << number(p[2]) << "\n";
  for(const auto& f : s.faces)
  {
    out << "f";
    for(std::size_t v : f) out << " " << v + 1;
    out << "\n";
  }
  return out.str();
}

std::string ascii_stl_text(const Soup& s)
{
  std::ostringstream out;
  out << "solid test\n";
  for(const auto& f : s.faces)
  {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for(std::size_t v : f)
      out << "      vertex " << number(s.points[v][0]) << " " << number(s.points[v][1]) << " " << number(s.points[v][2]) << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test\n";
  return out.str();
}

template <class T>
void put(std::string& bytes, T value)
{
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

std::string binary_stl_bytes(const Soup& s)
{
  std::string bytes(80, ' ');
  bytes.replace(0, 18, "binary test header");
  put(bytes, std::uint32_t(s.faces.size()));
  for(const auto& f : s.faces)
  {
    for(int k = 0; k < 3; ++k) put(bytes, 0.f);
    for(std::size_t v : f)
      for(int k = 0; k < 3; ++k) put(bytes, float(s.points[v][k]));
    put(bytes, std::uint16_t(0));
  }
  return bytes;
}

std::string ply_text(const Soup& s)
{
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment written by test_solid_input (information)\nelement vertex " << s.points.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << s.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  write_points_and_counted_faces(out, s);
  return out.str();
}

std::string binary_ply_bytes(const Soup& s)
{
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\nelement vertex " << s.points.size()
         << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << s.faces.size()
         << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string bytes = header.str();
  for(const auto& p : s.points)
    for(int k = 0; k < 3; ++k) put(bytes, p[k]);
  for(const auto& f : s.faces)
  {
    put(bytes, std::uint8_t(f.size()));
    for(std::size_t v : f) put(bytes, std::int32_t(v));
  }
  return bytes;
}

std::string write(const std::string& name, const std::string& bytes)
{
  const std::string path = work + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  return path;
}

std::string bytes_of(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// ---------------------------------------------------------------- expectations

Mesh non_empty_mesh()
{
  Mesh m;
  const Soup b = box(1, 1, 1);
  std::vector<Mesh::Vertex_index> v;
  for(const auto& p : b.points) v.push_back(m.add_vertex(Point_3(p[0], p[1], p[2])));
  for(const auto& f : b.faces) m.add_face(v[f[0]], v[f[1]], v[f[2]]);
  return m;
}

// Reads `path`, which must be accepted; checks the mesh and that the report describes it.
S3::Solid_input_report expect_solid(const std::string& path, Mesh& mesh)
{
  const std::string before = bytes_of(path);
  mesh = non_empty_mesh();
  S3::Solid_input_report report;
  try
  {
    report = S3::read_solid(path, mesh);
  }
  catch(const std::exception& e)
  {
    sweep_test::report(("read_solid(" + path + ") succeeds").c_str(), __FILE__, __LINE__, e.what());
    return report;
  }
  SWEEP_CHECK(bytes_of(path) == before);
  SWEEP_CHECK(report.filename == path);
  SWEEP_CHECK(mesh.is_valid(false));
  SWEEP_CHECK(CGAL::is_closed(mesh));
  SWEEP_CHECK(CGAL::is_triangle_mesh(mesh));
  SWEEP_CHECK(PMP::is_outward_oriented(mesh));
  SWEEP_CHECK(!PMP::does_self_intersect(mesh));
  SWEEP_CHECK(mesh.number_of_removed_vertices() == 0 && mesh.number_of_removed_faces() == 0);
  SWEEP_CHECK(report.number_of_vertices == mesh.number_of_vertices());
  SWEEP_CHECK(report.number_of_faces == mesh.number_of_faces());
  SWEEP_CHECK(report.number_of_edges == mesh.number_of_edges());
  SWEEP_CHECK_NEAR(report.volume, CGAL::to_double(PMP::volume(mesh)), 1e-12 * std::abs(report.volume));
  SWEEP_CHECK(report.volume > 0);
  SWEEP_CHECK(!report.summary().empty());
  return report;
}

std::string code_name(Error_code c) { return std::to_string(static_cast<int>(c)); }

// Reads `path`, which must be refused with `code` and a message containing `phrase` (and the
// file name); the mesh must be left empty and the file unchanged.
void expect_refusal(const std::string& path, Error_code code, const std::string& phrase, int line)
{
  const bool existed = std::filesystem::exists(path);
  const bool regular = std::filesystem::is_regular_file(path);
  const std::string before = regular ? bytes_of(path) : std::string();
  Mesh mesh = non_empty_mesh();
  bool thrown = false;
  try
  {
    S3::read_solid(path, mesh);
  }
  catch(const S3::Sweep_error& e)
  {
    thrown = true;
    const std::string what = e.what();
    std::cout << "  refused as expected: " << what << std::endl;
    if(e.code() != code)
      sweep_test::report("error code", __FILE__, line, path + ": expected " + code_name(code) + ", got " +
                                                    code_name(e.code()) + ": " + what);
    if(what.find(phrase) == std::string::npos)
      sweep_test::report("message phrase", __FILE__, line, "'" + phrase + "' not in: " + what);
    if(what.find(path) == std::string::npos)
      sweep_test::report("message names the file", __FILE__, line, what);
  }
  catch(const std::exception& e)
  {
    thrown = true;
    sweep_test::report("a Sweep_error is thrown", __FILE__, line, path + ": got another exception: " + e.what());
  }
  if(!thrown) sweep_test::report("read_solid throws", __FILE__, line, path + " was accepted");
  if(!mesh.is_empty() || mesh.number_of_vertices() != 0 || mesh.number_of_faces() != 0)
    sweep_test::report("mesh left empty", __FILE__, line, path);
  if(regular && bytes_of(path) != before) sweep_test::report("input file unchanged", __FILE__, line, path);
  if(!existed && std::filesystem::exists(path)) sweep_test::report("no file created", __FILE__, line, path);
}
#define EXPECT_REFUSAL(path, code, phrase) expect_refusal(path, code, phrase, __LINE__)

// ---------------------------------------------------------------- tests

void test_box_and_repairs()
{
  Mesh mesh;
  S3::Solid_input_report r = expect_solid(write("box.off", off_text(box())), mesh);
  SWEEP_CHECK(r.format == "OFF");
  SWEEP_CHECK(r.number_of_vertices == 8 && r.number_of_faces == 12 && r.number_of_edges == 18);
  SWEEP_CHECK(r.number_of_input_vertices == 8 && r.number_of_input_faces == 12);
  SWEEP_CHECK(!r.reoriented);
  SWEEP_CHECK(r.merged_duplicate_vertices == 0 && r.removed_duplicate_faces == 0 &&
              r.removed_isolated_vertices == 0 && r.triangulated_faces == 0);
  SWEEP_CHECK_NEAR(r.volume, 24.0, 1e-13);
  SWEEP_CHECK_NEAR(r.bbox_diagonal, std::sqrt(29.0), 1e-13);
  SWEEP_CHECK(r.bbox.xmin() == 0 && r.bbox.xmax() == 2 && r.bbox.ymax() == 3 && r.bbox.zmax() == 4);

  r = expect_solid(write("inward_box.off", off_text(reversed(box()))), mesh);
  SWEEP_CHECK(r.reoriented);
  SWEEP_CHECK(r.number_of_vertices == 8 && r.number_of_faces == 12);
  SWEEP_CHECK_NEAR(r.volume, 24.0, 1e-13);
  SWEEP_CHECK(r.summary().find("reoriented") != std::string::npos);

  // One face oriented against its neighbours: made consistent, no reversal of the whole.
  Soup flipped = box();
  std::reverse(flipped.faces[5].begin(), flipped.faces[5].end());
  r = expect_solid(write("one_flipped_face.off", off_text(flipped)), mesh);
  SWEEP_CHECK(r.number_of_faces == 12);
  SWEEP_CHECK_NEAR(r.volume, 24.0, 1e-13);
  // Only that soup needs orient_polygon_soup(): the topology check says which are consistent.
  const auto points_of = [](const Soup& soup) {
    std::vector<K::Point_3> points;
    for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
    return points;
  };
  SWEEP_CHECK(CGAL::Sweep_3::internal::check_soup_topology(points_of(box()), box().faces));
  SWEEP_CHECK(CGAL::Sweep_3::internal::check_soup_topology(points_of(reversed(box())), reversed(box()).faces));
  SWEEP_CHECK(!CGAL::Sweep_3::internal::check_soup_topology(points_of(flipped), flipped.faces));

  r = expect_solid(write("quad_box.obj", obj_text(quad_box())), mesh);
  SWEEP_CHECK(r.format == "OBJ");
  SWEEP_CHECK(r.triangulated_faces == 6);
  SWEEP_CHECK(r.number_of_input_faces == 6 && r.number_of_faces == 12 && r.number_of_vertices == 8);
  SWEEP_CHECK_NEAR(r.volume, 24.0, 1e-13);
  SWEEP_CHECK(r.summary().find("triangulated 6") != std::string::npos);

  // A copy of vertex 6 used by one face, a repeated face and an unused vertex: all repaired.
  Soup messy = box();
  messy.points.push_back(messy.points[6]);  // vertex 8
  messy.points.push_back({5, 5, 5});        // vertex 9, unused
  for(auto& v : messy.faces[3]) if(v == 6) v = 8;
  messy.faces.push_back(messy.faces[7]);
  std::reverse(messy.faces.back().begin(), messy.faces.back().end()); // duplicates in either orientation
  r = expect_solid(write("messy_box.off", off_text(messy)), mesh);
  SWEEP_CHECK(r.merged_duplicate_vertices == 1);
  SWEEP_CHECK(r.removed_duplicate_faces == 1);
  SWEEP_CHECK(r.removed_isolated_vertices == 1);
  SWEEP_CHECK(r.number_of_input_vertices == 10 && r.number_of_input_faces == 13);
  SWEEP_CHECK(r.number_of_vertices == 8 && r.number_of_faces == 12);
  SWEEP_CHECK_NEAR(r.volume, 24.0, 1e-13);

  // Upper-case extension.
  r = expect_solid(write("BOX_UPPER.OFF", off_text(box())), mesh);
  SWEEP_CHECK(r.number_of_faces == 12);
}

void test_every_format()
{
  const Soup s = prism();
  const std::size_t n = prism_sides;
  const double exact = prism_volume();
  SWEEP_CHECK_NEAR(exact, 0.5 * n * prism_radius * prism_radius * std::sin(2 * CGAL_PI / n) * prism_height, 1e-6);

  struct Case { std::string file, bytes, format; };
  const std::vector<Case> cases = {
    {"prism.off", off_text(s), "OFF"},
    {"prism.obj", obj_text(s), "OBJ"},
    {"prism_ascii.stl", ascii_stl_text(s), "STL (ASCII)"},
    {"prism_binary.stl", binary_stl_bytes(s), "STL (binary)"},
    {"prism_ascii.ply", ply_text(s), "PLY"},
    {"prism_binary.ply", binary_ply_bytes(s), "PLY"},
    {"prism_polygons.obj", obj_text(prism(true)), "OBJ"},
    {"prism_polygons.off", off_text(prism(true)), "OFF"}};
  for(const Case& c : cases)
  {
    Mesh mesh;
    const S3::Solid_input_report r = expect_solid(write(c.file, c.bytes), mesh);
    std::cout << "  " << r.summary() << std::endl;
    SWEEP_CHECK(r.format == c.format);
    SWEEP_CHECK(r.number_of_vertices == 2 * n + (c.file.find("polygons") == std::string::npos ? 2 : 0));
    SWEEP_CHECK(r.number_of_faces == (c.file.find("polygons") == std::string::npos ? 4 * n : 4 * n - 4));
    SWEEP_CHECK(!r.reoriented);
    SWEEP_CHECK_NEAR(r.volume, exact, 1e-12 * exact);
    SWEEP_CHECK_NEAR(r.bbox_diagonal, std::sqrt(4 * prism_radius * prism_radius + 4 * prism_radius * prism_radius +
                                                prism_height * prism_height), 1e-6);
    if(c.file.find("polygons") != std::string::npos) SWEEP_CHECK(r.triangulated_faces == n + 2);
    else SWEEP_CHECK(r.triangulated_faces == 0);
    // STL readers merge the equal corners of the facets while reading: nothing left to merge.
    SWEEP_CHECK(r.merged_duplicate_vertices == 0);
    SWEEP_CHECK(r.number_of_input_faces == (c.file.find("polygons") == std::string::npos ? 4 * n : n + 2));
  }

  // The other orientation in STL (where nothing but the facet order tells it).
  Mesh mesh;
  const S3::Solid_input_report r = expect_solid(write("prism_inward.stl", binary_stl_bytes(reversed(s))), mesh);
  SWEEP_CHECK(r.reoriented);

  // A facet written twice (once reversed) in STL: the two become one face once their corners
  // are merged, and the repeated one is removed.
  Soup twice = s;
  twice.faces.push_back(twice.faces[5]);
  std::reverse(twice.faces.back().begin(), twice.faces.back().end());
  for(const bool binary : {true, false})
  {
    const S3::Solid_input_report t = expect_solid(
      write(binary ? "prism_twice.stl" : "prism_twice_ascii.stl", binary ? binary_stl_bytes(twice) : ascii_stl_text(twice)), mesh);
    SWEEP_CHECK(t.removed_duplicate_faces == 1 && t.merged_duplicate_vertices == 0);
    SWEEP_CHECK(t.number_of_input_faces == s.faces.size() + 1 && t.number_of_faces == s.faces.size());
  }
  SWEEP_CHECK_NEAR(r.volume, exact, 1e-12 * exact);
}

void test_refusals()
{
  // Files.
  EXPECT_REFUSAL(work + "does_not_exist.off", Error_code::FILE_NOT_FOUND, "no such file");
  std::filesystem::create_directories(work + "a_directory.off");
  EXPECT_REFUSAL(work + "a_directory.off", Error_code::UNREADABLE_FILE, "is a directory");
  EXPECT_REFUSAL(write("box.xyz", off_text(box())), Error_code::UNKNOWN_FORMAT, "unknown format '.xyz'");
  EXPECT_REFUSAL(write("box.xyz", off_text(box())), Error_code::UNKNOWN_FORMAT, ".off, .obj, .stl (ASCII or binary) and .ply");
  EXPECT_REFUSAL(write("box.ts", off_text(box())), Error_code::UNKNOWN_FORMAT, "'.ts'");
  EXPECT_REFUSAL(write("box_without_extension", off_text(box())), Error_code::UNKNOWN_FORMAT, "no extension");

  // Empty and unreadable.
  EXPECT_REFUSAL(write("zero_bytes.off", ""), Error_code::EMPTY_MESH, "0 bytes");
  EXPECT_REFUSAL(write("zero_bytes.stl", ""), Error_code::EMPTY_MESH, "0 bytes");
  EXPECT_REFUSAL(write("empty.off", "OFF\n0 0 0\n"), Error_code::EMPTY_MESH, "no face");
  EXPECT_REFUSAL(write("points_only.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), Error_code::EMPTY_MESH, "3 vertices and no face");
  EXPECT_REFUSAL(write("empty.stl", "solid nothing\nendsolid nothing\n"), Error_code::EMPTY_MESH, "no face");
  EXPECT_REFUSAL(write("garbage.off", "This is not a mesh.\nlorem ipsum 1 2 3\n"), Error_code::UNREADABLE_FILE,
                 "line 1: the file does not start with the keyword OFF (found 'This')");
  const std::string box_off = off_text(box());
  EXPECT_REFUSAL(write("truncated.off", box_off.substr(0, box_off.size() / 2)), Error_code::UNREADABLE_FILE,
                 "line 2: the header declares 12 faces, but the file has room for at most 9 after its 8 vertices");
  EXPECT_REFUSAL(write("truncated_binary.stl", binary_stl_bytes(box()).substr(0, 84 + 50 * 5 + 20)),
                 Error_code::UNREADABLE_FILE,
                 "byte 80: the header declares 12 facets, which take 84 + 50 x 12 = 684 bytes, but the file has 354 (it ends inside facet 5)");
  Soup out_of_range = box();
  out_of_range.faces[4][1] = 12;
  EXPECT_REFUSAL(write("index_out_of_range.off", off_text(out_of_range)), Error_code::UNREADABLE_FILE,
                 "line 15: face 4 refers to vertex 12, but the file has 8 vertices (indices start at 0)");
  EXPECT_REFUSAL(write("index_out_of_range.obj", obj_text(out_of_range)), Error_code::UNREADABLE_FILE,
                 "line 14: face 5 refers to vertex 13, but the file has 8 vertices (indices start at 1)");
  EXPECT_REFUSAL(write("index_out_of_range.ply", ply_text(out_of_range)), Error_code::UNREADABLE_FILE,
                 "line 23: face 4 refers to vertex 12, but the file has 8 vertices");

  // Non-finite coordinates: text readers fail on them, binary ones deliver them.
  Soup nan_box = box();
  nan_box.points[7][2] = std::nan("");
  EXPECT_REFUSAL(write("nan.off", off_text(nan_box)), Error_code::NON_FINITE_COORDINATE, "line 10 has the non-finite number 'nan'");
  EXPECT_REFUSAL(write("nan.obj", obj_text(nan_box)), Error_code::NON_FINITE_COORDINATE, "line 9 has the non-finite number 'nan'");
  EXPECT_REFUSAL(write("nan_ascii.stl", ascii_stl_text(nan_box)), Error_code::NON_FINITE_COORDINATE, "non-finite number 'nan'");
  EXPECT_REFUSAL(write("nan_ascii.ply", ply_text(nan_box)), Error_code::NON_FINITE_COORDINATE, "line 18 has the non-finite number 'nan'");
  std::string huge = off_text(box());
  huge.replace(huge.find("\n2 3 4\n"), 7, "\n2 3 1e999\n");
  EXPECT_REFUSAL(write("overflow.off", huge), Error_code::NON_FINITE_COORDINATE, "'1e999'");
  EXPECT_REFUSAL(write("nan_binary.stl", binary_stl_bytes(nan_box)), Error_code::NON_FINITE_COORDINATE,
                 "facet 3, corner 2, has the non-finite coordinate (0, 3, nan)");
  EXPECT_REFUSAL(write("nan_binary.ply", binary_ply_bytes(nan_box)), Error_code::NON_FINITE_COORDINATE,
                 "the first is vertex 7 (counted from 0), corner 2 of face 3");
  Soup inf_box = box();
  inf_box.points[6][0] = std::numeric_limits<double>::infinity();
  EXPECT_REFUSAL(write("inf_binary.stl", binary_stl_bytes(inf_box)), Error_code::NON_FINITE_COORDINATE, "(inf, 3, 4)");

  // Degenerate faces (before the topology checks: a repair would otherwise drop them and open a hole).
  Soup t_junction = box(1, 1, 1);
  t_junction.points.push_back({0.5, 0, 0}); // vertex 8 on the edge 0-1; face 4 (0,1,5) becomes two faces
  t_junction.faces[4] = {0, 8, 5};
  t_junction.faces.push_back({8, 1, 5});
  t_junction.faces.push_back({0, 1, 8});    // zero area, closes the slit
  EXPECT_REFUSAL(write("t_junction.off", off_text(t_junction)), Error_code::DEGENERATE_FACES,
                 "1 degenerate face (of zero area): the first is face 13");
  EXPECT_REFUSAL(write("t_junction.off", off_text(t_junction)), Error_code::DEGENERATE_FACES, "are collinear");
  Soup repeated = box();
  repeated.faces.push_back({0, 0, 1});
  EXPECT_REFUSAL(write("repeated_vertex.off", off_text(repeated)), Error_code::DEGENERATE_FACES, "a point appears twice");
  Soup welded = box();
  welded.points.push_back(welded.points[1]); // same point as vertex 1, a different index
  welded.faces.push_back({0, 8, 1});
  EXPECT_REFUSAL(write("welded_degenerate.off", off_text(welded)), Error_code::DEGENERATE_FACES, "face 12");
  Soup two_vertex_face = box();
  two_vertex_face.faces.push_back({0, 6});
  EXPECT_REFUSAL(write("two_vertex_face.off", off_text(two_vertex_face)), Error_code::DEGENERATE_FACES,
                 "fewer than three vertices");
}

void test_topology_refusals()
{
  // Open.
  Soup open = box(1, 1, 1);
  open.faces.erase(open.faces.begin() + 2, open.faces.begin() + 4); // no z=1 face
  EXPECT_REFUSAL(write("open_box.off", off_text(open)), Error_code::OPEN_BOUNDARY, "4 border edges");
  EXPECT_REFUSAL(write("open_box.off", off_text(open)), Error_code::OPEN_BOUNDARY, "forming 1 hole");
  EXPECT_REFUSAL(write("open_box.stl", ascii_stl_text(open)), Error_code::OPEN_BOUNDARY, "4 border edges");
  Soup tube = box(1, 1, 1);
  tube.faces.erase(tube.faces.begin(), tube.faces.begin() + 4); // no z=0 and no z=1 face
  EXPECT_REFUSAL(write("tube.off", off_text(tube)), Error_code::OPEN_BOUNDARY, "8 border edges (edges of only one face) forming 2 holes");
  Soup one_triangle;
  one_triangle.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  one_triangle.faces = {{0, 1, 2}};
  EXPECT_REFUSAL(write("one_triangle.ply", ply_text(one_triangle)), Error_code::OPEN_BOUNDARY, "3 border edges");

  // Non-manifold: two unit cubes welded along the edge x=y=1, and along the corner (1,1,1).
  Soup edge_welded = merged(box(1, 1, 1), box(1, 1, 1));
  for(std::size_t v = 8; v < 16; ++v) { edge_welded.points[v][0] += 1; edge_welded.points[v][1] += 1; }
  EXPECT_REFUSAL(write("nonmanifold_edge.off", off_text(edge_welded)), Error_code::NON_MANIFOLD,
                 "1 non-manifold edge (shared by more than two faces) and 0 non-manifold vertices");
  EXPECT_REFUSAL(write("nonmanifold_edge.off", off_text(edge_welded)), Error_code::NON_MANIFOLD, "is shared by 4 faces");
  EXPECT_REFUSAL(write("nonmanifold_edge.stl", binary_stl_bytes(edge_welded)), Error_code::NON_MANIFOLD, "1 non-manifold edge");
  Soup corner_welded = merged(box(1, 1, 1), box(1, 1, 1));
  for(std::size_t v = 8; v < 16; ++v) for(int k = 0; k < 3; ++k) corner_welded.points[v][k] += 1;
  EXPECT_REFUSAL(write("nonmanifold_vertex.off", off_text(corner_welded)), Error_code::NON_MANIFOLD,
                 "0 non-manifold edges (shared by more than two faces) and 1 non-manifold vertex");
  EXPECT_REFUSAL(write("nonmanifold_vertex.off", off_text(corner_welded)), Error_code::NON_MANIFOLD, "vertex (1, 1, 1)");
  // A closed cube with an extra triangle hanging on one of its edges: non-manifold (and open).
  Soup fin = box(1, 1, 1);
  fin.points.push_back({2, 0.5, 0.5});
  fin.faces.push_back({1, 2, 8});
  EXPECT_REFUSAL(write("fin.off", off_text(fin)), Error_code::NON_MANIFOLD, "is shared by 3 faces");

  // Non-orientable.
  EXPECT_REFUSAL(write("klein_bottle.off", off_text(klein_bottle())), Error_code::NON_ORIENTABLE, "not orientable");

  // Components.
  EXPECT_REFUSAL(write("two_components.off", off_text(merged(box(1, 1, 1), box(1, 1, 1, 3)))),
                 Error_code::MULTIPLE_COMPONENTS, "2 connected components (of 12, 12 triangles)");
  Soup cavity = merged(box(3, 3, 3), reversed(box(1, 1, 1)));
  for(std::size_t v = 8; v < 16; ++v) for(int k = 0; k < 3; ++k) cavity.points[v][k] += 1;
  EXPECT_REFUSAL(write("cavity.off", off_text(cavity)), Error_code::MULTIPLE_COMPONENTS, "inner cavity");
  EXPECT_REFUSAL(write("three_components.obj", obj_text(merged(merged(prism(), box(1, 1, 1, 3)), box(1, 1, 1, 6)))),
                 Error_code::MULTIPLE_COMPONENTS, "3 connected components (of 64, 12, 12 triangles)");

  // Self-intersecting: cube with the corner (1,1,1) pushed through the bottom face.
  Soup pierced = box(1, 1, 1);
  pierced.points[6] = {0.5, 0.5, -0.5};
  EXPECT_REFUSAL(write("self_intersecting.off", off_text(pierced)), Error_code::SELF_INTERSECTING, "pairs of faces intersect");
  // A prism whose top ring zig-zags through the plane of the bottom cap.
  Soup twisted = prism();
  for(std::size_t i = 0; i < prism_sides; ++i)
  {
    auto& p = twisted.points[prism_sides + i];
    p[2] = (i % 2 == 0) ? -1.0 : 3.0; // zig-zag top ring through the bottom cap
  }
  EXPECT_REFUSAL(write("zigzag_prism.off", off_text(twisted)), Error_code::SELF_INTERSECTING, "intersects itself");
}

void test_soup_function()
{
  const Soup b = reversed(box());
  std::vector<Point_3> points;
  for(const auto& p : b.points) points.emplace_back(p[0], p[1], p[2]);
  Mesh mesh;
  const S3::Solid_input_report r = S3::solid_from_polygon_soup(points, b.faces, mesh);
  SWEEP_CHECK(r.filename.empty() && r.format.empty());
  SWEEP_CHECK(r.reoriented && r.number_of_faces == 12);
  SWEEP_CHECK_NEAR(r.volume, 24.0, 1e-13);
  SWEEP_CHECK(PMP::is_outward_oriented(mesh));

  mesh = non_empty_mesh();
  bool thrown = false;
  try { S3::solid_from_polygon_soup(points, std::vector<std::vector<std::size_t>>(), mesh); }
  catch(const S3::Sweep_error& e) { thrown = e.code() == Error_code::EMPTY_MESH; }
  SWEEP_CHECK(thrown);
  SWEEP_CHECK(mesh.is_empty());
}

// The solids bundled in data/solids/ (generated by make_solids.py), when present.
void test_bundled_solids()
{
  const std::string dir = "data/solids/";
  if(!std::filesystem::exists(dir))
  {
    std::cout << "  no " << dir << ": bundled solids skipped" << std::endl;
    return;
  }
  struct Refusal { std::string file; Error_code code; std::string phrase; };
  const std::vector<Refusal> refusals = {
    {"open_box.off", Error_code::OPEN_BOUNDARY, "4 border edges"},
    {"nonmanifold_edge.off", Error_code::NON_MANIFOLD, "1 non-manifold edge"},
    {"two_components.off", Error_code::MULTIPLE_COMPONENTS, "2 connected components"},
    {"self_intersecting.off", Error_code::SELF_INTERSECTING, "intersects itself"},
    {"degenerate_face.off", Error_code::DEGENERATE_FACES, "1 degenerate face"},
    {"nan_coordinate.off", Error_code::NON_FINITE_COORDINATE, "line 10"},
    {"empty.off", Error_code::EMPTY_MESH, "no face"},
    {"garbage.off", Error_code::UNREADABLE_FILE, "line 1: the file does not start with the keyword OFF"}};
  for(const Refusal& r : refusals)
    if(std::filesystem::exists(dir + r.file)) expect_refusal(dir + r.file, r.code, r.phrase, __LINE__);
    else std::cout << "  " << dir << r.file << " not there yet: skipped" << std::endl;

  Mesh mesh;
  if(std::filesystem::exists(dir + "inward_box.off"))
  {
    const S3::Solid_input_report r = expect_solid(dir + "inward_box.off", mesh);
    SWEEP_CHECK(r.reoriented);
    SWEEP_CHECK_NEAR(r.volume, 1.0, 1e-13);
  }
  if(std::filesystem::exists(dir + "sphere.off"))
  {
    const S3::Solid_input_report r = expect_solid(dir + "sphere.off", mesh);
    SWEEP_CHECK(!r.reoriented);
    SWEEP_CHECK(r.volume > 4.0 && r.volume < 4.19); // inscribed in the unit ball
  }
  // The extruded disc in every format: the same vertices, triangles and volume.
  const std::vector<std::string> disc = {"extruded_disc.off", "extruded_disc.obj", "extruded_disc.ply",
                                         "extruded_disc_ascii.stl", "extruded_disc_binary.stl"};
  std::size_t vertices = 0, faces = 0;
  double volume = 0;
  for(const std::string& file : disc)
  {
    if(!std::filesystem::exists(dir + file)) { std::cout << "  " << dir << file << " not there yet: skipped" << std::endl; continue; }
    const S3::Solid_input_report r = expect_solid(dir + file, mesh);
    std::cout << "  " << r.summary() << std::endl;
    SWEEP_CHECK(!r.reoriented);
    SWEEP_CHECK_NEAR(r.volume, CGAL_PI * 2, 0.01 * CGAL_PI * 2);
    if(vertices == 0) { vertices = r.number_of_vertices; faces = r.number_of_faces; volume = r.volume; }
    SWEEP_CHECK(r.number_of_vertices == vertices);
    SWEEP_CHECK(r.number_of_faces == faces);
    // binary STL holds floats: 1e-6 relative
    SWEEP_CHECK_NEAR(r.volume, volume, (file.find("binary") != std::string::npos ? 1e-6 : 1e-12) * volume);
  }
}


// ---------------------------------------------------------------- hostile input (issue 15)

// Each class of malformed file the campaign of issue 15 found CGAL 5.5's readers crash on,
// accept, or refuse without saying where: refused with its code, the line (or byte) and the problem.
void test_hostile_input()
{
  const Soup b = box();
  const std::string off = off_text(b), obj = obj_text(b), stl = ascii_stl_text(b), ply = ply_text(b);
  auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    SWEEP_CHECK(at != std::string::npos);
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };

  // The crash: a property before any element (CGAL 5.5's PLY header parser segfaults).
  EXPECT_REFUSAL(write("property_first.ply", "ply\nformat ascii 1.0\nproperty double x\nend_header\n"),
                 Error_code::UNREADABLE_FILE, "line 3: 'property' before any 'element'");
  EXPECT_REFUSAL(write("no_property.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000000\nend_header\n"),
                 Error_code::UNREADABLE_FILE, "line 4: element 'vertex' has no property");

  // Indices CGAL reads as doubles and casts.
  EXPECT_REFUSAL(write("index_2_64.off", replaced(off, "\n3 0 2 1\n", "\n3 0 2 18446744073709551616\n")),
                 Error_code::UNREADABLE_FILE, "line 11: a vertex index '18446744073709551616' is too large");
  EXPECT_REFUSAL(write("index_1e300.off", replaced(off, "\n3 0 2 1\n", "\n3 0 2 1e300\n")),
                 Error_code::UNREADABLE_FILE, "line 11: '1e300' is not a vertex index (a non-negative integer)");
  EXPECT_REFUSAL(write("index_4e9.off", replaced(off, "\n3 0 2 1\n", "\n3 0 2 4000000000\n")),
                 Error_code::UNREADABLE_FILE, "face 0 refers to vertex 4000000000, but the file has 8 vertices");
  EXPECT_REFUSAL(write("index_negative.off", replaced(off, "\n3 0 2 1\n", "\n3 0 2 -1\n")),
                 Error_code::UNREADABLE_FILE, "line 11: a vertex index '-1' is negative");
  EXPECT_REFUSAL(write("index_zero.obj", replaced(obj, "f 1 3 2", "f 0 3 2")), Error_code::UNREADABLE_FILE,
                 "line 10: face 1 refers to vertex 0: OBJ indices start at 1");
  EXPECT_REFUSAL(write("index_back.obj", replaced(obj, "f 1 3 2", "f -9 3 2")), Error_code::UNREADABLE_FILE,
                 "face 1 refers to vertex -9, 9 back, but only 8 vertices come before it");
  EXPECT_REFUSAL(write("index_range.ply", replaced(ply, "\n3 0 2 1\n", "\n3 0 2 300\n")),
                 Error_code::UNREADABLE_FILE, "line 19: face 0 refers to vertex 300, but the file has 8 vertices");
  EXPECT_REFUSAL(write("uchar_300.ply", replaced(ply, "\n3 0 2 1\n", "\n300 0 2 1\n")),
                 Error_code::UNREADABLE_FILE, "line 19: the length of list 'vertex_indices' '300'");

  // Malformed numbers and keywords CGAL accepts.
  EXPECT_REFUSAL(write("number_1.0.0.off", replaced(off, "\n2 3 4\n", "\n2 1.0.0 4\n")), Error_code::UNREADABLE_FILE,
                 "line 9: '1.0.0' is not a number");
  EXPECT_REFUSAL(write("hex_number.obj", replaced(obj, "v 2 3 4", "v 2 0x3 4")), Error_code::UNREADABLE_FILE,
                 "line 8: '0x3' is not a number");
  EXPECT_REFUSAL(write("enloop.stl", replaced(stl, "endloop", "enloop")), Error_code::UNREADABLE_FILE,
                 "line 7: expected 'endloop' after the three vertices of facet 0 (a facet is a triangle), found 'enloop'");
  EXPECT_REFUSAL(write("mixed_case.stl", replaced(stl, "vertex", "verteX")), Error_code::UNREADABLE_FILE,
                 "line 4: expected 'vertex' as corner 0 of facet 0, found 'verteX'");
  EXPECT_REFUSAL(write("four_vertices.stl", replaced(stl, "    endloop", "      vertex 0 0 0\n    endloop")),
                 Error_code::UNREADABLE_FILE, "found 'vertex'");
  EXPECT_REFUSAL(write("format.ply", replaced(ply, "format ascii 1.0", "fromat ascii 1.0")), Error_code::UNREADABLE_FILE,
                 "line 2: expected 'format' after 'ply', found 'fromat'");
  EXPECT_REFUSAL(write("format_kind.ply", replaced(ply, "format ascii 1.0", "format asci 1.0")), Error_code::UNREADABLE_FILE,
                 "line 2: 'asci' is not a PLY format");
  EXPECT_REFUSAL(write("keyword.obj", replaced(obj, "f 1 3 2", "fa 1 3 2")), Error_code::UNREADABLE_FILE,
                 "line 10: unknown keyword 'fa'");
  EXPECT_REFUSAL(write("line_element.obj", obj + "l 1 2\n"), Error_code::UNREADABLE_FILE,
                 "line 22: a line element ('l') is not part of a closed surface");
  EXPECT_REFUSAL(write("control_bytes.off", replaced(off, "\n2 3 4\n", std::string("\n2 3\x01\x7f 4\n"))),
                 Error_code::UNREADABLE_FILE, "line 9: '3\\x01\\x7f' is not a number");

  // Trailing bytes.
  EXPECT_REFUSAL(write("trailing.off", off + "garbage\n"), Error_code::UNREADABLE_FILE,
                 "line 23: unexpected 'garbage' after the last of the 12 faces the header declares");
  EXPECT_REFUSAL(write("trailing.stl", stl + "solid second\n"), Error_code::UNREADABLE_FILE,
                 "unexpected 'solid' after 'endsolid' (one solid per file)");
  EXPECT_REFUSAL(write("trailing_binary.stl", binary_stl_bytes(b) + "xyz"), Error_code::UNREADABLE_FILE,
                 "byte 80: the header declares 12 facets, which take 84 + 50 x 12 = 684 bytes, but the file has 687 (3 bytes follow the last facet)");
  EXPECT_REFUSAL(write("trailing_binary.ply", binary_ply_bytes(b) + "xyz"), Error_code::UNREADABLE_FILE,
                 "3 bytes follow the last element the header declares");
  EXPECT_REFUSAL(write("trailing.ply", ply + "1 2 3\n"), Error_code::UNREADABLE_FILE,
                 "line 31: unexpected '1' after the last element the header declares");

  // Truncation.
  EXPECT_REFUSAL(write("ends_in_vertices.off", off.substr(0, off.find("\n2 3 4\n") + 1)), Error_code::UNREADABLE_FILE,
                 "line 2: the header declares 8 vertices, but the rest of the file (");
  EXPECT_REFUSAL(write("ends_in_faces.off", off.substr(0, off.find("3 2 7 6"))), Error_code::UNREADABLE_FILE,
                 "line 19: the file ends after 9 of the 12 faces the header declares");
  EXPECT_REFUSAL(write("no_endsolid.stl", stl.substr(0, stl.find("endsolid"))), Error_code::UNREADABLE_FILE,
                 "the file ends after 12 facets without 'endsolid'");
  const std::string binary_ply = binary_ply_bytes(b);
  EXPECT_REFUSAL(write("truncated_binary.ply", binary_ply.substr(0, binary_ply.size() - 3)), Error_code::UNREADABLE_FILE,
                 "byte 508: list 'vertex_indices' of 'face' element 11 declares 3 items, but the file has only 2 more");

  // Counts that the file has no room for: refused before anything is allocated.
  EXPECT_REFUSAL(write("huge_face_count.off", "OFF\n0 100000000 0\n"), Error_code::UNREADABLE_FILE,
                 "line 2: the header declares 100000000 faces, but the file has room for at most 0 after its 0 vertices");
  EXPECT_REFUSAL(write("huge_faces_24_bytes.off", "OFF\n8 100000000 0\n0 0 0\n"), Error_code::UNREADABLE_FILE,
                 "line 2: the header declares 8 vertices, but the rest of the file (6 bytes) has room for at most 1");
  EXPECT_REFUSAL(write("huge_counts.off", replaced(off, "8 12 0", "8 100000000 0")), Error_code::UNREADABLE_FILE,
                 "the header declares 100000000 faces, but the file has room for at most");
  EXPECT_REFUSAL(write("huge_face.off", replaced(off, "\n3 0 2 1\n", "\n100000000 0 2 1\n")), Error_code::UNREADABLE_FILE,
                 "line 11: face 0 declares 100000000 vertices, but the line has only 3 more numbers");
  EXPECT_REFUSAL(write("huge_vertices.ply", replaced(ply, "element vertex 8", "element vertex 1000000000")),
                 Error_code::UNREADABLE_FILE, "line 4: the header declares 1000000000 'vertex' elements, but the 144 bytes after the header have room for at most 24");
  std::string huge_stl = binary_stl_bytes(b);
  huge_stl.replace(80, 4, std::string("\xff\xff\xff\xff", 4));
  EXPECT_REFUSAL(write("huge_count_binary.stl", huge_stl), Error_code::UNREADABLE_FILE,
                 "byte 80: the header declares 4294967295 facets");
  std::string huge_list = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  for(int k = 0; k < 9; ++k) put(huge_list, float(k == 3 || k == 7 ? 1 : 0));
  put(huge_list, std::uint32_t(4026531840u)); // items that would take 16 GB
  for(int k = 0; k < 3; ++k) put(huge_list, std::int32_t(k));
  EXPECT_REFUSAL(write("huge_list_binary.ply", huge_list), Error_code::UNREADABLE_FILE,
                 "list 'vertex_indices' of 'face' element 0 declares 4026531840 items, but the file has only 3 more");

  // Not a regular file: a device would never end, a pipe would block the opening.
  std::filesystem::remove(work + "dev_zero.stl");
  std::filesystem::create_symlink("/dev/zero", work + "dev_zero.stl");
  EXPECT_REFUSAL(work + "dev_zero.stl", Error_code::UNREADABLE_FILE, "is not a regular file");

  // What is accepted: the variants the readers document.
  Mesh mesh;
  expect_solid(write("counts_on_keyword_line.off", replaced(off, "OFF\n8 12 0", "OFF 8 12")), mesh);
  expect_solid(write("coloured_faces.off", replaced(off, "\n3 0 2 1\n", "\n3 0 2 1 255 0 0\n")), mesh);
  expect_solid(write("upper_case.stl", replaced(replaced(stl, "solid test", "SOLID test"), "endsolid", "ENDSOLID")), mesh);
  const S3::Solid_input_report r =
    expect_solid(write("corners.obj", replaced(replaced(obj, "f 1 3 2", "vt 0 0\nvn 0 0 -1\nf 1/1/1 3//1 -7/1"),
                                               "# written", "o box\ng part\ns off\nusemtl m\n# written")), mesh);
  SWEEP_CHECK(r.number_of_faces == 12 && r.number_of_vertices == 8);
}

// The memory a tiny file with huge counts makes a reader take: read in a child process, whose
// maximum resident size (getrusage through wait4) must stay below 64 MB; CGAL 5.5 took 2.35 GB
// for the first one.
void test_memory_ceiling()
{
  struct Case { std::string file, bytes; };
  std::string huge_stl = binary_stl_bytes(box());
  huge_stl.replace(80, 4, std::string("\xff\xff\xff\x7f", 4));
  const std::vector<Case> cases = {
    {"tiny_huge_faces.off", "OFF\n3 100000000 0\n"},
    {"tiny_huge_corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n100000000 0 1 2\n"},
    {"tiny_huge_vertices.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty double x\n"
                               "property double y\nproperty double z\nend_header\n"},
    {"tiny_huge_facets.stl", huge_stl},
    {"tiny_box.off", off_text(box())}}; // the baseline: a well-formed file
  for(const Case& c : cases)
  {
    const std::string path = write(c.file, c.bytes);
    std::cout.flush();
    const pid_t pid = fork();
    if(pid == 0)
    {
      Mesh mesh;
      int status = 2;
      try { S3::read_solid(path, mesh); status = 0; }
      catch(const S3::Sweep_error&) { status = 1; }
      catch(...) { status = 3; }
      _exit(status);
    }
    int status = 0;
    struct rusage usage;
    SWEEP_CHECK(pid > 0 && wait4(pid, &status, 0, &usage) == pid);
    const double megabytes = double(usage.ru_maxrss) / 1024.0; // ru_maxrss is in kilobytes on Linux
    std::cout << "  " << c.file << " (" << c.bytes.size() << " bytes): exit " << WEXITSTATUS(status)
              << ", max resident " << megabytes << " MB" << std::endl;
    SWEEP_CHECK(WIFEXITED(status));
    SWEEP_CHECK(WEXITSTATUS(status) == (c.file == "tiny_box.off" ? 0 : 1));
    SWEEP_CHECK(megabytes < 64);
  }
}

// ---------------------------------------------------------------- self-intersection test

// The surface of the cube [0,n]^3, each side an n x n grid of unit squares split in two: exact
// integer coordinates, so that a vertex moved within its side keeps the side exactly planar.
Mesh grid_box(int n)
{
  Mesh m;
  std::map<std::array<int, 3>, Mesh::Vertex_index> at;
  const auto vertex = [&](std::array<int, 3> p) {
    const auto found = at.find(p);
    if(found != at.end()) return found->second;
    return at[p] = m.add_vertex(Point_3(p[0], p[1], p[2]));
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int level : {0, n})
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j)
        {
          std::array<Mesh::Vertex_index, 4> q;
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for(int c = 0; c < 4; ++c)
          {
            std::array<int, 3> p;
            p[axis] = level;
            p[(axis + 1) % 3] = i + di[c];
            p[(axis + 2) % 3] = j + dj[c];
            q[c] = vertex(p);
          }
          if(level == 0) std::swap(q[1], q[3]); // outward
          m.add_face(q[0], q[1], q[2]);
          m.add_face(q[0], q[2], q[3]);
        }
  return m;
}

// A cylinder of radius 1 and height 2, `around` x `rows` quads split in two, fans on the caps.
Mesh grid_cylinder(int around, int rows)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> ring;
  for(int r = 0; r <= rows; ++r)
    for(int a = 0; a < around; ++a)
    {
      const double t = 2 * CGAL_PI * a / around;
      ring.push_back(m.add_vertex(Point_3(std::cos(t), std::sin(t), 2.0 * r / rows)));
    }
  const auto at = [&](int r, int a) { return ring[r * around + (a % around)]; };
  for(int r = 0; r < rows; ++r)
    for(int a = 0; a < around; ++a)
    {
      m.add_face(at(r, a), at(r, a + 1), at(r + 1, a + 1));
      m.add_face(at(r, a), at(r + 1, a + 1), at(r + 1, a));
    }
  const Mesh::Vertex_index bottom = m.add_vertex(Point_3(0, 0, 0)), top = m.add_vertex(Point_3(0, 0, 2));
  for(int a = 0; a < around; ++a)
  {
    m.add_face(bottom, at(0, a + 1), at(0, a));
    m.add_face(top, at(rows, a), at(rows, a + 1));
  }
  return m;
}

// internal::surface_self_intersects() (the validation's test) answers as PMP::does_self_intersect()
// on a family of damaged surfaces: vertices of a grid box moved within their side by multiples of
// a quarter (exactly coplanar folds and overlaps) or out of it, vertices of a cylinder moved a
// little, a lot, or through the opposite wall. Seeds fixed; both answers must be common.
void test_self_intersection_family()
{
  std::mt19937 random(20261218);
  const auto unit = [&random]() { return double(random()) / 4294967296.0; }; // [0, 1), same on every platform
  std::size_t intersecting = 0, cases = 0, disagreements = 0;
  for(int c = 0; c < 240; ++c)
  {
    Mesh m = c % 2 == 0 ? grid_box(6 + c % 5) : grid_cylinder(24 + c % 7, 8 + c % 3);
    const std::size_t moved = 1 + random() % 3;
    for(std::size_t k = 0; k < moved; ++k)
    {
      const Mesh::Vertex_index v(random() % m.number_of_vertices());
      const Point_3 p = m.point(v);
      if(c % 2 == 0)
      {
        // Within the side when the vertex is inside one (one coordinate 0 or n, the others not).
        const int n = 6 + c % 5;
        std::array<double, 3> x = {p.x(), p.y(), p.z()};
        int on = 0;
        for(double xi : x) on += (xi == 0 || xi == n) ? 1 : 0;
        for(double& xi : x)
        {
          const bool fixed = on == 1 && (xi == 0 || xi == n) && random() % 4 != 0; // mostly in the plane
          if(!fixed) xi += 0.25 * (int(random() % 17) - 8);
        }
        m.point(v) = Point_3(x[0], x[1], x[2]);
      }
      else
      {
        const int how = int(random() % 3);
        const double reach = how == 0 ? 0.08 : how == 1 ? 0.6 : 0.;
        m.point(v) = how == 2 ? Point_3(-1.2 * p.x(), -1.2 * p.y(), p.z()) // through the opposite wall
                              : Point_3(p.x() + reach * (2 * unit() - 1), p.y() + reach * (2 * unit() - 1),
                                        p.z() + reach * (2 * unit() - 1));
      }
    }
    const bool pmp = PMP::does_self_intersect(m);
    const bool ours = S3::internal::surface_self_intersects(m);
    if(pmp != ours && disagreements++ < 3)
      std::cerr << "case " << c << ": PMP says " << pmp << ", the validation's test " << ours << std::endl;
    intersecting += pmp ? 1 : 0;
    ++cases;
  }
  SWEEP_CHECK(disagreements == 0);
  std::cout << "  " << intersecting << " of " << cases << " damaged surfaces intersect themselves" << std::endl;
  SWEEP_CHECK(intersecting >= cases / 5 && intersecting <= cases - cases / 5);

  // Large enough for the parallel paths (more than 2000 clusters of 16 triangles), whole and
  // with one vertex pushed through the opposite wall.
  Mesh large = grid_cylinder(400, 60);
  SWEEP_CHECK(!PMP::does_self_intersect(large) && !S3::internal::surface_self_intersects(large));
  const Mesh::Vertex_index pushed(400 * 30 + 17);
  large.point(pushed) = Point_3(-1.2 * large.point(pushed).x(), -1.2 * large.point(pushed).y(), large.point(pushed).z());
  SWEEP_CHECK(PMP::does_self_intersect(large) && S3::internal::surface_self_intersects(large));

  // Undamaged, and the two triangles of a pillow (one triangle twice, folded onto itself).
  SWEEP_CHECK(!S3::internal::surface_self_intersects(grid_box(7)));
  SWEEP_CHECK(!S3::internal::surface_self_intersects(grid_cylinder(40, 10)));
  Mesh pillow;
  const auto a = pillow.add_vertex(Point_3(0, 0, 0)), b = pillow.add_vertex(Point_3(1, 0, 0)),
             d = pillow.add_vertex(Point_3(0, 1, 0));
  pillow.add_face(a, b, d);
  pillow.add_face(a, d, b);
  SWEEP_CHECK(PMP::does_self_intersect(pillow) && S3::internal::surface_self_intersects(pillow));
}

} // namespace

int main()
{
  std::filesystem::remove_all(work);
  std::filesystem::create_directories(work);
  std::cout << "box and repairs" << std::endl;
  test_box_and_repairs();
  std::cout << "every format" << std::endl;
  test_every_format();
  std::cout << "refusals" << std::endl;
  test_refusals();
  test_topology_refusals();
  std::cout << "hostile input" << std::endl;
  test_hostile_input();
  std::cout << "memory ceiling" << std::endl;
  test_memory_ceiling();
  std::cout << "polygon soup" << std::endl;
  test_soup_function();
  std::cout << "bundled solids" << std::endl;
  test_bundled_solids();
  std::cout << "self-intersection test" << std::endl;
  test_self_intersection_family();
  return sweep_test::finish("test_solid_input");
}
