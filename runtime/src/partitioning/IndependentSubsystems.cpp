//===- IndependentSubsystems.cpp - Solved concurrently --------------------===//

#include "oce/partitioning/IndependentSubsystems.h"

#include <cmath>
#include <future>

namespace oce {

namespace {

std::string messageOf(const std::exception_ptr &E) {
  try {
    std::rethrow_exception(E);
  } catch (const std::exception &X) {
    return X.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

} // namespace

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
  std::vector<std::exception_ptr> Thrown(Solvers.size());
  if (!Pool || Pool->insideWorker()) {
    for (std::size_t I = 0; I < Solvers.size(); ++I) {
      try {
        Solvers[I](T0, T1, Dt);
      } catch (...) {
        Thrown[I] = std::current_exception();
      }
    }
  } else {
    std::vector<std::future<void>> Done;
    Done.reserve(Solvers.size());
    try {
      for (std::size_t I = 0; I < Solvers.size(); ++I)
        Done.push_back(
            Pool->submit([this, I, T0, T1, Dt] { Solvers[I](T0, T1, Dt); }));
    } catch (...) {
      for (std::future<void> &F : Done) // they use this object: let them end
        F.wait();
      throw;
    }
    // Wait for all of them, whichever failed: the composition comes after.
    for (std::size_t I = 0; I < Done.size(); ++I) {
      try {
        Done[I].get();
      } catch (...) {
        Thrown[I] = std::current_exception();
      }
    }
  }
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
