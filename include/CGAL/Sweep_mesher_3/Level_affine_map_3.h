// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_LEVEL_AFFINE_MAP_3_H
#define CGAL_SWEEP_MESHER_3_LEVEL_AFFINE_MAP_3_H

// Section 2.4 of Roca, Sarrate and Huerta (IMR 2004): the least-squares affine map in R^3 from
// the loops of a cap to the loops of level k, in Knupp's shifted coordinates.

#include <CGAL/Sweep_mesher_3/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <Eigen/Dense>

#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Ref
/// The affine map from the loops of a cap (level 0 or m) to the loops of level k,
/// \f$ \phi(x) = A (x - 2 x^c_{cap} + x^c_k) + x^c_{cap} \f$: eq.\ (25) from the source,
/// eq.\ (26) from the target.
struct Level_affine_map_3
{
  Eigen::Matrix3d linear_part = Eigen::Matrix3d::Identity(); ///< \f$ A_0 \f$ or \f$ A_m \f$
  Eigen::Vector3d cap_centroid = Eigen::Vector3d::Zero();     ///< \f$ x^c_0 \f$ or \f$ x^c_m \f$
  Eigen::Vector3d level_centroid = Eigen::Vector3d::Zero();   ///< \f$ x^c_k \f$
  double reciprocal_condition = 1; ///< of the 9x9 normal matrix of eq. (23)
  double rms_residual = 0;         ///< root mean square misfit of eq. (20) on the loop nodes

  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const // eq. (25) / (26)
  {
    return linear_part * (x - 2 * cap_centroid + level_centroid) + cap_centroid;
  }

  /// The same map written as \f$ x \mapsto A x + b \f$, for evaluating many nodes.
  Eigen::Vector3d translation() const
  {
    return linear_part * (level_centroid - 2 * cap_centroid) + cap_centroid;
  }
};

namespace internal {

inline Eigen::Vector3d centroid_of_nodes(const std::vector<Eigen::Vector3d>& x)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& p : x) c += p;
  return c / double(x.size());
}

// Eq. (22): the basis matrix B_i (row i / 3, column i % 3) applied to x.
inline Eigen::Vector3d apply_spatial_basis(int i, const Eigen::Vector3d& x)
{
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  r[i / 3] = x[i % 3];
  return r;
}

// Eq. (23): the 9x9 normal equations over Knupp's coordinates of eq. (24).
inline void assemble_spatial_normal_equations(const std::vector<Eigen::Vector3d>& shifted_cap,
                                              const std::vector<Eigen::Vector3d>& shifted_level,
                                              Eigen::Matrix<double, 9, 9>& N,
                                              Eigen::Matrix<double, 9, 1>& d)
{
  // <B_i, B_j> only couples equal rows, so the sum of outer products is all we need.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  for(std::size_t k = 0; k < shifted_cap.size(); ++k)
  {
    scatter += shifted_cap[k] * shifted_cap[k].transpose();
    cross += shifted_level[k] * shifted_cap[k].transpose();
  }
  N.setZero();
  for(int i = 0; i < 9; ++i)
  {
    d[i] = cross(i / 3, i % 3);                       // sum_k (B_i x_k)^T y_k
    for(int j = 0; j < 9; ++j)
      if(i / 3 == j / 3) N(i, j) = scatter(i % 3, j % 3); // sum_k (B_i x_k)^T (B_j x_k)
  }
}

// Eq. (21): A = sum_i lambda_i B_i.
inline Eigen::Matrix3d linear_map_from_spatial_coefficients(const Eigen::Matrix<double, 9, 1>& lambda)
{
  Eigen::Matrix3d A;
  for(int i = 0; i < 9; ++i) A(i / 3, i % 3) = lambda[i];
  return A;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Ref
/// Fits the map from the cap loop nodes `cap_nodes` (level 0 or level m) to the level-k loop
/// nodes `level_nodes` (same order) in Knupp's coordinates (eq.\ 24), which keep the system
/// regular when the cap loops are planar.
///
/// For a planar cap whose level-k loops are an affine image of its loops, the map is exact on
/// the cap plane.
///
/// \throws Sweep_error with `LOOP_SIZE_MISMATCH`, `TOO_FEW_BOUNDARY_NODES`, or
/// `DEGENERATE_LOOPS_3` when the reciprocal condition number of the 9x9 system is below
/// `min_reciprocal_condition` (collinear loops, or planar loops whose level centroid lies
/// in the cap plane).
inline Level_affine_map_3
fit_level_affine_map(const std::vector<Eigen::Vector3d>& cap_nodes,
                     const std::vector<Eigen::Vector3d>& level_nodes,
                     double min_reciprocal_condition = default_min_reciprocal_condition)
{
  if(cap_nodes.size() != level_nodes.size())
  {
    std::ostringstream msg;
    msg << "the cap loops have " << cap_nodes.size() << " nodes but the level loops have "
        << level_nodes.size() << "; every level must have as many loop nodes as the caps";
    throw Sweep_error(Error_code::LOOP_SIZE_MISMATCH, msg.str());
  }
  if(cap_nodes.size() < 3)
  {
    std::ostringstream msg;
    msg << "the loops have " << cap_nodes.size()
        << " nodes; at least 3 are needed to fit the level affine map (eq. 23)";
    throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, msg.str());
  }

  Level_affine_map_3 map;
  map.cap_centroid = internal::centroid_of_nodes(cap_nodes);
  map.level_centroid = internal::centroid_of_nodes(level_nodes);

  // Eq. (24): x^ = x - (2 x^c_cap - x^c_k) on the cap, y^ = y - x^c_cap on the level.
  const Eigen::Vector3d cap_shift = 2 * map.cap_centroid - map.level_centroid;
  std::vector<Eigen::Vector3d> shifted_cap(cap_nodes.size()), shifted_level(level_nodes.size());
  for(std::size_t i = 0; i < cap_nodes.size(); ++i)
  {
    shifted_cap[i] = cap_nodes[i] - cap_shift;
    shifted_level[i] = level_nodes[i] - map.cap_centroid;
  }

  Eigen::Matrix<double, 9, 9> N;
  Eigen::Matrix<double, 9, 1> d;
  internal::assemble_spatial_normal_equations(shifted_cap, shifted_level, N, d);
  map.reciprocal_condition = internal::reciprocal_condition_number(N);
  if(!(map.reciprocal_condition >= min_reciprocal_condition) || !d.allFinite())
  {
    std::ostringstream msg;
    msg << "the 3D loops are degenerate: the 9x9 normal matrix of eq. 23 in Knupp's coordinates "
           "has reciprocal condition number "
        << map.reciprocal_condition
        << " (the loops are collinear, or planar with the level centroid in the cap plane)";
    throw Sweep_error(Error_code::DEGENERATE_LOOPS_3, msg.str());
  }
  const Eigen::Matrix<double, 9, 1> lambda = N.ldlt().solve(d); // eq. (23)
  map.linear_part = internal::linear_map_from_spatial_coefficients(lambda); // eq. (21)

  double squared_misfit = 0; // eq. (20)
  for(std::size_t i = 0; i < cap_nodes.size(); ++i)
    squared_misfit += (map(cap_nodes[i]) - level_nodes[i]).squaredNorm();
  map.rms_residual = std::sqrt(squared_misfit / double(cap_nodes.size()));
  return map;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_LEVEL_AFFINE_MAP_3_H
