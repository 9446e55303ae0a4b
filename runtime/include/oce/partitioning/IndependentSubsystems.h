//===- oce/partitioning/IndependentSubsystems.h - Concurrent ----*- C++ -*-===//
//
// Thesis §5.1.1 and §5.2.1: subsystems that "do not interact during the
// subproblem solution process" and "may be solved in arbitrary order", so
// concurrently; "only when the sub-solutions are complete, a master process
// combines the sub-solutions". Each subsystem is anything that solves
// itself: an InverseDynamics system or an EventGraph (their simulate), or a
// function (a minimisation, a layout):
//
//   oce::IndependentSubsystems parts;
//   parts.add(boxes);                    // its simulate(t0, t1, dt)
//   parts.add("layout", [&] { layout(); }); // no time
//   parts.add("lamp", [&](double T0, double T1, double Dt) { ... });
//   oce::ThreadPool pool(2);
//   parts.simulate(0, 10, 1.0 / 30, pool); // or without a pool
//   compose();                           // the caller's, after
//
// The partition is the caller's promise that the subsystems share nothing
// mutable; given that, each one's result is bit-identical to a sequential
// run's, whatever the thread count (each runs its own deterministic code
// on its own data; docs/partitioning.md lists what the runtime keeps per
// object). Every subsystem runs to its end even when another fails; the
// failures are then thrown together, each with its subsystem's name.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_PARTITIONING_INDEPENDENTSUBSYSTEMS_H
#define OCE_PARTITIONING_INDEPENDENTSUBSYSTEMS_H

#include "oce/core/Error.h"
#include "oce/partitioning/ThreadPool.h"

#include <exception>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace oce {

/// One or more subsystems failed. what() names each with its message;
/// failures() keeps what each threw.
class SubsystemError : public Error {
public:
  struct Failure {
    std::string Subsystem;
    std::exception_ptr Exception;
    std::string Message;
  };
  SubsystemError(const std::string &What, std::vector<Failure> Failures)
      : Error(What), Failures(std::move(Failures)) {}
  const std::vector<Failure> &failures() const { return Failures; }

private:
  std::vector<Failure> Failures;
};

namespace detail {
template <typename T, typename = void> struct HasDescribe : std::false_type {};
template <typename T>
struct HasDescribe<T, std::void_t<decltype(std::declval<T &>().describe())>>
    : std::true_type {};
} // namespace detail

class IndependentSubsystems {
public:
  using SolveFunction = std::function<void(double T0, double T1, double Dt)>;

  /// A subsystem called \p Name solved by \p Solve, a function of no
  /// arguments (a problem with no time) or of (T0, T1, Dt). Names must be
  /// unique and not empty.
  template <typename F> IndependentSubsystems &add(std::string Name, F Solve);
  /// A system simulated by its own simulate(T0, T1, Dt, Frame) with no
  /// frames (InverseDynamics, EventGraph); named by \p Name, or when Name
  /// is empty by its describe() (an OCE_Object) or name() (an EventGraph).
  /// The system is the caller's.
  template <typename System>
  IndependentSubsystems &add(System &S, std::string Name = "");

  std::size_t size() const { return Names.size(); }
  const std::string &name(std::size_t I) const { return Names.at(I); }

  /// Solves every subsystem over [T0, T1] with frame step Dt, one after
  /// another in the order added.
  void simulate(double T0, double T1, double Dt);
  /// The same, concurrently on \p Pool (inline, in order, when called from
  /// one of Pool's own workers: a subsystem that is itself partitioned).
  void simulate(double T0, double T1, double Dt, ThreadPool &Pool);
  /// For subsystems with no time: simulate(0, 0, 0).
  void solve() { run(0, 0, 0, nullptr); }
  void solve(ThreadPool &Pool) { run(0, 0, 0, &Pool); }

private:
  void addSolver(std::string Name, SolveFunction F);
  void run(double T0, double T1, double Dt, ThreadPool *Pool);

  std::vector<std::string> Names;
  std::vector<SolveFunction> Solvers;
};

template <typename F>
IndependentSubsystems &IndependentSubsystems::add(std::string Name, F Solve) {
  if constexpr (std::is_constructible_v<bool, F &>) // an empty std::function
    if (!static_cast<bool>(Solve))
      throw Error("IndependentSubsystems: subsystem '" + Name +
                  "' has no solve function");
  if constexpr (std::is_invocable_v<F &, double, double, double>) {
    addSolver(std::move(Name), SolveFunction(std::move(Solve)));
  } else {
    static_assert(std::is_invocable_v<F &>,
                  "a subsystem is solved by a function of no arguments or "
                  "of (double T0, double T1, double Dt)");
    addSolver(std::move(Name),
              [S = std::move(Solve)](double, double, double) mutable { S(); });
  }
  return *this;
}

template <typename System>
IndependentSubsystems &IndependentSubsystems::add(System &S, std::string Name) {
  if (Name.empty()) {
    if constexpr (detail::HasDescribe<System>::value)
      Name = S.describe(); // an OCE_Object: "InverseDynamics 'arm'"
    else
      Name = S.name(); // a behavior: its own name
  }
  addSolver(std::move(Name), [&S](double T0, double T1, double Dt) {
    S.simulate(T0, T1, Dt, [](double) {}); // no frames: nothing drawn
  });
  return *this;
}

} // namespace oce

#endif // OCE_PARTITIONING_INDEPENDENTSUBSYSTEMS_H
