//===- Roots.cpp - Roots of functions and systems -------------------------===//
//
// Scalar roots on Boost.Math's TOMS 748 (bracketing, with the checks and
// messages the library leaves to its caller); systems on KINSOL, whose
// flags are turned into words and a suggestion.
//
//===----------------------------------------------------------------------===//

#include "oce/generic/Roots.h"

#include "NVectorView.h"

#include <boost/math/tools/toms748_solve.hpp>

#include <Eigen/LU>

#include <kinsol/kinsol.h>
#include <kinsol/kinsol_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace oce {

namespace {

/// The shortest text that reads back as V.
std::string num(double V) {
  char Buffer[32];
  auto [End, Ec] = std::to_chars(Buffer, Buffer + sizeof(Buffer), V);
  return Ec == std::errc() ? std::string(Buffer, End) : std::to_string(V);
}

std::string interval(double A, double B) {
  return "[" + num(A) + ", " + num(B) + "]";
}

/// Why a bracket [Lo, Hi] is narrow enough, if it is.
std::optional<RootStop> narrowEnough(const RootOptions &O, double Lo, double Hi,
                                     double LastValue) {
  const double Width = Hi - Lo;
  const double Smaller = std::min(std::fabs(Lo), std::fabs(Hi));
  const double Larger = std::max(std::fabs(Lo), std::fabs(Hi));
  if (Width <= std::max(O.AbsoluteTolerance, O.RelativeTolerance * Smaller))
    return RootStop::Tolerance;
  if (O.FunctionTolerance > 0 && std::fabs(LastValue) <= O.FunctionTolerance)
    return RootStop::FunctionTolerance;
  // A few ulps: TOMS 748 cannot shrink it further.
  if (Width <= std::max(2 * std::numeric_limits<double>::epsilon() * Larger,
                        std::numeric_limits<double>::min()))
    return RootStop::PrecisionLimit;
  return std::nullopt;
}

} // namespace

RootResult find_root(const ScalarFunction &F, double A, double B,
                     const RootOptions &O) {
  if (!F)
    throw RootError("find_root: no function");
  if (!std::isfinite(A) || !std::isfinite(B) || A == B)
    throw RootError("find_root: the interval " + interval(A, B) +
                    " must have two different, finite ends");
  if (!(O.AbsoluteTolerance >= 0) || !(O.RelativeTolerance >= 0) ||
      !(O.FunctionTolerance >= 0) || !std::isfinite(O.AbsoluteTolerance) ||
      !std::isfinite(O.RelativeTolerance) ||
      !std::isfinite(O.FunctionTolerance))
    throw RootError("find_root: tolerances must be finite and not negative");
  if (O.MaxEvaluations < 3)
    throw RootError("find_root: MaxEvaluations must be at least 3, not " +
                    std::to_string(O.MaxEvaluations));
  if (A > B)
    std::swap(A, B);

  std::vector<std::pair<double, double>> Seen; // (x, f(x)) in order
  auto Eval = [&](double X) {
    double V = F(X);
    Seen.emplace_back(X, V);
    if (!std::isfinite(V))
      throw RootError("find_root: f(" + num(X) + ") = " + num(V) +
                          " while searching " + interval(A, B) +
                          ": f must be finite on the interval",
                      RootFailure::NotFinite, X);
    return V;
  };
  auto ValueAt = [&](double X) {
    for (auto It = Seen.rbegin(); It != Seen.rend(); ++It)
      if (It->first == X)
        return It->second;
    return Eval(X); // not reached: the ends of a bracket were evaluated
  };

  const double FA = Eval(A), FB = Eval(B);
  RootResult R;
  auto Answer = [&](double Lo, double Hi, RootStop Stop) {
    double FLo = ValueAt(Lo), FHi = ValueAt(Hi);
    R.Lower = Lo;
    R.Upper = Hi;
    bool LoBetter = std::fabs(FLo) <= std::fabs(FHi);
    R.Root = LoBetter ? Lo : Hi;
    R.Value = LoBetter ? FLo : FHi;
    R.Evaluations = static_cast<int>(Seen.size());
    R.Stop = R.Value == 0 ? RootStop::ExactZero : Stop;
    return R;
  };
  if (FA == 0 || FB == 0)
    return Answer(FA == 0 ? A : B, FA == 0 ? A : B, RootStop::ExactZero);
  if ((FA < 0) == (FB < 0))
    throw RootError("find_root: f does not change sign on " + interval(A, B) +
                        ": f(a) = " + num(FA) + ", f(b) = " + num(FB) +
                        "; give an interval whose ends have values of opposite "
                        "signs (find_root_near widens one from a guess)",
                    RootFailure::NoSignChange);
  if (std::min(std::fabs(FA), std::fabs(FB)) <= O.FunctionTolerance)
    return Answer(A, B, RootStop::FunctionTolerance);

  std::optional<RootStop> Stop;
  auto Tol = [&](double Lo, double Hi) {
    Stop = narrowEnough(O, Lo, Hi, Seen.back().second);
    return Stop.has_value();
  };
  std::uintmax_t Iterations = static_cast<std::uintmax_t>(O.MaxEvaluations - 2);
  std::pair<double, double> Bracket =
      boost::math::tools::toms748_solve(Eval, A, B, FA, FB, Tol, Iterations);
  const double Lo = Bracket.first, Hi = Bracket.second;
  const double FLo = ValueAt(Lo), FHi = ValueAt(Hi);
  if (FLo == 0 || FHi == 0)
    return Answer(Lo, Hi, RootStop::ExactZero);
  if (!Stop)
    Stop = narrowEnough(O, Lo, Hi, Seen.back().second);
  if (!Stop)
    throw RootError(
        "find_root: no convergence within " + std::to_string(O.MaxEvaluations) +
            " evaluations of f: a root is in " + interval(Lo, Hi) + " (width " +
            num(Hi - Lo) + ", f = " + num(FLo) + " and " + num(FHi) +
            "), wider than the tolerance; raise RootOptions::MaxEvaluations or "
            "the tolerance",
        RootFailure::NoConvergence);
  const double Initial = std::max(std::fabs(FA), std::fabs(FB));
  if (std::min(std::fabs(FLo), std::fabs(FHi)) > Initial)
    throw RootError("find_root: f changes sign in " + interval(Lo, Hi) +
                        " but |f| grows there to " +
                        num(std::min(std::fabs(FLo), std::fabs(FHi))) +
                        " (it was " + num(Initial) + " at the ends of " +
                        interval(A, B) +
                        "): a pole or a singularity of f, not a root",
                    RootFailure::Pole, 0.5 * (Lo + Hi));
  return Answer(Lo, Hi, *Stop);
}

RootResult find_root(const ScalarFunction &F, double A, double B, double Tol) {
  if (!(Tol >= 0) || !std::isfinite(Tol))
    throw RootError("find_root: the tolerance must be finite and not "
                    "negative, not " +
                    num(Tol));
  RootOptions O;
  O.AbsoluteTolerance = Tol;
  return find_root(F, A, B, O);
}

RootResult find_root_near(const ScalarFunction &F, double Guess, double Step,
                          const RootOptions &O, int MaxExpansions) {
  if (!F)
    throw RootError("find_root_near: no function");
  if (!std::isfinite(Guess) || !(Step > 0) || !std::isfinite(Step))
    throw RootError("find_root_near: a finite guess and a positive step");
  double A = Guess - Step, B = Guess + Step;
  double FA = F(A), FB = F(B);
  int Evaluations = 2;
  for (int I = 0; I < MaxExpansions && std::isfinite(FA) && std::isfinite(FB) &&
                  (FA < 0) == (FB < 0) && FA != 0 && FB != 0;
       ++I) {
    Step *= 2;
    A = Guess - Step;
    B = Guess + Step;
    FA = F(A);
    FB = F(B);
    Evaluations += 2;
  }
  if (!std::isfinite(FA) || !std::isfinite(FB))
    throw RootError("find_root_near: f is not finite at the ends of " +
                        interval(A, B) + " (f = " + num(FA) + ", " + num(FB) +
                        ") while widening around " + num(Guess),
                    RootFailure::NotFinite);
  if ((FA < 0) == (FB < 0) && FA != 0 && FB != 0)
    throw RootError(
        "find_root_near: f does not change sign on " + interval(A, B) +
            " around " + num(Guess) + " (f = " + num(FA) + ", " + num(FB) +
            ") after " + std::to_string(MaxExpansions) +
            " doublings: there may be no root, or an even number of "
            "them close together; give a bracket to find_root",
        RootFailure::NoSignChange);
  RootResult R = find_root(F, A, B, O);
  R.Evaluations += Evaluations;
  return R;
}

void c05adf(const double &a, const double &b, const double &eps,
            const double &eta, const ScalarFunction &f, double &x, int &ifail) {
  const bool Hard = ifail == 0;
  auto Fail = [&](int Code, const std::string &Why,
                  RootFailure Reason = RootFailure::BadInput) {
    if (Hard)
      throw RootError("c05adf (IFAIL = " + std::to_string(Code) + "): " + Why,
                      Reason, x);
    ifail = Code;
  };
  if (!(eps > 0) || a == b)
    return Fail(1, "needs eps > 0 and a != b (eps = " + num(eps) +
                       ", interval " + interval(a, b) + ")");
  RootOptions O;
  O.AbsoluteTolerance = eps;
  O.RelativeTolerance = 0;
  O.FunctionTolerance = std::max(eta, 0.0);
  O.MaxEvaluations = 1000;
  try {
    RootResult R = find_root(f, a, b, O);
    x = R.Root;
    if (R.Stop == RootStop::PrecisionLimit)
      return Fail(2,
                  "eps = " + num(eps) +
                      " is below double precision here; x = " + num(x) +
                      " is as close as doubles get",
                  RootFailure::NoConvergence);
    ifail = 0;
  } catch (const RootError &E) {
    switch (E.reason()) {
    case RootFailure::BadInput:
    case RootFailure::NoSignChange:
      return Fail(1, E.what(), E.reason());
    case RootFailure::Pole:
      x = E.location(); // where f changes sign
      return Fail(3, E.what(), E.reason());
    case RootFailure::NotFinite:
    case RootFailure::NoConvergence:
      return Fail(4, E.what(), E.reason());
    }
  }
}

//===-- Nonlinear systems
//--------------------------------------------------===//

const char *methodName(NonlinearMethod M) {
  switch (M) {
  case NonlinearMethod::LineSearch:
    return "LineSearch";
  case NonlinearMethod::Newton:
    return "Newton";
  case NonlinearMethod::Picard:
    return "Picard";
  }
  return "unknown";
}

namespace {

struct KinsolRun {
  SUNContext Ctx = nullptr;
  N_Vector U = nullptr, UScale = nullptr, FScale = nullptr;
  void *Mem = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  const detail::SystemFunction *F = nullptr;
  const detail::SystemJacobian *J = nullptr;
  Eigen::Index N = 0;
  Eigen::VectorXd In;
  Eigen::MatrixXd Jac;
  std::string LastMessage;
  bool ResizedOutput = false;
  /// Picard: L is the Jacobian at the start, computed once. (KINSOL 6.4
  /// sets its linear solver up at every Picard iteration; it is handed the
  /// same matrix each time.)
  bool HoldJacobian = false;
  long JacobianComputations = 0;
  /// What F threw inside KINSOL: rethrown once KINSOL returns.
  std::exception_ptr Thrown;

  ~KinsolRun() {
    if (Mem)
      KINFree(&Mem);
    if (LS)
      SUNLinSolFree(LS);
    if (A)
      SUNMatDestroy(A);
    for (N_Vector V : {U, UScale, FScale})
      if (V)
        N_VDestroy(V);
    if (Ctx)
      SUNContext_Free(&Ctx);
  }
};

using detail::view;

/// Runs a user callback inside KINSOL: an exception is kept for rethrowing
/// and turned into an unrecoverable failure (it must not unwind through C).
template <typename Body> int guarded(KinsolRun *R, Body &&B) {
  try {
    return B();
  } catch (...) {
    R->Thrown = std::current_exception();
    return -1;
  }
}

int systemFunction(N_Vector U, N_Vector FVal, void *Data) {
  auto *R = static_cast<KinsolRun *>(Data);
  return guarded(R, [&] {
    R->In = view(U);
    Eigen::VectorXd V = (*R->F)(R->In);
    if (V.size() != R->N) {
      R->ResizedOutput = true;
      return -1;
    }
    view(FVal) = V;
    return V.allFinite() ? 0 : 1; // 1: recoverable, KINSOL may step back
  });
}

int systemJacobian(N_Vector U, N_Vector, SUNMatrix J, void *Data, N_Vector,
                   N_Vector) {
  auto *R = static_cast<KinsolRun *>(Data);
  return guarded(R, [&] {
    if (!R->HoldJacobian || R->JacobianComputations == 0) {
      R->In = view(U);
      (*R->J)(R->In, R->Jac);
      ++R->JacobianComputations;
    }
    if (R->Jac.rows() != R->N || R->Jac.cols() != R->N)
      return -1;
    Eigen::Map<Eigen::MatrixXd>(SM_DATA_D(J), R->N, R->N) = R->Jac;
    return R->Jac.allFinite() ? 0 : 1;
  });
}

void kinsolHandler(int, const char *, const char *Function, char *Msg,
                   void *Data) {
  auto *R = static_cast<KinsolRun *>(Data);
  R->LastMessage = std::string(Function) + ": " + Msg;
}

std::string kinsolSuggestion(int Flag, const NonlinearOptions &O,
                             long PivotColumn) {
  switch (Flag) {
  case KIN_LINESEARCH_NONCONV:
    return "the line search found no step that reduces |F| enough: near the "
           "last iterate |F| has a local minimum that is not a root (there "
           "may be no solution nearby), or the problem is badly scaled; try "
           "another starting point, or set XScale and FScale";
  case KIN_MAXITER_REACHED:
    return "no convergence within " + std::to_string(O.MaxIterations) +
           " iterations; raise NonlinearOptions::MaxIterations or start "
           "nearer a solution" +
           (O.Method != NonlinearMethod::LineSearch
                ? std::string(", or use NonlinearMethod::LineSearch")
                : std::string());
  case KIN_MXNEWT_5X_EXCEEDED:
    return "five steps in a row of the maximum length: |F| may decrease "
           "only towards infinity (no root in that direction), or the "
           "scaling is wrong; try another starting point or set XScale";
  case KIN_LINESEARCH_BCFAIL:
    return "the line search kept failing its beta-condition (too little "
           "progress per step): scale the problem (XScale, FScale) or start "
           "elsewhere";
  case KIN_LINSOLV_NO_RECOVERY:
  case KIN_LSETUP_FAIL:
  case KIN_LSOLVE_FAIL:
    return "the Jacobian is singular at the last iterate" +
           (PivotColumn > 0
                ? " (no pivot in column " + std::to_string(PivotColumn) + ")"
                : std::string()) +
           ": the equations may be dependent there, or the iterate a "
           "critical point of F; start elsewhere";
  case KIN_SYSFUNC_FAIL:
  case KIN_REPTD_SYSFUNC_ERR:
    return "F returned NaN or Inf at iterates KINSOL tried, or resized its "
           "output";
  case KIN_FIRST_SYSFUNC_ERR:
    return "F returned NaN or Inf at the starting point";
  default:
    return "";
  }
}

std::string kinsolFlagName(int Flag) {
  std::string S;
  if (char *Name = KINGetReturnFlagName(Flag)) {
    S = Name;
    std::free(Name);
  }
  return S;
}

/// Whether the Newton step at X is undefined or huge (over 1e6 times the
/// iterate's scaled size): J is singular or nearly so where F is not zero.
/// If so, an estimate of J's 1-norm condition number (infinite if exactly
/// singular); otherwise none.
std::optional<double> nearlySingularAt(const detail::SystemJacobian &J,
                                       const Eigen::VectorXd &X,
                                       const Eigen::VectorXd &FX,
                                       const NonlinearOptions &O) {
  Eigen::MatrixXd Jm;
  J(X, Jm);
  if (Jm.rows() != X.size() || Jm.cols() != X.size() || !Jm.allFinite())
    return std::nullopt;
  Eigen::FullPivLU<Eigen::MatrixXd> LU(Jm);
  if (!LU.isInvertible())
    return std::numeric_limits<double>::infinity();
  Eigen::VectorXd Step = LU.solve(FX);
  Eigen::VectorXd Scale =
      O.XScale.size() ? O.XScale : Eigen::VectorXd::Ones(X.size());
  const double StepNorm = (Step.array() * Scale.array()).abs().maxCoeff();
  const double Size = (X.array() * Scale.array()).abs().maxCoeff();
  if (std::isfinite(StepNorm) && StepNorm <= 1e6 * (1.0 + Size))
    return std::nullopt;
  const double RCond = LU.rcond();
  return RCond > 0 ? 1.0 / RCond : std::numeric_limits<double>::infinity();
}

} // namespace

NonlinearResult detail::solveNonlinearSystem(const SystemFunction &F,
                                             const SystemJacobian &J,
                                             Differentiation How,
                                             Eigen::VectorXd &X,
                                             const NonlinearOptions &O) {
  const Eigen::Index N = X.size();
  if (N == 0)
    throw NonlinearSystemError("solve_nonlinear_system: no unknowns", X, 0);
  if (!X.allFinite())
    throw NonlinearSystemError(
        "solve_nonlinear_system: the starting point holds NaN or Inf", X,
        std::nan(""));
  if ((O.XScale.size() != 0 && O.XScale.size() != N) ||
      (O.FScale.size() != 0 && O.FScale.size() != N) ||
      (O.XScale.size() && !(O.XScale.array() > 0).all()) ||
      (O.FScale.size() && !(O.FScale.array() > 0).all()))
    throw NonlinearSystemError("solve_nonlinear_system: XScale and FScale "
                               "need " +
                                   std::to_string(N) +
                                   " positive entries (or none)",
                               X, std::nan(""));
  if (!(O.FunctionTolerance > 0) || !(O.StepTolerance >= 0) ||
      O.MaxIterations < 1 || O.AndersonDepth < 0)
    throw NonlinearSystemError(
        "solve_nonlinear_system: FunctionTolerance must be positive, "
        "StepTolerance not negative, MaxIterations at least 1",
        X, std::nan(""));
  Eigen::VectorXd F0 = F(X);
  if (F0.size() != N)
    throw NonlinearSystemError(
        "solve_nonlinear_system: F gives " + std::to_string(F0.size()) +
            " values for " + std::to_string(N) +
            " unknowns; a system needs as many equations as unknowns",
        X, std::nan(""));

  KinsolRun Run;
  Run.F = &F;
  Run.J = &J;
  Run.N = N;
  Run.HoldJacobian = O.Method == NonlinearMethod::Picard;
  auto SetupError = [&](const std::string &What) {
    return NonlinearSystemError("solve_nonlinear_system: " + What + " (" +
                                    Run.LastMessage + ")",
                                X, std::nan(""));
  };
  if (SUNContext_Create(nullptr, &Run.Ctx) != 0)
    throw SetupError("SUNDIALS could not create its context");
  Run.U = N_VNew_Serial(N, Run.Ctx);
  Run.UScale = N_VNew_Serial(N, Run.Ctx);
  Run.FScale = N_VNew_Serial(N, Run.Ctx);
  view(Run.U) = X;
  if (O.XScale.size())
    view(Run.UScale) = O.XScale;
  else
    view(Run.UScale).setOnes();
  if (O.FScale.size())
    view(Run.FScale) = O.FScale;
  else
    view(Run.FScale).setOnes();
  Run.Mem = KINCreate(Run.Ctx);
  if (!Run.Mem)
    throw SetupError("KINSOL could not be created");
  int Flag = 0;
  Flag |= KINSetErrHandlerFn(Run.Mem, kinsolHandler, &Run);
  if (O.Method == NonlinearMethod::Picard && O.AndersonDepth > 0)
    Flag |= KINSetMAA(Run.Mem, std::min<long>(O.AndersonDepth, N));
  Flag |= KINInit(Run.Mem, systemFunction, Run.U);
  Flag |= KINSetUserData(Run.Mem, &Run);
  Flag |= KINSetFuncNormTol(Run.Mem, O.FunctionTolerance);
  if (O.StepTolerance > 0)
    Flag |= KINSetScaledStepTol(Run.Mem, O.StepTolerance);
  Flag |= KINSetNumMaxIters(Run.Mem, O.MaxIterations);
  if (O.Method != NonlinearMethod::Picard)
    Flag |= KINSetMaxSetupCalls(Run.Mem, 1); // a new Jacobian every step
  Run.A = SUNDenseMatrix(N, N, Run.Ctx);
  Run.LS = SUNLinSol_Dense(Run.U, Run.A, Run.Ctx);
  Flag |= KINSetLinearSolver(Run.Mem, Run.LS, Run.A);
  Flag |= KINSetJacFn(Run.Mem, systemJacobian);
  if (Flag != 0)
    throw SetupError("could not set up KINSOL");

  const int Strategy = O.Method == NonlinearMethod::LineSearch ? KIN_LINESEARCH
                       : O.Method == NonlinearMethod::Newton   ? KIN_NONE
                                                               : KIN_PICARD;
  Flag = KINSol(Run.Mem, Run.U, Strategy, Run.UScale, Run.FScale);
  if (Run.Thrown)
    std::rethrow_exception(Run.Thrown); // X is as it was

  NonlinearResult R;
  R.Method = O.Method;
  R.Jacobian = How;
  KINGetNumNonlinSolvIters(Run.Mem, &R.Iterations);
  KINGetNumFuncEvals(Run.Mem, &R.FunctionEvaluations);
  R.JacobianEvaluations = Run.JacobianComputations;
  KINGetNumBacktrackOps(Run.Mem, &R.Backtracks);
  Eigen::VectorXd Last = view(Run.U);
  Eigen::VectorXd FLast = Flag == KIN_FIRST_SYSFUNC_ERR ? F0 : F(Last);
  const bool Finite = FLast.size() == N && FLast.allFinite();
  const double Norm = Finite ? FLast.cwiseAbs().maxCoeff() : std::nan("");
  const double ScaledNorm =
      Finite ? (FLast.array() * view(Run.FScale).array()).abs().maxCoeff()
             : std::nan("");
  const bool Solved = Flag >= 0 && Finite && ScaledNorm <= O.FunctionTolerance;
  if (!Solved) {
    long LinFlag = 0, Pivot = 0;
    KINGetLastLinFlag(Run.Mem, &LinFlag);
    if (LinFlag == SUNLS_LUFACT_FAIL)
      Pivot = static_cast<long>(SUNLinSolLastFlag(Run.LS));
    std::string Why;
    if (Flag >= 0)
      Why = "KINSOL stopped on a step below the step tolerance with |F| "
            "above the tolerance (" +
            num(ScaledNorm) + " > " + num(O.FunctionTolerance) +
            "): the iteration stalled, at a local minimum of |F| that is "
            "not a root, or the tolerance is below F's rounding error (set "
            "FScale or raise FunctionTolerance)";
    else
      Why = kinsolFlagName(Flag) +
            (Run.LastMessage.empty() ? std::string()
                                     : " (" + Run.LastMessage + ")") +
            (Run.ResizedOutput ? std::string(": F resized its output")
                               : ": " + kinsolSuggestion(Flag, O, Pivot));
    if (std::optional<double> Condition =
            Finite && !Run.ResizedOutput ? nearlySingularAt(J, Last, FLast, O)
                                         : std::nullopt)
      Why += "; at the last iterate F does not vanish but the Jacobian is "
             "singular or nearly so (condition estimate " +
             num(*Condition) +
             ", the Newton step is huge): probably a local minimum of |F| "
             "that is not a root, so the system may have no solution near "
             "the start";
    std::string Jac = How == Differentiation::Automatic
                          ? "exact Jacobian"
                          : "finite-difference Jacobian";
    throw NonlinearSystemError(
        std::string("solve_nonlinear_system (") + methodName(O.Method) + ", " +
            Jac + ") failed after " + std::to_string(R.Iterations) +
            " iterations, max |F| = " + num(Norm) +
            " at the last iterate: " + Why,
        Last, Norm);
  }
  R.ResidualNorm = Norm;
  R.ScaledResidualNorm = ScaledNorm;
  X = Last;
  return R;
}

} // namespace oce
