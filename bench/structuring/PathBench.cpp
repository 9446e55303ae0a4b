//===- PathBench.cpp - Evaluating interpolating paths ---------------------===//
//
// BezPath's position and derivatives along a cubic through 81 points of a
// helix, and its re-parametrization by arc length (which integrates |r'|
// and inverts it, a derivative at every step): the work the airplane
// sample's path motion does at every step. Figures in docs/performance.md.
//
//===----------------------------------------------------------------------===//

#include "oce/structuring/Path.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

oce::BezPath helix(int N) {
  std::vector<oce::Vector3> Points;
  for (int I = 0; I < N; ++I) {
    const double A = 0.1 * I;
    Points.push_back(oce::Vector3(std::cos(A), std::sin(A), 0.05 * I));
  }
  return oce::BezPath(Points);
}

/// \p Steps evaluations spread over the path's time.
template <typename F> void along(benchmark::State &State, F Evaluate) {
  const oce::BezPath P = helix(81);
  const int Steps = 1000;
  const double T0 = P.startTime(), Span = P.endTime() - T0;
  for (auto _ : State)
    for (int I = 0; I < Steps; ++I)
      benchmark::DoNotOptimize(Evaluate(P, T0 + Span * I / Steps));
  State.SetItemsProcessed(State.iterations() * Steps);
}

void BM_BezPathPosition(benchmark::State &State) {
  along(State, [](const oce::BezPath &P, double T) { return P.position(T); });
}
BENCHMARK(BM_BezPathPosition);

void BM_BezPathDerivative(benchmark::State &State) {
  const int K = static_cast<int>(State.range(0));
  along(State,
        [K](const oce::BezPath &P, double T) { return P.derivative(T, K); });
}
BENCHMARK(BM_BezPathDerivative)->Arg(1)->Arg(2)->Arg(3);

void BM_BezPathArcLength(benchmark::State &State) {
  const oce::BezPath P = helix(81);
  for (auto _ : State) {
    oce::ArcLengthPath S = P.ReParmArcLength();
    benchmark::DoNotOptimize(S.endTime());
  }
}
BENCHMARK(BM_BezPathArcLength)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
