//===- LinearSystem.cpp - solve_linear_system -----------------------------===//

#include "oce/generic/LinearSystem.h"

#include "core/Describe.h"

#include "oce/numerical/Lapack.h"
#include "oce/structuring/BandMatrix.h"
#include "oce/structuring/Matrix.h"
#include "oce/structuring/SparseMatrix.h"
#include "oce/structuring/TriangularMatrix.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/OrderingMethods>
#include <Eigen/QR>
#include <Eigen/SparseLU>
#include <Eigen/SparseQR>

#include <cmath>
#include <limits>
#include <sstream>

namespace oce {

namespace {

constexpr double Eps = std::numeric_limits<double>::epsilon();
const double NaN = std::numeric_limits<double>::quiet_NaN();

using detail::shape;

void checkSizes(Eigen::Index Rows, Eigen::Index Cols, const Eigen::VectorXd &b,
                LinearMethod M, bool NeedsSquare) {
  if (b.size() != Rows)
    throw Error("solve_linear_system: b has " + std::to_string(b.size()) +
                " rows but A is " + shape(Rows, Cols));
  if (NeedsSquare && Rows != Cols)
    throw Error(std::string("solve_linear_system: ") + methodName(M) +
                " needs a square matrix, A is " + shape(Rows, Cols) +
                "; use LinearMethod::LeastSquares or SparseQR");
  if (Rows == 0 || Cols == 0)
    throw Error("solve_linear_system: A is empty (" + shape(Rows, Cols) + ")");
}

[[noreturn]] void singular(LinearMethod M, double Condition,
                           const std::string &Detail) {
  std::ostringstream S;
  S << "solve_linear_system: the matrix is singular to working precision ("
    << methodName(M) << ", condition estimate ";
  if (std::isfinite(Condition))
    S << Condition;
  else
    S << "infinite";
  S << ")";
  if (!Detail.empty())
    S << "; " << Detail;
  S << "; for a minimum-norm least-squares answer use "
       "LinearMethod::LeastSquares";
  throw SingularSystemError(S.str(), Condition);
}

/// The ratio of the largest to the smallest |R_ii| of a QR factorisation:
/// a lower bound of the 2-norm condition number, cheap and within a small
/// factor of it for column-pivoted QR (infinite for a zero on R's
/// diagonal).
double rDiagonalCondition(const Eigen::VectorXd &D) {
  if (D.size() == 0)
    return std::numeric_limits<double>::quiet_NaN();
  const double Min = D.cwiseAbs().minCoeff();
  return Min > 0 ? D.cwiseAbs().maxCoeff() / Min
                 : std::numeric_limits<double>::infinity();
}

/// rcond from an LU; below n * eps the solution is noise.
template <typename LU>
double checkedCondition(const LU &F, Eigen::Index N, LinearMethod M) {
  double RCond = F.rcond();
  double Condition =
      RCond > 0 ? 1.0 / RCond : std::numeric_limits<double>::infinity();
  if (!(RCond > static_cast<double>(N) * Eps))
    singular(M, Condition, "");
  return Condition;
}

bool isTriangular(const Eigen::MatrixXd &A, bool &Upper) {
  if (A.rows() != A.cols())
    return false;
  // Exactly zero on one side: a structural property, not a tolerance.
  bool IsUpper = true, IsLower = true;
  for (Eigen::Index J = 0; J < A.cols(); ++J)
    for (Eigen::Index I = 0; I < A.rows(); ++I) {
      if (I > J && A(I, J) != 0.0)
        IsUpper = false;
      if (I < J && A(I, J) != 0.0)
        IsLower = false;
    }
  Upper = IsUpper;
  return IsUpper || IsLower;
}

LinearSolveReport finish(LinearSolveReport R, const Eigen::MatrixXd &A,
                         const Eigen::VectorXd &x, const Eigen::VectorXd &b) {
  R.ResidualNorm = (A * x - b).norm();
  if (!x.allFinite())
    throw Error(std::string("solve_linear_system: ") + methodName(R.Method) +
                " produced a non-finite solution (A or b holds NaN or Inf?)");
  return R;
}

/// Substitution on the Upper or lower triangle of the square A, refused
/// when dtrcon's reciprocal condition is below n eps (as for LU).
LinearSolveReport solveTriangular(const Eigen::MatrixXd &A, bool Upper,
                                  Eigen::VectorXd &x,
                                  const Eigen::VectorXd &b) {
  const Eigen::Index N = A.rows();
  LinearSolveReport R;
  R.Method = LinearMethod::Triangular;
  R.Rank = N;
  double RCond = triangularRcond(A, Upper);
  R.ConditionEstimate =
      RCond > 0 ? 1.0 / RCond : std::numeric_limits<double>::infinity();
  if (!(RCond > static_cast<double>(N) * Eps))
    singular(R.Method, R.ConditionEstimate,
             (A.diagonal().array() == 0.0).any() ? "a zero on the diagonal"
                                                 : "");
  if (Upper)
    x = A.triangularView<Eigen::Upper>().solve(b);
  else
    x = A.triangularView<Eigen::Lower>().solve(b);
  return finish(R, A, x, b);
}

/// LAPACK's banded LU of a square band matrix.
LinearSolveReport solveBand(const BandMatrix &A, Eigen::VectorXd &x,
                            const Eigen::VectorXd &b) {
  const LinearMethod M = LinearMethod::Banded;
  checkSizes(A.rows(), A.cols(), b, M, true);
  if (!A.band().allFinite() || !b.allFinite())
    throw Error("solve_linear_system: A or b holds NaN or Inf");
  const Eigen::Index N = A.rows();
  BandLU F(A.band(), A.lowerBandwidth(), A.upperBandwidth());
  LinearSolveReport R;
  R.Method = M;
  R.Rank = N;
  if (F.exactlySingular())
    singular(M, std::numeric_limits<double>::infinity(),
             "U(" + std::to_string(F.zeroPivot()) + ", " +
                 std::to_string(F.zeroPivot()) + ") = 0 in the band LU");
  R.ConditionEstimate = 1.0 / F.rcond();
  if (!(F.rcond() > static_cast<double>(N) * Eps))
    singular(M, R.ConditionEstimate, "");
  x = b;
  F.solveInPlace(x);
  if (!x.allFinite())
    throw Error("solve_linear_system: Banded produced a non-finite solution");
  Eigen::VectorXd Ax(N);
  A.multiply(x, Ax);
  R.ResidualNorm = (Ax - b).norm();
  return R;
}

LinearSolveReport solveBandMatrix(const BandMatrix &A, Eigen::VectorXd &x,
                                  const Eigen::VectorXd &b,
                                  LinearMethod Method) {
  if (Method == LinearMethod::Automatic)
    Method =
        A.rows() == A.cols() ? LinearMethod::Banded : LinearMethod::SparseQR;
  switch (Method) {
  case LinearMethod::Banded:
    return solveBand(A, x, b);
  case LinearMethod::SparseLU:
  case LinearMethod::SparseQR:
    return solve_linear_system(A.toSparse(), x, b, Method);
  default:
    return solve_linear_system(A.toDense(), x, b, Method);
  }
}

LinearSolveReport solveTriangularMatrix(const TriangularMatrix &A,
                                        Eigen::VectorXd &x,
                                        const Eigen::VectorXd &b,
                                        LinearMethod Method) {
  if (Method == LinearMethod::Automatic)
    Method = A.rows() == A.cols() ? LinearMethod::Triangular
                                  : LinearMethod::LeastSquares;
  switch (Method) {
  case LinearMethod::Triangular:
    checkSizes(A.rows(), A.cols(), b, Method, true);
    if (!A.dense().allFinite() || !b.allFinite())
      throw Error("solve_linear_system: A or b holds NaN or Inf");
    return solveTriangular(A.dense(), A.isUpper(), x, b);
  case LinearMethod::Banded:
    return solveBand(BandMatrix::fromDense(A.dense()), x, b);
  case LinearMethod::SparseLU:
  case LinearMethod::SparseQR:
    return solve_linear_system(A.toSparse(), x, b, Method);
  default:
    return solve_linear_system(A.dense(), x, b, Method);
  }
}

} // namespace

const char *methodName(LinearMethod M) {
  switch (M) {
  case LinearMethod::Automatic:
    return "Automatic";
  case LinearMethod::LU:
    return "LU";
  case LinearMethod::FullPivLU:
    return "FullPivLU";
  case LinearMethod::Cholesky:
    return "Cholesky";
  case LinearMethod::QR:
    return "QR";
  case LinearMethod::LeastSquares:
    return "LeastSquares";
  case LinearMethod::Triangular:
    return "Triangular";
  case LinearMethod::SparseLU:
    return "SparseLU";
  case LinearMethod::SparseQR:
    return "SparseQR";
  case LinearMethod::Banded:
    return "Banded";
  }
  return "unknown";
}

LinearSolveReport solve_linear_system(const Eigen::MatrixXd &A,
                                      Eigen::VectorXd &x,
                                      const Eigen::VectorXd &b,
                                      LinearMethod Method) {
  if (!A.allFinite() || !b.allFinite())
    throw Error("solve_linear_system: A or b holds NaN or Inf");
  bool Upper = true;
  if (Method == LinearMethod::Automatic) {
    if (A.rows() != A.cols())
      Method = LinearMethod::LeastSquares;
    else if (isTriangular(A, Upper))
      Method = LinearMethod::Triangular;
    else
      Method = LinearMethod::LU;
  }
  if (Method == LinearMethod::SparseLU || Method == LinearMethod::SparseQR) {
    Eigen::SparseMatrix<double> S = A.sparseView();
    return solve_linear_system(S, x, b, Method);
  }
  if (Method == LinearMethod::Banded)
    return solveBand(BandMatrix::fromDense(A), x, b);
  bool NeedsSquare =
      Method != LinearMethod::LeastSquares && Method != LinearMethod::QR;
  checkSizes(A.rows(), A.cols(), b, Method, NeedsSquare);
  const Eigen::Index N = A.cols();
  LinearSolveReport R;
  R.Method = Method;
  R.Rank = N;
  switch (Method) {
  case LinearMethod::LU: {
    Eigen::PartialPivLU<Eigen::MatrixXd> F(A);
    R.ConditionEstimate = checkedCondition(F, N, Method);
    x = F.solve(b);
    break;
  }
  case LinearMethod::FullPivLU: {
    Eigen::FullPivLU<Eigen::MatrixXd> F(A);
    R.Rank = F.rank();
    // Full pivoting reveals the rank: use it, then the estimate.
    if (R.Rank < N)
      singular(Method, std::numeric_limits<double>::infinity(),
               "rank " + std::to_string(R.Rank) + " of " + std::to_string(N));
    R.ConditionEstimate = checkedCondition(F, N, Method);
    x = F.solve(b);
    break;
  }
  case LinearMethod::Cholesky: {
    if (!A.isApprox(A.transpose()))
      throw Error("solve_linear_system: Cholesky needs a symmetric matrix");
    Eigen::LDLT<Eigen::MatrixXd> F(A);
    if (F.info() != Eigen::Success)
      singular(Method, NaN, "the LDLT factorization failed");
    R.ConditionEstimate = checkedCondition(F, N, Method);
    x = F.solve(b);
    break;
  }
  case LinearMethod::Triangular: {
    if (!isTriangular(A, Upper))
      throw Error("solve_linear_system: Triangular needs a triangular "
                  "matrix, and A has non-zeros on both sides of the "
                  "diagonal; to use one triangle of it, build an "
                  "oce::TriangularMatrix(A, oce::UPPER or oce::LOWER)");
    return solveTriangular(A, Upper, x, b);
  }
  case LinearMethod::QR: {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> F(A);
    R.Rank = F.rank();
    R.LeastSquares = A.rows() != A.cols();
    R.ConditionEstimate = rDiagonalCondition(
        F.matrixR().diagonal().head(std::min(A.rows(), A.cols())));
    if (R.Rank < A.cols())
      singular(Method, R.ConditionEstimate,
               "rank " + std::to_string(R.Rank) + " of " +
                   std::to_string(A.cols()) + " columns");
    x = F.solve(b);
    break;
  }
  case LinearMethod::LeastSquares: {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> F(A);
    R.Rank = F.rank();
    R.LeastSquares = true;
    // Of the rank-r part that the minimum-norm answer uses.
    R.ConditionEstimate =
        rDiagonalCondition(F.matrixT().diagonal().head(R.Rank));
    x = F.solve(b);
    break;
  }
  default:
    throw Error(std::string("solve_linear_system: ") + methodName(Method) +
                " is not a dense method");
  }
  return finish(R, A, x, b);
}

LinearSolveReport solve_linear_system(const Eigen::SparseMatrix<double> &A,
                                      Eigen::VectorXd &x,
                                      const Eigen::VectorXd &b,
                                      LinearMethod Method) {
  if (Method == LinearMethod::Automatic)
    Method =
        A.rows() == A.cols() ? LinearMethod::SparseLU : LinearMethod::SparseQR;
  if (Method == LinearMethod::Banded)
    return solveBand(BandMatrix::fromSparse(A), x, b);
  if (Method != LinearMethod::SparseLU && Method != LinearMethod::SparseQR)
    return solve_linear_system(Eigen::MatrixXd(A), x, b, Method);
  checkSizes(A.rows(), A.cols(), b, Method, Method == LinearMethod::SparseLU);
  for (Eigen::Index K = 0; K < A.outerSize(); ++K)
    for (Eigen::SparseMatrix<double>::InnerIterator It(A, K); It; ++It)
      if (!std::isfinite(It.value()))
        throw Error("solve_linear_system: A holds NaN or Inf");
  if (!b.allFinite())
    throw Error("solve_linear_system: b holds NaN or Inf");
  LinearSolveReport R;
  R.Method = Method;
  // SparseQR: from R's diagonal below; SparseLU gives no cheap estimate.
  R.ConditionEstimate = NaN;
  Eigen::SparseMatrix<double> C = A;
  C.makeCompressed();
  if (Method == LinearMethod::SparseLU) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> F;
    F.analyzePattern(C);
    F.factorize(C);
    if (F.info() != Eigen::Success)
      singular(Method, NaN, F.lastErrorMessage());
    R.Rank = A.cols();
    x = F.solve(b);
  } else {
    Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> F;
    F.compute(C);
    if (F.info() != Eigen::Success)
      singular(Method, NaN, F.lastErrorMessage());
    R.Rank = F.rank();
    R.LeastSquares = true;
    const Eigen::VectorXd D = F.matrixR().diagonal();
    R.ConditionEstimate =
        rDiagonalCondition(D.head(std::min(D.size(), A.cols())));
    if (R.Rank < A.cols())
      singular(Method, R.ConditionEstimate,
               "rank " + std::to_string(R.Rank) + " of " +
                   std::to_string(A.cols()) +
                   " columns (a sparse QR answer is not minimum-norm)");
    x = F.solve(b);
  }
  if (!x.allFinite())
    singular(Method, NaN, "the solution is not finite");
  R.ResidualNorm = (A * x - b).norm();
  // A sparse LU of a numerically singular matrix can succeed with a huge x:
  // a residual far above the data's scale says so.
  if (Method == LinearMethod::SparseLU &&
      R.ResidualNorm > 1e-8 * (b.norm() + 1.0) * static_cast<double>(A.cols()))
    singular(Method, NaN,
             "the residual |Ax - b| is " + std::to_string(R.ResidualNorm));
  return R;
}

LinearSolveReport solve_linear_system(const GenericMatrix &A,
                                      Eigen::VectorXd &x,
                                      const Eigen::VectorXd &b,
                                      LinearMethod Method) {
  // The storage as it is: no copy for a Matrix or a SparseMatrix (they are
  // Eigen's), none for a band (LAPACK's storage).
  if (const auto *D = dynamic_cast<const Matrix *>(&A))
    return solve_linear_system(D->base(), x, b, Method);
  if (const auto *S = dynamic_cast<const SparseMatrix *>(&A))
    return solve_linear_system(S->base(), x, b, Method);
  if (const auto *B = dynamic_cast<const BandMatrix *>(&A))
    return solveBandMatrix(*B, x, b, Method);
  if (const auto *T = dynamic_cast<const TriangularMatrix *>(&A))
    return solveTriangularMatrix(*T, x, b, Method);
  // A GenericMatrix of someone else's: converted by what it says it is.
  switch (A.kind()) {
  case MatrixKind::Sparse:
    return solve_linear_system(A.toSparse(), x, b, Method);
  case MatrixKind::Banded:
    return solveBandMatrix(BandMatrix::fromGeneric(A), x, b, Method);
  case MatrixKind::Triangular:
  case MatrixKind::Dense:
    break;
  }
  return solve_linear_system(A.toDense(), x, b, Method);
}

} // namespace oce
