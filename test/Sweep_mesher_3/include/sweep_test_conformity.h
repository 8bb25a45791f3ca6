// Conformity of a hexahedral mesh, for the tests: each interior face is shared by exactly two
// hexahedra, the tagged boundary quads are exactly the faces used once, and they form a closed
// 2-manifold (every edge used once in each direction).
#ifndef SWEEP_TEST_CONFORMITY_H
#define SWEEP_TEST_CONFORMITY_H

#include "sweep_test_checks.h"

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>

#include <algorithm>
#include <array>
#include <map>

namespace sweep_test {

template <class Point_3>
void check_conformity(const CGAL::Sweep_3::Hexahedral_mesh_3<Point_3>& mesh)
{
  static const int hex_faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::map<std::array<std::size_t, 4>, int> uses;
  for(const auto& h : mesh.hexahedra())
    for(const auto& f : hex_faces)
    {
      std::array<std::size_t, 4> key = {h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      std::sort(key.begin(), key.end());
      ++uses[key];
    }
  std::size_t once = 0, more = 0;
  for(const auto& u : uses) { once += u.second == 1; more += u.second > 2; }
  SWEEP_CHECK(more == 0);
  SWEEP_CHECK(once == mesh.boundary_quads().size());
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for(const auto& q : mesh.boundary_quads())
  {
    std::array<std::size_t, 4> key = {q.vertices[0], q.vertices[1], q.vertices[2], q.vertices[3]};
    std::sort(key.begin(), key.end());
    SWEEP_CHECK(uses[key] == 1);
    for(int c = 0; c < 4; ++c) ++directed[{q.vertices[c], q.vertices[(c + 1) % 4]}];
  }
  std::size_t unmatched = 0;
  for(const auto& e : directed) unmatched += e.second != 1 || directed.count({e.first.second, e.first.first}) == 0;
  SWEEP_CHECK(unmatched == 0);
}

} // namespace sweep_test

#endif
