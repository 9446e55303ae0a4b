//===- LinearSystem.cpp - solve_linear_system -----------------------------===//

#include "oce/generic/LinearSystem.h"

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

std::string shape(Eigen::Index Rows, Eigen::Index Cols) {
  return std::to_string(Rows) + "x" + std::to_string(Cols);
}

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
    isTriangular(A, Upper);
    double MaxDiag = A.diagonal().cwiseAbs().maxCoeff();
    double MinDiag = A.diagonal().cwiseAbs().minCoeff();
    // For a triangular matrix, max|d| / min|d| bounds the condition from
    // below: a cheap estimate, and zero on the diagonal is singular.
    R.ConditionEstimate = MinDiag > 0 ? MaxDiag / MinDiag
                                      : std::numeric_limits<double>::infinity();
    if (!(MinDiag > static_cast<double>(N) * Eps * MaxDiag))
      singular(Method, R.ConditionEstimate, "a zero on the diagonal");
    if (Upper)
      x = A.triangularView<Eigen::Upper>().solve(b);
    else
      x = A.triangularView<Eigen::Lower>().solve(b);
    break;
  }
  case LinearMethod::QR: {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> F(A);
    R.Rank = F.rank();
    R.LeastSquares = A.rows() != A.cols();
    if (R.Rank < A.cols())
      singular(Method, NaN,
               "rank " + std::to_string(R.Rank) + " of " +
                   std::to_string(A.cols()) + " columns");
    R.ConditionEstimate = NaN;
    x = F.solve(b);
    break;
  }
  case LinearMethod::LeastSquares: {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> F(A);
    R.Rank = F.rank();
    R.LeastSquares = true;
    R.ConditionEstimate = NaN;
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
  R.ConditionEstimate = NaN; // no cheap estimate for sparse factorizations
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
    if (R.Rank < A.cols())
      singular(Method, NaN,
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

} // namespace oce
