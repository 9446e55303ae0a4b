//===- MatrixNoMallocTest.cpp - Expressions that must not allocate --------===//
//
// "No copies the user did not ask for": Vector and Matrix are Eigen types,
// so storing an expression into one that already has the right size is a
// loop over the result with no temporary, where Eigen needs none. This
// file checks that with Eigen's own instrument: under
// EIGEN_RUNTIME_NO_MALLOC, every heap allocation Eigen makes while
// set_is_malloc_allowed(false) fails an eigen_assert, which this file
// (alone) turns into a count. It is its own test program: the count lives
// in the inline Eigen functions compiled here, and another translation unit
// of the same program would bring Eigen's unchecked ones. The first test is
// the positive control, expressions that must allocate, so a count of zero
// in the others means "no allocation", not "not watching".
//
//===----------------------------------------------------------------------===//

namespace nomalloc {
inline int Violations = 0;
inline void violated() { ++Violations; }
} // namespace nomalloc

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(X) ((X) ? static_cast<void>(0) : ::nomalloc::violated())

#include "oce/structuring/Matrix.h"
#include "oce/structuring/Vector.h"
#include "oce/structuring/Vector3.h"

#include <gtest/gtest.h>

namespace {

/// Counts Eigen's heap allocations in F.
template <typename F> int allocationsIn(F &&Body) {
  nomalloc::Violations = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  Body();
  Eigen::internal::set_is_malloc_allowed(true);
  return nomalloc::Violations;
}

TEST(NoMalloc, TheInstrumentSeesAllocations) {
  // Positive controls: a new vector, and a product Eigen evaluates into a
  // temporary because it assumes aliasing.
  EXPECT_GT(allocationsIn([] { oce::Vector V(100); }), 0);
  oce::Matrix M = Eigen::MatrixXd::Random(50, 50);
  oce::Vector X = Eigen::VectorXd::Random(50), Y(50);
  EXPECT_GT(allocationsIn([&] { Y = M * X; }), 0);
}

TEST(NoMalloc, VectorExpressionsIntoAnExistingVector) {
  oce::Vector A = Eigen::VectorXd::Random(1000),
              B = Eigen::VectorXd::Random(1000), C(1000);
  oce::Matrix M = Eigen::MatrixXd::Random(1000, 1000);
  double D = 0, Mag = 0;
  EXPECT_EQ(allocationsIn([&] {
              C = A + B; // checked, then one loop
              C = 2.0 * A - B / 3.0;
              C += A;
              C -= 0.5 * B;
              D = A.dot(B) + oce::dot(A, C);
              Mag = A.magnitude() + oce::magnitude(B);
              C.noalias() = M * A; // a product, told it does not alias
              C = M.row(7).transpose();
              C = M.col(3) + M.col(4);
            }),
            0);
  EXPECT_NE(D, 0.0);
  EXPECT_GT(Mag, 0.0);
  EXPECT_EQ(C, M.col(3) + M.col(4));
}

TEST(NoMalloc, ThreeVectorOperationsStayOnTheStack) {
  oce::Vector A{1, 2, 3}, B{4, 5, 6}, C(3);
  oce::Vector3 P(1, 0, 0), Q(0, 1, 0);
  Eigen::Matrix3d Dual, Outer;
  EXPECT_EQ(allocationsIn([&] {
              C = A ^ B;              // an Eigen::Vector3d
              Dual = A.dual_matrix(); // an Eigen::Matrix3d
              C = Dual * B;
              Outer = P | Q;
              Dual = oce::dual_matrix(P);
            }),
            0);
  EXPECT_EQ(C, oce::Vector(A ^ B));
  EXPECT_EQ(Outer(0, 1), 1.0);
}

TEST(NoMalloc, MatrixExpressionsIntoAnExistingMatrix) {
  oce::Matrix A = Eigen::MatrixXd::Random(40, 40),
              B = Eigen::MatrixXd::Random(40, 40), C(40, 40);
  oce::Vector U = Eigen::VectorXd::Random(40), V = Eigen::VectorXd::Random(40);
  EXPECT_EQ(allocationsIn([&] {
              C = A + B;
              C = 3.0 * A - B.transpose();
              C += A;
              C.noalias() = U | V; // the outer product, lazily
              C.noalias() += A * B;
              C.col(0) = A.row(1).transpose();
            }),
            0);
  Eigen::MatrixXd Expected = U * V.transpose() + A * B;
  Expected.col(0) = A.row(1).transpose();
  EXPECT_LT((C - Expected).norm(), 1e-12);
}

} // namespace
