//===- DaeTest.cpp - GenericDae against analytic and published answers ----===//

#include "oce/generic/Dae.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Eigen::VectorXd;
using oce::DaeError;
using oce::DaeInitialization;
using oce::DaeVariable;
using oce::GenericDae;

// The Robertson kinetics DAE of SUNDIALS' idaRoberts_dns example, written
// for any scalar type (so its iteration matrix is exact, as the example's
// hand-written one is).
auto Robertson = [](double, const auto &Y, const auto &Yp) {
  using T = typename std::decay_t<decltype(Y)>::Scalar;
  oce::VectorX<T> R(3);
  R[0] = -0.04 * Y[0] + 1.0e4 * Y[1] * Y[2] - Yp[0];
  R[1] = 0.04 * Y[0] - 1.0e4 * Y[1] * Y[2] - 3.0e7 * Y[1] * Y[1] - Yp[1];
  R[2] = Y[0] + Y[1] + Y[2] - 1.0;
  return R;
};

/// idaRoberts_dns.out: t, y1, y2, y3 as printed (%12.4e), the root stops
/// marked with the root function that fired (-1 for an output time).
struct RobertsonRow {
  double T, Y[3];
  int Root;
};
const RobertsonRow RobertsonOut[] = {
    {2.6402e-01, {9.8997e-01, 3.4706e-05, 1.0000e-02}, 1},
    {4.0000e-01, {9.8517e-01, 3.3864e-05, 1.4794e-02}, -1},
    {4.0000e+00, {9.0553e-01, 2.2406e-05, 9.4452e-02}, -1},
    {4.0000e+01, {7.1579e-01, 9.1838e-06, 2.8420e-01}, -1},
    {4.0000e+02, {4.5044e-01, 3.2218e-06, 5.4956e-01}, -1},
    {4.0000e+03, {1.8320e-01, 8.9444e-07, 8.1680e-01}, -1},
    {4.0000e+04, {3.8992e-02, 1.6221e-07, 9.6101e-01}, -1},
    {4.0000e+05, {4.9369e-03, 1.9842e-08, 9.9506e-01}, -1},
    {4.0000e+06, {5.1674e-04, 2.0684e-09, 9.9948e-01}, -1},
    {2.0788e+07, {1.0000e-04, 4.0004e-10, 9.9990e-01}, 0},
    {4.0000e+07, {5.2009e-05, 2.0805e-10, 9.9995e-01}, -1},
    {4.0000e+08, {5.2012e-06, 2.0805e-11, 9.9999e-01}, -1},
    {4.0000e+09, {5.1850e-07, 2.0740e-12, 1.0000e+00}, -1},
    {4.0000e+10, {4.8641e-08, 1.9456e-13, 1.0000e+00}, -1},
};
const double RobertsonATol[3] = {1e-8, 1e-6, 1e-6};

/// The example's tolerances and root functions (y1 = 1e-4, y3 = 0.01).
void setUpRobertson(GenericDae &Dae) {
  VectorXd ATol(3);
  ATol << RobertsonATol[0], RobertsonATol[1], RobertsonATol[2];
  Dae.setTolerances(1e-4, ATol);
  Dae.setRootFunction(
      2, [](double, const VectorXd &Y, const VectorXd &, VectorXd &G) {
        G.resize(2);
        G << Y[0] - 1e-4, Y[2] - 0.01;
      });
}

/// Half a unit in the last of the 5 significant digits printed by %12.4e.
double printedUnit(double Printed) {
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::fabs(Printed))) - 4);
}

/// Runs the example's output loop, checking each stop against the printed
/// row: within half a printed unit plus Scale times the tolerances asked
/// for (rtol |y| + atol).
void runRobertson(GenericDae &Dae, VectorXd &Y, VectorXd &Yp, double Scale) {
  double Out = 0.4;
  for (const RobertsonRow &R : RobertsonOut) {
    double T = Out;
    bool Root = Dae.solve(T, Y, Yp);
    std::string At = "t = " + std::to_string(R.T);
    ASSERT_EQ(Root, R.Root >= 0) << At;
    if (Root) {
      EXPECT_EQ(Dae.rootsFound()[static_cast<size_t>(R.Root)], R.Root ? 1 : -1)
          << At;
      EXPECT_NEAR(T, R.T, printedUnit(R.T) + Scale * 1e-4 * R.T) << At;
    } else {
      EXPECT_EQ(T, Out);
      Out *= 10.0;
    }
    for (int I = 0; I < 3; ++I)
      EXPECT_NEAR(Y[I], R.Y[I],
                  printedUnit(R.Y[I]) +
                      Scale * (1e-4 * std::fabs(R.Y[I]) + RobertsonATol[I]))
          << "y" << I + 1 << " at " << At;
  }
}

TEST(GenericDae, RobertsonReproducesTheSundialsExample) {
  // The example's own start: consistent y' given, its tolerances, an exact
  // iteration matrix (AD here, hand-written there). The run is the same
  // run: every printed digit and the statistics.
  GenericDae Dae(3, 0.0, Robertson, 1e-4);
  setUpRobertson(Dae);
  Dae.setInitialization(DaeInitialization::Consistent);
  EXPECT_EQ(Dae.jacobianMethod(), oce::Differentiation::Automatic);
  VectorXd Y(3), Yp(3);
  Y << 1.0, 0.0, 0.0;
  Yp << -0.04, 0.04, 0.0;
  runRobertson(Dae, Y, Yp, 0.0);
  // idaRoberts_dns.out's final statistics.
  oce::DaeStatistics S = Dae.statistics();
  EXPECT_EQ(S.Steps, 362);
  EXPECT_EQ(S.ErrorTestFailures, 15);
  EXPECT_EQ(S.JacobianEvaluations, 60);
  EXPECT_EQ(S.ResidualEvaluations, 537);
  EXPECT_EQ(S.LastOrder, 2);
}

TEST(GenericDae, RobertsonFromInconsistentDerivatives) {
  GenericDae Dae(3, 0.0, Robertson, 1e-4);
  setUpRobertson(Dae);
  VectorXd Y(3), Yp(3);
  Y << 1.0, 0.0, 0.0;
  Yp << 0.0, 0.0, 0.0; // inconsistent
  VectorXd Y0 = Y, Yp0 = Yp;
  Dae.makeConsistent(Y0, Yp0, 0.4);
  // y3 read off as algebraic (F does not depend on y3'), y1, y2 given.
  std::vector<DaeVariable> Types = {DaeVariable::Differential,
                                    DaeVariable::Differential,
                                    DaeVariable::Algebraic};
  EXPECT_EQ(Dae.variableTypes(), Types);
  EXPECT_EQ(Y0, Y); // y3 = 0 is consistent already
  // IDACalcIC's Newton iteration stops at its tolerance, relative to the
  // error weights: y' = (-0.04, 0.04, 0) to rtol (measured: 1.6e-5
  // relative).
  EXPECT_NEAR(Yp0[0], -0.04, 1e-4 * 0.04);
  EXPECT_NEAR(Yp0[1], 0.04, 1e-4 * 0.04);
  EXPECT_NEAR(Yp0[2], 0.0, 1e-10);
  // From here the steps differ from the example's (y'(0) differs in the
  // fifth digit), so the runs agree within the tolerances: measured, to the
  // printed digits up to t = 4e5, then y within 1.1 (rtol |y| + atol) and
  // the second root's time within 6.2 rtol (relative). Asserted within 10
  // times the tolerances (the global error either run may have), as for
  // CVODE in OdeTest.
  runRobertson(Dae, Y, Yp, 10.0);
}

TEST(GenericDae, DifferenceQuotientsAgreeWithTheExactJacobian) {
  GenericDae Exact(3, 0.0, Robertson, 1e-4);
  GenericDae Quotients(3, 0.0, Robertson, 1e-4);
  Quotients.setJacobian(oce::DaeJacobian::DifferenceQuotient);
  EXPECT_EQ(Quotients.jacobianMethod(), oce::Differentiation::FiniteDifference);
  setUpRobertson(Exact);
  setUpRobertson(Quotients);
  VectorXd Y1(3), Yp1 = VectorXd::Zero(3);
  Y1 << 1.0, 0.0, 0.0;
  VectorXd Y2 = Y1, Yp2 = Yp1;
  for (double T : {0.4, 40.0, 4.0e4, 4.0e7}) {
    Exact.solveTo(T, Y1, Yp1);
    Quotients.solveTo(T, Y2, Yp2);
    // Both solve to rtol 1e-4 with different steps: they agree within ten
    // times the tolerances (the global error of either).
    EXPECT_NEAR(Y2[0], Y1[0], 1e-3 * Y1[0] + 1e-7) << "t = " << T;
    EXPECT_NEAR(Y2[1], Y1[1], 1e-3 * Y1[1] + 1e-5) << "t = " << T;
    EXPECT_NEAR(Y2[2], Y1[2], 1e-3 * Y1[2] + 1e-5) << "t = " << T;
  }
  EXPECT_GT(Quotients.statistics().JacobianEvaluations, 0);
}

// y1' = y2, 0 = y2 - cos t: y1 = sin t, y2 = cos t from y1(0) = 0. Written
// for doubles only: IDA's difference quotients, types read off by central
// differences.
void sineDae(double T, const VectorXd &Y, const VectorXd &Yp, VectorXd &R) {
  R.resize(2);
  R << Yp[0] - Y[1], Y[1] - std::cos(T);
}

TEST(GenericDae, IndexOneDaeMatchesItsAnalyticSolution) {
  GenericDae Dae(2, 0.0, sineDae, 1e-10);
  EXPECT_EQ(Dae.jacobianMethod(), oce::Differentiation::FiniteDifference);
  VectorXd Y = VectorXd::Zero(2), Yp = VectorXd::Zero(2);
  Dae.makeConsistent(Y, Yp, 1.0);
  // y2 is algebraic: computed, and y1' with it.
  EXPECT_EQ(Dae.variableTypes()[1], DaeVariable::Algebraic);
  EXPECT_NEAR(Y[0], 0.0, 1e-14); // given: kept
  EXPECT_NEAR(Y[1], 1.0, 1e-8);
  EXPECT_NEAR(Yp[0], 1.0, 1e-8);
  for (double T : {1.0, 2.0, 5.0, 10.0}) {
    Dae.solveTo(T, Y, Yp);
    EXPECT_NEAR(Y[0], std::sin(T), 1e-6) << "t = " << T;
    EXPECT_NEAR(Y[1], std::cos(T), 1e-6) << "t = " << T;
    EXPECT_NEAR(Yp[0], std::cos(T), 1e-6) << "t = " << T;
  }
  EXPECT_DOUBLE_EQ(Dae.t(), 10.0);
}

TEST(GenericDae, InitialValuesFromTheDerivatives) {
  // y1' + y1 - y2 = 0, y2 - cos t = 0, given y'(0) = (1, 0): y(0) = (0, 1)
  // and y1 = (cos t + sin t - exp(-t)) / 2.
  auto F = [](double T, const auto &Y, const auto &Yp) {
    using S = typename std::decay_t<decltype(Y)>::Scalar;
    oce::VectorX<S> R(2);
    R << Yp[0] + Y[0] - Y[1], Y[1] - std::cos(T);
    return R;
  };
  GenericDae Dae(2, 0.0, F, 1e-10);
  Dae.setInitialization(DaeInitialization::GivenDerivatives);
  VectorXd Y(2), Yp(2);
  Y << 0.3, -2.0; // a guess only
  Yp << 1.0, 0.0;
  Dae.makeConsistent(Y, Yp, 1.0);
  EXPECT_NEAR(Y[0], 0.0, 1e-9);
  EXPECT_NEAR(Y[1], 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(Yp[0], 1.0); // given: kept
  Dae.solveTo(3.0, Y, Yp);
  EXPECT_NEAR(Y[0], (std::cos(3.0) + std::sin(3.0) - std::exp(-3.0)) / 2, 1e-7);
}

TEST(GenericDae, PendulumInIndexOneFormKeepsItsLength) {
  // Positions x, y, velocities u, v of a unit pendulum, and the multiplier
  // lambda fixed by the constraint differentiated twice:
  //   x' = u, y' = v, u' = -lambda x, v' = -lambda y - g,
  //   0 = lambda (x^2 + y^2) - (u^2 + v^2) + g y.
  // Only the acceleration-level constraint is enforced, so |r| - 1 and
  // r . v drift with the integration error; they must stay small.
  const double Gravity = 9.81;
  auto F = [Gravity](double, const auto &Z, const auto &Zp) {
    using S = typename std::decay_t<decltype(Z)>::Scalar;
    oce::VectorX<S> R(5);
    R[0] = Zp[0] - Z[2];
    R[1] = Zp[1] - Z[3];
    R[2] = Zp[2] + Z[4] * Z[0];
    R[3] = Zp[3] + Z[4] * Z[1] + Gravity;
    R[4] = Z[4] * (Z[0] * Z[0] + Z[1] * Z[1]) - (Z[2] * Z[2] + Z[3] * Z[3]) +
           Gravity * Z[1];
    return R;
  };
  GenericDae Dae(5, 0.0, F, 1e-10);
  const double Theta = 0.5;
  VectorXd Z(5), Zp = VectorXd::Zero(5);
  Z << std::sin(Theta), -std::cos(Theta), 0.0, 0.0, 0.0; // lambda unknown
  double Energy0 = Gravity * Z[1];
  VectorXd Z0 = Z, Zp0 = Zp;
  Dae.makeConsistent(Z0, Zp0, 0.1);
  // At rest the rod's tension balances gravity: lambda = g cos(theta).
  EXPECT_NEAR(Z0[4], Gravity * std::cos(Theta), 1e-8);
  EXPECT_NEAR(Zp0[2], -Z0[4] * Z0[0], 1e-8);
  Z = Z0;
  Zp = Zp0;
  double WorstLength = 0, WorstNormal = 0, WorstEnergy = 0;
  for (int I = 1; I <= 100; ++I) {
    Dae.solveTo(0.1 * I, Z, Zp);
    double Length = Z[0] * Z[0] + Z[1] * Z[1];
    WorstLength = std::max(WorstLength, std::fabs(Length - 1.0));
    WorstNormal = std::max(WorstNormal, std::fabs(Z[0] * Z[2] + Z[1] * Z[3]));
    double Energy = 0.5 * (Z[2] * Z[2] + Z[3] * Z[3]) + Gravity * Z[1];
    WorstEnergy = std::max(WorstEnergy, std::fabs(Energy - Energy0));
  }
  EXPECT_EQ(Dae.variableTypes()[4], DaeVariable::Algebraic);
  // Measured over 10 s (about 4.9 periods) at rtol = atol = 1e-10: |r|^2 - 1
  // up to 4.7e-8, r . v up to 6.9e-9, the energy up to 2.2e-7 (see
  // docs/numerics.md); asserted with a margin of 4.
  EXPECT_LT(WorstLength, 2e-7);
  EXPECT_LT(WorstNormal, 3e-8);
  EXPECT_LT(WorstEnergy, 1e-6);
}

TEST(GenericDae, DenseOutputInsideTheLastStep) {
  GenericDae Dae(2, 0.0, sineDae, 1e-10);
  VectorXd Y = VectorXd::Zero(2), Yp = VectorXd::Zero(2);
  EXPECT_THROW(Dae.value(0.0), DaeError); // nothing integrated
  Dae.solveTo(1.0, Y, Yp);
  oce::DaeStatistics S = Dae.statistics();
  ASSERT_GT(S.LastStep, 0);
  // IDA stepped past t = 1 and interpolated; its last step ends at
  // IntegratorTime.
  EXPECT_GE(S.IntegratorTime, 1.0);
  double Inside = S.IntegratorTime - 0.5 * S.LastStep;
  VectorXd Z = Dae.value(Inside);
  EXPECT_NEAR(Z[0], std::sin(Inside), 1e-8);
  EXPECT_NEAR(Z[1], std::cos(Inside), 1e-8);
  EXPECT_NEAR(Dae.derivative(Inside)[0], std::cos(Inside), 1e-6);
  EXPECT_THROW(Dae.value(0.0), DaeError); // long before the last step
}

TEST(GenericDae, RootsAreLocated) {
  // sin t falls through zero at pi and rises at 2 pi.
  GenericDae Dae(2, 0.0, sineDae, 1e-10);
  Dae.setRootFunction(
      1, [](double, const VectorXd &Y, const VectorXd &, VectorXd &G) {
        G.resize(1);
        G << Y[0];
      });
  VectorXd Y = VectorXd::Zero(2), Yp = VectorXd::Zero(2);
  Y[0] = 0.5;      // start off the root: y1 = 0.5 + sin t ...
  double T = 10.0; // ... falls through zero at 7 pi / 6
  ASSERT_TRUE(Dae.solve(T, Y, Yp));
  EXPECT_NEAR(T, 7 * M_PI / 6, 1e-8);
  EXPECT_EQ(Dae.rootsFound()[0], -1);
  EXPECT_NEAR(Y[0], 0.0, 1e-8);
  T = 10.0;
  ASSERT_TRUE(Dae.solve(T, Y, Yp)); // and rises at 11 pi / 6
  EXPECT_NEAR(T, 11 * M_PI / 6, 1e-8);
  EXPECT_EQ(Dae.rootsFound()[0], 1);
  T = 10.0;
  ASSERT_TRUE(Dae.solve(T, Y, Yp)); // falls again at 7 pi / 6 + 2 pi
  EXPECT_NEAR(T, 7 * M_PI / 6 + 2 * M_PI, 1e-8);
}

TEST(GenericDae, ChangingYRestartsConsistently) {
  GenericDae Dae(2, 0.0, sineDae, 1e-10);
  VectorXd Y = VectorXd::Zero(2), Yp = VectorXd::Zero(2);
  Dae.solveTo(1.0, Y, Yp);
  Y << 5.0, 0.0; // a reset of y1 as after an event; y2 now inconsistent
  Dae.solveTo(2.0, Y, Yp);
  EXPECT_NEAR(Y[0], 5.0 + std::sin(2.0) - std::sin(1.0), 1e-7);
  EXPECT_NEAR(Y[1], std::cos(2.0), 1e-7);
}

TEST(GenericDae, SaveAndRestore) {
  GenericDae Dae(2, 0.0, sineDae, 1e-10);
  VectorXd Y = VectorXd::Zero(2), Yp = VectorXd::Zero(2);
  Dae.solveTo(1.0, Y, Yp);
  oce::StateArchive At1 = Dae.snapshot();
  Dae.solveTo(5.0, Y, Yp);
  Dae.rollback(At1);
  EXPECT_DOUBLE_EQ(Dae.t(), 1.0);
  Y = Dae.state();
  Yp = Dae.stateDerivative();
  EXPECT_NEAR(Y[1], std::cos(1.0), 1e-8);
  Dae.solveTo(2.0, Y, Yp);
  EXPECT_NEAR(Y[0], std::sin(2.0), 1e-7);
}

std::string messageOf(GenericDae &Dae, VectorXd Y, VectorXd Yp, double T) {
  try {
    Dae.solveTo(T, Y, Yp);
  } catch (const DaeError &E) {
    return E.what();
  }
  ADD_FAILURE() << "expected a DaeError";
  return "";
}

TEST(GenericDae, ASingularIterationMatrixIsReported) {
  // y2 appears in no equation: dF/dy + cj dF/dy' has a zero column.
  GenericDae Dae(
      2, 0.0,
      [](double T, const VectorXd &Y, const VectorXd &Yp, VectorXd &R) {
        R.resize(2);
        R << Yp[0] - Y[0], Y[0] - std::exp(T);
      },
      1e-8);
  std::string What = messageOf(Dae, VectorXd::Ones(2), VectorXd::Zero(2), 1.0);
  EXPECT_NE(What.find("could not make the initial values consistent at t = 0"),
            std::string::npos)
      << What;
  EXPECT_NE(What.find("singular"), std::string::npos) << What;
  EXPECT_NE(What.find("column 2, that of y[1]"), std::string::npos) << What;
}

TEST(GenericDae, AnImpossibleConstraintIsReported) {
  // 0 = y2^2 + 1 has no real solution.
  auto F = [](double, const auto &Y, const auto &Yp) {
    using S = typename std::decay_t<decltype(Y)>::Scalar;
    oce::VectorX<S> R(2);
    R << Yp[0] - 1.0, Y[1] * Y[1] + 1.0;
    return R;
  };
  GenericDae Dae(2, 0.0, F, 1e-8);
  std::string What = messageOf(Dae, VectorXd::Ones(2), VectorXd::Zero(2), 1.0);
  EXPECT_NE(What.find("could not make the initial values consistent at t = 0 "
                      "(GivenDifferential)"),
            std::string::npos)
      << What;
  EXPECT_NE(What.find("no consistent values"), std::string::npos) << What;
}

TEST(GenericDae, ABlowUpSaysWhereAndWhatToTry) {
  // y' = y^2 from y(0) = 1: y = 1 / (1 - t) blows up at t = 1.
  auto F = [](double, const auto &Y, const auto &Yp) {
    using S = typename std::decay_t<decltype(Y)>::Scalar;
    oce::VectorX<S> R(1);
    R << Yp[0] - Y[0] * Y[0];
    return R;
  };
  GenericDae Dae(1, 0.0, F, 1e-8);
  std::string What = messageOf(Dae, VectorXd::Ones(1), VectorXd::Ones(1), 2.0);
  EXPECT_NE(What.find("GenericDae (IDA, BDF) failed at t = 1 on its way to "
                      "2, last step "),
            std::string::npos)
      << What;
  EXPECT_NE(What.find("IDA_TOO_MUCH_WORK"), std::string::npos) << What;
  EXPECT_NE(What.find("the solution may be blowing up"), std::string::npos)
      << What;
}

TEST(GenericDae, BadInputIsAnError) {
  EXPECT_THROW(GenericDae(0, 0.0, sineDae, 1e-6), DaeError);
  EXPECT_THROW(GenericDae(2, 0.0, sineDae, 0.0), DaeError);
  EXPECT_THROW(GenericDae(2, 0.0, oce::DaeResidual(), 1e-6), DaeError);
  GenericDae Dae(2, 1.0, sineDae, 1e-6);
  EXPECT_THROW(Dae.setAlgebraic({2}), DaeError);
  EXPECT_THROW(Dae.setTolerances(1e-6, VectorXd::Zero(2)), DaeError);
  VectorXd Y = VectorXd::Zero(2), Yp = VectorXd::Zero(2);
  EXPECT_THROW(Dae.solveTo(0.0, Y, Yp), DaeError); // backwards
  VectorXd Wrong(3);
  EXPECT_THROW(Dae.solveTo(2.0, Wrong, Yp), DaeError);
  Y << NAN, 0.0;
  EXPECT_THROW(Dae.solveTo(2.0, Y, Yp), DaeError);
  // F that produces NaN: said so.
  GenericDae Bad(
      1, 0.0,
      [](double, const VectorXd &, const VectorXd &, VectorXd &R) {
        R.resize(1);
        R << NAN;
      },
      1e-6);
  Bad.setInitialization(DaeInitialization::Consistent);
  std::string What = messageOf(Bad, VectorXd::Ones(1), VectorXd::Ones(1), 1.0);
  EXPECT_NE(What.find("F returned NaN or Inf"), std::string::npos) << What;
  // F that throws: its exception comes out of solve, through IDA.
  GenericDae Throws(
      1, 0.0,
      [](double T, const VectorXd &Y, const VectorXd &Yp, VectorXd &R) {
        if (T > 0.5)
          throw std::domain_error("F undefined after t = 0.5");
        R.resize(1);
        R << Yp[0] + Y[0];
      },
      1e-6);
  VectorXd One = VectorXd::Ones(1), Zero = VectorXd::Zero(1);
  EXPECT_THROW(Throws.solveTo(1.0, One, Zero), std::domain_error);
}

} // namespace
