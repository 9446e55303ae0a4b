//===- EventGraph.h - What the pre-pass knows of an eventgraph --*- C++ -*-===//
//
// The pre-pass reads each `eventgraph` construct (docs/eventgraphs.md) into
// this model: its behaviors (the event units) and its transitions, with the
// places they were written. The static checks, the DOT picture
// (--emit=dot) and the dimension check's messages about guards read it.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_EVENTGRAPH_H
#define OCEPP_PREPASS_EVENTGRAPH_H

#include <string>
#include <vector>

namespace ocepp {

/// How a behavior is given, and so what it is to the engine.
enum class BehaviorKind {
  Ode,       ///< ode(model): continuous, takes time
  Instant,   ///< instant { ... }: zero time
  Kinematic, ///< kinematic(script[, step]): takes time
  Stepped,   ///< stepped(stepper, step, objects): takes time
  Graph,     ///< graph(other): a nested event graph
};

/// "ode", "instant", ... as written.
const char *behaviorKindName(BehaviorKind K);
/// True for the behaviors that let time pass while they run.
inline bool takesTime(BehaviorKind K) {
  return K != BehaviorKind::Instant && K != BehaviorKind::Graph;
}

struct EventGraphUnit {
  std::string Name;
  BehaviorKind Kind = BehaviorKind::Ode;
  unsigned Offset = 0; ///< of its name in the .oce
};

struct EventGraphTransition {
  enum Kind {
    Start,   ///< start -> To
    Guarded, ///< From when (Guard) -> To
    Always,  ///< From -> To
    Zeno,    ///< From when zeno -> To
  };
  static constexpr int StopUnit = -1;  ///< To: the termination event
  static constexpr int StartUnit = -2; ///< From: the start
  static constexpr int UnknownUnit = -3;

  Kind K = Always;
  int From = UnknownUnit, To = UnknownUnit; ///< unit indices
  /// The guard as written (comments dropped, each run of blanks one space).
  std::string Guard;
  /// A true/false test, not a crossing: a guard that compares nothing, or
  /// any guard out of an instant unit (no time passes there).
  bool Discrete = false;
  unsigned Offset = 0;   ///< of the transition's first token
  unsigned ToOffset = 0; ///< of the name after '->'
};

struct EventGraphDecl {
  std::string Name;
  std::string Parameters; ///< the parameter list as written (normalized)
  unsigned Offset = 0;    ///< of the name
  std::vector<EventGraphUnit> Units;
  std::vector<EventGraphTransition> Transitions; ///< in the order written
};

/// A comparison in a guard, lowered to the difference of its two sides (or
/// kept, in a guard tested as written): the dimension check says "compare
/// ... in the guard".
struct GuardComparison {
  unsigned Offset = 0; ///< of the operator in the .oce
  std::string Guard;   ///< the whole guard, as in EventGraphTransition
};

} // namespace ocepp

#endif // OCEPP_PREPASS_EVENTGRAPH_H
