//===- LinearSolveBench.cpp - Dense, sparse and banded solves as n grows --===//
//
// solve_linear_system on the tridiagonal -1 2 -1 system of order n, stored
// dense (LU), sparse (SparseLU) and as a BandMatrix (banded LU, LAPACK):
// the automatic choice of each storage. And a wider band (7 sub- and 7
// super-diagonals, diagonally dominant) stored dense, sparse and banded.
// And the band's condition estimate: LAPACK's dgbcon against BandLU's
// (the same estimator over dgbtrs), each after the same dgbtrf.
//
//===----------------------------------------------------------------------===//

#include "oce/generic/LinearSystem.h"
#include "oce/numerical/Lapack.h"
#include "oce/structuring/BandMatrix.h"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdlib>
#include <vector>

extern "C" {
void dgbtrf_(const int *M, const int *N, const int *KL, const int *KU,
             double *AB, const int *LDAB, int *IPIV, int *INFO);
void dgbcon_(const char *NORM, const int *N, const int *KL, const int *KU,
             const double *AB, const int *LDAB, const int *IPIV,
             const double *ANORM, double *RCOND, double *WORK, int *IWORK,
             int *INFO, std::size_t NormLen);
}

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

oce::BandMatrix tridiagonalBand(int N) {
  oce::BandMatrix B(N, N, 1);
  B.diagonal(0).setConstant(2.0);
  B.diagonal(1).setConstant(-1.0);
  B.diagonal(-1).setConstant(-1.0);
  return B;
}

/// Bandwidth 7 either side, entries 1/(1 + |i - j|), 16 on the diagonal.
oce::BandMatrix wideBand(int N) {
  const int W = 7;
  oce::BandMatrix B(N, N, W);
  for (int K = -W; K <= W; ++K)
    B.diagonal(K).setConstant(K == 0 ? 16.0 : 1.0 / (1 + std::abs(K)));
  return B;
}

template <typename Matrix>
void solveLoop(benchmark::State &State, const Matrix &A,
               oce::LinearMethod Expected) {
  const Eigen::Index N = A.rows();
  Eigen::VectorXd B = Eigen::VectorXd::Ones(N), X;
  if (oce::solve_linear_system(A, X, B).Method != Expected) {
    State.SkipWithError("the automatic choice is not the one measured");
    return;
  }
  for (auto _ : State) {
    oce::solve_linear_system(A, X, B);
    benchmark::DoNotOptimize(X.data());
  }
  State.SetComplexityN(N);
}

void BM_BandedLU(benchmark::State &State) {
  solveLoop(State, tridiagonalBand(static_cast<int>(State.range(0))),
            oce::LinearMethod::Banded);
}

void BM_WideDenseLU(benchmark::State &State) {
  solveLoop(State, wideBand(static_cast<int>(State.range(0))).toDense(),
            oce::LinearMethod::LU);
}

void BM_WideSparseLU(benchmark::State &State) {
  solveLoop(State, wideBand(static_cast<int>(State.range(0))).toSparse(),
            oce::LinearMethod::SparseLU);
}

void BM_WideBandedLU(benchmark::State &State) {
  solveLoop(State, wideBand(static_cast<int>(State.range(0))),
            oce::LinearMethod::Banded);
}

/// The tridiagonal band (Width 1) or the wide one (Width 7).
oce::BandMatrix benchBand(int N, int Width) {
  return Width == 1 ? tridiagonalBand(N) : wideBand(N);
}

/// dgbtrf then dgbcon.
void BM_BandFactorDgbcon(benchmark::State &State) {
  const int N = static_cast<int>(State.range(0));
  const int K = static_cast<int>(State.range(1)), LDAB = 3 * K + 1;
  oce::BandMatrix A = benchBand(N, K);
  const double Norm = A.band().cwiseAbs().colwise().sum().maxCoeff();
  std::vector<int> Pivots(N), IWork(N);
  std::vector<double> Work(3 * static_cast<std::size_t>(N));
  for (auto _ : State) {
    Eigen::MatrixXd Factors = Eigen::MatrixXd::Zero(LDAB, N);
    Factors.bottomRows(2 * K + 1) = A.band();
    int Info = 0;
    double RCond = 0.0;
    dgbtrf_(&N, &N, &K, &K, Factors.data(), &LDAB, Pivots.data(), &Info);
    dgbcon_("1", &N, &K, &K, Factors.data(), &LDAB, Pivots.data(), &Norm,
            &RCond, Work.data(), IWork.data(), &Info, 1);
    benchmark::DoNotOptimize(RCond);
  }
  State.SetComplexityN(N);
}

/// oce::BandLU: dgbtrf then dlacn2 over dgbtrs, on the same band.
void BM_BandFactorBandLU(benchmark::State &State) {
  const int N = static_cast<int>(State.range(0));
  const int K = static_cast<int>(State.range(1));
  oce::BandMatrix A = benchBand(N, K);
  for (auto _ : State) {
    oce::BandLU F(A.band(), K, K);
    benchmark::DoNotOptimize(F.rcond());
  }
  State.SetComplexityN(N);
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
BENCHMARK(BM_BandedLU)
    ->RangeMultiplier(4)
    ->Range(16, 16384)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity();
BENCHMARK(BM_BandFactorDgbcon)
    ->ArgsProduct({{256, 1024, 4096, 16384}, {1, 7}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BandFactorBandLU)
    ->ArgsProduct({{256, 1024, 4096, 16384}, {1, 7}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WideDenseLU)
    ->RangeMultiplier(4)
    ->Range(64, 1024)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity();
BENCHMARK(BM_WideSparseLU)
    ->RangeMultiplier(4)
    ->Range(64, 16384)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity();
BENCHMARK(BM_WideBandedLU)
    ->RangeMultiplier(4)
    ->Range(64, 16384)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity();

} // namespace

BENCHMARK_MAIN();
