// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_SHARED_SURFACES_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_SHARED_SURFACES_H

// Where the parts of an imprinted assembly touch: the triangles that two parts have in common
// (the same three points, turned the other way round, as a CAD kernel's fragment or imprint and
// merge export gives them), grouped into connected surfaces.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// A connected surface shared by two parts: its triangles in each (face indices, in the same
// order: `first_faces[k]` and `second_faces[k]` are the same triangle).
struct Shared_surface
{
  std::size_t first_part = 0, second_part = 0;
  std::vector<std::size_t> first_faces, second_faces;
};

namespace shared_surfaces {

typedef std::array<double, 3> Coordinates;

// A triangle by its points, whatever the vertex it starts at, and which way round it turns.
struct Triangle_key
{
  std::array<Coordinates, 3> points; // sorted
  bool operator<(const Triangle_key& other) const { return points < other.points; }
};

template <class Point_3>
std::pair<Triangle_key, bool> key_of(const Point_3& a, const Point_3& b, const Point_3& c)
{
  const auto coordinates = [](const Point_3& p) {
    return Coordinates{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  std::array<Coordinates, 3> cycle{coordinates(a), coordinates(b), coordinates(c)};
  // Rotate the smallest point first; the turn is then told by the order of the two others.
  const std::size_t first = std::size_t(std::min_element(cycle.begin(), cycle.end()) - cycle.begin());
  std::rotate(cycle.begin(), cycle.begin() + first, cycle.end());
  const bool turn = cycle[1] < cycle[2];
  Triangle_key key{cycle};
  std::sort(key.points.begin(), key.points.end());
  return {key, turn};
}

inline std::string point_text(const Coordinates& p)
{
  std::ostringstream text;
  text << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return text.str();
}

} // namespace shared_surfaces

// The shared surfaces of the parts (closed, outward oriented triangle meshes in one frame).
// Throws `Error_code::ASSEMBLY_MISMATCH` when a triangle is in three parts or in two parts
// turned the same way (the parts overlap), naming the parts and the triangle.
template <class Point_3>
std::vector<Shared_surface> find_shared_surfaces(const std::vector<Surface_mesh<Point_3>>& parts)
{
  using namespace shared_surfaces;
  struct Occurrence
  {
    std::size_t part, face;
    bool turn;
  };
  std::map<Triangle_key, std::vector<Occurrence>> occurrences;
  for(std::size_t p = 0; p < parts.size(); ++p)
    for(auto f : parts[p].faces())
    {
      std::array<Point_3, 3> x;
      std::size_t i = 0;
      for(auto v : vertices_around_face(parts[p].halfedge(f), parts[p])) x[i++ % 3] = parts[p].point(v);
      const auto key = key_of(x[0], x[1], x[2]);
      occurrences[key.first].push_back({p, std::size_t(f), key.second});
    }
  // By pair of parts, their common triangles.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, std::size_t>>> common;
  for(const auto& entry : occurrences)
  {
    const std::vector<Occurrence>& in = entry.second;
    if(in.size() == 1) continue;
    const std::string where = "the triangle " + point_text(entry.first.points[0]) + ", " +
                              point_text(entry.first.points[1]) + ", " + point_text(entry.first.points[2]);
    if(in.size() > 2 || in[0].part == in[1].part)
      throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                        "parts " + std::to_string(in[0].part + 1) + " and " + std::to_string(in[1].part + 1) +
                          (in.size() > 2 ? " and " + std::to_string(in[2].part + 1) : std::string()) + " all have " + where +
                          ": a surface can be shared by two parts only");
    if(in[0].turn == in[1].turn)
      throw Sweep_error(Error_code::ASSEMBLY_MISMATCH,
                        "parts " + std::to_string(in[0].part + 1) + " and " + std::to_string(in[1].part + 1) + " overlap: " +
                          where + " bounds both on the same side");
    const bool ordered = in[0].part < in[1].part;
    const Occurrence& a = ordered ? in[0] : in[1];
    const Occurrence& b = ordered ? in[1] : in[0];
    common[{a.part, b.part}].emplace_back(a.face, b.face);
  }
  // Each pair's common triangles, split into surfaces connected across edges of the first part.
  std::vector<Shared_surface> surfaces;
  for(const auto& entry : common)
  {
    const Surface_mesh<Point_3>& first = parts[entry.first.first];
    std::map<std::size_t, std::size_t> index_of_face;
    for(std::size_t k = 0; k < entry.second.size(); ++k) index_of_face[entry.second[k].first] = k;
    std::vector<std::size_t> component(entry.second.size(), std::size_t(-1));
    std::size_t components = 0;
    for(std::size_t seed = 0; seed < entry.second.size(); ++seed)
    {
      if(component[seed] != std::size_t(-1)) continue;
      std::vector<std::size_t> stack{seed};
      component[seed] = components;
      while(!stack.empty())
      {
        const std::size_t k = stack.back();
        stack.pop_back();
        const typename Surface_mesh<Point_3>::Face_index f(entry.second[k].first);
        for(auto h : halfedges_around_face(first.halfedge(f), first))
        {
          const auto g = first.face(first.opposite(h));
          if(g == Surface_mesh<Point_3>::null_face()) continue;
          const auto found = index_of_face.find(std::size_t(g));
          if(found == index_of_face.end() || component[found->second] != std::size_t(-1)) continue;
          component[found->second] = components;
          stack.push_back(found->second);
        }
      }
      ++components;
    }
    for(std::size_t c = 0; c < components; ++c)
    {
      Shared_surface surface;
      surface.first_part = entry.first.first;
      surface.second_part = entry.first.second;
      for(std::size_t k = 0; k < entry.second.size(); ++k)
        if(component[k] == c)
        {
          surface.first_faces.push_back(entry.second[k].first);
          surface.second_faces.push_back(entry.second[k].second);
        }
      surfaces.push_back(std::move(surface));
    }
  }
  return surfaces;
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_ASSEMBLY_SHARED_SURFACES_H
