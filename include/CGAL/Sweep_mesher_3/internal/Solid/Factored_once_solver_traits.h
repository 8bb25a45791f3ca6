// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_FACTORED_ONCE_SOLVER_TRAITS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_FACTORED_ONCE_SOLVER_TRAITS_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

#include <memory>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// A model of CGAL's `SparseLinearAlgebraTraits_d` for the fixed-border parameterizers: a direct
// sparse LU factorization (COLAMD ordering), made once per matrix. The parameterizers solve
// A x = b_u, then A x = b_v with the same A; CGAL's default (BiCGSTAB with an incomplete LU)
// builds its preconditioner twice and needs more iterations as the patch grows (45 s for the
// 500,000 vertices of a finely triangulated cylinder's side, where this takes seconds).
class Factored_once_solver_traits
{
public:
  typedef double NT;
  typedef CGAL::Eigen_sparse_matrix<double> Matrix;
  typedef CGAL::Eigen_vector<double> Vector;

  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    D = 1;
    const auto& a = A.eigen_object();
    if(!factored_ || &A != matrix_ || a.rows() != rows_ || a.nonZeros() != non_zeros_)
    {
      solver_ = std::make_shared<Solver>();
      solver_->compute(a);
      factored_ = solver_->info() == Eigen::Success;
      if(!factored_) return false;
      matrix_ = &A;
      rows_ = a.rows();
      non_zeros_ = a.nonZeros();
    }
    X = solver_->solve(B);
    return solver_->info() == Eigen::Success && X.allFinite();
  }

private:
  typedef Eigen::SparseLU<typename Matrix::EigenType, Eigen::COLAMDOrdering<int>> Solver;
  std::shared_ptr<Solver> solver_; // shared: the parameterizers copy their traits
  const Matrix* matrix_ = nullptr;
  Eigen::Index rows_ = 0, non_zeros_ = 0;
  bool factored_ = false;
};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_FACTORED_ONCE_SOLVER_TRAITS_H
