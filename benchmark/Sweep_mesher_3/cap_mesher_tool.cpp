// The C++ side of compare_cap_mesher_with_gmsh.py.
//
//   cap_mesher_tool export SOLID.off OUT.loops
//       sweeps the solid with the default options and writes its source cap's boundary loops,
//       projected on the cap's best-fit plane, with the element size used (the caps that the
//       quad mesher meets in the solid tests);
//   cap_mesher_tool mesh IN.loops OUT.off [REPEATS]
//       meshes the loops with make_quad_mesh_of_uv_domain(), writes the quads (z = 0) and prints
//       "quads <n> seconds <best wall time of REPEATS runs>".
//
// .loops format: a size line ("uniform h" or "graded h0 c g x y" for h = min(h0, c + g |p - (x, y)|)),
// the number of loops, then for each loop its number of nodes and one "u v" line per node.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_of_uv_domain.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>
#include <CGAL/make_sweep_mesh_3.h>

#include <Eigen/Eigenvalues>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace SW = CGAL::Sweep_3;

namespace {

struct Flat_cap
{
  Point_3 point(const Point_2& p) const { return Point_3(p.x(), p.y(), 0); }
};

struct Size_spec
{
  bool graded = false;
  double h0 = 0, c = 0, g = 0, x = 0, y = 0;
  double operator()(const Point_2& p) const
  {
    if(!graded) return h0;
    return std::min(h0, c + g * std::hypot(p.x() - x, p.y() - y));
  }
};

int export_cap(const std::string& solid_file, const std::string& out_file)
{
  Mesh solid;
  SW::read_solid(solid_file, solid);
  SW::Solid_sweep_report report;
  const SW::Hexahedral_mesh_3<Point_3> hexahedra =
    CGAL::make_sweep_mesh_3(solid, CGAL::parameters::validate_input(false).sweep_report(report));
  // Border edges of the source cap's quads: directed edges without their reverse.
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  for(const auto& q : hexahedra.boundary_quads())
    if(q.tag == SW::Boundary_tag::SOURCE_CAP)
      for(int i = 0; i < 4; ++i) ++edges[{q.vertices[i], q.vertices[(i + 1) % 4]}];
  std::map<std::size_t, std::size_t> next;
  for(const auto& e : edges)
    if(!edges.count({e.first.second, e.first.first})) next[e.first.first] = e.first.second;
  // Best-fit plane of the border nodes.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for(const auto& n : next) centre += Eigen::Vector3d(hexahedra.points()[n.first].x(), hexahedra.points()[n.first].y(),
                                                      hexahedra.points()[n.first].z());
  centre /= double(next.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(const auto& n : next)
  {
    const Point_3& p = hexahedra.points()[n.first];
    const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - centre;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d e1 = eigen.eigenvectors().col(2), e2 = eigen.eigenvectors().col(1);
  std::vector<std::vector<Point_2>> loops;
  std::map<std::size_t, bool> visited;
  for(const auto& n : next)
  {
    if(visited[n.first]) continue;
    loops.emplace_back();
    for(std::size_t v = n.first; !visited[v]; v = next[v])
    {
      visited[v] = true;
      const Point_3& p = hexahedra.points()[v];
      const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - centre;
      loops.back().push_back(Point_2(d.dot(e1), d.dot(e2)));
    }
  }
  std::ofstream out(out_file);
  out << std::setprecision(17) << "uniform " << report.element_size << "\n" << loops.size() << "\n";
  for(const auto& loop : loops)
  {
    out << loop.size() << "\n";
    for(const Point_2& p : loop) out << p.x() << " " << p.y() << "\n";
  }
  std::cout << "loops " << loops.size() << " nodes " << next.size() << " size " << report.element_size << "\n";
  return out ? 0 : 1;
}

int mesh_cap(const std::string& loops_file, const std::string& out_file, int repeats)
{
  std::ifstream in(loops_file);
  std::string kind;
  Size_spec size;
  in >> kind;
  if(kind == "uniform") in >> size.h0;
  else if(kind == "graded") { size.graded = true; in >> size.h0 >> size.c >> size.g >> size.x >> size.y; }
  else { std::cerr << loops_file << ": unknown size kind " << kind << "\n"; return 1; }
  std::size_t loop_count = 0;
  in >> loop_count;
  std::vector<std::vector<Point_2>> loops(loop_count);
  for(auto& loop : loops)
  {
    std::size_t n = 0;
    in >> n;
    for(std::size_t i = 0; i < n; ++i)
    {
      double u, v;
      in >> u >> v;
      loop.push_back(Point_2(u, v));
    }
  }
  if(!in) { std::cerr << loops_file << ": cannot read the loops\n"; return 1; }
  Mesh mesh;
  double best = HUGE_VAL;
  for(int r = 0; r < repeats; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    SW::make_quad_mesh_of_uv_domain(mesh, loops, size, Flat_cap());
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::ofstream out(out_file);
  out << std::setprecision(17);
  CGAL::IO::write_OFF(out, mesh);
  std::cout << "quads " << mesh.number_of_faces() << " seconds " << best << "\n";
  return out ? 0 : 1;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    const std::string mode = argc > 1 ? argv[1] : "";
    if(mode == "export" && argc == 4) return export_cap(argv[2], argv[3]);
    if(mode == "mesh" && (argc == 4 || argc == 5)) return mesh_cap(argv[2], argv[3], argc == 5 ? std::stoi(argv[4]) : 5);
    std::cerr << "usage: cap_mesher_tool export SOLID OUT.loops | mesh IN.loops OUT.off [REPEATS]\n";
    return 2;
  }
  catch(const std::exception& e)
  {
    std::cerr << "cap_mesher_tool: " << e.what() << "\n";
    return 1;
  }
}
