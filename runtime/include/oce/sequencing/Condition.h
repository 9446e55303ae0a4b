//===- oce/sequencing/Condition.h - Event conditions L(X) -------*- C++ -*-===//
//
// Thesis §6.3.1: an event happens when a logical function L of the state
// becomes true. The engine locates that instant exactly, so L is given as a
// signed function h whose zero crossing is the event:
//
//   Rising   h goes from < 0 to >= 0   (L "becomes true"; ocepp lowers
//                                       `a <= b` to h = b - a, `a >= b` to
//                                       h = a - b, && to min, || to max)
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
#include <string>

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

} // namespace oce

#endif // OCE_SEQUENCING_CONDITION_H
