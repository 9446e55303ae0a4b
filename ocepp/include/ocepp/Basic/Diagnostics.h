//===- Diagnostics.h - Diagnostics in Clang's form --------------*- C++ -*-===//
//
// One sink collects every diagnostic of a run, ocepp's own and Clang's, each
// already mapped to the original .oce (or header) file, line and column. It
// prints them the way Clang does:
//
//   In file included from main.oce:3:
//   file.oce:12:7: error: message [-Wflag]
//     int x = y;
//         ^
//
// or keeps them for -verify to compare.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_BASIC_DIAGNOSTICS_H
#define OCEPP_BASIC_DIAGNOSTICS_H

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"
#include "llvm/Support/raw_ostream.h"

#include <string>
#include <vector>

namespace ocepp {

class SourceFile;

enum class Level { Ignored, Note, Remark, Warning, Error, Fatal };

/// "error", "warning", "fatal error", ... as Clang prints them.
const char *levelName(Level L);

/// ocepp's own diagnostics, declared in DiagnosticKinds.def.
enum class DiagID {
#define DIAG(ID, LEVEL, TEXT) ID,
#include "ocepp/Basic/DiagnosticKinds.def"
};

/// A place in a file: 1-based line and byte column (0 when unknown).
struct Location {
  std::string File;
  unsigned Line = 0;
  unsigned Column = 0;
  bool isValid() const { return !File.empty(); }
  bool operator==(const Location &O) const {
    return File == O.File && Line == O.Line && Column == O.Column;
  }
};

struct Diagnostic {
  Level Severity = Level::Error;
  Location Loc;
  std::string Message;
  /// What kind of diagnostic this is, stable across messages: ocepp's own
  /// DiagID name ("err_dim_mismatch"), "clang.<Clang's name>"
  /// ("clang.err_undeclared_var_use"), or empty.
  std::string Code;
  std::string Flag;       ///< "-Wunused-variable", or empty
  std::string SourceLine; ///< the line at Loc, shown with a caret
  /// Where Loc's file was included from, innermost first.
  std::vector<Location> IncludeStack;
};

class DiagnosticSink {
public:
  /// Diagnostics are printed to \p OS as they arrive, unless buffering.
  explicit DiagnosticSink(llvm::raw_ostream &OS) : OS(OS) {}

  /// Keep diagnostics instead of printing them (-verify prints only what
  /// does not match).
  void setBuffering(bool B) { Buffering = B; }

  void report(Diagnostic D);
  /// Reports one of ocepp's own diagnostics at \p Offset in \p File
  /// (or without a location when \p File is null).
  void report(DiagID ID, const SourceFile *File, unsigned Offset,
              llvm::ArrayRef<std::string> Args = {});

  unsigned errorCount() const { return Errors; }
  unsigned warningCount() const { return Warnings; }
  bool hasErrors() const { return Errors != 0; }
  llvm::ArrayRef<Diagnostic> diagnostics() const { return All; }

  /// "2 warnings and 1 error generated." (nothing when there were none).
  void printSummary() const;
  /// Prints one diagnostic in Clang's form.
  void print(const Diagnostic &D);

  /// The text of \p ID with %0, %1 ... replaced by \p Args.
  static std::string format(DiagID ID, llvm::ArrayRef<std::string> Args);
  static Level levelOf(DiagID ID);
  /// The name of \p ID in DiagnosticKinds.def ("err_dim_mismatch").
  static const char *nameOf(DiagID ID);

private:
  llvm::raw_ostream &OS;
  bool Buffering = false;
  unsigned Errors = 0, Warnings = 0;
  std::vector<Diagnostic> All;
  std::vector<Location> LastIncludeStack;
};

/// Fills D.SourceLine and D.Loc for \p Offset in \p File.
Diagnostic makeDiagnostic(Level L, const SourceFile &File, unsigned Offset,
                          std::string Message);

} // namespace ocepp

#endif // OCEPP_BASIC_DIAGNOSTICS_H
