//===- FailureModesTest.cpp - Failures that say where, what and what to do
//-===//
//
// Each test provokes one way a numerical method gives up and checks that the
// error says which method, where (the time, the step size, the object) and
// what to try (docs/failures.md lists these messages).
//
//===----------------------------------------------------------------------===//

#include "oce/approaches/OptPath.h"
#include "oce/approaches/StationRoute.h"
#include "oce/approaches/Variational.h"
#include "oce/generic/Dae.h"
#include "oce/generic/LinearSystem.h"
#include "oce/generic/Ode.h"
#include "oce/sequencing/EventGraph.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCore>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

using Eigen::VectorXd;
using oce::GenericOde;
using oce::OdeMethod;

/// The message of the OdeError that Run throws (a test failure if none).
template <typename F> std::string odeError(F Run) {
  try {
    Run();
  } catch (const oce::OdeError &E) {
    return E.what();
  }
  ADD_FAILURE() << "expected an OdeError";
  return "";
}

bool has(const std::string &S, const std::string &Part) {
  return S.find(Part) != std::string::npos;
}

/// y' = -10^4 (y - cos x): stiff, its solution follows cos x closely.
void stiff(double X, const VectorXd &Y, VectorXd &D) {
  D[0] = -1e4 * (Y[0] - std::cos(X));
}

TEST(OdeFailure, AStiffProblemOnAdamsRunsOutOfStepsAndSuggestsBDF) {
  for (OdeMethod M : {OdeMethod::Adams, OdeMethod::RungeKutta5}) {
    GenericOde Ode(M, 1, 0.0, stiff, 1e-6);
    Ode.setMaxSteps(200);
    VectorXd Y = VectorXd::Ones(1);
    const std::string E = odeError([&] { Ode.solveTo(10.0, Y); });
    EXPECT_TRUE(has(E, std::string("GenericOde (") + oce::methodName(M) +
                           ") failed at x = "))
        << E;
    EXPECT_TRUE(has(E, "on its way to 10, step size h = ")) << E;
    EXPECT_TRUE(has(E, "TOO_MUCH_WORK")) << E;
    EXPECT_TRUE(has(E, "the 200 steps allowed (setMaxSteps)")) << E;
    EXPECT_TRUE(has(E, "try OdeMethod::BDF")) << E;
    EXPECT_TRUE(has(E, "raise the limit with setMaxSteps")) << E;
  }
  // The advice is right: BDF does it in far fewer steps.
  GenericOde Bdf(OdeMethod::BDF, 1, 0.0, stiff, 1e-6);
  Bdf.setMaxSteps(200);
  VectorXd Y = VectorXd::Ones(1);
  Bdf.solveTo(10.0, Y);
  EXPECT_NEAR(Y[0], std::cos(10.0), 1e-3);
}

TEST(OdeFailure, TooMuchWorkOnBDFSuggestsTheLimitOrTheTolerance) {
  // A solution that oscillates fast: no method is cheap, BDF included.
  auto Fast = [](double X, const VectorXd &, VectorXd &D) {
    D[0] = std::cos(1e3 * X);
  };
  GenericOde Ode(OdeMethod::BDF, 1, 0.0, Fast, 1e-10);
  Ode.setMaxSteps(50);
  VectorXd Y = VectorXd::Zero(1);
  const std::string E = odeError([&] { Ode.solveTo(100.0, Y); });
  EXPECT_TRUE(has(E, "GenericOde (BDF) failed at x = ")) << E;
  EXPECT_TRUE(has(E, "the 50 steps allowed")) << E;
  EXPECT_TRUE(has(E, "loosen the tolerance")) << E;
  EXPECT_FALSE(has(E, "try OdeMethod::BDF")) << E; // it is BDF already
}

TEST(OdeFailure, AnImpossibleToleranceSaysToLoosenIt) {
  auto Grow = [](double, const VectorXd &Y, VectorXd &D) { D = Y; };
  GenericOde Ode(OdeMethod::Adams, 1, 0.0, Grow, 1e-30);
  VectorXd Y = VectorXd::Ones(1);
  const std::string E = odeError([&] { Ode.solveTo(1.0, Y); });
  EXPECT_TRUE(has(E, "GenericOde (Adams) failed at x = ")) << E;
  EXPECT_TRUE(has(E, "TOO_MUCH_ACC")) << E;
  EXPECT_TRUE(has(E, "the tolerance is below what double precision allows"))
      << E;
  EXPECT_TRUE(has(E, "loosen it")) << E;
}

TEST(OdeFailure, ADiscontinuityCollapsesTheStepAndTheErrorSaysSo) {
  // f jumps from 0 to 10^20 at x = 0.5 (in x): the error test keeps
  // failing across the jump and the step size shrinks below what x can
  // resolve. Or f jumps by 2 10^12 whenever y crosses 0 (in y): the steps
  // chatter across y = 0 with a step size that collapses. Either way the
  // steps run out.
  auto InX = [](double X, const VectorXd &, VectorXd &D) {
    D[0] = X < 0.5 ? 0.0 : 1e20;
  };
  auto InY = [](double, const VectorXd &Y, VectorXd &D) {
    D[0] = Y[0] < 0 ? 1e12 : -1e12;
  };
  for (OdeMethod M :
       {OdeMethod::Adams, OdeMethod::BDF, OdeMethod::RungeKutta5}) {
    for (bool JumpInX : {true, false}) {
      GenericOde Ode(M, 1, 0.0, JumpInX ? oce::OdeFunction(InX) : InY, 1e-8);
      Ode.setMaxSteps(5000);
      VectorXd Y = VectorXd::Ones(1);
      const std::string E = odeError([&] { Ode.solveTo(1.0, Y); });
      EXPECT_TRUE(has(E, std::string("GenericOde (") + oce::methodName(M) +
                             ") failed at x = " + (JumpInX ? "0.5 " : "")))
          << E;
      EXPECT_TRUE(has(E, "TOO_MUCH_WORK")) << E;
      EXPECT_TRUE(has(E, " error-test failures)")) << E;
      if (JumpInX) // a jump in y chatters without failing the test
        EXPECT_FALSE(has(E, "(0 error-test failures)")) << E;
      EXPECT_TRUE(has(E, "with the step size collapsed beside x")) << E;
      EXPECT_TRUE(has(E, "f is probably discontinuous here")) << E;
      EXPECT_FALSE(has(E, "try OdeMethod::BDF")) << E; // not stiffness
    }
  }
}

TEST(OdeFailure, OneStepAtATimeHasTheSameStepLimit) {
  // step() towards one XMax: the steps that creep up to the jump stop at
  // the limit instead of going on forever.
  auto InX = [](double X, const VectorXd &, VectorXd &D) {
    D[0] = X < 0.5 ? 0.0 : 1e20;
  };
  GenericOde Ode(OdeMethod::Adams, 1, 0.0, InX, 1e-8);
  Ode.setMaxSteps(3000);
  VectorXd Y = VectorXd::Ones(1);
  const std::string E = odeError([&] {
    for (int I = 0; I < 100000; ++I)
      Ode.step(1.0, Y);
  });
  EXPECT_TRUE(has(E, "GenericOde (Adams) failed at x = 0.5 on its way to 1"))
      << E;
  EXPECT_TRUE(has(E, "the 3000 steps allowed")) << E;
}

TEST(OdeFailure, TheStepLimitMustBePositive) {
  GenericOde Ode(1, 0.0, stiff, 1e-6);
  EXPECT_THROW(Ode.setMaxSteps(0), oce::OdeError);
  EXPECT_EQ(Ode.maxSteps(), 100000);
}

TEST(OdeFailure, InAnEventGraphTheFailureNamesTheGraphUnitAndTime) {
  // "wait" for 2 s, then "blow": f is NaN once the unit's local time
  // passes 0.5, at t = 2.5. The steps creep up to it, the step size
  // collapses, and the event graph stops with where.
  struct State {
    double Y = 1.0;
  } S;
  auto Model = [&S](bool Blows) {
    oce::OdeModel M;
    M.Size = 1;
    M.Get = [&S](VectorXd &Y) { Y[0] = S.Y; };
    M.Set = [&S](const VectorXd &Y) { S.Y = Y[0]; };
    M.F = [Blows](double T, const VectorXd &, VectorXd &D) {
      D[0] = Blows && T > 0.5 ? std::nan("") : 0.0;
    };
    return M;
  };
  oce::EventGraph G("blowup");
  oce::EventUnit &Wait =
      G.addUnit(std::make_unique<oce::OdeBehavior>("wait", Model(false)));
  oce::EventUnit &Blow =
      G.addUnit(std::make_unique<oce::OdeBehavior>("blow", Model(true)));
  G.start(Wait);
  G.transition(Wait, oce::Condition::after(2.0), Blow);
  const std::string E = odeError([&] { G.simulate(0.0, 5.0, 0.1); });
  EXPECT_TRUE(has(E, "event graph 'blowup', unit 'blow', stepping from t = "))
      << E;
  EXPECT_TRUE(has(E, "(entered at t = 2;")) << E;
  EXPECT_TRUE(has(E, "GenericOde (Adams) failed at x = 0.5")) << E;
  EXPECT_TRUE(has(E, "or NaN or undefined just beyond x")) << E;
}

TEST(DaeFailure, TooMuchWorkNamesTheStepLimit) {
  // y1' = y2, 0 = y2 - cos t (index 1) over 100 periods in 20 steps.
  oce::GenericDae Dae(
      2, 0.0,
      [](double T, const VectorXd &Y, const VectorXd &Yp, VectorXd &R) {
        R.resize(2);
        R << Yp[0] - Y[1], Y[1] - std::cos(T);
      },
      1e-10);
  Dae.setMaxSteps(20);
  EXPECT_THROW(Dae.setMaxSteps(-1), oce::DaeError);
  VectorXd Y(2), Yp(2);
  Y << 0, 1;
  Yp << 1, 0;
  try {
    Dae.solveTo(600.0, Y, Yp);
    ADD_FAILURE() << "expected a DaeError";
  } catch (const oce::DaeError &E) {
    const std::string W = E.what();
    EXPECT_TRUE(has(W, "GenericDae (IDA, BDF) failed at t = ")) << W;
    EXPECT_TRUE(has(W, "IDA_TOO_MUCH_WORK")) << W;
    EXPECT_TRUE(has(W, "the 20 steps allowed (setMaxSteps)")) << W;
    EXPECT_TRUE(has(W, "raise the limit with setMaxSteps")) << W;
  }
}

TEST(LinearSystemFailure, QRMethodsReportAConditionEstimate) {
  // diag(1, 1e-3, 1e-6), shuffled: condition 1e6 in any norm.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  A(0, 1) = 1e-3;
  A(1, 2) = 1;
  A(2, 0) = 1e-6;
  const VectorXd B = VectorXd::Ones(3);
  for (oce::LinearMethod M :
       {oce::LinearMethod::QR, oce::LinearMethod::LeastSquares,
        oce::LinearMethod::SparseQR}) {
    VectorXd X;
    oce::LinearSolveReport R =
        M == oce::LinearMethod::SparseQR
            ? oce::solve_linear_system(
                  Eigen::SparseMatrix<double>(A.sparseView()), X, B, M)
            : oce::solve_linear_system(A, X, B, M);
    EXPECT_NEAR(R.ConditionEstimate / 1e6, 1.0, 1e-9) << oce::methodName(M);
    EXPECT_LT((A * X - B).norm(), 1e-9) << oce::methodName(M);
  }
  // Rank 2 of 3: the error carries an estimate, and says it.
  Eigen::MatrixXd S = A;
  S.col(0) = S.col(1);
  for (oce::LinearMethod M :
       {oce::LinearMethod::QR, oce::LinearMethod::SparseQR}) {
    VectorXd X;
    try {
      if (M == oce::LinearMethod::SparseQR)
        oce::solve_linear_system(Eigen::SparseMatrix<double>(S.sparseView()), X,
                                 B, M);
      else
        oce::solve_linear_system(S, X, B, M);
      ADD_FAILURE() << "expected a SingularSystemError from "
                    << oce::methodName(M);
    } catch (const oce::SingularSystemError &E) {
      EXPECT_GT(E.conditionEstimate(), 1e12) << E.what();
      EXPECT_TRUE(has(E.what(), "condition estimate ")) << E.what();
      EXPECT_TRUE(has(E.what(), "rank 2 of 3 columns")) << E.what();
    }
  }
}

/// The message of the OptimizationError that Run throws, checked to name
/// the solver, the iterations and the final cost, and what to try.
template <typename F> std::string optimizationError(F Run) {
  try {
    Run();
  } catch (const oce::OptimizationError &E) {
    EXPECT_GT(E.lastIterate().size(), 0); // for a restart, not as an answer
    return E.what();
  }
  ADD_FAILURE() << "expected an OptimizationError";
  return "";
}

TEST(OptimizationFailure, ACurveOutOfIterationsIsAnErrorNotAnAnswer) {
  // The brachistochrone's integrand from a straight start: three BFGS
  // iterations are far too few.
  oce::VariationalProblem P(0.0, 0.0, 1.0, -0.6, 40);
  P.setIntegrand([](double, const auto &Y, const auto &YP) {
    using std::sqrt;
    return sqrt((1.0 + YP * YP) / (1e-3 - Y));
  });
  oce::OptimizationOptions O = oce::VariationalProblem::defaultOptions();
  O.MaxIterations = 3;
  const std::string E = optimizationError(
      [&] { P.minimize(oce::OptimizationMethod::Automatic, O); });
  EXPECT_TRUE(has(E, "minimize (BFGS, ")) << E;
  EXPECT_TRUE(has(E, "did not converge in 3 iterations (MaxIterations 3)"))
      << E;
  EXPECT_TRUE(has(E, "last iterate: objective ")) << E;
  EXPECT_TRUE(has(E, "raise OptimizationOptions::MaxIterations")) << E;
}

TEST(OptimizationFailure, AnOptimisedPathOutOfIterationsIsAnError) {
  oce::OptPathOptions O;
  O.Points = 20;
  O.Solver.MaxIterations = 2;
  O.Solver.MaxEvaluations = 5;
  const oce::LinPath Start(
      {oce::Vector3(-2, 0, 0), oce::Vector3(0, 1.6, 0), oce::Vector3(2, 0, 0)},
      {0.0, 1.0, 2.0});
  const std::string E = optimizationError([&] {
    oce::OptPath Path(Start,
                      {oce::Obstacle::cylinder(oce::Vector3(0, 0, 0),
                                               oce::Vector3(0, 0, 1), 1.0)},
                      O);
  });
  EXPECT_TRUE(has(E, "minimize (")) << E;
  EXPECT_TRUE(has(E, "last iterate: objective ")) << E;
  EXPECT_TRUE(has(E, "constraint violation ")) << E;
  EXPECT_TRUE(has(E, "raise OptimizationOptions::Max")) << E;
}

TEST(OptimizationFailure, ASmoothRouteOutOfIterationsIsAnError) {
  const std::vector<oce::Vector3> Stations{
      oce::Vector3(0, 0, 0), oce::Vector3(1, 2, 0), oce::Vector3(3, 1, 0),
      oce::Vector3(2, -1, 0), oce::Vector3(4, 3, 0)};
  oce::SmoothRouteOptions O;
  O.Solver.MaxIterations = 1;
  O.Solver.MaxEvaluations = 2;
  const std::string E = optimizationError([&] {
    oce::SmoothRoute Route(Stations, {0, 1, 2, 3, 4}, O);
  });
  EXPECT_TRUE(has(E, "minimize (")) << E;
  EXPECT_TRUE(has(E, "last iterate: objective ")) << E;
}

} // namespace
