// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_TOPOLOGY_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_TOPOLOGY_H

#include <CGAL/license/Sweep_mesher_3.h>

// Finding the sweep of a closed triangulated solid: the boundary is split into faces (patches)
// along sharp edges (Surface_patches.h), each patch gets its boundary loops and logical sides, and
// a pair of caps is chosen such that every other patch is a linking face of one band per cap
// loop (Sweep_pair_checker.h); failing that, with planar regions as faces of their own, then with
// stacked side faces merged (Composite_linking_sides.h).
// Input: a closed, outward-oriented triangle mesh. Output: Sweep_topology (halfedge chains only;
// parameterizing and discretizing them is the job of later stages).

#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Composite_linking_sides.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Enclosed_volume.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Planar_regions.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Surface_patches.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Sweep_bands.h>
#include <CGAL/Sweep_mesher_3/internal/Solid/Sweep_pair_checker.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

namespace internal {

// The one-line description of the sweep found: caps, bands, why this pair, the alternatives.
template <class TriangleMesh>
std::string sweep_description(const Sweep_topology<TriangleMesh>& result,
                              const Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>& options,
                              double score)
{
  const std::size_t N = result.patches.patches.size();
  std::size_t mappable = 0, annular = 0;
  for(const auto& band : result.bands) band.is_annular() ? ++annular : mappable += band.mappable_faces.size();
  std::ostringstream line;
  line << "sweep from face " << result.source_patch << " to face " << result.target_patch << " ("
       << result.bands.size() << " loop" << (result.bands.size() == 1 ? "" : "s") << ", " << mappable
       << " mappable and " << annular << " annular linking face" << (mappable + annular == 1 ? "" : "s") << "; "
       << N << " faces at a sharp-edge angle of " << options.sharp_edge_angle << " degrees), ";
  if(result.source_named || result.target_named)
    line << (result.source_named && result.target_named ? "caps named by the user"
             : result.source_named                      ? "source named by the user"
                                                        : "target named by the user");
  else
    line << "chosen as the longest sweep for its cap size";
  line << "; score " << score << " (centroid distance / sqrt(mean cap area))";
  std::size_t alternatives = 0;
  for(const auto& c : result.candidates)
  {
    if((c.source == result.source_patch && c.target == result.target_patch) ||
       (c.source == result.target_patch && c.target == result.source_patch))
      continue;
    line << (alternatives++ == 0 ? "; alternatives: " : ", ") << "faces " << c.source << "-" << c.target << " ("
         << c.score << ")";
  }
  if(alternatives == 0) line << "; no alternative";
  return line.str();
}

// The choice of the caps among the patches: every pair that is the caps of a sweep, ranked by
// score, then the pair the user's points name, or the best one; each refusal says why.
template <class TriangleMesh>
class Cap_chooser
{
  typedef Sweep_topology<TriangleMesh> Topology;
  typedef typename Topology::Cap_pair Cap_pair;
  typedef typename Surface_patches<TriangleMesh>::Point_3 Point_3;

public:
  Cap_chooser(const TriangleMesh& mesh, const Sweep_topology_options<Point_3>& options, Topology& result)
    : mesh_(mesh), options_(options), result_(result), P(result.patches.patches), checker_(mesh, result.patches)
  {}

  // Distance between the centroids / sqrt(mean area): long sweeps of small caps score high.
  double score(std::size_t a, std::size_t b) const
  {
    return std::sqrt(squared_distance_3(P[a].centroid, P[b].centroid)) / std::sqrt(0.5 * (P[a].area + P[b].area));
  }

  // Only the pair (source, target).
  void use_forced(std::size_t source, std::size_t target)
  {
    const Cap_pair pair{source, target, score(source, target)};
    const std::string why = checker_.check(pair.source, pair.target, &result_.bands);
    if(!why.empty()) fail(why);
    result_.candidates.push_back(pair);
    result_.source_patch = pair.source;
    result_.target_patch = pair.target;
    result_.source_named = bool(options_.source_near);
    result_.target_named = bool(options_.target_near);
  }

  void choose()
  {
    const std::size_t N = P.size();
    for(std::size_t a = 0; a < N; ++a)
      for(std::size_t b = a + 1; b < N; ++b)
      {
        const Cap_pair pair = oriented(a, b);
        if(checker_.check(pair.source, pair.target, nullptr).empty()) result_.candidates.push_back(pair);
      }
    std::sort(result_.candidates.begin(), result_.candidates.end(), [this](const Cap_pair& a, const Cap_pair& b) {
      return better(a, b);
    });
    std::optional<std::size_t> named_source, named_target;
    if(options_.source_near) named_source = nearest_patch(mesh_, result_.patches, *options_.source_near);
    if(options_.target_near) named_target = nearest_patch(mesh_, result_.patches, *options_.target_near);
    result_.source_named = bool(named_source);
    result_.target_named = bool(named_target);
    if(named_source && named_target) use_named_pair(*named_source, *named_target);
    else if(named_source || named_target) use_named_cap(named_source ? *named_source : *named_target, bool(named_source));
    else use_best_pair();
    const std::string why = checker_.check(result_.source_patch, result_.target_patch, &result_.bands);
    if(!why.empty()) fail(why); // cannot happen: the checks do not depend on which cap is the source
  }

private:
  static void fail(const std::string& message) { throw Sweep_error(Error_code::NOT_SWEEPABLE, message); }

  static bool equal_scores(double a, double b) { return std::abs(a - b) <= 1e-9 * (std::max)(a, b); }

  bool better(const Cap_pair& a, const Cap_pair& b) const
  {
    if(!equal_scores(a.score, b.score)) return a.score > b.score;
    return std::make_pair((std::min)(a.source, a.target), (std::max)(a.source, a.target)) <
           std::make_pair((std::min)(b.source, b.target), (std::max)(b.source, b.target));
  }

  // The pair (a, b) with the larger cap as the source.
  Cap_pair oriented(std::size_t a, std::size_t b) const
  {
    const bool a_first = equal_scores(P[a].area, P[b].area) ? a < b : P[a].area > P[b].area;
    return a_first ? Cap_pair{a, b, score(a, b)} : Cap_pair{b, a, score(a, b)};
  }

  // The best-scoring pair with equal loop counts, among those containing `cap` if given: the
  // pair to explain when nothing qualifies.
  std::optional<Cap_pair> most_plausible(std::optional<std::size_t> cap) const
  {
    std::optional<Cap_pair> best;
    for(std::size_t a = 0; a < P.size(); ++a)
      for(std::size_t b = a + 1; b < P.size(); ++b)
      {
        if(P[a].loops.size() != P[b].loops.size() || (cap && a != *cap && b != *cap)) continue;
        const Cap_pair pair = oriented(a, b);
        if(!best || better(pair, *best)) best = pair;
      }
    return best;
  }

  void use_named_pair(std::size_t source, std::size_t target)
  {
    std::ostringstream message;
    if(source == target)
    {
      message << "the source and target points are both nearest to face " << source;
      fail(message.str());
    }
    result_.source_patch = source;
    result_.target_patch = target;
    const std::string why = checker_.check(source, target, nullptr);
    if(!why.empty())
    {
      message << "faces " << source << " and " << target << ", named as the caps, are not the caps of a sweep: " << why;
      fail(message.str());
    }
  }

  void use_named_cap(std::size_t cap, bool is_source)
  {
    const char* role = is_source ? "source" : "target";
    const auto pair = std::find_if(result_.candidates.begin(), result_.candidates.end(),
                                   [&](const Cap_pair& c) { return c.source == cap || c.target == cap; });
    if(pair == result_.candidates.end())
    {
      std::ostringstream message;
      message << "face " << cap << ", named as the " << role << " cap, is a cap of no sweep";
      const std::optional<Cap_pair> best = most_plausible(cap);
      if(!best)
        message << ": no other face has " << P[cap].loops.size() << " boundary loop" << (P[cap].loops.size() == 1 ? "" : "s");
      else
      {
        const std::size_t other = best->source == cap ? best->target : best->source;
        message << " (with face " << other << ", the best-scoring one with as many loops: "
                << checker_.check(cap, other, nullptr) << ")";
      }
      fail(message.str());
    }
    const std::size_t other = pair->source == cap ? pair->target : pair->source;
    result_.source_patch = is_source ? cap : other;
    result_.target_patch = is_source ? other : cap;
  }

  void use_best_pair()
  {
    if(result_.candidates.empty())
    {
      const std::size_t N = P.size();
      std::ostringstream message;
      message << "no pair of opposite faces is joined by mappable linking sides";
      const std::optional<Cap_pair> best = most_plausible(std::nullopt);
      if(N == 1)
        message << ": the surface is one smooth face (no edge is sharper than " << options_.sharp_edge_angle << " degrees)";
      else if(!best)
        message << ": no two of the " << N << " faces have the same number of boundary loops";
      else
        message << " (" << N << " faces; with the best-scoring pair, faces " << best->source << " and " << best->target
                << ": " << checker_.check(best->source, best->target, nullptr) << ")";
      fail(message.str());
    }
    result_.source_patch = result_.candidates.front().source;
    result_.target_patch = result_.candidates.front().target;
  }

  const TriangleMesh& mesh_;
  const Sweep_topology_options<Point_3>& options_;
  Topology& result_;
  const std::vector<typename Surface_patches<TriangleMesh>::Patch>& P;
  const Sweep_pair_checker<TriangleMesh> checker_;
};

// The sweep on the given patches; with `forced_caps`, only that pair (source, target) is tried.
template <class TriangleMesh>
Sweep_topology<TriangleMesh>
find_sweep_topology_of_patches(const TriangleMesh& mesh,
                               const Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>& options,
                               Surface_patches<TriangleMesh> patches,
                               std::optional<std::pair<std::size_t, std::size_t>> forced_caps = std::nullopt)
{
  Sweep_topology<TriangleMesh> result;
  result.patches = std::move(patches);
  Cap_chooser<TriangleMesh> chooser(mesh, options, result);
  if(forced_caps) chooser.use_forced(forced_caps->first, forced_caps->second);
  else chooser.choose();
  result.description = sweep_description(result, options, chooser.score(result.source_patch, result.target_patch));
  return result;
}

// The same caps the other way round: the target cap as the source, on the same patches (the
// pair's checks do not depend on the direction; they are run again all the same).
template <class TriangleMesh>
Sweep_topology<TriangleMesh>
reversed_sweep_topology(const TriangleMesh& mesh, const Sweep_topology<TriangleMesh>& topology,
                        const Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>& options)
{
  Sweep_topology<TriangleMesh> reversed = find_sweep_topology_of_patches(
    mesh, options, topology.patches, std::make_pair(topology.target_patch, topology.source_patch));
  reversed.candidates = topology.candidates;
  Cap_chooser<TriangleMesh> chooser(mesh, options, reversed);
  reversed.description = sweep_description(reversed, options, chooser.score(reversed.source_patch, reversed.target_patch));
  return reversed;
}

// Alternatives of the composite pass (Sweep_topology::composite_alternatives): how far a pair of
// caps' mean area times their distance is from the solid's volume, as a factor (1 for a prism
// swept straight; a loft or a bent sweep is off by less than this), and how many such pairs are
// kept. Extruded profiles with tiny fillets at both ends (the CAD family's cases 15, 120, 141)
// rank a pair of walls first by the chains merged; their real caps are the plausible pair.
constexpr double composite_alternative_max_volume_factor = 2.;
constexpr std::size_t max_composite_alternatives = 3;

// The sweep once the side faces stacked along it are merged (internal/Composite_linking_sides.h),
// on the patches with planar regions separated: the pairs of caps (those the user named, or all
// with as many loops, not touching; only `options.composite_caps` when set) are tried by
// decreasing area, the one merging the fewest chains wins; the other pairs whose merge raises no
// objection are its `composite_alternatives`, the most plausible by volume first. Nothing when
// none qualifies; `not_one_to_one` then says why the best-scoring pair of parallel planar caps
// is no one-to-one sweep when that is the reason (a plane at a third height). With
// `patches`: those with planar regions separated (and cylindrical ones too, for pass 3).
template <class TriangleMesh>
std::optional<Sweep_topology<TriangleMesh>>
find_sweep_topology_of_composite_sides(const TriangleMesh& mesh,
                                       const Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>& options,
                                       const Surface_patches<TriangleMesh>& patches, std::string& not_one_to_one)
{
  typedef Surface_patches<TriangleMesh> Patches;
  const auto& P = patches.patches;
  std::optional<std::size_t> named_source, named_target;
  if(options.source_near) named_source = nearest_patch(mesh, patches, *options.source_near);
  if(options.target_near) named_target = nearest_patch(mesh, patches, *options.target_near);

  struct Pair { std::size_t source, target; };
  std::vector<Pair> pairs;
  if(options.composite_caps)
  {
    if(options.composite_caps->first < P.size() && options.composite_caps->second < P.size())
      pairs.push_back({options.composite_caps->first, options.composite_caps->second});
  }
  else
    for(std::size_t a = 0; a < P.size(); ++a)
      for(std::size_t b = 0; b < P.size(); ++b)
      {
        if(a == b || P[a].loops.empty() || P[a].loops.size() != P[b].loops.size()) continue;
        if(named_source && a != *named_source) continue;
        if(named_target && b != *named_target) continue;
        // Unnamed, the larger cap is the source (equal areas: the lower id), as for the other passes.
        if(!named_source && !named_target && (P[a].area < P[b].area || (P[a].area == P[b].area && a > b))) continue;
        pairs.push_back({a, b});
      }
  // Tried by decreasing area of the smaller cap: caps are the large faces of such parts, fillets,
  // chamfers and grooves the small ones (by score, a grooved block has 60 pairs of its groove
  // faces and walls ahead of its caps).
  const auto smaller_area = [&](const Pair& x) { return (std::min)(P[x.source].area, P[x.target].area); };
  std::stable_sort(pairs.begin(), pairs.end(),
                   [&](const Pair& x, const Pair& y) { return smaller_area(x) > smaller_area(y); });

  const Stacked_side_merger<TriangleMesh, Patches> merger(mesh, patches);
  // Each try solves one Laplace problem on the side triangles (about 30 ms for 10^4 vertices):
  // the first 64 pairs whose caps do not touch. The pairs whose merge raises no objection are
  // ranked by the planar side faces parallel to a planar cap (a plane the layers can only cross
  // level: a nut's top made a linking face when its top fillet band is the target, a thin last
  // layer), then by the chains they merge, fewest first (ties: in the order tried), and the first
  // that qualifies wins: it keeps the most of the faces the designer drew. Merging can make a
  // sweep of nearly anything (a nut swept from one bore chamfer around its cross-section to the
  // other, through its top, sides and bottom merged: 12 chains), the nut's real sweep merges 2.
  const std::size_t max_tries = 64;
  struct Merge
  {
    Pair pair;
    Stacked_side_faces merged;
  };
  std::vector<Merge> merges;
  std::size_t tries = 0;
  for(std::size_t k = 0; k < pairs.size() && tries < max_tries; ++k)
  {
    if(merger.caps_touch(pairs[k].source, pairs[k].target)) continue;
    ++tries;
    Stacked_side_faces merged = merger.merge(pairs[k].source, pairs[k].target);
    if(!merged.not_one_to_one.empty())
    {
      if(not_one_to_one.empty()) not_one_to_one = merged.not_one_to_one; // the best-scoring such pair
      continue;
    }
    if(merged.merged_chains == 0) continue; // the same patches: the planar pass has tried them
    merges.push_back({pairs[k], std::move(merged)});
  }
  const auto rank = [](const Merge& m) {
    return std::make_pair(m.merged.planar_sides_parallel_to_a_cap, m.merged.merged_chains);
  };
  std::stable_sort(merges.begin(), merges.end(), [&](const Merge& x, const Merge& y) { return rank(x) < rank(y); });

  std::optional<Sweep_topology<TriangleMesh>> best;
  std::size_t chosen = merges.size();
  for(std::size_t k = 0; k < merges.size() && !best; ++k)
  {
    const Merge& m = merges[k];
    auto marks = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
    for(auto e : edges(mesh)) put(marks, e, bool(m.merged.edge_is_sharp[get(patches.edge_index_map, e)]));
    Patches composite = surface_patches_of_sharp_edges(mesh, marks, options.corner_angle, &m.merged.vertex_on_merged_chain);
    composite.sharp_edge_angle = options.sharp_edge_angle;
    composite.planar_regions_separated = true;
    composite.cylindrical_regions_separated = patches.cylindrical_regions_separated;
    composite.stacked_faces_merged = true;
    // Merging side faces keeps the caps' triangles together; find their new ids.
    const std::size_t source = composite.patch_of(P[m.pair.source].faces.front());
    const std::size_t target = composite.patch_of(P[m.pair.target].faces.front());
    try
    {
      best = find_sweep_topology_of_patches(mesh, options, std::move(composite), std::make_pair(source, target));
      chosen = k;
    }
    catch(const Sweep_error& e)
    {
      if(e.code() != Error_code::NOT_SWEEPABLE) throw;
    }
  }
  if(!best) return best;
  const std::size_t chains = merges[chosen].merged.merged_chains;
  std::ostringstream note;
  note << (patches.cylindrical_regions_separated ? "; planar and cylindrical faces separated" : "; planar faces separated")
       << " and side faces stacked along the sweep merged (" << chains << " chain"
       << (chains == 1 ? "" : "s") << " of edges across it)";
  best->description += note.str();
  best->composite_caps = std::make_pair(merges[chosen].pair.source, merges[chosen].pair.target);

  // The alternatives: pairs after the chosen one whose caps are not the chosen caps (a cap
  // merged with a neighbour patch is reached from either), within the volume factor.
  const auto& caps = best->patches;
  const auto in_cap = [&](std::size_t patch, std::size_t cap) { return caps.patch_of(P[patch].faces.front()) == cap; };
  const double volume = enclosed_volume(mesh);
  std::vector<std::pair<double, Pair>> plausible;
  for(std::size_t k = chosen + 1; k < merges.size(); ++k)
  {
    const Pair x = merges[k].pair;
    const bool same_caps = (in_cap(x.source, best->source_patch) && in_cap(x.target, best->target_patch)) ||
                           (in_cap(x.source, best->target_patch) && in_cap(x.target, best->source_patch));
    if(same_caps) continue;
    const double swept = 0.5 * (P[x.source].area + P[x.target].area) *
                         std::sqrt(squared_distance_3(P[x.source].centroid, P[x.target].centroid));
    if(!(swept > 0) || !(volume > 0)) continue;
    const double factor = std::abs(std::log(swept / volume));
    if(factor <= std::log(composite_alternative_max_volume_factor)) plausible.push_back({factor, x});
  }
  std::stable_sort(plausible.begin(), plausible.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  for(std::size_t k = 0; k < plausible.size() && k < max_composite_alternatives; ++k)
    best->composite_alternatives.push_back({plausible[k].second.source, plausible[k].second.target});
  return best;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Solid
/// Finds the source cap, the target cap and the linking bands of a one-to-one sweepable solid.
///
/// The boundary is split into patches by `make_surface_patches()`: at sharp edges, and, when no
/// sweep is found so, also around the planar regions that sharp edges do not bound (a planar cap
/// that meets its side through a tangent fillet or at a shallow angle). When that fails too, side
/// patches stacked along the sweep are merged into composite linking faces for each candidate
/// pair of caps (`internal/Composite_linking_sides.h`; the pair merging the fewest chains of
/// edges wins, the next plausible ones are kept as `Sweep_topology::composite_alternatives`),
/// and planar parallel caps with a planar side face parallel to both between them (a step, a
/// head) are refused with that reason. Two patches `S` and `T`
/// qualify as caps when they have the same number of boundary loops and every other patch is a
/// linking face, that is either
/// - mappable: one loop with exactly four logical sides, one on `S` (bottom), one on `T` (top)
///   opposite to it, the other two (left, right) on linking faces; or
/// - smooth annular: two loops, one all along a loop of `S`, the other all along a loop of `T`;
///
/// and when, for each loop of `S`, the linking faces along it form one band: one annular face,
/// or mappable faces each sharing its whole right side with the next one's left side, whose tops
/// go once around one loop of `T`, each loop of `T` being reached by one band.
///
/// Choice among qualifying pairs, unless the caller names caps: the pair with the highest score,
/// the distance between the cap centroids divided by the square root of the mean cap area (the
/// longest sweep relative to the size of its caps; a 1 x 2 x 4 box is swept along its length 4).
/// Scores equal to a relative 1e-9 are broken by the lower patch ids. Of the two caps, the one
/// with the larger area is the source (equal areas: the lower patch id). A cap named by a point
/// (`options.source_near`, `options.target_near`) is the patch nearest to it (`nearest_patch()`);
/// when one cap is named the other is the best-scoring partner that qualifies.
///
/// \tparam TriangleMesh see `Surface_patches`
/// \param mesh a closed triangle mesh, oriented outward, without self-intersections
/// \param options angles for the patches, and the optional points naming the caps
/// \returns the sweep, with `description` summing up the choice in one line
/// \throws Sweep_error with code `Error_code::NOT_SWEEPABLE` when no pair qualifies, or when the
///         named caps do not; the message says why (for instance "face 12 has 5 logical sides")
/// \pre `CGAL::is_closed(mesh)` and `CGAL::is_triangle_mesh(mesh)`
///
/// \sa `make_surface_patches()`, `read_solid()`
template <class TriangleMesh>
Sweep_topology<TriangleMesh>
find_sweep_topology(const TriangleMesh& mesh,
                    const Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>& options =
                      Sweep_topology_options<typename Surface_patches<TriangleMesh>::Point_3>())
{
  const auto patches = [&](bool separate_planar_regions) {
    return make_surface_patches(mesh, options.sharp_edge_angle, options.corner_angle, separate_planar_regions,
                                options.feature_edges);
  };
  std::optional<Sweep_error> at_sharp_edges;
  if(options.first_pass <= 0)
  {
    try { return internal::find_sweep_topology_of_patches(mesh, options, patches(false)); }
    catch(const Sweep_error& e)
    {
      if(e.code() != Error_code::NOT_SWEEPABLE) throw;
      at_sharp_edges = e;
    }
  }
  if(options.first_pass <= 1)
  {
    try
    {
      Sweep_topology<TriangleMesh> topology = internal::find_sweep_topology_of_patches(mesh, options, patches(true));
      topology.description += "; planar faces separated where no sharp edge bounds them";
      topology.pass = 1;
      return topology;
    }
    catch(const Sweep_error& e)
    {
      if(e.code() != Error_code::NOT_SWEEPABLE) throw;
      if(!at_sharp_edges) at_sharp_edges = e;
    }
  }
  std::string not_one_to_one;
  if(options.first_pass <= 2)
    if(auto topology = internal::find_sweep_topology_of_composite_sides(
          mesh, options,
          make_surface_patches(mesh, options.sharp_edge_angle, options.corner_angle, true, options.feature_edges),
          not_one_to_one))
    {
      topology->pass = 2;
      return *topology;
    }
  // Last, cylindrical faces separated too (a curved cover whose rounded edges hide its outer
  // cap): only when nothing else qualifies, since a smooth side face may hold cylinder-like
  // regions, and only when some cylindrical region is separated (else its faces are the
  // composite pass's: a stepped pin of 273k triangles was refused 0.6 s later for nothing). Pairs
  // named by `composite_caps` are ids of this pass only when it was the first.
  std::optional<Surface_patches<TriangleMesh>> with_cylinders;
  if(!options.composite_caps || options.first_pass == 3)
    with_cylinders = make_surface_patches(mesh, options.sharp_edge_angle, options.corner_angle, true,
                                          options.feature_edges, true);
  if(with_cylinders && with_cylinders->cylindrical_regions > 0)
  {
    if(!options.composite_caps)
    {
      try
      {
        Sweep_topology<TriangleMesh> topology =
          internal::find_sweep_topology_of_patches(mesh, options, *with_cylinders); // a copy: kept for the composite try
        topology.description += "; planar and cylindrical faces separated where no sharp edge bounds them";
        topology.pass = 3;
        return topology;
      }
      catch(const Sweep_error& e)
      {
        if(e.code() != Error_code::NOT_SWEEPABLE) throw;
      }
    }
    std::string cylinders_not_one_to_one;
    if(auto topology = internal::find_sweep_topology_of_composite_sides(mesh, options, *with_cylinders, cylinders_not_one_to_one))
    {
      topology->pass = 3;
      return *topology;
    }
    if(not_one_to_one.empty()) not_one_to_one = cylinders_not_one_to_one;
  }
  if(!not_one_to_one.empty()) throw Sweep_error(Error_code::NOT_SWEEPABLE, not_one_to_one);
  if(at_sharp_edges) throw *at_sharp_edges; // the first reason is the one the user can act on
  throw Sweep_error(Error_code::NOT_SWEEPABLE, "no pair of opposite faces is joined by mappable linking sides once "
                                               "stacked side faces are merged");
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SWEEP_TOPOLOGY_H
