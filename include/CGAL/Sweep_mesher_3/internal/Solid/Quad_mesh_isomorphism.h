// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_QUAD_MESH_ISOMORPHISM_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_QUAD_MESH_ISOMORPHISM_H

// Whether two quadrilateral meshes are the same mesh, node for node, given where some nodes go:
// an assembly's part whose target cap a neighbour has meshed whole (the last bar of a mitred
// frame) sweeps its source cap's mesh onto that cap, so the neighbour's quadrilaterals must be
// the source's, each source node's counterpart known before the projection fixes it there.
// The map is grown quad by quad from the known nodes (the caps' boundary loops, which the
// linking sides pair): two corners of a source quad along an edge name the given quad on that
// edge, which names the other two. Combinatorial, so as exact on a twisted or curved sweep as
// on an extrusion.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

struct Quad_mesh_isomorphism
{
  std::vector<std::size_t> image; // of each source node: its given node
  std::string failure;            // why there is none (empty when `image` is the map)
  bool found() const { return failure.empty(); }
};

// `seeds`: (source node, given node) pairs known to correspond, at least two consecutive nodes
// of a border. The given quads may turn either way round relative to the source's (the
// neighbour's quads face out of the neighbour); the seeds decide which.
inline Quad_mesh_isomorphism
match_quad_meshes(const std::vector<std::array<std::size_t, 4>>& source_quads, std::size_t source_nodes,
                  const std::vector<std::array<std::size_t, 4>>& given_quads, std::size_t given_nodes,
                  const std::vector<std::pair<std::size_t, std::size_t>>& seeds)
{
  const std::size_t none = std::size_t(-1);
  Quad_mesh_isomorphism result;
  const auto fail = [&result](const std::string& why) {
    result.image.clear();
    result.failure = why;
    return result;
  };
  if(source_quads.size() != given_quads.size() || source_nodes != given_nodes)
    return fail(std::to_string(given_quads.size()) + " quadrilaterals and " + std::to_string(given_nodes) +
                " nodes where the source cap has " + std::to_string(source_quads.size()) + " and " +
                std::to_string(source_nodes));
  const auto key = [](std::size_t a, std::size_t b) { return (std::uint64_t(a) << 32) ^ std::uint64_t(b); };
  // Each given directed edge: its quad and the edge's place in it.
  std::unordered_map<std::uint64_t, std::pair<std::size_t, int>> given_edge;
  for(std::size_t q = 0; q < given_quads.size(); ++q)
    for(int i = 0; i < 4; ++i)
      if(!given_edge.emplace(key(given_quads[q][i], given_quads[q][(i + 1) % 4]), std::make_pair(q, i)).second)
        return fail("quadrilaterals that are not consistently oriented");
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> source_quads_on_edge; // undirected
  for(std::size_t q = 0; q < source_quads.size(); ++q)
    for(int i = 0; i < 4; ++i)
    {
      const std::size_t a = source_quads[q][i], b = source_quads[q][(i + 1) % 4];
      source_quads_on_edge[key(std::min(a, b), std::max(a, b))].push_back(q);
    }
  result.image.assign(source_nodes, none);
  std::vector<std::size_t> preimage(given_nodes, none);
  const auto assign = [&](std::size_t v, std::size_t g) {
    if(result.image[v] == none && preimage[g] == none)
    {
      result.image[v] = g;
      preimage[g] = v;
      return true;
    }
    return result.image[v] == g;
  };
  for(const auto& s : seeds)
    if(!assign(s.first, s.second))
      return fail("the nodes on the cap's border in another order than the source cap's");
  // The orientation: a given border edge exists one way only.
  int turn = 0; // +1 same as the source's, -1 reversed
  for(std::size_t q = 0; q < source_quads.size() && turn == 0; ++q)
    for(int i = 0; i < 4 && turn == 0; ++i)
    {
      const std::size_t a = result.image[source_quads[q][i]], b = result.image[source_quads[q][(i + 1) % 4]];
      if(a == none || b == none) continue;
      const bool forward = given_edge.count(key(a, b)) > 0, backward = given_edge.count(key(b, a)) > 0;
      if(forward != backward) turn = forward ? 1 : -1;
    }
  if(turn == 0) return fail("no quadrilateral along the nodes known to correspond");
  std::vector<bool> done(source_quads.size(), false), given_used(given_quads.size(), false);
  std::vector<std::size_t> work;
  for(std::size_t q = 0; q < source_quads.size(); ++q) work.push_back(q);
  std::size_t mapped_quads = 0;
  while(!work.empty())
  {
    const std::size_t q = work.back();
    work.pop_back();
    if(done[q]) continue;
    const std::array<std::size_t, 4>& s = source_quads[q];
    int i = 0;
    while(i < 4 && (result.image[s[i]] == none || result.image[s[(i + 1) % 4]] == none)) ++i;
    if(i == 4) continue; // reached again from a neighbour once it has two known corners
    const std::size_t a = result.image[s[i]], b = result.image[s[(i + 1) % 4]];
    const auto edge = given_edge.find(turn > 0 ? key(a, b) : key(b, a));
    if(edge == given_edge.end()) return fail("a source quadrilateral with no counterpart");
    const std::size_t g = edge->second.first;
    const int k = edge->second.second;
    if(given_used[g]) return fail("two source quadrilaterals on one of the neighbour's");
    const std::array<std::size_t, 4>& t = given_quads[g];
    // Source corners i, i+1, i+2, i+3 against the given quad read forward from a (or backward).
    for(int j = 2; j < 4; ++j)
    {
      const std::size_t counterpart = turn > 0 ? t[(k + j) % 4] : t[(k + 5 - j) % 4];
      if(!assign(s[(i + j) % 4], counterpart)) return fail("a source node with two counterparts");
    }
    done[q] = true;
    given_used[g] = true;
    ++mapped_quads;
    for(int e = 0; e < 4; ++e)
    {
      const std::size_t x = s[e], y = s[(e + 1) % 4];
      for(std::size_t n : source_quads_on_edge[key(std::min(x, y), std::max(x, y))])
        if(!done[n]) work.push_back(n);
    }
  }
  if(mapped_quads != source_quads.size())
    return fail(std::to_string(source_quads.size() - mapped_quads) + " source quadrilaterals not reached from the border");
  return result;
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_QUAD_MESH_ISOMORPHISM_H
