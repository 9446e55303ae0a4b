//===- ChainBench.cpp - Quantities cost what double costs -----------------===//
//
// Runs the chain kernel on double and on OCE's quantities and checks first
// that both compute bit-identical states (so both did the same arithmetic).
//
//===----------------------------------------------------------------------===//

#include "ChainQuantities.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

constexpr int Nodes = 64;
constexpr int Steps = 2000;

std::vector<double> initialPositions() {
  std::vector<double> X(Nodes);
  for (int I = 0; I < Nodes; ++I)
    X[I] = -0.1 * I;
  return X;
}

void BM_ChainDouble(benchmark::State &State) {
  ChainParameters P;
  std::vector<double> X = initialPositions(), V(Nodes, 0.0);
  for (auto _ : State) {
    runChainDouble(X, V, P, Steps);
    benchmark::DoNotOptimize(X.data());
  }
  State.SetItemsProcessed(State.iterations() * Steps * Nodes);
}

void BM_ChainQuantities(benchmark::State &State) {
  ChainParameters P;
  std::vector<double> X0 = initialPositions();
  std::vector<oce::Length> X(X0.begin(), X0.end());
  std::vector<oce::Velocity> V(Nodes, 0.0);
  for (auto _ : State) {
    runChainQuantities(X, V, P, Steps);
    benchmark::DoNotOptimize(X.data());
  }
  State.SetItemsProcessed(State.iterations() * Steps * Nodes);
}

BENCHMARK(BM_ChainDouble)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ChainQuantities)->Unit(benchmark::kMicrosecond);

/// Both kernels from the same start: the same bits at the end.
bool sameResults() {
  ChainParameters P;
  std::vector<double> X = initialPositions(), V(Nodes, 0.0);
  std::vector<oce::Length> XQ(X.begin(), X.end());
  std::vector<oce::Velocity> VQ(Nodes, 0.0);
  runChainDouble(X, V, P, Steps);
  runChainQuantities(XQ, VQ, P, Steps);
  for (int I = 0; I < Nodes; ++I)
    if (std::memcmp(&X[I], &XQ[I].value, sizeof(double)) != 0 ||
        std::memcmp(&V[I], &VQ[I].value, sizeof(double)) != 0) {
      std::fprintf(stderr, "node %d differs: %.17g %.17g vs %.17g %.17g\n", I,
                   X[I], V[I], XQ[I].value, VQ[I].value);
      return false;
    }
  return true;
}

} // namespace

int main(int argc, char **argv) {
  static_assert(sizeof(oce::Length) == sizeof(double));
  if (!sameResults())
    return EXIT_FAILURE;
  std::printf("double and quantity kernels agree bit for bit\n");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
