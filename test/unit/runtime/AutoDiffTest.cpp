//===- AutoDiffTest.cpp - Derivatives against analytic ones ---------------===//

#include "oce/structuring/AutoDiff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Rosenbrock's function as two residuals: r = (10 (y - x^2), 1 - x).
auto Rosenbrock = [](const auto &X) {
  using T = typename std::decay_t<decltype(X)>::Scalar;
  oce::VectorX<T> R(2);
  R << 10.0 * (X[1] - X[0] * X[0]), 1.0 - X[0];
  return R;
};

TEST(AutoDiff, JacobianOfAVectorFunctionIsExact) {
  VectorXd X(2), Value;
  X << -1.2, 1.0;
  MatrixXd J;
  oce::jacobian(Rosenbrock, X, Value, J);
  ASSERT_EQ(Value.size(), 2);
  EXPECT_DOUBLE_EQ(Value[0], 10.0 * (1.0 - 1.44));
  EXPECT_DOUBLE_EQ(Value[1], 2.2);
  ASSERT_EQ(J.rows(), 2);
  ASSERT_EQ(J.cols(), 2);
  EXPECT_DOUBLE_EQ(J(0, 0), -20.0 * -1.2);
  EXPECT_DOUBLE_EQ(J(0, 1), 10.0);
  EXPECT_DOUBLE_EQ(J(1, 0), -1.0);
  EXPECT_DOUBLE_EQ(J(1, 1), 0.0);
}

// More inputs than one chunk of Jets: f(x) = sum_i sin(x_i) x_{i+1}.
TEST(AutoDiff, GradientSpanningSeveralChunks) {
  const int N = 3 * oce::kJetStride + 5;
  auto F = [](const auto &X) {
    using std::sin;
    auto S = X[0] * 0.0;
    for (Eigen::Index I = 0; I + 1 < X.size(); ++I)
      S += sin(X[I]) * X[I + 1];
    return S;
  };
  VectorXd X = VectorXd::LinSpaced(N, -2.0, 3.0), G;
  double Value = oce::gradient(F, X, G);
  double Expected = 0.0;
  for (int I = 0; I + 1 < N; ++I)
    Expected += std::sin(X[I]) * X[I + 1];
  EXPECT_NEAR(Value, Expected, 1e-13);
  ASSERT_EQ(G.size(), N);
  for (int I = 0; I < N; ++I) {
    double D = 0.0;
    if (I + 1 < N)
      D += std::cos(X[I]) * X[I + 1];
    if (I > 0)
      D += std::sin(X[I - 1]);
    EXPECT_NEAR(G[I], D, 1e-14) << "component " << I;
  }
}

TEST(AutoDiff, GenericFunctionsAreDifferentiatedExactly) {
  VectorXd X(2), Value;
  X << 0.3, -0.7;
  MatrixXd J;
  EXPECT_EQ(oce::differentiate(Rosenbrock, X, Value, J),
            oce::Differentiation::Automatic);
  EXPECT_DOUBLE_EQ(J(0, 0), -20.0 * 0.3);
}

TEST(AutoDiff, FunctionsOfDoublesFallBackToCentralDifferences) {
  std::function<VectorXd(const VectorXd &)> F = [](const VectorXd &X) {
    VectorXd R(2);
    R << std::exp(X[0]) * X[1], X[0] * X[0];
    return R;
  };
  static_assert(!oce::isAutoDifferentiable<decltype(F)>);
  VectorXd X(2), Value;
  X << 0.5, 2.0;
  MatrixXd J;
  EXPECT_EQ(oce::differentiate(F, X, Value, J),
            oce::Differentiation::FiniteDifference);
  EXPECT_NEAR(J(0, 0), std::exp(0.5) * 2.0, 1e-6);
  EXPECT_NEAR(J(0, 1), std::exp(0.5), 1e-6);
  EXPECT_NEAR(J(1, 0), 1.0, 1e-6);
  EXPECT_NEAR(J(1, 1), 0.0, 1e-6);
}

TEST(AutoDiff, GradientOfAVectorFunctionIsAnError) {
  VectorXd X(2), G;
  X << 1.0, 1.0;
  EXPECT_THROW(oce::gradient(Rosenbrock, X, G), oce::Error);
}

// f(x) = x0^2 x1 + sin(x0 x1) + x0 exp(x2): every kind of mixed term.
TEST(AutoDiff, HessianIsExact) {
  auto F = [](const auto &X) {
    using std::exp;
    using std::sin;
    return X[0] * X[0] * X[1] + sin(X[0] * X[1]) + X[0] * exp(X[2]);
  };
  VectorXd X(3);
  X << 0.7, -1.3, 0.4;
  MatrixXd H;
  oce::hessian(F, X, H);
  const double A = X[0], B = X[1], C = X[2], S = std::sin(A * B),
               Co = std::cos(A * B);
  MatrixXd Exact(3, 3);
  Exact << 2 * B - B * B * S, 2 * A + Co - A * B * S, std::exp(C),
      2 * A + Co - A * B * S, -A * A * S, 0.0, std::exp(C), 0.0,
      A * std::exp(C);
  EXPECT_LT((H - Exact).cwiseAbs().maxCoeff(), 1e-14);
  // A mixed directional derivative u^T H w.
  VectorXd U(3), W(3);
  U << 1.0, 2.0, -0.5;
  W << -0.3, 0.1, 2.0;
  EXPECT_NEAR(oce::secondDerivative(F, X, U, W), U.dot(Exact * W), 1e-14);
  EXPECT_THROW(oce::secondDerivative(F, X, U, VectorXd(2)), oce::Error);
}

} // namespace
