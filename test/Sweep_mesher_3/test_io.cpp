// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writers (VTU, MSH 4.1, MEDIT), their atomic replacement of files and the conversion to a
// Linear_cell_complex, on a hand-made 3x2x2 structured hexahedral mesh. The files written here
// are read back by independent readers in checks/io_readback.py (ctest: io_readback).
#undef NDEBUG

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/write_hexahedral_mesh.h>
#include <CGAL/Sweep_mesher_3/Linear_cell_complex_conversion.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/Simple_cartesian.h>

#include "sweep_test_checks.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The mesh uses a different kernel than the LCC so that the conversion goes through
// Cartesian_converter.
typedef CGAL::Simple_cartesian<double>::Point_3 Point;
typedef CGAL::Sweep_3::Hexahedral_mesh_3<Point> Mesh;
typedef CGAL::Linear_cell_complex_for_combinatorial_map<3, 3> LCC;
typedef CGAL::Sweep_3::Boundary_tag Tag;
typedef CGAL::Sweep_3::IO::Cell_scalar_field Field;
using CGAL::Sweep_3::Error_code;
using CGAL::Sweep_3::Sweep_error;

constexpr std::size_t NX = 3, NY = 2, NZ = 2;

Mesh::Index grid_vertex(std::size_t i, std::size_t j, std::size_t k)
{
  return i + (NX + 1) * (j + (NY + 1) * k);
}

// A 3x2x2 box whose vertices are moved by small irrational amounts, so that the coordinates
// need all 17 significant digits and the cells are not axis-aligned.
Mesh make_box_mesh()
{
  Mesh mesh;
  for(std::size_t k = 0; k <= NZ; ++k)
    for(std::size_t j = 0; j <= NY; ++j)
      for(std::size_t i = 0; i <= NX; ++i)
      {
        const double s = static_cast<double>(i + 2 * j + 3 * k);
        const double x = static_cast<double>(i), y = static_cast<double>(j), z = static_cast<double>(k);
        mesh.points().push_back(Point(0.7 * x + 0.03 * std::sin(std::sqrt(2.) * s),
                                      std::sqrt(0.5) * y + 0.02 * std::cos(std::sqrt(3.) * s),
                                      z / 3. + 0.01 * std::sin(std::sqrt(5.) * s) + 1e-3 * std::acos(-1.)));
      }

  for(std::size_t k = 0; k < NZ; ++k)
    for(std::size_t j = 0; j < NY; ++j)
      for(std::size_t i = 0; i < NX; ++i)
      {
        const std::size_t h = mesh.hexahedra().size();
        const Mesh::Hexahedron c{{ grid_vertex(i, j, k), grid_vertex(i + 1, j, k),
                                   grid_vertex(i + 1, j + 1, k), grid_vertex(i, j + 1, k),
                                   grid_vertex(i, j, k + 1), grid_vertex(i + 1, j, k + 1),
                                   grid_vertex(i + 1, j + 1, k + 1), grid_vertex(i, j + 1, k + 1) }};
        mesh.hexahedra().push_back(c);
        auto add = [&](std::size_t a, std::size_t b, std::size_t cc, std::size_t d, Tag tag, std::size_t patch) {
          mesh.boundary_quads().push_back(Mesh::Boundary_quad{ {{ c[a], c[b], c[cc], c[d] }}, tag, patch, h });
        };
        // Outward orientations for the VTK node order (bottom face normal points inward).
        if(k == 0)      add(0, 3, 2, 1, Tag::SOURCE_CAP, 0);
        if(k == NZ - 1) add(4, 5, 6, 7, Tag::TARGET_CAP, 0);
        if(i == 0)      add(0, 4, 7, 3, Tag::LINKING_SIDE, 0);
        if(i == NX - 1) add(1, 2, 6, 5, Tag::LINKING_SIDE, 1);
        if(j == 0)      add(0, 1, 5, 4, Tag::LINKING_SIDE, 2);
        if(j == NY - 1) add(3, 7, 6, 2, Tag::LINKING_SIDE, 3);
      }
  return mesh;
}

typedef std::array<double, 3> Vec;
Vec to_vec(const Point& p) { return {{ p.x(), p.y(), p.z() }}; }
Vec to_vec(const LCC::Point& p) { return {{ p.x(), p.y(), p.z() }}; }
Vec sub(const Vec& a, const Vec& b) { return {{ a[0] - b[0], a[1] - b[1], a[2] - b[2] }}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Newell's normal of a polygon (right-hand rule) and its centroid.
template <class Range>
void newell(const Range& polygon, Vec& normal, Vec& centroid)
{
  normal = {{ 0, 0, 0 }};
  centroid = {{ 0, 0, 0 }};
  const std::size_t n = polygon.size();
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec& p = polygon[i];
    const Vec& q = polygon[(i + 1) % n];
    normal[0] += (p[1] - q[1]) * (p[2] + q[2]);
    normal[1] += (p[2] - q[2]) * (p[0] + q[0]);
    normal[2] += (p[0] - q[0]) * (p[1] + q[1]);
    for(int d = 0; d < 3; ++d)
      centroid[d] += p[d] / static_cast<double>(n);
  }
}

Vec hexahedron_centroid(const Mesh& mesh, std::size_t h)
{
  Vec c{{ 0, 0, 0 }};
  for(std::size_t v : mesh.hexahedra()[h])
    for(int d = 0; d < 3; ++d)
      c[d] += to_vec(mesh.point(v))[d] / 8.;
  return c;
}

void check_box_mesh_itself(const Mesh& mesh)
{
  SWEEP_CHECK(mesh.number_of_vertices() == (NX + 1) * (NY + 1) * (NZ + 1));
  SWEEP_CHECK(mesh.number_of_hexahedra() == NX * NY * NZ);
  SWEEP_CHECK(mesh.boundary_quads().size() == 2 * (NX * NY + NY * NZ + NX * NZ));
  // The writers' tests are only meaningful if the hand-made quads really face outward.
  for(const auto& quad : mesh.boundary_quads())
  {
    std::vector<Vec> polygon;
    for(std::size_t v : quad.vertices)
      polygon.push_back(to_vec(mesh.point(v)));
    Vec normal, centroid;
    newell(polygon, normal, centroid);
    SWEEP_CHECK(dot(normal, sub(centroid, hexahedron_centroid(mesh, quad.hexahedron))) > 0);
  }
}

// For the python checker: the exact content every reader must find in the three files.
void write_expected_content(const std::string& filename, const Mesh& mesh, const Field& field)
{
  std::ofstream out(filename);
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "points " << mesh.number_of_vertices() << '\n';
  for(const Point& p : mesh.points())
    out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "hexahedra " << mesh.number_of_hexahedra() << '\n';
  for(const auto& c : mesh.hexahedra())
  {
    for(std::size_t i = 0; i < 8; ++i)
      out << c[i] << (i < 7 ? ' ' : '\n');
  }
  out << "quads " << mesh.boundary_quads().size() << '\n';
  for(const auto& quad : mesh.boundary_quads())
    out << quad.vertices[0] << ' ' << quad.vertices[1] << ' ' << quad.vertices[2] << ' '
        << quad.vertices[3] << ' ' << static_cast<int>(quad.tag) << '\n';
  out << "cell_field " << field.name << ' ' << field.values.size() << '\n';
  for(double value : field.values)
    out << value << '\n';
  SWEEP_CHECK(out.good());
}

std::string file_content(const std::string& filename)
{
  std::ifstream in(filename, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool exists(const std::string& filename) { return std::filesystem::exists(filename); }

// Runs `write`, which must throw Sweep_error(IO_ERROR) whose message contains `needle`.
template <class Write>
void check_io_error(Write write, const std::string& needle, const char* what)
{
  bool thrown = false;
  try { write(); }
  catch(const Sweep_error& e)
  {
    thrown = true;
    const std::string message = e.what();
    if(e.code() != Error_code::IO_ERROR)
      sweep_test::report("error code is IO_ERROR", __FILE__, __LINE__, std::string(what) + ": " + message);
    if(message.find(needle) == std::string::npos)
      sweep_test::report("message names the cause", __FILE__, __LINE__,
                         std::string(what) + ": \"" + message + "\" lacks \"" + needle + "\"");
  }
  if(!thrown)
    sweep_test::report("Sweep_error thrown", __FILE__, __LINE__, what);
}

void test_writers(const Mesh& mesh)
{
  Field jacobian{ "scaled_jacobian", {} };
  for(std::size_t h = 0; h < mesh.number_of_hexahedra(); ++h)
    jacobian.values.push_back(1. - std::sqrt(2.) * 1e-3 * static_cast<double>(h));

  const auto ascii = CGAL::Sweep_3::IO::File_encoding::ASCII;
  CGAL::Sweep_3::IO::write_hexahedral_mesh("io_box.vtu", mesh, { jacobian }, ascii);
  CGAL::Sweep_3::IO::write_hexahedral_mesh("io_box.msh", mesh, {}, ascii);
  CGAL::Sweep_3::IO::write_hexahedral_mesh("io_box.mesh", mesh);
  write_expected_content("io_box_expected.txt", mesh, jacobian);
  // The binary forms (the default), read back by io_readback_binary against the same content.
  CGAL::Sweep_3::IO::write_hexahedral_mesh("io_box_binary.vtu", mesh, { jacobian });
  CGAL::Sweep_3::IO::write_hexahedral_mesh("io_box_binary.msh", mesh);
  CGAL::Sweep_3::IO::write_hexahedral_mesh("io_box_binary.mesh", mesh);
  write_expected_content("io_box_binary_expected.txt", mesh, jacobian);
  SWEEP_CHECK(file_content("io_box_binary.vtu").find("<AppendedData encoding=\"raw\">") != std::string::npos);
  SWEEP_CHECK(file_content("io_box_binary.vtu").find("format=\"ascii\"") == std::string::npos);
  SWEEP_CHECK(file_content("io_box_binary.msh").rfind("$MeshFormat\n4.1 1 8\n", 0) == 0);
  SWEEP_CHECK(file_content("io_box_binary.vtu").size() < file_content("io_box.vtu").size());
  // (The binary MSH of this 36-node box is larger than its text: small tags take 1-2 characters
  // as text and 8 bytes as size_t; coordinates take 8 bytes against up to 24 characters.)
  SWEEP_CHECK(exists("io_box.vtu") && exists("io_box.msh") && exists("io_box.mesh"));
  SWEEP_CHECK(file_content("io_box.vtu").find("Name=\"scaled_jacobian\"") != std::string::npos);
  SWEEP_CHECK(file_content("io_box.msh").rfind("$MeshFormat\n4.1 0 8\n", 0) == 0);
  SWEEP_CHECK(file_content("io_box.mesh").rfind("MeshVersionFormatted 2\n", 0) == 0);

  // The extension is matched case-insensitively.
  CGAL::Sweep_3::IO::write_hexahedral_mesh("io_case.MSH", mesh, {}, ascii);
  CGAL::Sweep_3::IO::write_hexahedral_mesh("io_case.Mesh", mesh);
  SWEEP_CHECK(file_content("io_case.MSH") == file_content("io_box.msh"));
  SWEEP_CHECK(file_content("io_case.Mesh") == file_content("io_box.mesh"));
  std::filesystem::remove("io_case.MSH");
  std::filesystem::remove("io_case.Mesh");

  // To a stream: the same bytes as to a file; a failed stream and a bad mesh are errors.
  {
    std::ostringstream vtu, msh, medit;
    CGAL::Sweep_3::IO::write_VTU(vtu, mesh, { jacobian }, ascii);
    CGAL::Sweep_3::IO::write_MSH(msh, mesh);
    CGAL::Sweep_3::IO::write_MEDIT(medit, mesh);
    SWEEP_CHECK(vtu.str() == file_content("io_box.vtu"));
    SWEEP_CHECK(msh.str() == file_content("io_box_binary.msh"));
    SWEEP_CHECK(medit.str() == file_content("io_box.mesh"));
    std::ostringstream failed;
    failed.setstate(std::ios::badbit);
    check_io_error([&] { CGAL::Sweep_3::IO::write_MEDIT(failed, mesh); },
                   "the output stream failed while write_MEDIT() wrote to it", "failed stream");
    Mesh out_of_range = mesh;
    out_of_range.hexahedra()[2][0] = 999;
    std::ostringstream unused;
    check_io_error([&] { CGAL::Sweep_3::IO::write_VTU(unused, out_of_range); }, "hexahedron 2 refers to vertex 999",
                   "bad mesh to a stream");
  }

  // A directory that does not exist: an error naming the path, and nothing created.
  const std::string missing_directory = "io_no_such_directory";
  const std::string in_missing_directory = missing_directory + "/io_box.vtu";
  for(const char* extension : { ".vtu", ".msh", ".mesh" })
  {
    const std::string path = missing_directory + "/io_box" + extension;
    check_io_error([&] { CGAL::Sweep_3::IO::write_hexahedral_mesh(path, mesh); }, path,
                   "missing directory");
    SWEEP_CHECK(!exists(path));
  }
  SWEEP_CHECK(!exists(missing_directory));

  // Unknown or missing extension.
  check_io_error([&] { CGAL::Sweep_3::IO::write_hexahedral_mesh("io_box.xyz", mesh); },
                 "unknown output format '.xyz' for file 'io_box.xyz'", "unknown extension");
  SWEEP_CHECK(!exists("io_box.xyz"));
  check_io_error([&] { CGAL::Sweep_3::IO::write_hexahedral_mesh("io_box", mesh); },
                 "has no extension", "no extension");
  SWEEP_CHECK(!exists("io_box"));

  // Failed writes over existing files leave the old bytes in place.
  const std::string keep_vtu = "io_keep.vtu", keep_msh = "io_keep.msh", keep_mesh = "io_keep.mesh";
  CGAL::Sweep_3::IO::write_VTU(keep_vtu, mesh, { jacobian });
  CGAL::Sweep_3::IO::write_MSH(keep_msh, mesh);
  CGAL::Sweep_3::IO::write_MEDIT(keep_mesh, mesh);
  const std::string old_vtu = file_content(keep_vtu), old_msh = file_content(keep_msh),
                    old_mesh = file_content(keep_mesh);
  SWEEP_CHECK(!old_vtu.empty() && !old_msh.empty() && !old_mesh.empty());

  Field too_short = jacobian;
  too_short.values.pop_back();
  check_io_error([&] { CGAL::Sweep_3::IO::write_VTU(keep_vtu, mesh, { too_short }); },
                 "cell field 'scaled_jacobian' has 11 values but the mesh has 12 hexahedra",
                 "field size mismatch");
  check_io_error([&] { CGAL::Sweep_3::IO::write_hexahedral_mesh(keep_msh, mesh, { too_short }); },
                 keep_msh, "field size mismatch (msh)");
  Field not_finite = jacobian;
  not_finite.values[3] = std::numeric_limits<double>::quiet_NaN();
  check_io_error([&] { CGAL::Sweep_3::IO::write_VTU(keep_vtu, mesh, { not_finite }); },
                 "non-finite value at hexahedron 3", "non-finite field value");

  Mesh broken = mesh;
  broken.hexahedra()[5][2] = 1000;
  check_io_error([&] { CGAL::Sweep_3::IO::write_MSH(keep_msh, broken); },
                 "hexahedron 5 refers to vertex 1000", "out-of-range index");
  Mesh not_finite_mesh = mesh;
  not_finite_mesh.points()[7] = Point(0, std::numeric_limits<double>::infinity(), 0);
  check_io_error([&] { CGAL::Sweep_3::IO::write_MEDIT(keep_mesh, not_finite_mesh); },
                 "vertex 7 has a non-finite coordinate", "non-finite coordinate");

  // A failure after the temporary file has been written to (here an exception before
  // commit()) must also leave the destination alone and remove the temporary.
  try
  {
    CGAL::Sweep_3::IO::internal::Atomic_output_file file(keep_vtu);
    file.stream() << "half written";
    throw std::runtime_error("simulated failure while writing");
  }
  catch(const std::runtime_error&) {}

  SWEEP_CHECK(file_content(keep_vtu) == old_vtu);
  SWEEP_CHECK(file_content(keep_msh) == old_msh);
  SWEEP_CHECK(file_content(keep_mesh) == old_mesh);

  // A successful write replaces the file.
  CGAL::Sweep_3::IO::write_VTU(keep_vtu, mesh);
  SWEEP_CHECK(file_content(keep_vtu) != old_vtu);
  SWEEP_CHECK(file_content(keep_vtu).find("CellData") == std::string::npos);

  // No temporary file may survive any of the above.
  std::size_t leftovers = 0;
  for(const auto& entry : std::filesystem::directory_iterator("."))
    if(entry.path().filename().string().find(".tmp-") != std::string::npos)
    {
      ++leftovers;
      std::cerr << "left-over temporary file: " << entry.path() << std::endl;
    }
  SWEEP_CHECK(leftovers == 0);
  for(const std::string& f : { keep_vtu, keep_msh, keep_mesh })
    std::filesystem::remove(f);
}

// CGAL's own convention, which the conversion follows: a positively oriented tetrahedron
// built by make_tetrahedron() (as import_from_triangulation_3() does) has faces whose
// right-hand normals point into the cell.
bool lcc_faces_point_inward(const LCC& lcc)
{
  bool all_inward = true;
  for(auto d = lcc.darts().begin(); d != lcc.darts().end(); ++d)
  {
    std::vector<Vec> polygon;
    LCC::Dart_const_handle f = d;
    do { polygon.push_back(to_vec(lcc.point(f))); f = lcc.next(f); } while(f != LCC::Dart_const_handle(d));
    Vec normal, centroid;
    newell(polygon, normal, centroid);
    const Vec cell_centroid = to_vec(lcc.barycenter<3>(d));
    if(!(dot(normal, sub(cell_centroid, centroid)) > 0))
      all_inward = false;
  }
  return all_inward;
}

void test_lcc_convention()
{
  LCC tetrahedron;
  const LCC::Point p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0), p3(0, 0, 1);
  SWEEP_CHECK(CGAL::orientation(p0, p1, p2, p3) == CGAL::POSITIVE);
  tetrahedron.make_tetrahedron(p0, p1, p2, p3);
  SWEEP_CHECK(lcc_faces_point_inward(tetrahedron));

  // One hexahedron built with the documented permutation: the returned dart lies in the face
  // (h0, h5, h6, h1) = VTK (c0, c4, c5, c1), starting at c0.
  const Mesh mesh = make_box_mesh();
  const auto& c = mesh.hexahedra().front();
  LCC hexahedron;
  auto p = [&](std::size_t i) { return LCC::Point(mesh.point(c[i]).x(), mesh.point(c[i]).y(), mesh.point(c[i]).z()); };
  const LCC::Dart_handle d = hexahedron.make_hexahedron(p(0), p(1), p(2), p(3), p(7), p(4), p(5), p(6));
  SWEEP_CHECK(hexahedron.point(d) == p(0));
  SWEEP_CHECK(hexahedron.point(hexahedron.next(d)) == p(4));
  SWEEP_CHECK(hexahedron.point(hexahedron.next(hexahedron.next(d))) == p(5));
  SWEEP_CHECK(hexahedron.point(hexahedron.previous(d)) == p(1));
  SWEEP_CHECK(lcc_faces_point_inward(hexahedron));
  SWEEP_CHECK(hexahedron.is_valid());
}

void test_lcc_conversion(const Mesh& mesh)
{
  LCC lcc;
  const std::size_t created = CGAL::Sweep_3::convert_to_linear_cell_complex(mesh, lcc);
  SWEEP_CHECK(created == NX * NY * NZ);
  SWEEP_CHECK(lcc.is_valid());
  SWEEP_CHECK(lcc.one_dart_per_cell<3>().size() == NX * NY * NZ);
  SWEEP_CHECK(lcc.number_of_darts() == 24 * NX * NY * NZ);
  SWEEP_CHECK(lcc.number_of_vertex_attributes() == mesh.number_of_vertices());
  // Shared vertex attributes alone would give this count; the combinatorial 0-cells only
  // merge if the sewing is right.
  SWEEP_CHECK(lcc.one_dart_per_cell<0>().size() == mesh.number_of_vertices());
  SWEEP_CHECK(lcc.one_dart_per_cell<2>().size() ==
              mesh.boundary_quads().size() + (6 * mesh.number_of_hexahedra() - mesh.boundary_quads().size()) / 2);

  std::size_t three_free_darts = 0;
  for(auto d = lcc.darts().begin(); d != lcc.darts().end(); ++d)
    if(lcc.is_free<3>(d))
      ++three_free_darts;
  SWEEP_CHECK(three_free_darts == 4 * mesh.boundary_quads().size());
  SWEEP_CHECK(lcc_faces_point_inward(lcc));

  // The points are the mesh's (converted from another kernel without loss).
  std::size_t matched = 0;
  for(auto v = lcc.vertex_attributes().begin(); v != lcc.vertex_attributes().end(); ++v)
    for(const Point& q : mesh.points())
      if(v->point().x() == q.x() && v->point().y() == q.y() && v->point().z() == q.z())
      { ++matched; break; }
  SWEEP_CHECK(matched == mesh.number_of_vertices());

  // Appending a second copy adds disconnected cells: the complex is not cleared.
  SWEEP_CHECK(CGAL::Sweep_3::convert_to_linear_cell_complex(mesh, lcc) == NX * NY * NZ);
  SWEEP_CHECK(lcc.is_valid());
  SWEEP_CHECK(lcc.one_dart_per_cell<3>().size() == 2 * NX * NY * NZ);
  SWEEP_CHECK(lcc.one_dart_per_cell<0>().size() == 2 * mesh.number_of_vertices());
}

} // namespace

int main()
{
  const Mesh mesh = make_box_mesh();
  check_box_mesh_itself(mesh);
  test_writers(mesh);
  test_lcc_convention();
  test_lcc_conversion(mesh);
  return sweep_test::finish("test_io");
}
