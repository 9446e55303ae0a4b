//===- TriangularMatrix.cpp - Upper or lower triangular -------------------===//

#include "oce/structuring/TriangularMatrix.h"

#include "core/Describe.h"

#include "oce/core/Error.h"
#include "oce/numerical/Lapack.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace oce {

namespace {
using detail::shape;
} // namespace

const char *triangleName(Triangle T) {
  return T == Triangle::Upper ? "upper" : "lower";
}

TriangularMatrix::TriangularMatrix(Eigen::Index Rows, Eigen::Index Cols,
                                   Triangle Part)
    : Part(Part) {
  if (Rows < 0 || Cols < 0)
    throw Error("oce::TriangularMatrix: negative size " + shape(Rows, Cols));
  M.setZero(Rows, Cols);
}

void TriangularMatrix::assign(const Eigen::MatrixXd &A) {
  M.setZero(A.rows(), A.cols());
  if (isUpper())
    M.triangularView<Eigen::Upper>() = A;
  else
    M.triangularView<Eigen::Lower>() = A;
}

CoefficientRef TriangularMatrix::operator()(Eigen::Index Row,
                                            Eigen::Index Col) {
  checkIndex(Row, Col, "oce::TriangularMatrix");
  auto Refuse = [](const void *Owner, Eigen::Index R, Eigen::Index C) {
    const auto *T = static_cast<const TriangularMatrix *>(Owner);
    throw Error("oce::TriangularMatrix: (" + std::to_string(R) + ", " +
                std::to_string(C) + ") is outside the " +
                triangleName(T->Part) +
                " triangle: it is zero and cannot be written");
  };
  return CoefficientRef(inTriangle(Row, Col) ? &M(Row, Col) : nullptr, this,
                        Row, Col, Refuse);
}

void TriangularMatrix::checkMode(bool Upper, bool Lower) const {
  if ((Upper && !isUpper()) || (Lower && isUpper()))
    throw Error(std::string("oce::TriangularMatrix::view: the matrix is ") +
                triangleName(Part) + " triangular; the view asks for the " +
                (Upper ? "upper" : "lower") + " triangle");
}

void TriangularMatrix::checkSamePart(const TriangularMatrix &B,
                                     const char *Who) const {
  if (B.Part != Part)
    throw Error(std::string(Who) + ": an " + triangleName(Part) + " and a " +
                triangleName(B.Part) +
                " triangular matrix give a full one: use dense()");
}

void TriangularMatrix::multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                                Eigen::Ref<Eigen::VectorXd> Y) const {
  checkMultiply(X.size(), Y.size(), "oce::TriangularMatrix::multiply");
  if (isUpper())
    Y.noalias() = M.triangularView<Eigen::Upper>() * X;
  else
    Y.noalias() = M.triangularView<Eigen::Lower>() * X;
}

Eigen::MatrixXd
TriangularMatrix::multiplyDense(const Eigen::MatrixXd &X) const {
  if (X.rows() != M.cols())
    detail::shapeMismatch("oce::TriangularMatrix *", "a product", M.rows(),
                          M.cols(), X.rows(), X.cols());
  Eigen::MatrixXd Y(M.rows(), X.cols());
  if (isUpper())
    Y.noalias() = M.triangularView<Eigen::Upper>() * X;
  else
    Y.noalias() = M.triangularView<Eigen::Lower>() * X;
  return Y;
}

TriangularMatrix TriangularMatrix::operator+(const TriangularMatrix &B) const {
  checkSamePart(B, "oce::TriangularMatrix +");
  if (B.rows() != rows() || B.cols() != cols())
    detail::shapeMismatch("oce::TriangularMatrix +", "a sum", rows(), cols(),
                          B.rows(), B.cols());
  TriangularMatrix R = *this;
  R.M += B.M;
  return R;
}

TriangularMatrix TriangularMatrix::operator-(const TriangularMatrix &B) const {
  checkSamePart(B, "oce::TriangularMatrix -");
  if (B.rows() != rows() || B.cols() != cols())
    detail::shapeMismatch("oce::TriangularMatrix -", "a difference", rows(),
                          cols(), B.rows(), B.cols());
  TriangularMatrix R = *this;
  R.M -= B.M;
  return R;
}

TriangularMatrix TriangularMatrix::operator-() const {
  TriangularMatrix R = *this;
  R.M = -R.M;
  return R;
}

TriangularMatrix TriangularMatrix::operator*(const TriangularMatrix &B) const {
  checkSamePart(B, "oce::TriangularMatrix *");
  // B's other triangle is zero, so a triangular times dense product is
  // exact; the result's other triangle is zero and is dropped by the
  // constructor.
  return TriangularMatrix(multiplyDense(B.M), Part);
}

TriangularMatrix TriangularMatrix::transpose() const {
  return TriangularMatrix(M.transpose(),
                          isUpper() ? Triangle::Lower : Triangle::Upper);
}

double TriangularMatrix::rcond() const {
  if (M.rows() != M.cols())
    throw Error("oce::TriangularMatrix::rcond: needs a square matrix, not " +
                shape(M.rows(), M.cols()));
  return triangularRcond(M, isUpper());
}

double TriangularMatrix::determinant() const {
  if (M.rows() != M.cols())
    throw Error(
        "oce::TriangularMatrix::determinant: needs a square matrix, not " +
        shape(M.rows(), M.cols()));
  return M.diagonal().prod();
}

TriangularMatrix TriangularMatrix::inverse() const {
  if (M.rows() != M.cols())
    throw Error("oce::TriangularMatrix::inverse: needs a square matrix, not " +
                shape(M.rows(), M.cols()));
  if (!M.allFinite())
    throw Error("oce::TriangularMatrix::inverse: the matrix holds NaN or Inf");
  const Eigen::Index N = M.rows();
  double RCond = rcond();
  if (!(RCond >
        static_cast<double>(N) * std::numeric_limits<double>::epsilon())) {
    double Condition =
        RCond > 0 ? 1.0 / RCond : std::numeric_limits<double>::infinity();
    std::ostringstream S;
    S << "oce::TriangularMatrix::inverse: the matrix is singular to working "
         "precision (condition estimate ";
    if (std::isfinite(Condition))
      S << Condition;
    else
      S << "infinite";
    S << ")";
    throw SingularSystemError(S.str(), Condition);
  }
  TriangularMatrix R(N, N, Part);
  R.M.setIdentity();
  if (isUpper())
    M.triangularView<Eigen::Upper>().solveInPlace(R.M);
  else
    M.triangularView<Eigen::Lower>().solveInPlace(R.M);
  return R;
}

TriangularMatrix TriangularMatrix::adjugate() const {
  if (M.rows() != M.cols())
    throw Error("oce::TriangularMatrix::adjugate: needs a square matrix, not " +
                shape(M.rows(), M.cols()));
  // The adjugate of a triangular matrix is triangular of the same part.
  return TriangularMatrix(detail::adjugate(M), Part);
}

} // namespace oce
