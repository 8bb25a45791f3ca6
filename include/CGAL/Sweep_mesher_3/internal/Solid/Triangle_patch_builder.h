// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_PATCH_BUILDER_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_PATCH_BUILDER_H

// How a Triangle_patch_surface_3 is built: the patch copied (a band cut along a seam), the
// border fixed (unit circle, unit square with its corners, or the plane's own coordinates),
// Surface_mesh_parameterization's parameterizers tried in turn, each uv map checked one to one.
// Included by CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h only, after the class.

#ifndef CGAL_SWEEP_MESHER_3_TRIANGLE_PATCH_PARAMETERIZATION_H
#error "include <CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h> instead"
#endif

namespace CGAL {
namespace Sweep_3 {

namespace internal {

template <class Point_3>
struct Triangle_patch_builder
{
  typedef Triangle_patch_surface_3<Point_3> Surface;
  typedef typename Surface::Mesh Mesh;
  typedef typename Surface::Point_2 Point_2;
  typedef typename Surface::Data Data;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef typename Mesh::Halfedge_index halfedge_descriptor;
  typedef typename Mesh::Edge_index edge_descriptor;
  typedef typename Mesh::Face_index face_descriptor;
  typedef typename Mesh::template Property_map<vertex_descriptor, Point_2> Uv_map;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Check_kernel;

  const Mesh& input;
  const Triangle_patch_parameterization_options& options;
  std::vector<char> in_patch; // by face index of the original mesh

  Triangle_patch_builder(const Mesh& mesh, const std::vector<face_descriptor>& faces,
                         const Triangle_patch_parameterization_options& opts)
    : input(mesh), options(opts), in_patch(mesh.num_faces(), 0)
  {
    if(faces.empty())
      fail("has no triangle");
    for(face_descriptor f : faces)
    {
      if(!is_triangle(halfedge(f, mesh), mesh))
        fail("has a face that is not a triangle");
      in_patch[std::size_t(f)] = 1;
    }
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    throw Sweep_error(Error_code::PARAMETERIZATION_FAILED, options.patch_name + " " + what);
  }

  bool is_patch_face(face_descriptor f) const
  {
    return f != Mesh::null_face() && in_patch[std::size_t(f)] != 0;
  }
  // A halfedge of the patch on its border: its face is in the patch, the opposite one is not.
  bool is_patch_border(halfedge_descriptor h) const
  {
    return is_patch_face(face(h, input)) && !is_patch_face(face(opposite(h, input), input));
  }
  bool is_on_patch_border(vertex_descriptor v) const
  {
    for(halfedge_descriptor h : halfedges_around_target(v, input))
      if(is_patch_border(h) || is_patch_border(opposite(h, input)))
        return true;
    return false;
  }

  // --- the copy -------------------------------------------------------------------------

  // Copies the patch faces; `copy_of(f, v)` names the copy of the original vertex v used by
  // the face f (seam vertices of a band have two). Fills original / copies.
  template <class CopyOf>
  void copy_patch(Data& d, const std::vector<face_descriptor>& faces, CopyOf copy_of) const
  {
    std::unordered_map<std::size_t, vertex_descriptor> made; // copy key -> copy vertex
    for(face_descriptor f : faces)
    {
      std::array<vertex_descriptor, 3> corners;
      int k = 0;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, input), input))
      {
        const vertex_descriptor v = target(h, input);
        const int side = copy_of(f, v); // 0 or 1
        const std::size_t key = 2 * std::size_t(v) + std::size_t(side);
        auto it = made.find(key);
        if(it == made.end())
        {
          const vertex_descriptor c = d.mesh.add_vertex(input.point(v));
          d.original.push_back(v);
          it = made.emplace(key, c).first;
          auto slot = d.copies.emplace(std::size_t(v), std::array<vertex_descriptor, 2>()).first;
          slot->second[side] = c;
        }
        corners[k++] = it->second;
      }
      if(d.mesh.add_face(corners[0], corners[1], corners[2]) == Mesh::null_face())
        fail("is not a manifold surface (a vertex or an edge is pinched): it cannot be parameterized");
    }
    // a vertex off the seam has one copy: it answers for both sides
    for(auto& entry : d.copies)
    {
      if(entry.second[1] == vertex_descriptor()) entry.second[1] = entry.second[0];
      if(entry.second[0] == vertex_descriptor()) entry.second[0] = entry.second[1];
    }
  }

  // The border cycles of the copy, as border halfedges (face null), each cycle once.
  static std::vector<std::vector<halfedge_descriptor>> border_cycles(const Mesh& m)
  {
    std::vector<std::vector<halfedge_descriptor>> cycles;
    std::vector<char> seen(num_halfedges(m), 0);
    for(halfedge_descriptor h : halfedges(m))
    {
      if(!is_border(h, m) || seen[std::size_t(h)]) continue;
      cycles.emplace_back();
      for(halfedge_descriptor g : halfedges_around_face(h, m))
      {
        seen[std::size_t(g)] = 1;
        cycles.back().push_back(g);
      }
    }
    return cycles;
  }

  void check_disc_topology(const Mesh& m, std::size_t expected_loops, const std::string& kind) const
  {
    // one connected component
    std::vector<char> reached(num_faces(m), 0);
    std::vector<face_descriptor> stack(1, *faces(m).begin());
    reached[std::size_t(stack.front())] = 1;
    std::size_t count = 1;
    while(!stack.empty())
    {
      const face_descriptor f = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, m), m))
      {
        const face_descriptor g = face(opposite(h, m), m);
        if(g != Mesh::null_face() && !reached[std::size_t(g)])
        {
          reached[std::size_t(g)] = 1;
          ++count;
          stack.push_back(g);
        }
      }
    }
    if(count != num_faces(m))
      fail("is not connected: it cannot be parameterized as a " + kind);
    const std::size_t loops = border_cycles(m).size();
    // Euler characteristic of a sphere with b holes: 2 - b; other values mean handles.
    const long chi = long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
    if(loops == 0 || chi != 2 - long(loops))
      fail("is not a disc with holes (genus > 0 or closed): it cannot be parameterized as a " + kind);
    if(expected_loops != 0 && loops != expected_loops)
    {
      std::ostringstream msg;
      msg << "has " << loops << " boundary loops, a " << kind << " needs " << expected_loops;
      fail(msg.str());
    }
  }

  // --- parameterizers ---------------------------------------------------------------------

  template <class Border>
  static Surface_mesh_parameterization::Error_code
  run(Patch_parameterizer method, Mesh& m, halfedge_descriptor bhd, const Border& border, Uv_map uv)
  {
    namespace SMP = Surface_mesh_parameterization;
    auto parameterized = m.template add_property_map<vertex_descriptor, bool>("v:sweep_parameterized", false).first;
    for(vertex_descriptor v : vertices(m)) parameterized[v] = false;
    const auto vimap = get(boost::vertex_index, m);
    SMP::Error_code status = SMP::OK;
    switch(method)
    {
      case Patch_parameterizer::MEAN_VALUE:
      case Patch_parameterizer::MEAN_VALUE_HOLES_FILLED:
        status = SMP::Mean_value_coordinates_parameterizer_3<Mesh, Border>(border).parameterize(m, bhd, uv, vimap, parameterized);
        break;
      case Patch_parameterizer::TUTTE_BARYCENTRIC:
      case Patch_parameterizer::TUTTE_BARYCENTRIC_HOLES_FILLED:
        status = SMP::Barycentric_mapping_parameterizer_3<Mesh, Border>(border).parameterize(m, bhd, uv, vimap, parameterized);
        break;
      case Patch_parameterizer::DISCRETE_AUTHALIC:
        status = SMP::Discrete_authalic_parameterizer_3<Mesh, Border>(border).parameterize(m, bhd, uv, vimap, parameterized);
        break;
      case Patch_parameterizer::DISCRETE_CONFORMAL:
        status = SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border>(border).parameterize(m, bhd, uv, vimap, parameterized);
        break;
      case Patch_parameterizer::PLANE_PROJECTION: // not a harmonic map: computed elsewhere, never run here
        CGAL_assertion(false);
        status = SMP::ERROR_WRONG_PARAMETER; // refused rather than an unset uv map
        break;
    }
    m.remove_property_map(parameterized);
    return status;
  }

  static bool fills_holes(Patch_parameterizer method)
  {
    return method == Patch_parameterizer::MEAN_VALUE_HOLES_FILLED ||
           method == Patch_parameterizer::TUTTE_BARYCENTRIC_HOLES_FILLED;
  }

  // Runs `method` on d.mesh (on a hole-filled copy for the filled variants) into d.uv.
  template <class Border>
  Surface_mesh_parameterization::Error_code
  run_on_patch(Patch_parameterizer method, Data& d, halfedge_descriptor outer_border,
               const std::vector<std::vector<halfedge_descriptor>>& hole_cycles, const Border& border) const
  {
    if(!fills_holes(method))
      return run(method, d.mesh, outer_border, border, d.uv);
    // Close each hole by a fan around its centroid: the filled copy is a disc, on which a
    // convex combination map onto a convex border is one to one (Tutte, Floater).
    Mesh filled = d.mesh; // same indices for the patch's own elements
    for(const auto& cycle : hole_cycles)
    {
      double x = 0, y = 0, z = 0;
      for(halfedge_descriptor h : cycle)
      {
        const Point_3& p = filled.point(target(h, filled));
        x += CGAL::to_double(p.x()); y += CGAL::to_double(p.y()); z += CGAL::to_double(p.z());
      }
      const double n = double(cycle.size());
      const vertex_descriptor center = filled.add_vertex(Point_3(x / n, y / n, z / n));
      for(halfedge_descriptor h : cycle)
        if(filled.add_face(source(h, filled), target(h, filled), center) == Mesh::null_face())
          return Surface_mesh_parameterization::ERROR_NON_TRIANGULAR_MESH;
    }
    Uv_map filled_uv = filled.template property_map<vertex_descriptor, Point_2>("v:sweep_uv").first;
    const auto status = run(method, filled, outer_border, border, filled_uv);
    for(vertex_descriptor v : vertices(d.mesh))
      d.uv[v] = filled_uv[v];
    return status;
  }

  // --- bijectivity ------------------------------------------------------------------------

  static double signed_area(const Point_2& a, const Point_2& b, const Point_2& c)
  {
    const double ax = CGAL::to_double(a.x()), ay = CGAL::to_double(a.y());
    return 0.5 * ((CGAL::to_double(b.x()) - ax) * (CGAL::to_double(c.y()) - ay) -
                  (CGAL::to_double(b.y()) - ay) * (CGAL::to_double(c.x()) - ax));
  }

  static double total_signed_area(const Mesh& m, Uv_map uv)
  {
    double sum = 0;
    for(face_descriptor f : faces(m))
    {
      const halfedge_descriptor h = halfedge(f, m);
      sum += signed_area(uv[source(h, m)], uv[target(h, m)], uv[target(next(h, m), m)]);
    }
    return sum;
  }

  // Counts flipped and degenerate uv triangles and crossing pairs of border edges. With every
  // triangle positive and no two border edges crossing, the map is one to one: the number of
  // preimages of a point is the winding number of the uv border around it, 1 inside the outer
  // loop minus 1 inside each (simple, clockwise) hole loop.
  void check_bijective(const Data& d, double domain_area, Patch_parameterization_attempt& attempt) const
  {
    const double min_area = options.min_relative_uv_area * domain_area;
    for(face_descriptor f : faces(d.mesh))
    {
      const halfedge_descriptor h = halfedge(f, d.mesh);
      const Point_2& a = d.uv[source(h, d.mesh)];
      const Point_2& b = d.uv[target(h, d.mesh)];
      const Point_2& c = d.uv[target(next(h, d.mesh), d.mesh)];
      const double area = signed_area(a, b, c);
      if(!std::isfinite(area) || area < 0 ||
         Check_kernel::Orientation_2()(to_check(a), to_check(b), to_check(c)) == CGAL::CLOCKWISE)
        ++attempt.flipped_triangles;
      else if(area <= min_area)
        ++attempt.degenerate_triangles;
    }
    attempt.crossing_loop_edges = count_crossing_border_edges(d);
  }

  static typename Check_kernel::Point_2 to_check(const Point_2& p)
  {
    return typename Check_kernel::Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  }

  // Pairs of border edges of the copy that intersect other than at a shared endpoint.
  static std::size_t count_crossing_border_edges(const Data& d)
  {
    typedef typename Check_kernel::Segment_2 Segment;
    struct Border_edge { Segment segment; double xmin, xmax; std::size_t a, b; };
    std::vector<Border_edge> edges;
    for(halfedge_descriptor h : halfedges(d.mesh))
      if(is_border(h, d.mesh))
      {
        const auto p = to_check(d.uv[source(h, d.mesh)]), q = to_check(d.uv[target(h, d.mesh)]);
        edges.push_back({Segment(p, q), (std::min)(p.x(), q.x()), (std::max)(p.x(), q.x()),
                         std::size_t(source(h, d.mesh)), std::size_t(target(h, d.mesh))});
      }
    std::sort(edges.begin(), edges.end(),
              [](const Border_edge& e, const Border_edge& f) { return e.xmin < f.xmin; });
    std::size_t crossings = 0;
    for(std::size_t i = 0; i < edges.size(); ++i)
      for(std::size_t j = i + 1; j < edges.size() && edges[j].xmin <= edges[i].xmax; ++j)
      {
        const Border_edge& e = edges[i];
        const Border_edge& f = edges[j];
        const bool share_b = e.a == f.a || e.a == f.b || e.b == f.a || e.b == f.b;
        if(!CGAL::do_intersect(e.segment, f.segment)) continue;
        if(!share_b) { ++crossings; continue; }
        // Adjacent edges only meet at their common vertex unless they overlap (collinear).
        if(CGAL::collinear(e.segment.source(), e.segment.target(), f.segment.source()) &&
           CGAL::collinear(e.segment.source(), e.segment.target(), f.segment.target()))
        {
          const auto shared = (e.a == f.a || e.a == f.b) ? e.segment.source() : e.segment.target();
          const auto other_e = (e.a == f.a || e.a == f.b) ? e.segment.target() : e.segment.source();
          const auto other_f = (f.a == e.a || f.a == e.b) ? f.segment.target() : f.segment.source();
          if((other_e - shared) * (other_f - shared) > 0) ++crossings; // fold back onto each other
        }
      }
    return crossings;
  }

  // Tries the parameterizers in order; keeps the first bijective map (after `normalize`, which
  // maps CGAL's uv onto our domain and orientation) or throws.
  template <class MakeBorder, class Normalize>
  void parameterize(Data& d, halfedge_descriptor outer_border,
                    const std::vector<std::vector<halfedge_descriptor>>& hole_cycles,
                    double domain_area, MakeBorder make_border, Normalize normalize) const
  {
    d.uv = d.mesh.template add_property_map<vertex_descriptor, Point_2>("v:sweep_uv", Point_2(0, 0)).first;
    for(Patch_parameterizer method : options.parameterizers)
    {
      if(fills_holes(method) && hole_cycles.empty())
        continue;
      Patch_parameterization_attempt attempt;
      attempt.method = method;
      const auto status = run_on_patch(method, d, outer_border, hole_cycles, make_border());
      if(status != Surface_mesh_parameterization::OK)
        attempt.solver_message = Surface_mesh_parameterization::get_error_message(status);
      else
      {
        normalize(d);
        check_bijective(d, domain_area, attempt);
        attempt.accepted = attempt.flipped_triangles == 0 && attempt.degenerate_triangles == 0 &&
                           attempt.crossing_loop_edges == 0;
      }
      d.attempts.push_back(attempt);
      if(attempt.accepted)
        return;
    }
    std::ostringstream msg;
    msg << "has no bijective uv map:";
    if(d.attempts.empty()) msg << " no parameterizer applies";
    for(std::size_t i = 0; i < d.attempts.size(); ++i)
      msg << (i ? "; " : " ") << d.attempts[i].summary();
    fail(msg.str());
  }

  // --- the model --------------------------------------------------------------------------

  // The vertices of a border loop of the copy in the patch's direction (opposite to its border
  // halfedges), starting at source(border_h).
  static std::vector<vertex_descriptor> loop_in_patch_direction(const Mesh& m, halfedge_descriptor border_h)
  {
    std::vector<vertex_descriptor> loop;
    for(halfedge_descriptor h : halfedges_around_face(border_h, m))
      loop.push_back(source(h, m));
    // border halfedges run clockwise around the patch: reverse, keeping the first vertex first
    std::reverse(loop.begin() + 1, loop.end());
    return loop;
  }

  typename Surface::Uv_loop make_loop(const Data& d, const std::vector<vertex_descriptor>& copy_vertices) const
  {
    typename Surface::Uv_loop loop;
    for(vertex_descriptor c : copy_vertices)
    {
      loop.vertices.push_back(d.original[std::size_t(c)]);
      loop.uv.push_back(d.uv[c]);
    }
    return loop;
  }

  Surface finish(std::shared_ptr<Data> d) const
  {
    d->outside_tolerance = options.outside_tolerance;
    d->patch_name = options.patch_name;
    d->uv_as_point_3.uv = d->uv;
    d->tree.rebuild(faces(d->mesh).first, faces(d->mesh).second, d->mesh, d->uv_as_point_3);
    d->tree.build();
    d->tree.accelerate_distance_queries();
    std::vector<std::array<double, 2>> corners;
    for(auto f : faces(d->mesh))
    {
      std::array<vertex_descriptor, 3> t;
      std::size_t i = 0;
      for(vertex_descriptor v : vertices_around_face(d->mesh.halfedge(f), d->mesh))
      {
        t[i++] = v;
        corners.push_back({CGAL::to_double(d->uv[v].x()), CGAL::to_double(d->uv[v].y())});
      }
      d->grid_triangles.push_back(t);
    }
    d->grid.build(corners);
    return Surface(std::shared_ptr<const Data>(std::move(d)));
  }

  // Maps the uv of the square parameterizer so that the corners land where they belong:
  // CGAL puts the first corner met along the border halfedges at (0,0) and walks the square
  // counterclockwise, i.e. clockwise around the patch (the clockwise uv of CGAL_NOTES).
  static bool snap_square_corners(Data& d, const std::array<vertex_descriptor, 4>& copy_corners)
  {
    static const double target[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    // the eight symmetries of the unit square, as (u, v) -> (a u + b v + c, d u + e v + f)
    static const double sym[8][6] = {
      {1, 0, 0, 0, 1, 0}, {0, 1, 0, 1, 0, 0}, {-1, 0, 1, 0, 1, 0}, {1, 0, 0, 0, -1, 1},
      {-1, 0, 1, 0, -1, 1}, {0, -1, 1, 1, 0, 0}, {0, 1, 0, -1, 0, 1}, {0, -1, 1, -1, 0, 1}};
    for(const auto& s : sym)
    {
      bool ok = true;
      for(int k = 0; k < 4 && ok; ++k)
      {
        const Point_2& p = d.uv[copy_corners[k]];
        const double u = CGAL::to_double(p.x()), v = CGAL::to_double(p.y());
        ok = s[0] * u + s[1] * v + s[2] == target[k][0] && s[3] * u + s[4] * v + s[5] == target[k][1];
      }
      if(!ok) continue;
      for(vertex_descriptor v : vertices(d.mesh))
      {
        const double u = CGAL::to_double(d.uv[v].x()), w = CGAL::to_double(d.uv[v].y());
        d.uv[v] = Point_2(s[0] * u + s[1] * w + s[2], s[3] * u + s[4] * w + s[5]);
      }
      return true;
    }
    return false;
  }

  // --- the three kinds of patch -----------------------------------------------------------

  // A planar cap gets its plane coordinates: no distortion at all, and the affine map between
  // two planar caps related by an affine map of space is exact. Returns false when the cap is
  // not planar or the projection is not one to one (then the disc parameterizers are tried).
  bool project_planar_cap(Data& d, halfedge_descriptor outer_h,
                          const std::vector<std::vector<halfedge_descriptor>>& holes) const
  {
    if(!(options.planar_tolerance > 0)) return false;
    typedef Eigen::Vector3d V;
    const auto at = [&](vertex_descriptor v) {
      const Point_3& p = d.mesh.point(v);
      return V(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    };
    V centroid = V::Zero(), normal = V::Zero(), lo = V::Constant(HUGE_VAL), hi = V::Constant(-HUGE_VAL);
    for(vertex_descriptor v : vertices(d.mesh)) { centroid += at(v); lo = lo.cwiseMin(at(v)); hi = hi.cwiseMax(at(v)); }
    centroid /= double(num_vertices(d.mesh));
    for(face_descriptor f : faces(d.mesh))
    {
      const halfedge_descriptor h = halfedge(f, d.mesh);
      const V a = at(source(h, d.mesh)), b = at(target(h, d.mesh)), c = at(target(next(h, d.mesh), d.mesh));
      normal += (b - a).cross(c - a);
    }
    if(!(normal.norm() > 0)) return false;
    normal.normalize();
    double radius = 0;
    for(vertex_descriptor v : vertices(d.mesh))
    {
      if(!(std::abs((at(v) - centroid).dot(normal)) <= options.planar_tolerance * (hi - lo).norm())) return false;
      radius = (std::max)(radius, (at(v) - centroid).norm());
    }
    // u, v, normal right-handed: an outward cap gets counterclockwise uv triangles.
    const V any = std::abs(normal[0]) < 0.9 ? V::UnitX() : V::UnitY();
    const V e_u = normal.cross(any).normalized(), e_v = normal.cross(e_u);
    d.uv = d.mesh.template add_property_map<vertex_descriptor, Point_2>("v:sweep_uv", Point_2(0, 0)).first;
    for(vertex_descriptor v : vertices(d.mesh))
      d.uv[v] = Point_2((at(v) - centroid).dot(e_u) / radius, (at(v) - centroid).dot(e_v) / radius);
    Patch_parameterization_attempt attempt;
    attempt.method = Patch_parameterizer::PLANE_PROJECTION;
    check_bijective(d, total_signed_area(d.mesh, d.uv), attempt);
    attempt.accepted = attempt.flipped_triangles == 0 && attempt.degenerate_triangles == 0 &&
                       attempt.crossing_loop_edges == 0;
    d.attempts.push_back(attempt);
    if(!attempt.accepted) return false;
    d.domain = Patch_domain::PLANAR_CAP;
    d.loops.push_back(make_loop(d, loop_in_patch_direction(d.mesh, outer_h)));
    for(const auto& hole : holes)
      d.loops.push_back(make_loop(d, loop_in_patch_direction(d.mesh, hole.front())));
    d.corners.fill(vertex_descriptor());
    return true;
  }

  Surface make_cap(const std::vector<face_descriptor>& faces, vertex_descriptor outer_loop_vertex) const
  {
    auto d = std::make_shared<Data>();
    d->domain = Patch_domain::UNIT_DISC;
    copy_patch(*d, faces, [](face_descriptor, vertex_descriptor) { return 0; });
    check_disc_topology(d->mesh, 0, "cap");
    auto cycles = border_cycles(d->mesh);

    // The outer loop: the one through `outer_loop_vertex`, else the longest in 3D.
    std::size_t outer = 0;
    double longest = -1;
    for(std::size_t i = 0; i < cycles.size(); ++i)
    {
      double length = 0;
      bool has_given = false;
      for(halfedge_descriptor h : cycles[i])
      {
        length += std::sqrt(CGAL::to_double(CGAL::squared_distance(d->mesh.point(source(h, d->mesh)),
                                                                   d->mesh.point(target(h, d->mesh)))));
        has_given = has_given || d->original[std::size_t(target(h, d->mesh))] == outer_loop_vertex;
      }
      if(has_given) { outer = i; break; }
      if(length > longest) { longest = length; outer = i; }
    }
    if(outer_loop_vertex != vertex_descriptor())
    {
      bool found = false;
      for(halfedge_descriptor h : cycles[outer])
        found = found || d->original[std::size_t(target(h, d->mesh))] == outer_loop_vertex;
      if(!found)
        throw Sweep_error(Error_code::PARAMETERIZATION_FAILED, options.patch_name + ": the vertex given for the outer loop is on no border loop of the patch");
    }
    std::vector<std::vector<halfedge_descriptor>> holes;
    for(std::size_t i = 0; i < cycles.size(); ++i)
      if(i != outer) holes.push_back(cycles[i]);
    const halfedge_descriptor outer_h = cycles[outer].front();

    if(project_planar_cap(*d, outer_h, holes))
      return finish(std::move(d));

    // CGAL's circle has center (0.5, 0.5) and radius 0.5: map it onto the unit circle, and
    // mirror v when the triangles came out clockwise.
    auto normalize = [](Data& data) {
      for(vertex_descriptor v : vertices(data.mesh))
        data.uv[v] = Point_2(2 * (data.uv[v].x() - 0.5), 2 * (data.uv[v].y() - 0.5));
      if(total_signed_area(data.mesh, data.uv) < 0)
        for(vertex_descriptor v : vertices(data.mesh))
          data.uv[v] = Point_2(data.uv[v].x(), -data.uv[v].y());
    };
    parameterize(*d, outer_h, holes, CGAL_PI,
                 [] { return Surface_mesh_parameterization::Circular_border_arc_length_parameterizer_3<Mesh>(); },
                 normalize);

    d->loops.push_back(make_loop(*d, loop_in_patch_direction(d->mesh, outer_h)));
    for(const auto& hole : holes)
      d->loops.push_back(make_loop(*d, loop_in_patch_direction(d->mesh, hole.front())));
    d->corners.fill(vertex_descriptor());
    return finish(std::move(d));
  }

  // The copy corners must run counterclockwise around the patch, which is clockwise along the
  // border halfedges of the copy: c0, c3, c2, c1.
  void check_corner_order(const Data& d, const std::array<vertex_descriptor, 4>& c,
                          halfedge_descriptor border_from_c0) const
  {
    std::vector<int> met;
    for(halfedge_descriptor h : halfedges_around_face(border_from_c0, d.mesh))
      for(int k = 0; k < 4; ++k)
        if(source(h, d.mesh) == c[k]) met.push_back(k);
    if(met != std::vector<int>{0, 3, 2, 1})
      throw Sweep_error(Error_code::PARAMETERIZATION_FAILED, options.patch_name +
        ": the four corners must be distinct vertices of the border loop, listed counterclockwise around the patch seen from outside (its face orientation)");
  }

  halfedge_descriptor border_halfedge_from(const Mesh& m, vertex_descriptor v) const
  {
    for(halfedge_descriptor h : halfedges_around_source(v, m))
      if(is_border(h, m)) return h;
    throw Sweep_error(Error_code::PARAMETERIZATION_FAILED, options.patch_name + ": a corner is not on the border of the patch");
  }

  void parameterize_square(Data& data, const std::array<vertex_descriptor, 4>& copy_corners) const
  {
    const halfedge_descriptor start = border_halfedge_from(data.mesh, copy_corners[0]);
    check_corner_order(data, copy_corners, start);
    auto normalize = [copy_corners, this](Data& data) {
      if(!snap_square_corners(data, copy_corners))
        fail("was mapped onto the square with its corners out of place (internal error)");
    };
    const auto& cc = copy_corners;
    parameterize(data, start, {}, 1.0,
                 [&cc] { return Surface_mesh_parameterization::Square_border_arc_length_parameterizer_3<Mesh>(cc[0], cc[1], cc[2], cc[3]); },
                 normalize);
    for(int k = 0; k < 4; ++k) data.corners[k] = data.original[std::size_t(copy_corners[k])];
  }

  Surface make_linking(const std::vector<face_descriptor>& faces, const std::array<vertex_descriptor, 4>& corners) const
  {
    auto d = std::make_shared<Data>();
    d->domain = Patch_domain::UNIT_SQUARE;
    copy_patch(*d, faces, [](face_descriptor, vertex_descriptor) { return 0; });
    check_disc_topology(d->mesh, 1, "linking face");
    std::array<vertex_descriptor, 4> copy_corners;
    for(int k = 0; k < 4; ++k)
    {
      const auto it = d->copies.find(std::size_t(corners[k]));
      if(it == d->copies.end())
        throw Sweep_error(Error_code::PARAMETERIZATION_FAILED, options.patch_name + ": a corner is not a vertex of the patch");
      copy_corners[k] = it->second[0];
    }
    parameterize_square(*d, copy_corners);
    // the single loop, counterclockwise from corner 0
    d->loops.push_back(make_loop(*d, loop_in_patch_direction(d->mesh, border_halfedge_from(d->mesh, copy_corners[0]))));
    return finish(std::move(d));
  }

  // Shortest path of interior edges of the patch from a vertex of loop `from` to a vertex of
  // the other loop; its inner vertices are interior vertices (so the cut is manifold).
  std::vector<halfedge_descriptor> shortest_seam(const std::vector<halfedge_descriptor>& from,
                                                 const std::vector<halfedge_descriptor>& to) const
  {
    std::unordered_map<std::size_t, int> loop_of; // original vertex -> 0 (from) or 1 (to)
    for(halfedge_descriptor h : from) loop_of[std::size_t(source(h, input))] = 0;
    for(halfedge_descriptor h : to) loop_of[std::size_t(source(h, input))] = 1;
    std::unordered_map<std::size_t, double> dist;
    std::unordered_map<std::size_t, halfedge_descriptor> reached_by; // halfedge whose target is the vertex
    typedef std::pair<double, std::size_t> Item;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for(halfedge_descriptor h : from)
    {
      dist[std::size_t(source(h, input))] = 0;
      queue.push(Item(0, std::size_t(source(h, input))));
    }
    std::size_t reached_end = std::size_t(-1);
    while(!queue.empty())
    {
      const Item item = queue.top();
      queue.pop();
      if(item.first > dist[item.second]) continue;
      const vertex_descriptor v(static_cast<typename Mesh::size_type>(item.second));
      const auto l = loop_of.find(item.second);
      if(l != loop_of.end() && l->second == 1) { reached_end = item.second; break; }
      for(halfedge_descriptor h : halfedges_around_source(v, input))
      {
        // interior edge of the patch: both faces in the patch
        if(!is_patch_face(face(h, input)) || !is_patch_face(face(opposite(h, input), input))) continue;
        const vertex_descriptor w = target(h, input);
        const auto lw = loop_of.find(std::size_t(w));
        if(lw != loop_of.end() ? lw->second == 0 : is_on_patch_border(w)) continue;
        const double nd = item.first + std::sqrt(CGAL::to_double(
                            CGAL::squared_distance(input.point(v), input.point(w))));
        auto it = dist.find(std::size_t(w));
        if(it == dist.end() || nd < it->second)
        {
          dist[std::size_t(w)] = nd;
          reached_by[std::size_t(w)] = h;
          queue.push(Item(nd, std::size_t(w)));
        }
      }
    }
    if(reached_end == std::size_t(-1))
      fail("is a band whose two loops are joined by no path of interior edges: it cannot be cut along a seam");
    std::vector<halfedge_descriptor> path;
    for(std::size_t v = reached_end; loop_of.count(v) == 0 || loop_of[v] != 0;)
    {
      const halfedge_descriptor h = reached_by.at(v);
      path.push_back(h);
      v = std::size_t(source(h, input));
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  // The patch's own border loops in the original mesh (halfedges whose face is in the patch).
  std::vector<std::vector<halfedge_descriptor>> patch_loops(const std::vector<face_descriptor>& faces) const
  {
    std::vector<std::vector<halfedge_descriptor>> loops;
    std::vector<char> seen(input.num_halfedges(), 0);
    for(face_descriptor f : faces)
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, input), input))
      {
        if(!is_patch_border(h) || seen[std::size_t(h)]) continue;
        loops.emplace_back();
        halfedge_descriptor g = h;
        do
        {
          seen[std::size_t(g)] = 1;
          loops.back().push_back(g);
          // next border halfedge of the patch: turn around target(g) inside the patch
          halfedge_descriptor n = next(g, input);
          while(!is_patch_border(n)) n = next(opposite(n, input), input);
          g = n;
        } while(g != h && loops.back().size() <= num_halfedges(input));
      }
    return loops;
  }

  Surface make_band(const std::vector<face_descriptor>& faces, vertex_descriptor first_loop_vertex) const
  {
    {
      // topology before the cut: an annulus
      Data probe;
      copy_patch(probe, faces, [](face_descriptor, vertex_descriptor) { return 0; });
      check_disc_topology(probe.mesh, 2, "band");
    }
    auto loops = patch_loops(faces);
    if(loops.size() != 2) fail("is not a band with two border loops");
    if(first_loop_vertex != vertex_descriptor())
    {
      bool in_second = false;
      for(halfedge_descriptor h : loops[1]) in_second = in_second || source(h, input) == first_loop_vertex;
      if(in_second) std::swap(loops[0], loops[1]);
    }
    const std::vector<halfedge_descriptor> seam = shortest_seam(loops[0], loops[1]);

    // Around every seam vertex the faces left of the seam (seen going from loop 0 to loop 1)
    // take the s = 1 copy: on the edge s = 1 of the square, going up in t, the domain is on the
    // left. The rest take the s = 0 copy.
    std::vector<char> is_seam_edge(input.num_edges(), 0);
    for(halfedge_descriptor h : seam) is_seam_edge[std::size_t(edge(h, input))] = 1;
    std::unordered_map<std::size_t, std::vector<std::size_t>> left_faces; // seam vertex -> faces using s = 1
    for(std::size_t i = 0; i <= seam.size(); ++i)
    {
      const vertex_descriptor v = i < seam.size() ? source(seam[i], input) : target(seam.back(), input);
      const face_descriptor seed = face(i < seam.size() ? seam[i] : seam.back(), input);
      std::vector<std::size_t>& fan = left_faces[std::size_t(v)];
      std::vector<face_descriptor> stack(1, seed);
      fan.push_back(std::size_t(seed));
      while(!stack.empty())
      {
        const face_descriptor f = stack.back();
        stack.pop_back();
        // the halfedge of f that ends at v, and the one that starts there: both edges touch v
        halfedge_descriptor g = halfedge(f, input);
        while(target(g, input) != v) g = next(g, input);
        for(halfedge_descriptor e : {g, next(g, input)})
        {
          if(is_seam_edge[std::size_t(edge(e, input))]) continue;
          const face_descriptor n = face(opposite(e, input), input);
          if(!is_patch_face(n) || std::find(fan.begin(), fan.end(), std::size_t(n)) != fan.end()) continue;
          fan.push_back(std::size_t(n));
          stack.push_back(n);
        }
      }
    }

    auto d = std::make_shared<Data>();
    d->domain = Patch_domain::SEAMED_BAND;
    copy_patch(*d, faces, [&left_faces](face_descriptor f, vertex_descriptor v) {
      const auto it = left_faces.find(std::size_t(v));
      if(it == left_faces.end()) return 0;
      return std::find(it->second.begin(), it->second.end(), std::size_t(f)) != it->second.end() ? 1 : 0;
    });
    check_disc_topology(d->mesh, 1, "band cut along its seam");
    const auto& ends0 = d->copies.at(std::size_t(source(seam.front(), input)));
    const auto& ends1 = d->copies.at(std::size_t(target(seam.back(), input)));
    const std::array<vertex_descriptor, 4> copy_corners = {{ends0[0], ends0[1], ends1[1], ends1[0]}};
    parameterize_square(*d, copy_corners);

    // The two loops by increasing s: loop 0 in its patch direction from the s = 0 copy of the
    // seam start, loop 1 against it from the s = 0 copy of the seam end.
    const std::vector<vertex_descriptor> around =
      loop_in_patch_direction(d->mesh, border_halfedge_from(d->mesh, copy_corners[0]));
    const auto position = [&around](vertex_descriptor c) {
      return std::size_t(std::find(around.begin(), around.end(), c) - around.begin());
    };
    // around: c0 .. c1 (loop 0), c1 .. c2 (seam s = 1), c2 .. c3 (loop 1), c3 .. c0 (seam s = 0)
    std::vector<vertex_descriptor> bottom(around.begin(), around.begin() + position(copy_corners[1]) + 1);
    std::vector<vertex_descriptor> top(around.begin() + position(copy_corners[2]), around.begin() + position(copy_corners[3]) + 1);
    std::reverse(top.begin(), top.end());
    d->loops.push_back(make_loop(*d, bottom));
    d->loops.push_back(make_loop(*d, top));
    return finish(std::move(d));
  }
};

} // namespace internal

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_PATCH_BUILDER_H
