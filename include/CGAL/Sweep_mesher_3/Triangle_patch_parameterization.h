// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_TRIANGLE_PATCH_PARAMETERIZATION_H
#define CGAL_SWEEP_MESHER_3_TRIANGLE_PATCH_PARAMETERIZATION_H

#include <CGAL/license/Sweep_mesher_3.h>

// The parameterization stage for triangulated solids: a face (patch) of a closed triangle mesh
// becomes a model of ParametricSurface_3.
// - a cap (a disc, or a disc with holes) is mapped onto the unit disc, only the outer loop fixed;
// - a linking face (a disc with four corners) onto the unit square, corners fixed;
// - a smooth annular band is cut along a seam (a shortest edge path between its two loops)
//   into a disc whose four corners are the seam ends, then mapped onto the unit square.
// The patch is copied into its own Surface_mesh (the seam vertices of a band are duplicated in
// that copy: no CGAL::Seam_mesh, so that the copy is a plain disc for the parameterizers, the
// AABB tree and PMP::locate alike). Every uv map is checked to be bijective; when a method
// fails the next one of a list is tried, and the one used is reported.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Uv_triangle_grid.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Parameterization_solver_traits.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/intersections.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// A method of `CGAL::Surface_mesh_parameterization` that maps a patch onto its fixed border
/// (unit circle or unit square); `Triangle_patch_parameterization_options::parameterizers`
/// lists the ones to try, in order.
enum class Patch_parameterizer
{
  /// a planar cap's own plane coordinates (an isometry, scaled to the cap's size), used first
  /// for caps that are planar to `Triangle_patch_parameterization_options::planar_tolerance`
  PLANE_PROJECTION,
  MEAN_VALUE,                  ///< Floater's mean value coordinates (weights always positive)
  TUTTE_BARYCENTRIC,           ///< Tutte's uniform weights (`Barycentric_mapping_parameterizer_3`)
  DISCRETE_AUTHALIC,           ///< `Discrete_authalic_parameterizer_3` (weights may be negative)
  DISCRETE_CONFORMAL,          ///< cotangent weights (`Discrete_conformal_map_parameterizer_3`; negative on obtuse triangles)
  /// mean value coordinates on a copy whose holes are closed by a fan around their centroid:
  /// a disc without holes, so the map is one to one (positive weights, convex border)
  MEAN_VALUE_HOLES_FILLED,
  TUTTE_BARYCENTRIC_HOLES_FILLED ///< Tutte's weights on a copy whose holes are closed by a fan
};

/// \ingroup PkgSweepMesher3Surfaces
/// The name of a parameterizer in messages ("mean value", "Tutte barycentric", ...).
/// \param method the parameterizer to name
inline std::string to_string(Patch_parameterizer method)
{
  switch(method)
  {
    case Patch_parameterizer::PLANE_PROJECTION: return "plane projection";
    case Patch_parameterizer::MEAN_VALUE: return "mean value";
    case Patch_parameterizer::TUTTE_BARYCENTRIC: return "Tutte barycentric";
    case Patch_parameterizer::DISCRETE_AUTHALIC: return "discrete authalic";
    case Patch_parameterizer::DISCRETE_CONFORMAL: return "discrete conformal";
    case Patch_parameterizer::MEAN_VALUE_HOLES_FILLED: return "mean value (holes filled)";
    case Patch_parameterizer::TUTTE_BARYCENTRIC_HOLES_FILLED: return "Tutte barycentric (holes filled)";
  }
  return "unknown";
}

/// \ingroup PkgSweepMesher3Surfaces
/// The parameter domain of a `Triangle_patch_surface_3`.
enum class Patch_domain
{
  UNIT_DISC,   ///< a cap: the outer loop on the unit circle (center 0, radius 1), holes inside
  /// a planar cap in its plane's coordinates: centered at the vertices' centroid, scaled so the
  /// farthest vertex is at distance 1; shapes are kept, so quads meshed in uv keep their shape
  PLANAR_CAP,
  UNIT_SQUARE, ///< a linking face: \f$ [0,1]^2 \f$, the four corners at the square's corners
  /// a band cut along a seam: \f$ [0,1]^2 \f$, s (= u) along the loops, t (= v) from the first
  /// loop (t = 0) to the second (t = 1); the two copies of the seam are s = 0 and s = 1
  SEAMED_BAND
};

/// \ingroup PkgSweepMesher3Surfaces
/// Which copy of a vertex of the seam of a band `Triangle_patch_surface_3::uv_of()` returns.
enum class Seam_copy
{
  AT_S_0, ///< the copy on the side s = 0 (also the only copy of a vertex off the seam)
  AT_S_1  ///< the copy on the side s = 1
};

/// \ingroup PkgSweepMesher3Surfaces
/// Options of `parameterize_cap_patch()`, `parameterize_linking_patch()` and
/// `parameterize_band_patch()`.
struct Triangle_patch_parameterization_options
{
  /// The parameterizers tried in order until one gives a bijective uv map. The "holes filled"
  /// variants only apply to caps with holes (they are skipped elsewhere: they would repeat the
  /// plain method). Mean value comes first: it is one to one on a disc; on a disc with holes
  /// its free hole loops may fold, which the filled variant cannot.
  std::vector<Patch_parameterizer> parameterizers = {
    Patch_parameterizer::MEAN_VALUE, Patch_parameterizer::MEAN_VALUE_HOLES_FILLED,
    Patch_parameterizer::TUTTE_BARYCENTRIC, Patch_parameterizer::TUTTE_BARYCENTRIC_HOLES_FILLED,
    Patch_parameterizer::DISCRETE_AUTHALIC};
  /// A uv triangle is degenerate when its signed area is at most this times the area of the
  /// uv domain (\f$ \pi \f$ for the disc, 1 for the square), flipped when it is negative.
  double min_relative_uv_area = 1e-12;
  /// A cap is planar, and parameterized by its plane coordinates, when every vertex lies within
  /// this distance, relative to the cap's bounding-box diagonal, of the plane through the
  /// centroid normal to the area-weighted normal; 0 disables the plane projection. The default
  /// covers the rounding of a float STL file (6e-8 of the coordinates) of a part placed 100 sizes
  /// away (at 1e-9, and at 1e-6 on vertices moved by 1e-6, such planar caps were parameterized
  /// as curved ones, and the bent sheet clamp got inverted hexahedra); a nearly planar cap is
  /// projected only when the projection is one to one, and evaluated on its own triangles.
  double planar_tolerance = 1e-5;
  /// `point()` accepts a uv at most this far (in uv units, the domain has size 1) outside the
  /// triangulated domain and evaluates the closest point of the domain; farther it throws.
  /// The triangulated disc is the polygon inscribed in the unit circle: a point of the circle
  /// between two border vertices is outside by the sagitta, about
  /// \f$ \Delta\theta^2 / 8 \f$, which this default does not cover.
  double outside_tolerance = 1e-9;
  /// How messages name the patch, e.g. "face 3".
  std::string patch_name = "the patch";
};

/// \ingroup PkgSweepMesher3Surfaces
/// One parameterizer tried on a patch, and what came out.
struct Patch_parameterization_attempt
{
  Patch_parameterizer method = Patch_parameterizer::MEAN_VALUE; ///< the parameterizer
  bool accepted = false;                   ///< `true` when the uv map is bijective (and was kept)
  std::size_t flipped_triangles = 0;       ///< uv triangles of negative signed area
  std::size_t degenerate_triangles = 0;    ///< uv triangles of (nearly) zero area, see `min_relative_uv_area`
  std::size_t crossing_loop_edges = 0;     ///< pairs of border edges that cross in uv (folded hole loops)
  std::string solver_message;              ///< the `Error_code` message of CGAL when it failed, else empty

  /// e.g. "mean value: 3 flipped, 0 degenerate uv triangles, 0 crossing border edges"
  std::string summary() const
  {
    std::ostringstream out;
    out << to_string(method) << ": ";
    if(!solver_message.empty())
      out << solver_message;
    else
      out << flipped_triangles << " flipped, " << degenerate_triangles << " degenerate uv triangles, "
          << crossing_loop_edges << " crossing border edges";
    return out.str();
  }
};

namespace internal {

// Surface_mesh vertex property map of uv as the points (u, v, 0) the AABB tree and locate need.
template <class Mesh, class Point_2, class Point_3>
struct Uv_as_point_3_map
{
  typedef typename Mesh::Vertex_index key_type;
  typedef Point_3 value_type;
  typedef Point_3 reference;
  typedef boost::readable_property_map_tag category;

  typename Mesh::template Property_map<typename Mesh::Vertex_index, Point_2> uv;

  friend Point_3 get(const Uv_as_point_3_map& map, key_type v)
  {
    const Point_2& p = map.uv[v];
    return Point_3(p.x(), p.y(), 0);
  }
};

} // namespace internal

template <class Point_3_> class Triangle_patch_surface_3;

namespace internal {
template <class Point_3> struct Triangle_patch_steps;
template <class Point_3> struct Triangle_patch_builder;
}

/// \ingroup PkgSweepMesher3Surfaces
/// A face (patch) of a triangle mesh with a bijective uv map onto the unit disc or the unit
/// square. `point()` locates the uv in the parameterized triangles and interpolates their 3D
/// corners barycentrically; the domain is bounded (`point_if_in_domain()`).
/// \cgalModels `ParametricSurface_3`
///
/// Made by `parameterize_cap_patch()`, `parameterize_linking_patch()` or
/// `parameterize_band_patch()`. Copies are cheap and share the (immutable) patch data.
///
/// Orientation: for a patch of an outward-oriented mesh the uv triangles are counterclockwise
/// (the uv normal \f$ e_u \times e_v \f$ points out of the solid).
///
/// \tparam Point_3_ the point type of the `CGAL::Surface_mesh` the patch comes from; its
///         kernel provides `Point_2`
template <class Point_3_>
class Triangle_patch_surface_3
{
public:
  typedef Point_3_ Point_3;                                     ///< a point of the surface
  typedef typename Kernel_traits<Point_3>::Kernel Kernel;       ///< the kernel of `Point_3`
  typedef typename Kernel::Point_2 Point_2;                     ///< a parameter \f$ (u, v) \f$
  typedef CGAL::Surface_mesh<Point_3> Mesh;                     ///< the type of the original mesh and of the patch copy
  typedef typename Mesh::Vertex_index vertex_descriptor;        ///< a vertex (of the original mesh or of the copy)

  /// A border loop of the patch in uv.
  struct Uv_loop
  {
    std::vector<vertex_descriptor> vertices; ///< vertices of the original mesh
    std::vector<Point_2> uv;                 ///< their parameters, same order
  };

  /// \f$ \phi(uv) \f$: the point of the patch with parameter `uv`, interpolated in the uv
  /// triangle that contains `uv` (or the closest one, for a uv at most
  /// `Triangle_patch_parameterization_options::outside_tolerance` outside the domain), or
  /// nothing when `uv` is farther outside the domain than that.
  /// \param uv the parameter
  std::optional<Point_3> point_if_in_domain(const Point_2& uv) const
  {
    std::optional<Point_3> point;
    locate(uv, point);
    return point;
  }

  /// \f$ \phi(uv) \f$, as `point_if_in_domain()`.
  /// \param uv the parameter
  /// \throws Sweep_error with `Error_code::PARAMETER_OUTSIDE_DOMAIN`, naming the patch, when
  ///         `uv` is farther outside the domain than the tolerance
  Point_3 point(const Point_2& uv) const
  {
    std::optional<Point_3> point;
    const double off = locate(uv, point);
    if(point) return *point;
    std::ostringstream msg;
    msg << data_->patch_name << ": parameter (" << uv.x() << ", " << uv.y() << ") is " << off
        << " outside the uv domain (tolerance " << data_->outside_tolerance << ")";
    throw Sweep_error(Error_code::PARAMETER_OUTSIDE_DOMAIN, msg.str());
  }

  /// The parameter of the vertex `v` of the original mesh.
  /// \param v a vertex of the original mesh on this patch
  /// \param copy for a vertex of the seam of a band, which of its two parameters (s = 0 or
  ///        s = 1) to return; ignored for the other vertices
  /// \pre `contains(v)`
  Point_2 uv_of(vertex_descriptor v, Seam_copy copy = Seam_copy::AT_S_0) const
  {
    const auto it = data_->copies.find(std::size_t(v));
    CGAL_precondition_msg(it != data_->copies.end(), "uv_of(): the vertex is not on the patch");
    return data_->uv[it->second[copy == Seam_copy::AT_S_1 ? 1 : 0]];
  }

  /// `true` when `v` (a vertex of the original mesh) is a vertex of the patch.
  /// \param v a vertex of the original mesh
  bool contains(vertex_descriptor v) const { return data_->copies.count(std::size_t(v)) != 0; }

  /// `true` when `v` is on the seam of a band (it then has two parameters, see `uv_of()`).
  /// \param v a vertex of the original mesh
  bool is_seam_vertex(vertex_descriptor v) const
  {
    const auto it = data_->copies.find(std::size_t(v));
    return it != data_->copies.end() && it->second[0] != it->second[1];
  }

  /// The parameter domain.
  Patch_domain domain() const { return data_->domain; }

  /// The border loops in uv, as vertices of the original mesh with their parameters.
  /// - cap: the outer loop first (counterclockwise on the unit circle), then the holes (each
  ///   clockwise in uv); a closed loop lists each vertex once.
  /// - linking face: one loop, counterclockwise, starting at corner 0 (see `corners()`).
  /// - band: two loops, t = 0 first; each lists its vertices by increasing s, from the s = 0
  ///   copy of the seam vertex to its s = 1 copy (the seam vertex is first and last).
  const std::vector<Uv_loop>& border_loops() const { return data_->loops; }

  /// The vertices of the original mesh at (0,0), (1,0), (1,1) and (0,1); for a band these are
  /// the seam ends (twice each); for a cap all four are `vertex_descriptor()`.
  const std::array<vertex_descriptor, 4>& corners() const { return data_->corners; }

  /// The parameterizer whose uv map was kept.
  Patch_parameterizer parameterizer_used() const { return data_->attempts.back().method; }

  /// Every parameterizer tried, in order; the last one is the one kept.
  const std::vector<Patch_parameterization_attempt>& attempts() const { return data_->attempts; }

  /// The copy of the patch (with the seam vertices of a band duplicated) and its real points.
  const Mesh& patch_mesh() const { return data_->mesh; }

  /// The parameter of the vertex `v` of `patch_mesh()`.
  /// \param v a vertex of `patch_mesh()`
  Point_2 uv_of_copy(vertex_descriptor v) const { return data_->uv[v]; }

  /// The vertex of the original mesh that the vertex `v` of `patch_mesh()` copies.
  /// \param v a vertex of `patch_mesh()`
  vertex_descriptor original_vertex(vertex_descriptor v) const { return data_->original[std::size_t(v)]; }

  /// How messages name the patch (`Triangle_patch_parameterization_options::patch_name`).
  const std::string& patch_name() const { return data_->patch_name; }

private:
  // Sets `point` to phi(uv) when `uv` is in the domain or within the tolerance outside it;
  // returns the distance outside the domain (0 inside).
  double locate(const Point_2& uv, std::optional<Point_3>& point) const
  {
    const Data& d = *data_;
    // Inside the triangles: the bucket grid finds the triangle in constant time.
    if(const auto hit = d.grid.locate(CGAL::to_double(uv.x()), CGAL::to_double(uv.y())))
    {
      const auto& t = d.grid_triangles[hit->triangle];
      const Point_3 &a = d.mesh.point(t[0]), &b = d.mesh.point(t[1]), &c = d.mesh.point(t[2]);
      const auto& w = hit->weights;
      point = Point_3(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(), w[0] * a.y() + w[1] * b.y() + w[2] * c.y(),
                      w[0] * a.z() + w[1] * b.z() + w[2] * c.z());
      return 0;
    }
    // Outside (within the tolerance, or not): the closest point of the AABB tree.
    const Point_3 query(uv.x(), uv.y(), 0);
    const auto location = Polygon_mesh_processing::locate_with_AABB_tree(
      query, d.tree, d.mesh, parameters::vertex_point_map(d.uv_as_point_3));
    const Point_3 closest = Polygon_mesh_processing::construct_point(
      location, d.mesh, parameters::vertex_point_map(d.uv_as_point_3));
    const double off = std::sqrt(CGAL::to_double(CGAL::squared_distance(closest, query)));
    if(off <= d.outside_tolerance) point = Polygon_mesh_processing::construct_point(location, d.mesh);
    return off;
  }

  typedef internal::Uv_as_point_3_map<Mesh, Point_2, Point_3> Uv_map_3;
  typedef AABB_face_graph_triangle_primitive<Mesh, Uv_map_3> Primitive;
  typedef AABB_tree<AABB_traits<Kernel, Primitive>> Tree;

  struct Data
  {
    Mesh mesh;
    typename Mesh::template Property_map<vertex_descriptor, Point_2> uv;
    Uv_map_3 uv_as_point_3;
    Tree tree;
    internal::Uv_triangle_grid grid;                               // point location inside the triangles
    std::vector<std::array<vertex_descriptor, 3>> grid_triangles;  // the grid's triangles
    std::vector<vertex_descriptor> original;                       // copy vertex -> original
    std::unordered_map<std::size_t, std::array<vertex_descriptor, 2>> copies; // original -> {s=0, s=1} copies
    std::vector<Uv_loop> loops;
    std::array<vertex_descriptor, 4> corners;
    std::vector<Patch_parameterization_attempt> attempts;
    Patch_domain domain = Patch_domain::UNIT_DISC;
    double outside_tolerance = 1e-9;
    std::string patch_name;
  };

  explicit Triangle_patch_surface_3(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

  friend struct internal::Triangle_patch_steps<Point_3>;
  friend struct internal::Triangle_patch_builder<Point_3>;

  std::shared_ptr<const Data> data_;
};

} // namespace Sweep_3
} // namespace CGAL

// The construction of the patches: copy, parameterizers, bijectivity check (its own header, for
// the length; it needs the class above and is needed by the functions below).
#include <CGAL/Sweep_mesher_3/internal/Solid/Triangle_patch_builder.h>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// The faces of `mesh` whose patch id is `patch`.
/// \tparam Point_3 the point type of the mesh
/// \tparam FacePatchMap a readable property map from the faces of `mesh` to patch ids
/// \param mesh the triangle mesh
/// \param face_patch_map the patch id of every face (e.g. from `PMP::sharp_edges_segmentation()`)
/// \param patch the patch id of the faces to collect
template <class Point_3, class FacePatchMap>
std::vector<typename CGAL::Surface_mesh<Point_3>::Face_index>
faces_of_patch(const CGAL::Surface_mesh<Point_3>& mesh, const FacePatchMap& face_patch_map,
               const typename boost::property_traits<FacePatchMap>::value_type& patch)
{
  std::vector<typename CGAL::Surface_mesh<Point_3>::Face_index> result;
  for(auto f : faces(mesh))
    if(get(face_patch_map, f) == patch) result.push_back(f);
  return result;
}

/// \ingroup PkgSweepMesher3Surfaces
/// Parameterizes a cap (a disc, or a disc with holes) onto the unit disc: the outer loop is
/// placed on the unit circle by arc length (`Circular_border_arc_length_parameterizer_3`), the
/// interior and the hole loops are solved for, trying `options.parameterizers` in order until
/// the uv map is bijective.
/// \tparam Point_3 the point type of the mesh
/// \param mesh a triangle mesh, outward oriented (then the uv triangles are counterclockwise)
/// \param patch_faces the faces of the cap: a connected disc with any number of holes
/// \param options the parameterizers to try, the tolerances and the name used in messages
/// \param outer_loop_vertex a vertex of `mesh` on the outer loop; by default
///        (`vertex_descriptor()`) the loop longest in 3D is the outer one
/// \throws Sweep_error with `Error_code::PARAMETERIZATION_FAILED` when the faces are not a
///         disc with holes, or when no parameterizer gave a bijective map (the message names
///         the patch and gives the flipped triangles of every attempt)
/// \throws Sweep_error with `Error_code::PARAMETERIZATION_FAILED` also when `outer_loop_vertex` is on no border loop of the patch
template <class Point_3>
Triangle_patch_surface_3<Point_3>
parameterize_cap_patch(const CGAL::Surface_mesh<Point_3>& mesh,
                       const std::vector<typename CGAL::Surface_mesh<Point_3>::Face_index>& patch_faces,
                       const Triangle_patch_parameterization_options& options = Triangle_patch_parameterization_options(),
                       typename CGAL::Surface_mesh<Point_3>::Vertex_index outer_loop_vertex =
                         typename CGAL::Surface_mesh<Point_3>::Vertex_index())
{
  internal::Triangle_patch_builder<Point_3> builder(mesh, patch_faces, options);
  return builder.make_cap(patch_faces, outer_loop_vertex);
}

/// \ingroup PkgSweepMesher3Surfaces
/// Parameterizes a linking face (a disc with four corners on its border) onto the unit square
/// with `corners[0..3]` at (0,0), (1,0), (1,1), (0,1) and the border between them placed by
/// arc length (`Square_border_arc_length_parameterizer_3`).
/// \tparam Point_3 the point type of the mesh
/// \param mesh a triangle mesh, outward oriented
/// \param patch_faces the faces of the linking face: a connected disc
/// \param corners four vertices of its border, counterclockwise around the patch seen from
///        outside (the direction of its faces' halfedges along the border)
/// \param options the parameterizers to try, the tolerances and the name used in messages
/// \throws Sweep_error with `Error_code::PARAMETERIZATION_FAILED` when the faces are not a
///         disc or when no parameterizer gave a bijective map
/// \throws Sweep_error with `Error_code::PARAMETERIZATION_FAILED` also when the corners are not on the border loop in that order
template <class Point_3>
Triangle_patch_surface_3<Point_3>
parameterize_linking_patch(const CGAL::Surface_mesh<Point_3>& mesh,
                           const std::vector<typename CGAL::Surface_mesh<Point_3>::Face_index>& patch_faces,
                           const std::array<typename CGAL::Surface_mesh<Point_3>::Vertex_index, 4>& corners,
                           const Triangle_patch_parameterization_options& options = Triangle_patch_parameterization_options())
{
  internal::Triangle_patch_builder<Point_3> builder(mesh, patch_faces, options);
  return builder.make_linking(patch_faces, corners);
}

/// \ingroup PkgSweepMesher3Surfaces
/// Parameterizes a linking face whose left and right sides are the two sides of one crease (a
/// band of one face: the side of a teardrop, or of an extruded profile with a single sharp
/// vertical edge): as a patch it is an annulus, cut along `crease` it is a disc, mapped onto the
/// unit square as `parameterize_linking_patch()` does, its left side (u from 0 to 1 at v = 0)
/// along the crease's copy on the side of the faces left of it, its right side (v = 1) along the
/// other copy. The corners are the crease's ends: `source(crease.front())` at (0,0) and (0,1),
/// `target(crease.back())` at (1,0) and (1,1).
/// \tparam Point_3 the point type of the mesh
/// \param mesh a triangle mesh, outward oriented
/// \param patch_faces the faces of the linking face: a connected annulus
/// \param crease a path of interior edges of the patch from one border loop to the other (the
///        face's left side, from the source cap to the target cap)
/// \param options the parameterizers to try, the tolerances and the name used in messages
/// \throws Sweep_error with `Error_code::PARAMETERIZATION_FAILED` when the cut faces are not a
///         disc or when no parameterizer gave a bijective map
template <class Point_3>
Triangle_patch_surface_3<Point_3>
parameterize_linking_patch_cut_along(const CGAL::Surface_mesh<Point_3>& mesh,
                                     const std::vector<typename CGAL::Surface_mesh<Point_3>::Face_index>& patch_faces,
                                     const std::vector<typename CGAL::Surface_mesh<Point_3>::Halfedge_index>& crease,
                                     const Triangle_patch_parameterization_options& options = Triangle_patch_parameterization_options())
{
  internal::Triangle_patch_builder<Point_3> builder(mesh, patch_faces, options);
  return builder.make_linking_cut_along(patch_faces, crease);
}

/// \ingroup PkgSweepMesher3Surfaces
/// Parameterizes a smooth annular band (two border loops) onto the unit square: the band is
/// cut along a seam, the shortest path of interior edges (Dijkstra, 3D lengths) from the first
/// loop to the second, whose vertices are duplicated in the patch copy; the cut disc is mapped
/// with the seam ends as corners, so that s (= u) runs along the loops (in the direction of
/// the first loop's halfedges of the patch), t (= v) from the first loop (t = 0) to the second
/// (t = 1), and the two copies of the seam are s = 0 and s = 1.
/// \tparam Point_3 the point type of the mesh
/// \param mesh a triangle mesh, outward oriented
/// \param patch_faces the faces of the band: a connected annulus
/// \param options the parameterizers to try, the tolerances and the name used in messages
/// \param first_loop_vertex a vertex of the loop that gets t = 0; by default
///        (`vertex_descriptor()`) the loop met first
/// \throws Sweep_error with `Error_code::PARAMETERIZATION_FAILED` when the faces are not an
///         annulus, when no seam exists, or when no parameterizer gave a bijective map
template <class Point_3>
Triangle_patch_surface_3<Point_3>
parameterize_band_patch(const CGAL::Surface_mesh<Point_3>& mesh,
                        const std::vector<typename CGAL::Surface_mesh<Point_3>::Face_index>& patch_faces,
                        const Triangle_patch_parameterization_options& options = Triangle_patch_parameterization_options(),
                        typename CGAL::Surface_mesh<Point_3>::Vertex_index first_loop_vertex =
                          typename CGAL::Surface_mesh<Point_3>::Vertex_index())
{
  internal::Triangle_patch_builder<Point_3> builder(mesh, patch_faces, options);
  return builder.make_band(patch_faces, first_loop_vertex);
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_TRIANGLE_PATCH_PARAMETERIZATION_H
