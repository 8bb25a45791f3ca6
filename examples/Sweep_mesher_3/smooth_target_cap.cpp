// The target cap of a circle lofted to a seven-lobed star (lobes +-25 % of the radius), in the
// parameter spaces of its caps: the source cap's quadrilateral mesh mapped by the least-squares
// affine map of eq. (14) folds where the star's lobes dip in; the target smoothing unfolds it
// (Laplacian untangling, or the harmonic map and Knupp's untangling when that is not enough) and
// keeps every boundary node where the star put it. Writes both meshes as SVG pictures, folded
// quadrilaterals red: the manual's figure.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Quad_mesh_of_uv_domain.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_projection.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Target_cap_smoothing.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
namespace SW = CGAL::Sweep_3;

// The source cap lies in the plane z = 0 of its parameters.
struct Flat_cap
{
  typedef ::Point_2 Point_2;
  typedef ::Point_3 Point_3;
  Point_3 point(const Point_2& p) const { return Point_3(p.x(), p.y(), 0.); }
};

// Whether a corner of the quadrilateral (counterclockwise in uv) turns the wrong way or is flat:
// the quadrilateral is folded.
bool folded(const std::vector<Eigen::Vector2d>& uv, const std::array<std::size_t, 4>& q)
{
  for(int c = 0; c < 4; ++c)
  {
    const Eigen::Vector2d &prev = uv[q[(c + 3) % 4]], &here = uv[q[c]], &next = uv[q[(c + 1) % 4]];
    const Eigen::Vector2d a = next - here, b = prev - here;
    if(a[0] * b[1] - a[1] * b[0] <= 0) return true;
  }
  return false;
}

std::size_t write_svg(const std::string& file, const SW::Cap_quad_mesh& cap, const std::vector<Eigen::Vector2d>& uv,
                      const std::string& title)
{
  const double scale = 150, margin = 1.35;
  std::ofstream out(file);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 2 * margin * scale << "\" height=\""
      << 2 * margin * scale + 24 << "\">\n<text x=\"8\" y=\"18\" font-family=\"sans-serif\" font-size=\"15\">" << title
      << "</text>\n<g transform=\"translate(" << margin * scale << " " << margin * scale + 24 << ") scale(" << scale << " "
      << -scale << ")\" stroke=\"black\" stroke-width=\"" << 1. / scale << "\">\n";
  std::size_t count = 0;
  for(const auto& q : cap.quads)
  {
    const bool bad = folded(uv, q);
    count += bad;
    out << "<polygon fill=\"" << (bad ? "#e04030" : "#d8e4f0") << "\" fill-opacity=\"" << (bad ? 0.8 : 1.) << "\" points=\"";
    for(std::size_t v : q) out << uv[v][0] << ',' << uv[v][1] << ' ';
    out << "\"/>\n";
  }
  out << "</g>\n</svg>\n";
  return count;
}

int main(int argc, char** argv)
{
  const std::string prefix = argc > 1 ? argv[1] : "target_cap";
  const double pi = std::acos(-1.), lobe = 0.25;
  const int lobes = 7, nodes = 64;

  // The source cap: the unit disc, meshed by the cap mesher with 64 boundary nodes.
  std::vector<Point_2> circle;
  for(int i = 0; i < nodes; ++i) circle.emplace_back(std::cos(2 * pi * i / nodes), std::sin(2 * pi * i / nodes));
  CGAL::Surface_mesh<Point_3> disc;
  SW::make_quad_mesh_of_uv_domain(disc, std::vector<std::vector<Point_2>>{circle}, 2 * pi / nodes, Flat_cap());
  const auto uv_map = disc.property_map<CGAL::Surface_mesh<Point_3>::Vertex_index, Point_2>("v:uv").first;
  const SW::Cap_quad_mesh source = SW::make_cap_quad_mesh(disc, disc.points(), uv_map, K());

  // The target's boundary nodes: each source node at the same angle on the star
  // r = 1 + 0.25 cos(7 theta).
  std::vector<std::vector<Eigen::Vector2d>> target_boundary(source.boundary_loops.size());
  std::vector<Eigen::Vector2d> from, to;
  for(std::size_t l = 0; l < source.boundary_loops.size(); ++l)
    for(std::size_t v : source.boundary_loops[l])
    {
      const double angle = std::atan2(source.uv[v][1], source.uv[v][0]);
      target_boundary[l].push_back((1 + lobe * std::cos(lobes * angle)) * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      from.push_back(source.uv[v]);
      to.push_back(target_boundary[l].back());
    }

  // Eq. (14): the interior nodes by the least-squares affine map of the boundary nodes.
  if(write_svg(prefix + "_source.svg", source, source.uv, "source cap") != 0) return 1;
  std::vector<Eigen::Vector2d> target_uv = SW::target_cap_parameters(source, target_boundary, SW::fit_parametric_affine_map(from, to));
  const std::size_t folded_projected = write_svg(prefix + "_projected.svg", source, target_uv, "projected by eq. (14)");

  const std::vector<bool> outside(target_uv.size(), false);
  const SW::Target_smoothing_report report =
    SW::smooth_target_cap_parameters(source, target_uv, outside, SW::Target_smoothing::WHEN_NEEDED);
  const std::size_t folded_smoothed = write_svg(prefix + "_smoothed.svg", source, target_uv, "after the target smoothing");

  std::cout << source.quads.size() << " quadrilaterals: " << folded_projected << " folded after the projection, "
            << folded_smoothed << " after the smoothing (worst scaled Jacobian in uv " << report.min_before << " -> "
            << report.min_after << ")" << std::endl;
  // The picture is only worth showing if the projection folds and the smoothing unfolds.
  return folded_projected > 0 && folded_smoothed == 0 && report.folded_after == 0 ? 0 : 1;
}
