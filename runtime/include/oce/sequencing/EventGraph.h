//===- oce/sequencing/EventGraph.h - Event units and graphs -----*- C++ -*-===//
//
// Thesis chapter 6 and §7.2.4. An event unit is a behavior with the events
// that can end it, each leading to a next unit (or to the termination
// event, stop). Units connect into time lines, time trees and event graphs
// with loops; a graph is itself a behavior, so graphs nest.
//
//   EventGraph g("bouncing");
//   EventUnit &fall = g.addUnit(std::make_unique<OdeBehavior>("fall", m));
//   EventUnit &bounce = g.addUnit(std::make_unique<InstantBehavior>(...));
//   g.start(fall);
//   g.transition(fall, Condition::rising(h, "y <= r"), bounce);
//   g.transition(bounce, bounce_done, fall);       // unconditional
//   g.transition(fall, Condition::at(10), g.stop());
//   g.simulate(0, 10, 1.0 / 30, [&](double t) { record(t); });
//
// The thesis's form works too: units with their events, then
// `g.connect(e1, e11, e12)`: the i-th event of e1 leads to the i-th unit.
//
// The engine's guarantees (docs/sequencing.md):
// - Events are located on each step's dense output (or by re-simulation for
//   behaviors without one) to a stated time tolerance; conditions are also
//   sampled inside every step and a curvature test catches two crossings
//   between samples.
// - The state handed to the next unit is the state just before the event.
// - All conditions that fire at the same instant form one set; the
//   transition taken is the first in priority: outer graph levels first,
//   then declaration order.
// - After an event a condition re-arms only once it has been seen strictly
//   on its pre-event side at a later time: no double firing, and h = 0 (or
//   h already past zero) when a unit starts is not an event. A condition
//   strictly before its event at the start that is past it at the end of
//   the unit's first step fires at its crossing.
// - An accumulation of events (Zeno) or chattering is detected; the graph
//   moves to the unit declared for it, or throws EventError naming the
//   units and the time. Chains of zero-time units are bounded.
// - Frame times do not influence the steps taken: the state at each frame
//   is the same for any frame step.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_SEQUENCING_EVENTGRAPH_H
#define OCE_SEQUENCING_EVENTGRAPH_H

#include "oce/core/Error.h"
#include "oce/sequencing/Behavior.h"
#include "oce/sequencing/Condition.h"

#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace oce {

class EventGraph;

/// An event unit: a behavior B_i and the events L_ij that end it.
class EventUnit {
public:
  /// The thesis's form: a named unit of a behavior (owned by the unit).
  EventUnit(std::string Name, std::unique_ptr<Behavior> B);
  /// Adds an event of this unit; connect() gives it its next unit.
  EventUnit &addEvent(Condition C);

  const std::string &name() const { return Name; }
  Behavior &behavior() const { return *B; }
  const std::vector<Condition> &events() const { return Events; }

private:
  std::string Name;
  std::unique_ptr<Behavior> B;
  std::vector<Condition> Events;
};

/// One event of a simulation, as it happened.
struct EventRecord {
  double Time = 0.0;
  std::string From, To;  ///< unit names ("stop" for the termination event)
  std::string Condition; ///< the condition taken, as written
  /// Every condition that fired at this instant, in priority order.
  std::vector<std::string> Simultaneous;
  bool Zeno = false; ///< taken because events accumulated here
};

struct EventStatistics {
  long Steps = 0;  ///< behavior steps
  long Events = 0; ///< transitions out of continuous units
  long ZeroTimeTransitions = 0;
  long ConditionEvaluations = 0; ///< every evaluation of h or a test
  long LocationEvaluations = 0;  ///< of those, spent locating events
  long StateEvaluations = 0;     ///< states set inside steps
};

struct EventOptions {
  /// Condition samples inside each step, besides its end.
  int SamplesPerStep = 3;
  /// The longest step a behavior may take (infinity: as long as it likes):
  /// conditions are then sampled at least every MaxStep / (SamplesPerStep +
  /// 1), so that a condition true only for a window at least that long is
  /// seen, however smooth the behavior's own motion (an integrator takes
  /// long steps where the state changes slowly).
  double MaxStep = std::numeric_limits<double>::infinity();
  /// Events are located to this relative time tolerance (and 4 ulp).
  double TimeTolerance = 1e-14;
  /// Events closer than this (relative to |t|, at least 1e-12 s) count as
  /// simultaneous.
  double SimultaneousTolerance = 1e-12;
  /// Zeno: this many successive intervals of one cycle shrinking by the
  /// same ratio r < MaxZenoRatio (to RatioTolerance) is an accumulation...
  int ZenoIntervals = 5;
  double MaxZenoRatio = 0.95;
  double ZenoRatioTolerance = 1e-3;
  /// ...once the predicted time left to the accumulation point is below
  /// this fraction of the time since the first of those events.
  double ZenoHorizon = 1e-2;
  /// ...and so is chattering: this many successive events less than
  /// ChatterInterval apart.
  int ChatterEvents = 50;
  double ChatterInterval = 1e-9;
  /// Zero-time transitions at one instant before the cycle is an error.
  long MaxZeroTimeTransitions = 10000;
};

class EventGraph : public Behavior {
public:
  using FrameFunction = std::function<void(double T)>;
  using EventFunction = std::function<void(const EventRecord &)>;

  explicit EventGraph(std::string Name = "graph");
  ~EventGraph() override;

  /// Adds a unit running B, owned by the graph.
  EventUnit &addUnit(std::unique_ptr<Behavior> B);
  EventUnit &addUnit(std::string Name, std::unique_ptr<Behavior> B);
  /// Adds a unit the caller owns (the thesis's style); it must outlive the
  /// graph's simulation.
  void addUnit(EventUnit &U);

  /// The initialization behavior: where simulation begins.
  void start(EventUnit &U);
  /// The termination event's pseudo-unit.
  EventUnit &stop() { return *StopUnit; }

  /// From \p From, when \p C fires, go to \p To. Earlier transitions of a
  /// unit have priority over later ones.
  void transition(EventUnit &From, Condition C, EventUnit &To);
  /// From a zero-time unit (or when a nested graph or a timed behavior
  /// completes): go to \p To unconditionally.
  void transition(EventUnit &From, EventUnit &To);
  /// Where to go when events out of \p From, or out of any unit of a cycle
  /// through it, accumulate (Zeno or chattering).
  void onZeno(EventUnit &From, EventUnit &To);

  /// The thesis's connect: the i-th event of \p From leads to the i-th of
  /// \p To; a unit with no events leads unconditionally to the one given.
  template <typename... Units> void connect(EventUnit &From, Units &...To) {
    std::vector<EventUnit *> Targets{&To...};
    connectEvents(From, Targets);
  }

  /// Checks the graph: a start, every unit reachable, every zero-time unit
  /// with a way out, no unconditional cycle of zero-time units, no
  /// unconditional transition out of a continuous unit. Throws EventError.
  void validate() const;

  EventOptions &options() { return Options; }
  const EventOptions &options() const { return Options; }
  void onEvent(EventFunction F) { EventHook = std::move(F); }

  /// Simulates from T0 to T1, calling Frame at T0, T0 + Dt, ... (and T1),
  /// each time with the objects in the state of that time (thesis §6.6).
  void simulate(double T0, double T1, double Dt, FrameFunction Frame = {});
  /// Starts a simulation at T0 (clears the log and the statistics) without
  /// running it: for drivers that step graphs themselves (Subsystems).
  void begin(double T0);

  const std::vector<EventRecord> &events() const { return Log; }
  const EventStatistics &statistics() const { return Stats; }
  /// The unit the graph is in (after simulate: the last one).
  const EventUnit *current() const;
  /// True once the termination event happened.
  bool stopped() const { return Stopped; }
  double time() const { return Now; }
  /// True when the last step ended at an event whose transition the next
  /// step applies (at time()).
  bool eventPending() const;

  // As a behavior of an enclosing graph.
  Kind kind() const override { return Kind::Graph; }
  void enter(double T) override;
  double step(double TMax) override;
  void setState(double T) override;
  void truncate(double T) override;
  void resume(double T) override;
  bool completed() const override { return Stopped; }

  struct Engine; ///< the running state (src/sequencing/EventGraph.cpp)

private:
  struct Edge {
    Condition When;
    bool Always = false;
    EventUnit *To = nullptr;
  };
  struct Node {
    EventUnit *Unit = nullptr;
    std::vector<Edge> Out;
    EventUnit *ZenoTo = nullptr;
  };
  friend struct Engine;

  Node &node(EventUnit &U);
  const Node *findNode(const EventUnit &U) const;
  void connectEvents(EventUnit &From, const std::vector<EventUnit *> &To);

  std::deque<EventUnit> Owned;
  std::unique_ptr<EventUnit> StopUnit;
  std::vector<Node> Nodes;
  /// Each unit's node, and the names taken: a graph of many units is built
  /// and run without searching its nodes.
  std::unordered_map<const EventUnit *, std::size_t> NodeIndex;
  std::unordered_set<std::string> Names;
  EventUnit *Start = nullptr;
  EventOptions Options;
  EventFunction EventHook;
  std::vector<EventRecord> Log;
  EventStatistics Stats;
  std::unique_ptr<Engine> Run;
  bool Stopped = false;
  double Now = 0.0;
};

} // namespace oce

#endif // OCE_SEQUENCING_EVENTGRAPH_H
