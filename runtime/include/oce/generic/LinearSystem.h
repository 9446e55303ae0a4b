//===- oce/generic/LinearSystem.h - solve_linear_system ---------*- C++ -*-===//
//
// Layer 4 (thesis §4.1.4, §7.2.2): one front-end, solve_linear_system(A, x,
// b), over Eigen's solvers and LAPACK's banded ones. The default method is
// chosen from the matrix's type and from what it shows:
//
//   square dense            LU with partial pivoting (its rcond checked)
//   triangular dense        back/forward substitution (dtrcon's estimate)
//   non-square dense        minimum-norm least squares (complete orthogonal
//                           decomposition), also for rank-deficient systems
//   square sparse           sparse LU (COLAMD ordering)
//   non-square sparse       sparse QR (least squares)
//   square BandMatrix       banded LU (LAPACK dgbtrf/dgbtrs, dlacn2)
//   non-square BandMatrix   sparse QR
//   TriangularMatrix        substitution (dtrcon's estimate); least squares
//                           if not square
//
// A is an Eigen matrix (dense or sparse) or any of layer 5's GenericMatrix
// types, held by its own type or by reference to GenericMatrix. An expert
// may name the method; a matrix is converted on request ("assume sparse"
// for a dense matrix, a dense LU of a band, a banded LU of a dense or sparse
// matrix in the narrowest band that holds its non-zeros). A singular or
// numerically singular system is an error that says so with a condition
// estimate; it never returns garbage.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_GENERIC_LINEARSYSTEM_H
#define OCE_GENERIC_LINEARSYSTEM_H

#include "oce/core/Error.h"
#include "oce/structuring/GenericMatrix.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <string>
#include <type_traits>

namespace oce {

enum class LinearMethod {
  Automatic,    ///< chosen from the matrix, as above
  LU,           ///< dense LU, partial pivoting (square)
  FullPivLU,    ///< dense LU, full pivoting (square; slower, more robust)
  Cholesky,     ///< dense LDLT (symmetric, positive or negative semidefinite)
  QR,           ///< dense Householder QR with column pivoting
  LeastSquares, ///< dense minimum-norm least squares (any shape, any rank)
  Triangular,   ///< upper or lower triangular substitution (a dense
                ///< matrix must be exactly triangular)
  SparseLU,     ///< sparse LU (square); converts a dense matrix
  SparseQR,     ///< sparse QR least squares (any shape); converts a dense one
  Banded,       ///< banded LU, LAPACK dgbtrf/dgbtrs (square); converts a
                ///< dense or sparse matrix to its narrowest band
};

/// The method's name as in docs/numerics.md ("LU", "SparseQR", ...).
const char *methodName(LinearMethod M);

/// What a solve did.
struct LinearSolveReport {
  LinearMethod Method = LinearMethod::Automatic; ///< the method used
  /// An estimate of the condition number: the 1-norm one (1/rcond) for LU,
  /// Cholesky, banded and triangular solves; for QR, LeastSquares and
  /// SparseQR the ratio of the largest to the smallest |R_ii| (of the
  /// rank-r part for LeastSquares), a lower bound of the 2-norm one;
  /// NaN for SparseLU, which gives none cheaply.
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

/// Any layer-5 matrix (Matrix, SparseMatrix, BandMatrix, TriangularMatrix,
/// or a GenericMatrix of your own, converted by its kind()).
LinearSolveReport
solve_linear_system(const GenericMatrix &A, Eigen::VectorXd &x,
                    const Eigen::VectorXd &b,
                    LinearMethod Method = LinearMethod::Automatic);

/// The same for a concrete GenericMatrix type: oce::Matrix is both an
/// Eigen::MatrixXd and a GenericMatrix, and this exact match keeps the call
/// unambiguous.
template <typename M,
          typename = std::enable_if_t<std::is_base_of_v<GenericMatrix, M> &&
                                      !std::is_same_v<M, GenericMatrix>>>
LinearSolveReport
solve_linear_system(const M &A, Eigen::VectorXd &x, const Eigen::VectorXd &b,
                    LinearMethod Method = LinearMethod::Automatic) {
  return solve_linear_system(static_cast<const GenericMatrix &>(A), x, b,
                             Method);
}

} // namespace oce

#endif // OCE_GENERIC_LINEARSYSTEM_H
