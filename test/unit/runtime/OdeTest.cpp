//===- OdeTest.cpp - GenericOde against analytic and published answers ----===//

#include "oce/generic/Ode.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using Eigen::VectorXd;
using oce::GenericOde;
using oce::OdeMethod;

void decay(double, const VectorXd &Y, VectorXd &D) { D = -Y; }
void oscillator(double, const VectorXd &Y, VectorXd &D) {
  D.resize(2);
  D << Y(1), -Y(0);
}

TEST(GenericOde, ThesisInterfaceDefaultsToAdams) {
  GenericOde Ode(1, 0.0, decay, 1e-8);
  EXPECT_EQ(Ode.method(), OdeMethod::Adams);
  VectorXd Y(1);
  Y << 1.0;
  Ode.solveTo(1.0, Y);
  EXPECT_NEAR(Y(0), std::exp(-1.0), 1e-7);
  Ode.solveTo(3.0, Y); // on to any later x
  EXPECT_NEAR(Y(0), std::exp(-3.0), 1e-7);
  EXPECT_DOUBLE_EQ(Ode.x(), 3.0);
  oce::OdeStatistics S = Ode.statistics();
  EXPECT_GT(S.Steps, 10);
  EXPECT_GE(S.RhsEvaluations, S.Steps);
}

TEST(GenericOde, EveryMethodSolvesTheOscillator) {
  for (OdeMethod M : {OdeMethod::Adams, OdeMethod::BDF, OdeMethod::BDFKrylov,
                      OdeMethod::RungeKutta5, OdeMethod::Euler}) {
    GenericOde Ode(M, 2, 0.0, oscillator, 1e-9);
    if (M == OdeMethod::Euler)
      Ode.setEulerStep(1e-5);
    VectorXd Y(2);
    Y << 1.0, 0.0;
    Ode.solveTo(2.0, Y);
    double Tol = M == OdeMethod::Euler ? 1e-4 : 1e-6;
    EXPECT_NEAR(Y(0), std::cos(2.0), Tol) << oce::methodName(M);
    EXPECT_NEAR(Y(1), -std::sin(2.0), Tol) << oce::methodName(M);
  }
}

TEST(GenericOde, DenseOutputInsideTheLastStep) {
  GenericOde Ode(OdeMethod::RungeKutta5, 2, 0.0, oscillator, 1e-10);
  VectorXd Y(2);
  Y << 1.0, 0.0;
  Ode.solveTo(1.0, Y);
  double H = Ode.statistics().LastStep;
  ASSERT_GT(H, 0);
  double Inside = 1.0 - 0.5 * H;
  VectorXd Z = Ode.value(Inside);
  EXPECT_NEAR(Z(0), std::cos(Inside), 1e-8);
  EXPECT_THROW(Ode.value(0.0), oce::OdeError); // long before the last step
}

TEST(GenericOde, RootsAreLocatedOnTheInterpolant) {
  // cos t falls through zero at pi/2 and rises at 3 pi/2.
  for (OdeMethod M : {OdeMethod::Adams, OdeMethod::RungeKutta5}) {
    GenericOde Ode(M, 2, 0.0, oscillator, 1e-10);
    Ode.setRootFunction(1, [](double, const VectorXd &Y, VectorXd &G) {
      G.resize(1);
      G << Y(0);
    });
    VectorXd Y(2);
    Y << 1.0, 0.0;
    double X = 10.0;
    ASSERT_TRUE(Ode.solve(X, Y)) << oce::methodName(M);
    EXPECT_NEAR(X, M_PI / 2, 1e-8) << oce::methodName(M);
    EXPECT_EQ(Ode.rootsFound()[0], -1);
    X = 10.0;
    ASSERT_TRUE(Ode.solve(X, Y));
    EXPECT_NEAR(X, 3 * M_PI / 2, 1e-8);
    EXPECT_EQ(Ode.rootsFound()[0], 1);
  }
}

TEST(GenericOde, ChangingYRestartsFromIt) {
  GenericOde Ode(1, 0.0, decay, 1e-9);
  VectorXd Y(1);
  Y << 1.0;
  Ode.solveTo(1.0, Y);
  Y << 2.0; // a reset, as after an event
  Ode.solveTo(2.0, Y);
  EXPECT_NEAR(Y(0), 2.0 * std::exp(-1.0), 1e-7);
}

TEST(GenericOde, SaveAndRestore) {
  GenericOde Ode(1, 0.0, decay, 1e-9);
  VectorXd Y(1);
  Y << 1.0;
  Ode.solveTo(1.0, Y);
  oce::StateArchive At1 = Ode.snapshot();
  Ode.solveTo(5.0, Y);
  Ode.rollback(At1);
  EXPECT_DOUBLE_EQ(Ode.x(), 1.0);
  Y = Ode.state();
  Ode.solveTo(2.0, Y);
  EXPECT_NEAR(Y(0), std::exp(-2.0), 1e-7);
}

// The stiff Robertson kinetics problem, as in SUNDIALS' cvRoberts_dns
// example (same tolerances); the values are the ones in its shipped output
// (cvRoberts_dns.out), which CVODE's own run printed to 7 digits.
void robertson(double, const VectorXd &Y, VectorXd &D) {
  D.resize(3);
  D(0) = -0.04 * Y(0) + 1e4 * Y(1) * Y(2);
  D(2) = 3e7 * Y(1) * Y(1);
  D(1) = -D(0) - D(2);
}

/// The example's set-up: its tolerances; returns y(0).
VectorXd setUpRobertson(GenericOde &Ode) {
  VectorXd ATol(3);
  ATol << 1e-8, 1e-14, 1e-6;
  Ode.setTolerances(1e-4, ATol);
  VectorXd Y(3);
  Y << 1.0, 0.0, 0.0;
  return Y;
}

TEST(GenericOde, StiffRobertsonWithBDFMatchesSundialsExample) {
  GenericOde Ode(OdeMethod::BDF, 3, 0.0, robertson, 1e-4);
  VectorXd Y = setUpRobertson(Ode);
  struct Row {
    double T, Y1, Y2, Y3;
  } Expected[] = {
      {4.0e-1, 9.851641e-01, 3.386242e-05, 1.480205e-02},
      {4.0e+1, 7.158017e-01, 9.185037e-06, 2.841892e-01},
      {4.0e+4, 3.898902e-02, 1.622006e-07, 9.610108e-01},
      {4.0e+6, 5.168093e-04, 2.068293e-09, 9.994832e-01},
      {4.0e+10, 6.934511e-08, 2.773804e-13, 9.999999e-01},
  };
  for (const Row &R : Expected) {
    Ode.solveTo(R.T, Y);
    // Both runs solve with rtol 1e-4, ours with CVODE's difference-quotient
    // Jacobian and the example with an analytic one, so their steps differ:
    // they agree to within ten times the tolerances asked for (the global
    // error of either): 10 rtol relative plus 10 atol.
    EXPECT_NEAR(Y(0), R.Y1, 1e-3 * R.Y1 + 1e-7) << "t = " << R.T;
    EXPECT_NEAR(Y(1), R.Y2, 1e-3 * R.Y2 + 1e-13) << "t = " << R.T;
    EXPECT_NEAR(Y(2), R.Y3, 1e-3 * R.Y3 + 1e-5) << "t = " << R.T;
  }
  oce::OdeStatistics S = Ode.statistics();
  EXPECT_GT(S.JacobianEvaluations, 0);
  EXPECT_LT(S.Steps, 2000); // the example took 542
}

/// The heat equation u_t = u_xx on (0, 1), u = 0 at both ends, on N
/// interior points: stiff (its fastest mode decays at 4 / dx^2).
struct Heat {
  int N;
  double Dx;
  explicit Heat(int N) : N(N), Dx(1.0 / (N + 1)) {}
  void operator()(double, const VectorXd &U, VectorXd &D) const {
    for (int I = 0; I < N; ++I) {
      double L = I > 0 ? U(I - 1) : 0.0, R = I + 1 < N ? U(I + 1) : 0.0;
      D(I) = (L - 2 * U(I) + R) / (Dx * Dx);
    }
  }
  /// The semi-discrete equations' exact solution from sin(pi x) +
  /// sin(K pi x): each mode k decays at 4 / dx^2 sin^2(k pi dx / 2).
  VectorXd exact(double T, int K) const {
    VectorXd U(N);
    for (int I = 0; I < N; ++I) {
      double X = (I + 1) * Dx;
      U(I) = 0;
      for (int Mode : {1, K}) {
        double S = std::sin(Mode * M_PI * Dx / 2);
        U(I) +=
            std::sin(Mode * M_PI * X) * std::exp(-4 / (Dx * Dx) * S * S * T);
      }
    }
    return U;
  }
};

TEST(GenericOde, BDFKrylovSolvesAStiffProblemWithoutAMatrix) {
  const Heat H(199);
  auto Run = [&H](OdeMethod M) {
    GenericOde Ode(M, H.N, 0.0, H, 1e-8);
    VectorXd U = H.exact(0.0, 150);
    Ode.solveTo(0.1, U);
    // A thousand times the tolerance: the global error of many steps.
    EXPECT_LT((U - H.exact(0.1, 150)).cwiseAbs().maxCoeff(), 1e-5)
        << oce::methodName(M);
    return Ode.statistics();
  };
  oce::OdeStatistics Krylov = Run(OdeMethod::BDFKrylov);
  oce::OdeStatistics Adams = Run(OdeMethod::Adams);
  // Matrix-free: GMRES iterations, no Jacobian; the difference quotients
  // are counted among the evaluations of f.
  EXPECT_GT(Krylov.LinearIterations, 0);
  EXPECT_EQ(Krylov.JacobianEvaluations, 0);
  EXPECT_GT(Krylov.RhsEvaluations, Krylov.Steps + Krylov.LinearIterations);
  // Adams is held to steps of about 1 / |fastest rate| (6e-6 s here).
  EXPECT_GT(Adams.Steps, 20 * Krylov.Steps)
      << Adams.Steps << " Adams steps, " << Krylov.Steps << " BDFKrylov";
}

TEST(GenericOde, BDFKrylovsLinearToleranceTradesIterationsNotAccuracy) {
  // GMRES stopping at 0.5 instead of 0.05 times Newton's tolerance: fewer
  // Krylov iterations, the same answer to the integration's accuracy.
  const Heat H(199);
  auto Run = [&H](double Factor, int Dimension, VectorXd &U) {
    GenericOde Ode(OdeMethod::BDFKrylov, H.N, 0.0, H, 1e-8);
    Ode.setLinearToleranceFactor(Factor);
    Ode.setKrylovDimension(Dimension);
    U = H.exact(0.0, 150);
    Ode.solveTo(0.1, U);
    EXPECT_LT((U - H.exact(0.1, 150)).cwiseAbs().maxCoeff(), 1e-5) << Factor;
    return Ode.statistics();
  };
  VectorXd Default, Loose;
  oce::OdeStatistics Tight = Run(0.0, 0, Default);
  oce::OdeStatistics Looser = Run(0.5, 8, Loose);
  EXPECT_LT(Looser.LinearIterations, Tight.LinearIterations);
  EXPECT_LT((Loose - Default).cwiseAbs().maxCoeff(), 1e-6);
  GenericOde Ode(OdeMethod::BDFKrylov, H.N, 0.0, H, 1e-8);
  EXPECT_THROW(Ode.setLinearToleranceFactor(-1.0), oce::OdeError);
  EXPECT_THROW(Ode.setLinearToleranceFactor(NAN), oce::OdeError);
}

TEST(GenericOde, BDFKrylovIsPreconditionedByTheUsersSolve) {
  // The heat equation again, with P = I - gamma A factorised in Setup (A,
  // tridiagonal, is f's Jacobian): the hook is called, GMRES needs about
  // one iteration per Newton system, and the answer is the unpreconditioned
  // one's.
  const Heat H(199);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(H.N, H.N);
  for (int I = 0; I < H.N; ++I) {
    A(I, I) = -2 / (H.Dx * H.Dx);
    if (I > 0)
      A(I, I - 1) = A(I - 1, I) = 1 / (H.Dx * H.Dx);
  }
  long Setups = 0, Solves = 0, Fresh = 0;
  double SetupGamma = 0;
  Eigen::LDLT<Eigen::MatrixXd> P;
  oce::OdePreconditioner Pre;
  Pre.Setup = [&](double, const Eigen::Ref<const VectorXd> &Y, bool JacobianOk,
                  double Gamma) {
    EXPECT_EQ(Y.size(), H.N);
    ++Setups;
    Fresh += JacobianOk ? 0 : 1;
    SetupGamma = Gamma;
    P.compute(Eigen::MatrixXd::Identity(H.N, H.N) - Gamma * A);
    return !JacobianOk;
  };
  Pre.Solve = [&](double, const Eigen::Ref<const VectorXd> &Y,
                  const Eigen::Ref<const VectorXd> &R, Eigen::Ref<VectorXd> Z,
                  double Gamma) {
    ++Solves;
    EXPECT_EQ(Y.size(), H.N);
    EXPECT_NEAR(Gamma, SetupGamma, 0.5 * SetupGamma);
    Z = P.solve(R);
  };
  auto Run = [&H](const oce::OdePreconditioner *With, VectorXd &U) {
    GenericOde Ode(OdeMethod::BDFKrylov, H.N, 0.0, H, 1e-8);
    if (With)
      Ode.setPreconditioner(*With);
    U = H.exact(0.0, 150);
    Ode.solveTo(0.1, U);
    EXPECT_LT((U - H.exact(0.1, 150)).cwiseAbs().maxCoeff(), 1e-5);
    return Ode.statistics();
  };
  VectorXd Plain, Preconditioned;
  oce::OdeStatistics Without = Run(nullptr, Plain);
  oce::OdeStatistics With = Run(&Pre, Preconditioned);
  EXPECT_GT(Setups, 0);
  EXPECT_GT(Fresh, 0);
  EXPECT_GT(Solves, 0);
  EXPECT_EQ(With.PreconditionerEvaluations, Fresh);
  EXPECT_EQ(With.PreconditionerSolves, Solves);
  EXPECT_EQ(Without.PreconditionerSolves, 0);
  EXPECT_EQ(With.LinearConvergenceFailures, 0);
  EXPECT_LT(With.LinearIterations, Without.LinearIterations);
  EXPECT_LT((Preconditioned - Plain).cwiseAbs().maxCoeff(), 1e-6);
  // Both functions or neither; an exception from them comes out of solve.
  oce::OdePreconditioner Half;
  Half.Solve = Pre.Solve;
  GenericOde Ode(OdeMethod::BDFKrylov, H.N, 0.0, H, 1e-8);
  EXPECT_THROW(Ode.setPreconditioner(Half), oce::OdeError);
  oce::OdePreconditioner Throws = Pre;
  Throws.Setup = [](double, const Eigen::Ref<const VectorXd> &, bool,
                    double) -> bool { throw std::runtime_error("psetup"); };
  Ode.setPreconditioner(Throws);
  VectorXd U = H.exact(0.0, 150);
  EXPECT_THROW(Ode.solveTo(0.1, U), std::runtime_error);
}

/// Undamped oscillators x'' = -w_k^2 x, w_k from 1 to 3000 rad/s (the
/// spread of a mass-spring lattice's modes), and their total energy.
struct Oscillators {
  static constexpr int K = 24;
  double W[K];
  Oscillators() {
    for (int I = 0; I < K; ++I)
      W[I] = std::pow(3000.0, double(I) / (K - 1));
  }
  void operator()(double, const VectorXd &Y, VectorXd &D) const {
    for (int I = 0; I < K; ++I) {
      D(2 * I) = Y(2 * I + 1);
      D(2 * I + 1) = -W[I] * W[I] * Y(2 * I);
    }
  }
  double energy(const VectorXd &Y) const {
    double E = 0;
    for (int I = 0; I < K; ++I)
      E += 0.5 *
           (W[I] * W[I] * Y(2 * I) * Y(2 * I) + Y(2 * I + 1) * Y(2 * I + 1));
    return E;
  }
};

TEST(GenericOde, BDFOfOrderTwoNeverFeedsAnUndampedMode) {
  // Every mode starts with the same energy. BDF of order 1 and 2 is
  // A-stable: each mode's energy can only decay; order 3 to 5 amplifies
  // modes with w h of order 1, so some grow.
  const Oscillators O;
  VectorXd Y0(2 * O.K);
  for (int I = 0; I < O.K; ++I) {
    Y0(2 * I) = 1.0 / O.W[I];
    Y0(2 * I + 1) = 0.0;
  }
  auto Growth = [&](int Order) {
    GenericOde Ode(OdeMethod::BDF, 2 * O.K, 0.0, O, 1e-4);
    Ode.setMaxOrder(Order);
    VectorXd Y = Y0;
    double Worst = 0;
    for (int F = 1; F <= 40; ++F) {
      Ode.solveTo(0.05 * F, Y);
      Worst = std::max(Worst, O.energy(Y) / O.energy(Y0));
    }
    return Worst;
  };
  EXPECT_LE(Growth(2), 1.0 + 1e-3);
  EXPECT_GT(Growth(0), 1.1); // CVODE's own limit, 5
  EXPECT_THROW(GenericOde(OdeMethod::BDF, 1, 0.0, decay, 1e-6).setMaxOrder(-1),
               oce::OdeError);
}

TEST(GenericOde, AutomaticSwitchesToBDFOnAStiffProblem) {
  GenericOde Ode(OdeMethod::Automatic, 3, 0.0, robertson, 1e-4);
  VectorXd Y = setUpRobertson(Ode);
  EXPECT_EQ(Ode.activeMethod(), OdeMethod::Adams);
  // The same published values as above (cvRoberts_dns.out).
  Ode.solveTo(4.0e1, Y);
  EXPECT_NEAR(Y(0), 7.158017e-01, 1e-3 * 7.158017e-01 + 1e-7);
  EXPECT_NEAR(Y(2), 2.841892e-01, 1e-3 * 2.841892e-01 + 1e-5);
  Ode.solveTo(4.0e10, Y);
  EXPECT_NEAR(Y(0), 6.934511e-08, 1e-3 * 6.934511e-08 + 1e-7);
  EXPECT_NEAR(Y(2), 9.999999e-01, 1e-3 * 9.999999e-01 + 1e-5);
  EXPECT_EQ(Ode.activeMethod(), OdeMethod::BDF);
  // Robertson turns stiff almost at once (its fast transient lasts ~1e-4).
  EXPECT_LT(Ode.switchedAt(), 1.0);
  oce::OdeStatistics S = Ode.statistics();
  EXPECT_LT(S.Steps, 3000);
  EXPECT_GT(S.JacobianEvaluations, 0);
}

TEST(GenericOde, AutomaticStaysWithAdamsOnANonStiffProblem) {
  GenericOde Ode(OdeMethod::Automatic, 2, 0.0, oscillator, 1e-9);
  VectorXd Y(2);
  Y << 1.0, 0.0;
  Ode.solveTo(20.0, Y);
  EXPECT_EQ(Ode.activeMethod(), OdeMethod::Adams);
  EXPECT_TRUE(std::isnan(Ode.switchedAt()));
  EXPECT_NEAR(Y(0), std::cos(20.0), 1e-6);
}

TEST(GenericOde, FailuresSayWhereAndWhatToTry) {
  // Robertson with the non-stiff method runs out of steps; the error names
  // the method and the time and suggests BDF.
  GenericOde Ode(OdeMethod::Adams, 3, 0.0, robertson, 1e-6);
  VectorXd Y(3);
  Y << 1.0, 0.0, 0.0;
  try {
    Ode.solveTo(4.0e10, Y);
    FAIL() << "expected an OdeError";
  } catch (const oce::OdeError &E) {
    std::string What = E.what();
    EXPECT_NE(What.find("GenericOde (Adams) failed at x = "), std::string::npos)
        << What;
    EXPECT_NE(What.find("try OdeMethod::BDF"), std::string::npos) << What;
  }
}

TEST(GenericOde, BadInputIsAnError) {
  EXPECT_THROW(GenericOde(0, 0.0, decay, 1e-6), oce::OdeError);
  EXPECT_THROW(GenericOde(1, 0.0, decay, 0.0), oce::OdeError);
  EXPECT_THROW(GenericOde(1, 0.0, nullptr, 1e-6), oce::OdeError);
  GenericOde Ode(1, 1.0, decay, 1e-6);
  VectorXd Y(1);
  Y << 1.0;
  EXPECT_THROW(Ode.solveTo(0.0, Y), oce::OdeError); // backwards
  VectorXd Wrong(2);
  EXPECT_THROW(Ode.solveTo(2.0, Wrong), oce::OdeError);
  Y << NAN;
  EXPECT_THROW(Ode.solveTo(2.0, Y), oce::OdeError);
  // f that produces NaN: the integrator gives up and says so.
  GenericOde Bad(
      1, 0.0, [](double, const VectorXd &, VectorXd &D) { D << NAN; }, 1e-6);
  VectorXd One = VectorXd::Ones(1);
  try {
    Bad.solveTo(1.0, One);
    FAIL();
  } catch (const oce::OdeError &E) {
    EXPECT_NE(std::string(E.what()).find("f returned NaN or Inf"),
              std::string::npos)
        << E.what();
  }
}

TEST(GenericOde, AnExceptionFromTheUsersFunctionComesOutOfSolve) {
  struct Broken : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  oce::GenericOde Ode(
      1, 0.0,
      [](double X, const Eigen::VectorXd &, Eigen::VectorXd &D) {
        if (X > 0.5)
          throw Broken("f gave up at x > 0.5");
        D << 1.0;
      },
      1e-8);
  Eigen::VectorXd Y(1);
  Y << 0.0;
  EXPECT_THROW(Ode.solveTo(1.0, Y), Broken);
  double X = 0.25;
  Y << 0.0;
  oce::GenericOde Fine(
      1, 0.0,
      [](double, const Eigen::VectorXd &, Eigen::VectorXd &D) { D << 1.0; },
      1e-8);
  Fine.solve(X, Y);
  EXPECT_NEAR(Y[0], 0.25, 1e-12);
}

} // namespace
