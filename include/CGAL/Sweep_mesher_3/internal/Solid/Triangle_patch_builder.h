// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_PATCH_BUILDER_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_TRIANGLE_PATCH_BUILDER_H

// How each kind of Triangle_patch_surface_3 is built: a cap (its plane's coordinates, or the
// unit disc), a linking face (the unit square with its corners; cut along its crease when its left
// and right sides are that crease's two sides), an annular band (cut along its shortest seam),
// each by the steps of Triangle_patch_steps.h.
// Included by CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h only, after the class.

#ifndef CGAL_SWEEP_MESHER_3_TRIANGLE_PATCH_PARAMETERIZATION_H
#error "include <CGAL/Sweep_mesher_3/Triangle_patch_parameterization.h> instead"
#endif

#include <CGAL/Sweep_mesher_3/internal/Solid/Triangle_patch_steps.h>

namespace CGAL {
namespace Sweep_3 {

namespace internal {

// The three kinds of patch (cap, linking face, annular band), on the steps of
// Triangle_patch_steps.h.
template <class Point_3>
struct Triangle_patch_builder : Triangle_patch_steps<Point_3>
{
  typedef Triangle_patch_steps<Point_3> Steps;
  typedef typename Steps::Surface Surface;
  typedef typename Steps::Mesh Mesh;
  typedef typename Steps::Point_2 Point_2;
  typedef typename Steps::Data Data;
  typedef typename Steps::vertex_descriptor vertex_descriptor;
  typedef typename Steps::halfedge_descriptor halfedge_descriptor;
  typedef typename Steps::face_descriptor face_descriptor;
  using Steps::input;
  using Steps::options;
  using Steps::fail;
  using Steps::is_patch_face;
  using Steps::is_patch_border;
  using Steps::is_on_patch_border;
  using Steps::copy_patch;
  using Steps::border_cycles;
  using Steps::check_disc_topology;
  using Steps::run;
  using Steps::total_signed_area;
  using Steps::check_bijective;
  using Steps::parameterize;
  using Steps::loop_in_patch_direction;
  using Steps::make_loop;
  using Steps::finish;
  using Steps::snap_square_corners;

  using Steps::Steps;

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

  // Around every vertex of `seam` (a path of interior edges), the faces left of it (seen going
  // along it), by vertex: cut there, those take copy 1 of the vertex, the others copy 0.
  std::unordered_map<std::size_t, std::vector<std::size_t>> faces_left_of(const std::vector<halfedge_descriptor>& seam) const
  {
    std::vector<char> is_seam_edge(input.num_edges(), 0);
    for(halfedge_descriptor h : seam) is_seam_edge[std::size_t(edge(h, input))] = 1;
    std::unordered_map<std::size_t, std::vector<std::size_t>> left_faces;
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
    return left_faces;
  }

  // The patch copied with the vertices of `seam` doubled: copy 1 for the faces left of it.
  void copy_cut_along(Data& d, const std::vector<face_descriptor>& faces, const std::vector<halfedge_descriptor>& seam) const
  {
    const auto left_faces = faces_left_of(seam);
    copy_patch(d, faces, [&left_faces](face_descriptor f, vertex_descriptor v) {
      const auto it = left_faces.find(std::size_t(v));
      if(it == left_faces.end()) return 0;
      return std::find(it->second.begin(), it->second.end(), std::size_t(f)) != it->second.end() ? 1 : 0;
    });
  }

  // A linking face whose left and right sides are the two sides of one crease `crease` (the
  // halfedges of its left side, from the source cap to the target cap): the side of a teardrop,
  // or of an extruded profile whose every vertical edge but one is filleted, a band of one face.
  // As a patch it is an annulus; cut along the crease it is a disc with the usual four corners.
  Surface make_linking_cut_along(const std::vector<face_descriptor>& faces, const std::vector<halfedge_descriptor>& crease) const
  {
    auto d = std::make_shared<Data>();
    d->domain = Patch_domain::UNIT_SQUARE;
    copy_cut_along(*d, faces, crease);
    check_disc_topology(d->mesh, 1, "linking face cut along its crease");
    const auto& bottom = d->copies.at(std::size_t(source(crease.front(), input)));
    const auto& top = d->copies.at(std::size_t(target(crease.back(), input)));
    // the left side runs up the copy-1 side of the crease, the right side down the copy-0 one
    const std::array<vertex_descriptor, 4> copy_corners = {{bottom[1], top[1], top[0], bottom[0]}};
    parameterize_square(*d, copy_corners);
    d->loops.push_back(make_loop(*d, loop_in_patch_direction(d->mesh, border_halfedge_from(d->mesh, copy_corners[0]))));
    return finish(std::move(d));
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

    // On the edge s = 1 of the square, going up in t, the domain is on the left: the faces left
    // of the seam take the s = 1 copy of its vertices.
    auto d = std::make_shared<Data>();
    d->domain = Patch_domain::SEAMED_BAND;
    copy_cut_along(*d, faces, seam);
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
