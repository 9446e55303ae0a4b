//===- oce/numerical/Lapack.h - Typed wrappers over LAPACK ------*- C++ -*-===//
//
// Layer 6 (thesis §4.1.6): Eigen has no banded LU and no condition
// estimate for a triangular matrix; LAPACK has both. These wrappers call
// the Fortran routines directly (dgbtrf, dgbtrs, dlacn2, dtrcon), check
// sizes against LAPACK's 32-bit integers, and hide the Fortran calling
// convention. Layer 5's BandMatrix stores its band the way LAPACK does, so
// a factorization copies the band once (LAPACK factors in place and the
// matrix must survive) and converts nothing.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_NUMERICAL_LAPACK_H
#define OCE_NUMERICAL_LAPACK_H

#include <Eigen/Core>

#include <vector>

namespace oce {

/// The LU factorization with partial pivoting of a square band matrix
/// (dgbtrf), with its reciprocal condition number in the 1-norm: dgbcon's
/// estimator (Hager and Higham's, dlacn2) on dgbtrs solves, which keeps it
/// O(n b) where dgbcon itself can cost O(n^2).
class BandLU {
public:
  /// Factors the n x n matrix with Lower sub- and Upper super-diagonals
  /// whose LAPACK band storage is Band: Lower + Upper + 1 rows, n columns,
  /// A(i, j) at Band(Upper + i - j, j). An oce::Error if the shapes
  /// disagree or do not fit LAPACK's integers.
  BandLU(const Eigen::Ref<const Eigen::MatrixXd> &Band, Eigen::Index Lower,
         Eigen::Index Upper);

  Eigen::Index size() const { return N; }
  /// U(k, k) is exactly zero for some k: the matrix is singular and
  /// solve() may not be called.
  bool exactlySingular() const { return ZeroPivot >= 0; }
  /// The first k with U(k, k) == 0 (0-based), or -1.
  Eigen::Index zeroPivot() const { return ZeroPivot; }
  /// 1 / (|A|_1 |A^-1|_1), |A^-1|_1 estimated (from below, so the
  /// estimate errs towards well-conditioned, usually by less than a factor
  /// of 3); 0 when exactly singular or when a solve overflows.
  double rcond() const { return RCond; }
  /// |A|_1, the largest column sum of magnitudes.
  double norm1() const { return Norm1; }

  /// B := A^-1 B for every column of B (dgbtrs); B has size() rows.
  void solveInPlace(Eigen::Ref<Eigen::MatrixXd> B) const;

private:
  Eigen::Index N = 0, Lower = 0, Upper = 0;
  Eigen::MatrixXd Factors; ///< 2 Lower + Upper + 1 rows: dgbtrf's layout
  std::vector<int> Pivots;
  Eigen::Index ZeroPivot = -1;
  double RCond = 0.0, Norm1 = 0.0;
};

/// The reciprocal condition number in the 1-norm of a square triangular
/// matrix (dtrcon): the Upper or the lower triangle of A is read, the rest
/// ignored. 0 if a diagonal entry is zero.
double triangularRcond(const Eigen::Ref<const Eigen::MatrixXd> &A, bool Upper);

} // namespace oce

#endif // OCE_NUMERICAL_LAPACK_H
