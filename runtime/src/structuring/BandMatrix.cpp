//===- BandMatrix.cpp - A banded matrix in LAPACK storage -----------------===//
//
// Column j of the band holds rows max(0, j - upper) .. min(rows - 1,
// j + lower); every loop below runs over exactly those, so the corners of
// the storage that fall outside the matrix stay zero and are never read as
// coefficients.
//
//===----------------------------------------------------------------------===//

#include "oce/structuring/BandMatrix.h"

#include "core/Describe.h"

#include "oce/core/Error.h"
#include "oce/numerical/Lapack.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace oce {

namespace {

using detail::shape;

/// The largest bandwidths a Rows x Cols matrix can have.
Eigen::Index clampLower(Eigen::Index Lower, Eigen::Index Rows) {
  return std::min(Lower, std::max<Eigen::Index>(Rows - 1, 0));
}
Eigen::Index clampUpper(Eigen::Index Upper, Eigen::Index Cols) {
  return std::min(Upper, std::max<Eigen::Index>(Cols - 1, 0));
}

} // namespace

BandMatrix::BandMatrix(Eigen::Index Rows, Eigen::Index Cols, Eigen::Index Lower,
                       Eigen::Index Upper)
    : NRows(Rows), NCols(Cols) {
  if (Rows < 0 || Cols < 0)
    throw Error("oce::BandMatrix: negative size " + shape(Rows, Cols));
  if (Lower < 0 || Upper < 0)
    throw Error("oce::BandMatrix: negative bandwidth (lower " +
                std::to_string(Lower) + ", upper " + std::to_string(Upper) +
                ")");
  this->Lower = clampLower(Lower, Rows);
  this->Upper = clampUpper(Upper, Cols);
  Band.setZero(this->Lower + this->Upper + 1, Cols);
}

BandMatrix BandMatrix::fromDense(const Eigen::MatrixXd &A, Eigen::Index Lower,
                                 Eigen::Index Upper) {
  BandMatrix B(A.rows(), A.cols(), Lower, Upper);
  for (Eigen::Index J = 0; J < A.cols(); ++J)
    for (Eigen::Index I = 0; I < A.rows(); ++I) {
      if (B.inBand(I, J))
        B.Band(B.Upper + I - J, J) = A(I, J);
      else if (A(I, J) != 0.0)
        throw Error("oce::BandMatrix::fromDense: A(" + std::to_string(I) +
                    ", " + std::to_string(J) +
                    ") = " + std::to_string(A(I, J)) +
                    " is outside the band (lower " + std::to_string(Lower) +
                    ", upper " + std::to_string(Upper) + ")");
    }
  return B;
}

BandMatrix BandMatrix::fromDense(const Eigen::MatrixXd &A) {
  Eigen::Index Lower = 0, Upper = 0;
  for (Eigen::Index J = 0; J < A.cols(); ++J)
    for (Eigen::Index I = 0; I < A.rows(); ++I)
      if (A(I, J) != 0.0) {
        Lower = std::max(Lower, I - J);
        Upper = std::max(Upper, J - I);
      }
  return fromDense(A, Lower, Upper);
}

BandMatrix BandMatrix::fromSparse(const Eigen::SparseMatrix<double> &A) {
  Eigen::Index Lower = 0, Upper = 0;
  for (Eigen::Index J = 0; J < A.outerSize(); ++J)
    for (Eigen::SparseMatrix<double>::InnerIterator It(A, J); It; ++It)
      if (It.value() != 0.0) {
        Lower = std::max(Lower, It.row() - It.col());
        Upper = std::max(Upper, It.col() - It.row());
      }
  BandMatrix B(A.rows(), A.cols(), Lower, Upper);
  for (Eigen::Index J = 0; J < A.outerSize(); ++J)
    for (Eigen::SparseMatrix<double>::InnerIterator It(A, J); It; ++It)
      if (It.value() != 0.0)
        B.Band(B.Upper + It.row() - It.col(), It.col()) += It.value();
  return B;
}

BandMatrix BandMatrix::fromGeneric(const GenericMatrix &A) {
  if (const auto *B = dynamic_cast<const BandMatrix *>(&A))
    return *B;
  if (A.kind() == MatrixKind::Sparse)
    return fromSparse(A.toSparse());
  return fromDense(A.toDense());
}

CoefficientRef BandMatrix::operator()(Eigen::Index Row, Eigen::Index Col) {
  checkIndex(Row, Col, "oce::BandMatrix");
  auto Refuse = [](const void *Owner, Eigen::Index R, Eigen::Index C) {
    const auto *B = static_cast<const BandMatrix *>(Owner);
    throw Error("oce::BandMatrix: (" + std::to_string(R) + ", " +
                std::to_string(C) + ") is outside the band (lower " +
                std::to_string(B->Lower) + ", upper " +
                std::to_string(B->Upper) +
                "): it is zero and cannot be written");
  };
  return CoefficientRef(inBand(Row, Col) ? &Band(Upper + Row - Col, Col)
                                         : nullptr,
                        this, Row, Col, Refuse);
}

double BandMatrix::at(Eigen::Index Row, Eigen::Index Col) const {
  checkIndex(Row, Col, "oce::BandMatrix::at");
  return inBand(Row, Col) ? Band(Upper + Row - Col, Col) : 0.0;
}

void BandMatrix::diagonalRange(Eigen::Index K, Eigen::Index &Start,
                               Eigen::Index &Length) const {
  if (K < -Lower || K > Upper)
    throw Error("oce::BandMatrix::diagonal: diagonal " + std::to_string(K) +
                " is outside the band (" + std::to_string(-Lower) + " to " +
                std::to_string(Upper) + ")");
  Start = std::max<Eigen::Index>(0, K);
  Length = std::max<Eigen::Index>(0, std::min(NRows + K, NCols) - Start);
}

void BandMatrix::multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                          Eigen::Ref<Eigen::VectorXd> Y) const {
  checkMultiply(X.size(), Y.size(), "oce::BandMatrix::multiply");
  if (X.size() > 0 && X.data() == Y.data())
    throw Error("oce::BandMatrix::multiply: Y is X (they must not alias)");
  Y.setZero();
  for (Eigen::Index J = 0; J < NCols; ++J) {
    const double XJ = X(J);
    const Eigen::Index First = std::max<Eigen::Index>(0, J - Upper);
    const Eigen::Index Last = std::min(NRows - 1, J + Lower);
    for (Eigen::Index I = First; I <= Last; ++I)
      Y(I) += Band(Upper + I - J, J) * XJ;
  }
}

Eigen::MatrixXd BandMatrix::multiplyDense(const Eigen::MatrixXd &X) const {
  if (X.rows() != NCols)
    detail::shapeMismatch("oce::BandMatrix *", "a product", NRows, NCols,
                          X.rows(), X.cols());
  Eigen::MatrixXd Y(NRows, X.cols());
  for (Eigen::Index C = 0; C < X.cols(); ++C)
    multiply(X.col(C), Y.col(C));
  return Y;
}

Eigen::MatrixXd BandMatrix::toDense() const {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(NRows, NCols);
  for (Eigen::Index K = -Lower; K <= Upper; ++K) {
    Eigen::Index Start, Length;
    diagonalRange(K, Start, Length);
    if (Length > 0)
      A.diagonal(K) = diagonal(K);
  }
  return A;
}

Eigen::SparseMatrix<double> BandMatrix::toSparse() const {
  Eigen::SparseMatrix<double> S(NRows, NCols);
  S.reserve(Eigen::VectorXi::Constant(NCols, static_cast<int>(Band.rows())));
  for (Eigen::Index J = 0; J < NCols; ++J) {
    const Eigen::Index First = std::max<Eigen::Index>(0, J - Upper);
    const Eigen::Index Last = std::min(NRows - 1, J + Lower);
    for (Eigen::Index I = First; I <= Last; ++I)
      if (double V = Band(Upper + I - J, J); V != 0.0)
        S.insert(I, J) = V;
  }
  S.makeCompressed();
  return S;
}

BandMatrix BandMatrix::operator+(const BandMatrix &B) const {
  if (B.NRows != NRows || B.NCols != NCols)
    detail::shapeMismatch("oce::BandMatrix +", "a sum", NRows, NCols, B.NRows,
                          B.NCols);
  BandMatrix R(NRows, NCols, std::max(Lower, B.Lower),
               std::max(Upper, B.Upper));
  for (Eigen::Index K = -Lower; K <= Upper; ++K)
    R.diagonal(K) += diagonal(K);
  for (Eigen::Index K = -B.Lower; K <= B.Upper; ++K)
    R.diagonal(K) += B.diagonal(K);
  return R;
}

BandMatrix BandMatrix::operator-(const BandMatrix &B) const {
  if (B.NRows != NRows || B.NCols != NCols)
    detail::shapeMismatch("oce::BandMatrix -", "a difference", NRows, NCols,
                          B.NRows, B.NCols);
  return *this + (-B);
}

BandMatrix BandMatrix::operator-() const {
  BandMatrix R = *this;
  R.Band = -R.Band;
  return R;
}

BandMatrix BandMatrix::operator*(const BandMatrix &B) const {
  if (NCols != B.NRows)
    detail::shapeMismatch("oce::BandMatrix *", "a product", NRows, NCols,
                          B.NRows, B.NCols);
  BandMatrix R(NRows, B.NCols, Lower + B.Lower, Upper + B.Upper);
  // R(i, j) = sum over l of A(i, l) B(l, j), l running over B's column j
  // and i over A's column l.
  for (Eigen::Index J = 0; J < B.NCols; ++J) {
    const Eigen::Index LFirst = std::max<Eigen::Index>(0, J - B.Upper);
    const Eigen::Index LLast = std::min(B.NRows - 1, J + B.Lower);
    for (Eigen::Index L = LFirst; L <= LLast; ++L) {
      const double BLJ = B.Band(B.Upper + L - J, J);
      if (BLJ == 0.0)
        continue;
      const Eigen::Index IFirst = std::max<Eigen::Index>(0, L - Upper);
      const Eigen::Index ILast = std::min(NRows - 1, L + Lower);
      for (Eigen::Index I = IFirst; I <= ILast; ++I)
        R.Band(R.Upper + I - J, J) += Band(Upper + I - L, L) * BLJ;
    }
  }
  return R;
}

BandMatrix BandMatrix::transpose() const {
  BandMatrix T(NCols, NRows, Upper, Lower);
  for (Eigen::Index K = -Lower; K <= Upper; ++K)
    T.diagonal(-K) = diagonal(K);
  return T;
}

Matrix BandMatrix::inverse() const {
  if (NRows != NCols)
    throw Error("oce::BandMatrix::inverse: needs a square matrix, not " +
                shape(NRows, NCols));
  if (!Band.allFinite())
    throw Error("oce::BandMatrix::inverse: the matrix holds NaN or Inf");
  BandLU F(Band, Lower, Upper);
  const double Eps = std::numeric_limits<double>::epsilon();
  if (F.exactlySingular() || !(F.rcond() > static_cast<double>(NRows) * Eps)) {
    double Condition = F.rcond() > 0 ? 1.0 / F.rcond()
                                     : std::numeric_limits<double>::infinity();
    std::ostringstream S;
    S << "oce::BandMatrix::inverse: the matrix is singular to working "
         "precision (condition estimate ";
    if (std::isfinite(Condition))
      S << Condition;
    else
      S << "infinite";
    S << ")";
    throw SingularSystemError(S.str(), Condition);
  }
  Eigen::MatrixXd X = Eigen::MatrixXd::Identity(NRows, NRows);
  F.solveInPlace(X);
  return Matrix(std::move(X));
}

Matrix BandMatrix::adjugate() const { return oce::adjugate(toDense()); }

Eigen::VectorXd BandMatrix::row(Eigen::Index I) const {
  if (I < 0 || I >= NRows)
    detail::rowOutside("oce::BandMatrix::row", I, NRows);
  Eigen::VectorXd R = Eigen::VectorXd::Zero(NCols);
  const Eigen::Index First = std::max<Eigen::Index>(0, I - Lower);
  const Eigen::Index Last = std::min(NCols - 1, I + Upper);
  for (Eigen::Index J = First; J <= Last; ++J)
    R(J) = Band(Upper + I - J, J);
  return R;
}

Eigen::VectorXd BandMatrix::col(Eigen::Index J) const {
  if (J < 0 || J >= NCols)
    detail::colOutside("oce::BandMatrix::col", J, NCols);
  Eigen::VectorXd C = Eigen::VectorXd::Zero(NRows);
  const Eigen::Index First = std::max<Eigen::Index>(0, J - Upper);
  const Eigen::Index Last = std::min(NRows - 1, J + Lower);
  for (Eigen::Index I = First; I <= Last; ++I)
    C(I) = Band(Upper + I - J, J);
  return C;
}

} // namespace oce
