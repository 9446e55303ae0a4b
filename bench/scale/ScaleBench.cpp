//===- ScaleBench.cpp - Event graphs and constraint systems by size -------===//
//
// Issue 9, item 5: how the cost grows with size.
//
//   oce_scale_bench eventgraph N [LAPS]   the ring of test/unit/scale (N
//       units, N/2 ODE and N/2 zero-time, LAPS laps, default 1): the times
//       to build the graph, to validate it, and to simulate it, per unit.
//   oce_scale_bench chain N [SECONDS]     the hanging chain of
//       test/unit/scale/ConstraintScaleTest.cpp (N boxes, 3 N rows), every
//       joint pulled apart by 1 mm, simulated for SECONDS (default 0.05 s,
//       five time constants): the set-up, the time per evaluation of the
//       constraint forces, and the largest separation at the end.
//
// Each run prints one line, in CPU seconds, and the process's peak resident
// memory (VmHWM).
// bench/scale/run.sh runs the sizes of docs/performance.md, each in its own
// process.
//
//===----------------------------------------------------------------------===//

#include "RingToken.h"

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/sequencing/EventGraph.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace {

/// The process's CPU time: on a machine shared with other work it is less
/// disturbed than the wall time (one thread).
double now() { return double(std::clock()) / CLOCKS_PER_SEC; }

long peakKilobytes() {
  std::ifstream In("/proc/self/status");
  std::string Line;
  while (std::getline(In, Line))
    if (Line.rfind("VmHWM:", 0) == 0)
      return std::atol(Line.c_str() + 6);
  return -1;
}

int eventGraph(long Units, long Laps) {
  const long Pairs = Units / 2;
  Token K;
  double T0 = now();
  oce::EventGraph G("ring");
  std::vector<oce::EventUnit *> Run, Pass;
  for (long I = 0; I < Pairs; ++I) {
    Run.push_back(&G.addUnit(std::make_unique<oce::OdeBehavior>(
        "run" + std::to_string(I), K.oscillator())));
    Pass.push_back(&G.addUnit(std::make_unique<oce::InstantBehavior>(
        "pass" + std::to_string(I), [&K](const oce::Clock &) { ++K.passes; })));
  }
  G.start(*Run[0]);
  for (long I = 0; I < Pairs; ++I) {
    G.transition(*Run[I],
                 oce::Condition::rising(
                     [&K](const oce::Clock &) { return K.x; }, "x >= 0"),
                 *Pass[I]);
    if (I + 1 < Pairs) {
      G.transition(*Pass[I], *Run[I + 1]);
      continue;
    }
    G.transition(*Pass[I],
                 oce::Condition::discrete(
                     [&K, Laps, Pairs](const oce::Clock &) {
                       return K.passes == Laps * Pairs;
                     },
                     "laps done"),
                 G.stop());
    G.transition(*Pass[I], *Run[0]);
  }
  double T1 = now();
  G.validate();
  double T2 = now();
  const double End = passTime(Laps * Pairs);
  G.simulate(0.0, End + 1.0, 1.0);
  double T3 = now();
  const bool Right = G.stopped() && K.passes == Laps * Pairs &&
                     std::fabs(G.time() - End) < 1e-5;
  std::printf("eventgraph units %ld laps %ld: build %.3f s, validate %.3f s, "
              "simulate %.3f s (%.1f us per unit entered), %ld steps, "
              "peak %ld KB, %s\n",
              Units, Laps, T1 - T0, T2 - T1, T3 - T2,
              1e6 * (T3 - T2) / double(2 * Laps * Pairs), G.statistics().Steps,
              peakKilobytes(), Right ? "right" : "WRONG");
  return Right ? 0 : 1;
}

int chain(int N, double Seconds) {
  const double L = 0.5, Gap = 1e-3, Tau = 0.01;
  double T0 = now();
  oce::Field_Force Weight(oce::Vector3(0, 0, -9.81));
  oce::ID_Nail Nail(oce::Vector3(0, 0, 0));
  std::vector<std::unique_ptr<oce::ID_Box>> Boxes;
  std::vector<std::unique_ptr<oce::ID_Point>> Points;
  std::vector<oce::PointToPoint *> Joints;
  oce::InverseDynamics System;
  System.setTimeConstant(Tau);
  for (int I = 0; I < N; ++I) {
    Boxes.push_back(std::make_unique<oce::ID_Box>(
        1.0, oce::Vector3(0.05, 0.05, L),
        oce::Vector3(0, 0, -(I + 0.5) * L - I * Gap)));
    Boxes.back()->add_force(Weight);
    System.add_body(*Boxes.back());
  }
  auto Point = [&](int I, int End) -> oce::ID_Point & {
    Points.push_back(std::make_unique<oce::ID_Point>(
        oce::Vector3(0, 0, End * L / 2), *Boxes[I]));
    return *Points.back();
  };
  System.PointToNail(Nail, Point(0, +1));
  for (int I = 0; I + 1 < N; ++I)
    Joints.push_back(&System.PointToPoint(Point(I, -1), Point(I + 1, +1)));
  double T1 = now();
  // The first frame: the first evaluation analyses A's pattern.
  System.simulate(0.0, 0.0, 1.0);
  double T2 = now();
  long E0 = System.statistics().Evaluations;
  System.simulate(0.0, Seconds, Seconds);
  double T3 = now();
  long Evaluations = System.statistics().Evaluations - E0;
  double Worst = 0, Force = 0;
  for (oce::PointToPoint *J : Joints)
    Worst = std::max(Worst, System.deviation(*J).cwiseAbs().maxCoeff());
  for (oce::PointToPoint *J : Joints)
    Force += std::fabs(System.lambda(*J)[2]);
  double T4 = now();
  // Critically damped from rest: D0 (1 + t/tau) e^(-t/tau).
  const double Expected = Gap * (1 + Seconds / Tau) * std::exp(-Seconds / Tau);
  std::printf("chain boxes %d rows %d: set-up %.3f s, first evaluation "
              "%.3f s, %ld evaluations in %.3f s (%.1f ms each), "
              "%ld steps, reading %d forces %.3f s, separation %.3g "
              "(critically damped: %.3g), peak %ld KB\n",
              N, 3 * N, T1 - T0, T2 - T1, Evaluations, T3 - T2,
              1e3 * (T3 - T2) / double(Evaluations ? Evaluations : 1),
              System.statistics().Integrator.Steps, N - 1, T4 - T3, Worst,
              Expected, peakKilobytes());
  (void)Force;
  return 0;
}

} // namespace

int main(int Argc, char **Argv) {
  if (Argc >= 3 && !std::strcmp(Argv[1], "eventgraph"))
    return eventGraph(std::atol(Argv[2]), Argc > 3 ? std::atol(Argv[3]) : 1);
  if (Argc >= 3 && !std::strcmp(Argv[1], "chain"))
    return chain(std::atoi(Argv[2]), Argc > 3 ? std::atof(Argv[3]) : 0.05);
  std::fprintf(stderr, "usage: oce_scale_bench eventgraph UNITS [LAPS]\n"
                       "       oce_scale_bench chain BOXES [SECONDS]\n");
  return 2;
}
