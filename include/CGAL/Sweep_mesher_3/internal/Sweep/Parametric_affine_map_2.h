// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_PARAMETRIC_AFFINE_MAP_2_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_PARAMETRIC_AFFINE_MAP_2_H

#include <CGAL/license/Sweep_mesher_3.h>

// Section 2.2 of Roca, Sarrate and Huerta (IMR 2004): the least-squares affine map between
// the parameter spaces of the source and target caps, fitted on the boundary-loop nodes.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Sweep_mesher_3/internal/Coordinates.h>

#include <Eigen/Dense>

#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Sweep
/// Below this reciprocal condition number a normal matrix is treated as singular.
constexpr double default_min_reciprocal_condition = 1e-10;

/// \ingroup PkgSweepMesher3Sweep
/// The affine map \f$ \psi_0(u) = A_0 (u - u^c_S) + u^c_T \f$ of eq.\ (14).
struct Parametric_affine_map_2
{
  Eigen::Matrix2d linear_part = Eigen::Matrix2d::Identity(); ///< \f$ A_0 \f$
  Eigen::Vector2d source_centroid = Eigen::Vector2d::Zero();  ///< \f$ u^c_S \f$, eq. (6)
  Eigen::Vector2d target_centroid = Eigen::Vector2d::Zero();  ///< \f$ u^c_T = b \f$, eq. (6)
  double reciprocal_condition = 1;  ///< of the normal matrix N of eq. (13)
  double rms_residual = 0;          ///< root mean square of the misfit of eq. (9)

  Eigen::Vector2d operator()(const Eigen::Vector2d& source_uv) const
  {
    return linear_part * (source_uv - source_centroid) + target_centroid;
  }
};

namespace internal {

// Eq. (6): the centroid of the boundary nodes, the optimal origin of the fit.
inline Eigen::Vector2d centroid_of_uv_nodes(const std::vector<Eigen::Vector2d>& uv)
{
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for(const Eigen::Vector2d& u : uv) c += u;
  return c / double(uv.size());
}

// Eq. (11): the i-th basis matrix B_i applied to u (B_1, B_2 fill the first row).
inline Eigen::Vector2d apply_parametric_basis(int i, const Eigen::Vector2d& u)
{
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  r[i / 2] = u[i % 2];
  return r;
}

// Eq. (13): N_ij = <B_i, B_j>, d_i = <B_i, psi> with the scalar product of eq. (12),
// over the centred coordinates of eq. (7).
inline void assemble_parametric_normal_equations(const std::vector<Eigen::Vector2d>& centred_source,
                                                 const std::vector<Eigen::Vector2d>& centred_target,
                                                 Eigen::Matrix4d& N, Eigen::Vector4d& d)
{
  N.setZero();
  d.setZero();
  for(std::size_t k = 0; k < centred_source.size(); ++k)
    for(int i = 0; i < 4; ++i)
    {
      const Eigen::Vector2d bi = apply_parametric_basis(i, centred_source[k]);
      d[i] += bi.dot(centred_target[k]);
      for(int j = 0; j < 4; ++j)
        N(i, j) += bi.dot(apply_parametric_basis(j, centred_source[k]));
    }
}

// Eq. (10): A = sum_i lambda_i B_i.
inline Eigen::Matrix2d linear_map_from_parametric_coefficients(const Eigen::Vector4d& lambda)
{
  Eigen::Matrix2d A;
  A << lambda[0], lambda[1], lambda[2], lambda[3];
  return A;
}

// lambda_min / lambda_max of a symmetric positive semi-definite matrix.
template <class SymmetricMatrix>
double reciprocal_condition_number(const SymmetricMatrix& N)
{
  Eigen::SelfAdjointEigenSolver<SymmetricMatrix> eigen(N, Eigen::EigenvaluesOnly);
  const double largest = eigen.eigenvalues().maxCoeff();
  const double smallest = eigen.eigenvalues().minCoeff();
  if(!(largest > 0) || !std::isfinite(largest)) return 0;
  return std::max(0.0, smallest / largest);
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Fits the map \f$ \psi_0 \f$ of eq.\ (14) such that `source_uv[i]` maps to `target_uv[i]`
/// in the least-squares sense (eq.\ 5-13). The nodes are those of all boundary loops of the
/// caps, outer loop and holes, in corresponding order.
///
/// \throws Sweep_error with `TOO_FEW_BOUNDARY_NODES`, `LOOP_SIZE_MISMATCH`, or
/// `COLLINEAR_BOUNDARY_UV` when the reciprocal condition number of N is below
/// `min_reciprocal_condition` (all source nodes on a line: the map is undetermined).
inline Parametric_affine_map_2
fit_parametric_affine_map(const std::vector<Eigen::Vector2d>& source_uv,
                          const std::vector<Eigen::Vector2d>& target_uv,
                          double min_reciprocal_condition = default_min_reciprocal_condition)
{
  if(source_uv.size() != target_uv.size())
  {
    std::ostringstream msg;
    msg << "the source cap has " << source_uv.size() << " boundary nodes but the target cap has "
        << target_uv.size() << "; the caps' boundary loops must correspond node by node";
    throw Sweep_error(Error_code::LOOP_SIZE_MISMATCH, msg.str());
  }
  if(source_uv.size() < 3)
  {
    std::ostringstream msg;
    msg << "the caps have " << source_uv.size()
        << " boundary nodes; at least 3 are needed to fit the parametric affine map (eq. 13)";
    throw Sweep_error(Error_code::TOO_FEW_BOUNDARY_NODES, msg.str());
  }
  for(std::size_t i = 0; i < source_uv.size(); ++i)
    if(!source_uv[i].allFinite() || !target_uv[i].allFinite())
    {
      std::ostringstream msg;
      msg << "boundary node " << i << " has a non-finite parametric coordinate";
      throw Sweep_error(Error_code::NON_FINITE_RESULT, msg.str());
    }

  Parametric_affine_map_2 map;
  map.source_centroid = internal::centroid_of_uv_nodes(source_uv); // eq. (6)
  map.target_centroid = internal::centroid_of_uv_nodes(target_uv); // eq. (6)

  std::vector<Eigen::Vector2d> centred_source(source_uv.size()), centred_target(target_uv.size());
  for(std::size_t i = 0; i < source_uv.size(); ++i) // eq. (7)
  {
    centred_source[i] = source_uv[i] - map.source_centroid;
    centred_target[i] = target_uv[i] - map.target_centroid;
  }

  Eigen::Matrix4d N;
  Eigen::Vector4d d;
  internal::assemble_parametric_normal_equations(centred_source, centred_target, N, d);
  map.reciprocal_condition = internal::reciprocal_condition_number(N);
  if(!(map.reciprocal_condition >= min_reciprocal_condition))
  {
    std::ostringstream msg;
    msg << "the " << source_uv.size()
        << " boundary nodes of the source cap are collinear in its parameter space "
           "(reciprocal condition number "
        << map.reciprocal_condition
        << " of the 4x4 normal matrix of eq. 13): the affine map between the caps is undetermined";
    throw Sweep_error(Error_code::COLLINEAR_BOUNDARY_UV, msg.str());
  }

  const Eigen::Vector4d lambda = N.ldlt().solve(d); // eq. (13)
  map.linear_part = internal::linear_map_from_parametric_coefficients(lambda); // eq. (10)

  double squared_misfit = 0; // eq. (9)
  for(std::size_t i = 0; i < source_uv.size(); ++i)
    squared_misfit += (centred_target[i] - map.linear_part * centred_source[i]).squaredNorm();
  map.rms_residual = std::sqrt(squared_misfit / double(source_uv.size()));
  return map;
}

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SWEEP_PARAMETRIC_AFFINE_MAP_2_H
