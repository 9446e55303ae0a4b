//===- BouncingBench.cpp - Event graphs against a CVODE root loop ---------===//
//
// The thesis's bouncing ball (fig. 6.3, restitution 0.9, dropped from 10 m,
// 24 s: 20 impacts) simulated by an EventGraph and by a hand-written loop
// over CVODE's own root finding, with the same method (Adams, fixed-point
// iteration) and tolerances (1e-10). Reported: events per second, and per
// located event the condition evaluations and right-hand-side evaluations.
// The harness refuses to time when the two disagree on an impact time.
//
//===----------------------------------------------------------------------===//

#include "oce/sequencing/EventGraph.h"

#include <benchmark/benchmark.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

constexpr double Gravity = 9.81, Restitution = 0.9, Tol = 1e-10;
constexpr double TEnd = 24.0, Frame = 1.0 / 30;

struct Counts {
  std::vector<double> Impacts;
  long ConditionEvaluations = 0, RhsEvaluations = 0;
  long LocationEvaluations = -1; ///< spent narrowing brackets, if known
};

int fallC(realtype, N_Vector Y, N_Vector D, void *) {
  N_VGetArrayPointer(D)[0] = N_VGetArrayPointer(Y)[1];
  N_VGetArrayPointer(D)[1] = -Gravity;
  return 0;
}

int floorC(realtype, N_Vector Y, realtype *G, void *) {
  G[0] = N_VGetArrayPointer(Y)[0];
  return 0;
}

/// What one writes by hand on CVODE: integrate to each frame, stop at a
/// root, apply the bounce, re-initialise.
Counts cvodeLoop() {
  Counts C;
  SUNContext Ctx;
  SUNContext_Create(nullptr, &Ctx);
  N_Vector Y = N_VNew_Serial(2, Ctx);
  N_VGetArrayPointer(Y)[0] = 10.0;
  N_VGetArrayPointer(Y)[1] = 0.0;
  void *Mem = CVodeCreate(CV_ADAMS, Ctx);
  CVodeInit(Mem, fallC, 0.0, Y);
  CVodeSStolerances(Mem, Tol, Tol);
  CVodeSetMaxNumSteps(Mem, 100000);
  SUNNonlinearSolver NLS = SUNNonlinSol_FixedPoint(Y, 0, Ctx);
  CVodeSetNonlinearSolver(Mem, NLS);
  CVodeRootInit(Mem, 1, floorC);
  int Down = -1;
  CVodeSetRootDirection(Mem, &Down);
  double T = 0.0;
  long Rhs = 0, G = 0;
  for (long K = 1; T < TEnd;) {
    double Out = std::min(TEnd, static_cast<double>(K) * Frame);
    int Flag = CVode(Mem, Out, Y, &T, CV_NORMAL);
    if (Flag == CV_ROOT_RETURN) {
      C.Impacts.push_back(T);
      N_VGetArrayPointer(Y)[1] *= -Restitution;
      long R = 0, Gs = 0;
      CVodeGetNumRhsEvals(Mem, &R);
      CVodeGetNumGEvals(Mem, &Gs);
      Rhs += R;
      G += Gs;
      CVodeReInit(Mem, T, Y);
    } else if (Flag < 0) {
      break;
    } else {
      ++K;
    }
  }
  long R = 0, Gs = 0;
  CVodeGetNumRhsEvals(Mem, &R);
  CVodeGetNumGEvals(Mem, &Gs);
  C.RhsEvaluations = Rhs + R;
  C.ConditionEvaluations = G + Gs;
  SUNNonlinSolFree(NLS);
  CVodeFree(&Mem);
  N_VDestroy(Y);
  SUNContext_Free(&Ctx);
  return C;
}

Counts eventGraph() {
  struct {
    double Y = 10.0, V = 0.0;
  } B;
  oce::OdeModel M;
  M.Size = 2;
  M.Tolerance = Tol;
  M.Get = [&B](Eigen::VectorXd &Y) { Y << B.Y, B.V; };
  M.Set = [&B](const Eigen::VectorXd &Y) {
    B.Y = Y[0];
    B.V = Y[1];
  };
  M.F = [](double, const Eigen::VectorXd &Y, Eigen::VectorXd &D) {
    D << Y[1], -Gravity;
  };
  oce::EventGraph G("bouncing");
  auto Fall = std::make_unique<oce::OdeBehavior>("fall", M);
  oce::OdeBehavior *Ode = Fall.get();
  oce::EventUnit &FallU = G.addUnit(std::move(Fall));
  oce::EventUnit &Bounce = G.addUnit(std::make_unique<oce::InstantBehavior>(
      "bounce", [&B](const oce::Clock &) { B.V = -Restitution * B.V; }));
  G.start(FallU);
  G.transition(FallU,
               oce::Condition::falling([&B](const oce::Clock &) { return B.Y; },
                                       "y <= 0"),
               Bounce);
  G.transition(Bounce, FallU);
  G.simulate(0.0, TEnd, Frame);
  Counts C;
  for (const oce::EventRecord &R : G.events())
    if (R.To == "bounce")
      C.Impacts.push_back(R.Time);
  C.ConditionEvaluations = G.statistics().ConditionEvaluations;
  C.LocationEvaluations = G.statistics().LocationEvaluations;
  C.RhsEvaluations = Ode->statistics().RhsEvaluations;
  return C;
}

bool agree(const Counts &A, const Counts &B) {
  if (A.Impacts.size() != B.Impacts.size())
    return false;
  for (std::size_t I = 0; I < A.Impacts.size(); ++I)
    if (std::fabs(A.Impacts[I] - B.Impacts[I]) > 1e-8 * A.Impacts[I])
      return false;
  return true;
}

template <Counts (*Run)()> void BM_Bouncing(benchmark::State &State) {
  if (!agree(cvodeLoop(), eventGraph())) {
    State.SkipWithError("the two disagree on the impacts");
    return;
  }
  Counts C;
  for (auto _ : State) {
    C = Run();
    benchmark::DoNotOptimize(C.Impacts.data());
  }
  double Events = static_cast<double>(C.Impacts.size());
  State.counters["events"] = Events;
  State.counters["events_per_s"] =
      benchmark::Counter(Events * static_cast<double>(State.iterations()),
                         benchmark::Counter::kIsRate);
  State.counters["conditions_per_event"] =
      static_cast<double>(C.ConditionEvaluations) / Events;
  if (C.LocationEvaluations >= 0)
    State.counters["locating_per_event"] =
        static_cast<double>(C.LocationEvaluations) / Events;
  State.counters["rhs_per_event"] =
      static_cast<double>(C.RhsEvaluations) / Events;
}

BENCHMARK(BM_Bouncing<cvodeLoop>)->Name("BouncingBall/CvodeRootLoop");
BENCHMARK(BM_Bouncing<eventGraph>)->Name("BouncingBall/EventGraph");

} // namespace

BENCHMARK_MAIN();
