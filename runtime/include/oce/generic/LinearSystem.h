//===- oce/generic/LinearSystem.h - solve_linear_system ---------*- C++ -*-===//
//
// Layer 4 (thesis §4.1.4, §7.2.2): one front-end, solve_linear_system(A, x,
// b), over Eigen's solvers. The default method is chosen from what the
// matrix shows:
//
//   square dense            LU with partial pivoting (its rcond checked)
//   triangular dense        back/forward substitution
//   non-square dense        minimum-norm least squares (complete orthogonal
//                           decomposition), also for rank-deficient systems
//   square sparse           sparse LU (COLAMD ordering)
//   non-square sparse       sparse QR (least squares)
//
// and an expert may name the method, including "assume sparse" for a dense
// matrix. A singular or numerically singular system is an error that says
// so with a condition estimate; it never returns garbage.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_GENERIC_LINEARSYSTEM_H
#define OCE_GENERIC_LINEARSYSTEM_H

#include "oce/core/Error.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <string>

namespace oce {

enum class LinearMethod {
  Automatic,    ///< chosen from the matrix, as above
  LU,           ///< dense LU, partial pivoting (square)
  FullPivLU,    ///< dense LU, full pivoting (square; slower, more robust)
  Cholesky,     ///< dense LDLT (symmetric, positive or negative semidefinite)
  QR,           ///< dense Householder QR with column pivoting
  LeastSquares, ///< dense minimum-norm least squares (any shape, any rank)
  Triangular,   ///< dense upper or lower triangular substitution
  SparseLU,     ///< sparse LU (square); converts a dense matrix
  SparseQR,     ///< sparse QR least squares (any shape); converts a dense one
};

/// The method's name as in docs/numerics.md ("LU", "SparseQR", ...).
const char *methodName(LinearMethod M);

/// What a solve did.
struct LinearSolveReport {
  LinearMethod Method = LinearMethod::Automatic; ///< the method used
  /// An estimate of the 1-norm condition number (1/rcond) where the method
  /// gives one cheaply, else NaN.
  double ConditionEstimate = 0.0;
  Eigen::Index Rank = 0;     ///< the numerical rank (least-squares methods)
  double ResidualNorm = 0.0; ///< |A x - b|
  bool LeastSquares = false; ///< x minimises |A x - b| (A x = b need not hold)
};

// A system the method cannot solve (singular, or so ill-conditioned that the
// answer would be noise) is an oce::SingularSystemError (core/Error.h).

LinearSolveReport
solve_linear_system(const Eigen::MatrixXd &A, Eigen::VectorXd &x,
                    const Eigen::VectorXd &b,
                    LinearMethod Method = LinearMethod::Automatic);

LinearSolveReport
solve_linear_system(const Eigen::SparseMatrix<double> &A, Eigen::VectorXd &x,
                    const Eigen::VectorXd &b,
                    LinearMethod Method = LinearMethod::Automatic);

} // namespace oce

#endif // OCE_GENERIC_LINEARSYSTEM_H
