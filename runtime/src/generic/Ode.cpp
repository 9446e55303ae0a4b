//===- Ode.cpp - GenericOde: ODEs on SUNDIALS -----------------------------===//
//
// CVODE integrates Adams and BDF, ARKODE's ERKStep the explicit Runge-Kutta
// methods. Both keep their own state vector; this file adapts the callbacks,
// turns return flags into OdeErrors with a suggestion, and reads the
// statistics.
//
//===----------------------------------------------------------------------===//

#include "oce/generic/Ode.h"

#include "NVectorKernels.h"
#include "NVectorView.h"

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <sstream>

namespace oce {

const char *methodName(OdeMethod M) {
  switch (M) {
  case OdeMethod::Automatic:
    return "Automatic";
  case OdeMethod::Adams:
    return "Adams";
  case OdeMethod::BDF:
    return "BDF";
  case OdeMethod::RungeKutta5:
    return "RungeKutta5";
  case OdeMethod::Euler:
    return "Euler";
  case OdeMethod::BDFKrylov:
    return "BDFKrylov";
  }
  return "unknown";
}

struct GenericOde::Impl {
  SUNContext Ctx = nullptr;
  N_Vector Y = nullptr, ATol = nullptr, Dky = nullptr;
  void *Mem = nullptr; ///< CVODE or ERKStep memory
  bool Cvode = true;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  ARKodeButcherTable Table = nullptr;
  std::string LastMessage; ///< from the error handler
  double InitX = 0;        ///< where the integrator was last (re)started
  /// An exception from the user's f or g, held while it cannot cross
  /// SUNDIALS' C frames; rethrown once the integrator has returned.
  std::exception_ptr Thrown;
  const OdeFunction *Fn = nullptr;
  const OdeRootFunction *Gn = nullptr;
  const OdePreconditioner *Pre = nullptr;
  int RootCount = 0;
  Eigen::VectorXd YIn, DyDx, GOut;

  ~Impl() {
    if (Mem) {
      if (Cvode)
        CVodeFree(&Mem);
      else
        ERKStepFree(&Mem);
    }
    if (Table)
      ARKodeButcherTable_Free(Table);
    if (NLS)
      SUNNonlinSolFree(NLS);
    if (LS)
      SUNLinSolFree(LS);
    if (A)
      SUNMatDestroy(A);
    for (N_Vector V : {Y, ATol, Dky})
      if (V)
        N_VDestroy(V);
    if (Ctx)
      SUNContext_Free(&Ctx);
  }
};

namespace {

using detail::view;

int rhs(realtype X, N_Vector Y, N_Vector YDot, void *Data) {
  auto *P = static_cast<GenericOde::Impl *>(Data);
  P->YIn = view(Y);
  P->DyDx.setZero(P->YIn.size());
  try {
    (*P->Fn)(X, P->YIn, P->DyDx);
  } catch (...) {
    P->Thrown = std::current_exception();
    return -1; // unrecoverable: the integrator returns at once
  }
  if (P->DyDx.size() != P->YIn.size())
    return -1; // an unrecoverable error: f resized its output
  view(YDot) = P->DyDx;
  return P->DyDx.allFinite() ? 0 : 1; // 1: recoverable, CVODE retries
}

int roots(realtype X, N_Vector Y, realtype *G, void *Data) {
  auto *P = static_cast<GenericOde::Impl *>(Data);
  P->YIn = view(Y);
  P->GOut.setZero(P->RootCount);
  try {
    (*P->Gn)(X, P->YIn, P->GOut);
  } catch (...) {
    P->Thrown = std::current_exception();
    return -1;
  }
  if (P->GOut.size() != P->RootCount)
    return -1;
  for (Eigen::Index I = 0; I < P->GOut.size(); ++I)
    G[I] = P->GOut[I];
  return 0;
}

int precSetup(realtype X, N_Vector Y, N_Vector, booleantype JacobianOk,
              booleantype *JacobianCurrent, realtype Gamma, void *Data) {
  auto *P = static_cast<GenericOde::Impl *>(Data);
  try {
    *JacobianCurrent = P->Pre->Setup(X, view(Y), JacobianOk != 0, Gamma);
  } catch (...) {
    P->Thrown = std::current_exception();
    return -1;
  }
  return 0;
}

int precSolve(realtype X, N_Vector Y, N_Vector, N_Vector R, N_Vector Z,
              realtype Gamma, realtype, int, void *Data) {
  auto *P = static_cast<GenericOde::Impl *>(Data);
  try {
    P->Pre->Solve(X, view(Y), view(R), view(Z), Gamma);
  } catch (...) {
    P->Thrown = std::current_exception();
    return -1;
  }
  return view(Z).allFinite() ? 0 : 1; // 1: recoverable, CVODE retries
}

void keepOdeErrorMessage(int, const char *, const char *Function, char *Msg,
                         void *Data) {
  auto *P = static_cast<GenericOde::Impl *>(Data);
  P->LastMessage = std::string(Function) + ": " + Msg;
}

bool isBdf(OdeMethod M) {
  return M == OdeMethod::BDF || M == OdeMethod::BDFKrylov;
}

/// What to try after the failure Flag of method M. Collapsed: the step
/// size has shrunk to nothing beside x (a discontinuity, or f undefined
/// just ahead).
std::string suggestion(OdeMethod M, int Flag, long MaxSteps, bool Collapsed) {
  const std::string Steps = std::to_string(MaxSteps);
  if (Flag == CV_TOO_MUCH_WORK && Collapsed)
    return "; it took the " + Steps +
           " steps allowed (setMaxSteps) with the step size collapsed beside "
           "x: f is probably discontinuous here, or NaN or undefined just "
           "beyond x; stop at the discontinuity with a root function or an "
           "event and restart from it (a stiff problem does not shrink the "
           "step this far)";
  if (Flag == CV_TOO_MUCH_WORK && !isBdf(M))
    return "; it took the " + Steps +
           " steps allowed (setMaxSteps): the problem may be stiff, try "
           "OdeMethod::BDF; otherwise raise the limit with setMaxSteps or "
           "loosen the tolerance";
  if (Flag == CV_TOO_MUCH_WORK)
    return "; it took the " + Steps +
           " steps allowed (setMaxSteps): raise the limit with setMaxSteps, "
           "loosen the tolerance, or check f for a singularity near this x";
  if (Flag == CV_TOO_MUCH_ACC)
    return "; the tolerance is below what double precision allows at this "
           "y: loosen it (a relative tolerance of 1e-14 or more, an absolute "
           "one above 1e-16 times |y|)";
  if (Flag == CV_ERR_FAILURE)
    return std::string("; the error test failed repeatedly with steps this "
                       "small: f may be discontinuous here (stop at the "
                       "discontinuity with a root function or an event and "
                       "restart from it), or the solution singular") +
           (isBdf(M) ? "" : "; a stiff problem: try OdeMethod::BDF");
  if (Flag == CV_CONV_FAILURE)
    return isBdf(M) ? "; Newton's iteration failed repeatedly with steps "
                      "this small: check f and its Jacobian near this x "
                      "(a discontinuity or a singularity)"
                    : "; the iteration failed repeatedly with steps this "
                      "small: the problem may be stiff, try OdeMethod::BDF";
  if (Flag == CV_RHSFUNC_FAIL || Flag == CV_REPTD_RHSFUNC_ERR ||
      Flag == CV_UNREC_RHSFUNC_ERR || Flag == CV_FIRST_RHSFUNC_ERR)
    return "; f returned NaN or Inf, or resized its output";
  return "";
}

} // namespace

GenericOde::GenericOde(int N, double X0, OdeFunction F, double Tol)
    : GenericOde(OdeMethod::Adams, N, X0, std::move(F), Tol) {}

GenericOde::GenericOde(OdeMethod Method, int N, double X0, OdeFunction F,
                       double Tol)
    : Method(Method),
      Active(Method == OdeMethod::Automatic ? OdeMethod::Adams : Method),
      SwitchX(std::numeric_limits<double>::quiet_NaN()), N(N), CurrentX(X0),
      PrevX(X0), F(std::move(F)), RTol(Tol),
      ATol(Eigen::VectorXd::Constant(N > 0 ? N : 0, Tol)) {
  if (N <= 0)
    throw OdeError("GenericOde: the number of equations must be positive, "
                   "not " +
                   std::to_string(N));
  if (!(Tol > 0) || !std::isfinite(Tol))
    throw OdeError("GenericOde: the tolerance must be positive and finite");
  if (!std::isfinite(X0))
    throw OdeError("GenericOde: the start must be finite");
  if (!this->F)
    throw OdeError("GenericOde: no derivative function");
}

GenericOde::~GenericOde() = default;

void GenericOde::setTolerances(double R, const Eigen::VectorXd &A) {
  if (A.size() != N || !(R > 0) || !(A.array() > 0).all())
    throw OdeError("GenericOde::setTolerances: a positive relative "
                   "tolerance and " +
                   std::to_string(N) + " positive absolute ones");
  RTol = R;
  ATol = A;
  P.reset(); // takes effect at the next solve, from the current state
}

void GenericOde::setMaxOrder(int Order) {
  if (Order < 0)
    throw OdeError("GenericOde::setMaxOrder: the order must not be negative "
                   "(0: the method's own limit)");
  MaxOrder = Order;
  P.reset(); // takes effect at the next solve, from the current state
}

void GenericOde::setMaxSteps(long Steps) {
  if (Steps <= 0)
    throw OdeError("GenericOde::setMaxSteps: the limit must be positive, not " +
                   std::to_string(Steps));
  MaxSteps = Steps;
  P.reset(); // takes effect at the next solve, from the current state
}

void GenericOde::setKrylovDimension(int MaxL) {
  if (MaxL < 0)
    throw OdeError("GenericOde::setKrylovDimension: the dimension must not "
                   "be negative (0: SUNDIALS' default)");
  KrylovDimension = MaxL;
  P.reset(); // takes effect at the next solve, from the current state
}

void GenericOde::setLinearToleranceFactor(double Factor) {
  if (!(Factor >= 0) || !std::isfinite(Factor))
    throw OdeError("GenericOde::setLinearToleranceFactor: the factor must be "
                   "finite and not negative (0: CVODE's default)");
  LinearToleranceFactor = Factor;
  P.reset(); // takes effect at the next solve, from the current state
}

void GenericOde::setPreconditioner(OdePreconditioner Pre) {
  if (static_cast<bool>(Pre.Setup) != static_cast<bool>(Pre.Solve))
    throw OdeError("GenericOde::setPreconditioner: needs both Setup and "
                   "Solve (or neither, for none)");
  Preconditioner = std::move(Pre);
  P.reset(); // takes effect at the next solve, from the current state
}

void GenericOde::setRootFunction(int Count, OdeRootFunction RootFn) {
  RootCount = Count;
  G = std::move(RootFn);
  P.reset();
}

void GenericOde::start(const Eigen::VectorXd &Y0) {
  P = std::make_unique<Impl>();
  P->InitX = CurrentX;
  P->Fn = &F;
  P->Gn = &G;
  P->RootCount = RootCount;
  if (SUNContext_Create(nullptr, &P->Ctx) != 0)
    throw OdeError("GenericOde: SUNDIALS could not create its context");
  P->Y = N_VNew_Serial(N, P->Ctx);
  P->ATol = N_VNew_Serial(N, P->Ctx);
  P->Dky = N_VNew_Serial(N, P->Ctx);
  // Before the integrator clones Y for its own vectors: see NVectorKernels.h.
  for (N_Vector V : {P->Y, P->ATol, P->Dky})
    detail::useCompiledKernels(V);
  view(P->Y) = Y0;
  view(P->ATol) = ATol;
  P->Cvode = Active == OdeMethod::Adams || isBdf(Active);
  int Flag = 0;
  if (P->Cvode) {
    P->Mem = CVodeCreate(isBdf(Active) ? CV_BDF : CV_ADAMS, P->Ctx);
    Flag |= CVodeInit(P->Mem, rhs, CurrentX, P->Y);
    Flag |= CVodeSetUserData(P->Mem, P.get());
    Flag |= CVodeSetErrHandlerFn(P->Mem, keepOdeErrorMessage, P.get());
    Flag |= CVodeSVtolerances(P->Mem, RTol, P->ATol);
    Flag |= CVodeSetMaxNumSteps(P->Mem, MaxSteps);
    if (MaxOrder > 0) // CVODE keeps its own limit if this one is higher
      Flag |=
          CVodeSetMaxOrd(P->Mem, std::min(MaxOrder, isBdf(Active) ? 5 : 12));
    if (Active == OdeMethod::BDF) {
      P->A = SUNDenseMatrix(N, N, P->Ctx);
      P->LS = SUNLinSol_Dense(P->Y, P->A, P->Ctx);
      Flag |= CVodeSetLinearSolver(P->Mem, P->LS, P->A);
    } else if (Active == OdeMethod::BDFKrylov) {
      // Matrix-free: no SUNMatrix, J v by CVODE's difference quotient.
      const bool Pre = static_cast<bool>(Preconditioner.Solve);
      P->LS = SUNLinSol_SPGMR(P->Y, Pre ? SUN_PREC_LEFT : SUN_PREC_NONE,
                              KrylovDimension, P->Ctx);
      Flag |= P->LS ? 0 : -1;
      Flag |= CVodeSetLinearSolver(P->Mem, P->LS, nullptr);
      Flag |= CVodeSetEpsLin(P->Mem, LinearToleranceFactor); // 0: default
      if (Pre) {
        P->Pre = &Preconditioner;
        Flag |= CVodeSetPreconditioner(P->Mem, precSetup, precSolve);
      }
    } else {
      P->NLS = SUNNonlinSol_FixedPoint(P->Y, 0, P->Ctx);
      Flag |= CVodeSetNonlinearSolver(P->Mem, P->NLS);
    }
    if (RootCount > 0)
      Flag |= CVodeRootInit(P->Mem, RootCount, roots);
  } else {
    P->Mem = ERKStepCreate(rhs, CurrentX, P->Y, P->Ctx);
    Flag |= ERKStepSetUserData(P->Mem, P.get());
    Flag |= ERKStepSetErrHandlerFn(P->Mem, keepOdeErrorMessage, P.get());
    Flag |= ERKStepSetMaxNumSteps(P->Mem, MaxSteps);
    if (Active == OdeMethod::RungeKutta5) {
      Flag |= ERKStepSVtolerances(P->Mem, RTol, P->ATol);
      Flag |= ERKStepSetTableNum(P->Mem, ARKODE_DORMAND_PRINCE_7_4_5);
    } else {
      realtype C[1] = {0}, A[1] = {0}, B[1] = {1};
      P->Table = ARKodeButcherTable_Create(1, 1, 0, C, A, B, nullptr);
      Flag |= ERKStepSetTable(P->Mem, P->Table);
      Flag |= ERKStepSetFixedStep(P->Mem, EulerStep);
      Flag |= ERKStepSetMaxNumSteps(P->Mem, -1); // fixed steps: no limit
    }
    if (RootCount > 0)
      Flag |= ERKStepRootInit(P->Mem, RootCount, roots);
  }
  if (!P->Mem || Flag != 0)
    throw OdeError(std::string("GenericOde: could not set up ") +
                   methodName(Active) + " (" + P->LastMessage + ")");
}

void GenericOde::prepare(double X, const Eigen::VectorXd &Y,
                         const char *Caller) {
  if (Y.size() != N)
    throw OdeError(std::string(Caller) + ": y has " + std::to_string(Y.size()) +
                   " components, the system " + std::to_string(N));
  if (!std::isfinite(X) || X < CurrentX)
    throw OdeError(std::string(Caller) + ": x = " + std::to_string(X) +
                   " is before the current x = " + std::to_string(CurrentX) +
                   " (integration goes forward)");
  if (!Y.allFinite())
    throw OdeError(std::string(Caller) +
                   ": y holds NaN or Inf at x = " + std::to_string(CurrentX));
  if (Method == OdeMethod::Euler && EulerStep <= 0)
    EulerStep = (X - CurrentX) / 1000.0;
  if (!P) {
    start(Y);
  } else if (Y != LastY) {
    view(P->Y) = Y;         // a reset: restart the multistep history from it
    Earlier = statistics(); // re-initialising zeroes the counters
    P->InitX = CurrentX;
    int Flag = P->Cvode ? CVodeReInit(P->Mem, CurrentX, P->Y)
                        : ERKStepReInit(P->Mem, rhs, CurrentX, P->Y);
    if (Flag != 0)
      throw OdeError("GenericOde: could not restart (" + P->LastMessage + ")");
  }
  Roots.assign(static_cast<size_t>(RootCount), 0);
}

void GenericOde::fail(int Flag, double Reached, double X) const {
  if (P->Thrown) { // the user's own error, as it was thrown
    std::exception_ptr E = P->Thrown;
    P->Thrown = nullptr;
    std::rethrow_exception(E);
  }
  // The step it was trying when it gave up (the last one that succeeded
  // may be far larger), and how many it took.
  double H = 0;
  long Steps = 0;
  if (P->Cvode) {
    CVodeGetCurrentStep(P->Mem, &H);
    CVodeGetNumSteps(P->Mem, &Steps);
  } else {
    ERKStepGetCurrentStep(P->Mem, &H);
    ERKStepGetNumSteps(P->Mem, &Steps);
  }
  long ErrorTestFailures = 0;
  if (P->Cvode)
    CVodeGetNumErrTestFails(P->Mem, &ErrorTestFailures);
  else
    ERKStepGetNumErrTestFails(P->Mem, &ErrorTestFailures);
  std::ostringstream S;
  S << "GenericOde (" << methodName(Active) << ") failed at x = " << Reached
    << " on its way to " << X << ", step size h = " << H << " after " << Steps
    << " steps (" << ErrorTestFailures << " error-test failures): ";
  if (char *Name = P->Cvode ? CVodeGetReturnFlagName(Flag)
                            : ERKStepGetReturnFlagName(Flag)) {
    S << Name;
    std::free(Name);
  }
  if (!P->LastMessage.empty())
    S << " (" << P->LastMessage << ")";
  // A step far below the mean step since the (re)start, or one that x can
  // hardly resolve: not stiffness (whose steps stay near 1 / |J|) but a
  // discontinuity that the error test cannot get across.
  const double Mean =
      Steps > 0 ? std::fabs(Reached - P->InitX) / static_cast<double>(Steps)
                : 0.0;
  const bool Collapsed =
      std::fabs(H) <= 1e-3 * Mean || std::fabs(H) <= 1e-12 * std::fabs(Reached);
  S << suggestion(Active, Flag, MaxSteps, Collapsed);
  throw OdeError(S.str());
}

bool GenericOde::solve(double &X, Eigen::VectorXd &Y) {
  prepare(X, Y, "GenericOde::solve");
  if (X == CurrentX) {
    LastY = Y;
    return false;
  }
  realtype Reached = CurrentX;
  int Flag = Method == OdeMethod::Automatic ? stepAutomatically(X, Reached)
             : P->Cvode ? CVode(P->Mem, X, P->Y, &Reached, CV_NORMAL)
                        : ERKStepEvolve(P->Mem, X, P->Y, &Reached, ARK_NORMAL);
  if (Flag < 0)
    fail(Flag, Reached, X);
  PrevX = CurrentX;
  CurrentX = Reached;
  Y = view(P->Y);
  LastY = Y;
  bool Root = Flag == CV_ROOT_RETURN || Flag == ARK_ROOT_RETURN;
  if (Root) {
    if (P->Cvode)
      CVodeGetRootInfo(P->Mem, Roots.data());
    else
      ERKStepGetRootInfo(P->Mem, Roots.data());
    X = Reached;
  }
  return Root;
}

double GenericOde::step(double XMax, Eigen::VectorXd &Y) {
  prepare(XMax, Y, "GenericOde::step");
  if (XMax == CurrentX) {
    LastY = Y;
    return CurrentX;
  }
  realtype Reached = CurrentX;
  int Flag = 0;
  if (Method == OdeMethod::Automatic) {
    Flag = stepAutomatically(XMax, Reached, /*OneStep=*/true);
  } else if (P->Cvode) {
    CVodeSetStopTime(P->Mem, XMax);
    Flag = CVode(P->Mem, XMax, P->Y, &Reached, CV_ONE_STEP);
  } else {
    ERKStepSetStopTime(P->Mem, XMax);
    Flag = ERKStepEvolve(P->Mem, XMax, P->Y, &Reached, ARK_ONE_STEP);
  }
  if (Flag < 0)
    fail(Flag, Reached, XMax);
  // One step per call has no limit of its own: MaxSteps steps that do not
  // reach XMax fail as solve() would (a step size that has collapsed at a
  // discontinuity would otherwise creep on forever).
  if (XMax != StepsTarget) {
    StepsTarget = XMax;
    StepsTowards = 0;
  }
  if (Method != OdeMethod::Euler && Reached < XMax &&
      ++StepsTowards > MaxSteps) {
    P->LastMessage.clear();
    fail(CV_TOO_MUCH_WORK, Reached, XMax);
  }
  PrevX = CurrentX;
  CurrentX = Reached;
  Y = view(P->Y);
  LastY = Y;
  return CurrentX;
}

void GenericOde::restart(double X, const Eigen::VectorXd &Y) {
  if (Y.size() != N || !Y.allFinite() || !std::isfinite(X))
    throw OdeError("GenericOde::restart: needs a finite x and " +
                   std::to_string(N) + " finite components");
  CurrentX = PrevX = X;
  LastY = Y;
  StepsTowards = 0;
  if (!P)
    return; // the first step starts the integrator from LastY
  view(P->Y) = Y;
  Earlier = statistics(); // re-initialising zeroes the counters
  P->InitX = X;
  int Flag = P->Cvode ? CVodeReInit(P->Mem, X, P->Y)
                      : ERKStepReInit(P->Mem, rhs, X, P->Y);
  if (Flag != 0)
    throw OdeError("GenericOde: could not restart (" + P->LastMessage + ")");
}

Eigen::VectorXd GenericOde::value(double X) const {
  if (!P)
    throw OdeError("GenericOde::value: nothing integrated yet");
  int Flag = P->Cvode ? CVodeGetDky(P->Mem, X, 0, P->Dky)
                      : ERKStepGetDky(P->Mem, X, 0, P->Dky);
  if (Flag != 0)
    throw OdeError("GenericOde::value: x = " + std::to_string(X) +
                   " is outside the last step (dense output covers only it)");
  return view(P->Dky);
}

void GenericOde::switchToBdf(double At) {
  OdeStatistics Before = statistics();
  Eigen::VectorXd Y = view(P->Y);
  CurrentX = At;
  Active = OdeMethod::BDF;
  SwitchX = At;
  P.reset();
  start(Y);
  Earlier = Before;
}

int GenericOde::stepAutomatically(double X, double &Reached, bool OneStep) {
  // Adams with fixed-point iteration converges only while h L < 1: on a
  // stiff problem CVODE must cut the step after each convergence failure.
  // Many failures per step over a window of steps is the sign to switch.
  // The window lives in the object: in one-step mode it spans calls.
  constexpr long Window = 25;
  constexpr double FailuresPerStep = 0.2;
  if (PendingSwitch) { // seen at the end of the last step, taken now
    PendingSwitch = false;
    switchToBdf(CurrentX);
  }
  long LastFails = 0, LastSteps = 0;
  if (Active == OdeMethod::Adams) {
    CVodeGetNumNonlinSolvConvFails(P->Mem, &LastFails);
    CVodeGetNumSteps(P->Mem, &LastSteps);
  }
  CVodeSetStopTime(P->Mem, X);
  for (;;) {
    int Flag = CVode(P->Mem, X, P->Y, &Reached, CV_ONE_STEP);
    bool Failed = Flag < 0;
    bool Done = Flag == CV_TSTOP_RETURN || Flag == CV_ROOT_RETURN ||
                (Flag >= 0 && (Reached >= X || OneStep));
    if (Active != OdeMethod::Adams && (Failed || Done))
      return Done && Flag == CV_ROOT_RETURN ? CV_ROOT_RETURN
             : Done                         ? CV_SUCCESS
                                            : Flag;
    bool Stiff = Failed && (Flag == CV_CONV_FAILURE || Flag == CV_ERR_FAILURE ||
                            Flag == CV_TOO_MUCH_WORK);
    if (!Failed) {
      long Fails = 0, Steps = 0;
      CVodeGetNumNonlinSolvConvFails(P->Mem, &Fails);
      CVodeGetNumSteps(P->Mem, &Steps);
      WindowFails += Fails - LastFails;
      WindowSteps += Steps - LastSteps;
      LastFails = Fails;
      LastSteps = Steps;
      if (WindowSteps >= Window) {
        Stiff = static_cast<double>(WindowFails) >
                FailuresPerStep * static_cast<double>(WindowSteps);
        WindowSteps = WindowFails = 0;
      }
    }
    if (Failed && !Stiff)
      return Flag;
    if (Done) {
      // The step stands (its dense output is still needed): switch at the
      // next call.
      PendingSwitch = PendingSwitch || Stiff;
      return Flag == CV_ROOT_RETURN ? CV_ROOT_RETURN : CV_SUCCESS;
    }
    if (!Stiff)
      continue;
    // Switch: BDF from the last accepted state.
    switchToBdf(Reached);
    CVodeSetStopTime(P->Mem, X);
    LastFails = LastSteps = 0;
  }
}

OdeStatistics GenericOde::statistics() const {
  OdeStatistics S = Earlier;
  if (!P)
    return S;
  OdeStatistics Now;
  if (P->Cvode) {
    CVodeGetNumSteps(P->Mem, &Now.Steps);
    CVodeGetNumRhsEvals(P->Mem, &Now.RhsEvaluations);
    if (isBdf(Active)) { // and the linear solver's difference quotients
      long Lin = 0;
      CVodeGetNumLinRhsEvals(P->Mem, &Lin);
      Now.RhsEvaluations += Lin;
    }
    CVodeGetNumErrTestFails(P->Mem, &Now.ErrorTestFailures);
    CVodeGetLastStep(P->Mem, &Now.LastStep);
    if (Active == OdeMethod::BDF)
      CVodeGetNumJacEvals(P->Mem, &Now.JacobianEvaluations);
    if (Active == OdeMethod::BDFKrylov) {
      CVodeGetNumLinIters(P->Mem, &Now.LinearIterations);
      CVodeGetNumLinConvFails(P->Mem, &Now.LinearConvergenceFailures);
      CVodeGetNumPrecEvals(P->Mem, &Now.PreconditionerEvaluations);
      CVodeGetNumPrecSolves(P->Mem, &Now.PreconditionerSolves);
    }
  } else {
    ERKStepGetNumSteps(P->Mem, &Now.Steps);
    ERKStepGetNumRhsEvals(P->Mem, &Now.RhsEvaluations);
    ERKStepGetNumErrTestFails(P->Mem, &Now.ErrorTestFailures);
    ERKStepGetLastStep(P->Mem, &Now.LastStep);
  }
  S.Steps += Now.Steps;
  S.RhsEvaluations += Now.RhsEvaluations;
  S.JacobianEvaluations += Now.JacobianEvaluations;
  S.ErrorTestFailures += Now.ErrorTestFailures;
  S.LinearIterations += Now.LinearIterations;
  S.LinearConvergenceFailures += Now.LinearConvergenceFailures;
  S.PreconditionerEvaluations += Now.PreconditionerEvaluations;
  S.PreconditionerSolves += Now.PreconditionerSolves;
  S.LastStep = Now.LastStep;
  return S;
}

void GenericOde::save(StateArchive &Out) const {
  Out.write(CurrentX);
  std::vector<double> Y(LastY.data(), LastY.data() + LastY.size());
  Out.write(Y);
}

void GenericOde::restore(StateArchive &In) {
  CurrentX = In.readReal();
  std::vector<double> Y = In.readReals();
  LastY = Eigen::Map<Eigen::VectorXd>(Y.data(),
                                      static_cast<Eigen::Index>(Y.size()));
  P.reset(); // the next solve starts afresh from the restored state
}

} // namespace oce
