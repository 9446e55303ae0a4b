//===- Dae.cpp - GenericDae: DAEs on IDA ----------------------------------===//
//
// IDA keeps its own y and y'; this file adapts the callbacks (residual,
// iteration matrix, roots), makes the initial values consistent with
// IDACalcIC, turns return flags into DaeErrors with a suggestion, and reads
// the statistics.
//
//===----------------------------------------------------------------------===//

#include "oce/generic/Dae.h"

#include "NVectorView.h"

#include <ida/ida.h>
#include <ida/ida_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>

namespace oce {

const char *initializationName(DaeInitialization I) {
  switch (I) {
  case DaeInitialization::GivenDifferential:
    return "GivenDifferential";
  case DaeInitialization::GivenDerivatives:
    return "GivenDerivatives";
  case DaeInitialization::Consistent:
    return "Consistent";
  }
  return "unknown";
}

struct GenericDae::Impl {
  SUNContext Ctx = nullptr;
  N_Vector Y = nullptr, Yp = nullptr, ATol = nullptr, Id = nullptr,
           Dky = nullptr;
  void *Mem = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  std::string LastMessage; ///< from the error handler
  const DaeResidual *Fn = nullptr;
  const DaeJacobianFunction *Jac = nullptr; ///< null: IDA's DQ
  const DaeRootFunction *Gn = nullptr;
  int N = 0, RootCount = 0;
  Eigen::VectorXd YIn, YpIn, R, GOut;
  Eigen::MatrixXd J;
  /// What a user function threw inside IDA: rethrown once IDA returns.
  std::exception_ptr Thrown;

  void rethrowUserException() {
    if (Thrown) {
      std::exception_ptr E = Thrown;
      Thrown = nullptr;
      std::rethrow_exception(E);
    }
  }

  ~Impl() {
    if (Mem)
      IDAFree(&Mem);
    if (LS)
      SUNLinSolFree(LS);
    if (A)
      SUNMatDestroy(A);
    for (N_Vector V : {Y, Yp, ATol, Id, Dky})
      if (V)
        N_VDestroy(V);
    if (Ctx)
      SUNContext_Free(&Ctx);
  }
};

namespace {

using detail::view;

/// Runs a user callback inside IDA: an exception is kept for rethrowing and
/// turned into an unrecoverable failure (it must not unwind through C).
template <typename Body> int guarded(GenericDae::Impl *P, Body &&B) {
  try {
    return B();
  } catch (...) {
    P->Thrown = std::current_exception();
    return -1;
  }
}

int residual(realtype T, N_Vector Y, N_Vector Yp, N_Vector R, void *Data) {
  auto *P = static_cast<GenericDae::Impl *>(Data);
  return guarded(P, [&] {
    P->YIn = view(Y);
    P->YpIn = view(Yp);
    P->R.setZero(P->N);
    (*P->Fn)(T, P->YIn, P->YpIn, P->R);
    if (P->R.size() != P->N)
      return -1; // unrecoverable: F resized its output
    view(R) = P->R;
    return P->R.allFinite() ? 0 : 1; // 1: recoverable, IDA retries
  });
}

int jacobianCallback(realtype T, realtype Cj, N_Vector Y, N_Vector Yp, N_Vector,
                     SUNMatrix J, void *Data, N_Vector, N_Vector, N_Vector) {
  auto *P = static_cast<GenericDae::Impl *>(Data);
  return guarded(P, [&] {
    P->YIn = view(Y);
    P->YpIn = view(Yp);
    (*P->Jac)(T, Cj, P->YIn, P->YpIn, P->J);
    if (P->J.rows() != P->N || P->J.cols() != P->N)
      return -1;
    Eigen::Map<Eigen::MatrixXd>(SM_DATA_D(J), P->N, P->N) = P->J;
    return P->J.allFinite() ? 0 : 1;
  });
}

int roots(realtype T, N_Vector Y, N_Vector Yp, realtype *G, void *Data) {
  auto *P = static_cast<GenericDae::Impl *>(Data);
  return guarded(P, [&] {
    P->YIn = view(Y);
    P->YpIn = view(Yp);
    P->GOut.setZero(P->RootCount);
    (*P->Gn)(T, P->YIn, P->YpIn, P->GOut);
    if (P->GOut.size() != P->RootCount)
      return -1;
    for (Eigen::Index I = 0; I < P->GOut.size(); ++I)
      G[I] = P->GOut[I];
    return 0;
  });
}

void keepDaeErrorMessage(int, const char *, const char *Function, char *Msg,
                         void *Data) {
  auto *P = static_cast<GenericDae::Impl *>(Data);
  P->LastMessage = std::string(Function) + ": " + Msg;
}

std::string flagName(int Flag) {
  std::string S;
  if (char *Name = IDAGetReturnFlagName(Flag)) {
    S = Name;
    std::free(Name);
  }
  return S;
}

/// What a singular iteration matrix means, with the zero-pivot column the
/// dense LU reported (0 if none).
std::string singularMatrix(long Column) {
  std::string S = "; the iteration matrix dF/dy + cj dF/dy' is singular";
  if (Column > 0)
    S += " (no pivot in column " + std::to_string(Column) + ", that of y[" +
         std::to_string(Column - 1) + "])";
  return S + ": a component that no equation determines, or a DAE of index "
             "2 or higher (an algebraic variable absent from the constraint "
             "that should fix it): differentiate the constraint to reduce "
             "the index";
}

std::string suggestion(int Flag, long PivotColumn, long MaxSteps) {
  if (PivotColumn > 0 || Flag == IDA_LSETUP_FAIL || Flag == IDA_LSOLVE_FAIL)
    return singularMatrix(PivotColumn);
  switch (Flag) {
  case IDA_TOO_MUCH_WORK:
    return "; it took the " + std::to_string(MaxSteps) +
           " steps allowed (setMaxSteps): the solution may be blowing up "
           "(check F for a singularity near this time); otherwise raise the "
           "limit with setMaxSteps or loosen the tolerance";
  case IDA_TOO_MUCH_ACC:
    return "; the tolerance is below what double precision allows: raise it";
  case IDA_ERR_FAIL:
    return "; the error test failed repeatedly with steps this small: the "
           "solution may be singular here, the DAE of index 2 or higher, or "
           "the tolerance too tight";
  case IDA_CONV_FAIL:
  case IDA_NLS_FAIL:
    return "; Newton's method failed repeatedly with steps this small: check "
           "F (and a hand-written Jacobian) near this time; the DAE may be "
           "of index 2 or higher";
  case IDA_RES_FAIL:
  case IDA_REP_RES_ERR:
  case IDA_FIRST_RES_FAIL:
    return "; F returned NaN or Inf, or resized its output";
  case IDA_RTFUNC_FAIL:
    return "; a root function failed (it resized its output)";
  case IDA_BAD_EWT:
    return "; a component has zero error weight: give it a positive "
           "absolute tolerance";
  default:
    return "";
  }
}

std::string icSuggestion(DaeInitialization Mode, int Flag, long Pivot) {
  if (Pivot > 0 || Flag == IDA_LSETUP_FAIL || Flag == IDA_LSOLVE_FAIL) {
    if (Mode == DaeInitialization::GivenDerivatives)
      return "; computing y from y' needs dF/dy nonsingular, and it is not" +
             std::string(Pivot > 0 ? " (no pivot in column " +
                                         std::to_string(Pivot) + ")"
                                   : "") +
             ": give y and use DaeInitialization::GivenDifferential";
    return singularMatrix(Pivot);
  }
  switch (Flag) {
  case IDA_NO_RECOVERY:
  case IDA_CONV_FAIL:
  case IDA_LINESEARCH_FAIL:
  case IDA_NLS_FAIL:
    return "; Newton's method found no consistent values near those given: "
           "the equations may have no solution there, or the variable types "
           "are wrong (declare them with setVariableTypes); give a better "
           "guess of the values computed";
  case IDA_FIRST_RES_FAIL:
  case IDA_RES_FAIL:
  case IDA_REP_RES_ERR:
    return "; F returned NaN or Inf at the initial values, or resized its "
           "output";
  case IDA_BAD_EWT:
    return "; a component has zero error weight: give it a positive "
           "absolute tolerance";
  default:
    return "";
  }
}

} // namespace

GenericDae::GenericDae(int N, double T0, DaeResidual F, double Tol)
    : GenericDae(N, T0, std::move(F), Tol, nullptr) {}

GenericDae::GenericDae(int N, double T0, DaeResidual F, double Tol,
                       DaeJacobianFunction Jac)
    : N(N), CurrentT(T0), F(std::move(F)), Jac(std::move(Jac)), RTol(Tol),
      ATol(Eigen::VectorXd::Constant(N > 0 ? N : 0, Tol)) {
  if (N <= 0)
    throw DaeError("GenericDae: the number of equations must be positive, "
                   "not " +
                   std::to_string(N));
  if (!(Tol > 0) || !std::isfinite(Tol))
    throw DaeError("GenericDae: the tolerance must be positive and finite");
  if (!std::isfinite(T0))
    throw DaeError("GenericDae: the start must be finite");
  if (!this->F)
    throw DaeError("GenericDae: no residual function");
}

GenericDae::~GenericDae() = default;

void GenericDae::setTolerances(double R, const Eigen::VectorXd &A) {
  if (A.size() != N || !(R > 0) || !(A.array() > 0).all() || !A.allFinite())
    throw DaeError("GenericDae::setTolerances: a positive relative "
                   "tolerance and " +
                   std::to_string(N) + " positive absolute ones");
  RTol = R;
  ATol = A;
  P.reset(); // takes effect at the next solve, from the current state
}

void GenericDae::setMaxSteps(long Steps) {
  if (Steps <= 0)
    throw DaeError("GenericDae::setMaxSteps: the limit must be positive, not " +
                   std::to_string(Steps));
  MaxSteps = Steps;
  P.reset(); // takes effect at the next solve, from the current state
}

void GenericDae::setVariableTypes(const std::vector<DaeVariable> &T) {
  if (static_cast<int>(T.size()) != N)
    throw DaeError("GenericDae::setVariableTypes: " + std::to_string(N) +
                   " types, not " + std::to_string(T.size()));
  Types = T;
  TypesDeclared = true;
  P.reset();
}

void GenericDae::setAlgebraic(const std::vector<int> &Indices) {
  std::vector<DaeVariable> T(static_cast<size_t>(N), DaeVariable::Differential);
  for (int I : Indices) {
    if (I < 0 || I >= N)
      throw DaeError("GenericDae::setAlgebraic: component " +
                     std::to_string(I) + " of a system of " +
                     std::to_string(N));
    T[static_cast<size_t>(I)] = DaeVariable::Algebraic;
  }
  setVariableTypes(T);
}

void GenericDae::setInitialization(DaeInitialization Mode) { Init = Mode; }

void GenericDae::setJacobian(DaeJacobian Choice) {
  JacobianChoice = Choice;
  P.reset();
}

void GenericDae::setRootFunction(int Count, DaeRootFunction RootFn) {
  if (Count < 0 || (Count > 0 && !RootFn))
    throw DaeError("GenericDae::setRootFunction: a count of at least 0 and a "
                   "function");
  RootCount = Count;
  G = std::move(RootFn);
  P.reset();
}

Differentiation GenericDae::jacobianMethod() const {
  return Jac && JacobianChoice == DaeJacobian::Automatic
             ? Differentiation::Automatic
             : Differentiation::FiniteDifference;
}

void GenericDae::detectVariableTypes(const Eigen::VectorXd &Y,
                                     const Eigen::VectorXd &Yp) {
  // Component j is algebraic when F does not depend on y'_j: a zero column
  // of dF/dy'. Exactly zero with AD (J(cj = 1) - J(cj = 0)) and with
  // central differences of a function that does not read y'_j.
  Eigen::MatrixXd DfDyp;
  if (Jac) {
    Eigen::MatrixXd J0, J1;
    Jac(CurrentT, 0.0, Y, Yp, J0);
    Jac(CurrentT, 1.0, Y, Yp, J1);
    DfDyp = J1 - J0;
  } else {
    const double T = CurrentT;
    auto OfYp = [&](const Eigen::VectorXd &V) -> Eigen::VectorXd {
      Eigen::VectorXd R = Eigen::VectorXd::Zero(N);
      F(T, Y, V, R);
      return R;
    };
    Eigen::VectorXd Value;
    differentiate(OfYp, Yp, Value, DfDyp);
  }
  if (DfDyp.rows() != N || DfDyp.cols() != N || !DfDyp.allFinite())
    throw DaeError("GenericDae: F returned NaN, Inf or the wrong size at t = " +
                   std::to_string(CurrentT) +
                   " while its variable types were read off it");
  Types.assign(static_cast<size_t>(N), DaeVariable::Differential);
  for (int J = 0; J < N; ++J)
    if ((DfDyp.col(J).array() == 0.0).all())
      Types[static_cast<size_t>(J)] = DaeVariable::Algebraic;
}

void GenericDae::start(const Eigen::VectorXd &Y0, const Eigen::VectorXd &Yp0) {
  if (!TypesDeclared && Init == DaeInitialization::GivenDifferential)
    detectVariableTypes(Y0, Yp0);
  P = std::make_unique<Impl>();
  P->N = N;
  P->Fn = &F;
  P->Jac = Jac && JacobianChoice == DaeJacobian::Automatic ? &Jac : nullptr;
  P->Gn = &G;
  P->RootCount = RootCount;
  if (SUNContext_Create(nullptr, &P->Ctx) != 0)
    throw DaeError("GenericDae: SUNDIALS could not create its context");
  P->Y = N_VNew_Serial(N, P->Ctx);
  P->Yp = N_VNew_Serial(N, P->Ctx);
  P->ATol = N_VNew_Serial(N, P->Ctx);
  P->Id = N_VNew_Serial(N, P->Ctx);
  P->Dky = N_VNew_Serial(N, P->Ctx);
  view(P->Y) = Y0;
  view(P->Yp) = Yp0;
  view(P->ATol) = ATol;
  P->Mem = IDACreate(P->Ctx);
  if (!P->Mem)
    throw DaeError("GenericDae: IDA could not be created");
  int Flag = 0;
  Flag |= IDASetErrHandlerFn(P->Mem, keepDaeErrorMessage, P.get());
  Flag |= IDAInit(P->Mem, residual, CurrentT, P->Y, P->Yp);
  Flag |= IDASetUserData(P->Mem, P.get());
  Flag |= IDASVtolerances(P->Mem, RTol, P->ATol);
  Flag |= IDASetMaxNumSteps(P->Mem, MaxSteps);
  if (!Types.empty()) {
    for (int I = 0; I < N; ++I)
      NV_Ith_S(P->Id, I) =
          Types[static_cast<size_t>(I)] == DaeVariable::Differential ? 1.0
                                                                     : 0.0;
    Flag |= IDASetId(P->Mem, P->Id);
  }
  P->A = SUNDenseMatrix(N, N, P->Ctx);
  P->LS = SUNLinSol_Dense(P->Y, P->A, P->Ctx);
  Flag |= IDASetLinearSolver(P->Mem, P->LS, P->A);
  if (P->Jac)
    Flag |= IDASetJacFn(P->Mem, jacobianCallback);
  if (RootCount > 0)
    Flag |= IDARootInit(P->Mem, RootCount, roots);
  if (Flag != 0)
    throw DaeError("GenericDae: could not set up IDA (" + P->LastMessage + ")");
}

void GenericDae::calculateInitialValues(double TNext) {
  if (Init == DaeInitialization::Consistent) {
    Consistent = true;
    return;
  }
  if (!std::isfinite(TNext) || TNext == CurrentT)
    TNext = CurrentT + 1.0;
  int Mode = Init == DaeInitialization::GivenDerivatives ? IDA_Y_INIT
                                                         : IDA_YA_YDP_INIT;
  int Flag = IDACalcIC(P->Mem, Mode, TNext);
  if (P->Thrown) {
    std::exception_ptr E = P->Thrown;
    P.reset();
    std::rethrow_exception(E);
  }
  if (Flag < 0) {
    long Pivot = 0;
    long LinFlag = 0;
    IDAGetLastLinFlag(P->Mem, &LinFlag);
    if (LinFlag == SUNLS_LUFACT_FAIL)
      Pivot = static_cast<long>(SUNLinSolLastFlag(P->LS));
    std::ostringstream S;
    S << "GenericDae could not make the initial values consistent at t = "
      << CurrentT << " (" << initializationName(Init)
      << "): " << flagName(Flag);
    if (!P->LastMessage.empty())
      S << " (" << P->LastMessage << ")";
    S << icSuggestion(Init, Flag, Pivot);
    P.reset(); // nothing half-initialized survives
    throw DaeError(S.str());
  }
  IDAGetConsistentIC(P->Mem, P->Y, P->Yp);
  LastY = view(P->Y);
  LastYp = view(P->Yp);
  Consistent = true;
}

void GenericDae::makeConsistent(Eigen::VectorXd &Y, Eigen::VectorXd &Yp,
                                double TNext) {
  if (Y.size() != N || Yp.size() != N)
    throw DaeError("GenericDae::makeConsistent: y and y' need " +
                   std::to_string(N) + " components, not " +
                   std::to_string(Y.size()) + " and " +
                   std::to_string(Yp.size()));
  if (!Y.allFinite() || !Yp.allFinite())
    throw DaeError("GenericDae::makeConsistent: y or y' holds NaN or Inf");
  const bool Same = Y.size() == LastY.size() && Yp.size() == LastYp.size() &&
                    Y == LastY && Yp == LastYp;
  if (Consistent && Same) {
    if (!P)
      start(Y, Yp); // after a restore or a new setting: the state is a
                    // solution already
    return;
  }
  Consistent = false;
  if (!P) {
    start(Y, Yp);
  } else {
    view(P->Y) = Y;
    view(P->Yp) = Yp;
    if (IDAReInit(P->Mem, CurrentT, P->Y, P->Yp) != 0)
      throw DaeError("GenericDae: could not restart (" + P->LastMessage + ")");
  }
  LastY = Y;
  LastYp = Yp;
  calculateInitialValues(TNext);
  Y = LastY;
  Yp = LastYp;
}

bool GenericDae::solve(double &T, Eigen::VectorXd &Y, Eigen::VectorXd &Yp) {
  if (Y.size() != N || Yp.size() != N)
    throw DaeError("GenericDae::solve: y and y' have " +
                   std::to_string(Y.size()) + " and " +
                   std::to_string(Yp.size()) + " components, the system " +
                   std::to_string(N));
  if (!std::isfinite(T) || T < CurrentT)
    throw DaeError("GenericDae::solve: t = " + std::to_string(T) +
                   " is before the current t = " + std::to_string(CurrentT) +
                   " (integration goes forward)");
  if (!Y.allFinite() || !Yp.allFinite())
    throw DaeError("GenericDae::solve: y or y' holds NaN or Inf at t = " +
                   std::to_string(CurrentT));
  makeConsistent(Y, Yp, T);
  Roots.assign(static_cast<size_t>(RootCount), 0);
  if (T == CurrentT)
    return false;
  realtype Reached = CurrentT;
  int Flag = IDASolve(P->Mem, T, &Reached, P->Y, P->Yp, IDA_NORMAL);
  P->rethrowUserException();
  if (Flag < 0) {
    double H = 0;
    int Order = 0;
    IDAGetLastStep(P->Mem, &H);
    IDAGetLastOrder(P->Mem, &Order);
    long LinFlag = 0, Pivot = 0;
    IDAGetLastLinFlag(P->Mem, &LinFlag);
    if (LinFlag == SUNLS_LUFACT_FAIL)
      Pivot = static_cast<long>(SUNLinSolLastFlag(P->LS));
    std::ostringstream S;
    S << "GenericDae (IDA, BDF) failed at t = " << Reached << " on its way to "
      << T << ", last step " << H << ", order " << Order << ": "
      << flagName(Flag);
    if (!P->LastMessage.empty())
      S << " (" << P->LastMessage << ")";
    S << suggestion(Flag, Pivot, MaxSteps);
    throw DaeError(S.str());
  }
  CurrentT = Reached;
  Y = view(P->Y);
  Yp = view(P->Yp);
  LastY = Y;
  LastYp = Yp;
  bool Root = Flag == IDA_ROOT_RETURN;
  if (Root) {
    IDAGetRootInfo(P->Mem, Roots.data());
    T = Reached;
  }
  return Root;
}

Eigen::VectorXd GenericDae::value(double T) const {
  if (!P)
    throw DaeError("GenericDae::value: nothing integrated yet");
  if (IDAGetDky(P->Mem, T, 0, P->Dky) != 0)
    throw DaeError("GenericDae::value: t = " + std::to_string(T) +
                   " is outside the last step (dense output covers only it)");
  return view(P->Dky);
}

Eigen::VectorXd GenericDae::derivative(double T) const {
  if (!P)
    throw DaeError("GenericDae::derivative: nothing integrated yet");
  if (IDAGetDky(P->Mem, T, 1, P->Dky) != 0)
    throw DaeError("GenericDae::derivative: t = " + std::to_string(T) +
                   " is outside the last step (dense output covers only it)");
  return view(P->Dky);
}

DaeStatistics GenericDae::statistics() const {
  DaeStatistics S;
  if (!P)
    return S;
  IDAGetNumSteps(P->Mem, &S.Steps);
  IDAGetNumResEvals(P->Mem, &S.ResidualEvaluations);
  IDAGetNumJacEvals(P->Mem, &S.JacobianEvaluations);
  IDAGetNumErrTestFails(P->Mem, &S.ErrorTestFailures);
  IDAGetNumNonlinSolvConvFails(P->Mem, &S.NonlinearConvergenceFailures);
  IDAGetLastStep(P->Mem, &S.LastStep);
  IDAGetLastOrder(P->Mem, &S.LastOrder);
  IDAGetCurrentTime(P->Mem, &S.IntegratorTime);
  return S;
}

void GenericDae::save(StateArchive &Out) const {
  Out.write(CurrentT);
  Out.write(std::vector<double>(LastY.data(), LastY.data() + LastY.size()));
  Out.write(std::vector<double>(LastYp.data(), LastYp.data() + LastYp.size()));
}

void GenericDae::restore(StateArchive &In) {
  CurrentT = In.readReal();
  std::vector<double> Y = In.readReals();
  std::vector<double> Yp = In.readReals();
  LastY = Eigen::Map<Eigen::VectorXd>(Y.data(),
                                      static_cast<Eigen::Index>(Y.size()));
  LastYp = Eigen::Map<Eigen::VectorXd>(Yp.data(),
                                       static_cast<Eigen::Index>(Yp.size()));
  Consistent = true; // a saved state is a solution
  P.reset();         // the next solve starts afresh from it
}

} // namespace oce
