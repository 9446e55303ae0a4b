//===- DiagnosticOutput.h - Where a run's diagnostics go --------*- C++ -*-===//
//
// --diagnostics-format=text prints each diagnostic as it arrives, as Clang
// does. sarif and json write one report when the run ends (notes belong to
// the diagnostic before them): to standard error instead of the text, or to
// --diagnostics-file, and then the text stays on standard error too.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_DRIVER_DIAGNOSTICOUTPUT_H
#define OCEPP_DRIVER_DIAGNOSTICOUTPUT_H

#include "ocepp/Driver/Options.h"

#include "llvm/Support/raw_ostream.h"

#include <string>

namespace ocepp {

class DiagnosticSink;

class DiagnosticOutput {
public:
  DiagnosticOutput(const Options &Opts, llvm::raw_ostream &Err)
      : Format(Opts.Diagnostics), File(Opts.DiagnosticsFile), Err(Err) {}

  /// Whether the sinks print text as diagnostics arrive.
  bool printsText() const {
    return Format == Options::DiagnosticFormat::Text || !File.empty();
  }

  /// Ends the run: prints the text summary ("1 error generated.") when
  /// \p Summary, and writes the report of \p Printed's diagnostics. Returns
  /// the exit status: \p ExitCode, or 1 if the report cannot be written.
  int finish(const DiagnosticSink &Printed, int ExitCode, bool Summary);

private:
  void writeReport(const DiagnosticSink &Printed, int ExitCode,
                   llvm::raw_ostream &OS) const;

  Options::DiagnosticFormat Format;
  std::string File;
  llvm::raw_ostream &Err;
};

} // namespace ocepp

#endif // OCEPP_DRIVER_DIAGNOSTICOUTPUT_H
