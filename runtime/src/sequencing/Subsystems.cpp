//===- Subsystems.cpp - Subsystems that interact only through events ------===//

#include "oce/sequencing/Subsystems.h"

#include "oce/core/FrameTimes.h"

#include <cmath>
#include <limits>

namespace oce {

std::size_t Subsystems::index(const EventGraph &G) const {
  for (std::size_t I = 0; I < Graphs.size(); ++I)
    if (Graphs[I] == &G)
      return I;
  throw EventError("subsystems: event graph '" + G.name() + "' was not added");
}

void Subsystems::add(EventGraph &G) {
  for (EventGraph *O : Graphs)
    if (O == &G)
      throw EventError("subsystems: event graph '" + G.name() +
                       "' added twice");
  Graphs.push_back(&G);
  for (auto &Row : Links)
    Row.push_back(false);
  Links.emplace_back(Graphs.size(), false);
}

void Subsystems::link(EventGraph &From, EventGraph &To) {
  Links[index(From)][index(To)] = true;
}

void Subsystems::simulate(double T0, double T1, double Dt,
                          FrameFunction Frame) {
  if (Graphs.empty())
    throw EventError("subsystems: nothing to simulate");
  if (!std::isfinite(T0) || !std::isfinite(T1) || T1 < T0 || !(Dt > 0))
    throw EventError("subsystems: simulate needs t0 <= t1 and a positive "
                     "frame step");
  Truncations = 0;
  for (EventGraph *G : Graphs)
    G->begin(T0);
  const FrameTimes Times(T0, T1, Dt);
  if (Frame)
    Frame(T0);
  long K = 1;
  const double Inf = std::numeric_limits<double>::infinity();
  auto Horizon = [&](const EventGraph *G) {
    return G->stopped() ? Inf : G->time();
  };
  for (;;) {
    // The subsystem furthest behind; everyone has simulated at least to its
    // time, so frames up to it can be drawn and its event applied.
    std::size_t S = 0;
    double Min = Inf;
    for (std::size_t I = 0; I < Graphs.size(); ++I)
      if (Horizon(Graphs[I]) < Min) {
        Min = Horizon(Graphs[I]);
        S = I;
      }
    double Upto = std::min(Min, T1);
    std::vector<bool> Moved(Graphs.size(), false);
    for (; K <= Times.last() && Times[K] <= Upto; ++K) {
      double F = Times[K];
      for (std::size_t I = 0; I < Graphs.size(); ++I) {
        EventGraph &G = *Graphs[I];
        if (!G.stopped() && F < G.time()) {
          G.setState(F);
          Moved[I] = true;
        } else if (Moved[I]) {
          G.setState(G.time());
          Moved[I] = false;
        }
      }
      if (Frame)
        Frame(F);
    }
    for (std::size_t I = 0; I < Graphs.size(); ++I)
      if (Moved[I])
        Graphs[I]->setState(Graphs[I]->time());
    if (Min >= T1)
      break;
    EventGraph &G = *Graphs[S];
    bool Event = G.eventPending();
    std::vector<std::size_t> Cut;
    if (Event)
      for (std::size_t J = 0; J < Graphs.size(); ++J)
        if (J != S && Links[S][J] && !Graphs[J]->stopped()) {
          if (Graphs[J]->time() > Min) {
            Graphs[J]->truncate(Min);
            ++Truncations;
          }
          Cut.push_back(J);
        }
    G.step(T1); // applies the event (its actions run), then steps on
    for (std::size_t J : Cut)
      Graphs[J]->resume(Min);
  }
}

} // namespace oce
