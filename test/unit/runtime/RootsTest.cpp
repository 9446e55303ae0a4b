//===- RootsTest.cpp - find_root, c05adf, solve_nonlinear_system ----------===//

#include "oce/generic/Roots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace {

using Eigen::VectorXd;
using oce::find_root;
using oce::NonlinearMethod;
using oce::NonlinearOptions;
using oce::RootError;
using oce::RootFailure;
using oce::RootResult;
using oce::RootStop;
using oce::solve_nonlinear_system;

// Reference roots, computed to 60 digits with Python's decimal module by
// bisection (the digits below are those of the nearest double and beyond).
constexpr double Dottie = 0.739085133215160641655312087673873404;   // cos x = x
constexpr double CubicRoot = 2.09455148154232659148238654057930296; // x^3-2x-5

double cosMinusX(double X) { return std::cos(X) - X; }

TEST(FindRoot, CosXEqualsXToFullPrecision) {
  RootResult R = find_root(cosMinusX, 0.0, 1.0);
  EXPECT_NEAR(R.Root, 0.7390851332151607, 2e-16);
  EXPECT_NEAR(R.Root, Dottie, 2e-16);
  EXPECT_LE(R.Lower, Dottie);
  EXPECT_GE(R.Upper, Dottie);
  EXPECT_LE(R.Upper - R.Lower, 4 * 2.3e-16 * R.Upper);
  EXPECT_EQ(R.Value, cosMinusX(R.Root));
  // Measured: 8 evaluations, ending on the double where cos x - x is 0.
  EXPECT_LT(R.Evaluations, 12);
  EXPECT_TRUE(R.Stop == RootStop::Tolerance || R.Stop == RootStop::ExactZero);
}

TEST(FindRoot, PolynomialRoots) {
  RootResult R =
      find_root([](double X) { return (X * X - 2) * X - 5; }, 2.0, 3.0);
  EXPECT_NEAR(R.Root, CubicRoot, 1e-15);
  // (x - 1)(x - 2)(x - 3): each simple root from a bracket around it, the
  // ends given in either order.
  auto P = [](double X) { return (X - 1) * (X - 2) * (X - 3); };
  EXPECT_NEAR(find_root(P, 0.5, 1.5).Root, 1.0, 1e-15);
  EXPECT_NEAR(find_root(P, 2.6, 1.7).Root, 2.0, 1e-15);
  EXPECT_NEAR(find_root(P, 2.5, 10.0).Root, 3.0, 1e-15);
  // An exact zero at an end is returned at once.
  RootResult End = find_root(P, 1.0, 1.5);
  EXPECT_EQ(End.Root, 1.0);
  EXPECT_EQ(End.Stop, RootStop::ExactZero);
  EXPECT_EQ(End.Evaluations, 2);
}

TEST(FindRoot, TightBracketsAndSteepFunctions) {
  // A bracket 1e-13 wide around Dottie.
  RootResult R = find_root(cosMinusX, 0.7390851332151, 0.7390851332152);
  EXPECT_NEAR(R.Root, Dottie, 2e-16);
  // tanh(1000 (x - 0.3)): flat at +-1 away from a steep crossing.
  RootResult S =
      find_root([](double X) { return std::tanh(1000 * (X - 0.3)); }, 0, 1);
  EXPECT_NEAR(S.Root, 0.3, 1e-15);
  // x^9: a root of multiplicity 9 (f tiny on a wide band around it).
  RootResult M =
      find_root([](double X) { return std::pow(X - 1.0, 9); }, 0.0, 1.7, 1e-9);
  EXPECT_NEAR(M.Root, 1.0, 1e-9);
}

TEST(FindRoot, TheToleranceIsRespected) {
  RootResult Coarse = find_root(cosMinusX, 0.0, 1.0, 1e-3);
  EXPECT_LE(Coarse.Upper - Coarse.Lower, 1e-3);
  EXPECT_NEAR(Coarse.Root, Dottie, 1e-3);
  EXPECT_LE(Coarse.Lower, Dottie);
  EXPECT_GE(Coarse.Upper, Dottie);
  RootResult Fine = find_root(cosMinusX, 0.0, 1.0);
  EXPECT_LT(Coarse.Evaluations, Fine.Evaluations);
  // |f| <= eta accepts at once (C05ADF's eta).
  oce::RootOptions O;
  O.FunctionTolerance = 1e-2;
  RootResult Eta = find_root(cosMinusX, 0.0, 1.0, O);
  EXPECT_EQ(Eta.Stop, RootStop::FunctionTolerance);
  EXPECT_LE(std::fabs(Eta.Value), 1e-2);
  // A tolerance below double precision (the relative one off) stops a few
  // ulps wide, and says so (x^2 - 2 has no exact zero in doubles; cos x - x
  // has one).
  oce::RootOptions Exact;
  Exact.AbsoluteTolerance = 1e-300;
  Exact.RelativeTolerance = 0;
  RootResult Tiny =
      find_root([](double X) { return X * X - 2; }, 1.0, 2.0, Exact);
  EXPECT_NEAR(Tiny.Root, std::sqrt(2.0), 3e-16);
  EXPECT_EQ(Tiny.Stop, RootStop::PrecisionLimit);
  EXPECT_LE(Tiny.Upper - Tiny.Lower, 4 * 2.3e-16 * 1.5);
  EXPECT_GT(Tiny.Upper - Tiny.Lower, 0.0);
}

std::string rootError(const std::function<void()> &Call, RootFailure Why) {
  try {
    Call();
  } catch (const RootError &E) {
    EXPECT_EQ(E.reason(), Why) << E.what();
    return E.what();
  }
  ADD_FAILURE() << "expected a RootError";
  return "";
}

TEST(FindRoot, NoSignChangeIsAnErrorNamingTheInterval) {
  std::string What =
      rootError([] { find_root([](double X) { return X * X + 1; }, -1, 1); },
                RootFailure::NoSignChange);
  EXPECT_NE(What.find("f does not change sign on [-1, 1]: f(a) = 2, f(b) = 2"),
            std::string::npos)
      << What;
}

TEST(FindRoot, NonConvergenceIsAnErrorNotTheLastIterate) {
  oce::RootOptions O;
  O.MaxEvaluations = 4;
  std::string What = rootError([&] { find_root(cosMinusX, 0.0, 1.0, O); },
                               RootFailure::NoConvergence);
  EXPECT_NE(What.find("no convergence within 4 evaluations of f: a root is in "
                      "["),
            std::string::npos)
      << What;
}

TEST(FindRoot, APoleIsNotARoot) {
  std::string What =
      rootError([] { find_root([](double X) { return 1 / (X - 1); }, 0, 3); },
                RootFailure::Pole);
  EXPECT_NE(What.find("a pole or a singularity of f, not a root"),
            std::string::npos)
      << What;
  rootError([] { find_root([](double X) { return std::log(X); }, -1, 2); },
            RootFailure::NotFinite);
  rootError([] { find_root(cosMinusX, 1.0, 1.0); }, RootFailure::BadInput);
  rootError([] { find_root(cosMinusX, 0.0, 1.0, -1.0); },
            RootFailure::BadInput);
}

TEST(FindRoot, WideningABracketFromAGuess) {
  RootResult R = oce::find_root_near(cosMinusX, 10.0, 0.1);
  EXPECT_NEAR(R.Root, Dottie, 2e-16);
  // Widening to [-2.8, 22.8] took 16 evaluations (7 doublings), then
  // find_root its own.
  EXPECT_GT(R.Evaluations, 16);
  rootError(
      [] { oce::find_root_near([](double X) { return X * X + 1; }, 0, 1); },
      RootFailure::NoSignChange);
}

TEST(FindRoot, TheThesisC05adfInterface) {
  double A = 0, B = 1, Eps = 1e-10, Eta = 0, X = 0;
  int IFail = 1; // soft failure: codes come back
  oce::c05adf(A, B, Eps, Eta, cosMinusX, X, IFail);
  EXPECT_EQ(IFail, 0);
  EXPECT_NEAR(X, Dottie, 1e-10);
  // f(a) and f(b) of one sign: IFAIL = 1.
  IFail = 1;
  double Two = 2;
  oce::c05adf(Two, B + 2, Eps, Eta, cosMinusX, X, IFail);
  EXPECT_EQ(IFail, 1);
  // A pole: IFAIL = 3, x where f changes sign.
  IFail = 1;
  double Zero = 0, Three = 3;
  oce::c05adf(
      Zero, Three, Eps, Eta, [](double V) { return 1 / (V - 1); }, X, IFail);
  EXPECT_EQ(IFail, 3);
  EXPECT_NEAR(X, 1.0, 1e-9);
  // eps below double precision: IFAIL = 2 with the best x there is.
  // (x^2 - 2 has no exact zero in doubles.)
  IFail = 1;
  double TooSmall = 1e-300, One = 1;
  oce::c05adf(
      One, Two, TooSmall, Eta, [](double V) { return V * V - 2; }, X, IFail);
  EXPECT_EQ(IFail, 2);
  EXPECT_NEAR(X, std::sqrt(2.0), 3e-16);
  // IFAIL = 0 on entry: a hard failure throws.
  IFail = 0;
  EXPECT_THROW(oce::c05adf(Two, B + 2, Eps, Eta, cosMinusX, X, IFail),
               RootError);
}

//===-- Nonlinear systems
//--------------------------------------------------===//

// Rosenbrock's system, written for any scalar type: an exact Jacobian.
auto Rosenbrock = [](const auto &X) {
  using T = typename std::decay_t<decltype(X)>::Scalar;
  oce::VectorX<T> R(2);
  R << 10.0 * (X[1] - X[0] * X[0]), 1.0 - X[0];
  return R;
};

TEST(NonlinearSystem, RosenbrockWithEveryNewtonMethod) {
  for (NonlinearMethod M :
       {NonlinearMethod::LineSearch, NonlinearMethod::Newton}) {
    VectorXd X(2);
    X << -1.2, 1.0;
    NonlinearOptions O;
    O.Method = M;
    oce::NonlinearResult R = solve_nonlinear_system(Rosenbrock, X, O);
    EXPECT_NEAR(X[0], 1.0, 1e-12) << oce::methodName(M);
    EXPECT_NEAR(X[1], 1.0, 1e-12) << oce::methodName(M);
    EXPECT_EQ(R.Method, M);
    EXPECT_EQ(R.Jacobian, oce::Differentiation::Automatic);
    EXPECT_LE(R.ResidualNorm, 1e-10);
    // Measured: Newton 2 iterations (F is linear in y); the line search
    // 14, with 12 backtracks, since the full first step raises |F|.
    if (M == NonlinearMethod::Newton)
      EXPECT_EQ(R.Iterations, 2);
    else
      EXPECT_LT(R.Iterations, 30);
    EXPECT_GE(R.FunctionEvaluations, R.Iterations);
    EXPECT_EQ(R.JacobianEvaluations, R.Iterations); // fresh each step
  }
}

TEST(NonlinearSystem, PowellsBadlyScaledProblem) {
  // Moré, Garbow and Hillstrom's problem 3: f1 = 1e4 x1 x2 - 1,
  // f2 = exp(-x1) + exp(-x2) - 1.0001, from (0, 1).
  auto Powell = [](const auto &X) {
    using T = typename std::decay_t<decltype(X)>::Scalar;
    using std::exp;
    oce::VectorX<T> R(2);
    R << 1e4 * X[0] * X[1] - 1.0, exp(-X[0]) + exp(-X[1]) - 1.0001;
    return R;
  };
  VectorXd X(2);
  X << 0.0, 1.0;
  NonlinearOptions O;
  O.FunctionTolerance = 1e-14;
  oce::NonlinearResult R = solve_nonlinear_system(Powell, X, O);
  // The solution to 60 digits (Python decimal, bisection on the reduced
  // equation in x2): 1.09815932969981745568e-5, 9.10614673986652401095.
  EXPECT_NEAR(X[0], 1.09815932969981745568e-5, 1e-9 * 1.1e-5);
  EXPECT_NEAR(X[1], 9.10614673986652401095, 1e-9 * 9.1);
  EXPECT_LE(R.ScaledResidualNorm, 1e-14);
}

TEST(NonlinearSystem, BroydenTridiagonal) {
  // Moré, Garbow and Hillstrom's problem 30, n = 10, from x = -1:
  // f_i = (3 - 2 x_i) x_i - x_{i-1} - 2 x_{i+1} + 1 (x_0 = x_{n+1} = 0).
  auto Broyden = [](const auto &X) {
    using T = typename std::decay_t<decltype(X)>::Scalar;
    const Eigen::Index N = X.size();
    oce::VectorX<T> R(N);
    for (Eigen::Index I = 0; I < N; ++I) {
      T Left = I > 0 ? X[I - 1] : T(0.0);
      T Right = I + 1 < N ? X[I + 1] : T(0.0);
      R[I] = (3.0 - 2.0 * X[I]) * X[I] - Left - 2.0 * Right + 1.0;
    }
    return R;
  };
  VectorXd X = VectorXd::Constant(10, -1.0);
  oce::NonlinearResult R = solve_nonlinear_system(Broyden, X);
  EXPECT_LE(R.ResidualNorm, 1e-10);
  // Checked on its own, not through the result: F(x) = 0.
  EXPECT_LE(Broyden(X).cwiseAbs().maxCoeff(), 1e-10);
  // Finite differences find the same root.
  std::function<VectorXd(const VectorXd &)> Doubles =
      [&Broyden](const VectorXd &V) -> VectorXd { return Broyden(V); };
  VectorXd Y = VectorXd::Constant(10, -1.0);
  oce::NonlinearResult D = solve_nonlinear_system(Doubles, Y);
  EXPECT_EQ(D.Jacobian, oce::Differentiation::FiniteDifference);
  EXPECT_LE((Y - X).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(NonlinearSystem, ADoubleOnlyFunctionUsesFiniteDifferences) {
  std::function<VectorXd(const VectorXd &)> F = [](const VectorXd &X) {
    VectorXd R(2);
    R << 10.0 * (X[1] - X[0] * X[0]), 1.0 - X[0];
    return R;
  };
  VectorXd X(2);
  X << -1.2, 1.0;
  oce::NonlinearResult R = solve_nonlinear_system(F, X);
  EXPECT_EQ(R.Jacobian, oce::Differentiation::FiniteDifference);
  EXPECT_NEAR(X[0], 1.0, 1e-10);
  EXPECT_NEAR(X[1], 1.0, 1e-10);
}

TEST(NonlinearSystem, PicardHoldsTheFirstJacobian) {
  // A mildly nonlinear system: 4 x - 0.5 sin(x) = b, diagonally dominant.
  auto F = [](const auto &X) {
    using T = typename std::decay_t<decltype(X)>::Scalar;
    using std::sin;
    oce::VectorX<T> R(3);
    R << 4.0 * X[0] - X[1] - 0.5 * sin(X[0]) - 1.0,
        -X[0] + 4.0 * X[1] - X[2] - 0.5 * sin(X[1]) - 2.0,
        -X[1] + 4.0 * X[2] - 0.5 * sin(X[2]) - 3.0;
    return R;
  };
  VectorXd Newton = VectorXd::Zero(3);
  NonlinearOptions O;
  O.Method = NonlinearMethod::Newton;
  oce::NonlinearResult RN = solve_nonlinear_system(F, Newton, O);
  VectorXd Picard = VectorXd::Zero(3);
  O.Method = NonlinearMethod::Picard;
  oce::NonlinearResult RP = solve_nonlinear_system(F, Picard, O);
  EXPECT_LE((Picard - Newton).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(RP.JacobianEvaluations, 1);
  EXPECT_GT(RN.JacobianEvaluations, 1);
  // Measured: Newton 4 iterations, Picard 11, with Anderson acceleration
  // of depth 2, 7.
  EXPECT_GT(RP.Iterations, RN.Iterations); // linear against quadratic
  VectorXd Anderson = VectorXd::Zero(3);
  O.AndersonDepth = 2;
  oce::NonlinearResult RA = solve_nonlinear_system(F, Anderson, O);
  EXPECT_LE((Anderson - Newton).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(RA.Iterations, RP.Iterations);
}

std::string systemError(const std::function<void()> &Call) {
  try {
    Call();
  } catch (const oce::NonlinearSystemError &E) {
    return E.what();
  }
  ADD_FAILURE() << "expected a NonlinearSystemError";
  return "";
}

TEST(NonlinearSystem, AnUnsolvableSystemIsAnErrorAndXIsKept) {
  // x^2 + 1 = 0 has no real root.
  auto F = [](const auto &X) {
    using T = typename std::decay_t<decltype(X)>::Scalar;
    oce::VectorX<T> R(1);
    R << X[0] * X[0] + 1.0;
    return R;
  };
  VectorXd X(1);
  X << 0.7;
  std::string What = systemError([&] { solve_nonlinear_system(F, X); });
  // The line search slides down |F| to its minimum at x = 0, where
  // |F| = 1: the message says so.
  EXPECT_NE(What.find("solve_nonlinear_system (LineSearch, exact Jacobian) "
                      "failed after 200 iterations, max |F| = 1 at the last "
                      "iterate: KIN_MAXITER_REACHED"),
            std::string::npos)
      << What;
  EXPECT_NE(What.find("probably a local minimum of |F| that is not a root"),
            std::string::npos)
      << What;
  // ...with the condition estimate of the Jacobian 2x there.
  EXPECT_NE(What.find("the Jacobian is singular or nearly so (condition "
                      "estimate "),
            std::string::npos)
      << What;
  EXPECT_EQ(X[0], 0.7); // not the last iterate
  // Plain Newton wanders (x -> (x - 1/x) / 2 is chaotic): out of iterations.
  NonlinearOptions O;
  O.Method = NonlinearMethod::Newton;
  O.MaxIterations = 50;
  What = systemError([&] { solve_nonlinear_system(F, X, O); });
  EXPECT_NE(What.find("failed after"), std::string::npos) << What;
  EXPECT_EQ(X[0], 0.7);
}

TEST(NonlinearSystem, BadInputIsAnError) {
  VectorXd X(3);
  X << 1, 2, 3;
  // Two equations, three unknowns.
  std::string What =
      systemError([&] { solve_nonlinear_system(Rosenbrock, X); });
  EXPECT_NE(What.find("F gives 2 values for 3 unknowns"), std::string::npos)
      << What;
  VectorXd Y(2);
  Y << NAN, 1;
  systemError([&] { solve_nonlinear_system(Rosenbrock, Y); });
  NonlinearOptions O;
  O.XScale = VectorXd::Ones(3);
  VectorXd Z(2);
  Z << 0, 0;
  systemError([&] { solve_nonlinear_system(Rosenbrock, Z, O); });
  // F NaN at the start.
  std::function<VectorXd(const VectorXd &)> Nan = [](const VectorXd &V) {
    return VectorXd::Constant(V.size(), NAN);
  };
  What = systemError([&] { solve_nonlinear_system(Nan, Z); });
  EXPECT_NE(What.find("F returned NaN or Inf at the starting point"),
            std::string::npos)
      << What;
  // F that throws away from the start: its exception comes out, through
  // KINSOL, and x is kept.
  std::function<VectorXd(const VectorXd &)> Throws = [](const VectorXd &V) {
    if (V[0] != 0.5)
      throw std::domain_error("F undefined away from 0.5");
    return VectorXd::Ones(1);
  };
  VectorXd Half = VectorXd::Constant(1, 0.5);
  EXPECT_THROW(solve_nonlinear_system(Throws, Half), std::domain_error);
  EXPECT_EQ(Half[0], 0.5);
}

} // namespace
