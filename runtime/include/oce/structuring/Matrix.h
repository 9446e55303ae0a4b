//===- oce/structuring/Matrix.h - The dense matrix on Eigen -----*- C++ -*-===//
//
// Layer 5 (thesis §7.2.2, "Matrices"): `Matrix m(n, m)`, a dense matrix
// that is both an Eigen::MatrixXd (derived the way Eigen documents,
// "inheriting from Matrix") and a GenericMatrix. As an Eigen matrix it
// takes part in Eigen's lazy expressions: `m3 = d * m1 + m2`, `m3 = m1 *
// m2`, `v = m1 * v1`, `m.transpose()`, `m.row(i)`, `m.col(j)` are Eigen's
// own, and storing an expression evaluates it once into the result with no
// temporary where Eigen needs none. As a GenericMatrix it can be held
// beside the sparse, banded and triangular ones.
//
// Added to Eigen's API: `Matrix m(n, m)` is zeros (Eigen leaves them
// uninitialized); storing an expression checks its operand sizes, and
// row()/col()/at() their indices, so bad input is an oce::Error even in a
// release build, where Eigen's assertions are off; inverse() refuses a
// singular matrix (SingularSystemError, with the condition estimate)
// instead of returning Inf; and adjugate().
//
// "Adjoint". The thesis lists "transpose, inverse, adjoint" among the
// matrix operations without defining adjoint (appendix A defines only the
// dual of a vector). For a real matrix the Hermitian adjoint *is* the
// transpose, already in the list; the operation beside the inverse is the
// classical adjoint, the adjugate adj(A) = C^T (C the cofactor matrix), with
// A adj(A) = adj(A) A = det(A) I, so that A^-1 = adj(A) / det(A). That is
// adjugate() here. Eigen's adjoint() keeps Eigen's meaning (the conjugate
// transpose) so that m.adjoint() and (m + m).adjoint() agree; adjugate() is
// defined for singular matrices too (exact cofactors up to 4x4, from the
// SVD above).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_MATRIX_H
#define OCE_STRUCTURING_MATRIX_H

#include "oce/core/Error.h"
#include "oce/structuring/ExpressionCheck.h"
#include "oce/structuring/GenericMatrix.h"
#include "oce/structuring/Vector.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <initializer_list>
#include <utility>

namespace oce {

namespace detail {
/// The adjugate of a square matrix (oce::Error otherwise).
Eigen::MatrixXd adjugate(const Eigen::MatrixXd &A);
/// The inverse of a square matrix; SingularSystemError if it has none in
/// double precision.
Eigen::MatrixXd inverse(const Eigen::MatrixXd &A);
} // namespace detail

class Matrix : public Eigen::MatrixXd, public GenericMatrix {
public:
  using Base = Eigen::MatrixXd;

  Matrix() = default;
  /// Rows x Cols zeros: the thesis's `Matrix m(n, m)`.
  Matrix(Eigen::Index Rows, Eigen::Index Cols);
  /// Row by row: Matrix{{1, 2}, {3, 4}}. Rows of different lengths are an
  /// oce::Error.
  Matrix(std::initializer_list<std::initializer_list<double>> Rows);
  /// From any Eigen expression (dense, a product, a triangular view, a
  /// sparse matrix, ...), evaluated once into the new matrix; its operand
  /// sizes are checked first.
  template <typename Derived>
  Matrix(const Eigen::EigenBase<Derived> &E) : Base(checked(E)) {}
  /// Takes over an Eigen matrix's storage (no copy).
  Matrix(Base &&M) : Base(std::move(M)) {}

  Matrix(const Matrix &) = default;
  Matrix(Matrix &&) = default;
  Matrix &operator=(const Matrix &) = default;
  Matrix &operator=(Matrix &&) = default;

  template <typename Derived>
  Matrix &operator=(const Eigen::EigenBase<Derived> &E) {
    Base::operator=(checked(E));
    return *this;
  }
  template <typename Derived>
  Matrix &operator+=(const Eigen::MatrixBase<Derived> &E) {
    sameShape(checked(E), "oce::Matrix +=");
    Base::operator+=(E.derived());
    return *this;
  }
  template <typename Derived>
  Matrix &operator-=(const Eigen::MatrixBase<Derived> &E) {
    sameShape(checked(E), "oce::Matrix -=");
    Base::operator-=(E.derived());
    return *this;
  }
  /// *this = *this * E.
  template <typename Derived>
  Matrix &operator*=(const Eigen::MatrixBase<Derived> &E) {
    checked(E);
    if (E.rows() != cols())
      detail::shapeMismatch("oce::Matrix *=", "a product", rows(), cols(),
                            E.rows(), E.cols());
    Base::operator*=(E.derived());
    return *this;
  }
  Matrix &operator*=(double S) {
    Base::operator*=(S);
    return *this;
  }

  // Eigen's coefficient access and products, not GenericMatrix's.
  using Base::operator();
  using Base::operator*;

  // GenericMatrix.
  MatrixKind kind() const final { return MatrixKind::Dense; }
  Eigen::Index rows() const final { return Base::rows(); }
  Eigen::Index cols() const final { return Base::cols(); }
  double at(Eigen::Index Row, Eigen::Index Col) const final {
    checkIndex(Row, Col, "oce::Matrix::at");
    return Base::coeff(Row, Col);
  }
  double &at(Eigen::Index Row, Eigen::Index Col) {
    checkIndex(Row, Col, "oce::Matrix::at");
    return Base::coeffRef(Row, Col);
  }
  void multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                Eigen::Ref<Eigen::VectorXd> Y) const final;
  Eigen::MatrixXd toDense() const final { return base(); }
  Eigen::SparseMatrix<double> toSparse() const final {
    return base().sparseView();
  }

  /// The Eigen matrix itself.
  const Base &base() const { return *this; }
  Base &base() { return *this; }

  /// Row I as Eigen's block (no copy; writable); I is checked.
  auto row(Eigen::Index I) {
    checkRow(I);
    return Base::row(I);
  }
  auto row(Eigen::Index I) const {
    checkRow(I);
    return Base::row(I);
  }
  /// Column J as Eigen's block (no copy; writable); J is checked.
  auto col(Eigen::Index J) {
    checkCol(J);
    return Base::col(J);
  }
  auto col(Eigen::Index J) const {
    checkCol(J);
    return Base::col(J);
  }

  /// The inverse: an oce::Error if not square, SingularSystemError (with
  /// the condition estimate) if singular to working precision. Hides
  /// Eigen's inverse(), which returns Inf or noise for those.
  Matrix inverse() const { return detail::inverse(*this); }
  /// The classical adjoint adj(A) (see the header comment).
  Matrix adjugate() const { return detail::adjugate(*this); }

private:
  template <typename Derived>
  static const Derived &checked(const Eigen::EigenBase<Derived> &E) {
    detail::checkExpression(E, "oce::Matrix");
    return E.derived();
  }
  template <typename Derived>
  void sameShape(const Derived &E, const char *Who) const {
    if (E.rows() != rows() || E.cols() != cols())
      detail::shapeMismatch(Who, "an elementwise operation (+, -, ...)", rows(),
                            cols(), E.rows(), E.cols());
  }
  void checkRow(Eigen::Index I) const {
    if (I < 0 || I >= rows())
      detail::rowOutside("oce::Matrix::row", I, rows());
  }
  void checkCol(Eigen::Index J) const {
    if (J < 0 || J >= cols())
      detail::colOutside("oce::Matrix::col", J, cols());
  }
};

/// The checked inverse of any square Eigen expression.
template <typename Derived>
Matrix inverse(const Eigen::MatrixBase<Derived> &A) {
  detail::checkExpression(A, "oce::inverse");
  return detail::inverse(A.eval());
}
inline Matrix inverse(const Matrix &A) { return A.inverse(); }
/// The inverse of any GenericMatrix, dense (the inverse of a sparse or
/// banded matrix is in general full); a banded one is inverted through its
/// band LU, a triangular one by substitution.
Matrix inverse(const GenericMatrix &A);

/// The adjugate of any square Eigen expression.
template <typename Derived>
Matrix adjugate(const Eigen::MatrixBase<Derived> &A) {
  detail::checkExpression(A, "oce::adjugate");
  return detail::adjugate(A.eval());
}
inline Matrix adjugate(const Matrix &A) { return A.adjugate(); }
Matrix adjugate(const GenericMatrix &A);

} // namespace oce

#endif // OCE_STRUCTURING_MATRIX_H
