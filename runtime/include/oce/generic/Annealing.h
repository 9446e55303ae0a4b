//===- oce/generic/Annealing.h - Simulated annealing ------------*- C++ -*-===//
//
// Layer 4 (thesis appendix B.5): simulated annealing minimizes an energy over
// a configuration space, usually discrete, by the Metropolis rule: a random
// neighbour C2 of the current configuration C1 is taken when it is lower,
// and with probability exp(-(E2 - E1) / T) when it is higher, while the
// temperature T falls by an annealing schedule.
//
//   auto R = oce::anneal(tour, length, swapTwo, oce::AdaptiveSchedule());
//   R.Best, R.BestEnergy, R.Statistics.Evaluations ...
//
// Generic over the configuration type (anything copyable: a permutation, a
// grid point, a layout), with the energy, the neighbour generator and the
// schedule as arguments:
//
//   double energy(const Config &);
//   Config neighbour(const Config &, oce::AnnealingRng &);   // or
//   void neighbour(Config &, oce::AnnealingRng &);           // changes a copy
//
// Schedules: GeometricSchedule (T_{k+1} = alpha T_k, a fixed number of moves
// per temperature, down to a final temperature) and AdaptiveSchedule (the
// initial temperature solved from sampled uphill moves for a target
// acceptance; cooling by the spread of the energy, Huang, Romeo and
// Sangiovanni-Vincentelli 1986; frozen when uphill moves stop being
// accepted). A schedule of one's own needs the members these two have.
//
// This small algorithm is ours: no Debian library offers annealing over
// arbitrary C++ configuration types (GSL's gsl_siman works on void* with a
// fixed geometric cooling only). The same seed gives the same run: the only
// random numbers are those of the AnnealingRng (std::mt19937_64, fully
// specified by the standard) handed to the neighbour and used for
// acceptance; randomIndex and randomUnit draw from it the same way on every
// platform (std:: distributions may differ between standard libraries).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_GENERIC_ANNEALING_H
#define OCE_GENERIC_ANNEALING_H

#include "oce/core/Error.h"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace oce {

/// The random numbers of an annealing run.
using AnnealingRng = std::mt19937_64;

/// A uniform number in [0, 1) from 53 random bits.
inline double randomUnit(AnnealingRng &R) {
  return static_cast<double>(R() >> 11) * 0x1.0p-53;
}

/// A uniform index in [0, N), N > 0, without modulo bias.
inline std::size_t randomIndex(AnnealingRng &R, std::size_t N) {
  if (N == 0)
    throw Error("oce::randomIndex: no index to choose from (N = 0)");
  const std::uint64_t Range = static_cast<std::uint64_t>(N);
  // Reject the top partial block of 2^64 so that every index is as likely.
  const std::uint64_t Limit =
      std::numeric_limits<std::uint64_t>::max() -
      (std::numeric_limits<std::uint64_t>::max() % Range + 1) % Range;
  std::uint64_t X;
  do
    X = R();
  while (X > Limit);
  return static_cast<std::size_t>(X % Range);
}

/// What one temperature stage saw.
struct AnnealingStage {
  double Temperature = 0;
  long Proposals = 0, Accepted = 0;
  long Uphill = 0, UphillAccepted = 0;   ///< proposals with E2 > E1
  double StartEnergy = 0, EndEnergy = 0; ///< of the current configuration
  /// Of the current configuration after each proposal.
  double MeanEnergy = 0, EnergyStdDev = 0;
  double BestEnergy = 0; ///< the best so far, at the stage's end
  bool Improved = false; ///< the best improved during the stage

  double acceptance() const {
    return Proposals ? static_cast<double>(Accepted) / Proposals : 0.0;
  }
  double uphillAcceptance() const {
    return Uphill ? static_cast<double>(UphillAccepted) / Uphill : 0.0;
  }
};

enum class AnnealingStop {
  FinalTemperature, ///< the schedule's final temperature was reached
  Frozen,           ///< (adaptive) uphill moves stopped being accepted
  NoImprovement,    ///< the best did not improve for the options' k stages
  MaxEvaluations,   ///< the options' budget of energy evaluations is spent
  TargetEnergy,     ///< the best reached the options' target energy
};

inline const char *stopName(AnnealingStop S) {
  switch (S) {
  case AnnealingStop::FinalTemperature:
    return "final temperature";
  case AnnealingStop::Frozen:
    return "frozen";
  case AnnealingStop::NoImprovement:
    return "no improvement";
  case AnnealingStop::MaxEvaluations:
    return "maximum evaluations";
  case AnnealingStop::TargetEnergy:
    return "target energy";
  }
  return "?";
}

/// Rules that hold whatever the schedule.
struct AnnealingOptions {
  /// The seed of the AnnealingRng: the same seed, the same run.
  std::uint64_t Seed = 1;
  /// Energy evaluations in all (the start and any temperature sampling
  /// included).
  long MaxEvaluations = 10'000'000;
  /// Stop after this many stages in a row without a new best (0: never).
  int MaxStagesWithoutImprovement = 100;
  /// Stop as soon as the best energy is at or below this.
  double TargetEnergy = -std::numeric_limits<double>::infinity();
};

/// T_{k+1} = Alpha T_k from InitialTemperature, MovesPerStage proposals at
/// each, until T falls below FinalTemperature.
struct GeometricSchedule {
  double InitialTemperature, FinalTemperature;
  double Alpha = 0.95;
  long MovesPerStage = 1000;

  GeometricSchedule(double Initial, double Final, double Alpha = 0.95,
                    long MovesPerStage = 1000)
      : InitialTemperature(Initial), FinalTemperature(Final), Alpha(Alpha),
        MovesPerStage(MovesPerStage) {}

  void validate() const {
    if (!(InitialTemperature > 0) || !std::isfinite(InitialTemperature))
      throw Error("GeometricSchedule: the initial temperature must be "
                  "positive and finite, not " +
                  std::to_string(InitialTemperature) +
                  " (or let AdaptiveSchedule choose it)");
    if (!(FinalTemperature > 0) || !(FinalTemperature < InitialTemperature))
      throw Error("GeometricSchedule: the final temperature must be positive "
                  "and below the initial one (" +
                  std::to_string(InitialTemperature) + "), not " +
                  std::to_string(FinalTemperature));
    if (!(Alpha > 0 && Alpha < 1))
      throw Error("GeometricSchedule: alpha must be in (0, 1) "
                  "(T_{k+1} = alpha T_k), not " +
                  std::to_string(Alpha));
    if (MovesPerStage < 1)
      throw Error("GeometricSchedule: at least one move per temperature, "
                  "not " +
                  std::to_string(MovesPerStage));
  }
  long temperatureSamples() const { return 0; }
  double initialTemperature(const std::vector<double> &) const {
    return InitialTemperature;
  }
  long movesPerStage() const { return MovesPerStage; }
  double nextTemperature(const AnnealingStage &S) const {
    return Alpha * S.Temperature;
  }
  std::optional<AnnealingStop> stop(const AnnealingStage &, double Next) const {
    if (Next < FinalTemperature)
      return AnnealingStop::FinalTemperature;
    return std::nullopt;
  }
};

/// A schedule that needs no temperature from the user.
///
/// Initial temperature: a random walk of TemperatureSamples moves from the
/// start, every move taken (the chain at infinite temperature, as Huang et
/// al. sample it), gives energy changes dE; T0 solves mean over the uphill
/// ones of exp(-dE / T0) = InitialAcceptance (TOMS 748 on log T), so that at
/// T0 that share of such uphill moves is accepted. Cooling (Huang, Romeo,
/// Sangiovanni-Vincentelli 1986): T_{k+1} = T_k exp(-Lambda T_k / sigma_k),
/// sigma_k the standard deviation of the energy over stage k, the factor kept
/// within [MinCooling, MaxCooling]: fast where the energy hardly changes with T
/// (far above and far below the interesting range), slow where it does. Frozen:
/// a stage that accepted fewer than FrozenAcceptance of its uphill moves and
/// did not end lower than it began. A FinalTemperature > 0 also stops it.
struct AdaptiveSchedule {
  double InitialAcceptance = 0.8;
  long TemperatureSamples = 200;
  long MovesPerStage = 1000;
  double Lambda = 0.7;
  double MinCooling = 0.5, MaxCooling = 0.99;
  double FrozenAcceptance = 1e-3;
  double FinalTemperature = 0;

  void validate() const {
    if (!(InitialAcceptance > 0 && InitialAcceptance < 1))
      throw Error("AdaptiveSchedule: the initial acceptance of uphill moves "
                  "must be in (0, 1), not " +
                  std::to_string(InitialAcceptance));
    if (TemperatureSamples < 1)
      throw Error("AdaptiveSchedule: at least one sampled move to choose the "
                  "initial temperature from, not " +
                  std::to_string(TemperatureSamples));
    if (MovesPerStage < 1)
      throw Error("AdaptiveSchedule: at least one move per temperature, not " +
                  std::to_string(MovesPerStage));
    if (!(Lambda > 0) || !std::isfinite(Lambda))
      throw Error("AdaptiveSchedule: lambda must be positive, not " +
                  std::to_string(Lambda));
    if (!(MinCooling > 0 && MinCooling <= MaxCooling && MaxCooling < 1))
      throw Error("AdaptiveSchedule: the cooling factors must satisfy 0 < "
                  "min <= max < 1, not " +
                  std::to_string(MinCooling) + " and " +
                  std::to_string(MaxCooling));
    if (!(FrozenAcceptance >= 0 && FrozenAcceptance < 1))
      throw Error("AdaptiveSchedule: the frozen acceptance must be in [0, 1), "
                  "not " +
                  std::to_string(FrozenAcceptance));
    if (!(FinalTemperature >= 0) || !std::isfinite(FinalTemperature))
      throw Error("AdaptiveSchedule: the final temperature must be 0 (none) "
                  "or positive, not " +
                  std::to_string(FinalTemperature));
  }
  long temperatureSamples() const { return TemperatureSamples; }
  double initialTemperature(const std::vector<double> &Deltas) const {
    std::vector<double> Up;
    for (double D : Deltas) {
      if (!std::isfinite(D))
        throw Error("AdaptiveSchedule: an energy change of " +
                    std::to_string(D) +
                    " among the sampled moves; the initial temperature needs "
                    "finite energies (or give a GeometricSchedule)");
      if (D > 0)
        Up.push_back(D);
    }
    if (Up.empty()) {
      // Every sampled move went down or nowhere: take the scale of the
      // changes seen (Kirkpatrick's dE / ln(1/chi)).
      double Scale = 0;
      for (double D : Deltas)
        Scale += std::abs(D);
      if (Scale == 0)
        throw Error("AdaptiveSchedule: the energy did not change in " +
                    std::to_string(Deltas.size()) +
                    " sampled moves; no temperature scale to start from");
      return Scale / Deltas.size() / std::log(1 / InitialAcceptance);
    }
    auto [Lo, Hi] = std::minmax_element(Up.begin(), Up.end());
    // At T = max dE / ln(1/chi) every term is >= chi; at T = min dE / 700
    // every term is below e^-700.
    auto Excess = [&](double LogT) {
      double T = std::exp(LogT), Sum = 0;
      for (double D : Up)
        Sum += std::exp(-D / T);
      return Sum / Up.size() - InitialAcceptance;
    };
    double A = std::log(*Lo / 700),
           B = std::log(*Hi / std::log(1 / InitialAcceptance));
    if (Excess(B) <= 0) // all the same size: exact
      return std::exp(B);
    std::uintmax_t Iterations = 200;
    auto Root = boost::math::tools::toms748_solve(
        Excess, A, B, boost::math::tools::eps_tolerance<double>(40),
        Iterations);
    return std::exp((Root.first + Root.second) / 2);
  }
  long movesPerStage() const { return MovesPerStage; }
  double nextTemperature(const AnnealingStage &S) const {
    double Factor = S.EnergyStdDev > 0
                        ? std::exp(-Lambda * S.Temperature / S.EnergyStdDev)
                        : MinCooling;
    return S.Temperature * std::clamp(Factor, MinCooling, MaxCooling);
  }
  std::optional<AnnealingStop> stop(const AnnealingStage &S,
                                    double Next) const {
    if (FinalTemperature > 0 && Next < FinalTemperature)
      return AnnealingStop::FinalTemperature;
    if (S.uphillAcceptance() < FrozenAcceptance &&
        !(S.EndEnergy < S.StartEnergy))
      return AnnealingStop::Frozen;
    return std::nullopt;
  }
};

struct AnnealingStatistics {
  long Evaluations = 0; ///< of the energy, in all
  long Proposals = 0, Accepted = 0;
  int Stages = 0;
  double InitialTemperature = 0;
  double LastTemperature = 0; ///< of the last stage run
};

template <typename Config> struct AnnealingResult {
  Config Best; ///< the lowest configuration seen
  double BestEnergy = 0;
  Config Last; ///< where the chain ended
  double LastEnergy = 0;
  AnnealingStop Stop = AnnealingStop::MaxEvaluations;
  AnnealingStatistics Statistics;
  std::vector<AnnealingStage> History; ///< one entry per stage
};

namespace detail {

template <typename Config, typename Neighbour>
Config propose(Neighbour &N, const Config &C, AnnealingRng &R) {
  if constexpr (std::is_invocable_r_v<Config, Neighbour &, const Config &,
                                      AnnealingRng &>) {
    return N(C, R);
  } else {
    static_assert(
        std::is_invocable_v<Neighbour &, Config &, AnnealingRng &>,
        "oce::anneal: the neighbour must be Config(const Config &, "
        "oce::AnnealingRng &) or void(Config &, oce::AnnealingRng &)");
    Config Next = C;
    N(Next, R);
    return Next;
  }
}

template <typename Energy, typename Config>
double evaluate(Energy &E, const Config &C, long &Evaluations) {
  double V = static_cast<double>(E(C));
  ++Evaluations;
  if (std::isnan(V))
    throw Error("oce::anneal: the energy is NaN (evaluation " +
                std::to_string(Evaluations) + ")");
  return V;
}

} // namespace detail

/// Minimizes Energy from Start by simulated annealing (see the file's
/// comment); every argument is checked before the first evaluation.
template <typename Config, typename Energy, typename Neighbour,
          typename Schedule>
AnnealingResult<Config> anneal(Config Start, Energy E, Neighbour N,
                               const Schedule &S,
                               const AnnealingOptions &Options = {}) {
  S.validate();
  if (Options.MaxEvaluations <= S.temperatureSamples())
    throw Error("oce::anneal: the budget of " +
                std::to_string(Options.MaxEvaluations) +
                " evaluations leaves none after the start and " +
                std::to_string(S.temperatureSamples()) +
                " samples for the temperature");
  if (Options.MaxStagesWithoutImprovement < 0)
    throw Error("oce::anneal: MaxStagesWithoutImprovement must be 0 (off) or "
                "positive");
  AnnealingRng Rng(Options.Seed);
  AnnealingResult<Config> R;
  AnnealingStatistics &Stats = R.Statistics;
  double Current = detail::evaluate(E, Start, Stats.Evaluations);

  // The temperature's samples: a random walk from the start taking every
  // move (the chain at infinite temperature), so that the scale is that of
  // the whole space and not of the start's neighbourhood alone.
  std::vector<double> Deltas;
  if (S.temperatureSamples() > 0) {
    Config Walk = Start;
    double WalkEnergy = Current;
    for (long I = 0; I < S.temperatureSamples(); ++I) {
      Config Next = detail::propose(N, std::as_const(Walk), Rng);
      double ENext = detail::evaluate(E, Next, Stats.Evaluations);
      Deltas.push_back(ENext - WalkEnergy);
      Walk = std::move(Next);
      WalkEnergy = ENext;
    }
  }
  double T = S.initialTemperature(Deltas);
  if (!(T > 0) || !std::isfinite(T))
    throw Error("oce::anneal: the schedule's initial temperature is " +
                std::to_string(T) + ", not positive and finite");
  Stats.InitialTemperature = T;

  Config C = std::move(Start);
  R.Best = C;
  R.BestEnergy = Current;
  int Stale = 0;
  std::optional<AnnealingStop> Stop;
  if (R.BestEnergy <= Options.TargetEnergy)
    Stop = AnnealingStop::TargetEnergy;
  while (!Stop) {
    AnnealingStage Stage;
    Stage.Temperature = T;
    Stage.StartEnergy = Current;
    double Mean = 0, M2 = 0; // Welford
    for (long K = 0; K < S.movesPerStage(); ++K) {
      if (Stats.Evaluations >= Options.MaxEvaluations) {
        Stop = AnnealingStop::MaxEvaluations;
        break;
      }
      Config Next = detail::propose(N, std::as_const(C), Rng);
      double ENext = detail::evaluate(E, Next, Stats.Evaluations);
      double Delta = ENext - Current;
      ++Stage.Proposals;
      bool Accept;
      if (Delta > 0) {
        ++Stage.Uphill;
        Accept = randomUnit(Rng) < std::exp(-Delta / T);
        Stage.UphillAccepted += Accept;
      } else {
        Accept = true;
      }
      if (Accept) {
        C = std::move(Next);
        Current = ENext;
        ++Stage.Accepted;
        if (Current < R.BestEnergy) {
          R.Best = C;
          R.BestEnergy = Current;
          Stage.Improved = true;
        }
      }
      double D = Current - Mean;
      Mean += D / Stage.Proposals;
      M2 += D * (Current - Mean);
      if (R.BestEnergy <= Options.TargetEnergy) {
        Stop = AnnealingStop::TargetEnergy;
        break;
      }
    }
    Stage.EndEnergy = Current;
    Stage.MeanEnergy = Stage.Proposals ? Mean : Current;
    Stage.EnergyStdDev =
        Stage.Proposals > 1 ? std::sqrt(M2 / (Stage.Proposals - 1)) : 0.0;
    Stage.BestEnergy = R.BestEnergy;
    if (Stage.Proposals == 0)
      break; // the budget ran out exactly at a stage's start
    Stats.Proposals += Stage.Proposals;
    Stats.Accepted += Stage.Accepted;
    ++Stats.Stages;
    Stats.LastTemperature = T;
    R.History.push_back(Stage);
    if (Stop)
      break;
    Stale = Stage.Improved ? 0 : Stale + 1;
    if (Options.MaxStagesWithoutImprovement > 0 &&
        Stale >= Options.MaxStagesWithoutImprovement) {
      Stop = AnnealingStop::NoImprovement;
      break;
    }
    double Next = S.nextTemperature(Stage);
    if (std::isnan(Next) || Next == std::numeric_limits<double>::infinity())
      throw Error("oce::anneal: the schedule's next temperature after " +
                  std::to_string(T) + " is " + std::to_string(Next));
    Stop = S.stop(Stage, Next);
    if (!Stop && !(Next > 0)) // cooled to nothing
      Stop = AnnealingStop::FinalTemperature;
    T = Next;
  }
  R.Stop = *Stop;
  R.Last = std::move(C);
  R.LastEnergy = Current;
  return R;
}

/// Annealing with the AdaptiveSchedule's defaults.
template <typename Config, typename Energy, typename Neighbour>
AnnealingResult<Config> anneal(Config Start, Energy E, Neighbour N,
                               const AnnealingOptions &Options = {}) {
  return anneal(std::move(Start), std::move(E), std::move(N),
                AdaptiveSchedule(), Options);
}

} // namespace oce

#endif // OCE_GENERIC_ANNEALING_H
