//===- oce/structuring/SparseMatrix.h - Sparse matrix -----------*- C++ -*-===//
//
// Layer 5 (thesis §7.2.2): `SparseMatrix sm(n, m)`, "a general sparse
// matrix ... with the same interface as other matrices". It is an
// Eigen::SparseMatrix<double> (compressed columns; Eigen's sums, products
// with vectors and with dense or sparse matrices, transpose(), col() and
// the rest, all lazy where Eigen's are) and a GenericMatrix. Added: storing
// an expression checks its operand sizes, sm(i, j) and at() check their
// indices (sm(i, j) = v inserts, as Eigen's coeffRef does), fromTriplets()
// checks each triplet's position, and row()/col() their index; a bad one is
// an oce::Error. solve_linear_system picks a sparse LU (or QR) for it.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_SPARSEMATRIX_H
#define OCE_STRUCTURING_SPARSEMATRIX_H

#include "oce/structuring/ExpressionCheck.h"
#include "oce/structuring/GenericMatrix.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <utility>
#include <vector>

namespace oce {

class SparseMatrix : public Eigen::SparseMatrix<double>, public GenericMatrix {
public:
  using Base = Eigen::SparseMatrix<double>;
  using Triplet = Eigen::Triplet<double>;

  SparseMatrix() = default;
  /// An empty (all-zero) Rows x Cols matrix: the thesis's
  /// `SparseMatrix sm(n, m)`.
  SparseMatrix(Eigen::Index Rows, Eigen::Index Cols);
  /// From any Eigen sparse expression, after checking its operand sizes.
  template <typename Derived>
  SparseMatrix(const Eigen::SparseMatrixBase<Derived> &E) : Base(checked(E)) {}
  /// Takes over an Eigen sparse matrix's storage (no copy).
  SparseMatrix(Base &&S) : Base(std::move(S)) {}

  SparseMatrix(const SparseMatrix &) = default;
  SparseMatrix(SparseMatrix &&) = default;
  SparseMatrix &operator=(const SparseMatrix &) = default;
  SparseMatrix &operator=(SparseMatrix &&) = default;

  template <typename Derived>
  SparseMatrix &operator=(const Eigen::SparseMatrixBase<Derived> &E) {
    Base::operator=(checked(E));
    return *this;
  }

  /// The non-zeros of a dense matrix (exact zeros left out).
  static SparseMatrix fromDense(const Eigen::MatrixXd &A);
  /// Rows x Cols from (row, column, value) triplets, duplicates summed; a
  /// triplet outside the matrix is an oce::Error.
  static SparseMatrix fromTriplets(Eigen::Index Rows, Eigen::Index Cols,
                                   const std::vector<Triplet> &Triplets);

  // Eigen's products, not GenericMatrix's.
  using Base::operator*;

  /// The coefficient (zero if not stored), bounds-checked.
  double operator()(Eigen::Index Row, Eigen::Index Col) const {
    return at(Row, Col);
  }
  /// A reference to the coefficient, inserted if not stored (Eigen's
  /// coeffRef), bounds-checked.
  double &operator()(Eigen::Index Row, Eigen::Index Col) {
    checkIndex(Row, Col, "oce::SparseMatrix");
    return Base::coeffRef(Row, Col);
  }

  // GenericMatrix.
  MatrixKind kind() const final { return MatrixKind::Sparse; }
  Eigen::Index rows() const final { return Base::rows(); }
  Eigen::Index cols() const final { return Base::cols(); }
  double at(Eigen::Index Row, Eigen::Index Col) const final {
    checkIndex(Row, Col, "oce::SparseMatrix::at");
    return Base::coeff(Row, Col);
  }
  void multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                Eigen::Ref<Eigen::VectorXd> Y) const final;
  Eigen::MatrixXd toDense() const final { return Eigen::MatrixXd(base()); }
  Eigen::SparseMatrix<double> toSparse() const final { return base(); }

  /// The Eigen sparse matrix itself.
  const Base &base() const { return *this; }
  Base &base() { return *this; }

  /// Row I as Eigen's sparse block (read through; in a column-major matrix
  /// a row is not contiguous); I is checked.
  auto row(Eigen::Index I) const {
    if (I < 0 || I >= rows())
      detail::rowOutside("oce::SparseMatrix::row", I, rows());
    return Base::row(I);
  }
  /// Column J as Eigen's sparse block (no copy); J is checked.
  auto col(Eigen::Index J) const {
    if (J < 0 || J >= cols())
      detail::colOutside("oce::SparseMatrix::col", J, cols());
    return Base::col(J);
  }
  auto col(Eigen::Index J) {
    if (J < 0 || J >= cols())
      detail::colOutside("oce::SparseMatrix::col", J, cols());
    return Base::col(J);
  }

private:
  template <typename Derived>
  static const Derived &checked(const Eigen::SparseMatrixBase<Derived> &E) {
    detail::checkExpression(E, "oce::SparseMatrix");
    return E.derived();
  }
};

} // namespace oce

#endif // OCE_STRUCTURING_SPARSEMATRIX_H
