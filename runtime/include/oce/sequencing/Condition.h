//===- oce/sequencing/Condition.h - Event conditions L(X) -------*- C++ -*-===//
//
// Thesis §6.3.1: an event happens when a logical function L of the state
// becomes true. The engine locates that instant exactly, so L is given as a
// signed function h whose zero crossing is the event:
//
//   Rising   h goes from < 0 to >= 0   (L "becomes true"; ocepp lowers
//                                       `a <= b` to h = -(a - b), `a >= b`
//                                       to h = a - b, && to min, || to max:
//                                       the guard_* helpers below)
//   Falling  h goes from > 0 to <= 0
//   Either   h changes sign either way  (`a == b`)
//
// A Discrete condition is a plain true/false test (a flag set at another
// event, "piston on"): it has no crossing to locate, and is tested when a
// zero-time unit is left, at every event and at the end of every step.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_SEQUENCING_CONDITION_H
#define OCE_SEQUENCING_CONDITION_H

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

namespace oce {

/// The two times a behavior or condition sees (thesis §6.4.4): the global
/// simulation time, and the local time of the current behavior, 0 when the
/// behavior was entered.
struct Clock {
  double Global = 0.0;
  double Local = 0.0;
};

enum class Crossing { Rising, Falling, Either, Discrete };

struct Condition {
  /// Continuous conditions: h(clock), read from the system's objects.
  std::function<double(const Clock &)> Value;
  /// Discrete conditions: true when the condition holds.
  std::function<bool(const Clock &)> Test;
  Crossing Direction = Crossing::Rising;
  /// The condition as written, for messages and pictures of the graph.
  std::string Text;

  /// L becomes true when h rises through zero.
  static Condition rising(std::function<double(const Clock &)> H,
                          std::string Text = "") {
    return {std::move(H), nullptr, Crossing::Rising, std::move(Text)};
  }
  static Condition falling(std::function<double(const Clock &)> H,
                           std::string Text = "") {
    return {std::move(H), nullptr, Crossing::Falling, std::move(Text)};
  }
  static Condition either(std::function<double(const Clock &)> H,
                          std::string Text = "") {
    return {std::move(H), nullptr, Crossing::Either, std::move(Text)};
  }
  static Condition discrete(std::function<bool(const Clock &)> T,
                            std::string Text = "") {
    return {nullptr, std::move(T), Crossing::Discrete, std::move(Text)};
  }
  /// The simulation time reaches T (the thesis's termination by time).
  static Condition at(double T) {
    return rising([T](const Clock &C) { return C.Global - T; },
                  "t >= " + std::to_string(T));
  }
  /// The behavior has lasted D (local time reaches D).
  static Condition after(double D) {
    return rising([D](const Clock &C) { return C.Local - D; },
                  "local_t >= " + std::to_string(D));
  }

  bool continuous() const { return Direction != Crossing::Discrete; }
};

// What ocepp's lowering of an `eventgraph` guard calls (docs/eventgraphs.md):
// `a >= b` becomes h = guard_value((a) - (b)), so that ocepp's dimension
// check sees the difference of the two sides, then the number is taken.

/// A number as is.
inline double guard_value(double X) { return X; }
/// A quantity (a class with a `value` member, as the stdlib's): its value.
template <typename Q, typename = decltype(static_cast<double>(
                          std::declval<const Q &>().value))>
double guard_value(const Q &X) {
  return static_cast<double>(X.value);
}

/// What ocepp's lowering wraps each guard and instant body in: the body is
/// a lambda of a type of its own, and converting every such lambda to a
/// std::function instantiates std::function's machinery for each (in a
/// 10,000-unit graph, 20,000 times: 8 ms and 260 KB of Clang's time and
/// memory each, and as much again in the C++ compiler). A LoweredFunction
/// is one type per result: it keeps the lambda on the heap and calls it
/// through a function pointer, so that only two small function templates
/// are instantiated per lambda.
template <typename R> class LoweredFunction {
public:
  template <typename L>
  explicit LoweredFunction(L F)
      : Closure(static_cast<void *>(new L(static_cast<L &&>(F))), &destroy<L>),
        Call(&call<L>) {}
  R operator()(const Clock &C) const { return Call(Closure.get(), C); }

private:
  template <typename L> static void destroy(void *P) {
    delete static_cast<L *>(P);
  }
  template <typename L> static R call(const void *P, const Clock &C) {
    return (*static_cast<const L *>(P))(C);
  }
  std::shared_ptr<void> Closure; ///< shared: a std::function copies it
  R (*Call)(const void *, const Clock &);
};

/// `lowered<double>([&](const Clock &) -> double { ... })`.
template <typename R, typename L> LoweredFunction<R> lowered(L F) {
  return LoweredFunction<R>(static_cast<L &&>(F));
}

/// The truth function of `L && R`: the smaller one (NaN if either is).
inline double guard_and(double L, double R) {
  if (L != L || R != R)
    return std::numeric_limits<double>::quiet_NaN();
  return L < R ? L : R;
}
/// The truth function of `L || R`: the larger one (NaN if either is).
inline double guard_or(double L, double R) {
  if (L != L || R != R)
    return std::numeric_limits<double>::quiet_NaN();
  return L < R ? R : L;
}
/// The truth function of a plain true/false test inside a guard that also
/// compares values (`flag && y <= 0`): +1 or -1, so that it keeps the sign
/// of the other side in min and max without moving its zero.
inline double guard_flag(bool B) { return B ? 1.0 : -1.0; }

} // namespace oce

#endif // OCE_SEQUENCING_CONDITION_H
