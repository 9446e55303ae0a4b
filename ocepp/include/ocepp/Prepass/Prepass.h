//===- Prepass.h - Stage 1: the dialect pre-pass ----------------*- C++ -*-===//
//
// Stage 1 reads the original .oce text and produces the plain C++ that Clang
// parses: it checks the encoding, scans tokens, and runs each lowering of
// extension syntax over them. Lowerings edit through a Rewriter, which keeps
// the source map from lowered text back to the .oce.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_PREPASS_H
#define OCEPP_PREPASS_PREPASS_H

#include "ocepp/Prepass/EventGraph.h"
#include "ocepp/Prepass/Rewriter.h"
#include "ocepp/Prepass/Token.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"

#include <memory>
#include <vector>

namespace ocepp {

class DiagnosticSink;
class SourceFile;
struct PrepassResult;

/// One lowering of extension syntax to plain C++.
class Lowering {
public:
  virtual ~Lowering();
  virtual llvm::StringRef name() const = 0;
  /// Records edits for the constructs it lowers; reports malformed ones.
  virtual void lower(const SourceFile &File, llvm::ArrayRef<Token> Tokens,
                     Rewriter &Edits, DiagnosticSink &Diags) = 0;
  /// Hands what it found to the later stages (after every lowering ran).
  virtual void finish(PrepassResult &Result) {}
};

/// Removes a UTF-8 byte order mark, so that the emitted file can start with
/// its #line directive.
class ByteOrderMarkLowering : public Lowering {
public:
  llvm::StringRef name() const override { return "byte-order-mark"; }
  void lower(const SourceFile &File, llvm::ArrayRef<Token> Tokens,
             Rewriter &Edits, DiagnosticSink &Diags) override;
};

/// The lowerings ocepp runs, in order.
std::vector<std::unique_ptr<Lowering>> createDefaultLowerings();

struct PrepassResult {
  std::vector<Token> Tokens;
  LoweredText Lowered;
  /// The eventgraphs of the file, and the comparisons in their guards.
  std::vector<EventGraphDecl> EventGraphs;
  std::vector<GuardComparison> GuardComparisons;
  bool Success = false; ///< no error was reported by stage 1
};

/// Reports each line's first invalid UTF-8 byte; true if there is none.
bool validateUtf8(const SourceFile &File, DiagnosticSink &Diags);

PrepassResult runPrepass(const SourceFile &File, DiagnosticSink &Diags,
                         llvm::ArrayRef<std::unique_ptr<Lowering>> Lowerings);

} // namespace ocepp

#endif // OCEPP_PREPASS_PREPASS_H
