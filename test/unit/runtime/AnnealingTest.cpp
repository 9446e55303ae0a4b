//===- AnnealingTest.cpp - Simulated annealing on known optima ------------===//

#include "oce/generic/Annealing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

namespace {

using oce::AdaptiveSchedule;
using oce::AnnealingOptions;
using oce::AnnealingRng;
using oce::AnnealingStop;
using oce::GeometricSchedule;

constexpr double Pi = 3.14159265358979323846;

struct City {
  double X, Y;
};
using Tour = std::vector<int>;

/// The length of the closed tour through the cities in the tour's order.
struct TourLength {
  std::vector<City> Cities;
  double operator()(const Tour &T) const {
    double L = 0;
    for (size_t I = 0; I < T.size(); ++I) {
      const City &A = Cities[T[I]], &B = Cities[T[(I + 1) % T.size()]];
      L += std::hypot(A.X - B.X, A.Y - B.Y);
    }
    return L;
  }
};

/// 2-opt: reverse the tour between two positions (changes a copy).
void reverseSegment(Tour &T, AnnealingRng &R) {
  size_t I = oce::randomIndex(R, T.size()), J = oce::randomIndex(R, T.size());
  if (I > J)
    std::swap(I, J);
  std::reverse(T.begin() + I, T.begin() + J + 1);
}

/// The identity tour shuffled with our own random numbers.
Tour shuffled(size_t N, std::uint64_t Seed) {
  Tour T(N);
  std::iota(T.begin(), T.end(), 0);
  AnnealingRng R(Seed);
  for (size_t I = N - 1; I > 0; --I)
    std::swap(T[I], T[oce::randomIndex(R, I + 1)]);
  return T;
}

bool isPermutation(Tour T) {
  std::sort(T.begin(), T.end());
  for (size_t I = 0; I < T.size(); ++I)
    if (T[I] != static_cast<int>(I))
      return false;
  return true;
}

TEST(Annealing, TravellingSalesmanOnACircleFindsThePolygon) {
  // 30 cities at random angles on the unit circle: the shortest tour is the
  // convex polygon in angular order.
  AnnealingRng R(2024);
  std::vector<double> Angles(30);
  for (double &A : Angles)
    A = 2 * Pi * oce::randomUnit(R);
  TourLength Length;
  for (double A : Angles)
    Length.Cities.push_back({std::cos(A), std::sin(A)});
  Tour ByAngle(Angles.size());
  std::iota(ByAngle.begin(), ByAngle.end(), 0);
  std::sort(ByAngle.begin(), ByAngle.end(),
            [&](int A, int B) { return Angles[A] < Angles[B]; });
  const double Optimal = Length(ByAngle);
  Tour Start = shuffled(Angles.size(), 5);
  ASSERT_GT(Length(Start), 3 * Optimal); // far from it to begin with

  auto Result = oce::anneal(Start, Length, reverseSegment);
  EXPECT_NEAR(Result.BestEnergy, Optimal, 1e-12);
  EXPECT_TRUE(isPermutation(Result.Best));
  EXPECT_DOUBLE_EQ(Length(Result.Best), Result.BestEnergy);
  EXPECT_EQ(Result.Stop, AnnealingStop::Frozen) << oce::stopName(Result.Stop);
  // The statistics add up: the start, 200 samples for T0, one per proposal.
  const oce::AnnealingStatistics &S = Result.Statistics;
  EXPECT_EQ(S.Evaluations, 1 + 200 + S.Proposals);
  EXPECT_EQ(S.Stages, static_cast<int>(Result.History.size()));
  EXPECT_EQ(S.Proposals, 1000L * S.Stages);
  EXPECT_LT(S.LastTemperature, S.InitialTemperature);
  long Accepted = 0;
  for (const oce::AnnealingStage &St : Result.History)
    Accepted += St.Accepted;
  EXPECT_EQ(Accepted, S.Accepted);
}

TEST(Annealing, TravellingSalesmanMatchesBruteForce) {
  // Nine random cities in the unit square: all 8! tours from city 0.
  AnnealingRng R(99);
  TourLength Length;
  for (int I = 0; I < 9; ++I)
    Length.Cities.push_back({oce::randomUnit(R), oce::randomUnit(R)});
  Tour T(9);
  std::iota(T.begin(), T.end(), 0);
  double Optimal = Length(T);
  while (std::next_permutation(T.begin() + 1, T.end()))
    Optimal = std::min(Optimal, Length(T));
  for (std::uint64_t Seed : {1u, 2u, 3u}) {
    AnnealingOptions O;
    O.Seed = Seed;
    auto Result = oce::anneal(shuffled(9, Seed), Length, reverseSegment,
                              GeometricSchedule(1.0, 1e-3, 0.9, 200), O);
    EXPECT_NEAR(Result.BestEnergy, Optimal, 1e-12) << "seed " << Seed;
    EXPECT_EQ(Result.Stop, AnnealingStop::FinalTemperature);
    // From 1 to below 1e-3 by 0.9: ceil(ln 1e-3 / ln 0.9) = 66 stages.
    EXPECT_EQ(Result.Statistics.Stages, 66);
  }
}

TEST(Annealing, TheSameSeedGivesTheSameRun) {
  AnnealingRng R(7);
  TourLength Length;
  for (int I = 0; I < 25; ++I)
    Length.Cities.push_back({oce::randomUnit(R), oce::randomUnit(R)});
  AdaptiveSchedule S;
  S.MovesPerStage = 300;
  AnnealingOptions O;
  O.Seed = 42;
  auto A = oce::anneal(shuffled(25, 1), Length, reverseSegment, S, O);
  auto B = oce::anneal(shuffled(25, 1), Length, reverseSegment, S, O);
  EXPECT_EQ(A.Best, B.Best);
  EXPECT_EQ(A.BestEnergy, B.BestEnergy);
  EXPECT_EQ(A.Last, B.Last);
  EXPECT_EQ(A.Statistics.Evaluations, B.Statistics.Evaluations);
  EXPECT_EQ(A.Statistics.Accepted, B.Statistics.Accepted);
  EXPECT_EQ(A.Statistics.InitialTemperature, B.Statistics.InitialTemperature);
  ASSERT_EQ(A.History.size(), B.History.size());
  for (size_t I = 0; I < A.History.size(); ++I)
    EXPECT_EQ(A.History[I].MeanEnergy, B.History[I].MeanEnergy);
  // Another seed: another run, just as valid.
  O.Seed = 43;
  auto C = oce::anneal(shuffled(25, 1), Length, reverseSegment, S, O);
  EXPECT_NE(C.Statistics.Accepted, A.Statistics.Accepted);
  EXPECT_TRUE(isPermutation(C.Best));
  EXPECT_DOUBLE_EQ(Length(C.Best), C.BestEnergy);
  EXPECT_LT(C.BestEnergy, 0.6 * Length(shuffled(25, 1)));
}

/// Wells every 50 points, 60 deep, on a parabola with its bottom at 700:
/// f(i) = (i - 700)^2 / 1000 + 30 (1 - cos(2 pi i / 50)) on i in [0, 1000].
double wells(const int &I) {
  return (I - 700.0) * (I - 700.0) / 1000 +
         30 * (1 - std::cos(2 * Pi * I / 50));
}
/// A step of 1 to 25 either way, reflected at the ends of the grid: never
/// from the bottom of one well to the next (about 50 apart).
int step(const int &I, AnnealingRng &R) {
  int D = 1 + static_cast<int>(oce::randomIndex(R, 25));
  int J = oce::randomUnit(R) < 0.5 ? I - D : I + D;
  return J < 0 ? -J : J > 1000 ? 2000 - J : J;
}

TEST(Annealing, MultimodalFunctionOnAGridReachesTheGlobalMinimum) {
  // Descent alone (a temperature far below the wells' depth) stays in the
  // well it starts in: the function does have local minima.
  auto Quench = oce::anneal(0, wells, step, GeometricSchedule(1e-6, 1e-9, 0.5));
  EXPECT_EQ(Quench.Best, 3); // the first well's bottom, moved by the slope
  EXPECT_NEAR(Quench.BestEnergy, 487.9157, 1e-4);
  // Annealing crosses them to the bottom at 700, from either end.
  for (int Start : {0, 1000}) {
    auto A = oce::anneal(Start, wells, step);
    EXPECT_EQ(A.Best, 700) << "from " << Start;
    EXPECT_EQ(A.BestEnergy, 0.0);
    auto G = oce::anneal(Start, wells, step, GeometricSchedule(100, 0.1, 0.9));
    EXPECT_EQ(G.Best, 700) << "from " << Start;
  }
}

TEST(Annealing, AdaptiveInitialTemperatureGivesTheTargetAcceptance) {
  // Random tours of 40 cities.
  AnnealingRng R(11);
  TourLength Length;
  for (int I = 0; I < 40; ++I)
    Length.Cities.push_back({oce::randomUnit(R), oce::randomUnit(R)});
  const Tour Start = shuffled(40, 3);
  for (double Target : {0.3, 0.5, 0.8, 0.95}) {
    AdaptiveSchedule S;
    S.InitialAcceptance = Target;
    S.TemperatureSamples = 1000;
    S.MovesPerStage = 300;
    AnnealingOptions O;
    O.MaxEvaluations = 1 + 1000 + 300; // the first stage only
    auto A = oce::anneal(Start, Length, reverseSegment, S, O);
    ASSERT_EQ(A.History.size(), 1u);
    EXPECT_EQ(A.Stop, AnnealingStop::MaxEvaluations);
    const double T0 = A.Statistics.InitialTemperature;
    // Moves of another random walk (what T0 was solved on, new samples):
    // the mean acceptance probability of the uphill ones.
    AnnealingRng W(1000 + static_cast<std::uint64_t>(100 * Target));
    Tour C = Start;
    double Sum = 0;
    int Up = 0;
    for (int I = 0; I < 4000; ++I) {
      Tour N = C;
      reverseSegment(N, W);
      double D = Length(N) - Length(C);
      if (D > 0) {
        Sum += std::exp(-D / T0);
        ++Up;
      }
      C = N;
    }
    // Measured: 0.307, 0.512, 0.806 and 0.950 for 0.3, 0.5, 0.8, 0.95.
    EXPECT_NEAR(Sum / Up, Target, 0.02) << "target " << Target;
    // The chain itself accepts fewer as it settles into better tours, whose
    // uphill moves are larger: over its first 300 moves 0.17, 0.40, 0.75
    // and 0.94. Near the target where one starts (0.8 and up).
    double Chain = A.History[0].uphillAcceptance();
    EXPECT_LT(Chain, Target + 0.02) << "target " << Target;
    if (Target >= 0.8)
      EXPECT_NEAR(Chain, Target, 0.06) << "target " << Target;
  }
  // A higher target, a higher temperature.
  auto T0 = [&](double Target) {
    AdaptiveSchedule S;
    S.InitialAcceptance = Target;
    AnnealingOptions O;
    O.MaxEvaluations = 202;
    return oce::anneal(shuffled(40, 3), Length, reverseSegment, S, O)
        .Statistics.InitialTemperature;
  };
  EXPECT_LT(T0(0.5), T0(0.9));
  // Every sampled move the same size d: exp(-d / T0) = chi exactly.
  AdaptiveSchedule S;
  std::vector<double> Same(10, 2.0);
  EXPECT_NEAR(std::exp(-2.0 / S.initialTemperature(Same)), 0.8, 1e-15);
  std::vector<double> Mixed = {1.0, 3.0, -2.0, 0.5, 7.0};
  double T = S.initialTemperature(Mixed), Sum = 0;
  for (double D : {1.0, 3.0, 0.5, 7.0})
    Sum += std::exp(-D / T);
  EXPECT_NEAR(Sum / 4, 0.8, 1e-12);
}

TEST(Annealing, StoppingRules) {
  // A budget of evaluations.
  AnnealingOptions O;
  O.MaxEvaluations = 5000;
  auto M = oce::anneal(0, wells, step, GeometricSchedule(100, 0.1, 0.999), O);
  EXPECT_EQ(M.Stop, AnnealingStop::MaxEvaluations);
  EXPECT_EQ(M.Statistics.Evaluations, 5000);
  // No improvement for k stages: a flat-bottomed energy never improves
  // after the first downhill step.
  AnnealingOptions K;
  K.MaxStagesWithoutImprovement = 3;
  auto Flat = [](const int &I) { return I == 0 ? 1.0 : 0.0; };
  auto N = oce::anneal(0, Flat, step, GeometricSchedule(1, 1e-6, 0.9, 10), K);
  EXPECT_EQ(N.Stop, AnnealingStop::NoImprovement);
  EXPECT_EQ(N.Statistics.Stages, 4); // the improving one and 3 without
  EXPECT_EQ(N.BestEnergy, 0.0);
  // A target energy: stops at once when reached.
  AnnealingOptions T;
  T.TargetEnergy = 5.0;
  auto E = oce::anneal(0, wells, step, T);
  EXPECT_EQ(E.Stop, AnnealingStop::TargetEnergy);
  EXPECT_LE(E.BestEnergy, 5.0);
  EXPECT_EQ(E.Statistics.Evaluations, 1 + 200 + E.Statistics.Proposals);
  // A final temperature for the adaptive schedule.
  AdaptiveSchedule F;
  F.FinalTemperature = 1.0;
  auto A = oce::anneal(0, wells, step, F);
  EXPECT_EQ(A.Stop, AnnealingStop::FinalTemperature);
  EXPECT_GE(A.Statistics.LastTemperature, 1.0);
}

TEST(Annealing, NeighboursMayReturnOrChangeACopy) {
  // The same moves written both ways give the same run.
  auto Returning = [](const Tour &T, AnnealingRng &R) {
    Tour N = T;
    reverseSegment(N, R);
    return N;
  };
  TourLength Length;
  for (int I = 0; I < 12; ++I)
    Length.Cities.push_back({std::cos(I * 1.3), std::sin(I * 2.1)});
  GeometricSchedule S(0.5, 1e-3, 0.8, 100);
  auto A = oce::anneal(shuffled(12, 4), Length, Returning, S);
  auto B = oce::anneal(shuffled(12, 4), Length, reverseSegment, S);
  EXPECT_EQ(A.Best, B.Best);
  EXPECT_EQ(A.Statistics.Accepted, B.Statistics.Accepted);
}

TEST(Annealing, BadOptionsAreErrors) {
  auto Run = [](const auto &Schedule) {
    oce::anneal(0, wells, step, Schedule);
  };
  EXPECT_THROW(Run(GeometricSchedule(10, 1, 1.0)), oce::Error);
  EXPECT_THROW(Run(GeometricSchedule(10, 1, 1.5)), oce::Error);
  EXPECT_THROW(Run(GeometricSchedule(10, 1, 0.0)), oce::Error);
  EXPECT_THROW(Run(GeometricSchedule(0, 1e-3)), oce::Error);
  EXPECT_THROW(Run(GeometricSchedule(-5, 1e-3)), oce::Error);
  EXPECT_THROW(Run(GeometricSchedule(10, 0)), oce::Error);
  EXPECT_THROW(Run(GeometricSchedule(10, 20)), oce::Error);
  EXPECT_THROW(Run(GeometricSchedule(10, 1, 0.9, 0)), oce::Error);
  try {
    Run(GeometricSchedule(10, 1, 1.0));
  } catch (const oce::Error &E) {
    EXPECT_STREQ(E.what(), "GeometricSchedule: alpha must be in (0, 1) "
                           "(T_{k+1} = alpha T_k), not 1.000000");
  }
  AdaptiveSchedule A;
  A.InitialAcceptance = 1.0;
  EXPECT_THROW(Run(A), oce::Error);
  A = AdaptiveSchedule();
  A.MaxCooling = 1.0;
  EXPECT_THROW(Run(A), oce::Error);
  A = AdaptiveSchedule();
  A.TemperatureSamples = 0;
  EXPECT_THROW(Run(A), oce::Error);
  A = AdaptiveSchedule();
  A.FinalTemperature = -1;
  EXPECT_THROW(Run(A), oce::Error);
  AnnealingOptions Few;
  Few.MaxEvaluations = 200;
  EXPECT_THROW(oce::anneal(0, wells, step, Few), oce::Error);
  // A NaN energy, and a flat one the adaptive schedule can take no scale
  // from.
  auto NaN = [](const int &I) { return I > 3 ? NAN : 1.0; };
  EXPECT_THROW(oce::anneal(0, NaN, step), oce::Error);
  auto Constant = [](const int &) { return 1.0; };
  EXPECT_THROW(oce::anneal(0, Constant, step), oce::Error);
  auto Wall = [](const int &I) { return I > 30 ? INFINITY : 1.0 * I; };
  EXPECT_THROW(oce::anneal(0, Wall, step), oce::Error);
  // (A geometric schedule takes infinite walls: never accepted.)
  auto Walled = oce::anneal(20, Wall, step, GeometricSchedule(5, 0.01));
  EXPECT_EQ(Walled.Best, 0);
  AnnealingRng Rng;
  EXPECT_THROW(oce::randomIndex(Rng, 0), oce::Error);
}

} // namespace
