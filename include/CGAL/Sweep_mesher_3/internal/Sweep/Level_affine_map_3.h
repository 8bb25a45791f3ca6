// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_LEVEL_AFFINE_MAP_3_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_LEVEL_AFFINE_MAP_3_H

#include <CGAL/license/Sweep_mesher_3.h>

// Section 2.4 of Roca, Sarrate and Huerta (IMR 2004): the least-squares affine map in R^3 from
// the loops of a cap to the loops of level k, in Knupp's shifted coordinates.

#include <CGAL/Sweep_mesher_3/internal/Sweep/Parametric_affine_map_2.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Sweep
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

/// \ingroup PkgSweepMesher3Sweep
/// A map \f$ x \mapsto A x + b \f$ from the loops of a cap to those of a level.
struct Level_linear_map_3
{
  Eigen::Matrix3d linear_part = Eigen::Matrix3d::Identity(); ///< \f$ A \f$
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();     ///< \f$ b \f$
  bool valid = false; ///< false when the loops do not determine the map (collinear nodes)
};

/// \ingroup PkgSweepMesher3Sweep
/// The least-squares similarity (rotation, uniform scale and translation; Umeyama's method)
/// that maps the cap loop nodes `cap_loops` onto the level loop nodes `level_loops`. It is the
/// fallback of the inner layers when the affine maps of eq. (25)-(26) are singular from both
/// caps (planar loops whose centroid lies in both cap planes, as half way along a full turn of a
/// helix whose caps contain its axis): three or more non-collinear nodes always determine it.
///
/// \sa `fit_level_affine_map()`
inline Level_linear_map_3 fit_level_similarity_map(const std::vector<Eigen::Vector3d>& cap_loops,
                                                   const std::vector<Eigen::Vector3d>& level_loops)
{
  Level_linear_map_3 map;
  const std::size_t n = cap_loops.size();
  if(n < 3 || level_loops.size() != n) return map;
  Eigen::Matrix3Xd from(3, n), to(3, n);
  for(std::size_t i = 0; i < n; ++i) { from.col(i) = cap_loops[i]; to.col(i) = level_loops[i]; }
  // Collinear (or coincident) nodes leave a rotation about their line free.
  Eigen::Matrix3Xd centred = from.colwise() - from.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  const Eigen::Vector3d sigma = svd.singularValues();
  if(!(sigma[1] > 1e-9 * sigma[0])) return map;
  const Eigen::Matrix4d t = Eigen::umeyama(from, to, true);
  map.linear_part = t.topLeftCorner<3, 3>();
  map.translation = t.topRightCorner<3, 1>();
  map.valid = map.linear_part.allFinite() && map.translation.allFinite();
  return map;
}

namespace internal {

inline Eigen::Vector3d centroid_of_nodes(const std::vector<Eigen::Vector3d>& x)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& p : x) c += p;
  return c / double(x.size());
}

// Eq. (23) with the basis of eq. (22), B_i = e_{i/3} e_{i%3}^T, in Knupp's coordinates:
// N_ij = <B_i, B_j> couples only equal rows, so N = I_3 (x) S with S = sum_k x_k x_k^T, and
// d_i = <B_i, phi> stacks the rows of C = sum_k y_k x_k^T. The 9x9 system is therefore three
// systems with the same 3x3 matrix, A S = C, and N has the eigenvalues of S (each three times).
// The fit of eq. (24)-(26) without the regularity check: `reciprocal_condition` tells how
// singular the system was (0 when it was not solved).
inline Level_affine_map_3 fit_level_affine_map_unchecked(const std::vector<Eigen::Vector3d>& cap_nodes,
                                                         const std::vector<Eigen::Vector3d>& level_nodes,
                                                         double min_reciprocal_condition)
{
  Level_affine_map_3 map;
  map.cap_centroid = centroid_of_nodes(cap_nodes);
  map.level_centroid = centroid_of_nodes(level_nodes);

  // Eq. (24): x^ = x - (2 x^c_cap - x^c_k) on the cap, y^ = y - x^c_cap on the level.
  const Eigen::Vector3d cap_shift = 2 * map.cap_centroid - map.level_centroid;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero(), C = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < cap_nodes.size(); ++i)
  {
    const Eigen::Vector3d x = cap_nodes[i] - cap_shift, y = level_nodes[i] - map.cap_centroid;
    S += x * x.transpose();
    C += y * x.transpose();
  }
  map.reciprocal_condition = reciprocal_condition_number(S);
  if(!(map.reciprocal_condition >= min_reciprocal_condition) || !C.allFinite())
  {
    map.rms_residual = std::numeric_limits<double>::infinity();
    return map;
  }
  map.linear_part = S.ldlt().solve(C.transpose()).transpose(); // eq. (23): A S = C, S symmetric

  double squared_misfit = 0; // eq. (20)
  for(std::size_t i = 0; i < cap_nodes.size(); ++i)
    squared_misfit += (map(cap_nodes[i]) - level_nodes[i]).squaredNorm();
  map.rms_residual = std::sqrt(squared_misfit / double(cap_nodes.size()));
  return map;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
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
///
/// \sa `fit_level_similarity_map()`, `compute_layers()`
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

  Level_affine_map_3 map = internal::fit_level_affine_map_unchecked(cap_nodes, level_nodes, min_reciprocal_condition);
  if(!(map.reciprocal_condition >= min_reciprocal_condition) || !std::isfinite(map.rms_residual))
  {
    std::ostringstream msg;
    msg << "the 3D loops are degenerate: the 9x9 normal matrix of eq. 23 in Knupp's coordinates "
           "has reciprocal condition number "
        << map.reciprocal_condition
        << " (the loops are collinear, or planar with the level centroid in the cap plane)";
    throw Sweep_error(Error_code::DEGENERATE_LOOPS_3, msg.str());
  }
  return map;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_LEVEL_AFFINE_MAP_3_H
