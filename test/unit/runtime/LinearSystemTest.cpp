//===- LinearSystemTest.cpp - solve_linear_system against known answers ---===//

#include "oce/generic/LinearSystem.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using oce::LinearMethod;

MatrixXd hilbert(int N) {
  MatrixXd H(N, N);
  for (int I = 0; I < N; ++I)
    for (int J = 0; J < N; ++J)
      H(I, J) = 1.0 / (I + J + 1);
  return H;
}

TEST(LinearSystem, SquareDenseDefaultsToLU) {
  MatrixXd A(3, 3);
  A << 4, -2, 1, -2, 4, -2, 1, -2, 4;
  VectorXd XTrue(3);
  XTrue << 1, -2, 3;
  VectorXd B = A * XTrue, X;
  oce::LinearSolveReport R = oce::solve_linear_system(A, X, B);
  EXPECT_EQ(R.Method, LinearMethod::LU);
  EXPECT_FALSE(R.LeastSquares);
  EXPECT_LT((X - XTrue).norm(), 1e-14);
  EXPECT_LT(R.ResidualNorm, 1e-13);
  EXPECT_GT(R.ConditionEstimate, 1.0);
  EXPECT_LT(R.ConditionEstimate, 10.0);
}

TEST(LinearSystem, EveryDenseMethodAgreesOnAWellPosedSystem) {
  MatrixXd A(3, 3);
  A << 4, 1, 0, 1, 3, 1, 0, 1, 2; // symmetric positive definite
  VectorXd B(3);
  B << 1, 2, 3;
  VectorXd Reference;
  oce::solve_linear_system(A, Reference, B, LinearMethod::FullPivLU);
  for (LinearMethod M : {LinearMethod::LU, LinearMethod::Cholesky,
                         LinearMethod::QR, LinearMethod::LeastSquares,
                         LinearMethod::SparseLU, LinearMethod::SparseQR}) {
    VectorXd X;
    oce::LinearSolveReport R = oce::solve_linear_system(A, X, B, M);
    EXPECT_EQ(R.Method, M);
    EXPECT_LT((X - Reference).norm(), 1e-12) << oce::methodName(M);
  }
}

TEST(LinearSystem, TriangularMatricesAreSolvedBySubstitution) {
  MatrixXd U(3, 3);
  U << 2, 1, 1, 0, 3, 1, 0, 0, 4;
  VectorXd B(3);
  B << 7, 10, 8;
  VectorXd X;
  oce::LinearSolveReport R = oce::solve_linear_system(U, X, B);
  EXPECT_EQ(R.Method, LinearMethod::Triangular);
  EXPECT_NEAR(X(2), 2.0, 1e-15);
  EXPECT_NEAR(X(1), 8.0 / 3.0, 1e-15);
  MatrixXd L = U.transpose();
  R = oce::solve_linear_system(L, X, B);
  EXPECT_EQ(R.Method, LinearMethod::Triangular);
  EXPECT_LT((L * X - B).norm(), 1e-14);
}

TEST(LinearSystem, NonSquareIsMinimumNormLeastSquares) {
  // Underdetermined: x + y = 2 has the minimum-norm answer (1, 1).
  MatrixXd A(1, 2);
  A << 1, 1;
  VectorXd B(1);
  B << 2;
  VectorXd X;
  oce::LinearSolveReport R = oce::solve_linear_system(A, X, B);
  EXPECT_EQ(R.Method, LinearMethod::LeastSquares);
  EXPECT_TRUE(R.LeastSquares);
  EXPECT_EQ(R.Rank, 1);
  EXPECT_NEAR(X(0), 1.0, 1e-15);
  EXPECT_NEAR(X(1), 1.0, 1e-15);

  // Overdetermined: the least-squares line through (0,1), (1,3), (2,4) is
  // y = 7/6 + 3/2 x.
  MatrixXd C(3, 2);
  C << 1, 0, 1, 1, 1, 2;
  VectorXd Y(3);
  Y << 1, 3, 4;
  R = oce::solve_linear_system(C, X, Y);
  EXPECT_NEAR(X(0), 7.0 / 6.0, 1e-14);
  EXPECT_NEAR(X(1), 1.5, 1e-14);
  EXPECT_NEAR(R.ResidualNorm, std::sqrt(1.0 / 6.0), 1e-14);
}

TEST(LinearSystem, RankDeficientLeastSquaresIsMinimumNorm) {
  MatrixXd A(3, 3); // rank 1
  A << 1, 2, 3, 2, 4, 6, 3, 6, 9;
  VectorXd B = A * VectorXd::Ones(3), X;
  oce::LinearSolveReport R =
      oce::solve_linear_system(A, X, B, LinearMethod::LeastSquares);
  EXPECT_EQ(R.Rank, 1);
  // The minimum-norm solution is along (1, 2, 3): (6/14) * (1, 2, 3).
  VectorXd Expected = VectorXd::LinSpaced(3, 1, 3) * (6.0 / 14.0);
  EXPECT_LT((X - Expected).norm(), 1e-13);
}

TEST(LinearSystem, SingularSystemsAreAClearErrorWithACondition) {
  MatrixXd A(3, 3);
  A << 1, 2, 3, 2, 4, 6, 1, 0, 1;
  VectorXd B = VectorXd::Ones(3), X;
  for (LinearMethod M :
       {LinearMethod::Automatic, LinearMethod::LU, LinearMethod::FullPivLU,
        LinearMethod::QR, LinearMethod::SparseLU}) {
    try {
      oce::solve_linear_system(A, X, B, M);
      FAIL() << "expected SingularSystemError from " << oce::methodName(M);
    } catch (const oce::SingularSystemError &E) {
      std::string What = E.what();
      EXPECT_NE(What.find("singular to working precision"), std::string::npos)
          << What;
      EXPECT_NE(What.find("LinearMethod::LeastSquares"), std::string::npos);
    }
  }
  // The Hilbert matrix of order 14 is singular in double precision.
  try {
    oce::solve_linear_system(hilbert(14), X, VectorXd::Ones(14));
    FAIL() << "expected SingularSystemError";
  } catch (const oce::SingularSystemError &E) {
    EXPECT_GT(E.conditionEstimate(), 1e16);
    EXPECT_NE(std::string(E.what()).find("condition estimate"),
              std::string::npos);
  }
  // A zero on a triangular diagonal.
  MatrixXd U = MatrixXd::Identity(3, 3);
  U(1, 1) = 0;
  U(0, 1) = 1;
  EXPECT_THROW(oce::solve_linear_system(U, X, B), oce::SingularSystemError);
}

TEST(LinearSystem, IllConditionedButSolvableIsSolved) {
  // Hilbert(8): condition ~1e10, still well within double precision.
  MatrixXd H = hilbert(8);
  VectorXd XTrue = VectorXd::Ones(8);
  VectorXd B = H * XTrue, X;
  oce::LinearSolveReport R = oce::solve_linear_system(H, X, B);
  EXPECT_GT(R.ConditionEstimate, 1e9);
  EXPECT_LT((X - XTrue).norm(), 1e-4);
}

TEST(LinearSystem, SparseDefaultsAndAgreesWithDense) {
  const int N = 50; // the tridiagonal -1 2 -1 system
  Eigen::SparseMatrix<double> S(N, N);
  for (int I = 0; I < N; ++I) {
    S.insert(I, I) = 2;
    if (I > 0)
      S.insert(I, I - 1) = -1;
    if (I + 1 < N)
      S.insert(I, I + 1) = -1;
  }
  VectorXd XTrue = VectorXd::LinSpaced(N, 0, 1), B = S * XTrue, X;
  oce::LinearSolveReport R = oce::solve_linear_system(S, X, B);
  EXPECT_EQ(R.Method, LinearMethod::SparseLU);
  EXPECT_LT((X - XTrue).norm(), 1e-10);
  VectorXd XDense;
  oce::solve_linear_system(S, XDense, B, LinearMethod::LU);
  EXPECT_LT((X - XDense).norm(), 1e-10);

  Eigen::SparseMatrix<double> Tall(3, 2);
  Tall.insert(0, 0) = 1;
  Tall.insert(1, 0) = 1;
  Tall.insert(1, 1) = 1;
  Tall.insert(2, 0) = 1;
  Tall.insert(2, 1) = 2;
  VectorXd Y(3);
  Y << 1, 3, 4;
  R = oce::solve_linear_system(Tall, X, Y);
  EXPECT_EQ(R.Method, LinearMethod::SparseQR);
  EXPECT_NEAR(X(0), 7.0 / 6.0, 1e-12);
  EXPECT_NEAR(X(1), 1.5, 1e-12);
}

TEST(LinearSystem, BadInputIsAnError) {
  MatrixXd A = MatrixXd::Identity(2, 2);
  VectorXd X, Wrong(3);
  EXPECT_THROW(oce::solve_linear_system(A, X, Wrong), oce::Error);
  VectorXd B(2);
  B << 1, std::nan("");
  EXPECT_THROW(oce::solve_linear_system(A, X, B), oce::Error);
  MatrixXd Tall(3, 2);
  Tall.setOnes();
  VectorXd B3 = VectorXd::Ones(3);
  EXPECT_THROW(oce::solve_linear_system(Tall, X, B3, LinearMethod::LU),
               oce::Error);
  MatrixXd NotSymmetric(2, 2);
  NotSymmetric << 1, 2, 3, 4;
  EXPECT_THROW(oce::solve_linear_system(NotSymmetric, X, B.setOnes(),
                                        LinearMethod::Cholesky),
               oce::Error);
}

} // namespace
