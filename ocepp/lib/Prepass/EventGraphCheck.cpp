//===- EventGraphCheck.cpp - The static checks of an eventgraph -----------===//
//
// What the runtime's EventGraph::validate() would reject when the program
// runs, reported at compile time where it is written (and a little more):
//
//   no start; a unit the start cannot reach; an instant unit with no way
//   out (a unit that takes time and has none only runs to the end: a
//   warning); an unconditional transition out of a unit that takes time; a
//   cycle of instant units joined by unconditional transitions, which would
//   never let time pass; 'when zeno' twice, or out of an instant unit; a
//   transition after an unconditional one of the same unit (never taken: a
//   warning).
//
//===----------------------------------------------------------------------===//

#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/EventGraphLowering.h"

#include <algorithm>
#include <functional>

namespace ocepp {

void checkEventGraph(const SourceFile &File, const EventGraphDecl &G,
                     DiagnosticSink &Diags) {
  using T = EventGraphTransition;
  const std::vector<EventGraphUnit> &Units = G.Units;
  const size_t N = Units.size();
  auto Report = [&](DiagID ID, unsigned At,
                    llvm::ArrayRef<std::string> Args = {}) {
    Diags.report(ID, &File, At, Args);
  };

  const T *Start = nullptr;
  std::vector<std::vector<const T *>> Out(N);
  for (const T &Tr : G.Transitions) {
    if (Tr.K == T::Start) {
      if (!Start)
        Start = &Tr;
      continue;
    }
    if (Tr.From >= 0)
      Out[Tr.From].push_back(&Tr);
  }
  if (!Start)
    Report(DiagID::err_eg_no_start, G.Offset, {G.Name});

  // Each unit's own transitions.
  for (size_t I = 0; I < N; ++I) {
    const EventGraphUnit &U = Units[I];
    const T *Zeno = nullptr;
    bool AlwaysBefore = false;
    for (const T *Tr : Out[I]) {
      if (Tr->K == T::Zeno) {
        if (U.Kind == BehaviorKind::Instant) {
          Report(DiagID::err_eg_zeno_instant, Tr->Offset, {U.Name});
        } else if (Zeno) {
          Report(DiagID::err_eg_second_zeno, Tr->Offset, {U.Name});
          Report(DiagID::note_eg_first, Zeno->Offset);
        } else {
          Zeno = Tr;
        }
        continue;
      }
      if (AlwaysBefore)
        Report(DiagID::warn_eg_never_taken, Tr->Offset, {U.Name});
      if (Tr->K == T::Always) {
        if (takesTime(U.Kind))
          Report(DiagID::err_eg_unconditional_timed, Tr->Offset, {U.Name});
        AlwaysBefore = true;
      }
    }
  }

  // What the start reaches, through every transition (zeno included).
  std::vector<bool> Reached(N, !Start);
  if (Start && Start->To >= 0) {
    std::vector<int> Work{Start->To};
    Reached[Start->To] = true;
    while (!Work.empty()) {
      int I = Work.back();
      Work.pop_back();
      for (const T *Tr : Out[I])
        if (Tr->To >= 0 && !Reached[Tr->To]) {
          Reached[Tr->To] = true;
          Work.push_back(Tr->To);
        }
    }
  }
  for (size_t I = 0; I < N; ++I) {
    const EventGraphUnit &U = Units[I];
    if (!Reached[I]) {
      Report(DiagID::err_eg_unreachable, U.Offset, {U.Name, G.Name});
      continue;
    }
    bool WayOut = std::any_of(Out[I].begin(), Out[I].end(),
                              [](const T *Tr) { return Tr->K != T::Zeno; });
    if (WayOut)
      continue;
    if (U.Kind == BehaviorKind::Instant)
      Report(DiagID::err_eg_instant_no_exit, U.Offset, {U.Name});
    else if (U.Kind == BehaviorKind::Graph)
      Report(DiagID::warn_eg_graph_no_exit, U.Offset, {U.Name, G.Name});
    else
      Report(DiagID::warn_eg_no_exit, U.Offset, {U.Name});
  }

  // Cycles of instant units joined by unconditional transitions: a
  // depth-first search in the order written, each back edge one cycle.
  std::vector<int> Colour(N, 0);
  std::vector<const T *> Path;
  std::function<void(int)> Visit = [&](int I) {
    Colour[I] = 1;
    for (const T *Tr : Out[I]) {
      if (Tr->K != T::Always || Tr->To < 0 ||
          Units[Tr->To].Kind != BehaviorKind::Instant)
        continue;
      Path.push_back(Tr);
      if (Colour[Tr->To] == 1) {
        auto First = std::find_if(Path.begin(), Path.end(), [&](const T *P) {
          return P->From == Tr->To;
        });
        std::string Cycle = Units[Tr->To].Name;
        unsigned At = Tr->Offset;
        for (auto It = First; It != Path.end(); ++It) {
          Cycle += " -> " + Units[(*It)->To].Name;
          At = std::min(At, (*It)->Offset);
        }
        Report(DiagID::err_eg_zero_time_cycle, At, {Cycle});
      } else if (Colour[Tr->To] == 0) {
        Visit(Tr->To);
      }
      Path.pop_back();
    }
    Colour[I] = 2;
  };
  for (size_t I = 0; I < N; ++I)
    if (Colour[I] == 0 && Units[I].Kind == BehaviorKind::Instant)
      Visit(static_cast<int>(I));
}

} // namespace ocepp
