// Analytic swept solids for the tests: a source cap over the unit disc or an annulus of its
// parameter space, one periodic band phi(s, t) per loop, and a target cap.
#ifndef SWEEP_TEST_LOFTS_H
#define SWEEP_TEST_LOFTS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3.h>
#include <CGAL/Sweep_mesher_3/Periodic_band_sides.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <vector>

namespace sweep_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef std::function<Point_3(const Point_2&)> Surface_function;
typedef CGAL::Sweep_3::Function_surface_3<K, Surface_function> Surface;
typedef CGAL::Sweep_mesher_3<Surface> Mesher;
typedef Mesher::Hexahedral_mesh Hex_mesh;

const double pi = std::acos(-1.);

inline Point_3 to_point(const Eigen::Vector3d& v) { return Point_3(v[0], v[1], v[2]); }
inline Eigen::Vector3d to_vector(const Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

/// One boundary loop of the caps: the loop lies at |uv| = uv_radius in the source parameter
/// space, its band is phi(s, t) and its node at band parameter s has target parameter target_uv(s).
struct Loft_loop
{
  double uv_radius;
  Surface_function band; // Point_2(s, t) -> Point_3
  std::function<Point_2(double s)> target_uv;
  std::function<double(const Eigen::Vector2d&)> s_of_uv; // band parameter of a source boundary node
};

struct Loft
{
  Surface_function source, target;
  std::vector<Loft_loop> loops; // outer loop first
};

/// Band parameter s in [0, 1) of a source boundary node on a circle of the parameter space.
inline double band_parameter_of_uv(const Eigen::Vector2d& uv)
{
  const double s = std::atan2(uv[1], uv[0]) / (2 * pi);
  return s < 0 ? s + 1 : s;
}

/// Sweeps `loft` from `source_mesh` (which must carry "v:uv") with m intervals (with
/// `layers_only`, `mesher.mesh_layers()` instead of `mesher.mesh()`: not optimized).
inline Hex_mesh sweep(const Loft& loft, const Surface_mesh& source_mesh, std::size_t m, Mesher& mesher,
                      std::size_t sides_per_band = 4, bool layers_only = false)
{
  mesher.set_source_cap(source_mesh);
  const auto uv = source_mesh.property_map<Surface_mesh::Vertex_index, Point_2>("v:uv").first;
  const CGAL::Sweep_3::Cap_quad_mesh cap = CGAL::Sweep_3::make_cap_quad_mesh(source_mesh, source_mesh.points(), uv, K());
  std::vector<std::vector<Point_2>> target_loops;
  for(const auto& boundary_loop : cap.boundary_loops)
  {
    const double radius = cap.uv[boundary_loop.front()].norm();
    const Loft_loop* loop = &loft.loops.front();
    for(const Loft_loop& candidate : loft.loops)
      if(std::abs(candidate.uv_radius - radius) < std::abs(loop->uv_radius - radius)) loop = &candidate;
    std::vector<double> s;
    for(std::size_t v : boundary_loop) s.push_back(loop->s_of_uv ? loop->s_of_uv(cap.uv[v]) : band_parameter_of_uv(cap.uv[v]));
    target_loops.emplace_back();
    for(double si : s) target_loops.back().push_back(loop->target_uv(si));
    mesher.add_linking_band(CGAL::Sweep_3::make_periodic_band_sides(Surface(loop->band), s, s,
                                                                    CGAL::Sweep_3::uniform_levels(m), sides_per_band, K()));
  }
  mesher.set_target_cap(Surface(loft.target), target_loops);
  return layers_only ? mesher.mesh_layers() : mesher.mesh();
}

inline Point_2 unit_circle(double s) { return Point_2(std::cos(2 * pi * s), std::sin(2 * pi * s)); }

/// An affine family: level t is x -> L(t) x + c(t) applied to the planar source disc of
/// radius R; the target parameterization is rotated by `target_uv_rotation` in uv, so that its
/// parameters differ from the source's by a rotation.
struct Affine_family
{
  std::function<Eigen::Matrix3d(double)> linear;
  std::function<Eigen::Vector3d(double)> translation;
  double radius = 1.;
  double target_uv_rotation = 0.;

  Eigen::Vector3d image(const Eigen::Vector3d& x, double t) const { return linear(t) * x + translation(t); }

  Loft loft() const
  {
    const Affine_family f = *this;
    const auto disc = [f](double u, double v) { return Eigen::Vector3d(f.radius * u, f.radius * v, 0.); };
    const Eigen::Rotation2Dd rotate(target_uv_rotation);
    Loft l;
    l.source = [disc](const Point_2& p) { return to_point(disc(p.x(), p.y())); };
    l.target = [f, disc, rotate](const Point_2& p) {
      const Eigen::Vector2d q = rotate * Eigen::Vector2d(p.x(), p.y());
      return to_point(f.image(disc(q[0], q[1]), 1.));
    };
    Loft_loop outer;
    outer.uv_radius = 1.;
    outer.band = [f, disc](const Point_2& st) {
      return to_point(f.image(disc(std::cos(2 * pi * st.x()), std::sin(2 * pi * st.x())), st.y()));
    };
    outer.target_uv = [rotate](double s) {
      const Eigen::Vector2d q = rotate.inverse() * Eigen::Vector2d(std::cos(2 * pi * s), std::sin(2 * pi * s));
      return Point_2(q[0], q[1]);
    };
    l.loops.push_back(outer);
    return l;
  }
};

inline Eigen::Matrix3d rotation_about_z(double angle)
{
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

/// Lagrange interpolation through (0, a0), (1/2, a_half), (1, a1).
inline double quadratic_through(double a0, double a_half, double a1, double t)
{
  return a0 * (1 - t) * (1 - 2 * t) + 4 * a_half * t * (1 - t) + a1 * t * (2 * t - 1);
}

/// Paper example 4: elliptical sections of varying size, the caps rotated 90 degrees about the
/// axis, the middle section circular. The source parameter space is the source ellipse itself
/// (semi-axes `source_semi_axes`), so that an O-grid of it is not stretched.
const double source_semi_axes[2] = {1.2, 0.8};
inline Loft elliptic_loft(double height = 4.)
{
  const double a0 = source_semi_axes[0], b0 = source_semi_axes[1], a1 = 1.05, b1 = 0.7, r_half = 0.9;
  Loft l;
  l.source = [=](const Point_2& p) { return Point_3(p.x(), p.y(), 0.); };
  l.target = [=](const Point_2& p) {
    return to_point(rotation_about_z(pi / 2) * Eigen::Vector3d(a1 / a0 * p.x(), b1 / b0 * p.y(), 0.)
                    + Eigen::Vector3d(0, 0, height));
  };
  Loft_loop outer;
  outer.uv_radius = 1.;
  outer.band = [=](const Point_2& st) {
    const double s = st.x(), t = st.y();
    const double a = quadratic_through(a0, r_half, a1, t), b = quadratic_through(b0, r_half, b1, t);
    return to_point(rotation_about_z(pi / 2 * t) * Eigen::Vector3d(a * std::cos(2 * pi * s), b * std::sin(2 * pi * s), 0.)
                    + Eigen::Vector3d(0, 0, height * t));
  };
  outer.target_uv = [=](double s) { return Point_2(a0 * std::cos(2 * pi * s), b0 * std::sin(2 * pi * s)); };
  outer.s_of_uv = [=](const Eigen::Vector2d& uv) { return band_parameter_of_uv(Eigen::Vector2d(uv[0] / a0, uv[1] / b0)); };
  l.loops.push_back(outer);
  return l;
}

/// A unit cylinder of height H whose caps are the graphs z = bottom(x, y) and z = H + top(x, y).
inline Loft cylinder_between_graphs(std::function<double(double, double)> bottom,
                                    std::function<double(double, double)> top, double height)
{
  Loft l;
  l.source = [=](const Point_2& p) { return Point_3(p.x(), p.y(), bottom(p.x(), p.y())); };
  l.target = [=](const Point_2& p) { return Point_3(p.x(), p.y(), height + top(p.x(), p.y())); };
  Loft_loop outer;
  outer.uv_radius = 1.;
  outer.band = [=](const Point_2& st) {
    const double x = std::cos(2 * pi * st.x()), y = std::sin(2 * pi * st.x()), t = st.y();
    return Point_3(x, y, (1 - t) * bottom(x, y) + t * (height + top(x, y)));
  };
  outer.target_uv = unit_circle;
  l.loops.push_back(outer);
  return l;
}

/// An annulus inner_radius <= r <= 1 swept along z by `height` while twisting by `twist`.
inline Loft twisted_annulus(double inner_radius, double height, double twist)
{
  Loft l;
  l.source = [](const Point_2& p) { return Point_3(p.x(), p.y(), 0.); };
  l.target = [=](const Point_2& p) {
    return to_point(rotation_about_z(twist) * Eigen::Vector3d(p.x(), p.y(), 0.) + Eigen::Vector3d(0, 0, height));
  };
  for(double r : {1., inner_radius})
  {
    Loft_loop loop;
    loop.uv_radius = r;
    loop.band = [=](const Point_2& st) {
      const double s = st.x(), t = st.y();
      return to_point(rotation_about_z(twist * t) * Eigen::Vector3d(r * std::cos(2 * pi * s), r * std::sin(2 * pi * s), 0.)
                      + Eigen::Vector3d(0, 0, height * t));
    };
    loop.target_uv = [r](double s) { return Point_2(r * std::cos(2 * pi * s), r * std::sin(2 * pi * s)); };
    l.loops.push_back(loop);
  }
  return l;
}

/// A copy of `mesh` with every face reversed (uv kept).
inline Surface_mesh reversed_copy(const Surface_mesh& mesh)
{
  Surface_mesh out;
  auto uv_out = out.add_property_map<Surface_mesh::Vertex_index, Point_2>("v:uv").first;
  const auto uv_in = mesh.property_map<Surface_mesh::Vertex_index, Point_2>("v:uv").first;
  std::vector<Surface_mesh::Vertex_index> image(mesh.number_of_vertices());
  for(auto v : mesh.vertices())
  {
    image[v] = out.add_vertex(mesh.point(v));
    uv_out[image[v]] = uv_in[v];
  }
  for(auto f : mesh.faces())
  {
    std::vector<Surface_mesh::Vertex_index> corners;
    for(auto v : mesh.vertices_around_face(mesh.halfedge(f))) corners.push_back(image[v]);
    std::reverse(corners.begin(), corners.end());
    out.add_face(corners);
  }
  return out;
}

} // namespace sweep_test

#endif
