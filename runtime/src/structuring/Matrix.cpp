//===- Matrix.cpp - GenericMatrix, Matrix, inverse and adjugate -----------===//

#include "oce/structuring/Matrix.h"

#include "core/Describe.h"

#include "oce/core/Error.h"
#include "oce/structuring/BandMatrix.h"
#include "oce/structuring/TriangularMatrix.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace oce {

namespace {

using detail::shape;

void checkSquareFinite(const Eigen::MatrixXd &A, const char *Who) {
  if (A.rows() != A.cols())
    throw Error(std::string(Who) + ": needs a square matrix, not " +
                shape(A.rows(), A.cols()));
  if (!A.allFinite())
    throw Error(std::string(Who) + ": the matrix holds NaN or Inf");
}

/// The determinant of a matrix of order 0 to 3 by its closed form (exact
/// for small integers).
double smallDeterminant(const Eigen::MatrixXd &M) {
  switch (M.rows()) {
  case 0:
    return 1.0;
  case 1:
    return M(0, 0);
  case 2:
    return M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  default:
    return M(0, 0) * (M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1)) -
           M(0, 1) * (M(1, 0) * M(2, 2) - M(1, 2) * M(2, 0)) +
           M(0, 2) * (M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0));
  }
}

/// A without row I and column J.
Eigen::MatrixXd minorOf(const Eigen::MatrixXd &A, Eigen::Index I,
                        Eigen::Index J) {
  const Eigen::Index N = A.rows();
  Eigen::MatrixXd M(N - 1, N - 1);
  for (Eigen::Index R = 0, MR = 0; R < N; ++R) {
    if (R == I)
      continue;
    for (Eigen::Index C = 0, MC = 0; C < N; ++C) {
      if (C == J)
        continue;
      M(MR, MC++) = A(R, C);
    }
    ++MR;
  }
  return M;
}

} // namespace

// -- GenericMatrix ----------------------------------------------------------

const char *kindName(MatrixKind K) {
  switch (K) {
  case MatrixKind::Dense:
    return "Dense";
  case MatrixKind::Sparse:
    return "Sparse";
  case MatrixKind::Banded:
    return "Banded";
  case MatrixKind::Triangular:
    return "Triangular";
  }
  return "unknown";
}

Eigen::VectorXd GenericMatrix::operator*(const Eigen::VectorXd &X) const {
  Eigen::VectorXd Y(rows());
  multiply(X, Y);
  return Y;
}

Eigen::SparseMatrix<double> GenericMatrix::toSparse() const {
  return toDense().sparseView();
}

void GenericMatrix::checkIndex(Eigen::Index Row, Eigen::Index Col,
                               const char *Who) const {
  if (Row < 0 || Row >= rows() || Col < 0 || Col >= cols())
    throw Error(std::string(Who) + ": index (" + std::to_string(Row) + ", " +
                std::to_string(Col) + ") is outside a " +
                shape(rows(), cols()) + " matrix");
}

void GenericMatrix::checkMultiply(Eigen::Index XSize, Eigen::Index YSize,
                                  const char *Who) const {
  if (XSize != cols() || YSize != rows())
    throw Error(std::string(Who) + ": a " + shape(rows(), cols()) +
                " matrix maps " + std::to_string(cols()) + " components to " +
                std::to_string(rows()) + ", not " + std::to_string(XSize) +
                " to " + std::to_string(YSize));
}

namespace detail {

void rowOutside(const char *Who, Eigen::Index Row, Eigen::Index Rows) {
  throw Error(std::string(Who) + ": row " + std::to_string(Row) +
              " is outside a matrix of " + std::to_string(Rows) + " rows");
}

void colOutside(const char *Who, Eigen::Index Col, Eigen::Index Cols) {
  throw Error(std::string(Who) + ": column " + std::to_string(Col) +
              " is outside a matrix of " + std::to_string(Cols) + " columns");
}

Eigen::MatrixXd inverse(const Eigen::MatrixXd &A) {
  checkSquareFinite(A, "oce::inverse");
  const Eigen::Index N = A.rows();
  if (N == 0)
    return A;
  Eigen::PartialPivLU<Eigen::MatrixXd> F(A);
  double RCond = F.rcond();
  // The same rule as solve_linear_system's LU: below n eps, noise.
  if (!(RCond >
        static_cast<double>(N) * std::numeric_limits<double>::epsilon())) {
    double Condition =
        RCond > 0 ? 1.0 / RCond : std::numeric_limits<double>::infinity();
    std::ostringstream S;
    S << "oce::inverse: the " << shape(N, N)
      << " matrix is singular to working precision (condition estimate ";
    if (std::isfinite(Condition))
      S << Condition;
    else
      S << "infinite";
    S << "); its adjugate exists: oce::adjugate";
    throw SingularSystemError(S.str(), Condition);
  }
  return F.inverse();
}

Eigen::MatrixXd adjugate(const Eigen::MatrixXd &A) {
  checkSquareFinite(A, "oce::adjugate");
  const Eigen::Index N = A.rows();
  if (N == 0)
    return A;
  if (N == 1)
    return Eigen::MatrixXd::Ones(1, 1);
  Eigen::MatrixXd Adj(N, N);
  if (N <= 4) {
    // adj(A)(j, i) = (-1)^(i+j) det(A without row i and column j): exact
    // cofactors, whatever the rank.
    for (Eigen::Index I = 0; I < N; ++I)
      for (Eigen::Index J = 0; J < N; ++J) {
        double Cofactor = smallDeterminant(minorOf(A, I, J));
        Adj(J, I) = (I + J) % 2 == 0 ? Cofactor : -Cofactor;
      }
    return Adj;
  }
  // A = U S V^T gives adj(A) = adj(V^T) adj(S) adj(U)
  //                         = det(U) det(V) V adj(S) U^T,
  // adj(S) = diag(prod over j != i of s_j): no division, so it holds for a
  // singular A too (rank n-1: one non-zero term; lower: zero).
  Eigen::JacobiSVD<Eigen::MatrixXd> Svd(A, Eigen::ComputeFullU |
                                               Eigen::ComputeFullV);
  const Eigen::VectorXd &S = Svd.singularValues();
  Eigen::VectorXd Before(N), After(N); // products of S before and after i
  Before(0) = 1.0;
  for (Eigen::Index I = 1; I < N; ++I)
    Before(I) = Before(I - 1) * S(I - 1);
  After(N - 1) = 1.0;
  for (Eigen::Index I = N - 1; I > 0; --I)
    After(I - 1) = After(I) * S(I);
  Eigen::VectorXd AdjS = Before.cwiseProduct(After);
  double Sign =
      (Svd.matrixU().determinant() > 0) == (Svd.matrixV().determinant() > 0)
          ? 1.0
          : -1.0;
  Adj.noalias() =
      Sign * Svd.matrixV() * AdjS.asDiagonal() * Svd.matrixU().transpose();
  return Adj;
}

} // namespace detail

// -- Matrix -----------------------------------------------------------------

Matrix::Matrix(Eigen::Index Rows, Eigen::Index Cols) {
  if (Rows < 0 || Cols < 0)
    throw Error("oce::Matrix: negative size " + shape(Rows, Cols));
  Base::setZero(Rows, Cols);
}

Matrix::Matrix(std::initializer_list<std::initializer_list<double>> Rows) {
  const Eigen::Index R = static_cast<Eigen::Index>(Rows.size());
  const Eigen::Index C =
      R == 0 ? 0 : static_cast<Eigen::Index>(Rows.begin()->size());
  Base::resize(R, C);
  Eigen::Index I = 0;
  for (const auto &Row : Rows) {
    if (static_cast<Eigen::Index>(Row.size()) != C)
      throw Error("oce::Matrix: row " + std::to_string(I) + " has " +
                  std::to_string(Row.size()) + " entries, row 0 has " +
                  std::to_string(C));
    Eigen::Index J = 0;
    for (double V : Row)
      Base::coeffRef(I, J++) = V;
    ++I;
  }
}

void Matrix::multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                      Eigen::Ref<Eigen::VectorXd> Y) const {
  checkMultiply(X.size(), Y.size(), "oce::Matrix::multiply");
  Y.noalias() = base() * X;
}

// -- Any GenericMatrix ------------------------------------------------------

Matrix inverse(const GenericMatrix &A) {
  if (const auto *D = dynamic_cast<const Matrix *>(&A))
    return D->inverse();
  if (const auto *B = dynamic_cast<const BandMatrix *>(&A))
    return B->inverse();
  if (const auto *T = dynamic_cast<const TriangularMatrix *>(&A))
    return Matrix(T->inverse().dense());
  return Matrix(detail::inverse(A.toDense()));
}

Matrix adjugate(const GenericMatrix &A) {
  if (const auto *D = dynamic_cast<const Matrix *>(&A))
    return D->adjugate();
  if (const auto *T = dynamic_cast<const TriangularMatrix *>(&A))
    return Matrix(T->adjugate().dense());
  return Matrix(detail::adjugate(A.toDense()));
}

} // namespace oce
