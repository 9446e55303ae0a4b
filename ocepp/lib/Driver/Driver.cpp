//===- Driver.cpp - ocepp from command line to exit status ----------------===//
//
// load -> stage 1 (pre-pass) -> stage 2 (Clang) -> stage 3 (analyses)
//      -> stage 4 (emission), or -verify instead of printing diagnostics.
// Diagnostics are printed as Clang does, or reported as SARIF or JSON at the
// end (DiagnosticOutput); -verify reports its mismatches the same way.
// Output is written only when no error was reported, and atomically, so a
// failed run never leaves a C++ file behind.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Driver/Driver.h"
#include "ocepp/Analysis/Analysis.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Basic/Version.h"
#include "ocepp/Driver/DiagnosticOutput.h"
#include "ocepp/Driver/Options.h"
#include "ocepp/Emit/DotEmitter.h"
#include "ocepp/Emit/Emitter.h"
#include "ocepp/Frontend/ClangParser.h"
#include "ocepp/Prepass/Prepass.h"
#include "ocepp/Verify/Verifier.h"

#include "llvm/Support/Error.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/Process.h"

#include <optional>

namespace ocepp {

namespace {

std::optional<SourceFile> loadInput(const std::string &Path,
                                    DiagnosticSink &Diags) {
  llvm::sys::fs::file_status Status;
  if (std::error_code EC = llvm::sys::fs::status(Path, Status)) {
    Diags.report(DiagID::err_cannot_open_input, nullptr, 0,
                 {Path, EC.message()});
    return std::nullopt;
  }
  if (llvm::sys::fs::is_directory(Status)) {
    Diags.report(DiagID::err_input_is_directory, nullptr, 0, {Path});
    return std::nullopt;
  }
  auto Buffer = llvm::MemoryBuffer::getFile(Path, /*IsText=*/false,
                                            /*RequiresNullTerminator=*/false);
  if (!Buffer) {
    Diags.report(DiagID::err_cannot_open_input, nullptr, 0,
                 {Path, Buffer.getError().message()});
    return std::nullopt;
  }
  return SourceFile(Path,
                    normalizeLoneCarriageReturns((*Buffer)->getBuffer().str()));
}

std::string defaultOutput(const std::string &Input, llvm::StringRef Extension) {
  llvm::SmallString<256> Out(llvm::sys::path::filename(Input));
  llvm::sys::path::replace_extension(Out, Extension);
  return Out.str().str();
}

bool sameFile(const std::string &A, const std::string &B) {
  bool Equal = false;
  return A != "-" && !llvm::sys::fs::equivalent(A, B, Equal) && Equal;
}

std::string resourceDir(const Options &Opts) {
  if (!Opts.ResourceDir.empty())
    return Opts.ResourceDir;
  if (auto Env = llvm::sys::Process::GetEnv("OCEPP_RESOURCE_DIR"))
    if (!Env->empty())
      return *Env;
  return OCEPP_DEFAULT_RESOURCE_DIR;
}

bool writeOutput(const std::string &Path, const std::string &Text,
                 DiagnosticSink &Diags) {
  llvm::Error E = llvm::writeToOutput(Path, [&](llvm::raw_ostream &OS) {
    OS << Text;
    return llvm::Error::success();
  });
  if (!E)
    return true;
  Diags.report(DiagID::err_cannot_write_output, nullptr, 0,
               {Path, llvm::toString(std::move(E))});
  return false;
}

void printVersion(llvm::raw_ostream &OS) {
  OS << "ocepp " OCEPP_VERSION_STRING " (OCE)\n"
     << "  Clang " OCEPP_CLANG_VERSION_STRING " LibTooling\n"
     << "  default resource dir: " OCEPP_DEFAULT_RESOURCE_DIR "\n";
}

} // namespace

int runDriver(const char *Argv0, llvm::ArrayRef<const char *> Args,
              llvm::raw_ostream &Err) {
  // The command line says how to report, so its own diagnostics wait.
  DiagnosticSink CommandLine(Err);
  CommandLine.setBuffering(true);
  Options Opts;
  const bool Parsed = parseOptions(Args, Opts, CommandLine);
  DiagnosticOutput Output(Opts, Err);
  DiagnosticSink Diags(Err);
  Diags.setBuffering(!Output.printsText());
  for (const Diagnostic &D : CommandLine.diagnostics())
    Diags.report(D);
  if (!Parsed)
    return Output.finish(Diags, 1, /*Summary=*/false);
  if (Opts.Help) {
    printHelp(llvm::outs());
    return 0;
  }
  if (Opts.Version) {
    printVersion(llvm::outs());
    return 0;
  }
  if (Opts.Inputs.empty()) {
    Diags.report(DiagID::err_no_input, nullptr, 0);
    return Output.finish(Diags, 1, /*Summary=*/false);
  }
  if (Opts.Inputs.size() > 1) {
    Diags.report(DiagID::err_too_many_inputs, nullptr, 0,
                 {Opts.Inputs[0], Opts.Inputs[1]});
    return Output.finish(Diags, 1, /*Summary=*/false);
  }

  ParseOptions Parse;
  static int AddressInThisProgram;
  Parse.DriverPath =
      llvm::sys::fs::getMainExecutable(Argv0, &AddressInThisProgram);
  if (Parse.DriverPath.empty())
    Parse.DriverPath = Argv0;
  Parse.Standard = Opts.Standard;
  Parse.Includes = Opts.Includes;
  Parse.Macros = Opts.Macros;
  Parse.ClangArgs = Opts.ClangArgs;
  Parse.ResourceDir = resourceDir(Opts);
  // The picture of the eventgraphs needs stage 1 only.
  const bool Dot = Opts.Emit == Options::EmitKind::Dot;
  const bool ClangRuns = !Opts.PrepassOnly && !Dot;
  if (ClangRuns &&
      !llvm::sys::fs::exists(Parse.ResourceDir + "/include/stddef.h")) {
    Diags.report(DiagID::err_no_resource_dir, nullptr, 0, {Parse.ResourceDir});
    return Output.finish(Diags, 1, /*Summary=*/false);
  }

  std::optional<SourceFile> Input = loadInput(Opts.Inputs[0], Diags);
  if (!Input)
    return Output.finish(Diags, 1, /*Summary=*/false);
  std::string OutPath =
      Opts.Output.empty() ? defaultOutput(Input->name(), Dot ? ".dot" : ".cpp")
                          : Opts.Output;
  if (sameFile(OutPath, Input->name())) {
    Diags.report(DiagID::err_output_is_input, nullptr, 0, {OutPath});
    return Output.finish(Diags, 1, /*Summary=*/false);
  }
  if (!Opts.DepFile.empty()) {
    Parse.DepFile = Opts.DepFile;
    Parse.DepTarget = OutPath;
  }

  // -verify keeps the run's diagnostics and reports only mismatches.
  DiagnosticSink Report(Err);
  Report.setBuffering(!Output.printsText());
  Diags.setBuffering(Opts.Verify || !Output.printsText());

  PrepassResult Prepass = runPrepass(*Input, Diags, createDefaultLowerings());
  if (Prepass.Success && ClangRuns) {
    AnalysisOptions AOpts;
    AOpts.DimensionStrict = Opts.DimStrict;
    auto Analyses = createDefaultAnalyses(AOpts);
    if (!parseAndAnalyze(*Input, Prepass, Parse, Analyses, Diags))
      Diags.report(DiagID::err_clang_did_not_run, nullptr, 0, {Input->name()});
  }

  if (Dot && Prepass.Success && Prepass.EventGraphs.empty())
    Diags.report(DiagID::warn_dot_no_graphs, nullptr, 0, {Input->name()});

  bool Ok = !Diags.hasErrors();
  if (Opts.Verify) {
    VerifyDirectives Directives =
        parseVerifyDirectives(*Input, Prepass.Tokens, Report);
    Ok = verifyDiagnostics(Directives, Diags.diagnostics(), Report) &&
         !Report.hasErrors();
  }

  if (!Diags.hasErrors()) {
    std::string Text = Dot                ? emitDot(*Input, Prepass.EventGraphs)
                       : Opts.PrepassOnly ? Prepass.Lowered.Text
                                          : emitCpp(*Input, Prepass.Lowered,
                                                    {Opts.LineDirectives});
    if (!writeOutput(OutPath, Text, Opts.Verify ? Report : Diags))
      Ok = false;
  } else if (!Opts.DepFile.empty()) {
    llvm::sys::fs::remove(Opts.DepFile); // no dependencies of nothing
  }

  return Output.finish(Opts.Verify ? Report : Diags, Ok ? 0 : 1,
                       /*Summary=*/true);
}

} // namespace ocepp
