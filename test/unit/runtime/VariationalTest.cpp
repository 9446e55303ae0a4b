//===- VariationalTest.cpp - Discretised curves against closed forms ------===//

#include "oce/approaches/Variational.h"
#include "oce/core/Error.h"
#include "oce/generic/Roots.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using oce::VariationalProblem;
using oce::VariationalResult;

constexpr double G = 9.81;

// The shortest curve between two points is the straight line, from a
// start that is not.
TEST(Variational, ShortestCurveIsStraight) {
  VariationalProblem P(0.0, 1.0, 2.0, 0.5, 40);
  P.setIntegrand([](double, const auto &, const auto &YP) {
    using std::sqrt;
    return sqrt(1.0 + YP * YP);
  });
  P.setInitialCurve([](double X) { return 1.0 - 0.25 * X + std::sin(X); });
  VariationalResult R = P.minimize();
  EXPECT_EQ(R.Optimizer.Method, oce::OptimizationMethod::BFGS);
  for (std::size_t I = 0; I < R.X.size(); ++I)
    EXPECT_NEAR(R.Y[I], 1.0 - 0.25 * R.X[I], 1e-7);
  EXPECT_NEAR(R.Functional, std::hypot(2.0, 0.5), 1e-12);
  EXPECT_NEAR(R(1.0), 0.75, 1e-7);
  // The curve as a layer-5 path.
  oce::LinPath Path = R.path();
  EXPECT_NEAR(Path.length(), std::hypot(2.0, 0.5), 1e-12);
  EXPECT_NEAR(Path.position(1.0).y(), 0.75, 1e-7);
}

// Two-point Gauss-Legendre is exact for F cubic along a segment.
TEST(Variational, QuadratureIsExactForCubics) {
  VariationalProblem P(0.0, 0.0, 1.0, 1.0, 3);
  P.setIntegrand(
      [](double X, const auto &Y, const auto &YP) { return X * Y * Y + YP; });
  // y = x at the nodes: integral of x^3 + 1 = 5 / 4.
  EXPECT_NEAR(P.functional({0.0, 1.0 / 3, 2.0 / 3, 1.0}), 1.25, 1e-15);
  P.setQuadraturePoints(1); // the midpoint rule is not
  EXPECT_GT(std::fabs(P.functional({0.0, 1.0 / 3, 2.0 / 3, 1.0}) - 1.25), 1e-3);
}

/// The cycloid from (0, 0) to a run X and a depth Y: its parameter at the
/// end, its radius and the time of descent.
struct Cycloid {
  double Phi1, A, Time;
  Cycloid(double X, double Y) {
    Phi1 = oce::find_root(
               [&](double P) {
                 return (P - std::sin(P)) / (1.0 - std::cos(P)) - X / Y;
               },
               1e-6, 2.0 * M_PI - 1e-6)
               .Root;
    A = Y / (1.0 - std::cos(Phi1));
    Time = Phi1 * std::sqrt(A / G);
  }
  /// The run at depth y (on the descending half).
  double run(double Y) const {
    const double P = std::acos(1.0 - Y / A);
    return A * (P - std::sin(P));
  }
};

struct Measured {
  double TimeError, ShapeError;
};

// The brachistochrone with the depth u as the independent variable and the
// run x(u) as the curve (x is a function of u while the cycloid descends),
// T = integral of sqrt(1 + x'^2) / sqrt(2 g u) du; with u = s^2 the
// singularity at the start goes: T = integral of sqrt((4 + (x_s / s)^2) /
// (2 g)) ds over s in [0, sqrt(depth)] (x ~ s^3 at the start).
Measured brachistochrone(int N) {
  const double X = 1.0, Y = 1.0;
  VariationalProblem P(0.0, 0.0, std::sqrt(Y), X, N);
  P.setIntegrand([](double S, const auto &, const auto &XS) {
    using std::sqrt;
    return sqrt((4.0 + XS * XS / (S * S)) / (2.0 * G));
  });
  VariationalResult R = P.minimize();
  const Cycloid C(X, Y);
  double Shape = 0.0;
  for (std::size_t I = 0; I < R.X.size(); ++I)
    Shape = std::max(Shape, std::fabs(R.Y[I] - C.run(R.X[I] * R.X[I])));
  return {std::fabs(R.Functional / C.Time - 1.0), Shape};
}

TEST(Variational, BrachistochroneIsTheCycloid) {
  const Measured Coarse = brachistochrone(50), Fine = brachistochrone(100);
  EXPECT_LT(Fine.TimeError, 1e-4);
  EXPECT_LT(Fine.ShapeError, 1e-3);
  // Second order in the number of segments.
  EXPECT_GT(Coarse.TimeError / Fine.TimeError, 3.0);
  EXPECT_GT(Coarse.ShapeError / Fine.ShapeError, 3.0);
}

/// A chain of length Len hung between (-1, 0) and (1, 0): potential energy
/// integral of y sqrt(1 + y'^2) at fixed length.
Measured catenary(int N, double *Sag = nullptr) {
  const double Len = 3.0;
  VariationalProblem P(-1.0, 0.0, 1.0, 0.0, N);
  P.setIntegrand([](double, const auto &Y, const auto &YP) {
    using std::sqrt;
    return Y * sqrt(1.0 + YP * YP);
  });
  P.addIntegralConstraint(
      [](double, const auto &, const auto &YP) {
        using std::sqrt;
        return sqrt(1.0 + YP * YP);
      },
      Len);
  P.setInitialCurve([](double X) { return -(1.0 - X * X); });
  VariationalResult R = P.minimize();
  EXPECT_EQ(R.Optimizer.Method, oce::OptimizationMethod::SLSQP);
  EXPECT_NEAR(R.Constraints.at(0), Len, 1e-8);
  // y = a cosh(x / a) + c with 2 a sinh(1 / a) = Len, y(1) = 0.
  const double A =
      oce::find_root([&](double A) { return 2 * A * std::sinh(1 / A) - Len; },
                     0.1, 10.0)
          .Root;
  const double C = -A * std::cosh(1.0 / A);
  double Shape = 0.0;
  for (std::size_t I = 0; I < R.X.size(); ++I)
    Shape =
        std::max(Shape, std::fabs(R.Y[I] - (A * std::cosh(R.X[I] / A) + C)));
  if (Sag)
    *Sag = -R(0.0);
  // The potential: integral of (a cosh + c) cosh dx over [-1, 1].
  const double Energy = A * (1.0 + 0.5 * A * std::sinh(2.0 / A)) + C * Len;
  return {std::fabs(R.Functional / Energy - 1.0), Shape};
}

TEST(Variational, CatenaryIsACosh) {
  double Sag = 0.0;
  const Measured Coarse = catenary(20), Fine = catenary(40, &Sag);
  EXPECT_GT(Sag, 0.9); // it hangs
  EXPECT_LT(Fine.ShapeError, 1e-3);
  EXPECT_LT(Fine.TimeError, 3e-4); // the potential energy (1.9e-4)
  EXPECT_GT(Coarse.ShapeError / Fine.ShapeError, 3.0);
}

TEST(Variational, BadInputIsAClearError) {
  EXPECT_THROW(VariationalProblem(0.0, 0.0, 1.0, 1.0, 1), oce::Error);
  EXPECT_THROW(VariationalProblem(1.0, 0.0, 0.0, 1.0, 10), oce::Error);
  EXPECT_THROW(VariationalProblem({0.0, 0.5, 0.5, 1.0}, 0.0, 1.0), oce::Error);
  EXPECT_THROW(VariationalProblem(0.0, NAN, 1.0, 1.0, 4), oce::Error);
  VariationalProblem P(0.0, 0.0, 1.0, 1.0, 4);
  EXPECT_THROW(P.minimize(), oce::Error); // no integrand
  EXPECT_THROW(P.setQuadraturePoints(7), oce::Error);
  P.setIntegrand([](double, const auto &Y, const auto &) { return Y; });
  EXPECT_THROW(P.functional({0.0, 1.0}), oce::Error);
  EXPECT_THROW(P.constraintIntegral(0, {0, 0, 0, 0, 0}), oce::Error);
  EXPECT_THROW(P.setInitialCurve([](double) { return NAN; }), oce::Error);
  EXPECT_THROW(VariationalProblem::gradedNodes(0.0, 1.0, 10, 0.5), oce::Error);
}

} // namespace
