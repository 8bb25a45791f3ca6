// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_TRIANGLE_PAIRING_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_TRIANGLE_PAIRING_H

// Pairing of adjacent triangles into quadrilaterals: a matching on the dual graph whose edges
// are the acceptable pairs, weighted by the quality of the merged quad. Boost's
// maximum_weighted_matching is O(V^3) (minutes for a thousand triangles), so the matching is
// built greedily by decreasing weight and then enlarged by short augmenting paths, which trade
// a few pairings for fewer unpaired triangles.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

struct Triangle_pair
{
  std::size_t first, second; // triangle indices
  double weight;             // quality of the merged quad, higher is better
};

class Triangle_pairing
{
public:
  static constexpr std::size_t unpaired = (std::numeric_limits<std::size_t>::max)();

  // `pairs` lists the acceptable pairs; returns mate[t] (or `unpaired`) for each triangle.
  static std::vector<std::size_t> match(std::size_t triangle_count, std::vector<Triangle_pair> pairs,
                                        std::size_t max_augmenting_length = 9)
  {
    Triangle_pairing m(triangle_count, pairs);
    m.greedy();
    m.augment(max_augmenting_length);
    return m.mate_;
  }

private:
  Triangle_pairing(std::size_t n, std::vector<Triangle_pair>& pairs) : pairs_(pairs), mate_(n, unpaired), adjacent_(n)
  {
    for(std::size_t e = 0; e < pairs_.size(); ++e)
    {
      adjacent_[pairs_[e].first].push_back(e);
      adjacent_[pairs_[e].second].push_back(e);
    }
  }

  std::size_t other(std::size_t e, std::size_t t) const { return pairs_[e].first == t ? pairs_[e].second : pairs_[e].first; }

  void greedy()
  {
    std::vector<std::size_t> order(pairs_.size());
    for(std::size_t e = 0; e < order.size(); ++e) order[e] = e;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return pairs_[a].weight > pairs_[b].weight; });
    for(std::size_t e : order)
    {
      const std::size_t a = pairs_[e].first, b = pairs_[e].second;
      if(mate_[a] == unpaired && mate_[b] == unpaired) { mate_[a] = b; mate_[b] = a; }
    }
  }

  // Depth-first search of an alternating path from an unpaired triangle (unmatched pair, matched
  // pair, ...) ending at another unpaired triangle; among the paths found, the first with the
  // best total weight of its new pairs minus its old ones is applied.
  void augment(std::size_t max_length)
  {
    for(std::size_t start = 0; start < mate_.size(); ++start)
    {
      if(mate_[start] != unpaired) continue;
      best_gain_ = -std::numeric_limits<double>::infinity();
      best_path_.clear();
      path_.assign(1, start);
      on_path_.assign(mate_.size(), false);
      on_path_[start] = true;
      search(start, 0., max_length);
      if(best_path_.empty()) continue;
      for(std::size_t i = 0; i + 1 < best_path_.size(); i += 2)
      {
        mate_[best_path_[i]] = best_path_[i + 1];
        mate_[best_path_[i + 1]] = best_path_[i];
      }
    }
  }

  void search(std::size_t t, double gain, std::size_t remaining)
  {
    if(remaining == 0) return;
    for(std::size_t e : adjacent_[t])
    {
      const std::size_t u = other(e, t);
      if(on_path_[u]) continue;
      const double with_edge = gain + pairs_[e].weight;
      if(mate_[u] == unpaired)
      {
        if(with_edge > best_gain_)
        {
          best_gain_ = with_edge;
          best_path_ = path_;
          best_path_.push_back(u);
        }
        continue;
      }
      if(remaining < 3) continue;
      const std::size_t w = mate_[u];
      if(on_path_[w]) continue;
      double old_weight = 0;
      for(std::size_t f : adjacent_[u])
        if(other(f, u) == w) old_weight = pairs_[f].weight;
      on_path_[u] = on_path_[w] = true;
      path_.push_back(u);
      path_.push_back(w);
      search(w, with_edge - old_weight, remaining - 2);
      path_.pop_back();
      path_.pop_back();
      on_path_[u] = on_path_[w] = false;
    }
  }

  const std::vector<Triangle_pair>& pairs_;
  std::vector<std::size_t> mate_;
  std::vector<std::vector<std::size_t>> adjacent_;
  std::vector<std::size_t> path_, best_path_;
  std::vector<bool> on_path_;
  double best_gain_ = 0;
};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_TRIANGLE_PAIRING_H
