//===- IndependentSubsystems.cpp - Solved concurrently --------------------===//

#include "oce/partitioning/IndependentSubsystems.h"

#include <cmath>

namespace oce {

void IndependentSubsystems::addSolver(std::string Name, SolveFunction F) {
  if (Name.empty())
    throw Error("IndependentSubsystems: a subsystem needs a name");
  for (const std::string &N : Names)
    if (N == Name)
      throw Error("IndependentSubsystems: two subsystems named '" + Name + "'");
  if (!F)
    throw Error("IndependentSubsystems: subsystem '" + Name +
                "' has no solve function");
  Names.push_back(std::move(Name));
  Solvers.push_back(std::move(F));
}

void IndependentSubsystems::simulate(double T0, double T1, double Dt) {
  run(T0, T1, Dt, nullptr);
}

void IndependentSubsystems::simulate(double T0, double T1, double Dt,
                                     ThreadPool &Pool) {
  run(T0, T1, Dt, &Pool);
}

void IndependentSubsystems::run(double T0, double T1, double Dt,
                                ThreadPool *Pool) {
  if (!std::isfinite(T0) || !std::isfinite(T1) || !std::isfinite(Dt) ||
      T1 < T0 || Dt < 0 || (T1 > T0 && Dt == 0))
    throw Error("IndependentSubsystems: an interval needs finite T0 <= T1 "
                "and a frame step Dt > 0, not [" +
                std::to_string(T0) + ", " + std::to_string(T1) + "] by " +
                std::to_string(Dt));
  std::vector<std::exception_ptr> Thrown =
      runEach(Pool, Solvers.size(),
              [this, T0, T1, Dt](std::size_t I) { Solvers[I](T0, T1, Dt); });
  std::vector<SubsystemError::Failure> Failures;
  for (std::size_t I = 0; I < Thrown.size(); ++I)
    if (Thrown[I])
      Failures.push_back({Names[I], Thrown[I], messageOf(Thrown[I])});
  if (Failures.empty())
    return;
  std::string What = std::to_string(Failures.size()) + " of " +
                     std::to_string(Names.size()) +
                     " independent subsystems failed:";
  for (const SubsystemError::Failure &F : Failures)
    What += " '" + F.Subsystem + "': " + F.Message + ";";
  What.pop_back();
  throw SubsystemError(What, std::move(Failures));
}

} // namespace oce
