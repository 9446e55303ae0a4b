//===- StructuredDiagnostics.h - Diagnostics as SARIF or JSON ---*- C++ -*-===//
//
// The run's diagnostics for tools rather than people: a SARIF 2.1.0 log (for
// code scanning and editors) or JSON lines (one object per diagnostic, for
// scripts). Both are written once the run is over, because a note belongs to
// the diagnostic before it. docs/ocepp.md describes both shapes.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_BASIC_STRUCTUREDDIAGNOSTICS_H
#define OCEPP_BASIC_STRUCTUREDDIAGNOSTICS_H

#include "ocepp/Basic/Diagnostics.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"
#include "llvm/Support/raw_ostream.h"

#include <string>
#include <vector>

namespace ocepp {

/// A diagnostic and the notes reported right after it, which explain it.
struct DiagnosticGroup {
  const Diagnostic *Main = nullptr;
  std::vector<const Diagnostic *> Notes;
};

/// Attaches each note to the diagnostic before it; a note with nothing
/// before it is a group of its own.
std::vector<DiagnosticGroup> groupNotes(llvm::ArrayRef<Diagnostic> Diags);

/// The id of \p D's kind: its warning option ("-Wunused-variable", also
/// when -Werror made it an error), else its Code, else "clang".
std::string ruleIdOf(const Diagnostic &D);

/// \p S as valid UTF-8, which JSON strings must be: each byte that is not
/// part of a valid sequence becomes U+FFFD.
std::string jsonText(llvm::StringRef S);

/// The 1-based column, counted in Unicode code points, of 1-based byte
/// column \p ByteColumn of \p Line (an invalid byte counts as one code
/// point). 0 stays 0.
unsigned codePointColumn(llvm::StringRef Line, unsigned ByteColumn);

/// A URI reference for \p Path: a relative path stays relative
/// ("dir/a%20b.oce"), an absolute one becomes a file:// URI.
std::string fileUri(llvm::StringRef Path);

struct SarifRun {
  int ExitCode = 0;
  /// The absolute directory that relative file names are relative to, or
  /// "" when unknown.
  std::string WorkingDirectory;
};

/// A SARIF 2.1.0 log of one run: diagnostics with a file are results,
/// those without (command line, input files) tool execution notifications.
void writeSarif(llvm::raw_ostream &OS, llvm::ArrayRef<Diagnostic> Diags,
                const SarifRun &Run);

/// One JSON object per line for each diagnostic, with its notes inside.
void writeJsonLines(llvm::raw_ostream &OS, llvm::ArrayRef<Diagnostic> Diags);

} // namespace ocepp

#endif // OCEPP_BASIC_STRUCTUREDDIAGNOSTICS_H
