//===- OptimizeTest.cpp - minimize against published optima ---------------===//
//
// Rosenbrock's function (unconstrained and as least squares), the extended
// Rosenbrock function of More, Garbow and Hillstrom (1981, problem 21), and
// problems of Hock and Schittkowski, "Test Examples for Nonlinear
// Programming Codes" (1981), from their published starting points to their
// published optima.
//
//===----------------------------------------------------------------------===//

#include "oce/generic/Optimize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using oce::Differentiation;
using oce::OptimizationError;
using oce::OptimizationMethod;
using oce::OptimizationOptions;
using oce::OptimizationProblem;
using oce::OptimizationResult;

VectorXd vec(std::initializer_list<double> Values) {
  VectorXd V(static_cast<Eigen::Index>(Values.size()));
  Eigen::Index I = 0;
  for (double X : Values)
    V[I++] = X;
  return V;
}

double distance(const VectorXd &A, const VectorXd &B) {
  return (A - B).lpNorm<Eigen::Infinity>();
}

// f = 100 (y - x^2)^2 + (1 - x)^2, minimum 0 at (1, 1).
auto Rosenbrock = [](const auto &X) {
  auto A = X[1] - X[0] * X[0];
  auto B = 1.0 - X[0];
  return 100.0 * A * A + B * B;
};

// The same as residuals: f = 1/2 |r|^2 is half of Rosenbrock's function.
auto RosenbrockResiduals = [](const auto &X) {
  using T = typename std::decay_t<decltype(X)>::Scalar;
  oce::VectorX<T> R(2);
  R << 10.0 * (X[1] - X[0] * X[0]), 1.0 - X[0];
  return R;
};

VectorXd rosenbrockStart() { return vec({-1.2, 1.0}); }

// More, Garbow & Hillstrom's extended Rosenbrock function: n / 2
// independent pairs, start (-1.2, 1, -1.2, 1, ...), minimum 0 at ones.
auto ExtendedRosenbrockResiduals = [](const auto &X) {
  using T = typename std::decay_t<decltype(X)>::Scalar;
  oce::VectorX<T> R(X.size());
  for (Eigen::Index I = 0; I + 1 < X.size(); I += 2) {
    R[I] = 10.0 * (X[I + 1] - X[I] * X[I]);
    R[I + 1] = 1.0 - X[I];
  }
  return R;
};
auto ExtendedRosenbrock = [](const auto &X) {
  auto R = ExtendedRosenbrockResiduals(X);
  return R.squaredNorm();
};

// The chained (coupled) Rosenbrock function in n variables, minimum 0 at
// ones, from (-1.2, 1, -1.2, 1, ...).
auto ChainedRosenbrockResiduals = [](const auto &X) {
  using T = typename std::decay_t<decltype(X)>::Scalar;
  oce::VectorX<T> R(2 * (X.size() - 1));
  for (Eigen::Index I = 0; I + 1 < X.size(); ++I) {
    R[2 * I] = 10.0 * (X[I + 1] - X[I] * X[I]);
    R[2 * I + 1] = 1.0 - X[I];
  }
  return R;
};
auto ChainedRosenbrock = [](const auto &X) {
  auto R = ChainedRosenbrockResiduals(X);
  return R.squaredNorm();
};

VectorXd extendedStart(int N) {
  VectorXd X(N);
  for (int I = 0; I < N; ++I)
    X[I] = I % 2 == 0 ? -1.2 : 1.0;
  return X;
}

//===- Problems of Hock and Schittkowski ----------------------------------===//

// HS071: min x1 x4 (x1 + x2 + x3) + x3, x1 x2 x3 x4 >= 25,
// x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5; from (1, 5, 5, 1).
// f* = 17.0140173 at (1, 4.7429994, 3.8211503, 1.3794082). The published
// x* has seven digits and is off by up to 3.3e-7 (a precise solution is
// (1, 4.74299964, 3.82114998, 1.37940829)), hence the 1e-6 on x below.
OptimizationProblem hs071() {
  OptimizationProblem P(4);
  P.setObjective(
      [](const auto &X) { return X[0] * X[3] * (X[0] + X[1] + X[2]) + X[2]; });
  P.setBounds(VectorXd::Constant(4, 1.0), VectorXd::Constant(4, 5.0));
  P.addInequalityConstraint(
      [](const auto &X) { return X[0] * X[1] * X[2] * X[3] - 25.0; });
  P.addEqualityConstraint([](const auto &X) { return X.squaredNorm() - 40.0; });
  return P;
}
const double HS071F = 17.0140173;
VectorXd hs071X() { return vec({1.0, 4.7429994, 3.8211503, 1.3794082}); }

// HS035: min 9 - 8 x1 - 6 x2 - 4 x3 + 2 x1^2 + 2 x2^2 + x3^2 + 2 x1 x2
// + 2 x1 x3, x1 + x2 + 2 x3 <= 3, x >= 0; from (0.5, 0.5, 0.5).
// f* = 1/9 at (4/3, 7/9, 4/9).
OptimizationProblem hs035() {
  OptimizationProblem P(3);
  P.setObjective([](const auto &X) {
    return 9.0 - 8.0 * X[0] - 6.0 * X[1] - 4.0 * X[2] + 2.0 * X[0] * X[0] +
           2.0 * X[1] * X[1] + X[2] * X[2] + 2.0 * X[0] * X[1] +
           2.0 * X[0] * X[2];
  });
  P.setBounds(VectorXd::Zero(3), VectorXd::Constant(3, oce::kInfinity));
  MatrixXd A(1, 3);
  A << 1.0, 1.0, 2.0;
  P.addLinearConstraints(A, vec({-oce::kInfinity}), vec({3.0}));
  return P;
}
VectorXd hs035X() { return vec({4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0}); }

// HS028: min (x1 + x2)^2 + (x2 + x3)^2, x1 + 2 x2 + 3 x3 = 1; from
// (-4, 1, 1). f* = 0 at (0.5, -0.5, 0.5).
OptimizationProblem hs028() {
  OptimizationProblem P(3);
  P.setObjective([](const auto &X) {
    return (X[0] + X[1]) * (X[0] + X[1]) + (X[1] + X[2]) * (X[1] + X[2]);
  });
  MatrixXd A(1, 3);
  A << 1.0, 2.0, 3.0;
  P.addLinearEquality(A, vec({1.0}));
  return P;
}

// HS048: min (x1 - 1)^2 + (x2 - x3)^2 + (x4 - x5)^2, x1 + ... + x5 = 5,
// x3 - 2 (x4 + x5) = -3; from (3, 5, -3, 2, -2). f* = 0 at ones.
OptimizationProblem hs048() {
  OptimizationProblem P(5);
  P.setObjective([](const auto &X) {
    return (X[0] - 1.0) * (X[0] - 1.0) + (X[1] - X[2]) * (X[1] - X[2]) +
           (X[3] - X[4]) * (X[3] - X[4]);
  });
  MatrixXd A(2, 5);
  A << 1, 1, 1, 1, 1, 0, 0, 1, -2, -2;
  P.addLinearEquality(A, vec({5.0, -3.0}));
  return P;
}

// HS021: min 0.01 x1^2 + x2^2 - 100, 10 x1 - x2 >= 10, 2 <= x1 <= 50,
// -50 <= x2 <= 50; from (-1, -1) (infeasible). f* = -99.96 at (2, 0).
OptimizationProblem hs021() {
  OptimizationProblem P(2);
  P.setObjective(
      [](const auto &X) { return 0.01 * X[0] * X[0] + X[1] * X[1] - 100.0; });
  P.setBounds(vec({2.0, -50.0}), vec({50.0, 50.0}));
  MatrixXd A(1, 2);
  A << 10.0, -1.0;
  P.addLinearConstraints(A, vec({10.0}), vec({oce::kInfinity}));
  return P;
}

// HS006: min (1 - x1)^2, 10 (x2 - x1^2) = 0; from (-1.2, 1). f* = 0 at
// (1, 1).
OptimizationProblem hs006() {
  OptimizationProblem P(2);
  P.setObjective([](const auto &X) { return (1.0 - X[0]) * (1.0 - X[0]); });
  P.addEqualityConstraint(
      [](const auto &X) { return 10.0 * (X[1] - X[0] * X[0]); });
  return P;
}

// HS039: min -x1, x2 - x1^3 - x3^2 = 0, x1^2 - x2 - x4^2 = 0; from
// (2, 2, 2, 2). f* = -1 at (1, 1, 0, 0). Both equalities as one vector.
OptimizationProblem hs039() {
  OptimizationProblem P(4);
  P.setObjective([](const auto &X) { return -X[0]; });
  P.addEqualityConstraint([](const auto &X) {
    using T = typename std::decay_t<decltype(X)>::Scalar;
    oce::VectorX<T> C(2);
    C << X[1] - X[0] * X[0] * X[0] - X[2] * X[2],
        X[0] * X[0] - X[1] - X[3] * X[3];
    return C;
  });
  return P;
}

// HS038 (Wood's function with bounds): -10 <= x <= 10; from
// (-3, -1, -3, -1). f* = 0 at ones.
OptimizationProblem hs038() {
  OptimizationProblem P(4);
  P.setObjective([](const auto &X) {
    auto A = X[1] - X[0] * X[0], B = X[3] - X[2] * X[2];
    return 100.0 * A * A + (1.0 - X[0]) * (1.0 - X[0]) + 90.0 * B * B +
           (1.0 - X[2]) * (1.0 - X[2]) +
           10.1 * ((X[1] - 1.0) * (X[1] - 1.0) + (X[3] - 1.0) * (X[3] - 1.0)) +
           19.8 * (X[1] - 1.0) * (X[3] - 1.0);
  });
  P.setBounds(VectorXd::Constant(4, -10.0), VectorXd::Constant(4, 10.0));
  return P;
}

//===- Unconstrained and least squares ------------------------------------===//

TEST(Optimize, RosenbrockUnconstrainedDefaultsToLBFGS) {
  OptimizationProblem P(2);
  P.setObjective(Rosenbrock);
  EXPECT_EQ(oce::automaticMethod(P), OptimizationMethod::LBFGS);
  VectorXd X = rosenbrockStart();
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::LBFGS);
  EXPECT_EQ(R.Derivatives, Differentiation::Automatic);
  EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-6);
  EXPECT_EQ(X, R.X);
  EXPECT_LT(R.Objective, 1e-12);
  EXPECT_GT(R.Iterations, 0);
  EXPECT_GE(R.FunctionEvaluations, R.Iterations);
  EXPECT_GT(R.GradientEvaluations, 0);
  EXPECT_EQ(R.ConstraintViolation, 0.0);
  EXPECT_NE(R.Status.find("converged"), std::string::npos) << R.Status;
}

TEST(Optimize, RosenbrockLeastSquaresDefaultsToLevenbergMarquardt) {
  OptimizationProblem P(2);
  P.setResiduals(RosenbrockResiduals);
  EXPECT_TRUE(P.isLeastSquares());
  EXPECT_EQ(P.describe(), "least squares, unconstrained");
  VectorXd X = rosenbrockStart();
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::LevenbergMarquardt);
  EXPECT_EQ(R.Derivatives, Differentiation::Automatic);
  EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-6);
  EXPECT_LT(R.Objective, 1e-12);
  EXPECT_GT(R.Iterations, 0);
}

TEST(Optimize, ExtendedRosenbrockInTenVariables) {
  const int N = 10;
  OptimizationProblem Scalar(N), Squares(N);
  Scalar.setObjective(ExtendedRosenbrock);
  Squares.setResiduals(ExtendedRosenbrockResiduals);
  for (OptimizationProblem *P : {&Scalar, &Squares}) {
    VectorXd X = extendedStart(N);
    OptimizationResult R = oce::minimize(*P, X);
    EXPECT_LT(distance(X, VectorXd::Ones(N)), 1e-6) << P->describe();
    EXPECT_LT(R.Objective, 1e-12) << P->describe();
  }
}

TEST(Optimize, ChainedRosenbrockInTenVariables) {
  const int N = 10;
  OptimizationProblem Scalar(N), Squares(N);
  Scalar.setObjective(ChainedRosenbrock);
  Squares.setResiduals(ChainedRosenbrockResiduals);
  for (OptimizationProblem *P : {&Scalar, &Squares}) {
    VectorXd X = extendedStart(N);
    OptimizationResult R = oce::minimize(*P, X);
    EXPECT_LT(distance(X, VectorXd::Ones(N)), 1e-6) << P->describe();
    EXPECT_LT(R.Objective, 1e-12) << P->describe();
    EXPECT_LT(R.Iterations, 200) << P->describe();
  }
}

//===- Bounds -------------------------------------------------------------===//

TEST(Optimize, BoundsOnlyDefaultsToSLSQP) {
  OptimizationProblem P = hs038();
  EXPECT_EQ(P.constraintKind(), oce::ConstraintKind::Bounds);
  VectorXd X = vec({-3.0, -1.0, -3.0, -1.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::SLSQP);
  EXPECT_EQ(R.Iterations, -1);
  EXPECT_LT(distance(X, VectorXd::Ones(4)), 1e-5) << R.Status;
  EXPECT_LT(R.Objective, 1e-10);
}

// Rosenbrock with x1 <= 0.5: for fixed x1 the best x2 is x1^2, leaving
// (1 - x1)^2, so the bound is active: (0.5, 0.25), f = 0.25.
TEST(Optimize, ActiveBoundOnRosenbrock) {
  OptimizationProblem P(2);
  P.setObjective(Rosenbrock);
  P.setBounds(vec({-oce::kInfinity, -oce::kInfinity}),
              vec({0.5, oce::kInfinity}));
  VectorXd X = rosenbrockStart();
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::SLSQP);
  EXPECT_LT(distance(X, vec({0.5, 0.25})), 1e-6) << R.Status;
  EXPECT_NEAR(R.Objective, 0.25, 1e-10);
  EXPECT_LE(X[0], 0.5);
}

TEST(Optimize, LeastSquaresWithBoundsStaysWithLevenbergMarquardt) {
  OptimizationProblem P(2);
  P.setResiduals(RosenbrockResiduals);
  P.setBounds(vec({-oce::kInfinity, -oce::kInfinity}),
              vec({0.5, oce::kInfinity}));
  EXPECT_EQ(oce::automaticMethod(P), OptimizationMethod::LevenbergMarquardt);
  VectorXd X = rosenbrockStart();
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::LevenbergMarquardt);
  EXPECT_LT(distance(X, vec({0.5, 0.25})), 1e-6) << R.Status;
  EXPECT_NEAR(R.Objective, 0.125, 1e-10); // 1/2 |r|^2
  EXPECT_LT(R.Stationarity, 1e-8);
  // Ceres alone stops 2.4e-3 short of x2 = 0.25 (its projected steps stall
  // at the active bound); holding x1 on it and solving again finishes.
  EXPECT_NE(R.Status.find("held on their bounds"), std::string::npos)
      << R.Status;
}

TEST(Optimize, AStartOutsideTheBoundsIsMovedOntoThem) {
  OptimizationProblem P = hs038();
  VectorXd X = vec({-30.0, -1.0, 40.0, -1.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_LT(distance(X, VectorXd::Ones(4)), 1e-5) << R.Status;
}

//===- Hock-Schittkowski constrained problems -----------------------------===//

TEST(Optimize, HS071NonlinearEqualityAndInequalityWithBounds) {
  OptimizationProblem P = hs071();
  EXPECT_EQ(P.constraintKind(), oce::ConstraintKind::Nonlinear);
  EXPECT_EQ(P.describe(), "scalar objective with nonlinear constraints");
  VectorXd X = vec({1.0, 5.0, 5.0, 1.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::SLSQP);
  EXPECT_NEAR(R.Objective, HS071F, 1e-6) << R.Status;
  EXPECT_LT(distance(X, hs071X()), 1e-6);
  EXPECT_LE(R.ConstraintViolation, 1e-8);
  EXPECT_LT(R.Stationarity, 1e-8);
  EXPECT_GE(X[0] * X[1] * X[2] * X[3], 25.0 - 1e-8);
  EXPECT_NEAR(X.squaredNorm(), 40.0, 1e-8);
}

TEST(Optimize, HS035LinearInequalityWithBounds) {
  OptimizationProblem P = hs035();
  EXPECT_EQ(P.constraintKind(), oce::ConstraintKind::Linear);
  VectorXd X = vec({0.5, 0.5, 0.5});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::SLSQP);
  EXPECT_NEAR(R.Objective, 1.0 / 9.0, 1e-9) << R.Status;
  EXPECT_LT(distance(X, hs035X()), 1e-6);
}

TEST(Optimize, HS028LinearEquality) {
  OptimizationProblem P = hs028();
  VectorXd X = vec({-4.0, 1.0, 1.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_NEAR(R.Objective, 0.0, 1e-10) << R.Status;
  EXPECT_LT(distance(X, vec({0.5, -0.5, 0.5})), 1e-8);
  EXPECT_NEAR(X[0] + 2.0 * X[1] + 3.0 * X[2], 1.0, 1e-10);
}

TEST(Optimize, HS048TwoLinearEqualities) {
  OptimizationProblem P = hs048();
  VectorXd X = vec({3.0, 5.0, -3.0, 2.0, -2.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_NEAR(R.Objective, 0.0, 1e-10) << R.Status;
  EXPECT_LT(distance(X, VectorXd::Ones(5)), 1e-8);
}

TEST(Optimize, HS021FromAnInfeasibleStart) {
  OptimizationProblem P = hs021();
  VectorXd X = vec({-1.0, -1.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_NEAR(R.Objective, -99.96, 1e-8) << R.Status;
  EXPECT_LT(distance(X, vec({2.0, 0.0})), 1e-6);
}

TEST(Optimize, HS006NonlinearEquality) {
  OptimizationProblem P = hs006();
  VectorXd X = vec({-1.2, 1.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_NEAR(R.Objective, 0.0, 1e-10) << R.Status;
  EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-8);
}

TEST(Optimize, HS039TwoNonlinearEqualitiesAsOneVector) {
  OptimizationProblem P = hs039();
  VectorXd X = vec({2.0, 2.0, 2.0, 2.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_NEAR(R.Objective, -1.0, 1e-8) << R.Status;
  EXPECT_LT(distance(X, vec({1.0, 1.0, 0.0, 0.0})), 1e-5);
  EXPECT_LE(R.ConstraintViolation, 1e-8);
}

// The thesis's two-sided form l <= c(x) <= u: HS071's constraints as one
// ranged vector function (25 <= x1 x2 x3 x4, 40 <= |x|^2 <= 40).
TEST(Optimize, RangedNonlinearConstraints) {
  OptimizationProblem P(4);
  P.setObjective(
      [](const auto &X) { return X[0] * X[3] * (X[0] + X[1] + X[2]) + X[2]; });
  P.setBounds(VectorXd::Constant(4, 1.0), VectorXd::Constant(4, 5.0));
  P.addConstraints(
      [](const auto &X) {
        using T = typename std::decay_t<decltype(X)>::Scalar;
        oce::VectorX<T> C(2);
        C << X[0] * X[1] * X[2] * X[3], X.squaredNorm();
        return C;
      },
      vec({25.0, 40.0}), vec({oce::kInfinity, 40.0}));
  VectorXd X = vec({1.0, 5.0, 5.0, 1.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_NEAR(R.Objective, HS071F, 1e-6) << R.Status;
  EXPECT_LT(distance(X, hs071X()), 1e-6);
}

// With no tolerances SLSQP runs until roundoff stops it; minimize() then
// accepts the point only because it is feasible and first-order optimal.
TEST(Optimize, ARoundoffStopIsAcceptedOnlyAtAFirstOrderPoint) {
  OptimizationProblem P = hs071();
  OptimizationOptions O;
  O.FunctionTolerance = 0.0;
  O.ParameterTolerance = 0.0;
  VectorXd X = vec({1.0, 5.0, 5.0, 1.0});
  OptimizationResult R = oce::minimize(P, X, OptimizationMethod::SLSQP, O);
  EXPECT_NE(R.Status.find("NLOPT_ROUNDOFF_LIMITED"), std::string::npos)
      << R.Status;
  EXPECT_NE(R.Status.find("accepted"), std::string::npos) << R.Status;
  EXPECT_LE(R.Stationarity, O.StationarityTolerance);
  EXPECT_NEAR(R.Objective, HS071F, 1e-6);
  EXPECT_LT(distance(X, hs071X()), 1e-6);
}

//===- Every named method -------------------------------------------------===//

TEST(Optimize, DoglegOnRosenbrockLeastSquares) {
  OptimizationProblem P(2);
  P.setResiduals(RosenbrockResiduals);
  VectorXd X = rosenbrockStart();
  OptimizationResult R = oce::minimize(P, X, OptimizationMethod::Dogleg);
  EXPECT_EQ(R.Method, OptimizationMethod::Dogleg);
  EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-6);
}

TEST(Optimize, LineSearchMethodsOnRosenbrock) {
  OptimizationProblem P(2);
  P.setObjective(Rosenbrock);
  OptimizationOptions O;
  O.MaxIterations = 10000;
  for (OptimizationMethod M :
       {OptimizationMethod::LBFGS, OptimizationMethod::BFGS,
        OptimizationMethod::NonlinearCG}) {
    VectorXd X = rosenbrockStart();
    OptimizationResult R = oce::minimize(P, X, M, O);
    EXPECT_EQ(R.Method, M);
    EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-6) << oce::methodName(M);
  }
}

// Line search methods minimise 1/2 |r|^2 too, from its gradient J^T r.
TEST(Optimize, LineSearchOnLeastSquares) {
  OptimizationProblem P(2);
  P.setResiduals(RosenbrockResiduals);
  VectorXd X = rosenbrockStart();
  OptimizationResult R = oce::minimize(P, X, OptimizationMethod::BFGS);
  EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-6) << R.Status;
}

TEST(Optimize, SLSQPOnLeastSquaresInTenVariables) {
  OptimizationProblem P(10);
  P.setResiduals(ExtendedRosenbrockResiduals);
  VectorXd X = extendedStart(10);
  OptimizationResult R = oce::minimize(P, X, OptimizationMethod::SLSQP);
  EXPECT_LT(distance(X, VectorXd::Ones(10)), 1e-5) << R.Status;
}

TEST(Optimize, AugmentedLagrangianOnHS071) {
  OptimizationProblem P = hs071();
  VectorXd X = vec({1.0, 5.0, 5.0, 1.0});
  OptimizationResult R =
      oce::minimize(P, X, OptimizationMethod::AugmentedLagrangian);
  EXPECT_EQ(R.Method, OptimizationMethod::AugmentedLagrangian);
  EXPECT_NEAR(R.Objective, HS071F, 1e-6) << R.Status;
  EXPECT_LT(distance(X, hs071X()), 1e-6);
  EXPECT_LE(R.ConstraintViolation, 1e-8);
}

TEST(Optimize, COBYLAIsDerivativeFree) {
  OptimizationProblem P = hs035();
  VectorXd X = vec({0.5, 0.5, 0.5});
  OptimizationResult R = oce::minimize(P, X, OptimizationMethod::COBYLA);
  EXPECT_EQ(R.Method, OptimizationMethod::COBYLA);
  EXPECT_EQ(R.GradientEvaluations, 0);
  EXPECT_NEAR(R.Objective, 1.0 / 9.0, 1e-10) << R.Status;
  EXPECT_LT(distance(X, hs035X()), 1e-6);
}

TEST(Optimize, COBYLAWithANonlinearEquality) {
  OptimizationProblem P = hs006();
  VectorXd X = vec({-1.2, 1.0});
  OptimizationResult R = oce::minimize(P, X, OptimizationMethod::COBYLA);
  EXPECT_NEAR(R.Objective, 0.0, 1e-12) << R.Status;
  EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-6);
}

// COBYLA's linear models stop improving near 1e-7 relative: on HS071 it
// needs a ParameterTolerance it can reach, and says so when it cannot.
TEST(Optimize, COBYLAOnHS071NeedsAReachableTolerance) {
  OptimizationProblem P = hs071();
  OptimizationOptions O;
  O.ParameterTolerance = 1e-6;
  VectorXd X = vec({1.0, 5.0, 5.0, 1.0});
  OptimizationResult R = oce::minimize(P, X, OptimizationMethod::COBYLA, O);
  EXPECT_NEAR(R.Objective, HS071F, 1e-6) << R.Status;
  EXPECT_LT(distance(X, hs071X()), 1e-5);

  O = OptimizationOptions();
  O.MaxEvaluations = 2000;
  X = vec({1.0, 5.0, 5.0, 1.0});
  EXPECT_THROW(oce::minimize(P, X, OptimizationMethod::COBYLA, O),
               OptimizationError);
}

//===- Finite differences as the fallback ---------------------------------===//

TEST(Optimize, AFunctionOfDoublesOnlyFallsBackToFiniteDifferences) {
  std::function<double(const VectorXd &)> F = [](const VectorXd &X) {
    return Rosenbrock(X);
  };
  OptimizationProblem P(2);
  P.setObjective(F);
  EXPECT_EQ(P.derivatives(), Differentiation::FiniteDifference);
  VectorXd X = rosenbrockStart();
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::LBFGS);
  EXPECT_EQ(R.Derivatives, Differentiation::FiniteDifference);
  EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-5) << R.Status;
}

TEST(Optimize, FiniteDifferenceConstraintsAreReportedToo) {
  OptimizationProblem P(4);
  P.setObjective(
      [](const auto &X) { return X[0] * X[3] * (X[0] + X[1] + X[2]) + X[2]; });
  P.setBounds(VectorXd::Constant(4, 1.0), VectorXd::Constant(4, 5.0));
  std::function<double(const VectorXd &)> Product = [](const VectorXd &X) {
    return X.prod() - 25.0;
  };
  std::function<double(const VectorXd &)> Sphere = [](const VectorXd &X) {
    return X.squaredNorm() - 40.0;
  };
  P.addInequalityConstraint(Product);
  P.addEqualityConstraint(Sphere);
  VectorXd X = vec({1.0, 5.0, 5.0, 1.0});
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Derivatives, Differentiation::FiniteDifference);
  EXPECT_NEAR(R.Objective, HS071F, 1e-5) << R.Status;
  EXPECT_LT(distance(X, hs071X()), 1e-4);
}

TEST(Optimize, FiniteDifferenceResiduals) {
  std::function<VectorXd(const VectorXd &)> F = [](const VectorXd &X) {
    return VectorXd(RosenbrockResiduals(X));
  };
  OptimizationProblem P(2);
  P.setResiduals(F);
  VectorXd X = rosenbrockStart();
  OptimizationResult R = oce::minimize(P, X);
  EXPECT_EQ(R.Method, OptimizationMethod::LevenbergMarquardt);
  EXPECT_EQ(R.Derivatives, Differentiation::FiniteDifference);
  EXPECT_LT(distance(X, vec({1.0, 1.0})), 1e-5) << R.Status;
}

//===- Failures are errors, never answers ---------------------------------===//

TEST(Optimize, InconsistentConstraintsAreAnError) {
  OptimizationProblem P(1);
  P.setObjective([](const auto &X) { return X[0] * X[0]; });
  P.addInequalityConstraint([](const auto &X) { return X[0] - 1.0; }); // >= 1
  P.addInequalityConstraint([](const auto &X) { return -X[0]; });      // <= 0
  VectorXd X = vec({0.3});
  try {
    oce::minimize(P, X);
    FAIL() << "an infeasible problem returned an answer";
  } catch (const OptimizationError &E) {
    EXPECT_EQ(E.method(), OptimizationMethod::SLSQP);
    EXPECT_GT(E.constraintViolation(), 0.1) << E.what();
    EXPECT_EQ(E.lastIterate().size(), 1);
    EXPECT_NE(std::string(E.what()).find("SLSQP"), std::string::npos);
  }
  EXPECT_EQ(X[0], 0.3); // untouched
}

TEST(Optimize, InconsistentLinearConstraintsAreAnError) {
  OptimizationProblem P(2);
  P.setObjective(Rosenbrock);
  MatrixXd A(2, 2);
  A << 1, 1, 1, 1;
  P.addLinearConstraints(A, vec({2.0, -oce::kInfinity}),
                         vec({oce::kInfinity, 1.0}));
  for (OptimizationMethod M :
       {OptimizationMethod::SLSQP, OptimizationMethod::AugmentedLagrangian,
        OptimizationMethod::COBYLA}) {
    VectorXd X = rosenbrockStart();
    EXPECT_THROW(oce::minimize(P, X, M), OptimizationError)
        << oce::methodName(M);
  }
}

TEST(Optimize, AnIterationLimitIsAnErrorWithTheLastIterate) {
  OptimizationProblem P(2);
  P.setObjective(Rosenbrock);
  OptimizationOptions O;
  O.MaxIterations = 3;
  VectorXd X = rosenbrockStart();
  try {
    oce::minimize(P, X, OptimizationMethod::Automatic, O);
    FAIL() << "three iterations returned an answer";
  } catch (const OptimizationError &E) {
    std::string What = E.what();
    EXPECT_NE(What.find("did not converge"), std::string::npos) << What;
    EXPECT_NE(What.find("MaxIterations"), std::string::npos) << What;
    EXPECT_GT(E.lastObjective(), 1e-3);
    EXPECT_GT(distance(E.lastIterate(), vec({1.0, 1.0})), 1e-3);
  }
  EXPECT_EQ(X, rosenbrockStart());
}

// A loose tolerance lets the library stop early and call it convergence;
// minimize() checks the first-order conditions and says so instead.
TEST(Optimize, AStopShortOfAFirstOrderPointIsAnError) {
  OptimizationProblem P(2);
  P.setObjective(Rosenbrock);
  OptimizationOptions O;
  O.FunctionTolerance = 1e-2;
  O.ParameterTolerance = 1e-2;
  for (OptimizationMethod M :
       {OptimizationMethod::LBFGS, OptimizationMethod::SLSQP}) {
    VectorXd X = rosenbrockStart();
    try {
      oce::minimize(P, X, M, O);
      FAIL() << oce::methodName(M) << " returned an answer";
    } catch (const OptimizationError &E) {
      EXPECT_NE(std::string(E.what()).find("stopped short of a first-order"),
                std::string::npos)
          << E.what();
    }
  }
}

TEST(Optimize, AnEvaluationLimitIsAnError) {
  OptimizationProblem P = hs071();
  OptimizationOptions O;
  O.MaxEvaluations = 3;
  VectorXd X = vec({1.0, 5.0, 5.0, 1.0});
  try {
    oce::minimize(P, X, OptimizationMethod::Automatic, O);
    FAIL() << "three evaluations returned an answer";
  } catch (const OptimizationError &E) {
    std::string What = E.what();
    EXPECT_NE(What.find("3 evaluations"), std::string::npos) << What;
    EXPECT_NE(What.find("constraint violation"), std::string::npos) << What;
  }
}

TEST(Optimize, LevenbergMarquardtIterationLimit) {
  OptimizationProblem P(2);
  P.setResiduals(RosenbrockResiduals);
  OptimizationOptions O;
  O.MaxIterations = 2;
  VectorXd X = rosenbrockStart();
  EXPECT_THROW(oce::minimize(P, X, OptimizationMethod::Automatic, O),
               OptimizationError);
}

TEST(Optimize, AnExceptionFromTheUserFunctionComesThrough) {
  int Calls = 0;
  std::function<double(const VectorXd &)> F = [&Calls](const VectorXd &X) {
    if (++Calls > 5)
      throw std::domain_error("user function gave up");
    return Rosenbrock(X);
  };
  OptimizationProblem P(2);
  P.setObjective(F);
  for (OptimizationMethod M :
       {OptimizationMethod::LBFGS, OptimizationMethod::SLSQP,
        OptimizationMethod::AugmentedLagrangian, OptimizationMethod::COBYLA}) {
    Calls = 0;
    VectorXd X = rosenbrockStart();
    EXPECT_THROW(oce::minimize(P, X, M), std::domain_error)
        << oce::methodName(M);
  }
  std::function<VectorXd(const VectorXd &)> R = [&Calls](const VectorXd &X) {
    if (++Calls > 5)
      throw std::domain_error("user function gave up");
    return VectorXd(RosenbrockResiduals(X));
  };
  OptimizationProblem Q(2);
  Q.setResiduals(R);
  Calls = 0;
  VectorXd X = rosenbrockStart();
  EXPECT_THROW(oce::minimize(Q, X), std::domain_error);
}

//===- Mis-specified problems ---------------------------------------------===//

template <typename Body> std::string errorOf(Body B) {
  try {
    B();
  } catch (const OptimizationError &E) {
    return std::string("OptimizationError: ") + E.what();
  } catch (const oce::Error &E) {
    return E.what();
  }
  return "no error";
}

TEST(Optimize, MisSizedInputNamesTheSizes) {
  OptimizationProblem P(2);
  P.setObjective(Rosenbrock);
  std::string E =
      errorOf([&] { P.setBounds(VectorXd::Zero(3), VectorXd::Ones(2)); });
  EXPECT_NE(E.find("2 variables"), std::string::npos) << E;
  EXPECT_NE(E.find("3 (lower)"), std::string::npos) << E;
  E = errorOf([&] {
    P.addLinearConstraints(MatrixXd::Ones(1, 3), vec({0.0}), vec({1.0}));
  });
  EXPECT_NE(E.find("1x3"), std::string::npos) << E;
  E = errorOf([&] {
    P.addLinearConstraints(MatrixXd::Ones(2, 2), vec({0.0}), vec({1.0}));
  });
  EXPECT_NE(E.find("2 rows"), std::string::npos) << E;
  E = errorOf([&] {
    VectorXd X = vec({1.0, 2.0, 3.0});
    oce::minimize(P, X);
  });
  EXPECT_NE(E.find("start x has 3"), std::string::npos) << E;

  OptimizationProblem Q(2);
  Q.setObjective(Rosenbrock);
  Q.addConstraints([](const auto &X) { return X[0]; }, vec({0.0, 0.0}),
                   vec({1.0, 1.0}));
  E = errorOf([&] {
    VectorXd X = rosenbrockStart();
    oce::minimize(Q, X);
  });
  EXPECT_NE(E.find("returns 1 values but has 2 bounds"), std::string::npos)
      << E;
}

TEST(Optimize, ContradictoryBoundsAreRejectedWhenGiven) {
  OptimizationProblem P(2);
  std::string E = errorOf([&] {
    P.setBounds(vec({0.0, 1.0}), vec({1.0, 0.0}));
  });
  EXPECT_NE(E.find("row 1"), std::string::npos) << E;
  EXPECT_EQ(E.find("OptimizationError"), std::string::npos) << E;
}

TEST(Optimize, AMethodMustSuitTheProblemClass) {
  OptimizationProblem Scalar(2);
  Scalar.setObjective(Rosenbrock);
  VectorXd X = rosenbrockStart();
  std::string E = errorOf([&] {
    oce::minimize(Scalar, X, OptimizationMethod::LevenbergMarquardt);
  });
  EXPECT_NE(E.find("needs a least-squares objective"), std::string::npos) << E;

  OptimizationProblem Bounded = hs038();
  X = VectorXd::Zero(4);
  E = errorOf([&] { oce::minimize(Bounded, X, OptimizationMethod::LBFGS); });
  EXPECT_NE(E.find("handles no bounds"), std::string::npos) << E;

  OptimizationProblem Squares(3);
  Squares.setResiduals([](const auto &X) { return X; });
  MatrixXd A = MatrixXd::Ones(1, 3);
  Squares.addLinearEquality(A, vec({1.0}));
  VectorXd Y = VectorXd::Zero(3);
  E = errorOf([&] { oce::minimize(Squares, Y, OptimizationMethod::Dogleg); });
  EXPECT_NE(E.find("no general constraints"), std::string::npos) << E;
  // ... while the default takes it to SLSQP: min 1/2 |x|^2, sum x = 1.
  OptimizationResult R = oce::minimize(Squares, Y);
  EXPECT_EQ(R.Method, OptimizationMethod::SLSQP);
  EXPECT_LT(distance(Y, VectorXd::Constant(3, 1.0 / 3.0)), 1e-8);
}

TEST(Optimize, NoObjectiveOrANonFiniteStartIsAnError) {
  OptimizationProblem P(1);
  VectorXd X = vec({1.0});
  EXPECT_NE(errorOf([&] { oce::minimize(P, X); }).find("no objective"),
            std::string::npos);
  P.setObjective([](const auto &X) {
    using std::log;
    return log(X[0]);
  });
  X[0] = -1.0;
  EXPECT_NE(errorOf([&] { oce::minimize(P, X); }).find("not finite"),
            std::string::npos);
  EXPECT_THROW(OptimizationProblem(0), oce::Error);
}

} // namespace
