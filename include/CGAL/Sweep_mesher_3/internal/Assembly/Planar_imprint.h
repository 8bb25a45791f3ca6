// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_PLANAR_IMPRINT_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_PLANAR_IMPRINT_H

// Two parts that touch over a plane, triangulated one by one, made to have the same triangles
// there: in the plane's frame (z = constant on it), the borders of both parts' faces in the
// plane are noded where they meet (each one's points that lie on the other's border edges, and
// their crossings), the plane is triangulated once, constrained Delaunay on both borders, and
// each part takes the triangles inside its faces; the faces next to a border edge that got new
// points are fanned to them. Points closer than the snap distance are one point (the first
// part's), so that borders drawn twice by two meshers meet without slivers between them.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {
namespace planar_imprint {

typedef std::array<double, 3> Key; // a point in the plane's frame
typedef std::array<Key, 3> Triangle;
typedef std::pair<Key, Key> Edge;  // undirected: first < second
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;

inline Point_2 point_2(const Key& k) { return Point_2(k[0], k[1]); }
inline Edge edge_of(const Key& a, const Key& b) { return a < b ? Edge(a, b) : Edge(b, a); }
inline double distance_2(const Key& a, const Key& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

// Distance from q to the segment ab in the plane, and the parameter of q's projection.
inline std::pair<double, double> distance_to_segment(const Key& q, const Key& a, const Key& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / length2 : 0;
  t = (std::min)(1.0, (std::max)(0.0, t));
  return {std::hypot(q[0] - a[0] - t * dx, q[1] - a[1] - t * dy), t};
}

// Buckets of a uniform grid over the plane, for points and segments near a point or segment.
class Grid
{
public:
  explicit Grid(double cell) : cell_(cell) {}
  template <class F> void for_cells(double xmin, double ymin, double xmax, double ymax, const F& f) const
  {
    const long i0 = index(xmin), i1 = index(xmax), j0 = index(ymin), j1 = index(ymax);
    for(long i = i0; i <= i1; ++i)
      for(long j = j0; j <= j1; ++j) f(std::make_pair(i, j));
  }
  void insert(double xmin, double ymin, double xmax, double ymax, std::size_t item)
  {
    for_cells(xmin, ymin, xmax, ymax, [&](const std::pair<long, long>& c) { cells_[c].push_back(item); });
  }
  // The items in the cells that the box meets, each once.
  std::vector<std::size_t> near(double xmin, double ymin, double xmax, double ymax) const
  {
    std::vector<std::size_t> items;
    for_cells(xmin, ymin, xmax, ymax, [&](const std::pair<long, long>& c) {
      const auto found = cells_.find(c);
      if(found != cells_.end()) items.insert(items.end(), found->second.begin(), found->second.end());
    });
    std::sort(items.begin(), items.end());
    items.erase(std::unique(items.begin(), items.end()), items.end());
    return items;
  }

private:
  long index(double x) const { return long(std::floor(x / cell_)); }
  double cell_;
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells_;
};

} // namespace planar_imprint

// `soups[0]` and `soups[1]`: two closed parts in the frame of a plane z = `z`; their faces in the
// plane are the triangles with three points at z exactly, the first part's turning
// counterclockwise seen from +z, the second's clockwise; `locked[s][t]` marks triangles of
// part s that must stay as they are (shared with a third part). Returns false, leaving the
// soups as they were, when the plane cannot be imprinted (borders that still cross, points
// that meet).
inline bool imprint_plane_faces(std::array<std::vector<planar_imprint::Triangle>, 2>& soups,
                                const std::array<std::vector<bool>, 2>& locked, double z, double snap)
{
  using namespace planar_imprint;
  typedef CGAL::Triangulation_vertex_base_2<K> Vb;
  typedef CGAL::Constrained_triangulation_face_base_2<K> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag> Cdt;

  std::array<std::vector<Triangle>, 2> plane, rest;
  for(int side = 0; side < 2; ++side)
    for(std::size_t t = 0; t < soups[side].size(); ++t)
    {
      const Triangle& x = soups[side][t];
      bool in_plane = !locked[side][t] && x[0][2] == z && x[1][2] == z && x[2][2] == z;
      if(in_plane)
        in_plane = CGAL::orientation(point_2(x[0]), point_2(x[1]), point_2(x[2])) == (side == 0 ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN);
      (in_plane ? plane : rest)[side].push_back(x);
    }
  if(plane[0].empty() || plane[1].empty()) return false;

  // The border edges of a set of triangles, each the way round its triangle turns.
  const auto directed_border_of = [](const std::vector<Triangle>& triangles) {
    std::set<std::pair<Key, Key>> directed, border;
    for(const Triangle& t : triangles)
      for(std::size_t k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
    for(const auto& [a, b] : directed)
      if(!directed.count({b, a})) border.insert({a, b});
    return border;
  };
  const auto border_of = [&](const std::vector<Triangle>& triangles) {
    std::vector<Edge> border;
    for(const auto& [a, b] : directed_border_of(triangles)) border.push_back(edge_of(a, b));
    std::sort(border.begin(), border.end());
    border.erase(std::unique(border.begin(), border.end()), border.end());
    return border;
  };

  // Border points of the two parts within a tenth of their edges are one point, and then a
  // point of one within a tenth of an edge of the other lies on it: two meshers' polygons of one curve (a circle's
  // chords at different points) then become one polyline through the points of both. The
  // snap distance is the least tolerance (borders drawn alike up to rounding).
  std::array<std::map<Key, double>, 2> border_length; // each border point's shortest border edge
  const auto lengths_of = [](const std::vector<Edge>& border) {
    std::map<Key, double> length;
    for(const Edge& e : border)
      for(const Key& p : {e.first, e.second})
      {
        const double l = distance_2(e.first, e.second);
        auto found = length.find(p);
        if(found == length.end()) length[p] = l;
        else found->second = (std::min)(found->second, l);
      }
    return length;
  };
  std::vector<Edge> first_border = border_of(plane[0]);
  border_length[0] = lengths_of(first_border);
  border_length[1] = lengths_of(border_of(plane[1]));
  double longest = 0;
  for(int side = 0; side < 2; ++side)
    for(const auto& entry : border_length[side]) longest = (std::max)(longest, entry.second);
  const double cell = (std::max)(longest, 4 * snap);
  const auto tolerance = [&](double length_here, double length_there) {
    return (std::max)(snap, 0.1 * (std::min)(length_here, length_there));
  };
  // Corners of a border (turning by more than 30 degrees, or where more than two border edges
  // meet) stay where they are: of two points to be made one, a corner takes the other, and two
  // corners are made one only within the snap distance.
  const auto corners_of = [&](const std::vector<Triangle>& triangles) {
    std::map<Key, std::vector<Key>> in, out;
    for(const auto& [a, b] : directed_border_of(triangles))
    {
      out[a].push_back(b);
      in[b].push_back(a);
    }
    std::set<Key> corners;
    for(const auto& [p, next] : out)
    {
      const std::vector<Key>& previous = in[p];
      if(next.size() != 1 || previous.size() != 1)
      {
        corners.insert(p);
        continue;
      }
      const double ux = p[0] - previous[0][0], uy = p[1] - previous[0][1], vx = next[0][0] - p[0], vy = next[0][1] - p[1];
      const double cosine = (ux * vx + uy * vy) / (std::hypot(ux, uy) * std::hypot(vx, vy));
      if(cosine < std::cos(30 * CGAL_PI / 180)) corners.insert(p);
    }
    return corners;
  };
  const std::array<std::set<Key>, 2> corners{corners_of(plane[0]), corners_of(plane[1])};
  // A point moves to a point of the other border only along its own border: onto one of its
  // edges, not past the next point (which would fold the border back where it turns).
  std::array<std::map<Key, std::vector<Key>>, 2> neighbours;
  for(int side = 0; side < 2; ++side)
    for(const Edge& e : border_of(plane[side]))
    {
      neighbours[side][e.first].push_back(e.second);
      neighbours[side][e.second].push_back(e.first);
    }
  // How far a point of one curve may lie from the other's chord and still be on the same
  // curve: the chord's sagitta, from the border's turn at its ends (a circle's chord of length
  // L turning by t at its ends is L t / 8 from the arc), with a margin; two curves closer
  // than that (coaxial discs of nearly equal radii) are not told apart.
  const auto turns_of = [&](const std::map<Key, std::vector<Key>>& next, const std::set<Key>& corner) {
    std::map<Key, double> turn;
    for(const auto& [p, around] : next)
    {
      if(around.size() != 2 || corner.count(p)) { turn[p] = 0; continue; }
      const double ux = p[0] - around[0][0], uy = p[1] - around[0][1], vx = around[1][0] - p[0], vy = around[1][1] - p[1];
      turn[p] = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy); // from the edge in to the edge out
    }
    return turn;
  };
  std::array<std::map<Key, double>, 2> turn{turns_of(neighbours[0], corners[0]), turns_of(neighbours[1], corners[1])};
  const auto on_curve_tolerance = [&](int side, const Key& a, const Key& b) {
    const double length = distance_2(a, b);
    const double bend = (std::max)(turn[side][a], turn[side][b]);
    return (std::max)(snap, (std::min)(0.1 * length, 1.5 * length * bend / 8));
  };
  const auto near_curve = [&](int side, const Key& x, const Key& v) {
    for(const Key& n : neighbours[side][v])
      if(distance_to_segment(x, v, n).first <= on_curve_tolerance(side, v, n)) return true;
    return false;
  };
  const auto moves_along = [&](int side, const Key& from, const Key& to) {
    if(distance_2(from, to) <= snap) return true;
    for(const Key& next : neighbours[side][from])
    {
      const double dx = next[0] - from[0], dy = next[1] - from[1];
      const double t = ((to[0] - from[0]) * dx + (to[1] - from[1]) * dy) / (dx * dx + dy * dy);
      if(t >= 0 && t < 1) return true;
    }
    return false;
  };
  std::vector<Key> first_points;
  for(const auto& entry : border_length[0]) first_points.push_back(entry.first);
  Grid point_grid(cell);
  for(std::size_t p = 0; p < first_points.size(); ++p)
    point_grid.insert(first_points[p][0], first_points[p][1], first_points[p][0], first_points[p][1], p);
  std::array<std::map<Key, Key>, 2> renamed; // each part's points that become the other's
  for(const auto& [q, length] : border_length[1])
  {
    if(border_length[0].count(q)) continue; // a point of both already
    double best = HUGE_VAL;
    std::optional<Key> nearest;
    for(std::size_t p : point_grid.near(q[0], q[1], q[0], q[1]))
    {
      const double d = distance_2(first_points[p], q);
      if(d <= tolerance(border_length[0][first_points[p]], length) && d < best)
      {
        best = d;
        nearest = first_points[p];
      }
    }
    if(!nearest || !near_curve(0, q, *nearest) || !near_curve(1, *nearest, q)) continue;
    const bool corner_here = corners[1].count(q) > 0, corner_there = corners[0].count(*nearest) > 0;
    if(corner_here && corner_there && best > snap) continue;
    if(corner_here && !corner_there)
    {
      if(!renamed[0].count(*nearest) && moves_along(0, *nearest, q)) renamed[0][*nearest] = q;
    }
    else if(moves_along(1, q, *nearest)) renamed[1][q] = *nearest;
  }
  const auto rename = [&](std::vector<Triangle>& triangles, const std::map<Key, Key>& to) {
    std::vector<Triangle> kept;
    for(Triangle t : triangles)
    {
      for(Key& k : t)
      {
        const auto found = to.find(k);
        if(found != to.end()) k = found->second;
      }
      if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return false; // a triangle snapped flat
      kept.push_back(t);
    }
    triangles = std::move(kept);
    return true;
  };
  std::array<std::vector<Triangle>, 2> before = soups;
  for(int side = 0; side < 2; ++side)
    if(!rename(plane[side], renamed[side]) || !rename(rest[side], renamed[side])) return false;
  first_border = border_of(plane[0]);
  border_length[0] = lengths_of(first_border);
  const std::array<std::vector<Edge>, 2> border{first_border, border_of(plane[1])};
  for(int side = 0; side < 2; ++side)
  {
    neighbours[side].clear();
    for(const Edge& e : border[side])
    {
      neighbours[side][e.first].push_back(e.second);
      neighbours[side][e.second].push_back(e.first);
    }
    turn[side] = turns_of(neighbours[side], corners_of(plane[side]));
  }
  // Each border edge the way round that has its part's plane faces on the left (the second
  // part's turn clockwise).
  std::array<std::set<std::pair<Key, Key>>, 2> left_of{directed_border_of(plane[0]), {}};
  for(const auto& [a, b] : directed_border_of(plane[1])) left_of[1].insert({b, a});
  border_length[1] = lengths_of(border[1]);

  // New points on border edges, by the edge and its parameter: the other border's points on
  // it, then the crossings that remain.
  std::map<Edge, std::vector<std::pair<double, Key>>> splits;
  const auto grid_of = [&](const std::vector<Edge>& edges) {
    Grid grid(cell);
    for(std::size_t e = 0; e < edges.size(); ++e)
    {
      const Key &a = edges[e].first, &b = edges[e].second;
      const double margin = 0.1 * distance_2(a, b) + snap;
      grid.insert((std::min)(a[0], b[0]) - margin, (std::min)(a[1], b[1]) - margin, (std::max)(a[0], b[0]) + margin,
                  (std::max)(a[1], b[1]) + margin, e);
    }
    return grid;
  };
  for(int side = 0; side < 2; ++side)
  {
    const Grid edge_grid = grid_of(border[1 - side]);
    for(const auto& entry : border_length[side])
      for(std::size_t o : edge_grid.near(entry.first[0], entry.first[1], entry.first[0], entry.first[1]))
      {
        const Key& q = entry.first;
        const Edge& other = border[1 - side][o];
        if(q == other.first || q == other.second) continue;
        const auto [distance, t] = distance_to_segment(q, other.first, other.second);
        const double here = on_curve_tolerance(1 - side, other.first, other.second);
        // Near an end too: the points met above are one already, so a point still beside an
        // end is one that its own border has there as well. Not one that is off the edge's
        // end (its projection at the end but for the rounding).
        const double along = t * distance_2(other.first, other.second);
        if(distance <= here && along > snap && distance_2(other.first, other.second) - along > snap)
          splits[other].emplace_back(t, q);
      }
  }
  // Each border edge cut at its new points, as pieces that remember their edge.
  struct Piece
  {
    Key from, to;
    Edge edge;
  };
  const auto pieces_of = [&](int side) {
    std::vector<Piece> pieces;
    for(const Edge& e : border[side])
    {
      Key from = e.first;
      const auto found = splits.find(e);
      if(found != splits.end())
      {
        std::sort(found->second.begin(), found->second.end());
        for(const auto& point : found->second)
          if(point.second != from)
          {
            pieces.push_back({from, point.second, e});
            from = point.second;
          }
      }
      pieces.push_back({from, e.second, e});
    }
    return pieces;
  };
  {
    const std::vector<Piece> first = pieces_of(0), second = pieces_of(1);
    std::vector<Edge> second_edges;
    for(const Piece& piece : second) second_edges.push_back(edge_of(piece.from, piece.to));
    const Grid edge_grid = grid_of(second_edges);
    for(const Piece& e : first)
      for(std::size_t o : edge_grid.near((std::min)(e.from[0], e.to[0]), (std::min)(e.from[1], e.to[1]),
                                         (std::max)(e.from[0], e.to[0]), (std::max)(e.from[1], e.to[1])))
      {
        const Piece& f = second[o];
        const Point_2 a = point_2(e.from), b = point_2(e.to), c = point_2(f.from), d = point_2(f.to);
        const CGAL::Orientation oc = CGAL::orientation(a, b, c), od = CGAL::orientation(a, b, d);
        const CGAL::Orientation oa = CGAL::orientation(c, d, a), ob = CGAL::orientation(c, d, b);
        if(oc == CGAL::COLLINEAR || od == CGAL::COLLINEAR || oc == od || oa == CGAL::COLLINEAR || ob == CGAL::COLLINEAR || oa == ob)
          continue;
        const double dx = b.x() - a.x(), dy = b.y() - a.y(), ex = d.x() - c.x(), ey = d.y() - c.y();
        const double t = ((c.x() - a.x()) * ey - (c.y() - a.y()) * ex) / (dx * ey - dy * ex);
        const Key x{a.x() + t * dx, a.y() + t * dy, z};
        if((std::min)({distance_2(x, e.from), distance_2(x, e.to), distance_2(x, f.from), distance_2(x, f.to)}) <= snap)
          continue; // a crossing at an end: the end is on the other edge
        for(const Edge& whole : {e.edge, f.edge}) splits[whole].emplace_back(distance_to_segment(x, whole.first, whole.second).second, x);
      }
  }

  for(auto& [e, points] : splits)
  {
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end(), [](const auto& p, const auto& q) { return p.second == q.second; }),
                 points.end());
  }

  // The noded borders are the constraints; the points are theirs, the interior points of the
  // first part's plane faces, and those of the second's outside the first's.
  std::set<Edge> constraints;
  std::array<std::set<std::pair<Key, Key>>, 2> left_pieces; // the pieces, each with its part on the left
  for(int side = 0; side < 2; ++side)
    for(const Piece& piece : pieces_of(side))
    {
      constraints.insert(edge_of(piece.from, piece.to));
      if(left_of[side].count({piece.edge.first, piece.edge.second})) left_pieces[side].insert({piece.from, piece.to});
      else left_pieces[side].insert({piece.to, piece.from});
    }
  Cdt cdt;
  std::map<Key, Cdt::Vertex_handle> handle;
  const auto insert = [&](const Key& k) {
    if(!handle.count(k)) handle[k] = cdt.insert(point_2(k));
  };
  try
  {
    for(const Edge& e : constraints)
    {
      insert(e.first);
      insert(e.second);
    }
    for(const Edge& e : constraints) cdt.insert_constraint(handle.at(e.first), handle.at(e.second));
  }
  catch(const std::exception&)
  {
    soups = before;
    return false;
  }
  if(cdt.number_of_vertices() != handle.size())
  {
    soups = before;
    return false;
  }

  // Regions of faces between constraints, each inside or outside each part's plane faces. Told
  // by the way round of the borders, not by where the faces' centroids are: the rounding of a
  // tilted plane leaves a straight border's points a little off their line, and the slivers
  // between them and the hull have no centroid on the right side.
  const auto regions = [&](std::map<Cdt::Face_handle, std::size_t>& region) {
    region.clear();
    std::size_t count = 0;
    for(Cdt::Face_handle f : cdt.finite_face_handles())
    {
      if(region.count(f)) continue;
      region[f] = count;
      std::vector<Cdt::Face_handle> stack{f};
      while(!stack.empty())
      {
        const Cdt::Face_handle g = stack.back();
        stack.pop_back();
        for(int i = 0; i < 3; ++i)
        {
          const Cdt::Face_handle h = g->neighbor(i);
          if(cdt.is_infinite(h) || g->is_constrained(i) || region.count(h)) continue;
          region[h] = count;
          stack.push_back(h);
        }
      }
      ++count;
    }
    return count;
  };
  const auto key_of_vertex = [&](Cdt::Vertex_handle v) { return Key{v->point().x(), v->point().y(), z}; };
  // 1 inside, -1 outside, 0 not known yet; nullopt: the borders disagree.
  const auto classify = [&](const std::map<Cdt::Face_handle, std::size_t>& region,
                            std::size_t count) -> std::optional<std::vector<std::array<bool, 2>>> {
    std::vector<std::array<int, 2>> status(count, {0, 0});
    std::vector<std::vector<std::pair<std::size_t, std::array<bool, 2>>>> across(count); // regions over a constraint
    for(const auto& [f, r] : region)
      for(int i = 0; i < 3; ++i)
      {
        if(!f->is_constrained(i)) continue;
        const Key u = key_of_vertex(f->vertex(Cdt::ccw(i))), v = key_of_vertex(f->vertex(Cdt::cw(i))); // f on the left of u -> v
        std::array<bool, 2> border_of_side{false, false};
        for(int side = 0; side < 2; ++side)
        {
          int vote = 0;
          if(left_pieces[side].count({u, v})) vote = 1;
          else if(left_pieces[side].count({v, u})) vote = -1;
          if(vote == 0) continue;
          border_of_side[side] = true;
          if(status[r][side] == -vote) return std::nullopt;
          status[r][side] = vote;
        }
        const Cdt::Face_handle h = f->neighbor(i);
        if(!cdt.is_infinite(h)) across[r].push_back({region.at(h), border_of_side});
      }
    // A region that no border of a part bounds is on the side of that part that its
    // neighbours across the other part's border are.
    for(bool changed = true; changed;)
    {
      changed = false;
      for(std::size_t r = 0; r < count; ++r)
        for(const auto& [o, border_of_side] : across[r])
          for(int side = 0; side < 2; ++side)
            if(!border_of_side[side] && status[r][side] == 0 && status[o][side] != 0)
            {
              status[r][side] = status[o][side];
              changed = true;
            }
    }
    std::vector<std::array<bool, 2>> in(count);
    for(std::size_t r = 0; r < count; ++r)
      for(int side = 0; side < 2; ++side) in[r][side] = status[r][side] == 1;
    return in;
  };
  std::map<Cdt::Face_handle, std::size_t> region;
  std::size_t count = regions(region);
  std::optional<std::vector<std::array<bool, 2>>> classified = classify(region, count);
  if(!classified)
  {
    soups = before;
    return false;
  }
  std::vector<std::array<bool, 2>> region_in = *classified;

  // Interior points, each kept off the constraints and the points already there by a quarter
  // of its own shortest edge (a point of one part just beside the other's border).
  std::array<std::map<Key, double>, 2> shortest;
  for(int side = 0; side < 2; ++side)
    for(const Triangle& t : plane[side])
      for(std::size_t k = 0; k < 3; ++k)
        for(const Key& p : {t[k], t[(k + 1) % 3]})
        {
          const double length = distance_2(t[k], t[(k + 1) % 3]);
          auto found = shortest[side].find(p);
          if(found == shortest[side].end()) shortest[side][p] = length;
          else found->second = (std::min)(found->second, length);
        }
  std::vector<Key> interior;
  for(int side = 0; side < 2; ++side)
    for(const auto& [p, length] : shortest[side])
    {
      if(handle.count(p)) continue;
      const Cdt::Face_handle f = cdt.locate(point_2(p));
      if(cdt.is_infinite(f) || (side == 1 && region_in[region[f]][0])) continue;
      const double keep_off = 0.25 * length;
      bool clear = true;
      for(int i = 0; i < 3 && clear; ++i)
      {
        const Key a{f->vertex(i)->point().x(), f->vertex(i)->point().y(), z};
        const Key b{f->vertex(Cdt::cw(i))->point().x(), f->vertex(Cdt::cw(i))->point().y(), z};
        if(distance_2(p, a) < keep_off) clear = false;
        else if(f->is_constrained(Cdt::ccw(i)) && distance_to_segment(p, a, b).first < keep_off) clear = false;
      }
      if(clear) interior.push_back(p);
    }
  // Points that the part's other faces use (where a face meets the plane's only at a point).
  for(int side = 0; side < 2; ++side)
  {
    std::set<Key> used;
    for(const Triangle& t : rest[side]) used.insert(t.begin(), t.end());
    for(const auto& [p, length] : shortest[side])
      if(used.count(p) && !handle.count(p)) interior.push_back(p);
  }
  for(const Key& p : interior) insert(p);
  if(cdt.number_of_vertices() != handle.size())
  {
    soups = before;
    return false;
  }
  count = regions(region);
  classified = classify(region, count);
  if(!classified)
  {
    soups = before;
    return false;
  }
  region_in = *classified;

  // Each part: its other faces, fanned to the new points of its border edges, and the
  // triangles of the regions inside its plane faces.
  const auto fanned = [&](const Triangle& t, std::vector<Triangle>& out, const auto& self) -> void {
    for(std::size_t k = 0; k < 3; ++k)
    {
      const Key &a = t[k], &b = t[(k + 1) % 3], &c = t[(k + 2) % 3];
      const auto found = splits.find(edge_of(a, b));
      if(found == splits.end()) continue;
      std::vector<Key> along{a};
      for(const auto& point : found->second) along.push_back(point.second);
      along.push_back(b);
      if(a > b) std::reverse(along.begin() + 1, along.end() - 1); // the splits run from the smaller end
      for(std::size_t i = 0; i + 1 < along.size(); ++i) self(Triangle{along[i], along[i + 1], c}, out, self);
      return;
    }
    out.push_back(t);
  };
  std::array<std::vector<Triangle>, 2> result;
  std::array<double, 2> area_before{0, 0}, area_after{0, 0};
  for(int side = 0; side < 2; ++side)
  {
    for(const Triangle& t : rest[side])
    {
      // a triangle's sub-edges are never split again: only whole border edges are in `splits`
      std::vector<Triangle> pieces;
      fanned(t, pieces, fanned);
      result[side].insert(result[side].end(), pieces.begin(), pieces.end());
    }
    for(const Triangle& t : plane[side])
      area_before[side] += std::abs(CGAL::area(point_2(t[0]), point_2(t[1]), point_2(t[2])));
  }
  for(Cdt::Face_handle f : cdt.finite_face_handles())
    for(int side = 0; side < 2; ++side)
      if(region_in[region[f]][side])
      {
        const Key a{f->vertex(0)->point().x(), f->vertex(0)->point().y(), z};
        const Key b{f->vertex(1)->point().x(), f->vertex(1)->point().y(), z};
        const Key c{f->vertex(2)->point().x(), f->vertex(2)->point().y(), z};
        result[side].push_back(side == 0 ? Triangle{a, b, c} : Triangle{a, c, b});
        area_after[side] += std::abs(cdt.triangle(f).area());
      }
  for(int side = 0; side < 2; ++side)
    if(std::abs(area_after[side] - area_before[side]) > 0.01 * area_before[side])
    {
      soups = before;
      return false;
    }
  soups = std::move(result);
  return true;
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_PLANAR_IMPRINT_H
