//===- oce/sequencing/Subsystems.h - Subsystems joined by events -*- C++
//-*-===//
//
// Thesis §5.3 ("computational savings") and §8.3: a simulation made of
// subsystems, each an event graph with its own behaviors and integrators
// (its own time constants), that interact only through events. Each
// subsystem takes the steps its own dynamics need; a subsystem is cut short
// only when an event of a subsystem linked to it happens inside its step.
//
//   Subsystems cell;
//   cell.add(belt);  cell.add(robot);
//   cell.link(belt, robot);   // belt's events may change what robot sees
//   cell.simulate(0, 60, 1.0 / 30, [&](double t) { draw(t); });
//
// The driver always advances the subsystem that is furthest behind, so when
// an event is applied at t_e every other subsystem has simulated at least to
// t_e. Linked subsystems are then cut back to t_e (dense output, or
// re-simulation), the event's actions run, and they continue from the state
// the actions left, their discrete conditions tested at once. Frames are
// emitted once every subsystem has passed them, with all of them in the
// state of the frame time.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_SEQUENCING_SUBSYSTEMS_H
#define OCE_SEQUENCING_SUBSYSTEMS_H

#include "oce/sequencing/EventGraph.h"

#include <functional>
#include <vector>

namespace oce {

class Subsystems {
public:
  using FrameFunction = std::function<void(double T)>;

  /// Adds a subsystem (owned by the caller).
  void add(EventGraph &G);
  /// Events of \p From may change the objects or flags that \p To reads.
  void link(EventGraph &From, EventGraph &To);

  /// Simulates every subsystem from T0 to T1 with frames as
  /// EventGraph::simulate. Subsystems that stop stay where they stopped.
  void simulate(double T0, double T1, double Dt, FrameFunction Frame = {});

  /// Steps cut short by a linked subsystem's event.
  long truncations() const { return Truncations; }

private:
  std::size_t index(const EventGraph &G) const;

  std::vector<EventGraph *> Graphs;
  std::vector<std::vector<bool>> Links; ///< Links[from][to]
  long Truncations = 0;
};

} // namespace oce

#endif // OCE_SEQUENCING_SUBSYSTEMS_H
