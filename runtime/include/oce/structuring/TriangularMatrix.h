//===- oce/structuring/TriangularMatrix.h - Upper or lower ------*- C++ -*-===//
//
// Layer 5 (thesis §7.2.2): `TriangularMatrix tm(n, m, {UPPER|LOWER})`, the
// factors of LU and Cholesky decompositions and the systems solved by
// substitution. It wraps a dense Eigen matrix whose other triangle holds
// zeros, so the matrix itself is a plain dense matrix for anything Eigen
// does (dense(), row(), col(): no copies), and Eigen's triangular views
// (view<Eigen::Upper>()) give triangular products and substitution.
// Reading the other triangle gives 0; writing there is an oce::Error.
// solve_linear_system solves it by substitution, with LAPACK's dtrcon for
// the condition estimate.
//
// The thesis allows n x m (trapezoidal) shapes; so does this class, as
// Eigen's triangular views do. Solving, inverting and the determinant need
// a square one.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_TRIANGULARMATRIX_H
#define OCE_STRUCTURING_TRIANGULARMATRIX_H

#include "oce/core/Error.h"
#include "oce/structuring/ExpressionCheck.h"
#include "oce/structuring/GenericMatrix.h"
#include "oce/structuring/Matrix.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace oce {

/// Which triangle a TriangularMatrix keeps (the diagonal is in both).
enum class Triangle { Upper, Lower };
/// The thesis's flags: TriangularMatrix tm(n, m, UPPER).
inline constexpr Triangle UPPER = Triangle::Upper;
inline constexpr Triangle LOWER = Triangle::Lower;

/// "upper" or "lower".
const char *triangleName(Triangle T);

class TriangularMatrix : public GenericMatrix {
public:
  /// An empty (0 x 0) upper triangular matrix.
  TriangularMatrix() = default;
  /// Rows x Cols zeros keeping Part: the thesis's form.
  TriangularMatrix(Eigen::Index Rows, Eigen::Index Cols, Triangle Part);
  /// N x N zeros keeping Part.
  TriangularMatrix(Eigen::Index N, Triangle Part)
      : TriangularMatrix(N, N, Part) {}
  /// The Part triangle of A (the other one is ignored, as by Eigen's
  /// triangularView).
  template <typename Derived>
  TriangularMatrix(const Eigen::MatrixBase<Derived> &A, Triangle Part)
      : Part(Part) {
    detail::checkExpression(A, "oce::TriangularMatrix");
    assign(A.eval());
  }

  Triangle part() const { return Part; }
  bool isUpper() const { return Part == Triangle::Upper; }
  /// (Row, Col) is inside the matrix and the kept triangle.
  bool inTriangle(Eigen::Index Row, Eigen::Index Col) const {
    return Row >= 0 && Col >= 0 && Row < M.rows() && Col < M.cols() &&
           (isUpper() ? Row <= Col : Row >= Col);
  }

  /// A(Row, Col); 0 in the other triangle; bounds-checked.
  double operator()(Eigen::Index Row, Eigen::Index Col) const {
    return at(Row, Col);
  }
  /// A(Row, Col) to read or write: it reads 0 in the other triangle;
  /// writing there is an oce::Error, and so is any index outside the matrix.
  CoefficientRef operator()(Eigen::Index Row, Eigen::Index Col);
  /// A reference to the stored A(Row, Col); in the other triangle an
  /// oce::Error.
  double &coeffRef(Eigen::Index Row, Eigen::Index Col) {
    return (*this)(Row, Col).ref();
  }

  /// The matrix as a dense Eigen matrix, zeros in the other triangle (no
  /// copy).
  const Eigen::MatrixXd &dense() const { return M; }
  /// Eigen's triangular view (Mode Eigen::Upper, Eigen::UnitLower, ...) for
  /// triangular products and solves; a Mode of the other triangle is an
  /// oce::Error.
  template <unsigned int Mode> auto view() const {
    checkMode((Mode & Eigen::Upper) != 0, (Mode & Eigen::Lower) != 0);
    return M.template triangularView<Mode>();
  }

  /// Row I and column J as Eigen blocks of dense() (no copies); checked.
  auto row(Eigen::Index I) const {
    if (I < 0 || I >= M.rows())
      detail::rowOutside("oce::TriangularMatrix::row", I, M.rows());
    return M.row(I);
  }
  auto col(Eigen::Index J) const {
    if (J < 0 || J >= M.cols())
      detail::colOutside("oce::TriangularMatrix::col", J, M.cols());
    return M.col(J);
  }

  // GenericMatrix.
  MatrixKind kind() const final { return MatrixKind::Triangular; }
  Eigen::Index rows() const final { return M.rows(); }
  Eigen::Index cols() const final { return M.cols(); }
  double at(Eigen::Index Row, Eigen::Index Col) const final {
    checkIndex(Row, Col, "oce::TriangularMatrix::at");
    return M(Row, Col);
  }
  void multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                Eigen::Ref<Eigen::VectorXd> Y) const final;
  Eigen::MatrixXd toDense() const final { return M; }
  Eigen::SparseMatrix<double> toSparse() const final { return M.sparseView(); }

  // Arithmetic: a triangle stays a triangle of the same part (two
  // different parts are an oce::Error: use dense()).
  TriangularMatrix operator+(const TriangularMatrix &B) const;
  TriangularMatrix operator-(const TriangularMatrix &B) const;
  TriangularMatrix operator-() const;
  TriangularMatrix &operator*=(double S) {
    M *= S;
    return *this;
  }
  friend TriangularMatrix operator*(double S, TriangularMatrix A) {
    return A *= S;
  }
  friend TriangularMatrix operator*(TriangularMatrix A, double S) {
    return A *= S;
  }
  /// The product of two triangles of the same part is one.
  TriangularMatrix operator*(const TriangularMatrix &B) const;
  using GenericMatrix::operator*;
  /// A X by Eigen's triangular product (half the work of a dense one).
  template <typename Derived>
  Eigen::MatrixXd operator*(const Eigen::MatrixBase<Derived> &X) const {
    detail::checkExpression(X, "oce::TriangularMatrix *");
    return multiplyDense(X.eval());
  }

  /// The transpose: the other part.
  TriangularMatrix transpose() const;
  /// The inverse, triangular of the same part, by substitution; an
  /// oce::Error if not square, SingularSystemError if singular to working
  /// precision (dtrcon's estimate).
  TriangularMatrix inverse() const;
  /// The adjugate, triangular of the same part (see Matrix.h).
  TriangularMatrix adjugate() const;
  /// The product of the diagonal (square only).
  double determinant() const;
  /// dtrcon's 1-norm reciprocal condition number (square only).
  double rcond() const;

private:
  void assign(const Eigen::MatrixXd &A);
  void checkMode(bool Upper, bool Lower) const;
  void checkSamePart(const TriangularMatrix &B, const char *Who) const;
  Eigen::MatrixXd multiplyDense(const Eigen::MatrixXd &X) const;

  Eigen::MatrixXd M; ///< zeros in the other triangle
  Triangle Part = Triangle::Upper;
};

} // namespace oce

#endif // OCE_STRUCTURING_TRIANGULARMATRIX_H
