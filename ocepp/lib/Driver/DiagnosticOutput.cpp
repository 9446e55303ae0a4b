//===- DiagnosticOutput.cpp - Where a run's diagnostics go ----------------===//

#include "ocepp/Driver/DiagnosticOutput.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/StructuredDiagnostics.h"

#include "llvm/ADT/SmallString.h"
#include "llvm/Support/Error.h"
#include "llvm/Support/FileSystem.h"

namespace ocepp {

void DiagnosticOutput::writeReport(const DiagnosticSink &Printed, int ExitCode,
                                   llvm::raw_ostream &OS) const {
  if (Format == Options::DiagnosticFormat::Json) {
    writeJsonLines(OS, Printed.diagnostics());
    return;
  }
  SarifRun Run;
  Run.ExitCode = ExitCode;
  llvm::SmallString<256> Cwd;
  if (!llvm::sys::fs::current_path(Cwd))
    Run.WorkingDirectory = Cwd.str().str();
  writeSarif(OS, Printed.diagnostics(), Run);
}

int DiagnosticOutput::finish(const DiagnosticSink &Printed, int ExitCode,
                             bool Summary) {
  if (printsText() && Summary)
    Printed.printSummary();
  if (Format == Options::DiagnosticFormat::Text)
    return ExitCode;
  if (File.empty()) {
    writeReport(Printed, ExitCode, Err);
    Err.flush();
    return ExitCode;
  }
  // Written whole or not at all, like the C++.
  llvm::Error E = llvm::writeToOutput(File, [&](llvm::raw_ostream &OS) {
    writeReport(Printed, ExitCode, OS);
    return llvm::Error::success();
  });
  if (!E)
    return ExitCode;
  DiagnosticSink Text(Err);
  Text.report(DiagID::err_cannot_write_output, nullptr, 0,
              {File, llvm::toString(std::move(E))});
  return 1;
}

} // namespace ocepp
