//===- DotEmitter.h - The eventgraphs as Graphviz DOT -----------*- C++ -*-===//
//
// ocepp --emit=dot writes each eventgraph of the file as one digraph, drawn
// as the thesis draws event graphs (figures 6.4-6.8): a node per unit,
// shaped by what it is, the start marked, the termination event as the
// "ground" symbol, and an edge per transition labelled with its guard as
// written (dashed for 'when zeno').
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_EMIT_DOTEMITTER_H
#define OCEPP_EMIT_DOTEMITTER_H

#include "ocepp/Prepass/EventGraph.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"

#include <string>

namespace ocepp {

class SourceFile;

std::string emitDot(const SourceFile &Original,
                    llvm::ArrayRef<EventGraphDecl> Graphs);

/// \p S as the inside of a DOT quoted string.
std::string escapeDot(llvm::StringRef S);

} // namespace ocepp

#endif // OCEPP_EMIT_DOTEMITTER_H
