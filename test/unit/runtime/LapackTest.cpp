//===- LapackTest.cpp - Layer 6's LAPACK wrappers against Eigen -----------===//

#include "oce/numerical/Lapack.h"
#include "oce/core/Error.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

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
