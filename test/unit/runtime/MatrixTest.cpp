//===- MatrixTest.cpp - Vector and the matrix family against known answers ===//
//
// Every operation of thesis §7.2.2 on every type, checked against values
// computed by hand or by plain Eigen on the same numbers; the bad inputs
// that Eigen only asserts on (compiled out in a release build) checked to
// be oce::Errors.
//
//===----------------------------------------------------------------------===//

#include "oce/structuring/Matrix.h"
#include "oce/structuring/BandMatrix.h"
#include "oce/structuring/GenericMatrix.h"
#include "oce/structuring/SparseMatrix.h"
#include "oce/structuring/TriangularMatrix.h"
#include "oce/structuring/Vector.h"
#include "oce/structuring/Vector3.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Runs F, expects an oce::Error whose message holds every one of Parts.
template <typename F>
void expectError(F &&Call, std::initializer_list<const char *> Parts) {
  try {
    Call();
    ADD_FAILURE() << "expected an oce::Error";
  } catch (const oce::Error &E) {
    std::string What = E.what();
    for (const char *P : Parts)
      EXPECT_NE(What.find(P), std::string::npos)
          << "'" << P << "' not in: " << What;
  }
}

MatrixXd randomMatrix(Eigen::Index Rows, Eigen::Index Cols, unsigned Seed) {
  std::mt19937 Gen(Seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  MatrixXd A(Rows, Cols);
  for (Eigen::Index J = 0; J < Cols; ++J)
    for (Eigen::Index I = 0; I < Rows; ++I)
      A(I, J) = U(Gen);
  return A;
}

/// The adjugate by its definition, from Eigen's determinants of the minors.
MatrixXd bruteForceAdjugate(const MatrixXd &A) {
  const Eigen::Index N = A.rows();
  MatrixXd Adj(N, N);
  for (Eigen::Index I = 0; I < N; ++I)
    for (Eigen::Index J = 0; J < N; ++J) {
      MatrixXd Minor(N - 1, N - 1);
      for (Eigen::Index R = 0, MR = 0; R < N; ++R) {
        if (R == I)
          continue;
        for (Eigen::Index C = 0, MC = 0; C < N; ++C)
          if (C != J)
            Minor(MR, MC++) = A(R, C);
        ++MR;
      }
      Adj(J, I) = ((I + J) % 2 == 0 ? 1.0 : -1.0) * Minor.determinant();
    }
  return Adj;
}

// -- Vector -----------------------------------------------------------------

TEST(Vector, DeclaredWithASizeIsZeros) {
  oce::Vector V(4);
  EXPECT_EQ(V.size(), 4);
  EXPECT_EQ(V, VectorXd::Zero(4));
  oce::Vector W{1, 2, 3};
  EXPECT_EQ(W.size(), 3);
  EXPECT_EQ(W(2), 3.0);
  EXPECT_THROW(oce::Vector(-1), oce::Error);
}

TEST(Vector, ArithmeticDotCrossMagnitudeUnitVector) {
  oce::Vector A{1, 2, 3}, B{4, 5, 6};
  oce::Vector C = A + B;
  EXPECT_EQ(C, (VectorXd(3) << 5, 7, 9).finished());
  C = A - B;
  EXPECT_EQ(C, (VectorXd(3) << -3, -3, -3).finished());
  C = 2.0 * A;
  EXPECT_EQ(C, (VectorXd(3) << 2, 4, 6).finished());
  C = A * 0.5 + B / 2.0;
  EXPECT_EQ(C, (VectorXd(3) << 2.5, 3.5, 4.5).finished());
  EXPECT_EQ(oce::dot(A, B), 32.0);
  EXPECT_EQ(A.dot(B), 32.0);
  // (1, 2, 3) x (4, 5, 6) = (2*6 - 3*5, 3*4 - 1*6, 1*5 - 2*4).
  oce::Vector X = A ^ B;
  EXPECT_EQ(X, (VectorXd(3) << -3, 6, -3).finished());
  EXPECT_EQ(oce::cross(B, A), -X);
  oce::Vector E1{1, 0, 0}, E2{0, 1, 0};
  EXPECT_EQ(oce::Vector(E1 ^ E2), (VectorXd(3) << 0, 0, 1).finished());
  oce::Vector P{3, 4};
  EXPECT_EQ(P.magnitude(), 5.0);
  EXPECT_EQ(oce::magnitude(P), 5.0);
  oce::Vector U = P.unit_vector();
  EXPECT_DOUBLE_EQ(U(0), 0.6);
  EXPECT_DOUBLE_EQ(U(1), 0.8);
  EXPECT_EQ(oce::unit_vector(P), U);
  EXPECT_EQ(oce::Vector(3).unit_vector(), VectorXd::Zero(3));
  // The operands may be any Eigen vectors, e.g. columns of a matrix. (A
  // column is an Eigen type, so argument-dependent lookup does not find
  // oce's '^' for two of them: name it, or call oce::cross.)
  oce::Matrix M{{1, 4}, {2, 5}, {3, 6}};
  EXPECT_EQ(oce::Vector(oce::cross(M.col(0), M.col(1))), X);
  {
    using oce::operator^;
    EXPECT_EQ(oce::Vector(M.col(0) ^ M.col(1)), X);
  }
  EXPECT_EQ(oce::Vector(A ^ M.col(1)), X); // one oce operand is enough
  EXPECT_EQ(oce::dot(M.col(0), M.col(1)), 32.0);
}

TEST(Vector, OuterProductIsALazyEigenProduct) {
  oce::Vector A{1, 2, 3}, B{4, 5};
  auto Expr = A | B;
  // An unevaluated expression, not a matrix.
  static_assert(!std::is_base_of_v<Eigen::PlainObjectBase<MatrixXd>,
                                   std::decay_t<decltype(Expr)>>);
  oce::Matrix M = A | B;
  ASSERT_EQ(M.rows(), 3);
  ASSERT_EQ(M.cols(), 2);
  MatrixXd Expected(3, 2);
  Expected << 4, 5, 8, 10, 12, 15;
  EXPECT_EQ(M.base(), Expected);
  EXPECT_EQ(oce::Matrix(oce::outer(A, B)), Expected);
  // Of two Vector3s: a fixed-size 3x3.
  oce::Vector3 X(1, 2, 3), Y(0, 1, -1);
  Eigen::Matrix3d XY = X | Y;
  EXPECT_EQ(XY, X.eigen() * Y.eigen().transpose());
}

TEST(Vector, DualMatrixIsTheCrossProductMatrix) {
  oce::Vector B{1, 2, 3};
  Eigen::Matrix3d D = B.dual_matrix();
  Eigen::Matrix3d Expected;
  Expected << 0, -3, 2, 3, 0, -1, -2, 1, 0;
  EXPECT_EQ(D, Expected);
  // Appendix A.3's identities, for random vectors.
  std::mt19937 Gen(7);
  std::uniform_real_distribution<double> U(-10.0, 10.0);
  for (int K = 0; K < 100; ++K) {
    oce::Vector A{U(Gen), U(Gen), U(Gen)}, C{U(Gen), U(Gen), U(Gen)};
    Eigen::Matrix3d DA = A.dual_matrix();
    oce::Vector AxC = A ^ C;
    EXPECT_LT((DA * C - AxC).norm(), 1e-12);                 // b* a == b x a
    EXPECT_LT((DA.transpose() * C - (C ^ A)).norm(), 1e-12); // b*^T a == a x b
    EXPECT_EQ(DA.transpose(), -DA);                          // antisymmetric
    EXPECT_LT((DA * A).norm(), 1e-12);                       // b* b == 0
  }
  oce::Vector3 V(1, 2, 3);
  EXPECT_EQ(oce::dual_matrix(V), Expected);
  oce::Matrix M = B.dual_matrix();
  EXPECT_EQ(M.base(), MatrixXd(Expected));
}

TEST(Vector, ConvertsToAndFromVector3) {
  oce::Vector3 V3(1, 2, 3);
  oce::Vector V = V3;
  EXPECT_EQ(V.size(), 3);
  EXPECT_EQ(V(1), 2.0);
  oce::Vector3 Back(V);
  EXPECT_EQ(Back, V3);
  oce::Vector Four(4);
  expectError([&] { oce::Vector3 W(Four); }, {"Vector3", "4x1"});
  // A Vector3 mixes with a Vector of three through Vector3's operators.
  EXPECT_EQ(oce::dot(V3, oce::Vector3(V)), 14.0);
}

TEST(Vector, SizeMismatchesAreErrorsNotCrashes) {
  oce::Vector A(3), B(4);
  oce::Vector C(3);
  expectError([&] { C += B; }, {"3", "4"});
  expectError([&] { C -= B; }, {"3", "4"});
  expectError([&] { oce::dot(A, B); }, {"3", "4"});
  expectError([&] { A.dot(B); }, {"3", "4"});
  expectError([&] { oce::Vector X = A ^ B; }, {"3 components", "4x1"});
  expectError([&] { oce::Vector X = B ^ A; }, {"4x1"});
  expectError([&] { B.dual_matrix(); }, {"dual_matrix", "4x1"});
  expectError([&] { A.at(3); }, {"index 3", "3 components"});
  expectError([&] { A.at(-1); }, {"index -1"});
  oce::Matrix M(3, 3);
  expectError([&] { oce::Vector X = M.base(); }, {"3x3"});
  expectError([&] { oce::outer(M.base(), A); }, {"column vectors"});
}

// Eigen asserts on these when it builds the expression; a release build
// compiles its assertions out (and would read past the end), so there the
// check when the expression is stored is what stops them.
#ifdef NDEBUG
TEST(Vector, MismatchedLazyExpressionsAreErrorsWhenStored) {
  oce::Vector A(3), B(4), C(3);
  expectError([&] { oce::Vector X = A + B; }, {"3x1", "4x1", "elementwise"});
  expectError([&] { oce::Vector X = 2.0 * A - B; }, {"3x1", "4x1"});
  expectError([&] { C = A + B; }, {"3x1", "4x1"});
  oce::Matrix M(3, 3);
  // A product with an inner-size mismatch, and a segment outside.
  expectError([&] { oce::Vector X = M * B; }, {"product", "3x3", "4x1"});
  expectError([&] { oce::Vector X = B.segment(2, 3); }, {"outside", "4x1"});
  expectError([&] { oce::Vector3 X(A + B); }, {"Vector3", "3x1", "4x1"});
}
#endif

// -- Matrix -----------------------------------------------------------------

TEST(Matrix, DeclaredWithASizeIsZeros) {
  oce::Matrix M(2, 3);
  EXPECT_EQ(M.rows(), 2);
  EXPECT_EQ(M.cols(), 3);
  EXPECT_EQ(M.base(), MatrixXd::Zero(2, 3));
  EXPECT_EQ(M.kind(), oce::MatrixKind::Dense);
  EXPECT_THROW(oce::Matrix(-1, 2), oce::Error);
  expectError([] { oce::Matrix R{{1, 2}, {3}}; }, {"row 1", "1 entries"});
}

TEST(Matrix, ArithmeticAndProducts) {
  oce::Matrix A{{1, 2}, {3, 4}}, B{{0, 1}, {1, 0}};
  oce::Vector V{1, -1};
  oce::Matrix C = A + B;
  EXPECT_EQ(C, oce::Matrix({{1, 3}, {4, 4}}));
  C = A - B;
  EXPECT_EQ(C, oce::Matrix({{1, 1}, {2, 4}}));
  C = 3.0 * A;
  EXPECT_EQ(C, oce::Matrix({{3, 6}, {9, 12}}));
  C = A * B;
  EXPECT_EQ(C, oce::Matrix({{2, 1}, {4, 3}}));
  oce::Vector AV = A * V;
  EXPECT_EQ(AV, (VectorXd(2) << -1, -1).finished());
  // Aliasing is Eigen's: A = A * B is evaluated into a temporary first.
  oce::Matrix D = A;
  D = D * B;
  EXPECT_EQ(D, oce::Matrix({{2, 1}, {4, 3}}));
  D += A;
  EXPECT_EQ(D, oce::Matrix({{3, 3}, {7, 7}}));
  D -= A;
  D *= B;
  EXPECT_EQ(D, oce::Matrix({{1, 2}, {3, 4}}));
  D *= 2.0;
  EXPECT_EQ(D, oce::Matrix({{2, 4}, {6, 8}}));
  EXPECT_EQ(A.transpose(), oce::Matrix({{1, 3}, {2, 4}}));
}

TEST(Matrix, RowAndColumnExtraction) {
  oce::Matrix M{{1, 2, 3}, {4, 5, 6}};
  oce::Vector R = M.row(1).transpose();
  EXPECT_EQ(R, (VectorXd(3) << 4, 5, 6).finished());
  oce::Vector C = M.col(2);
  EXPECT_EQ(C, (VectorXd(2) << 3, 6).finished());
  // Blocks into the matrix, not copies: writing one changes the matrix.
  M.row(0) << 7, 8, 9;
  M.col(0) *= 10.0;
  EXPECT_EQ(M, oce::Matrix({{70, 8, 9}, {40, 5, 6}}));
  const oce::Matrix &CM = M;
  EXPECT_EQ(CM.row(1)(2), 6.0);
  expectError([&] { M.row(2); }, {"row 2", "2 rows"});
  expectError([&] { CM.col(-1); }, {"column -1", "3 columns"});
  expectError([&] { M.at(0, 3); }, {"(0, 3)", "2x3"});
  EXPECT_EQ(M.at(1, 1), 5.0);
}

TEST(Matrix, InverseOfKnownAndRandomMatrices) {
  oce::Matrix A{{4, 7}, {2, 6}};
  oce::Matrix Expected{{0.6, -0.7}, {-0.2, 0.4}};
  EXPECT_LT((A.inverse() - Expected).norm(), 1e-15);
  for (int N : {1, 3, 6, 20}) {
    oce::Matrix R = randomMatrix(N, N, 100 + N) +
                    static_cast<double>(N) * MatrixXd::Identity(N, N);
    oce::Matrix RI = R.inverse();
    EXPECT_LT((R * RI - MatrixXd::Identity(N, N)).norm(), 1e-12) << N;
    EXPECT_LT((oce::inverse(R) - RI).norm(), 1e-15);
    // Of an expression too.
    EXPECT_LT((oce::inverse(R.transpose()) - RI.transpose()).norm(), 1e-12);
  }
  oce::Matrix Singular{{1, 2}, {2, 4}};
  try {
    Singular.inverse();
    FAIL() << "expected SingularSystemError";
  } catch (const oce::SingularSystemError &E) {
    EXPECT_NE(std::string(E.what()).find("singular to working precision"),
              std::string::npos);
    EXPECT_GT(E.conditionEstimate(), 1e15);
  }
  expectError([] { oce::Matrix(2, 3).inverse(); }, {"square", "2x3"});
}

TEST(Matrix, AdjugateIsTheClassicalAdjoint) {
  oce::Matrix A2{{1, 2}, {3, 4}};
  EXPECT_EQ(A2.adjugate(), oce::Matrix({{4, -2}, {-3, 1}}));
  // det = 1, so the adjugate is the inverse: exact integers.
  oce::Matrix A3{{1, 2, 3}, {0, 1, 4}, {5, 6, 0}};
  EXPECT_EQ(A3.adjugate(),
            oce::Matrix({{-24, 18, 5}, {20, -15, -4}, {-5, 4, 1}}));
  EXPECT_EQ(oce::Matrix{{5}}.adjugate(), oce::Matrix{{1}});
  // A adj(A) = adj(A) A = det(A) I, through the cofactors (n <= 4) and the
  // SVD (n > 4); and adj(A) = det(A) A^-1.
  for (int N : {2, 3, 4, 5, 6, 9}) {
    oce::Matrix A = randomMatrix(N, N, 200 + N);
    oce::Matrix Adj = oce::adjugate(A);
    double Det = A.determinant();
    MatrixXd DetI = Det * MatrixXd::Identity(N, N);
    EXPECT_LT((A * Adj - DetI).norm(), 1e-12) << N;
    EXPECT_LT((Adj * A - DetI).norm(), 1e-12) << N;
    EXPECT_LT((Adj - Det * A.inverse()).norm(), 1e-11) << N;
    EXPECT_LT((Adj - bruteForceAdjugate(A)).norm(), 1e-11) << N;
  }
  // Singular matrices have one too (where det(A) A^-1 does not exist).
  oce::Matrix S3{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}; // rank 2
  oce::Matrix AdjS3 = S3.adjugate();
  EXPECT_EQ(AdjS3, oce::Matrix({{-3, 6, -3}, {6, -12, 6}, {-3, 6, -3}}));
  EXPECT_EQ((S3 * AdjS3).norm(), 0.0);
  for (int N : {5, 7}) { // rank N - 1, through the SVD
    MatrixXd L = randomMatrix(N, N - 1, 300 + N),
             R = randomMatrix(N - 1, N, 400 + N);
    oce::Matrix S = L * R;
    oce::Matrix AdjS = S.adjugate();
    MatrixXd Reference = bruteForceAdjugate(S);
    EXPECT_GT(Reference.norm(), 1e-3);
    EXPECT_LT((AdjS - Reference).norm(), 1e-10 * Reference.norm()) << N;
    EXPECT_LT((S * AdjS).norm(), 1e-10);
  }
  // Rank n - 2: every cofactor vanishes.
  MatrixXd L = randomMatrix(6, 4, 501), R = randomMatrix(4, 6, 502);
  EXPECT_LT(oce::Matrix(L * R).adjugate().norm(), 1e-12);
  expectError([] { oce::Matrix(2, 3).adjugate(); }, {"square"});
}

TEST(Matrix, SizeMismatchesAreErrorsNotCrashes) {
  oce::Matrix B(3, 3), C(2, 3), X(2, 2);
  expectError([&] { X += B; }, {"2x2", "3x3"});
  expectError([&] { X -= B; }, {"2x2", "3x3"});
  expectError([&] { X *= C.transpose(); }, {"product", "2x2", "3x2"});
}

#ifdef NDEBUG // as for Vector: Eigen asserts first in a debug build
TEST(Matrix, MismatchedLazyExpressionsAreErrorsWhenStored) {
  oce::Matrix A(2, 2), B(3, 3), C(2, 3);
  expectError([&] { oce::Matrix X = A + B; }, {"2x2", "3x3", "elementwise"});
  expectError([&] { oce::Matrix X = C * C; }, {"product", "2x3", "2x3"});
  // Found in a nested node.
  expectError([&] { oce::Matrix X = 2.0 * (C * A).transpose(); },
              {"product", "2x3", "2x2"});
  oce::Matrix X(2, 2);
  expectError([&] { X = A * B; }, {"product"});
  expectError([&] { oce::Matrix Y = B.base().block(1, 1, 3, 3); },
              {"outside", "3x3"});
  oce::SparseMatrix S(3, 4), Other(4, 4);
  expectError([&] { oce::SparseMatrix Y = S + Other; }, {"3x4", "4x4"});
  expectError([&] { oce::SparseMatrix Y = S * S; }, {"product"});
}
#endif

// -- SparseMatrix -----------------------------------------------------------

TEST(SparseMatrix, BuiltReadAndMultipliedLikeDense) {
  oce::SparseMatrix S(3, 4);
  EXPECT_EQ(S.nonZeros(), 0);
  EXPECT_EQ(S.kind(), oce::MatrixKind::Sparse);
  S(0, 0) = 1;
  S(1, 2) = 2;
  S(2, 3) = -3;
  S(2, 1) = 4;
  EXPECT_EQ(S.nonZeros(), 4);
  EXPECT_EQ(S(1, 2), 2.0);
  EXPECT_EQ(S(1, 1), 0.0);
  MatrixXd D(3, 4);
  D << 1, 0, 0, 0, 0, 0, 2, 0, 0, 4, 0, -3;
  EXPECT_EQ(S.toDense(), D);
  oce::Vector X{1, 2, 3, 4};
  oce::Vector SX = S * X;
  EXPECT_EQ(SX, D * X);
  oce::SparseMatrix T = S.transpose();
  EXPECT_EQ(T.toDense(), D.transpose());
  oce::SparseMatrix Sum = S + 2.0 * S;
  EXPECT_EQ(Sum.toDense(), 3.0 * D);
  oce::SparseMatrix P = S * T; // sparse times sparse
  EXPECT_EQ(P.toDense(), D * D.transpose());
  oce::Vector Col = S.col(2);
  EXPECT_EQ(Col, D.col(2));
  oce::Vector Row = S.row(2).transpose();
  EXPECT_EQ(Row, D.row(2).transpose());
  oce::SparseMatrix F = oce::SparseMatrix::fromDense(D);
  EXPECT_EQ(F.nonZeros(), 4);
  oce::SparseMatrix FT =
      oce::SparseMatrix::fromTriplets(3, 4, {{0, 0, 1}, {0, 0, 1}, {2, 3, 5}});
  EXPECT_EQ(FT(0, 0), 2.0); // duplicates are summed
  EXPECT_EQ(FT(2, 3), 5.0);
}

TEST(SparseMatrix, BadIndicesAndSizesAreErrors) {
  oce::SparseMatrix S(3, 4);
  expectError([&] { S(3, 0) = 1; }, {"(3, 0)", "3x4"});
  expectError([&] { S.at(0, 4); }, {"(0, 4)"});
  expectError([&] { S.col(4); }, {"column 4"});
  expectError([&] { S.row(-1); }, {"row -1"});
  expectError(
      [] {
        oce::SparseMatrix::fromTriplets(2, 2, {{0, 0, 1}, {2, 0, 1}});
      },
      {"fromTriplets", "(2, 0)"});
}

// -- BandMatrix -------------------------------------------------------------

TEST(BandMatrix, TheThesisDiagMatrixIsABand) {
  oce::DiagMatrix T(5, 5, 1); // tridiagonal
  EXPECT_EQ(T.lowerBandwidth(), 1);
  EXPECT_EQ(T.upperBandwidth(), 1);
  EXPECT_EQ(T.kind(), oce::MatrixKind::Banded);
  T.diagonal(0).setConstant(2.0);
  T.diagonal(1).setConstant(-1.0);
  T.diagonal(-1).setConstant(-1.0);
  MatrixXd Expected = 2.0 * MatrixXd::Identity(5, 5);
  for (int I = 0; I + 1 < 5; ++I)
    Expected(I, I + 1) = Expected(I + 1, I) = -1.0;
  EXPECT_EQ(T.toDense(), Expected);
  EXPECT_EQ(T(0, 4), 0.0);
  EXPECT_EQ(T(3, 2), -1.0);
  // LAPACK band storage: A(i, j) at (upper + i - j, j).
  EXPECT_EQ(T.band().rows(), 3);
  EXPECT_EQ(T.band()(1, 3), 2.0);  // A(3, 3)
  EXPECT_EQ(T.band()(0, 3), -1.0); // A(2, 3)
  EXPECT_EQ(T.band()(2, 3), -1.0); // A(4, 3)
  EXPECT_EQ(T.band()(0, 0), 0.0);  // outside the matrix
  EXPECT_EQ(T.band()(2, 4), 0.0);
  // Bandwidths beyond the matrix are clamped.
  oce::BandMatrix Full(3, 3, 10);
  EXPECT_EQ(Full.lowerBandwidth(), 2);
  EXPECT_EQ(Full.upperBandwidth(), 2);
}

TEST(BandMatrix, WritesOutsideTheBandAreErrors) {
  oce::BandMatrix B(4, 4, 1, 0); // lower bidiagonal
  B(1, 0) = 3.0;
  EXPECT_EQ(B(1, 0), 3.0);
  expectError([&] { B(0, 1) = 1.0; }, {"(0, 1)", "outside the band"});
  expectError([&] { B(4, 0) = 1.0; }, {"(4, 0)", "4x4"});
  expectError([&] { B.at(0, -1); }, {"(0, -1)"});
  expectError([&] { B.diagonal(1); }, {"diagonal 1", "outside the band"});
  expectError([] { oce::BandMatrix(3, 3, -1, 0); }, {"negative bandwidth"});
}

TEST(BandMatrix, OperationsAgreeWithDense) {
  std::mt19937 Gen(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  struct Shape {
    int Rows, Cols, Lower, Upper;
  };
  for (Shape S : {Shape{6, 6, 1, 2}, Shape{7, 4, 2, 1}, Shape{3, 8, 0, 3},
                  Shape{5, 5, 4, 4}, Shape{1, 1, 0, 0}}) {
    oce::BandMatrix A(S.Rows, S.Cols, S.Lower, S.Upper);
    oce::BandMatrix B(S.Rows, S.Cols, S.Upper, 0);
    for (int I = 0; I < S.Rows; ++I)
      for (int J = 0; J < S.Cols; ++J) {
        if (A.inBand(I, J))
          A(I, J) = U(Gen);
        if (B.inBand(I, J))
          B(I, J) = U(Gen);
      }
    MatrixXd DA = A.toDense(), DB = B.toDense();
    EXPECT_EQ((A + B).toDense(), DA + DB);
    EXPECT_EQ((A - B).toDense(), DA - DB);
    EXPECT_EQ((-A).toDense(), -DA);
    EXPECT_EQ((2.5 * A).toDense(), 2.5 * DA);
    EXPECT_EQ(A.transpose().toDense(), DA.transpose());
    EXPECT_EQ(A.transpose().lowerBandwidth(), A.upperBandwidth());
    oce::BandMatrix P = A * B.transpose();
    EXPECT_LT((P.toDense() - DA * DB.transpose()).norm(), 1e-14);
    VectorXd X = VectorXd::LinSpaced(S.Cols, -1, 2);
    EXPECT_LT((A * X - DA * X).norm(), 1e-14);
    MatrixXd Y = randomMatrix(S.Cols, 3, 5);
    EXPECT_LT((A * Y - DA * Y).norm(), 1e-14);
    EXPECT_EQ(MatrixXd(A.toSparse()), DA);
    for (int I = 0; I < S.Rows; ++I)
      EXPECT_EQ(A.row(I), DA.row(I).transpose().eval());
    for (int J = 0; J < S.Cols; ++J)
      EXPECT_EQ(A.col(J), DA.col(J));
    EXPECT_EQ(oce::BandMatrix::fromDense(DA).toDense(), DA);
    EXPECT_EQ(oce::BandMatrix::fromSparse(DA.sparseView()).toDense(), DA);
  }
}

TEST(BandMatrix, FromDenseFindsOrChecksTheBand) {
  MatrixXd D = MatrixXd::Zero(5, 5);
  D(0, 0) = 1;
  D(3, 1) = 2; // two below the diagonal
  D(1, 2) = 3; // one above
  D(4, 4) = 4;
  oce::BandMatrix B = oce::BandMatrix::fromDense(D);
  EXPECT_EQ(B.lowerBandwidth(), 2);
  EXPECT_EQ(B.upperBandwidth(), 1);
  EXPECT_EQ(B.toDense(), D);
  oce::BandMatrix S = oce::BandMatrix::fromSparse(D.sparseView());
  EXPECT_EQ(S.lowerBandwidth(), 2);
  EXPECT_EQ(S.upperBandwidth(), 1);
  expectError([&] { oce::BandMatrix::fromDense(D, 1, 1); },
              {"A(3, 1)", "outside the band"});
}

TEST(BandMatrix, InverseAndAdjugate) {
  oce::BandMatrix T(6, 6, 1);
  T.diagonal(0).setConstant(4.0);
  T.diagonal(1).setConstant(1.0);
  T.diagonal(-1).setConstant(-2.0);
  MatrixXd D = T.toDense();
  EXPECT_LT((T.inverse() - D.inverse()).norm(), 1e-14);
  EXPECT_LT((oce::inverse(T) - D.inverse()).norm(), 1e-14);
  EXPECT_LT((T.adjugate() - D.determinant() * D.inverse()).norm(),
            1e-10 * std::abs(D.determinant()));
  oce::BandMatrix Singular(3, 3, 1);
  Singular.diagonal(0) << 1, 0, 1; // a zero pivot with no fill-in to save it
  Singular.diagonal(1) << 0, 0;
  Singular.diagonal(-1) << 0, 0;
  EXPECT_THROW(Singular.inverse(), oce::SingularSystemError);
  expectError([] { oce::BandMatrix(3, 4, 1).inverse(); }, {"square", "3x4"});
}

// -- TriangularMatrix -------------------------------------------------------

TEST(TriangularMatrix, UpperAndLowerKeepTheirTriangle) {
  oce::TriangularMatrix U(3, 3, oce::UPPER);
  EXPECT_EQ(U.kind(), oce::MatrixKind::Triangular);
  U(0, 0) = 2;
  U(0, 2) = 1;
  U(1, 1) = 3;
  U(2, 2) = 4;
  EXPECT_EQ(U(2, 0), 0.0);
  expectError([&] { U(2, 0) = 1; }, {"(2, 0)", "upper triangle"});
  oce::TriangularMatrix L(3, 3, oce::LOWER);
  L(2, 0) = 5;
  expectError([&] { L(0, 2) = 1; }, {"(0, 2)", "lower triangle"});
  // From a dense matrix, the part asked for (the rest is ignored).
  MatrixXd D(3, 3);
  D << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  oce::TriangularMatrix DU(D, oce::UPPER), DL(D, oce::LOWER);
  MatrixXd EU(3, 3), EL(3, 3);
  EU << 1, 2, 3, 0, 5, 6, 0, 0, 9;
  EL << 1, 0, 0, 4, 5, 0, 7, 8, 9;
  EXPECT_EQ(DU.dense(), EU);
  EXPECT_EQ(DL.dense(), EL);
  EXPECT_EQ(DU.transpose().dense(), EU.transpose());
  EXPECT_FALSE(DU.transpose().isUpper());
  // Rows and columns are blocks of the dense storage, zeros included.
  EXPECT_EQ(DU.row(1), (Eigen::RowVectorXd(3) << 0, 5, 6).finished());
  EXPECT_EQ(DL.col(1), (VectorXd(3) << 0, 5, 8).finished());
  expectError([&] { DL.row(3); }, {"row 3"});
  // A trapezoidal one, as the thesis allows.
  oce::TriangularMatrix Wide(MatrixXd::Ones(2, 4), oce::LOWER);
  EXPECT_EQ(Wide.dense().sum(), 3.0);
}

TEST(TriangularMatrix, ArithmeticViewsInverseAdjugate) {
  MatrixXd D = randomMatrix(5, 5, 21) + 3.0 * MatrixXd::Identity(5, 5);
  oce::TriangularMatrix U(D, oce::UPPER), V(D.transpose(), oce::UPPER);
  MatrixXd DU = U.dense(), DV = V.dense();
  EXPECT_EQ((U + V).dense(), DU + DV);
  EXPECT_EQ((U - V).dense(), DU - DV);
  EXPECT_EQ((2.0 * U).dense(), 2.0 * DU);
  oce::TriangularMatrix P = U * V;
  EXPECT_TRUE(P.isUpper());
  EXPECT_LT((P.dense() - DU * DV).norm(), 1e-14);
  VectorXd X = VectorXd::LinSpaced(5, 1, 5);
  EXPECT_LT((U * X - DU * X).norm(), 1e-14);
  EXPECT_LT((U * D - DU * D).norm(), 1e-13);
  // Eigen's triangular view: substitution.
  VectorXd Y = U.view<Eigen::Upper>().solve(X);
  EXPECT_LT((DU * Y - X).norm(), 1e-13);
  expectError([&] { U.view<Eigen::Lower>(); }, {"upper triangular"});
  oce::TriangularMatrix UI = U.inverse();
  EXPECT_TRUE(UI.isUpper());
  EXPECT_LT((UI.dense() - DU.inverse()).norm(), 1e-13);
  EXPECT_NEAR(U.determinant(), DU.determinant(), 1e-12);
  oce::TriangularMatrix UA = U.adjugate();
  EXPECT_LT((UA.dense() - DU.determinant() * DU.inverse()).norm(), 1e-10);
  EXPECT_LT((oce::adjugate(U) - UA.dense()).norm(), 1e-15);
  oce::TriangularMatrix L(D, oce::LOWER);
  expectError([&] { U + L; }, {"upper", "lower", "dense()"});
  oce::TriangularMatrix Z = U;
  Z(2, 2) = 0.0;
  EXPECT_THROW(Z.inverse(), oce::SingularSystemError);
}

// -- Through GenericMatrix --------------------------------------------------

TEST(GenericMatrix, EveryTypeIsUsedThroughOneInterface) {
  // The lower bidiagonal 4x4 matrix with 2 on the diagonal and -1 below,
  // held as each of the four types.
  MatrixXd D = 2.0 * MatrixXd::Identity(4, 4);
  for (int I = 1; I < 4; ++I)
    D(I, I - 1) = -1.0;
  std::vector<std::unique_ptr<oce::GenericMatrix>> All;
  All.push_back(std::make_unique<oce::Matrix>(D));
  All.push_back(
      std::make_unique<oce::SparseMatrix>(oce::SparseMatrix::fromDense(D)));
  All.push_back(
      std::make_unique<oce::BandMatrix>(oce::BandMatrix::fromDense(D)));
  All.push_back(std::make_unique<oce::TriangularMatrix>(D, oce::LOWER));
  const char *Kinds[] = {"Dense", "Sparse", "Banded", "Triangular"};
  VectorXd X(4);
  X << 1, 2, 3, 4;
  for (std::size_t K = 0; K < All.size(); ++K) {
    const oce::GenericMatrix &A = *All[K];
    EXPECT_STREQ(oce::kindName(A.kind()), Kinds[K]);
    EXPECT_EQ(A.rows(), 4);
    EXPECT_EQ(A.cols(), 4);
    EXPECT_EQ(A(2, 1), -1.0) << Kinds[K];
    EXPECT_EQ(A.at(1, 2), 0.0) << Kinds[K];
    EXPECT_EQ(A.toDense(), D) << Kinds[K];
    EXPECT_EQ(MatrixXd(A.toSparse()), D) << Kinds[K];
    EXPECT_EQ(A * X, D * X) << Kinds[K];
    VectorXd Y(4);
    A.multiply(X, Y);
    EXPECT_EQ(Y, D * X) << Kinds[K];
    EXPECT_LT((oce::inverse(A) - D.inverse()).norm(), 1e-15) << Kinds[K];
    EXPECT_LT((oce::adjugate(A) - D.determinant() * D.inverse()).norm(), 1e-12)
        << Kinds[K];
    expectError([&] { A.at(4, 0); }, {"(4, 0)", "4x4"});
    VectorXd Wrong(3);
    expectError([&] { A.multiply(Wrong, Y); }, {"4 components", "3"});
  }
}

} // namespace
