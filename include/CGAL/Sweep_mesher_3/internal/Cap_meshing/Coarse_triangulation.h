// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_COARSE_TRIANGULATION_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_COARSE_TRIANGULATION_H

// The pieces of the cap mesher's coarse triangulation (Uv_quad_mesher.h): its edges with their
// fine nodes, the nesting level of its faces (inside the domain or in a hole), and a hash of
// points by cell for the distance tests of the interior points.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Uv_loop_coarsening.h>

#include <cmath>
#include <cstddef>
#include <list>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {
namespace uv_quad {

// A coarse edge and the fine nodes inside it, listed from its smaller to its larger end id.
struct Coarse_edge
{
  std::vector<std::size_t> inner_nodes;
  bool on_boundary = false;
  bool flipped = false; // an even number of inner nodes: carries parity
  std::size_t segments() const { return inner_nodes.size() + 1; }
};

typedef std::pair<std::size_t, std::size_t> Edge_key;
inline Edge_key edge_key(std::size_t a, std::size_t b) { return a < b ? Edge_key(a, b) : Edge_key(b, a); }

struct Face_info
{
  int nesting_level = -1;
  int index = -1;
};

// Nesting level of each face: 0 outside, 1 inside the outer loop, 2 in a hole...
template <class CDT>
void mark_nesting_levels(CDT& cdt)
{
  typedef typename CDT::Face_handle Face_handle;
  typedef typename CDT::Edge Edge;
  for(Face_handle f : cdt.all_face_handles()) f->info().nesting_level = -1;
  std::list<Edge> border;
  auto flood = [&](Face_handle start, int level) {
    if(start->info().nesting_level != -1) return;
    std::list<Face_handle> queue(1, start);
    while(!queue.empty())
    {
      Face_handle f = queue.front();
      queue.pop_front();
      if(f->info().nesting_level != -1) continue;
      f->info().nesting_level = level;
      for(int i = 0; i < 3; ++i)
      {
        Face_handle g = f->neighbor(i);
        if(g->info().nesting_level != -1) continue;
        if(cdt.is_constrained(Edge(f, i))) border.push_back(Edge(f, i));
        else queue.push_back(g);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while(!border.empty())
  {
    const Edge e = border.front();
    border.pop_front();
    Face_handle g = e.first->neighbor(e.second);
    if(g->info().nesting_level == -1) flood(g, e.first->info().nesting_level + 1);
  }
}

// Points hashed in square cells, to find the earlier points near a new one.
class Point_cells
{
public:
  Point_cells(double umin, double vmin, double spacing) : umin_(umin), vmin_(vmin), spacing_(spacing) {}
  long long cell_of(const Uv& p, long long di = 0, long long dj = 0) const
  {
    const long long i = (long long)std::floor((p.u - umin_) / spacing_) + di;
    const long long j = (long long)std::floor((p.v - vmin_) / spacing_) + dj;
    return i * 1000003LL + j;
  }
  void insert(const Uv& p, std::size_t index) { cells_[cell_of(p)].push_back(index); }
  const std::vector<std::size_t>* near(const Uv& p, long long di, long long dj) const
  {
    const auto it = cells_.find(cell_of(p, di, dj));
    return it == cells_.end() ? nullptr : &it->second;
  }

private:
  double umin_, vmin_, spacing_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

} // namespace uv_quad
} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_COARSE_TRIANGULATION_H
