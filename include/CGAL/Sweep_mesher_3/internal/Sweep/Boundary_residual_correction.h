// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_BOUNDARY_RESIDUAL_CORRECTION_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_BOUNDARY_RESIDUAL_CORRECTION_H

#include <CGAL/license/Sweep_mesher_3.h>

// The blended affine map of a level (eq. 27) fits the level's loop nodes only in the least-squares
// sense, while the layer takes those loop nodes exactly: where the level is not an affine image of
// the caps (sections that change shape along a loft), the layer's inner nodes next to the wall
// keep the map's misfit and can cross the loop nodes (measured: 5 inverted hexahedra at the wall
// of the paper's example 4 at size 0.111). This stage spreads the misfit at the loop nodes over
// the inner nodes as its discrete harmonic extension on the cap mesh's edge graph: the correction
// equals the misfit at the loops and fades smoothly inside. An exactly affine level has no misfit
// and is left as it is, so the exactness of eq. (27)-(28) on affine families is kept.

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Sweep
/// The harmonic extension, on the edge graph of a cap mesh, of values given at its loop nodes:
/// the inner nodes get the solution of the graph Laplace equation (each one the mean of its edge
/// neighbours) with the loop nodes' values fixed. Factorized once, applied to every level.
class Boundary_residual_correction
{
public:
  /// \param quads the cap mesh's quadrilaterals (node indices)
  /// \param number_of_nodes N, the cap's nodes
  /// \param loop_node_to_cap_node the cap node of each loop node (the loops' order of `Sweep_levels`)
  Boundary_residual_correction(const std::vector<std::array<std::size_t, 4>>& quads, std::size_t number_of_nodes,
                               const std::vector<std::size_t>& loop_node_to_cap_node)
    : inner_index_(number_of_nodes, no_index)
  {
    std::vector<bool> on_loop(number_of_nodes, false);
    for(std::size_t c : loop_node_to_cap_node) on_loop[c] = true;
    for(std::size_t i = 0; i < number_of_nodes; ++i)
      if(!on_loop[i])
      {
        inner_index_[i] = inner_nodes_.size();
        inner_nodes_.push_back(i);
      }
    std::vector<std::size_t> loop_index(number_of_nodes, no_index);
    for(std::size_t j = 0; j < loop_node_to_cap_node.size(); ++j) loop_index[loop_node_to_cap_node[j]] = j;
    // Each undirected edge once: quads share edges, so keep (a, b) with a < b from every quad
    // side and remove the duplicates.
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for(const auto& q : quads)
      for(int c = 0; c < 4; ++c)
      {
        const std::size_t a = q[c], b = q[(c + 1) % 4];
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<Eigen::Triplet<double>> entries;
    for(const auto& e : edges)
      for(const auto& [from, to] : {e, std::make_pair(e.second, e.first)})
      {
        if(inner_index_[from] == no_index) continue;
        entries.emplace_back(int(inner_index_[from]), int(inner_index_[from]), 1.);
        if(inner_index_[to] != no_index) entries.emplace_back(int(inner_index_[from]), int(inner_index_[to]), -1.);
        else couplings_.push_back({inner_index_[from], loop_index[to]});
      }
    if(inner_nodes_.empty()) return;
    Eigen::SparseMatrix<double> laplacian(Eigen::Index(inner_nodes_.size()), Eigen::Index(inner_nodes_.size()));
    laplacian.setFromTriplets(entries.begin(), entries.end());
    solver_.compute(laplacian);
    valid_ = solver_.info() == Eigen::Success;
  }

  /// `false` when the graph Laplacian could not be factorized (an inner node with no path to a
  /// loop node); the correction then does nothing.
  bool valid() const { return valid_ || inner_nodes_.empty(); }

  /// Adds to `layer[i]`, for every inner cap node i, the harmonic extension of the values
  /// `at_loop_nodes[j]` given at the loop nodes.
  void add_extension(const std::vector<Eigen::Vector3d>& at_loop_nodes, Eigen::Vector3d* layer) const
  {
    if(inner_nodes_.empty() || !valid_) return;
    Eigen::MatrixX3d right_side = Eigen::MatrixX3d::Zero(Eigen::Index(inner_nodes_.size()), 3);
    for(const Coupling& c : couplings_) right_side.row(Eigen::Index(c.inner)) += at_loop_nodes[c.loop].transpose();
    const Eigen::MatrixX3d extension = solver_.solve(right_side);
    for(std::size_t k = 0; k < inner_nodes_.size(); ++k) layer[inner_nodes_[k]] += extension.row(Eigen::Index(k)).transpose();
  }

private:
  static constexpr std::size_t no_index = std::size_t(-1);
  struct Coupling
  {
    std::size_t inner, loop; // an edge from an inner node to a loop node
  };
  std::vector<std::size_t> inner_index_, inner_nodes_;
  std::vector<Coupling> couplings_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
  bool valid_ = false;
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_BOUNDARY_RESIDUAL_CORRECTION_H
