//===- LinearSolveBench.cpp - Sparse against dense solves as n grows ------===//
//
// solve_linear_system on the tridiagonal -1 2 -1 system of order n, stored
// dense (LU) and sparse (SparseLU): the automatic choice of each storage.
//
//===----------------------------------------------------------------------===//

#include "oce/generic/LinearSystem.h"

#include <benchmark/benchmark.h>

namespace {

Eigen::SparseMatrix<double> tridiagonal(int N) {
  Eigen::SparseMatrix<double> S(N, N);
  S.reserve(Eigen::VectorXi::Constant(N, 3));
  for (int I = 0; I < N; ++I) {
    S.insert(I, I) = 2;
    if (I > 0)
      S.insert(I, I - 1) = -1;
    if (I + 1 < N)
      S.insert(I, I + 1) = -1;
  }
  S.makeCompressed();
  return S;
}

void BM_DenseLU(benchmark::State &State) {
  const int N = static_cast<int>(State.range(0));
  Eigen::MatrixXd A(tridiagonal(N));
  Eigen::VectorXd B = Eigen::VectorXd::Ones(N), X;
  for (auto _ : State) {
    oce::solve_linear_system(A, X, B);
    benchmark::DoNotOptimize(X.data());
  }
  State.SetComplexityN(N);
}

void BM_SparseLU(benchmark::State &State) {
  const int N = static_cast<int>(State.range(0));
  Eigen::SparseMatrix<double> A = tridiagonal(N);
  Eigen::VectorXd B = Eigen::VectorXd::Ones(N), X;
  for (auto _ : State) {
    oce::solve_linear_system(A, X, B);
    benchmark::DoNotOptimize(X.data());
  }
  State.SetComplexityN(N);
}

BENCHMARK(BM_DenseLU)
    ->RangeMultiplier(4)
    ->Range(16, 1024)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity();
BENCHMARK(BM_SparseLU)
    ->RangeMultiplier(4)
    ->Range(16, 16384)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity();

} // namespace

BENCHMARK_MAIN();
