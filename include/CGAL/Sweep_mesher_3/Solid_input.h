// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_SOLID_INPUT_H
#define CGAL_SWEEP_MESHER_3_SOLID_INPUT_H

#include <CGAL/license/Sweep_mesher_3.h>

// The first stage of meshing a solid given by its boundary: read a closed triangulated surface
// from an OFF, OBJ, STL (ASCII or binary) or PLY file, repair what can be repaired without
// guessing (merge equal points, drop repeated faces and unused points, triangulate polygons,
// orient the faces outward) and refuse, with a message naming the problem, everything else.
//
// The file is read as a polygon soup by the package's own readers (IO/internal/Read_*.h: CGAL
// 5.5's crash on some PLY headers, accept malformed numbers and indices, and allocate what a
// header declares before checking it), and validated on the soup, before
// CGAL::Polygon_mesh_processing::orient_polygon_soup() gets a chance to hide non-manifold edges
// and vertices by duplicating them (what PMP::IO::read_polygon_mesh() silently does in 5.5.1).

#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Self_intersection_test.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Read_OBJ.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Read_OFF.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Read_PLY.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Read_STL.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/tags.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <new>
#include <numeric>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Solid
/// What `read_solid()` (or `solid_from_polygon_soup()`) read, repaired and measured.
///
/// The repairs counted here are the only ones made; anything else that is wrong with the input
/// is refused with a `Sweep_error`.
struct Solid_input_report
{
  std::string filename; ///< the file as given to `read_solid()`; empty for `solid_from_polygon_soup()`
  /// "OFF", "OBJ", "STL (ASCII)", "STL (binary)" or "PLY"; empty for `solid_from_polygon_soup()`
  std::string format;
  /// vertices as read (an STL reader already merges the equal corners of its facets)
  std::size_t number_of_input_vertices = 0;
  std::size_t number_of_input_faces = 0;     ///< faces (polygons) as read
  std::size_t merged_duplicate_vertices = 0; ///< vertices removed because another one has the same point
  std::size_t removed_duplicate_faces = 0;   ///< faces removed because another one has the same vertices
  std::size_t removed_isolated_vertices = 0; ///< vertices removed because no face uses them
  std::size_t triangulated_faces = 0;        ///< input faces with more than three vertices, triangulated
  bool reoriented = false;                   ///< `true` when the surface was inward oriented and was reversed
  std::size_t number_of_vertices = 0;        ///< vertices of the output mesh
  std::size_t number_of_edges = 0;           ///< edges of the output mesh
  std::size_t number_of_faces = 0;           ///< triangles of the output mesh
  Bbox_3 bbox;                               ///< bounding box of the output mesh
  double bbox_diagonal = 0;                  ///< length of the diagonal of `bbox`
  double volume = 0;                         ///< enclosed volume (as `PMP::volume()`, summed about the box's centre), positive

  /// One line for a user: counts, volume, and every repair that was made.
  std::string summary() const
  {
    std::ostringstream out;
    if(!filename.empty()) out << filename << (format.empty() ? "" : " (" + format + ")") << ": ";
    out << number_of_vertices << " vertices, " << number_of_faces << " triangles, volume " << volume
        << ", bounding-box diagonal " << bbox_diagonal;
    if(merged_duplicate_vertices > 0) out << "; merged " << merged_duplicate_vertices << " duplicate vertices";
    if(removed_duplicate_faces > 0) out << "; removed " << removed_duplicate_faces << " duplicate faces";
    if(removed_isolated_vertices > 0) out << "; removed " << removed_isolated_vertices << " unused vertices";
    if(triangulated_faces > 0) out << "; triangulated " << triangulated_faces << " polygonal faces";
    if(reoriented) out << "; reoriented (the faces were oriented inward)";
    return out.str();
  }
};

/// \ingroup PkgSweepMesher3Solid
/// At most this many pairs of intersecting faces are searched for (and counted in the message)
/// when a surface is found to intersect itself.
constexpr unsigned int maximum_reported_self_intersections = 1000;

namespace internal {

template <class Point_3>
std::string point_string(const Point_3& p)
{
  std::ostringstream out;
  out.precision(10);
  out << "(" << CGAL::to_double(p.x()) << ", " << CGAL::to_double(p.y()) << ", " << CGAL::to_double(p.z()) << ")";
  return out.str();
}

template <class Point_3>
std::string points_edge_string(const Point_3& a, const Point_3& b)
{
  return "from " + point_string(a) + " to " + point_string(b);
}

inline std::string plural(std::size_t n, const std::string& singular, const std::string& plural_form)
{
  return std::to_string(n) + " " + (n == 1 ? singular : plural_form);
}

// Union-find over 0..n-1 with path halving.
struct Union_find
{
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i)
  {
    while(parent[i] != i) { parent[i] = parent[parent[i]]; i = parent[i]; }
    return i;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
  std::vector<std::size_t> parent;
};

// The extension of the last path component, lower case, without the dot; empty if none.
inline std::string lowercase_extension(const std::string& filename)
{
  const std::string name = std::filesystem::path(filename).filename().string();
  const std::size_t dot = name.find_last_of('.');
  if(dot == std::string::npos || dot == 0 || dot + 1 == name.size()) return std::string();
  std::string ext = name.substr(dot + 1);
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The soup checks that orient_polygon_soup() would otherwise paper over.
struct Soup_edge
{
  std::size_t a, b;               // a < b
  std::size_t corner_a, corner_b; // the corners of the face at a and at b
  bool forward;                   // the face runs from a to b
  bool operator<(const Soup_edge& other) const
  {
    return a < other.a || (a == other.a && b < other.b);
  }
};

// Returns whether the closed 2-manifold soup is already consistently oriented (each edge run
// once each way), as files written by CAD systems are: then orient_polygon_soup(), a tenth of
// reading 10^6 triangles, has nothing to do.
template <class Point_3>
bool check_soup_topology(const std::vector<Point_3>& points,
                         const std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<std::size_t> first_corner(polygons.size() + 1, 0);
  for(std::size_t f = 0; f < polygons.size(); ++f) first_corner[f + 1] = first_corner[f] + polygons[f].size();
  std::vector<std::size_t> vertex_of_corner(first_corner.back());

  std::vector<Soup_edge> edges;
  edges.reserve(first_corner.back());
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const std::size_t n = polygons[f].size();
    for(std::size_t k = 0; k < n; ++k)
    {
      const std::size_t i = polygons[f][k], j = polygons[f][(k + 1) % n];
      const std::size_t ci = first_corner[f] + k, cj = first_corner[f] + (k + 1) % n;
      vertex_of_corner[ci] = i;
      if(i < j) edges.push_back(Soup_edge{i, j, ci, cj, true});
      else      edges.push_back(Soup_edge{j, i, cj, ci, false});
    }
  }
  std::sort(edges.begin(), edges.end());

  // The faces around a vertex form one fan when their corners there are joined through the
  // edges they share; border edges are unions of holes.
  Union_find corners(first_corner.back()), border_vertices(points.size());
  std::size_t non_manifold_edges = 0, border_edges = 0;
  bool consistently_oriented = true;
  std::string non_manifold_example, border_example;
  std::vector<bool> on_border(points.size(), false);
  for(std::size_t r = 0; r < edges.size();)
  {
    std::size_t s = r + 1;
    while(s < edges.size() && edges[s].a == edges[r].a && edges[s].b == edges[r].b) ++s;
    const std::size_t count = s - r;
    // Formatted for the first example only: a string per edge was a tenth of reading 10^5 triangles.
    const auto where = [&]() { return points_edge_string(points[edges[r].a], points[edges[r].b]); };
    if(count == 1)
    {
      if(border_edges++ == 0) border_example = where();
      border_vertices.unite(edges[r].a, edges[r].b);
      on_border[edges[r].a] = on_border[edges[r].b] = true;
    }
    else if(count > 2 && non_manifold_edges++ == 0)
      non_manifold_example = where() + " is shared by " + std::to_string(count) + " faces";
    else if(count == 2 && edges[r].forward == edges[r + 1].forward)
      consistently_oriented = false;
    for(std::size_t t = r + 1; t < s; ++t)
    {
      corners.unite(edges[t].corner_a, edges[r].corner_a);
      corners.unite(edges[t].corner_b, edges[r].corner_b);
    }
    r = s;
  }

  std::vector<std::size_t> fan_of_vertex(points.size(), std::size_t(-1));
  std::vector<bool> counted(points.size(), false);
  std::size_t non_manifold_vertices = 0;
  std::string non_manifold_vertex_example;
  for(std::size_t c = 0; c < vertex_of_corner.size(); ++c)
  {
    const std::size_t v = vertex_of_corner[c], fan = corners.find(c);
    if(fan_of_vertex[v] == std::size_t(-1)) fan_of_vertex[v] = fan;
    else if(fan_of_vertex[v] != fan && !counted[v])
    {
      counted[v] = true;
      if(non_manifold_vertices++ == 0) non_manifold_vertex_example = "vertex " + point_string(points[v]);
    }
  }

  if(non_manifold_edges > 0 || non_manifold_vertices > 0)
  {
    std::ostringstream msg;
    msg << "the surface is not a 2-manifold: it has "
        << plural(non_manifold_edges, "non-manifold edge", "non-manifold edges") << " (shared by more than two faces) and "
        << plural(non_manifold_vertices, "non-manifold vertex", "non-manifold vertices")
        << " (where separate fans of faces touch); for example ";
    if(non_manifold_edges > 0) msg << "the edge " << non_manifold_example;
    else msg << non_manifold_vertex_example;
    msg << ". Remove the extra faces there, or separate the parts that touch";
    throw Sweep_error(Error_code::NON_MANIFOLD, msg.str());
  }
  if(border_edges > 0)
  {
    std::size_t holes = 0;
    for(std::size_t v = 0; v < points.size(); ++v)
      if(on_border[v] && border_vertices.find(v) == v) ++holes;
    std::ostringstream msg;
    msg << "the surface is not closed: it has " << plural(border_edges, "border edge", "border edges")
        << " (edges of only one face) forming " << plural(holes, "hole", "holes")
        << "; for example the edge " << border_example << ". Close the holes (or weld the points along them)";
    throw Sweep_error(Error_code::OPEN_BOUNDARY, msg.str());
  }
  return consistently_oriented;
}

} // namespace internal

namespace internal {

// False when no two faces are triangles with the same three vertices and every face is a
// triangle: then PMP::merge_duplicate_polygons_in_polygon_soup() would find nothing to remove.
inline bool may_have_repeated_faces(const std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(polygons.size());
  for(const std::vector<std::size_t>& polygon : polygons)
  {
    if(polygon.size() != 3) return true;
    std::array<std::size_t, 3> t = {polygon[0], polygon[1], polygon[2]};
    std::sort(t.begin(), t.end());
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  return std::adjacent_find(triangles.begin(), triangles.end()) != triangles.end();
}

// Every face index names a point of the soup.
inline void check_soup_indices(std::size_t points_size, const std::vector<std::vector<std::size_t>>& polygons)
{
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t v : polygons[f])
      if(v >= points_size)
        throw Sweep_error(Error_code::UNREADABLE_FILE, "face " + std::to_string(f) + " refers to vertex " +
                          std::to_string(v) + " but there are only " +
                          internal::plural(points_size, "vertex", "vertices") + " (indices start at 0)");
}

// No point has a NaN or infinite coordinate; the message names the first and a face using it.
template <class Point_3>
void check_finite_points(const std::vector<Point_3>& points, const std::vector<std::vector<std::size_t>>& polygons)
{
  std::size_t non_finite = 0, first = 0;
  for(std::size_t v = 0; v < points.size(); ++v)
  {
    const Point_3& p = points[v];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      if(non_finite++ == 0) first = v;
  }
  if(non_finite > 0)
  {
    std::ostringstream msg;
    msg << internal::plural(non_finite, "vertex has", "vertices have") << " a non-finite coordinate: the first is vertex "
        << first << " (counted from 0)";
    for(std::size_t f = 0; f < polygons.size(); ++f)
    {
      const auto it = std::find(polygons[f].begin(), polygons[f].end(), first);
      if(it != polygons[f].end())
      {
        msg << ", corner " << (it - polygons[f].begin()) << " of face " << f;
        break;
      }
    }
    msg << ", at " << internal::point_string(points[first]) << ". Fix or remove it in the file";
    throw Sweep_error(Error_code::NON_FINITE_COORDINATE, msg.str());
  }
}

// No face has fewer than three distinct vertices, and no triangle collinear corners.
template <class Point_3>
void check_degenerate_polygons(const std::vector<Point_3>& points, const std::vector<std::vector<std::size_t>>& polygons)
{
  typedef typename Kernel_traits<Point_3>::Kernel Kernel;
  const Kernel kernel;
  std::size_t degenerate = 0, first = 0;
  std::string why;
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const std::vector<std::size_t>& polygon = polygons[f];
    std::vector<std::size_t> sorted(polygon);
    std::sort(sorted.begin(), sorted.end());
    const bool repeated = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    const bool collinear = !repeated && polygon.size() == 3 &&
      kernel.collinear_3_object()(points[polygon[0]], points[polygon[1]], points[polygon[2]]);
    if(polygon.size() < 3 || repeated || collinear)
      if(degenerate++ == 0)
      {
        first = f;
        why = polygon.size() < 3 ? "it has fewer than three vertices"
            : repeated ? "a point appears twice in it"
            : "its corners " + internal::point_string(points[polygon[0]]) + ", " +
              internal::point_string(points[polygon[1]]) + ", " + internal::point_string(points[polygon[2]]) +
              " are collinear";
      }
  }
  if(degenerate > 0)
    throw Sweep_error(Error_code::DEGENERATE_FACES,
                      "the surface has " + internal::plural(degenerate, "degenerate face", "degenerate faces") +
                      " (of zero area): the first is face " + std::to_string(first) + " (counted from 0), " + why +
                      ". Remove it and close the surface without it");
}

// The polygonal faces split into triangles (counted in `report`), none of them degenerate.
template <class Point_3>
void triangulate_polygonal_faces(Surface_mesh<Point_3>& solid, Solid_input_report& report)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename Surface_mesh<Point_3>::Face_index Face_index;
  for(Face_index f : faces(solid))
    if(solid.degree(f) != 3) ++report.triangulated_faces;
  if(report.triangulated_faces > 0 && !PMP::triangulate_faces(solid))
    throw Sweep_error(Error_code::DEGENERATE_FACES,
                      "a polygonal face could not be triangulated (it is degenerate or far from planar): "
                      "split the polygons into triangles");
  if(report.triangulated_faces > 0)
  {
    std::vector<Face_index> degenerate;
    PMP::degenerate_faces(solid, std::back_inserter(degenerate));
    if(!degenerate.empty())
      throw Sweep_error(Error_code::DEGENERATE_FACES,
                        "triangulating the polygonal faces gave " +
                        internal::plural(degenerate.size(), "degenerate triangle", "degenerate triangles") +
                        ": remove the collinear vertices of the polygons, or split them into triangles");
  }
}

// One connected component: one solid per call.
template <class Point_3>
void check_single_component(Surface_mesh<Point_3>& solid)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename Surface_mesh<Point_3>::Face_index Face_index;
  auto component = solid.template add_property_map<Face_index, std::size_t>("f:sweep_input_component", 0).first;
  const std::size_t n = PMP::connected_components(solid, component);
  if(n > 1)
  {
    std::vector<std::size_t> sizes(n, 0);
    for(Face_index f : faces(solid)) ++sizes[get(component, f)];
    std::sort(sizes.begin(), sizes.end(), std::greater<std::size_t>());
    std::ostringstream msg;
    msg << "the surface has " << n << " connected components (of ";
    for(std::size_t i = 0; i < n && i < 5; ++i) msg << (i > 0 ? ", " : "") << sizes[i];
    msg << (n > 5 ? ", ..." : "") << " triangles): give one solid per file "
        << "(a solid with an inner cavity is not supported either)";
    throw Sweep_error(Error_code::MULTIPLE_COMPONENTS, msg.str());
  }
  solid.remove_property_map(component);
}

// No two faces intersect (at most `maximum_reported_self_intersections` pairs are searched for).
template <class Point_3>
void check_no_self_intersection(const Surface_mesh<Point_3>& solid)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename Kernel_traits<Point_3>::Kernel Kernel;
  typedef typename Surface_mesh<Point_3>::Face_index Face_index;
  // The yes-or-no test runs in parallel (with TBB); the pairs for the message are searched for
  // only when there are some, in one thread, so that the message does not depend on the threads.
  if(!surface_self_intersects(solid)) return;
  std::vector<std::pair<Face_index, Face_index>> pairs;
  PMP::self_intersections(faces(solid), solid, std::back_inserter(pairs),
                          parameters::maximum_number(maximum_reported_self_intersections));
  if(!pairs.empty())
  {
    const Face_index f = pairs.front().first;
    Point_3 a[3];
    int k = 0;
    for(auto v : vertices_around_face(solid.halfedge(f), solid)) a[k++] = solid.point(v);
    std::ostringstream msg;
    msg << "the surface intersects itself: "
        << (pairs.size() >= maximum_reported_self_intersections ? "at least " : "")
        << internal::plural(pairs.size(), "pair", "pairs") << " of faces intersect; for example near "
        << internal::point_string(Kernel().construct_centroid_3_object()(a[0], a[1], a[2])) << ". Fix the surface so that it bounds a solid";
    throw Sweep_error(Error_code::SELF_INTERSECTING, msg.str());
  }
}

// The counts, bounding box and volume of the validated solid.
template <class Point_3>
void measure_solid(const Surface_mesh<Point_3>& solid, Solid_input_report& report)
{
  typedef typename Surface_mesh<Point_3>::Vertex_index Vertex_index;
  report.number_of_vertices = solid.number_of_vertices();
  report.number_of_edges = solid.number_of_edges();
  report.number_of_faces = solid.number_of_faces();
  Bbox_3 box;
  for(auto v : vertices(solid)) box += solid.point(v).bbox();
  report.bbox = box;
  report.bbox_diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                   CGAL::square(box.zmax() - box.zmin()));
  // Summed about the box's centre, not the origin: far from the origin, PMP::volume() loses
  // every digit to cancellation (a unit part at 1e9 gets a volume of -87).
  const Eigen::Vector3d centre(0.5 * (box.xmin() + box.xmax()), 0.5 * (box.ymin() + box.ymax()), 0.5 * (box.zmin() + box.zmax()));
  const auto from_centre = [&](Vertex_index v) -> Eigen::Vector3d {
    const Point_3& p = solid.point(v);
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())) - centre;
  };
  double six_volumes = 0;
  for(auto f : faces(solid))
  {
    const auto h = halfedge(f, solid);
    six_volumes += from_centre(source(h, solid)).dot(from_centre(target(h, solid)).cross(from_centre(target(next(h, solid), solid))));
  }
  report.volume = six_volumes / 6;
}

// solid_from_polygon_soup(); `points_distinct` when no two points are equal (an STL reader's
// soup), which spares the search for equal points.
template <class Point_3>
Solid_input_report solid_from_soup(std::vector<Point_3> points, std::vector<std::vector<std::size_t>> polygons,
                                   Surface_mesh<Point_3>& mesh, bool points_distinct)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef Surface_mesh<Point_3> Mesh;

  mesh.clear();
  Solid_input_report report;
  report.number_of_input_vertices = points.size();
  report.number_of_input_faces = polygons.size();
  if(polygons.empty())
    throw Sweep_error(Error_code::EMPTY_MESH, "the surface is empty: " +
                      internal::plural(points.size(), "vertex", "vertices") + " and no face");
  check_soup_indices(points.size(), polygons);
  check_finite_points(points, polygons);
  if(!points_distinct) report.merged_duplicate_vertices = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  internal::check_degenerate_polygons(points, polygons);
  // PMP's search for repeated faces took a tenth of reading 10^6 triangles that had none.
  if(internal::may_have_repeated_faces(polygons))
    report.removed_duplicate_faces = PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);
  report.removed_isolated_vertices = PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  const bool oriented = internal::check_soup_topology(points, polygons);
  // On a closed 2-manifold soup (just checked), a consistent orientation is all that
  // polygon_soup_to_polygon_mesh() still needs, and orient_polygon_soup() reports whether it
  // found one; PMP::is_polygon_soup_a_polygon_mesh() would check it all again (a sixth of the
  // reading of 10^5 triangles).
  if(!oriented && !PMP::orient_polygon_soup(points, polygons))
    throw Sweep_error(Error_code::NON_ORIENTABLE,
                      "the surface is not orientable (like a Klein bottle): no choice of face orientations "
                      "makes every edge be traversed once in each direction, so it bounds no solid");

  Mesh solid;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, solid);
  internal::triangulate_polygonal_faces(solid, report);
  internal::check_single_component(solid);
  internal::check_no_self_intersection(solid);
  if(!PMP::is_outward_oriented(solid))
  {
    PMP::reverse_face_orientations(solid);
    report.reoriented = true;
  }
  internal::measure_solid(solid, report);
  mesh = std::move(solid);
  return report;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Solid
/// Turns a polygon soup into a valid, closed, outward-oriented triangle mesh of one solid, or
/// refuses it. This is the validation of `read_solid()`, for a soup already in memory.
///
/// In this order:
/// 1. a soup without faces is refused (`Error_code::EMPTY_MESH`);
/// 2. an index out of range is refused (`Error_code::UNREADABLE_FILE`);
/// 3. a non-finite coordinate is refused (`Error_code::NON_FINITE_COORDINATE`), naming the vertex;
/// 4. vertices at the same point are merged;
/// 5. faces with fewer than three distinct vertices, and triangles whose corners are collinear,
///    are refused (`Error_code::DEGENERATE_FACES`), naming the first one (its index in the input);
/// 6. faces with the same vertices as another face are removed, then unused vertices;
/// 7. non-manifold edges (more than two faces) and vertices (separate fans of faces) are refused
///    (`Error_code::NON_MANIFOLD`), then border edges (`Error_code::OPEN_BOUNDARY`);
/// 8. the faces are oriented consistently; a surface that cannot be is refused
///    (`Error_code::NON_ORIENTABLE`);
/// 9. faces with more than three vertices are triangulated (`PMP::triangulate_faces()`); a
///    face that cannot be, or a degenerate triangle that results, is refused
///    (`Error_code::DEGENERATE_FACES`);
/// 10. more than one connected component is refused (`Error_code::MULTIPLE_COMPONENTS`): one
///    solid per call, and a solid with an inner cavity counts as two components;
/// 11. self-intersections are refused (`Error_code::SELF_INTERSECTING`), with the number of
///    intersecting face pairs (at most `maximum_reported_self_intersections` are searched for);
/// 12. an inward-oriented surface is reversed (`Solid_input_report::reoriented`).
///
/// \tparam Point_3 a point type of a CGAL kernel
///
/// \param points the points of the soup; faces index into it
/// \param polygons the faces, each a list of at least three point indices, in either orientation
/// \param mesh receives the solid on success; it is cleared first, so it is empty on failure
///
/// \returns the report, with `filename` and `format` empty
/// \throws Sweep_error with one of the codes above and a message a user can act on
///
/// \sa `read_solid()`
template <class Point_3>
Solid_input_report solid_from_polygon_soup(std::vector<Point_3> points,
                                           std::vector<std::vector<std::size_t>> polygons,
                                           Surface_mesh<Point_3>& mesh)
{
  return internal::solid_from_soup(std::move(points), std::move(polygons), mesh, false);
}


/// \ingroup PkgSweepMesher3Solid
/// Reads a solid from its boundary surface: OFF, OBJ, STL (ASCII or binary) or PLY, chosen by
/// the extension of `filename` (letter case ignored).
///
/// The file is read by the package's own readers, front to back, and is never written to; the
/// subset of each format that is read is described in the manual (section "Reading Files") and
/// in the headers `IO/internal/Read_OFF.h`, `Read_OBJ.h`, `Read_STL.h` and `Read_PLY.h`. The soup is
/// validated and repaired by `solid_from_polygon_soup()`: equal points are merged (an STL
/// file needs it), repeated faces and unused vertices are removed, polygonal faces are
/// triangulated, and an inward-oriented surface is reversed; the report counts each repair.
/// Everything else is refused with a `Sweep_error` whose message starts with `filename`.
///
/// Refused, beyond the cases of `solid_from_polygon_soup()`:
/// - a file that does not exist (`Error_code::FILE_NOT_FOUND`);
/// - a directory or another file that is not a regular file, a file that cannot be opened, a
///   file that is not well formed in the subset of its format that is read, counts in a header
///   that the file has no room for, and face indices of vertices the file does not have
///   (`Error_code::UNREADABLE_FILE`, naming the line, or the byte of a binary file);
/// - an extension other than `.off`, `.obj`, `.stl` and `.ply` (`Error_code::UNKNOWN_FORMAT`);
/// - a file of zero bytes, or one without faces (`Error_code::EMPTY_MESH`);
/// - a face with fewer than three vertices (`Error_code::DEGENERATE_FACES`, naming the line);
/// - a coordinate `nan`, `inf` or beyond the `double` range in a text format
///   (`Error_code::NON_FINITE_COORDINATE`, naming the line), and non-finite coordinates in a
///   binary file (the same code, naming the facet of a binary STL file, or the vertex of a
///   binary PLY file).
///
/// No other exception leaves the function: running out of memory (only a file of a size
/// comparable to the memory can cause it: counts are checked against the file's size before
/// anything is allocated) is an `Error_code::UNREADABLE_FILE` too.
///
/// \tparam Point_3 a point type of a CGAL kernel
///
/// \param filename the file to read
/// \param mesh receives the closed, outward-oriented triangle mesh; it is cleared first, so it is
///        empty when the function throws
///
/// \returns the report on what was read and repaired, with the counts, bounding box and volume
///          of `mesh`
/// \throws Sweep_error with a message a user can act on
///
/// \sa `solid_from_polygon_soup()`, `find_sweep_topology()`
template <class Point_3>
Solid_input_report read_solid(const std::string& filename, Surface_mesh<Point_3>& mesh)
{
  mesh.clear();
  auto fail = [&filename](Error_code code, const std::string& what) -> Sweep_error {
    return Sweep_error(code, filename + ": " + what);
  };

  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(filename, ec);
  if(!std::filesystem::exists(status))
    throw fail(Error_code::FILE_NOT_FOUND, "no such file");
  if(std::filesystem::is_directory(status))
    throw fail(Error_code::UNREADABLE_FILE, "is a directory, not a file");
  // Before opening it: opening a FIFO blocks, and a device such as /dev/zero never ends.
  if(!std::filesystem::is_regular_file(status))
    throw fail(Error_code::UNREADABLE_FILE, "is not a regular file (a device, a pipe or a socket)");
  {
    errno = 0;
    std::ifstream probe(filename, std::ios::binary);
    if(!probe)
      throw fail(Error_code::UNREADABLE_FILE, std::string("cannot be opened for reading (") +
                 (errno != 0 ? std::strerror(errno) : "unknown reason") + ")");
  }

  const std::string accepted = "accepted formats are .off, .obj, .stl (ASCII or binary) and .ply, letter case ignored";
  const std::string ext = internal::lowercase_extension(filename);
  if(ext.empty())
    throw fail(Error_code::UNKNOWN_FORMAT, "the file name has no extension to tell its format; " + accepted);
  if(ext != "off" && ext != "obj" && ext != "stl" && ext != "ply")
    throw fail(Error_code::UNKNOWN_FORMAT, "unknown format '." + ext + "'; " + accepted);

  const std::uintmax_t size = std::filesystem::file_size(filename, ec);
  if(ec)
    throw fail(Error_code::UNREADABLE_FILE, "its size cannot be read (" + ec.message() + ")");
  if(size == 0)
    throw fail(Error_code::EMPTY_MESH, "the file is empty (0 bytes)");

  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::string format;
  bool points_distinct = false;
  try
  {
    IO::internal::Polygon_soup_data soup;
    IO::internal::Input_file file(filename, size);
    if(ext == "off") IO::internal::read_OFF(file, soup);
    else if(ext == "obj") IO::internal::read_OBJ(file, soup);
    else if(ext == "ply") IO::internal::read_PLY(file, soup);
    else if(IO::internal::is_binary_STL(filename, size)) IO::internal::read_binary_STL(file, soup);
    else IO::internal::read_ASCII_STL(file, soup);
    format = soup.format;
    points_distinct = soup.points_distinct;
    points.reserve(soup.points.size());
    for(const std::array<double, 3>& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
    soup.points = std::vector<std::array<double, 3>>();
    polygons = std::move(soup.polygons);
  }
  catch(const std::bad_alloc&) // the counts are checked against the file's size: only a huge file gets here
  {
    throw fail(Error_code::UNREADABLE_FILE, "not enough memory to read the " + std::to_string(size) + "-byte file");
  }

  const std::size_t read_vertices = points.size(), read_faces = polygons.size();
  Solid_input_report report;
  try
  {
    report = internal::solid_from_soup(std::move(points), std::move(polygons), mesh, points_distinct);
  }
  catch(const Sweep_error& e)
  {
    mesh.clear();
    throw fail(e.code(), e.what());
  }
  catch(const std::bad_alloc&)
  {
    mesh.clear();
    throw fail(Error_code::UNREADABLE_FILE, "not enough memory to check and repair the surface of " +
               std::to_string(read_vertices) + " vertices and " + std::to_string(read_faces) + " faces");
  }
  report.filename = filename;
  report.format = format;
  return report;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_SOLID_INPUT_H
