//===- EventGraph.cpp - The event-graph simulator -------------------------===//
//
// Thesis fig. 6.10, made exact. Each iteration takes one natural step of
// the current behavior, samples every condition of the current unit inside
// it (on dense output where the behavior has it), brackets the earliest
// crossing, narrows it with TOMS 748 (Boost.Math) on the same dense output,
// and stops there with the state just before the event. The transition is
// applied at the start of the next step, so that an enclosing graph can
// first look for its own, higher-priority events in the same interval.
//
//===----------------------------------------------------------------------===//

#include "oce/sequencing/EventGraph.h"

#include "oce/core/FrameTimes.h"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace oce {

namespace {

std::string timeText(double T) {
  std::ostringstream S;
  S.precision(17);
  S << T;
  return S.str();
}

/// sigma * h is negative before the event and >= 0 at and after it.
double orient(Crossing D, double H, double Sign) {
  switch (D) {
  case Crossing::Rising:
    return H;
  case Crossing::Falling:
    return -H;
  default:
    return -Sign * H;
  }
}

} // namespace

//===--- Units and the graph's shape --------------------------------------===//

EventUnit::EventUnit(std::string N, std::unique_ptr<Behavior> Beh)
    : Name(std::move(N)), B(std::move(Beh)) {}

EventUnit &EventUnit::addEvent(Condition C) {
  Events.push_back(std::move(C));
  return *this;
}

namespace {
/// The termination event's pseudo-behavior: it never runs.
class StopBehavior : public Behavior {
public:
  StopBehavior() : Behavior("stop") {}
  Kind kind() const override { return Kind::Instant; }
  double step(double T) override { return T; }
  void setState(double) override {}
  void truncate(double) override {}
};
} // namespace

EventGraph::EventGraph(std::string Name)
    : Behavior(std::move(Name)),
      StopUnit(std::make_unique<EventUnit>("stop",
                                           std::make_unique<StopBehavior>())) {}

EventGraph::~EventGraph() = default;

EventUnit &EventGraph::addUnit(std::unique_ptr<Behavior> B) {
  std::string N = B ? B->name() : std::string();
  return addUnit(std::move(N), std::move(B));
}

EventUnit &EventGraph::addUnit(std::string N, std::unique_ptr<Behavior> B) {
  if (!B)
    throw EventError("event graph '" + name() + "': unit '" + N +
                     "' has no behavior");
  Owned.emplace_back(std::move(N), std::move(B));
  node(Owned.back());
  return Owned.back();
}

void EventGraph::addUnit(EventUnit &U) { node(U); }

EventGraph::Node &EventGraph::node(EventUnit &U) {
  auto Found = NodeIndex.find(&U);
  if (Found != NodeIndex.end())
    return Nodes[Found->second];
  if (&U != StopUnit.get() && Names.count(U.name()))
    throw EventError("event graph '" + name() + "': two units named '" +
                     U.name() + "'");
  Names.insert(U.name());
  NodeIndex.emplace(&U, Nodes.size());
  Nodes.push_back(Node{&U, {}, nullptr});
  return Nodes.back();
}

const EventGraph::Node *EventGraph::findNode(const EventUnit &U) const {
  auto Found = NodeIndex.find(&U);
  return Found == NodeIndex.end() ? nullptr : &Nodes[Found->second];
}

void EventGraph::start(EventUnit &U) {
  node(U);
  Start = &U;
}

void EventGraph::transition(EventUnit &From, Condition C, EventUnit &To) {
  if (C.continuous() ? !C.Value : !C.Test)
    throw EventError("event graph '" + name() + "': the condition '" + C.Text +
                     "' out of '" + From.name() + "' is empty");
  node(To);
  node(From).Out.push_back(Edge{std::move(C), false, &To});
}

void EventGraph::transition(EventUnit &From, EventUnit &To) {
  node(To);
  Condition Always;
  Always.Direction = Crossing::Discrete;
  Always.Text = "always";
  node(From).Out.push_back(Edge{std::move(Always), true, &To});
}

void EventGraph::onZeno(EventUnit &From, EventUnit &To) {
  node(To);
  node(From).ZenoTo = &To;
}

void EventGraph::connectEvents(EventUnit &From,
                               const std::vector<EventUnit *> &To) {
  const std::vector<Condition> &Events = From.events();
  if (Events.empty() && To.size() == 1) {
    transition(From, *To[0]);
    return;
  }
  if (Events.size() != To.size())
    throw EventError("event graph '" + name() + "': unit '" + From.name() +
                     "' has " + std::to_string(Events.size()) +
                     " events but connect gives " + std::to_string(To.size()) +
                     " next units");
  for (std::size_t I = 0; I < To.size(); ++I)
    transition(From, Events[I], *To[I]);
}

void EventGraph::validate() const {
  const std::string G = "event graph '" + name() + "': ";
  if (!(Options.MaxStep > 0))
    throw EventError(G +
                     "options().MaxStep must be positive (infinity for "
                     "no bound), not " +
                     timeText(Options.MaxStep));
  if (!Start)
    throw EventError(G + "no start unit");
  auto Index = [&](const EventUnit *U) {
    auto Found = NodeIndex.find(U);
    return Found == NodeIndex.end() ? Nodes.size() : Found->second;
  };
  // Reachability from the start.
  std::vector<bool> Seen(Nodes.size(), false);
  std::vector<std::size_t> Work{Index(Start)};
  Seen[Work[0]] = true;
  while (!Work.empty()) {
    const Node &N = Nodes[Work.back()];
    Work.pop_back();
    std::vector<const EventUnit *> Next;
    for (const Edge &E : N.Out)
      Next.push_back(E.To);
    if (N.ZenoTo)
      Next.push_back(N.ZenoTo);
    for (const EventUnit *U : Next) {
      std::size_t I = Index(U);
      if (!Seen[I]) {
        Seen[I] = true;
        Work.push_back(I);
      }
    }
  }
  for (std::size_t I = 0; I < Nodes.size(); ++I) {
    const Node &N = Nodes[I];
    if (N.Unit == StopUnit.get())
      continue;
    if (!Seen[I])
      throw EventError(G + "unit '" + N.Unit->name() +
                       "' cannot be reached from the start '" + Start->name() +
                       "'");
    Behavior::Kind K = N.Unit->behavior().kind();
    if (K == Kind::Instant && N.Out.empty())
      throw EventError(G + "zero-time unit '" + N.Unit->name() +
                       "' has no way out");
    for (const Edge &E : N.Out)
      if (E.Always && K != Kind::Instant && K != Kind::Graph)
        throw EventError(G + "unit '" + N.Unit->name() +
                         "' takes time: a transition out of it needs a "
                         "condition (e.g. Condition::after(d))");
    if (auto *Inner = dynamic_cast<const EventGraph *>(&N.Unit->behavior()))
      Inner->validate();
  }
  // Cycles of zero-time units joined by unconditional transitions would
  // never let time pass: depth-first search for a back edge, with an
  // explicit stack (a chain of many zero-time units must not exhaust the
  // machine's).
  std::vector<int> Colour(Nodes.size(), 0);
  struct Frame {
    std::size_t Node, NextEdge;
  };
  std::vector<Frame> Path;
  for (std::size_t Root = 0; Root < Nodes.size(); ++Root) {
    if (Colour[Root] != 0)
      continue;
    Colour[Root] = 1;
    Path.push_back({Root, 0});
    while (!Path.empty()) {
      Frame &F = Path.back();
      const Node &N = Nodes[F.Node];
      const bool Instant = N.Unit->behavior().kind() == Kind::Instant;
      if (!Instant || F.NextEdge == N.Out.size()) {
        Colour[F.Node] = 2;
        Path.pop_back();
        continue;
      }
      const Edge &E = N.Out[F.NextEdge++];
      if (!E.Always)
        continue;
      std::size_t J = Index(E.To);
      if (Nodes[J].Unit->behavior().kind() != Kind::Instant ||
          Nodes[J].Unit == StopUnit.get())
        continue;
      if (Colour[J] == 1) {
        std::string Cycle;
        auto It = std::find_if(Path.begin(), Path.end(),
                               [J](const Frame &P) { return P.Node == J; });
        for (; It != Path.end(); ++It)
          Cycle += Nodes[It->Node].Unit->name() + " -> ";
        throw EventError(G + "zero-time cycle with no condition: " + Cycle +
                         Nodes[J].Unit->name());
      }
      if (Colour[J] == 0) {
        Colour[J] = 1;
        Path.push_back({J, 0}); // F is not used after this
      }
    }
  }
}

//===--- The engine -------------------------------------------------------===//

struct EventGraph::Engine {
  EventGraph &G;
  Node *Cur = nullptr;
  /// Samples before this time do not arm a condition (rearmTime()).
  double ArmFrom = 0.0;

  struct Arm {
    bool Armed = false;
    double Last = 0.0; ///< h at the last sample
    double Sign = 0.0; ///< Either: the side h was last strictly on
  };
  std::vector<Arm> Arms;

  struct Pending {
    const Edge *E = nullptr;
    EventUnit *To = nullptr;
    double Time = 0.0; ///< where the next unit starts
    std::string Condition;
    std::vector<std::string> Simultaneous;
    bool Zeno = false;
  };
  std::optional<Pending> Next;
  bool Jumped = false; ///< the last step() jumped over a Zeno accumulation

  /// Times of the events out of each unit (for Zeno), and the first
  /// TrailLength units entered since the last event out of it (to name a
  /// cycle), as node indices.
  std::vector<std::vector<double>> History;
  std::vector<double> First; ///< the first event out of each unit
  static constexpr std::size_t TrailLength = 16;
  std::vector<std::vector<std::size_t>> Trail;
  /// The units whose trail is shorter than TrailLength: only those grow
  /// when a unit is entered, so that entering a unit does not cost a visit
  /// of every unit of the graph.
  std::vector<std::size_t> Open;
  std::vector<char> IsOpen;
  /// The units entered between the last two events out of each unit: when
  /// the way round changes, a new series of events begins.
  std::vector<std::vector<std::size_t>> LastTrail;

  explicit Engine(EventGraph &G)
      : G(G), History(G.Nodes.size()),
        First(G.Nodes.size(), std::numeric_limits<double>::quiet_NaN()),
        Trail(G.Nodes.size()), IsOpen(G.Nodes.size(), 1),
        LastTrail(G.Nodes.size()) {
    Open.resize(G.Nodes.size());
    for (std::size_t I = 0; I < Open.size(); ++I)
      Open[I] = I;
  }

  /// \p N was entered: it joins every trail that is still open.
  void entered(const Node *N) {
    const std::size_t U = index(N);
    for (std::size_t I = 0; I < Open.size();) {
      std::vector<std::size_t> &Tr = Trail[Open[I]];
      Tr.push_back(U);
      if (Tr.size() < TrailLength) {
        ++I;
        continue;
      }
      IsOpen[Open[I]] = 0;
      Open[I] = Open.back();
      Open.pop_back();
    }
  }

  /// An event out of unit \p U: its trail starts again.
  void clearTrail(std::size_t U) {
    Trail[U].clear();
    if (!IsOpen[U]) {
      IsOpen[U] = 1;
      Open.push_back(U);
    }
  }

  std::size_t index(const Node *N) const {
    return static_cast<std::size_t>(N - G.Nodes.data());
  }
  Behavior &behavior() const { return Cur->Unit->behavior(); }

  double value(const Edge &E, double T) {
    ++G.Stats.ConditionEvaluations;
    double H = E.When.Value(behavior().clock(T));
    if (!std::isfinite(H))
      throw EventError("event graph '" + G.name() + "', unit '" +
                       Cur->Unit->name() + "': the condition '" + E.When.Text +
                       "' is " + (std::isnan(H) ? "NaN" : "infinite") +
                       " at t = " + timeText(T));
    return H;
  }

  bool holds(const Edge &E, double T) {
    if (E.Always)
      return true;
    if (!E.When.continuous()) {
      ++G.Stats.ConditionEvaluations;
      return E.When.Test(behavior().clock(T));
    }
    double H = value(E, T);
    return E.When.Direction == Crossing::Falling ? H <= 0 : H >= 0;
  }

  static bool strictlyBefore(Crossing D, double H, double Sign) {
    switch (D) {
    case Crossing::Rising:
      return H < 0;
    case Crossing::Falling:
      return H > 0;
    default:
      return H != 0 && (Sign == 0 || (H > 0) == (Sign > 0));
    }
  }

  /// Samples before this time do not arm a condition. The unit was entered
  /// in the state just before an event, the pre-event end of a bracket
  /// located to TimeTolerance: up to that far before the crossing, the
  /// condition is still strictly on its pre-event side, and arming there
  /// would fire the same crossing again an instant later (seen on a ring of
  /// 10,000 units, t ~ 1e4: test/unit/scale). A step that starts before it
  /// and already ends past the crossing looks at the state of this time
  /// itself (step()): a crossing there is an event.
  double rearmTime() const { return ArmFrom; }

  void record(EventRecord R) {
    G.Log.push_back(R);
    if (G.EventHook)
      G.EventHook(G.Log.back());
  }

  /// Enters \p N at \p T and runs through zero-time units at that instant.
  void enter(Node *N, double T) {
    long ZeroTime = 0;
    std::vector<std::string> Chain;
    for (;;) {
      Cur = N;
      G.Now = T;
      if (N->Unit == G.StopUnit.get()) {
        G.Stopped = true;
        return;
      }
      entered(N);
      Behavior &B = N->Unit->behavior();
      B.enter(T);
      const Edge *Taken = nullptr;
      if (B.instant() || B.completed()) {
        for (const Edge &E : N->Out)
          if (holds(E, T)) {
            Taken = &E;
            break;
          }
        if (!Taken)
          throw EventError("event graph '" + G.name() + "': zero-time unit '" +
                           N->Unit->name() + "' at t = " + timeText(T) +
                           ": none of its " + std::to_string(N->Out.size()) +
                           " transitions holds");
      } else {
        rearm(T);
        // A discrete condition that already holds fires at once.
        for (const Edge &E : N->Out)
          if (!E.When.continuous() && !E.Always && holds(E, T)) {
            Taken = &E;
            break;
          }
        if (!Taken)
          return;
      }
      Chain.push_back(N->Unit->name());
      ++G.Stats.ZeroTimeTransitions;
      if (++ZeroTime > G.Options.MaxZeroTimeTransitions) {
        std::string Units;
        for (std::size_t I = Chain.size() > 6 ? Chain.size() - 6 : 0;
             I < Chain.size(); ++I)
          Units += (Units.empty() ? "" : " -> ") + Chain[I];
        throw EventError("event graph '" + G.name() +
                         "': " + std::to_string(ZeroTime - 1) +
                         " zero-time transitions at t = " + timeText(T) +
                         " without time passing (... " + Units + ")");
      }
      record({T, N->Unit->name(), Taken->To->name(), Taken->When.Text, {}});
      N = &G.node(*Taken->To);
    }
  }

  /// Every condition of the current unit starts unarmed at \p T (the unit
  /// was entered, or continues from a state changed from outside).
  void rearm(double T) {
    const double Window = std::max(8 * std::numeric_limits<double>::epsilon(),
                                   2 * G.Options.TimeTolerance);
    ArmFrom = T + Window * std::max(1.0, std::fabs(T));
    Arms.assign(Cur->Out.size(), Arm());
    for (std::size_t I = 0; I < Cur->Out.size(); ++I) {
      const Edge &E = Cur->Out[I];
      if (E.Always || !E.When.continuous())
        continue;
      Arms[I].Last = value(E, T);
      Arms[I].Sign = Arms[I].Last > 0 ? 1 : Arms[I].Last < 0 ? -1 : 0;
    }
  }

  /// After the objects changed from outside: a discrete condition of the
  /// current unit that now holds fires at once (at the next step).
  void checkDiscrete(double T) {
    for (const Edge &E : Cur->Out)
      if (!E.Always && !E.When.continuous() && holds(E, T)) {
        Pending P{&E, E.To, T, E.When.Text, {E.When.Text}, false};
        Next = std::move(P);
        return;
      }
  }

  struct Bracket {
    double Lo, Hi, HLo, HHi;
  };

  /// Edge \p E's condition in the state at \p X, between the samples; the
  /// behavior is put back in the state of the sample at \p T.
  double valueAside(const Edge &E, double X, double T) {
    Behavior &Beh = behavior();
    ++G.Stats.StateEvaluations;
    Beh.setState(X);
    const double H = value(E, X);
    Beh.setState(T);
    return H;
  }

  /// Narrows a bracket of edge \p E to the event time (the pre-event end).
  double locate(const Edge &E, const Bracket &B, double Sign) {
    Behavior &Beh = behavior();
    auto Phi = [&](double T) {
      ++G.Stats.LocationEvaluations;
      ++G.Stats.StateEvaluations;
      Beh.setState(T);
      return orient(E.When.Direction, value(E, T), Sign);
    };
    double PLo = orient(E.When.Direction, B.HLo, Sign);
    double PHi = orient(E.When.Direction, B.HHi, Sign);
    if (PHi == 0)
      return B.Hi;
    const double Rel = G.Options.TimeTolerance;
    auto Tol = [Rel](double A, double C) {
      double Scale = std::max(std::fabs(A), std::fabs(C));
      return std::fabs(C - A) <=
             std::max(Rel * Scale,
                      4 * std::numeric_limits<double>::epsilon() * Scale);
    };
    std::uintmax_t Iterations = 200;
    std::pair<double, double> R = boost::math::tools::toms748_solve(
        Phi, B.Lo, B.Hi, PLo, PHi, Tol, Iterations);
    return R.first;
  }

  /// One step of the current behavior, up to TMax; returns where it ended
  /// (an event time if one was found, with the event pending).
  double step(double TMax) {
    Jumped = false;
    if (Next) {
      Pending P = std::move(*Next);
      Next.reset();
      apply(P);
      if (P.Zeno) {
        Jumped = true;
        return G.Now;
      }
    }
    if (G.Stopped || G.Now >= TMax)
      return G.Now;
    Behavior &B = behavior();
    const double Ta = G.Now;
    double Tb = Ta;
    // MaxStep bounds the step, and with it the time between samples.
    double Until = TMax;
    if (TMax - Ta > G.Options.MaxStep) {
      Until = Ta + G.Options.MaxStep;
      if (!(Until > Ta))
        throw EventError(
            "event graph '" + G.name() + "', unit '" + Cur->Unit->name() +
            "': options().MaxStep = " + timeText(G.Options.MaxStep) +
            " is too small to advance from t = " + timeText(Ta));
    }
    try {
      Tb = B.step(Until);
    } catch (const OdeError &E) {
      // The integrator knows only the behavior's local time: say where in
      // the simulation, in which graph and unit, it failed.
      throw OdeError(
          "event graph '" + G.name() + "', unit '" + Cur->Unit->name() +
          "', stepping from t = " + timeText(Ta) +
          " (entered at t = " + timeText(B.startTime()) +
          "; the integrator's x is the time since then): " + E.what());
    }
    ++G.Stats.Steps;

    // Sample times inside the step (not for re-simulating behaviors, for
    // which each sample would cost a simulation), then its end.
    std::vector<double> Times;
    if (B.kind() != Kind::Stepped && Tb > Ta)
      for (int K = 1; K <= G.Options.SamplesPerStep; ++K)
        Times.push_back(Ta + (Tb - Ta) * K / (G.Options.SamplesPerStep + 1));
    Times.push_back(Tb);

    const std::size_t NE = Cur->Out.size();
    std::vector<std::optional<Bracket>> Found(NE);
    // The last three samples of each condition, for the curvature test.
    std::vector<std::vector<std::pair<double, double>>> Recent(NE);
    for (std::size_t I = 0; I < NE; ++I)
      if (Cur->Out[I].When.continuous() && !Cur->Out[I].Always)
        Recent[I].push_back({Ta, Arms[I].Last});
    const double ArmAfter = rearmTime();
    for (double T : Times) {
      ++G.Stats.StateEvaluations;
      B.setState(T);
      for (std::size_t I = 0; I < NE; ++I) {
        const Edge &E = Cur->Out[I];
        if (E.Always || !E.When.continuous() || Found[I])
          continue;
        Arm &A = Arms[I];
        double H = value(E, T);
        auto [TPrev, HPrev] = Recent[I].back();
        Crossing D = E.When.Direction;
        if (A.Armed && strictlyBefore(D, HPrev, A.Sign) &&
            !strictlyBefore(D, H, A.Sign)) {
          Found[I] = Bracket{TPrev, T, HPrev, H};
        } else if (A.Armed && Recent[I].size() >= 2 &&
                   strictlyBefore(D, H, A.Sign)) {
          // Two crossings between samples: the parabola through the last
          // three samples peaks beyond zero. Look at its vertex.
          auto [T0, H0] = Recent[I][Recent[I].size() - 2];
          double D01 = (HPrev - H0) / (TPrev - T0);
          double D12 = (H - HPrev) / (T - TPrev);
          double Curv = (D12 - D01) / (T - T0);
          if (Curv != 0) {
            double TV = 0.5 * (T0 + TPrev) - D01 / (2 * Curv);
            if (TV > T0 && TV < T) {
              double HV =
                  H0 + D01 * (TV - T0) + Curv * (TV - T0) * (TV - TPrev);
              if (!strictlyBefore(D, HV, A.Sign)) {
                double HA = valueAside(E, TV, T);
                if (!strictlyBefore(D, HA, A.Sign)) {
                  double TL = TV < TPrev ? T0 : TPrev;
                  double HL = TV < TPrev ? H0 : HPrev;
                  Found[I] = Bracket{TL, TV, HL, HA};
                }
              }
            }
          }
        } else if (!A.Armed && TPrev < ArmAfter && T > ArmAfter &&
                   strictlyBefore(D, HPrev, A.Sign) &&
                   !strictlyBefore(D, H, A.Sign)) {
          // Strictly before the event when the unit started, past it at the
          // first sample that may arm: a crossing early in the unit's first
          // step (the step can be far longer than the time to the crossing)
          // or the crossing the unit was entered just before (the location's
          // tolerance). Which one the state at the arming time tells.
          double HA = valueAside(E, ArmAfter, T);
          if (strictlyBefore(D, HA, A.Sign)) {
            A.Armed = true;
            Found[I] = Bracket{ArmAfter, T, HA, H};
          }
        }
        if (!A.Armed && T >= ArmAfter && strictlyBefore(D, H, A.Sign))
          A.Armed = true;
        if (H != 0)
          A.Sign = H > 0 ? 1 : -1;
        Recent[I].push_back({T, H});
        if (Recent[I].size() > 3)
          Recent[I].erase(Recent[I].begin());
        A.Last = H;
      }
    }

    // Locate every bracketed condition; the earliest event wins, and those
    // within the simultaneity tolerance of it fire with it.
    std::vector<double> At(NE, std::numeric_limits<double>::infinity());
    double Earliest = std::numeric_limits<double>::infinity();
    for (std::size_t I = 0; I < NE; ++I)
      if (Found[I] && Found[I]->Lo <= Earliest) {
        double Sign = Found[I]->HLo > 0 ? 1 : -1;
        At[I] = locate(Cur->Out[I], *Found[I], Sign);
        Earliest = std::min(Earliest, At[I]);
      }
    const Edge *Taken = nullptr;
    double Te = Tb;
    std::vector<std::string> Together;
    if (std::isfinite(Earliest)) {
      Te = Earliest;
      double Tol =
          G.Options.SimultaneousTolerance * std::max(1.0, std::fabs(Te));
      for (std::size_t I = 0; I < NE; ++I)
        if (At[I] <= Te + Tol) {
          if (!Taken)
            Taken = &Cur->Out[I];
          Together.push_back(Cur->Out[I].When.Text);
        }
    } else {
      // Discrete conditions and a completed nested graph, at the step's end.
      for (const Edge &E : Cur->Out) {
        bool Fires =
            E.Always ? B.completed() : !E.When.continuous() && holds(E, Tb);
        if (Fires) {
          Taken = &E;
          Together.push_back(E.When.Text);
          break;
        }
      }
    }
    if (!Taken) {
      if (B.kind() == Kind::Graph && B.completed())
        G.Stopped = true; // a finished nested graph with nowhere to go
      ++G.Stats.StateEvaluations;
      B.setState(Tb);
      G.Now = Tb;
      return Tb;
    }
    ++G.Stats.StateEvaluations;
    B.setState(Te);
    G.Now = Te;
    Pending P{Taken, Taken->To, Te, Taken->When.Text, Together, false};
    checkZeno(P, TMax);
    Next = std::move(P);
    return Te;
  }

  /// Turns \p P into a jump over an accumulation of events, if this is one.
  void checkZeno(Pending &P, double TMax) {
    std::size_t U = index(Cur);
    std::vector<double> &H = History[U];
    const EventOptions &O = G.Options;
    if (Trail[U] != LastTrail[U]) {
      H.clear();
      First[U] = std::numeric_limits<double>::quiet_NaN();
      LastTrail[U] = Trail[U];
    }
    if (std::isnan(First[U]))
      First[U] = P.Time;
    H.push_back(P.Time);
    const std::size_t Keep = static_cast<std::size_t>(
        std::max(O.ZenoIntervals + 2, O.ChatterEvents));
    if (H.size() > 2 * Keep)
      H.erase(H.begin(), H.end() - static_cast<std::ptrdiff_t>(Keep));
    std::size_t N = H.size();
    double Target = std::numeric_limits<double>::quiet_NaN();
    bool Chatter = false;
    if (N >= static_cast<std::size_t>(O.ZenoIntervals) + 2) {
      // The last ZenoIntervals intervals shrink by one ratio r < 1.
      std::vector<double> Ratios;
      for (std::size_t I = N - O.ZenoIntervals; I + 1 < N; ++I)
        Ratios.push_back((H[I + 1] - H[I]) / (H[I] - H[I - 1]));
      double R = Ratios.back();
      bool Geometric = R > 0 && R < O.MaxZenoRatio;
      for (double Q : Ratios)
        Geometric = Geometric && std::fabs(Q - R) <= O.ZenoRatioTolerance * R;
      if (Geometric) {
        double Remaining = (H[N - 1] - H[N - 2]) * R / (1 - R);
        double Span = H[N - 1] + Remaining - First[U];
        if (Remaining <= O.ZenoHorizon * Span && H[N - 1] + Remaining <= TMax)
          Target = H[N - 1] + Remaining;
      }
    }
    if (std::isnan(Target) && N >= static_cast<std::size_t>(O.ChatterEvents)) {
      Chatter = true;
      for (std::size_t I = N - O.ChatterEvents + 1; I < N; ++I)
        Chatter =
            Chatter && H[I] - H[I - 1] <=
                           O.ChatterInterval * std::max(1.0, std::fabs(H[I]));
      if (Chatter)
        Target = P.Time;
    }
    if (std::isnan(Target))
      return;
    // The target declared on this unit, or on another unit of the cycle.
    EventUnit *To = Cur->ZenoTo;
    for (std::size_t Other : Trail[U])
      if (!To)
        To = G.Nodes[Other].ZenoTo;
    if (!To) {
      std::string Cycle;
      for (std::size_t Other : Trail[U])
        Cycle += " -> " + G.Nodes[Other].Unit->name();
      throw EventError("event graph '" + G.name() + "': events accumulate " +
                       (Chatter ? "(chattering) at t = " + timeText(P.Time)
                                : "(Zeno) towards t = " + timeText(Target)) +
                       " in the cycle " + Cur->Unit->name() + Cycle +
                       " after " + std::to_string(N) + " events out of '" +
                       Cur->Unit->name() +
                       "'; declare where to go (onZeno / `when zeno ->`)");
    }
    P.To = To;
    P.Time = Target;
    P.Condition = "zeno";
    P.Zeno = true;
  }

  void apply(const Pending &P) {
    ++G.Stats.Events;
    record({P.Time, Cur->Unit->name(), P.To->name(), P.Condition,
            P.Simultaneous, P.Zeno});
    if (P.Zeno) {
      History[index(Cur)].clear();
      First[index(Cur)] = std::numeric_limits<double>::quiet_NaN();
    }
    clearTrail(index(Cur));
    enter(&G.node(*P.To), P.Time);
  }
};

bool EventGraph::eventPending() const { return Run && Run->Next; }

const EventUnit *EventGraph::current() const {
  return Run && Run->Cur ? Run->Cur->Unit : nullptr;
}

//===--- Running ----------------------------------------------------------===//

void EventGraph::enter(double T) {
  Behavior::enter(T);
  validate();
  Run = std::make_unique<Engine>(*this);
  Stopped = false;
  Now = T;
  Run->enter(&node(*Start), T);
}

double EventGraph::step(double TMax) { return Run->step(TMax); }

void EventGraph::setState(double T) {
  // Nothing moves over a Zeno jump (the unit after it starts later).
  if (Run->Cur && !Stopped && T >= Run->behavior().startTime())
    Run->behavior().setState(T);
}

void EventGraph::truncate(double T) {
  Run->Next.reset();
  if (Stopped)
    return;
  Run->behavior().truncate(T);
  Now = T;
  Run->rearm(T);
}

void EventGraph::resume(double T) {
  if (Stopped)
    return;
  if (Now > T)
    truncate(T);
  // An event of this graph pending at the same instant still happens.
  bool Pending = Run->Next.has_value();
  Run->behavior().resume(T);
  Now = T;
  if (!Pending) {
    Run->rearm(T);
    Run->checkDiscrete(T);
  }
}

void EventGraph::begin(double T0) {
  Log.clear();
  Stats = EventStatistics();
  enter(T0);
}

void EventGraph::simulate(double T0, double T1, double Dt,
                          FrameFunction Frame) {
  if (!std::isfinite(T0) || !std::isfinite(T1) || T1 < T0)
    throw EventError("event graph '" + name() + "': simulate(" + timeText(T0) +
                     ", " + timeText(T1) + ", ...) needs t0 <= t1");
  if (!(Dt > 0) || !std::isfinite(Dt))
    throw EventError("event graph '" + name() +
                     "': the frame step must be positive");
  begin(T0);
  const FrameTimes Times(T0, T1, Dt);
  if (Frame)
    Frame(T0);
  long K = 1;
  while (!Stopped && Now < T1) {
    double TEnd = step(T1);
    bool Static = Run->Jumped;
    bool Moved = false;
    for (; K <= Times.last() && Times[K] <= TEnd; ++K) {
      double F = Times[K];
      if (!Static && F < TEnd) {
        setState(F);
        Moved = true;
      } else if (Moved) {
        setState(TEnd);
        Moved = false;
      }
      if (Frame)
        Frame(F);
    }
    if (Moved)
      setState(TEnd);
  }
}

} // namespace oce
