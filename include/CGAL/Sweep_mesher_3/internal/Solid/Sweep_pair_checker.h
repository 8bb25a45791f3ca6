// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_PAIR_CHECKER_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_PAIR_CHECKER_H

#include <CGAL/license/Sweep_mesher_3.h>

// Whether two faces (patches) of a solid are the caps of a sweep, and its bands when they are:
// the shape of every other face, how it meets the caps, then one band per source loop that
// goes once around one target loop. Each refusal says why, naming the faces.

#include <CGAL/Sweep_mesher_3/internal/Solid/Sweep_bands.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

template <class TriangleMesh>
class Sweep_pair_checker
{
  typedef Sweep_topology<TriangleMesh> Topology;
  typedef typename Topology::Patches Patches;
  typedef typename Topology::halfedge_descriptor halfedge_descriptor;
  typedef typename Topology::Halfedge_chain Halfedge_chain;
  typedef typename Topology::Loop_band Loop_band;
  typedef typename Patches::Patch Patch;
  static constexpr std::size_t none = (std::numeric_limits<std::size_t>::max)();

  // What one check learns about the pair (s, t) as it goes.
  struct Pair
  {
    std::size_t s, t;
    std::vector<std::size_t> bottom_side;         // mappable face: its logical side on s
    std::vector<std::size_t> annular_source_loop; // annular face: its loop along s
    std::vector<std::size_t> band_of_target_loop; // the source loop whose band reached it
    std::size_t linking_faces_met = 0;
    std::vector<Loop_band>* bands;
  };

  // A run of a source loop along one linking face.
  struct Run
  {
    std::size_t first, length, face;
  };

public:
  Sweep_pair_checker(const TriangleMesh& mesh, const Patches& patches)
    : mesh_(mesh), patches_(patches), halfedge_index_(CGAL::get_initialized_halfedge_index_map(mesh))
  {
    std::size_t bound = 0;
    for(halfedge_descriptor h : halfedges(mesh))
      bound = (std::max)(bound, std::size_t(get(halfedge_index_, h)) + 1);
    loop_of_halfedge_.assign(bound, none);
    for(const Patch& patch : patches.patches)
      for(std::size_t l = 0; l < patch.loops.size(); ++l)
        for(halfedge_descriptor h : patch.loops[l].halfedges)
          loop_of_halfedge_[get(halfedge_index_, h)] = l;
  }

  // Empty when `s` and `t` are the caps of a sweep (then `bands`, if given, receives the bands
  // with `s` as source), else why not.
  std::string check(std::size_t s, std::size_t t, std::vector<Loop_band>* bands) const
  {
    const std::vector<Patch>& P = patches_.patches;
    Pair pair{s, t, std::vector<std::size_t>(P.size(), none), std::vector<std::size_t>(P.size(), none),
              std::vector<std::size_t>(P[t].loops.size(), none), 0, bands};
    std::string why = check_loop_counts(pair);
    if(why.empty()) why = check_face_shapes(pair);
    if(why.empty()) why = classify_linking_faces(pair);
    for(std::size_t li = 0; why.empty() && li < P[s].loops.size(); ++li) why = check_band_of_loop(pair, li);
    if(why.empty() && pair.linking_faces_met != P.size() - 2)
      why = "some faces are in no band joining caps " + std::to_string(s) + " and " + std::to_string(t);
    return why;
  }

private:
  std::string check_loop_counts(const Pair& pair) const
  {
    const Patch &S = patches_.patches[pair.s], &T = patches_.patches[pair.t];
    std::ostringstream why;
    if(S.loops.size() != T.loops.size())
      why << "the two caps have " << S.loops.size() << " and " << T.loops.size() << " boundary loops";
    else if(S.loops.empty()) // closed patches: several components
      why << "caps " << pair.s << " and " << pair.t << " have no boundary loop";
    return why.str();
  }

  // 1. The shape of each linking face, whatever the caps.
  std::string check_face_shapes(const Pair& pair) const
  {
    const std::vector<Patch>& P = patches_.patches;
    std::ostringstream why;
    for(std::size_t p = 0; p < P.size(); ++p)
    {
      if(p == pair.s || p == pair.t) continue;
      const std::size_t loops = P[p].loops.size();
      if(loops == 1 && P[p].loops[0].sides.size() != 4)
      {
        why << "face " << p << " has " << P[p].loops[0].sides.size() << " logical side"
            << (P[p].loops[0].sides.size() == 1 ? "" : "s") << " where a mappable linking face has 4";
        return why.str();
      }
      if(loops == 0 || loops > 2)
      {
        why << "face " << p << " has " << loops
            << " boundary loops (a linking face has 1, or 2 when it is a smooth annular band)";
        return why.str();
      }
    }
    return std::string();
  }

  // 2. How each linking face meets the caps: a mappable face by one logical side on each, the
  // two opposite; an annular face by one loop all along each.
  std::string classify_linking_faces(Pair& pair) const
  {
    const std::vector<Patch>& P = patches_.patches;
    const std::size_t s = pair.s, t = pair.t;
    std::ostringstream why;
    for(std::size_t p = 0; p < P.size(); ++p)
    {
      if(p == s || p == t) continue;
      if(P[p].loops.size() == 1)
      {
        const auto& sides = P[p].loops[0].sides;
        std::size_t on_s = 0, on_t = 0, position_s = 0, position_t = 0;
        for(std::size_t i = 0; i < 4; ++i)
        {
          if(sides[i].neighbour == s) { ++on_s; position_s = i; }
          if(sides[i].neighbour == t) { ++on_t; position_t = i; }
        }
        for(const auto& count : {std::make_pair(on_s, s), std::make_pair(on_t, t)})
          if(count.first != 1)
          {
            why << "face " << p << " has ";
            if(count.first == 0) why << "no logical side";
            else why << count.first << " logical sides";
            why << " on cap " << count.second << " (a mappable linking face has exactly one on each cap)";
            return why.str();
          }
        if(position_t != (position_s + 2) % 4)
        {
          why << "the logical sides of face " << p << " on caps " << s << " and " << t
              << " are next to each other instead of opposite";
          return why.str();
        }
        pair.bottom_side[p] = position_s;
        continue;
      }
      const auto along = [&](std::size_t l) {
        const auto& sides = P[p].loops[l].sides; // turn corners do not matter here
        for(const auto& side : sides)
          if(side.neighbour != sides.front().neighbour) return none;
        return sides.front().neighbour;
      };
      if(along(0) == s && along(1) == t) pair.annular_source_loop[p] = 0;
      else if(along(0) == t && along(1) == s) pair.annular_source_loop[p] = 1;
      else
      {
        why << "face " << p << " has 2 boundary loops, but not one all along cap " << s << " and one all along cap " << t;
        return why.str();
      }
    }
    return std::string();
  }

  // 3. The band of source loop `li`: one annular face, or mappable faces side by side.
  std::string check_band_of_loop(Pair& pair, std::size_t li) const
  {
    const Patch& S = patches_.patches[pair.s];
    Halfedge_chain loop = S.loops[li].halfedges;
    const std::size_t n = loop.size();
    for(halfedge_descriptor h : loop)
      if(neighbour(h) == pair.t)
        return "caps " + std::to_string(pair.s) + " and " + std::to_string(pair.t) + " share an edge";
    const std::size_t first_face = neighbour(loop[0]);
    std::size_t run_start = none; // a vertex where the neighbour changes
    for(std::size_t k = 0; k < n && run_start == none; ++k)
      if(neighbour(loop[k]) != neighbour(loop[(k + n - 1) % n])) run_start = k;
    if(run_start == none && pair.annular_source_loop[first_face] != none)
      return check_annular_band(pair, li, loop, first_face);
    if(run_start == none)
    {
      // One mappable face all around (its left and right sides are one crease): start where
      // its bottom starts.
      if(pair.bottom_side[first_face] == none)
        return "cap " + std::to_string(pair.s) + " has a sharp crease ending inside it";
      const auto& bottom = patches_.patches[first_face].loops[0].sides[pair.bottom_side[first_face]].halfedges;
      run_start = std::size_t(std::find(loop.begin(), loop.end(), opposite(bottom.back(), mesh_)) - loop.begin());
      if(run_start == n) run_start = 0;
    }
    std::rotate(loop.begin(), loop.begin() + run_start, loop.end());
    std::vector<Run> runs;
    for(std::size_t k = 0; k < n; ++k)
    {
      if(runs.empty() || neighbour(loop[k]) != runs.back().face) runs.push_back({k, 0, neighbour(loop[k])});
      ++runs.back().length;
    }
    std::string why = check_runs_on_source(pair, li, loop, runs);
    if(why.empty()) why = check_mappable_band(pair, li, loop, runs);
    return why;
  }

  std::string check_annular_band(Pair& pair, std::size_t li, const Halfedge_chain& loop, std::size_t face) const
  {
    const Patch& A = patches_.patches[face];
    const std::size_t on_source = pair.annular_source_loop[face];
    const auto& source_boundary = A.loops[on_source].halfedges;
    const Halfedge_chain& target_boundary = A.loops[1 - on_source].halfedges;
    const std::size_t tl = target_loop_of(target_boundary.front());
    std::ostringstream why;
    if(source_boundary.size() != loop.size() || patches_.patches[pair.t].loops[tl].halfedges.size() != target_boundary.size())
    {
      why << "face " << face << " (an annular band) does not run once around loop " << li << " of cap " << pair.s
          << " and a loop of cap " << pair.t;
      return why.str();
    }
    if(!claim_target_loop(pair, tl, li, why)) return why.str();
    ++pair.linking_faces_met;
    if(!pair.bands) return std::string();
    Loop_band band;
    band.source_loop_index = li;
    band.target_loop_index = tl;
    // No corner to align: start the target loop near the start of the source loop.
    const auto start_point = get(CGAL::vertex_point, mesh_, source(loop[0], mesh_));
    std::size_t nearest = 0;
    for(std::size_t k = 1; k < target_boundary.size(); ++k)
      if(squared_distance_3(get(CGAL::vertex_point, mesh_, source(target_boundary[k], mesh_)), start_point) <
         squared_distance_3(get(CGAL::vertex_point, mesh_, source(target_boundary[nearest], mesh_)), start_point))
        nearest = k;
    band.source_loop = loop;
    band.target_loop = target_boundary;
    std::rotate(band.target_loop.begin(), band.target_loop.begin() + nearest, band.target_loop.end());
    band.annular_face = typename Topology::Annular_linking_face{face, source_boundary, target_boundary};
    pair.bands->push_back(std::move(band));
    return std::string();
  }

  // Each run of the source loop lies along its face's logical side on the source cap.
  std::string check_runs_on_source(const Pair& pair, std::size_t li, const Halfedge_chain& loop,
                                   const std::vector<Run>& runs) const
  {
    std::ostringstream why;
    for(const Run& run : runs)
    {
      if(run.face == pair.s)
      {
        why << "cap " << pair.s << " has a sharp crease ending inside it";
        return why.str();
      }
      if(pair.annular_source_loop[run.face] != none)
      {
        why << "face " << run.face << " (an annular band) meets loop " << li << " of cap " << pair.s << " only in part";
        return why.str();
      }
      const auto& bottom = patches_.patches[run.face].loops[0].sides[pair.bottom_side[run.face]].halfedges;
      bool matches = bottom.size() == run.length;
      for(std::size_t j = 0; matches && j < run.length; ++j)
        matches = loop[run.first + j] == opposite(bottom[run.length - 1 - j], mesh_);
      if(!matches)
      {
        why << "face " << run.face << " meets loop " << li << " of cap " << pair.s
            << " elsewhere than along its logical side on that cap";
        return why.str();
      }
    }
    return std::string();
  }

  // Consecutive faces share a whole logical side, and their tops go once around one target loop.
  std::string check_mappable_band(Pair& pair, std::size_t li, const Halfedge_chain& loop, const std::vector<Run>& runs) const
  {
    const std::vector<Patch>& P = patches_.patches;
    std::ostringstream why;
    std::size_t tl = none, top_length = 0;
    for(std::size_t r = 0; r < runs.size(); ++r)
    {
      const std::size_t F = runs[r].face, G = runs[(r + 1) % runs.size()].face;
      const auto& F_sides = P[F].loops[0].sides;
      const std::size_t bF = pair.bottom_side[F], bG = pair.bottom_side[G];
      const auto& F_right = F_sides[(bF + 3) % 4];             // from the target down to the source
      const auto& G_left = P[G].loops[0].sides[(bG + 1) % 4]; // from the source up to the target
      bool shared = F_right.neighbour == G && G_left.neighbour == F && F_right.halfedges.size() == G_left.halfedges.size();
      for(std::size_t j = 0; shared && j < G_left.halfedges.size(); ++j)
        shared = G_left.halfedges[j] == opposite(F_right.halfedges[F_right.halfedges.size() - 1 - j], mesh_);
      if(!shared)
      {
        why << "faces " << F << " and " << G << ", next to each other along loop " << li << " of cap " << pair.s
            << ", do not share a whole logical side";
        return why.str();
      }
      const auto& top = F_sides[(bF + 2) % 4].halfedges;
      const std::size_t face_tl = target_loop_of(top.front());
      if(tl != none && face_tl != tl)
      {
        why << "the band of loop " << li << " of cap " << pair.s << " reaches loops " << tl << " and " << face_tl
            << " of cap " << pair.t;
        return why.str();
      }
      tl = face_tl;
      top_length += top.size();
    }
    if(top_length != P[pair.t].loops[tl].halfedges.size())
    {
      why << "the band of loop " << li << " of cap " << pair.s << " does not go once around loop " << tl << " of cap "
          << pair.t;
      return why.str();
    }
    if(!claim_target_loop(pair, tl, li, why)) return why.str();
    pair.linking_faces_met += runs.size();
    if(pair.bands) pair.bands->push_back(mappable_band(pair, li, tl, loop, runs));
    return std::string();
  }

  Loop_band mappable_band(const Pair& pair, std::size_t li, std::size_t tl, const Halfedge_chain& loop,
                          const std::vector<Run>& runs) const
  {
    const std::vector<Patch>& P = patches_.patches;
    Loop_band band;
    band.source_loop_index = li;
    band.target_loop_index = tl;
    band.source_loop = loop;
    for(std::size_t r = 0; r < runs.size(); ++r)
    {
      const std::size_t F = runs[r].face, G = runs[(r + 1) % runs.size()].face;
      const auto& F_sides = P[F].loops[0].sides;
      typename Topology::Mappable_linking_face face;
      face.patch = F;
      face.bottom.assign(loop.begin() + runs[r].first, loop.begin() + runs[r].first + runs[r].length);
      face.left = F_sides[(pair.bottom_side[F] + 1) % 4].halfedges;
      face.top = F_sides[(pair.bottom_side[F] + 2) % 4].halfedges;
      face.right = P[G].loops[0].sides[(pair.bottom_side[G] + 1) % 4].halfedges;
      band.source_corners.push_back(source(face.bottom.front(), mesh_));
      band.target_corners.push_back(source(face.top.front(), mesh_));
      band.target_loop.insert(band.target_loop.end(), face.top.begin(), face.top.end());
      band.mappable_faces.push_back(std::move(face));
    }
    return band;
  }

  std::size_t neighbour(halfedge_descriptor h) const { return patches_.patch_of(face(opposite(h, mesh_), mesh_)); }

  // The index of the target-cap loop along which the linking-face halfedge `h` runs.
  std::size_t target_loop_of(halfedge_descriptor h) const
  {
    return loop_of_halfedge_[get(halfedge_index_, opposite(h, mesh_))];
  }

  static bool claim_target_loop(Pair& pair, std::size_t tl, std::size_t li, std::ostringstream& why)
  {
    if(pair.band_of_target_loop[tl] != none)
    {
      why << "loops " << pair.band_of_target_loop[tl] << " and " << li << " of cap " << pair.s << " both lead to loop "
          << tl << " of cap " << pair.t;
      return false;
    }
    pair.band_of_target_loop[tl] = li;
    return true;
  }

  const TriangleMesh& mesh_;
  const Patches& patches_;
  typename CGAL::GetInitializedHalfedgeIndexMap<TriangleMesh>::const_type halfedge_index_;
  std::vector<std::size_t> loop_of_halfedge_; // index of the loop in its patch, `none` if inside
};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_PAIR_CHECKER_H
