//===- oce/structuring/BandMatrix.h - A band in LAPACK storage --*- C++ -*-===//
//
// Layer 5 (thesis §7.2.2): the thesis's `DiagMatrix dm(n, m, b)`, a matrix
// whose non-zeros lie on the diagonal and b diagonals either side of it
// (the tridiagonal systems of splines and discretized rods, the narrow
// bands of chains of bodies). DiagMatrix is kept as an alias; BandMatrix
// also takes different lower and upper bandwidths.
//
// Storage is LAPACK's band storage (as dgbmv, dgbtrf and Eigen's internal
// BandMatrix use): a (lower + upper + 1) x cols Eigen matrix whose column j
// holds column j of the band, A(i, j) at band()(upper + i - j, j). So
// solve_linear_system hands it to LAPACK's banded LU (dgbtrf/dgbtrs, with
// a condition estimate, numerical/Lapack.h) as it is, in O(n b^2) time and
// O(n b) memory, where a dense LU is O(n^3).
//
// Bandwidths larger than the matrix allows are clamped (b >= n is a full
// band). Reading outside the band gives 0; writing there is an oce::Error,
// as is any index outside the matrix. The k-th diagonal is an Eigen
// expression into the storage (diagonal(k), k = -lower..upper), so a band
// can be filled one diagonal at a time without copies.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_BANDMATRIX_H
#define OCE_STRUCTURING_BANDMATRIX_H

#include "oce/structuring/GenericMatrix.h"
#include "oce/structuring/Matrix.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace oce {

class BandMatrix : public GenericMatrix {
public:
  /// An empty (0 x 0) matrix.
  BandMatrix() : Band(1, 0) {}
  /// Rows x Cols zeros with Lower sub- and Upper super-diagonals.
  BandMatrix(Eigen::Index Rows, Eigen::Index Cols, Eigen::Index Lower,
             Eigen::Index Upper);
  /// The thesis's `DiagMatrix dm(n, m, b)`: Bandwidth diagonals on each
  /// side (b = 0 is diagonal, b = 1 tridiagonal).
  BandMatrix(Eigen::Index Rows, Eigen::Index Cols, Eigen::Index Bandwidth)
      : BandMatrix(Rows, Cols, Bandwidth, Bandwidth) {}

  /// A dense matrix as a band with the given bandwidths; a non-zero
  /// outside them is an oce::Error.
  static BandMatrix fromDense(const Eigen::MatrixXd &A, Eigen::Index Lower,
                              Eigen::Index Upper);
  /// A dense matrix in the narrowest band that holds its non-zeros.
  static BandMatrix fromDense(const Eigen::MatrixXd &A);
  /// A sparse matrix in the narrowest band that holds its non-zeros.
  static BandMatrix fromSparse(const Eigen::SparseMatrix<double> &A);
  /// Any matrix in the narrowest band that holds its non-zeros.
  static BandMatrix fromGeneric(const GenericMatrix &A);

  Eigen::Index lowerBandwidth() const { return Lower; }
  Eigen::Index upperBandwidth() const { return Upper; }
  /// (Row, Col) is inside the matrix and the band.
  bool inBand(Eigen::Index Row, Eigen::Index Col) const {
    return Row >= 0 && Col >= 0 && Row < NRows && Col < NCols &&
           Row - Col <= Lower && Col - Row <= Upper;
  }

  /// A(Row, Col); 0 off the band; bounds-checked.
  double operator()(Eigen::Index Row, Eigen::Index Col) const {
    return at(Row, Col);
  }
  /// A(Row, Col) to read or write: it reads 0 off the band; writing there
  /// is an oce::Error, and so is any index outside the matrix.
  CoefficientRef operator()(Eigen::Index Row, Eigen::Index Col);
  /// A reference to the stored A(Row, Col); off the band an oce::Error.
  double &coeffRef(Eigen::Index Row, Eigen::Index Col) {
    return (*this)(Row, Col).ref();
  }

  /// Diagonal K (0 the main one, K > 0 above, K < 0 below), as an Eigen
  /// column-vector expression into the storage: writable, no copy.
  auto diagonal(Eigen::Index K) {
    Eigen::Index Start, Length;
    diagonalRange(K, Start, Length);
    return Band.row(Upper - K).segment(Start, Length).transpose();
  }
  auto diagonal(Eigen::Index K) const {
    Eigen::Index Start, Length;
    diagonalRange(K, Start, Length);
    return Band.row(Upper - K).segment(Start, Length).transpose();
  }
  /// The LAPACK band storage: (lower + upper + 1) x cols, A(i, j) at
  /// (upper + i - j, j); the corners that fall outside the matrix hold 0.
  const Eigen::MatrixXd &band() const { return Band; }

  // GenericMatrix.
  MatrixKind kind() const final { return MatrixKind::Banded; }
  Eigen::Index rows() const final { return NRows; }
  Eigen::Index cols() const final { return NCols; }
  double at(Eigen::Index Row, Eigen::Index Col) const final;
  void multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                Eigen::Ref<Eigen::VectorXd> Y) const final;
  Eigen::MatrixXd toDense() const final;
  Eigen::SparseMatrix<double> toSparse() const final;

  // Arithmetic: a band stays a band.
  BandMatrix operator+(const BandMatrix &B) const;
  BandMatrix operator-(const BandMatrix &B) const;
  BandMatrix operator-() const;
  BandMatrix &operator*=(double S) {
    Band *= S;
    return *this;
  }
  friend BandMatrix operator*(double S, BandMatrix A) { return A *= S; }
  friend BandMatrix operator*(BandMatrix A, double S) { return A *= S; }
  /// The product of two bands: lower and upper bandwidths add.
  BandMatrix operator*(const BandMatrix &B) const;
  /// A X (O(n b) per column of X).
  using GenericMatrix::operator*;
  template <typename Derived>
  Eigen::MatrixXd operator*(const Eigen::MatrixBase<Derived> &X) const {
    detail::checkExpression(X, "oce::BandMatrix *");
    return multiplyDense(X.eval());
  }

  /// The transpose: lower and upper bandwidths swap.
  BandMatrix transpose() const;
  /// The inverse (dense in general), through the band LU; an oce::Error if
  /// not square, SingularSystemError if singular to working precision.
  Matrix inverse() const;
  /// The adjugate (dense in general; see Matrix.h).
  Matrix adjugate() const;
  /// Row I and column J, with their zeros (copies).
  Eigen::VectorXd row(Eigen::Index I) const;
  Eigen::VectorXd col(Eigen::Index J) const;

private:
  void diagonalRange(Eigen::Index K, Eigen::Index &Start,
                     Eigen::Index &Length) const;
  Eigen::MatrixXd multiplyDense(const Eigen::MatrixXd &X) const;

  Eigen::Index NRows = 0, NCols = 0, Lower = 0, Upper = 0;
  Eigen::MatrixXd Band; ///< (Lower + Upper + 1) x NCols
};

/// The thesis's name.
using DiagMatrix = BandMatrix;

} // namespace oce

#endif // OCE_STRUCTURING_BANDMATRIX_H
