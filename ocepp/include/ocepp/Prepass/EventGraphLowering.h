//===- EventGraphLowering.h - 'eventgraph' to the runtime's API -*- C++ -*-===//
//
// Thesis chapter 6: behaviors connected by events. The construct
//
//   eventgraph Bouncing(Ball &ball, double e) {
//     behavior fall   = ode(ball.free_fall());
//     behavior bounce = instant { ball.v = -e * ball.v; };
//     start -> fall;
//     fall   when (ball.y <= ball.radius) -> bounce;
//     bounce -> fall;
//   }
//
// becomes a class deriving from ::oce::EventGraph whose members are the
// parameters and whose constructor adds the units and transitions; a guard
// becomes a signed function with a crossing direction (`a <= b` rises
// through zero with -(a - b)). The graph is checked here, before Clang runs:
// unknown names, no start, unreachable units, units with no way out,
// unconditional transitions out of units that take time, zero-time cycles.
// docs/eventgraphs.md is the reference.
//
// The words are contextual: `eventgraph` starts the construct only at the
// start of a declaration, followed by a name and '(' ... ')' '{'; and not at
// all in a file that declares `eventgraph` itself (a type, an alias, a
// macro). `behavior`, `start`, `when`, `zeno` and `stop` mean something only
// inside an eventgraph's body.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_EVENTGRAPHLOWERING_H
#define OCEPP_PREPASS_EVENTGRAPHLOWERING_H

#include "ocepp/Prepass/EventGraph.h"
#include "ocepp/Prepass/Prepass.h"

namespace ocepp {

/// The header the lowered code needs; inserted first in a file that has an
/// eventgraph.
constexpr const char *EventGraphHeader = "oce/sequencing/EventGraph.h";

class EventGraphLowering : public Lowering {
public:
  llvm::StringRef name() const override { return "eventgraph"; }
  void lower(const SourceFile &File, llvm::ArrayRef<Token> Tokens,
             Rewriter &Edits, DiagnosticSink &Diags) override;
  void finish(PrepassResult &Result) override;

private:
  std::vector<EventGraphDecl> Graphs;
  std::vector<GuardComparison> Comparisons;
};

/// The static checks of one graph that was read without errors.
void checkEventGraph(const SourceFile &File, const EventGraphDecl &G,
                     DiagnosticSink &Diags);

} // namespace ocepp

#endif // OCEPP_PREPASS_EVENTGRAPHLOWERING_H
