//===- CubeBench.cpp - Inverse dynamics of a mass-spring cube (scene S2) --===//
//
// Scene S2 of the inverse-dynamics issue: a flexible cube (ID_FBody) of
// n x n x n points, edge 1 m, mass 1 kg, a Hookean spring on each of the 28
// pairs of points of every hexahedron with k = 1000 * 3 / (n - 1) N/m (or
// ten times that with --stiff), no damping, one top corner nailed where it
// is, released at rest in its rest shape under gravity. Frames every 1 ms
// for --seconds (5 s by default), one thread. Reported per run: 1 ms frames
// per second of wall time (and of the process's CPU time, less disturbed on
// a shared machine), the integrator's steps and derivative evaluations, the
// largest nail deviation, the energy's range against the start in units of
// m g L (9.81 J), and whether the run is stable: it finished, every node
// stayed finite and the energy never rose above its start by more than 1 %
// of m g L. The system is conservative (the nailed point does not move, so
// the nail does no work): energy that grows was put in by the integrator.
//
// Run: oce_cube_bench [--method=adams|bdf|rk5|bdf-krylov] [--tol=1e-6]
//                     [--order=q] [--stiff] [--seconds=5] [--budget=120]
//                     [--preconditioner] [--krylov=L] [--linear-tol=F]
//                     [--save=F] [--reference=F]
//                     [n ...]
// (default n: 8 12; --order caps the order of Adams or BDF, 0 = CVODE's).
// --budget stops a run after that many wall seconds and reports the rate
// over the frames done. --preconditioner: BDFKrylov's GMRES preconditioned
// by the lattice's Newton matrix (InverseDynamics::setPreconditioning).
// --krylov and --linear-tol: BDFKrylov's GMRES dimension and stopping
// factor (InverseDynamics::setKrylov; 0: SUNDIALS' 5 and 0.05).
// --save=F writes the nodes' final positions to F.<n> (F.<n>s with
// --stiff); --reference=F reports the largest difference from those of an
// earlier run (say, one at a much tighter tolerance). The rates are given
// with and without the time of the frame callback's own checks (energy,
// finiteness), which are the benchmark's, not the simulation's.
//
//===----------------------------------------------------------------------===//

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/FlexibleBody.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct Result {
  double StepsPerSecond = 0, StepsPerCpuSecond = 0, Simulated = 0, Wall = 0;
  /// The same rates without the time of the checks in the frame callback.
  double SimPerSecond = 0, SimPerCpuSecond = 0;
  double MaxNail = 0, MaxRise = 0, MinDrop = 0;
  long Evaluations = 0, Steps = 0, Krylov = 0, KrylovFails = 0;
  long PrecSetups = 0, PrecSolves = 0;
  bool Finite = true, Finished = true;
  std::string Failure;
  std::vector<double> Final; ///< the nodes' positions at the end
};

struct OverBudget {};

struct Krylov {
  int Dimension = 0;
  double Factor = 0;
};

Result run(int N, double Seconds, double Tolerance, oce::OdeMethod Method,
           bool Stiff, double Budget, int Order, bool Precondition, Krylov Kr) {
  const double K = (Stiff ? 10.0 : 1.0) * 1000.0 * 3.0 / (N - 1);
  const double G = 9.81, Mass = 1.0, Edge = 1.0;
  oce::ID_FBody Cube(Mass, oce::Vector3(0, 0, -Edge),
                     oce::Vector3(Edge, Edge, 0), N, N, N, K);
  oce::Field_Force Gravity(oce::Vector3(0, 0, -G));
  Cube.add_force(Gravity);
  oce::ID_Nail Nail(oce::Vector3(0, 0, 0));
  oce::ID_Point Corner(oce::Vector3(0, 0, 0), Cube);
  oce::InverseDynamics System;
  System.setIntegrator(Method, Tolerance, Order);
  System.setPreconditioning(Precondition);
  System.setKrylov(Kr.Dimension, Kr.Factor);
  System.add_body(Cube);
  System.PointToNail(Nail, Corner);
  const double E0 = System.energy();
  const double Scale = Mass * G * Edge;
  Result R;
  const std::clock_t Cpu0 = std::clock();
  auto Start = std::chrono::steady_clock::now();
  auto Elapsed = [&Start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         Start)
        .count();
  };
  double CheckWall = 0, CheckCpu = 0;
  try {
    System.simulate(0.0, Seconds, 1e-3, [&](double T) {
      const std::clock_t CheckCpu0 = std::clock();
      const double CheckWall0 = Elapsed();
      R.Simulated = T;
      R.MaxNail =
          std::max(R.MaxNail, magnitude(Corner.world() - Nail.position()));
      double E = System.energy();
      R.MaxRise = std::max(R.MaxRise, (E - E0) / Scale);
      R.MinDrop = std::min(R.MinDrop, (E - E0) / Scale);
      for (int I = 0; I < Cube.nodeCount(); ++I)
        if (!Cube.nodePosition(I).eigen().allFinite())
          R.Finite = false;
      CheckCpu += double(std::clock() - CheckCpu0) / CLOCKS_PER_SEC;
      CheckWall += Elapsed() - CheckWall0;
      if (!R.Finite || Elapsed() > Budget)
        throw OverBudget();
    });
  } catch (const OverBudget &) {
    R.Finished = false;
    R.Failure = R.Finite ? "over the wall-time budget" : "a node is not finite";
  } catch (const oce::Error &E) {
    R.Finished = false;
    R.Failure = E.what();
  }
  R.Wall = Elapsed();
  const double Cpu = double(std::clock() - Cpu0) / CLOCKS_PER_SEC;
  R.StepsPerSecond = R.Simulated / 1e-3 / R.Wall;
  R.StepsPerCpuSecond = R.Simulated / 1e-3 / Cpu;
  R.SimPerSecond = R.Simulated / 1e-3 / (R.Wall - CheckWall);
  R.SimPerCpuSecond = R.Simulated / 1e-3 / (Cpu - CheckCpu);
  for (int I = 0; I < Cube.nodeCount(); ++I)
    for (int C = 0; C < 3; ++C)
      R.Final.push_back(Cube.nodePosition(I)[C]);
  oce::InverseDynamicsStatistics St = System.statistics();
  R.Evaluations = St.Evaluations;
  R.Steps = St.Integrator.Steps;
  R.Krylov = St.Integrator.LinearIterations;
  R.KrylovFails = St.Integrator.LinearConvergenceFailures;
  R.PrecSetups = St.Integrator.PreconditionerEvaluations;
  R.PrecSolves = St.Integrator.PreconditionerSolves;
  return R;
}

oce::OdeMethod parseMethod(const std::string &S) {
  if (S == "adams")
    return oce::OdeMethod::Adams;
  if (S == "bdf")
    return oce::OdeMethod::BDF;
  if (S == "rk5")
    return oce::OdeMethod::RungeKutta5;
  if (S == "bdf-krylov")
    return oce::OdeMethod::BDFKrylov;
  std::fprintf(stderr, "oce_cube_bench: unknown method '%s'\n", S.c_str());
  std::exit(2);
}

} // namespace

int main(int Argc, char **Argv) {
  std::vector<int> Sizes;
  double Tolerance = 1e-6, Seconds = 5.0, Budget = 120.0;
  int Order = 0;
  bool Stiff = false, Precondition = false;
  Krylov Kr;
  std::string SaveTo, Reference; // final positions, one file per n
  oce::OdeMethod Method = oce::OdeMethod::Adams;
  for (int I = 1; I < Argc; ++I) {
    std::string A = Argv[I];
    if (A.rfind("--tol=", 0) == 0)
      Tolerance = std::atof(A.c_str() + 6);
    else if (A.rfind("--method=", 0) == 0)
      Method = parseMethod(A.substr(9));
    else if (A.rfind("--seconds=", 0) == 0)
      Seconds = std::atof(A.c_str() + 10);
    else if (A.rfind("--budget=", 0) == 0)
      Budget = std::atof(A.c_str() + 9);
    else if (A.rfind("--order=", 0) == 0)
      Order = std::atoi(A.c_str() + 8);
    else if (A.rfind("--krylov=", 0) == 0)
      Kr.Dimension = std::atoi(A.c_str() + 9);
    else if (A.rfind("--linear-tol=", 0) == 0)
      Kr.Factor = std::atof(A.c_str() + 13);
    else if (A == "--stiff")
      Stiff = true;
    else if (A == "--preconditioner")
      Precondition = true;
    else if (A.rfind("--save=", 0) == 0)
      SaveTo = A.substr(7);
    else if (A.rfind("--reference=", 0) == 0)
      Reference = A.substr(12);
    else if (A.find_first_not_of("0123456789") == std::string::npos &&
             std::atoi(A.c_str()) >= 2)
      Sizes.push_back(std::atoi(A.c_str()));
    else {
      std::fprintf(stderr,
                   "oce_cube_bench: '%s' is neither an option nor a lattice "
                   "size (2 or more points per edge); the options are in the "
                   "comment at the top of bench/dynamics/CubeBench.cpp\n",
                   A.c_str());
      return 2;
    }
  }
  if (Sizes.empty())
    Sizes = {8, 12};
  std::printf("method %s, tolerance %g, max order %d, %s springs, %g s of "
              "frames, Krylov dimension %d, linear tolerance factor %g%s\n",
              oce::methodName(Method), Tolerance, Order,
              Stiff ? "10x stiff" : "base", Seconds, Kr.Dimension, Kr.Factor,
              Method == oce::OdeMethod::BDFKrylov
                  ? (Precondition ? ", preconditioned" : ", no preconditioner")
                  : "");
  std::printf("%4s %9s %9s %9s %9s %9s %10s %10s %11s %10s %11s %11s  %s\n",
              "n", "k", "steps/s", "(CPU)", "no checks", "(CPU)", "simulated",
              "ODE steps", "evaluations", "max nail", "max dE/mgL",
              "min dE/mgL", "stable");
  for (int N : Sizes) {
    const double K = (Stiff ? 10.0 : 1.0) * 1000.0 * 3.0 / (N - 1);
    Result R = run(N, Seconds, Tolerance, Method, Stiff, Budget, Order,
                   Precondition, Kr);
    bool Stable = R.Finished && R.Finite && R.MaxRise <= 0.01;
    std::printf("%4d %9.2f %9.0f %9.0f %9.0f %9.0f %9.3fs %10ld %11ld %10.1e "
                "%11.2e %11.2e  %s",
                N, K, R.StepsPerSecond, R.StepsPerCpuSecond, R.SimPerSecond,
                R.SimPerCpuSecond, R.Simulated, R.Steps, R.Evaluations,
                R.MaxNail, R.MaxRise, R.MinDrop,
                Stable ? "yes" : (R.Finished ? "no" : "did not finish"));
    if (Method == oce::OdeMethod::BDFKrylov)
      std::printf(" [GMRES iterations %ld, failures %ld; preconditioner "
                  "evaluations %ld, solves %ld]",
                  R.Krylov, R.KrylovFails, R.PrecSetups, R.PrecSolves);
    if (!R.Failure.empty())
      std::printf(" (%s)", R.Failure.c_str());
    const std::string Suffix = "." + std::to_string(N) + (Stiff ? "s" : "");
    if (!SaveTo.empty()) {
      std::ofstream Out(SaveTo + Suffix);
      Out.precision(17);
      for (double V : R.Final)
        Out << V << "\n";
    }
    if (!Reference.empty()) {
      std::ifstream In(Reference + Suffix);
      double V = 0, Max = 0;
      std::size_t K = 0;
      while (In >> V && K < R.Final.size())
        Max = std::max(Max, std::fabs(V - R.Final[K++]));
      if (K == R.Final.size())
        std::printf(" [largest difference from the reference %.1e m]", Max);
      else
        std::printf(" [no reference in %s]", (Reference + Suffix).c_str());
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}
