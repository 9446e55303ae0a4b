//===- StationRouteTest.cpp - Annealing, then smoothing (fig. 3.2) --------===//
//
// References: the shortest order by enumerating every route; with the
// acceleration energy alone, the natural cubic spline through the stations,
// whose tangents solve T[k-1] + 4 T[k] + T[k+1] = 3 (P[k+1] - P[k-1]) with
// 2 T[0] + T[1] = 3 (P[1] - P[0]) and T[m-1] + 2 T[m] = 3 (P[m] - P[m-1])
// (cyclic for a closed route, with no end rows).

#include "oce/approaches/StationRoute.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Dense>

namespace {

using oce::SmoothRoute, oce::SmoothRouteOptions, oce::Vector3;

std::vector<Vector3> scattered(int N, unsigned Seed) {
  std::mt19937 G(Seed);
  std::vector<Vector3> S;
  for (int I = 0; I < N; ++I)
    S.push_back(Vector3((G() % 1000) / 250.0, (G() % 1000) / 250.0, 0));
  return S;
}

double bestOpenLength(const std::vector<Vector3> &S) {
  std::vector<int> O(S.size());
  std::iota(O.begin(), O.end(), 0);
  double Best = 1e300;
  do
    Best = std::min(Best, oce::routeLength(S, O, false));
  while (std::next_permutation(O.begin() + 1, O.end()));
  return Best;
}

TEST(StationRoute, AnnealingFindsTheShortestOrder) {
  for (unsigned Seed : {1u, 2u, 3u}) {
    std::vector<Vector3> S = scattered(8, Seed);
    std::vector<int> O = oce::annealRoute(S);
    EXPECT_EQ(O.front(), 0);
    EXPECT_NEAR(oce::routeLength(S, O, false), bestOpenLength(S), 1e-12)
        << "seed " << Seed;
  }
}

TEST(StationRoute, SmoothRoutePassesThroughTheStationsInOrder) {
  std::vector<Vector3> S = scattered(8, 4);
  std::vector<int> O = oce::annealRoute(S);
  SmoothRouteOptions Opt;
  Opt.Bending = 0.05;
  SmoothRoute R(S, O, Opt);
  ASSERT_EQ(R.endTime(), 7.0);
  for (int K = 0; K < 8; ++K)
    EXPECT_LT(magnitude(R.position(K) - S[O[K]]), 1e-12) << K;
  // C1: the velocity is continuous at the stations.
  for (int K = 1; K < 7; ++K)
    EXPECT_LT(magnitude(R.derivative(K - 1e-9, 1) - R.derivative(K + 1e-9, 1)),
              1e-6);
  EXPECT_LT(R.objective(), R.startObjective());
  EXPECT_GE(R.routeLength(), oce::routeLength(S, O, false) - 1e-9);
  EXPECT_NEAR(R.objective(), R.routeLength() + 0.05 * R.bending(), 1e-9);
  EXPECT_LE(R.result().Stationarity, 1e-4);
}

/// The tangents of the natural (or periodic) cubic spline through P.
std::vector<Eigen::Vector3d> splineTangents(const std::vector<Vector3> &P,
                                            bool Closed) {
  const int N = static_cast<int>(P.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, N), B(N, 3);
  for (int K = 0; K < N; ++K) {
    int Prev = Closed ? (K + N - 1) % N : K - 1;
    int Next = Closed ? (K + 1) % N : K + 1;
    if (!Closed && K == 0) {
      A(0, 0) = 2, A(0, 1) = 1;
      B.row(0) = 3 * (P[1].eigen() - P[0].eigen()).transpose();
    } else if (!Closed && K == N - 1) {
      A(K, K - 1) = 1, A(K, K) = 2;
      B.row(K) = 3 * (P[K].eigen() - P[K - 1].eigen()).transpose();
    } else {
      A(K, Prev) += 1, A(K, K) += 4, A(K, Next) += 1;
      B.row(K) = 3 * (P[Next].eigen() - P[Prev].eigen()).transpose();
    }
  }
  Eigen::MatrixXd T = A.partialPivLu().solve(B);
  std::vector<Eigen::Vector3d> Out;
  for (int K = 0; K < N; ++K)
    Out.push_back(T.row(K).transpose());
  return Out;
}

TEST(StationRoute, AccelerationEnergyAloneGivesTheNaturalSpline) {
  for (bool Closed : {false, true}) {
    std::vector<Vector3> S = scattered(7, 11);
    std::vector<int> O(7);
    std::iota(O.begin(), O.end(), 0);
    SmoothRouteOptions Opt;
    Opt.Closed = Closed;
    Opt.Bending = 1e6; // the length's share: 1e-6 of J
    SmoothRoute R(S, O, Opt);
    std::vector<Eigen::Vector3d> T = splineTangents(S, Closed);
    double Worst = 0;
    for (int K = 0; K < 7; ++K)
      Worst = std::max(Worst, (R.derivative(K, 1).eigen() - T[K]).norm());
    EXPECT_LT(Worst, 1e-6) << (Closed ? "closed" : "open");
    std::printf("%s route, acceleration energy alone: tangents within %.1e of "
                "the natural spline's\n",
                Closed ? "closed" : "open", Worst);
  }
}

TEST(StationRoute, AnnealedStartBeatsAGivenOrder) {
  // The thesis's point: the continuous optimiser improves the route it
  // starts from and keeps its order, so the order annealing found decides
  // how good the smooth route is.
  // Small w (length first: the optimum nearly stops at stations) and
  // larger w, on six sets of stations: every solve converges.
  for (unsigned Seed = 7; Seed <= 12; ++Seed)
    for (double W : {0.01, 0.2}) {
      std::vector<Vector3> S = scattered(9, Seed);
      std::vector<int> Given(9);
      std::iota(Given.begin(), Given.end(), 0);
      SmoothRouteOptions Opt;
      Opt.Bending = W;
      SmoothRoute FromGiven(S, Given, Opt);
      SmoothRoute FromAnnealed(S, oce::annealRoute(S), Opt);
      EXPECT_LT(FromAnnealed.objective(), 0.8 * FromGiven.objective())
          << "seed " << Seed << ", w " << W;
    }
}

TEST(StationRoute, BadInputIsAnError) {
  std::vector<Vector3> S = scattered(4, 1);
  EXPECT_THROW(SmoothRoute(S, {0, 1, 2}), oce::Error);
  EXPECT_THROW(SmoothRoute(S, {0, 1, 1, 2}), oce::Error);
  EXPECT_THROW(oce::annealRoute({Vector3()}), oce::Error);
  SmoothRouteOptions Opt;
  Opt.Bending = -1;
  EXPECT_THROW(SmoothRoute(S, {0, 1, 2, 3}, Opt), oce::Error);
}

} // namespace
