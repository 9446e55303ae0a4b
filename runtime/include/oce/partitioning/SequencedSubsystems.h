//===- oce/partitioning/SequencedSubsystems.h - Pipeline --------*- C++ -*-===//
//
// Thesis §5.1.2 and §5.3: subsystems where "a sub-system cannot be solved
// until its predecessor in this solution ordering has been solved" (first
// the path around the obstacles, then the object moved on it). Stage k
// consumes stage k-1's result object, an OCE_Object (a path, a body's
// motion, a frame): that is all the stages exchange.
//
//   oce::SequencedSubsystems plan;
//   plan.add<Scene>("path", [](const Scene &S) { return shortest(S); })
//       .add<oce::LinPath>("motion", [](const oce::LinPath &P) {
//         return move(P);
//       });
//   oce::SequencedResult r = plan.solve(scene); // r.final<Motion>()
//
// Given several inputs the stages form a pipeline (§5.3, "overlapping
// solution of subproblems"): stage k of input i runs alongside stage k-1 of
// input i+1. A stage sees the inputs in order and never runs concurrently
// with itself, so it may keep state from one input to the next; the results
// are those of solving the inputs one after another.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_PARTITIONING_SEQUENCEDSUBSYSTEMS_H
#define OCE_PARTITIONING_SEQUENCEDSUBSYSTEMS_H

#include "oce/core/Error.h"
#include "oce/core/Object.h"
#include "oce/partitioning/IndependentSubsystems.h"
#include "oce/partitioning/ThreadPool.h"

#include <boost/core/demangle.hpp>

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

namespace oce {

namespace detail {
/// \p Object as a \p T, or an error naming who wanted what.
template <typename T>
const T &expectObject(const OCE_Object &Object, const std::string &Who) {
  if (const T *P = dynamic_cast<const T *>(&Object))
    return *P;
  throw Error(Who + " needs a " + boost::core::demangle(typeid(T).name()) +
              ", not " + Object.describe());
}
} // namespace detail

/// What each stage produced for one input, in stage order.
struct SequencedResult {
  std::vector<std::shared_ptr<const OCE_Object>> Stages;
  std::vector<std::string> Names;

  /// Stage \p K's result as a \p T (an error if it is not one).
  template <typename T> const T &stage(std::size_t K) const {
    if (K >= Stages.size())
      throw Error("SequencedResult: no stage " + std::to_string(K) + " of " +
                  std::to_string(Stages.size()));
    return detail::expectObject<T>(*Stages[K],
                                   "the result of stage '" + Names[K] + "'");
  }
  /// The last stage's result.
  template <typename T> const T & final() const {
    return stage<T>(Stages.size() - 1);
  }
};

class SequencedSubsystems {
public:
  using StageFunction =
      std::function<std::shared_ptr<const OCE_Object>(const OCE_Object &)>;

  /// Appends a stage called \p Name: \p F takes the previous stage's result
  /// (the input, for the first stage) as a const In & and returns its own,
  /// an object derived from OCE_Object, by value or as a unique_ptr or
  /// shared_ptr. An input of another type is an error naming the stage.
  template <typename In, typename F>
  SequencedSubsystems &add(std::string Name, F Stage);

  std::size_t size() const { return Names.size(); }
  const std::string &name(std::size_t K) const { return Names.at(K); }

  /// Solves the stages in order for one input.
  SequencedResult solve(const OCE_Object &Input);
  /// Solves every input, one after another.
  std::vector<SequencedResult> solve(const std::vector<const OCE_Object *> &In);
  /// The same results as a pipeline on \p Pool: at each step, stage k works
  /// on input i - k for every k at once.
  std::vector<SequencedResult> solve(const std::vector<const OCE_Object *> &In,
                                     ThreadPool &Pool);

private:
  void addStage(std::string Name, StageFunction F);
  std::vector<SequencedResult>
  pipeline(const std::vector<const OCE_Object *> &In, ThreadPool *Pool);

  std::vector<std::string> Names;
  std::vector<StageFunction> Stages;
};

template <typename In, typename F>
SequencedSubsystems &SequencedSubsystems::add(std::string Name, F Stage) {
  static_assert(std::is_base_of_v<OCE_Object, In>,
                "a stage's input is an OCE_Object (a path, a motion, ...)");
  using R = std::decay_t<std::invoke_result_t<F &, const In &>>;
  std::string Who = "stage '" + Name + "'";
  addStage(
      std::move(Name),
      [S = std::move(Stage),
       Who](const OCE_Object &X) mutable -> std::shared_ptr<const OCE_Object> {
        const In &Input = detail::expectObject<In>(X, Who);
        if constexpr (std::is_base_of_v<OCE_Object, R>) {
          return std::make_shared<R>(S(Input));
        } else {
          static_assert(
              std::is_constructible_v<std::shared_ptr<const OCE_Object>, R>,
              "a stage returns an OCE_Object, by value or "
              "as a unique_ptr or shared_ptr");
          std::shared_ptr<const OCE_Object> Out(S(Input));
          if (!Out)
            throw Error(Who + " returned no object");
          return Out;
        }
      });
  return *this;
}

} // namespace oce

#endif // OCE_PARTITIONING_SEQUENCEDSUBSYSTEMS_H
