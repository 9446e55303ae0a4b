//===- LinearSystemTest.cpp - solve_linear_system against known answers ---===//

#include "oce/generic/LinearSystem.h"
#include "oce/structuring/BandMatrix.h"
#include "oce/structuring/Matrix.h"
#include "oce/structuring/SparseMatrix.h"
#include "oce/structuring/TriangularMatrix.h"
#include "oce/structuring/Vector.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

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

/// A random n x n band with Lower sub- and Upper super-diagonals, made
/// strictly diagonally dominant (so well conditioned) when Dominant.
oce::BandMatrix randomBand(int N, int Lower, int Upper, unsigned Seed,
                           bool Dominant = true) {
  std::mt19937 Gen(Seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  oce::BandMatrix A(N, N, Lower, Upper);
  for (int J = 0; J < N; ++J)
    for (int I = std::max(0, J - Upper); I <= std::min(N - 1, J + Lower); ++I)
      A(I, J) = U(Gen);
  if (Dominant)
    for (int I = 0; I < N; ++I)
      A(I, I) = (U(Gen) < 0 ? -1.0 : 1.0) * (Lower + Upper + 1.0 + U(Gen));
  return A;
}

/// The exact 1-norm condition number |A|_1 |A^-1|_1.
double condition1(const MatrixXd &A) {
  auto Norm1 = [](const MatrixXd &M) {
    return M.cwiseAbs().colwise().sum().maxCoeff();
  };
  return Norm1(A) * Norm1(A.inverse());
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

// -- The matrix family ------------------------------------------------------

TEST(LinearSystem, BandedAgreesWithDenseLU) {
  struct Case {
    int N, Lower, Upper;
  };
  int Cases = 0;
  for (Case C :
       {Case{1, 0, 0}, Case{2, 1, 1}, Case{5, 0, 0}, Case{5, 1, 1},
        Case{17, 2, 1}, Case{17, 0, 3}, Case{40, 5, 2}, Case{100, 1, 1},
        Case{100, 7, 7}, Case{333, 3, 10}, Case{12, 11, 11}}) {
    for (unsigned Seed = 1; Seed <= 3; ++Seed) {
      oce::BandMatrix A = randomBand(C.N, C.Lower, C.Upper, 1000 * C.N + Seed);
      MatrixXd D = A.toDense();
      VectorXd XTrue = VectorXd::LinSpaced(C.N, -1, 1);
      VectorXd B = D * XTrue, X, XDense;
      oce::LinearSolveReport R = oce::solve_linear_system(A, X, B);
      oce::LinearSolveReport RD = oce::solve_linear_system(D, XDense, B);
      ASSERT_EQ(R.Method, LinearMethod::Banded);
      ASSERT_EQ(RD.Method, C.Lower == 0 || C.Upper == 0
                               ? LinearMethod::Triangular
                               : LinearMethod::LU);
      EXPECT_LT((X - XDense).norm(), 1e-12 * XTrue.norm() * C.N)
          << C.N << " " << C.Lower << " " << C.Upper;
      EXPECT_LT(R.ResidualNorm, 1e-12 * B.norm());
      EXPECT_EQ(R.Rank, C.N);
      // The estimate of the 1-norm condition number is from below, usually
      // within a small factor.
      double Exact = condition1(D);
      EXPECT_LE(R.ConditionEstimate, Exact * (1 + 1e-10));
      EXPECT_GE(R.ConditionEstimate, Exact / 10);
      ++Cases;
    }
  }
  EXPECT_EQ(Cases, 33);
}

TEST(LinearSystem, SingularBandedSystemsAreAClearError) {
  // The -1 2 -1 matrix with Neumann ends (1 in the corners) is singular:
  // the ones vector is in its kernel. Elimination leaves a last pivot of
  // zero or of rounding size.
  const int N = 50;
  oce::BandMatrix A(N, N, 1);
  A.diagonal(0).setConstant(2.0);
  A.diagonal(1).setConstant(-1.0);
  A.diagonal(-1).setConstant(-1.0);
  A(0, 0) = 1.0;
  A(N - 1, N - 1) = 1.0;
  VectorXd B = VectorXd::Ones(N), X;
  try {
    oce::solve_linear_system(A, X, B);
    FAIL() << "expected SingularSystemError";
  } catch (const oce::SingularSystemError &E) {
    EXPECT_GT(E.conditionEstimate(), 1e15);
    std::string What = E.what();
    EXPECT_NE(What.find("singular to working precision (Banded"),
              std::string::npos)
        << What;
    EXPECT_NE(What.find("LinearMethod::LeastSquares"), std::string::npos);
  }
  // Exactly singular: a zero column.
  oce::BandMatrix Z = randomBand(10, 2, 2, 5);
  for (int I = 2; I <= 6; ++I)
    Z(I, 4) = 0.0;
  try {
    oce::solve_linear_system(Z, X, VectorXd::Ones(10));
    FAIL() << "expected SingularSystemError";
  } catch (const oce::SingularSystemError &E) {
    EXPECT_EQ(E.conditionEstimate(), std::numeric_limits<double>::infinity());
    EXPECT_NE(std::string(E.what()).find("infinite"), std::string::npos);
  }
  // Nearly singular (a tiny pivot, not zero): the estimate says so.
  oce::BandMatrix T(3, 3, 1);
  T.diagonal(0) << 1.0, 1e-18, 1.0;
  T.diagonal(1) << 0.5, 0.0;
  try {
    oce::solve_linear_system(T, X, VectorXd::Ones(3));
    FAIL() << "expected SingularSystemError";
  } catch (const oce::SingularSystemError &E) {
    EXPECT_TRUE(std::isfinite(E.conditionEstimate()));
    EXPECT_GT(E.conditionEstimate(), 1e17);
  }
}

TEST(LinearSystem, BandMatricesConvertOnRequest) {
  oce::BandMatrix A = randomBand(30, 2, 3, 77);
  MatrixXd D = A.toDense();
  VectorXd B = VectorXd::LinSpaced(30, 0, 3), Reference;
  oce::solve_linear_system(D, Reference, B, LinearMethod::FullPivLU);
  for (LinearMethod M :
       {LinearMethod::Banded, LinearMethod::LU, LinearMethod::FullPivLU,
        LinearMethod::QR, LinearMethod::LeastSquares, LinearMethod::SparseLU,
        LinearMethod::SparseQR}) {
    VectorXd X;
    oce::LinearSolveReport R = oce::solve_linear_system(A, X, B, M);
    EXPECT_EQ(R.Method, M);
    EXPECT_LT((X - Reference).norm(), 1e-11) << oce::methodName(M);
  }
  // Banded on a dense or a sparse matrix: the narrowest band is found.
  VectorXd X;
  oce::LinearSolveReport R =
      oce::solve_linear_system(D, X, B, LinearMethod::Banded);
  EXPECT_EQ(R.Method, LinearMethod::Banded);
  EXPECT_LT((X - Reference).norm(), 1e-11);
  Eigen::SparseMatrix<double> S = D.sparseView();
  R = oce::solve_linear_system(S, X, B, LinearMethod::Banded);
  EXPECT_EQ(R.Method, LinearMethod::Banded);
  EXPECT_LT((X - Reference).norm(), 1e-11);
  // A full dense matrix is a band too (the widest one).
  MatrixXd Full = MatrixXd::Random(6, 6) + 6.0 * MatrixXd::Identity(6, 6);
  VectorXd Y = VectorXd::Ones(6), FullReference;
  oce::solve_linear_system(Full, FullReference, Y);
  R = oce::solve_linear_system(Full, X, Y, LinearMethod::Banded);
  EXPECT_LT((X - FullReference).norm(), 1e-12);
  // Not square: Automatic uses a sparse QR; Banded refuses.
  oce::BandMatrix Tall(5, 3, 1, 1);
  for (int I = 0; I < 5; ++I)
    for (int J = 0; J < 3; ++J)
      if (Tall.inBand(I, J))
        Tall(I, J) = 1.0 + I + 2 * J;
  VectorXd B5 = VectorXd::Ones(5);
  R = oce::solve_linear_system(Tall, X, B5);
  EXPECT_EQ(R.Method, LinearMethod::SparseQR);
  VectorXd XLS;
  oce::solve_linear_system(Tall.toDense(), XLS, B5);
  EXPECT_LT((X - XLS).norm(), 1e-12);
  EXPECT_THROW(oce::solve_linear_system(Tall, X, B5, LinearMethod::Banded),
               oce::Error);
  VectorXd Wrong(4);
  EXPECT_THROW(oce::solve_linear_system(A, X, Wrong), oce::Error);
  oce::BandMatrix NaN = A;
  NaN(3, 3) = std::nan("");
  EXPECT_THROW(oce::solve_linear_system(NaN, X, B), oce::Error);
}

TEST(LinearSystem, TriangularMatricesUpperAndLower) {
  oce::TriangularMatrix U(3, 3, oce::UPPER);
  U(0, 0) = 2;
  U(0, 1) = 1;
  U(0, 2) = 1;
  U(1, 1) = 3;
  U(1, 2) = 1;
  U(2, 2) = 4;
  VectorXd B(3);
  B << 7, 10, 8;
  VectorXd X;
  oce::LinearSolveReport R = oce::solve_linear_system(U, X, B);
  EXPECT_EQ(R.Method, LinearMethod::Triangular);
  // Back substitution: x2 = 2, x1 = (10 - 2) / 3, x0 = (7 - x1 - x2) / 2.
  EXPECT_NEAR(X(2), 2.0, 1e-15);
  EXPECT_NEAR(X(1), 8.0 / 3.0, 1e-15);
  EXPECT_NEAR(X(0), (7.0 - 8.0 / 3.0 - 2.0) / 2.0, 1e-15);
  double Exact = condition1(U.dense());
  EXPECT_LE(R.ConditionEstimate, Exact * (1 + 1e-10));
  EXPECT_GE(R.ConditionEstimate, Exact / 10);
  oce::TriangularMatrix L = U.transpose();
  R = oce::solve_linear_system(L, X, B);
  EXPECT_EQ(R.Method, LinearMethod::Triangular);
  EXPECT_LT((L.dense() * X - B).norm(), 1e-14);
  // By forward substitution: x0 = 7 / 2, x1 = (10 - x0) / 3, ...
  EXPECT_NEAR(X(0), 3.5, 1e-15);
  EXPECT_NEAR(X(1), 6.5 / 3.0, 1e-15);
  // Converted on request.
  for (LinearMethod M : {LinearMethod::LU, LinearMethod::Banded,
                         LinearMethod::SparseLU, LinearMethod::QR}) {
    VectorXd Y;
    R = oce::solve_linear_system(L, Y, B, M);
    EXPECT_EQ(R.Method, M);
    EXPECT_LT((Y - X).norm(), 1e-14) << oce::methodName(M);
  }
  // A zero on the diagonal.
  oce::TriangularMatrix Z = U;
  Z(1, 1) = 0.0;
  try {
    oce::solve_linear_system(Z, X, B);
    FAIL() << "expected SingularSystemError";
  } catch (const oce::SingularSystemError &E) {
    EXPECT_EQ(E.conditionEstimate(), std::numeric_limits<double>::infinity());
    EXPECT_NE(std::string(E.what()).find("a zero on the diagonal"),
              std::string::npos);
  }
  // Not square: least squares.
  oce::TriangularMatrix Wide(MatrixXd::Ones(2, 3), oce::UPPER);
  R = oce::solve_linear_system(Wide, X, VectorXd::Ones(2));
  EXPECT_EQ(R.Method, LinearMethod::LeastSquares);
}

TEST(LinearSystem, IllConditionedTriangularIsCaughtByItsEstimate) {
  // The unit upper triangular matrix with -1 above the diagonal: every
  // diagonal entry is 1 (so max|d| / min|d| = 1), yet its inverse has
  // entries 2^(j-i-1) and the condition number is about n 2^(n-1).
  const int N = 60;
  MatrixXd A = MatrixXd::Identity(N, N);
  for (int I = 0; I < N; ++I)
    for (int J = I + 1; J < N; ++J)
      A(I, J) = -1.0;
  VectorXd X;
  for (const oce::GenericMatrix *M :
       {static_cast<const oce::GenericMatrix *>(
            new oce::TriangularMatrix(A, oce::UPPER)),
        static_cast<const oce::GenericMatrix *>(new oce::Matrix(A))}) {
    std::unique_ptr<const oce::GenericMatrix> Own(M);
    try {
      oce::solve_linear_system(*M, X, VectorXd::Ones(N));
      FAIL() << "expected SingularSystemError";
    } catch (const oce::SingularSystemError &E) {
      EXPECT_GT(E.conditionEstimate(), 1e17);
      EXPECT_NE(std::string(E.what()).find("Triangular"), std::string::npos);
    }
  }
  // At n = 20 (condition ~1e7) it solves.
  MatrixXd A20 = A.topLeftCorner(20, 20);
  VectorXd XTrue = VectorXd::Ones(20), B = A20 * XTrue;
  oce::LinearSolveReport R =
      oce::solve_linear_system(oce::TriangularMatrix(A20, oce::UPPER), X, B);
  EXPECT_GT(R.ConditionEstimate, 1e6);
  EXPECT_LT((X - XTrue).norm(), 1e-8);
}

TEST(LinearSystem, TriangularMethodOnAFullMatrixIsAnError) {
  MatrixXd A(2, 2);
  A << 1, 2, 3, 4;
  VectorXd X, B = VectorXd::Ones(2);
  try {
    oce::solve_linear_system(A, X, B, LinearMethod::Triangular);
    FAIL() << "expected an oce::Error";
  } catch (const oce::Error &E) {
    EXPECT_NE(std::string(E.what()).find("oce::TriangularMatrix"),
              std::string::npos);
  }
}

/// Solves with whatever matrix it is given, by reference to the interface.
oce::LinearSolveReport solveAny(const oce::GenericMatrix &A, VectorXd &X,
                                const VectorXd &B) {
  return oce::solve_linear_system(A, X, B);
}

TEST(LinearSystem, ChoosesFromTheTypeBehindAGenericMatrix) {
  // A lower bidiagonal matrix, held as each type.
  const int N = 8;
  MatrixXd D = MatrixXd::Zero(N, N);
  for (int I = 0; I < N; ++I) {
    D(I, I) = 2.0 + I;
    if (I > 0)
      D(I, I - 1) = -1.0;
  }
  oce::Matrix Dense(D);
  oce::SparseMatrix Sparse = oce::SparseMatrix::fromDense(D);
  oce::BandMatrix Band = oce::BandMatrix::fromDense(D);
  oce::TriangularMatrix Lower(D, oce::LOWER);
  VectorXd B = VectorXd::LinSpaced(N, 1, 2), Reference;
  oce::solve_linear_system(D, Reference, B, LinearMethod::FullPivLU);
  struct Expect {
    const oce::GenericMatrix *A;
    LinearMethod Method;
  };
  for (Expect E : {Expect{&Dense, LinearMethod::Triangular},
                   Expect{&Sparse, LinearMethod::SparseLU},
                   Expect{&Band, LinearMethod::Banded},
                   Expect{&Lower, LinearMethod::Triangular}}) {
    VectorXd X;
    oce::LinearSolveReport R = solveAny(*E.A, X, B);
    EXPECT_EQ(R.Method, E.Method) << oce::kindName(E.A->kind());
    EXPECT_LT((X - Reference).norm(), 1e-14) << oce::kindName(E.A->kind());
  }
  // The concrete types directly, with an oce::Vector for x and b: the
  // overloads are unambiguous.
  oce::Vector X, OB(B);
  EXPECT_EQ(oce::solve_linear_system(Dense, X, OB).Method,
            LinearMethod::Triangular);
  EXPECT_EQ(oce::solve_linear_system(Sparse, X, OB).Method,
            LinearMethod::SparseLU);
  EXPECT_EQ(oce::solve_linear_system(Band, X, OB).Method, LinearMethod::Banded);
  EXPECT_EQ(oce::solve_linear_system(Lower, X, OB).Method,
            LinearMethod::Triangular);
  // A full dense oce::Matrix: LU, as for Eigen::MatrixXd.
  oce::Matrix Full{{4, 1}, {2, 3}};
  EXPECT_EQ(oce::solve_linear_system(Full, X, OB.head(2).eval()).Method,
            LinearMethod::LU);
  EXPECT_STREQ(oce::methodName(LinearMethod::Banded), "Banded");
}

} // namespace
