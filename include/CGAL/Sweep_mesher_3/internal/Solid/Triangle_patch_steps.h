// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_PATCH_STEPS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_PATCH_STEPS_H

// The steps that build a Triangle_patch_surface_3: the patch copied (a band cut along a seam),
// its border fixed, Surface_mesh_parameterization's parameterizers tried in turn, each uv map
// checked one to one, and the result packed. Included by Triangle_patch_builder.h only.

#ifndef CGAL_SWEEP_MESHER_3_TRIANGLE_PATCH_PARAMETERIZATION_H
#error "include <CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h> instead"
#endif

namespace CGAL {
namespace Sweep_3 {
namespace internal {

template <class Point_3>
struct Triangle_patch_steps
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

  Triangle_patch_steps(const Mesh& mesh, const std::vector<face_descriptor>& faces,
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
    typedef Parameterization_solver_traits Solver;
    auto parameterized = m.template add_property_map<vertex_descriptor, bool>("v:sweep_parameterized", false).first;
    for(vertex_descriptor v : vertices(m)) parameterized[v] = false;
    const auto vimap = get(boost::vertex_index, m);
    SMP::Error_code status = SMP::OK;
    switch(method)
    {
      case Patch_parameterizer::MEAN_VALUE:
      case Patch_parameterizer::MEAN_VALUE_HOLES_FILLED:
        status = SMP::Mean_value_coordinates_parameterizer_3<Mesh, Border, Solver>(border).parameterize(m, bhd, uv, vimap, parameterized);
        break;
      case Patch_parameterizer::TUTTE_BARYCENTRIC:
      case Patch_parameterizer::TUTTE_BARYCENTRIC_HOLES_FILLED:
        status = SMP::Barycentric_mapping_parameterizer_3<Mesh, Border, Solver>(border).parameterize(m, bhd, uv, vimap, parameterized);
        break;
      case Patch_parameterizer::DISCRETE_AUTHALIC:
        status = SMP::Discrete_authalic_parameterizer_3<Mesh, Border, Solver>(border).parameterize(m, bhd, uv, vimap, parameterized);
        break;
      case Patch_parameterizer::DISCRETE_CONFORMAL:
        status = SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border, Solver>(border).parameterize(m, bhd, uv, vimap, parameterized);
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

};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_PATCH_STEPS_H
