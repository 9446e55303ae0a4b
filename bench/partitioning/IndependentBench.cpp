//===- IndependentBench.cpp - Concurrent independent subsystems -----------===//
//
// The speed-up of oce::IndependentSubsystems on this machine's cores: K
// independent inverse-dynamics systems (each a chain of --links boxes
// joined end to end, the first nailed, swinging under gravity from its own
// starting angle), simulated over --seconds with 10 ms frames, sequentially
// and on pools of 1 and 2 threads (or the thread counts given), --runs
// times each, interleaved. Reported per setting: the median wall time, the
// median CPU time of the process (all threads: the work done, which stays
// near the sequential figure when the threads add no overhead), the
// speed-up of the median wall time against the 1-thread pool, the load
// average before and after, and whether every run's final states are
// bit-identical to the sequential run's (they must be: the bench fails
// otherwise).
//
// Run: oce_partitioning_bench [--k=8] [--links=4] [--seconds=4] [--runs=3]
//                             [threads ...]          (default threads: 1 2)
//
//===----------------------------------------------------------------------===//

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/partitioning/IndependentSubsystems.h"
#include "oce/partitioning/ThreadPool.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <stdlib.h> // getloadavg

namespace {

using oce::Vector3;

/// A chain of boxes hanging from a nail, started at angle A from the
/// horizontal: one independent subsystem.
struct Chain {
  std::vector<std::unique_ptr<oce::ID_Box>> Boxes;
  std::vector<std::unique_ptr<oce::ID_Point>> Points;
  oce::ID_Nail Nail{Vector3(0, 0, 0)};
  oce::Field_Force Gravity{Vector3(0, 0, -9.81)};
  oce::InverseDynamics System;

  Chain(int Links, double A) {
    const double L = 0.3;
    const Vector3 Dir(std::cos(A), 0, -std::sin(A));
    const oce::Rotation R = oce::Rotation::fromAxisAngle(Vector3(0, 1, 0), A);
    for (int I = 0; I < Links; ++I) {
      Boxes.push_back(std::make_unique<oce::ID_Box>(1.0, Vector3(L, 0.04, 0.04),
                                                    Dir * (L * (I + 0.5)), R));
      Boxes.back()->add_force(Gravity);
      System.add_body(*Boxes.back());
    }
    auto Point = [this](const Vector3 &P, oce::ID_Box &B) -> oce::ID_Point & {
      Points.push_back(std::make_unique<oce::ID_Point>(P, B));
      return *Points.back();
    };
    System.PointToNail(Nail, Point(Vector3(-L / 2, 0, 0), *Boxes[0]));
    for (int I = 1; I < Links; ++I)
      System.PointToPoint(Point(Vector3(L / 2, 0, 0), *Boxes[I - 1]),
                          Point(Vector3(-L / 2, 0, 0), *Boxes[I]));
  }
};

struct Options {
  int K = 8, Links = 4, Runs = 3;
  double Seconds = 4.0;
  std::vector<int> Threads;
};

double cpuSeconds() {
  timespec T;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &T);
  return T.tv_sec + 1e-9 * T.tv_nsec;
}

double load1() {
  double L[3] = {-1, -1, -1};
  getloadavg(L, 3);
  return L[0];
}

struct Run {
  double Wall, Cpu;
  std::vector<oce::StateArchive> States;
};

/// Threads 0: sequential, no pool.
Run run(const Options &O, int Threads) {
  std::vector<std::unique_ptr<Chain>> Chains;
  oce::IndependentSubsystems Parts;
  for (int I = 0; I < O.K; ++I) {
    Chains.push_back(std::make_unique<Chain>(O.Links, 0.1 + 0.05 * I));
    Parts.add(Chains.back()->System, "chain " + std::to_string(I));
  }
  std::unique_ptr<oce::ThreadPool> Pool;
  if (Threads > 0)
    Pool = std::make_unique<oce::ThreadPool>(Threads);
  const double C0 = cpuSeconds();
  const auto W0 = std::chrono::steady_clock::now();
  if (Pool)
    Parts.simulate(0.0, O.Seconds, 0.01, *Pool);
  else
    Parts.simulate(0.0, O.Seconds, 0.01);
  const auto W1 = std::chrono::steady_clock::now();
  Run R{std::chrono::duration<double>(W1 - W0).count(), cpuSeconds() - C0, {}};
  for (const auto &C : Chains)
    R.States.push_back(C->System.snapshot());
  return R;
}

double median(std::vector<double> V) {
  std::sort(V.begin(), V.end());
  return V[V.size() / 2];
}

int parseInt(const std::string &S, const char *What) {
  char *End = nullptr;
  long V = std::strtol(S.c_str(), &End, 10);
  if (End == S.c_str() || *End || V < 1 || V > 1024) {
    std::fprintf(stderr, "oce_partitioning_bench: bad %s '%s'\n", What,
                 S.c_str());
    std::exit(2);
  }
  return static_cast<int>(V);
}

} // namespace

int main(int Argc, char **Argv) {
  Options O;
  for (int I = 1; I < Argc; ++I) {
    std::string A = Argv[I];
    auto Value = [&A](const char *Key) -> const char * {
      std::string P = std::string("--") + Key + "=";
      return A.rfind(P, 0) == 0 ? A.c_str() + P.size() : nullptr;
    };
    if (const char *V = Value("k"))
      O.K = parseInt(V, "--k");
    else if (const char *V = Value("links"))
      O.Links = parseInt(V, "--links");
    else if (const char *V = Value("runs"))
      O.Runs = parseInt(V, "--runs");
    else if (const char *V = Value("seconds")) {
      O.Seconds = std::atof(V);
      if (!(O.Seconds > 0) || O.Seconds > 1e4) {
        std::fprintf(stderr, "oce_partitioning_bench: bad --seconds '%s'\n", V);
        return 2;
      }
    } else
      O.Threads.push_back(parseInt(A, "thread count"));
  }
  if (O.Threads.empty())
    O.Threads = {1, 2};

  std::printf("K = %d independent chains of %d boxes, %.1f s simulated each "
              "(10 ms frames), %d runs per setting, %u hardware threads\n",
              O.K, O.Links, O.Seconds, O.Runs,
              std::thread::hardware_concurrency());
  const double LoadBefore = load1();
  std::vector<int> Settings = {0};
  Settings.insert(Settings.end(), O.Threads.begin(), O.Threads.end());
  std::vector<std::vector<double>> Wall(Settings.size()), Cpu(Settings.size());
  std::vector<oce::StateArchive> Reference;
  bool Identical = true;
  for (int R = 0; R < O.Runs; ++R)
    for (std::size_t S = 0; S < Settings.size(); ++S) {
      Run X = run(O, Settings[S]);
      Wall[S].push_back(X.Wall);
      Cpu[S].push_back(X.Cpu);
      if (Reference.empty())
        Reference = X.States;
      else
        Identical = Identical && X.States == Reference;
    }
  const double LoadAfter = load1();

  double Base = -1;
  for (std::size_t S = 0; S < Settings.size(); ++S)
    if (Settings[S] == 1)
      Base = median(Wall[S]);
  std::printf("| setting | median wall [s] | median CPU [s] | speed-up vs 1 "
              "thread |\n|---|---|---|---|\n");
  for (std::size_t S = 0; S < Settings.size(); ++S) {
    std::string Name = Settings[S] == 0
                           ? std::string("sequential (no pool)")
                           : std::to_string(Settings[S]) + " thread" +
                                 (Settings[S] > 1 ? "s" : "");
    std::printf("| %s | %.3f | %.3f |", Name.c_str(), median(Wall[S]),
                median(Cpu[S]));
    if (Base > 0)
      std::printf(" %.2f |\n", Base / median(Wall[S]));
    else
      std::printf(" - |\n");
  }
  std::printf("load average (1 min): %.2f before, %.2f after\n", LoadBefore,
              LoadAfter);
  std::printf("final states bit-identical in every run: %s\n",
              Identical ? "yes" : "NO");
  return Identical ? 0 : 1;
}
