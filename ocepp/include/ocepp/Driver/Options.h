//===- Options.h - ocepp's command line -------------------------*- C++ -*-===//
#ifndef OCEPP_DRIVER_OPTIONS_H
#define OCEPP_DRIVER_OPTIONS_H

#include "llvm/ADT/ArrayRef.h"
#include "llvm/Support/raw_ostream.h"

#include <string>
#include <vector>

namespace ocepp {

class DiagnosticSink;

struct Options {
  std::vector<std::string> Inputs;
  std::string Output; ///< "" for the default, "-" for stdout
  std::vector<std::string> Includes;
  std::vector<std::string> Macros; ///< "NAME[=V]" or "-UNAME"
  std::string Standard = "c++17";
  bool Verify = false;
  bool DimStrict = false;
  std::string DepFile;
  std::string ResourceDir;
  enum class EmitKind { Cpp, Dot };
  EmitKind Emit = EmitKind::Cpp; ///< --emit=cpp|dot
  enum class DiagnosticFormat { Text, Sarif, Json };
  /// --diagnostics-format=text|sarif|json
  DiagnosticFormat Diagnostics = DiagnosticFormat::Text;
  std::string DiagnosticsFile; ///< "" for standard error
  bool PrepassOnly = false;
  bool LineDirectives = true;
  bool Help = false;
  bool Version = false;
  std::vector<std::string> ClangArgs; ///< after "--"
};

/// Parses \p Args (without the program name). Reports every bad argument to
/// \p Diags; returns false if there was one.
bool parseOptions(llvm::ArrayRef<const char *> Args, Options &Opts,
                  DiagnosticSink &Diags);

void printHelp(llvm::raw_ostream &OS);

} // namespace ocepp

#endif // OCEPP_DRIVER_OPTIONS_H
