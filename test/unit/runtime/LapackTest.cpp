//===- LapackTest.cpp - Layer 6's LAPACK wrappers against Eigen -----------===//

#include "oce/numerical/Lapack.h"
#include "oce/core/Error.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <vector>

// LAPACK's own band condition estimator, to compare with BandLU's.
extern "C" void dgbcon_(const char *NORM, const int *N, const int *KL,
                        const int *KU, const double *AB, const int *LDAB,
                        const int *IPIV, const double *ANORM, double *RCOND,
                        double *WORK, int *IWORK, int *INFO,
                        std::size_t NormLen);
extern "C" void dgbtrf_(const int *M, const int *N, const int *KL,
                        const int *KU, double *AB, const int *LDAB, int *IPIV,
                        int *INFO);

namespace {

using Eigen::MatrixXd;

double norm1(const MatrixXd &A) {
  return A.cwiseAbs().colwise().sum().maxCoeff();
}

TEST(Lapack, BandLUSolvesSeveralRightHandSides) {
  // The 4x4 band with one sub- and two super-diagonals:
  //   [ 4 1 2 0 ]
  //   [ 1 5 1 2 ]
  //   [ 0 1 6 1 ]
  //   [ 0 0 1 7 ]
  MatrixXd Dense(4, 4);
  Dense << 4, 1, 2, 0, 1, 5, 1, 2, 0, 1, 6, 1, 0, 0, 1, 7;
  // Band storage, A(i, j) at (2 + i - j, j); '0' in the unused corners.
  MatrixXd Band(4, 4);
  Band << 0, 0, 2, 2, //
      0, 1, 1, 1,     //
      4, 5, 6, 7,     //
      1, 1, 1, 0;
  oce::BandLU F(Band, 1, 2);
  EXPECT_EQ(F.size(), 4);
  EXPECT_FALSE(F.exactlySingular());
  EXPECT_EQ(F.norm1(), norm1(Dense));
  double Exact = 1.0 / (norm1(Dense) * norm1(Dense.inverse()));
  EXPECT_GE(F.rcond(), Exact * (1 - 1e-12)); // |A^-1| is estimated from below
  EXPECT_LE(F.rcond(), Exact * 10);
  MatrixXd B = MatrixXd::Random(4, 3), X = B;
  F.solveInPlace(X);
  EXPECT_LT((Dense * X - B).norm(), 1e-14);
  Eigen::VectorXd V = B.col(1);
  F.solveInPlace(V);
  EXPECT_LT((V - X.col(1)).norm(), 1e-15);
  MatrixXd Wrong(3, 1);
  EXPECT_THROW(F.solveInPlace(Wrong), oce::Error);
}

TEST(Lapack, BandLUReportsAZeroPivot) {
  MatrixXd Band(1, 3); // diagonal 1, 0, 2
  Band << 1, 0, 2;
  oce::BandLU F(Band, 0, 0);
  EXPECT_TRUE(F.exactlySingular());
  EXPECT_EQ(F.zeroPivot(), 1);
  EXPECT_EQ(F.rcond(), 0.0);
  Eigen::VectorXd B = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(F.solveInPlace(B), oce::Error);
  EXPECT_THROW(oce::BandLU(MatrixXd(2, 3), 1, 1), oce::Error); // 3 rows needed
  EXPECT_THROW(oce::BandLU(MatrixXd(1, 3), -1, 1), oce::Error);
}

TEST(Lapack, BandLUEstimatesAsDgbconDoes) {
  // The same estimator on the same factors: the same numbers, for well and
  // badly conditioned bands of several widths.
  std::mt19937 Gen(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int N : {1, 7, 50, 300})
    for (int Lower : {0, 1, 4})
      for (int Upper : {0, 2, 5})
        for (double Diagonal : {0.0, 10.0}) {
          MatrixXd Band = MatrixXd::Zero(Lower + Upper + 1, N);
          for (int J = 0; J < N; ++J)
            for (int I = std::max(0, J - Upper);
                 I <= std::min(N - 1, J + Lower); ++I)
              Band(Upper + I - J, J) = U(Gen) + (I == J ? Diagonal : 0.0);
          oce::BandLU F(Band, Lower, Upper);
          if (F.exactlySingular())
            continue;
          int LDAB = 2 * Lower + Upper + 1, Info = 0;
          MatrixXd Factors = MatrixXd::Zero(LDAB, N);
          Factors.bottomRows(Lower + Upper + 1) = Band;
          std::vector<int> Pivots(N), IWork(N);
          std::vector<double> Work(3 * N);
          dgbtrf_(&N, &N, &Lower, &Upper, Factors.data(), &LDAB, Pivots.data(),
                  &Info);
          ASSERT_EQ(Info, 0);
          double Norm = F.norm1(), RCond = 0.0;
          dgbcon_("1", &N, &Lower, &Upper, Factors.data(), &LDAB, Pivots.data(),
                  &Norm, &RCond, Work.data(), IWork.data(), &Info, 1);
          ASSERT_EQ(Info, 0);
          EXPECT_NEAR(F.rcond(), RCond, 1e-8 * RCond)
              << N << " " << Lower << " " << Upper << " " << Diagonal;
        }
}

TEST(Lapack, TriangularRcondEstimatesTheCondition) {
  MatrixXd U(3, 3);
  U << 2, -1, 3, 0, 1e-3, 1, 0, 0, 5;
  MatrixXd Upper = U.triangularView<Eigen::Upper>();
  double Exact = 1.0 / (norm1(Upper) * norm1(Upper.inverse()));
  double RCond = oce::triangularRcond(U, true);
  EXPECT_GE(RCond, Exact * (1 - 1e-12));
  EXPECT_LE(RCond, Exact * 10);
  // The lower triangle of the same storage is another matrix.
  MatrixXd Lower = U.triangularView<Eigen::Lower>();
  double ExactLower = 1.0 / (norm1(Lower) * norm1(Lower.inverse()));
  double RCondLower = oce::triangularRcond(U, false);
  EXPECT_GE(RCondLower, ExactLower * (1 - 1e-12));
  EXPECT_LE(RCondLower, ExactLower * 10);
  U(1, 1) = 0.0;
  EXPECT_EQ(oce::triangularRcond(U, true), 0.0);
  EXPECT_THROW(oce::triangularRcond(MatrixXd(2, 3), true), oce::Error);
}

} // namespace
