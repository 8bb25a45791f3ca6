// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_PARAMETERIZATION_SOLVER_TRAITS_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_PARAMETERIZATION_SOLVER_TRAITS_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

#include <cstddef>
#include <memory>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// Patches of more vertices than this are solved by the direct factorization.
constexpr std::size_t direct_solver_min_vertices = 20000;

// A model of CGAL's `SparseLinearAlgebraTraits_d` for the fixed-border parameterizers, which
// solve A x = b_u, then A x = b_v with the same A. Up to `direct_solver_min_vertices` unknowns:
// CGAL's default (BiCGSTAB preconditioned by an incomplete LU), with the same results. Above: a
// direct sparse LU (COLAMD ordering), factored once for both solves; the iterative solver needs
// more iterations as the patch grows (45 s for the 500,000 vertices of a finely triangulated
// cylinder's side, where the LU takes 15 s, for twice the memory). Both solve to rounding, but
// the meshes are sensitive to it (section Limits of the manual), so small patches, which the
// figures of the tests and tables come from, keep the solver they were measured with.
class Parameterization_solver_traits
{
public:
  typedef double NT;
  typedef CGAL::Eigen_sparse_matrix<double> Matrix;
  typedef CGAL::Eigen_vector<double> Vector;

  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    D = 1;
    const auto& a = A.eigen_object();
    return std::size_t(a.rows()) > direct_solver_min_vertices ? solve_directly(A, a, B, X) : solve_iteratively(a, B, X);
  }

private:
  typedef Eigen::SparseLU<typename Matrix::EigenType, Eigen::COLAMDOrdering<int>> Direct_solver;
  typedef Eigen::BiCGSTAB<typename Matrix::EigenType, Eigen::IncompleteLUT<double>> Iterative_solver;

  // As CGAL::Eigen_solver_traits<Iterative_solver> does: a fresh solver, compute, solve.
  static bool solve_iteratively(const typename Matrix::EigenType& a, const Vector& B, Vector& X)
  {
    Iterative_solver solver;
    solver.compute(a);
    if(solver.info() != Eigen::Success) return false;
    X = solver.solve(B);
    return solver.info() == Eigen::Success;
  }

  // `A` identifies the matrix of the previous call (the same object for the u and v solves).
  bool solve_directly(const Matrix& A, const typename Matrix::EigenType& a, const Vector& B, Vector& X)
  {
    if(!direct_ || &A != matrix_ || a.rows() != rows_ || a.nonZeros() != non_zeros_)
    {
      direct_ = std::make_shared<Direct_solver>();
      direct_->compute(a);
      matrix_ = nullptr;
      if(direct_->info() != Eigen::Success) return false;
      matrix_ = &A;
      rows_ = a.rows();
      non_zeros_ = a.nonZeros();
    }
    X = direct_->solve(B);
    return direct_->info() == Eigen::Success && X.allFinite();
  }

  std::shared_ptr<Direct_solver> direct_; // shared: the parameterizers copy their traits
  const Matrix* matrix_ = nullptr;
  Eigen::Index rows_ = 0, non_zeros_ = 0;
};

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_PARAMETERIZATION_SOLVER_TRAITS_H
