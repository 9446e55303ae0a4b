//===- ChainBench.cpp - Inverse dynamics of a chain of boxes (scene S1) ---===//
//
// Scene S1 of the inverse-dynamics issue: N boxes (0.5 x 0.05 x 0.05 m,
// 1 kg) in a chain, link 0 nailed at its end, neighbours joined point to
// point at their shared ends, released horizontal under gravity, frames
// every 1 ms for 10 s, one thread. Reported: 1 ms steps per second of wall
// time (and of the process's CPU time, less disturbed on a shared machine)
// and the largest joint separation seen at any frame.
//
// Run: oce_chain_bench [--tol=1e-6] [--order=q] [--rk5] [N ...] (default
// 50 100 200; --order caps Adams' order, 0 = CVODE's 12).
//
//===----------------------------------------------------------------------===//

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/RigidBody.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

namespace {

struct Result {
  double StepsPerSecond, StepsPerCpuSecond, MaxSeparation;
  long Evaluations, Steps;
};

Result run(int N, double Seconds, double Tolerance, oce::OdeMethod Method,
           int Order) {
  const double L = 0.5;
  oce::Field_Force Gravity(oce::Vector3(0, 0, -9.81));
  std::vector<std::unique_ptr<oce::ID_Box>> Boxes;
  std::vector<std::unique_ptr<oce::ID_Point>> Points;
  oce::ID_Nail Nail(oce::Vector3(0, 0, 0));
  oce::InverseDynamics System;
  System.setIntegrator(Method, Tolerance, Order);
  for (int I = 0; I < N; ++I) {
    Boxes.push_back(std::make_unique<oce::ID_Box>(
        1.0, oce::Vector3(L, 0.05, 0.05), oce::Vector3((I + 0.5) * L, 0, 0)));
    Boxes.back()->add_force(Gravity);
    System.add_body(*Boxes.back());
  }
  std::vector<std::pair<oce::ID_Point *, oce::ID_Point *>> Joints;
  Points.push_back(
      std::make_unique<oce::ID_Point>(oce::Vector3(-L / 2, 0, 0), *Boxes[0]));
  System.PointToNail(Nail, *Points.back());
  for (int I = 0; I + 1 < N; ++I) {
    Points.push_back(
        std::make_unique<oce::ID_Point>(oce::Vector3(L / 2, 0, 0), *Boxes[I]));
    oce::ID_Point *A = Points.back().get();
    Points.push_back(std::make_unique<oce::ID_Point>(oce::Vector3(-L / 2, 0, 0),
                                                     *Boxes[I + 1]));
    oce::ID_Point *B = Points.back().get();
    System.PointToPoint(*A, *B);
    Joints.push_back({A, B});
  }
  double Worst = 0;
  const std::clock_t Cpu0 = std::clock();
  auto Start = std::chrono::steady_clock::now();
  System.simulate(0.0, Seconds, 1e-3, [&](double) {
    for (auto [A, B] : Joints)
      Worst = std::max(Worst, magnitude(A->world() - B->world()));
    Worst = std::max(Worst, magnitude(Points[0]->world() - Nail.position()));
  });
  double Wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - Start)
          .count();
  const double Cpu = double(std::clock() - Cpu0) / CLOCKS_PER_SEC;
  oce::InverseDynamicsStatistics St = System.statistics();
  return {Seconds / 1e-3 / Wall, Seconds / 1e-3 / Cpu, Worst, St.Evaluations,
          St.Integrator.Steps};
}

} // namespace

int main(int Argc, char **Argv) {
  std::vector<int> Sizes;
  double Tolerance = 1e-6;
  int Order = 0;
  oce::OdeMethod Method = oce::OdeMethod::Adams;
  for (int I = 1; I < Argc; ++I)
    if (std::string(Argv[I]).rfind("--tol=", 0) == 0)
      Tolerance = std::atof(Argv[I] + 6);
    else if (std::string(Argv[I]).rfind("--order=", 0) == 0)
      Order = std::atoi(Argv[I] + 8);
    else if (std::string(Argv[I]) == "--rk5")
      Method = oce::OdeMethod::RungeKutta5;
    else
      Sizes.push_back(std::atoi(Argv[I]));
  if (Sizes.empty())
    Sizes = {50, 100, 200};
  std::printf("%6s %14s %10s %16s %12s %12s\n", "N", "steps/s", "(CPU)",
              "max separation", "evaluations", "ODE steps");
  for (int N : Sizes) {
    Result R = run(N, 10.0, Tolerance, Method, Order);
    std::printf("%6d %14.0f %10.0f %16.3e %12ld %12ld\n", N, R.StepsPerSecond,
                R.StepsPerCpuSecond, R.MaxSeparation, R.Evaluations, R.Steps);
    std::fflush(stdout);
  }
  return 0;
}
