//===- OceppFuzzer.cpp - Fuzzing ocepp end to end, in process -------------===//
//
// The input, appended to a small fixed prelude, through every stage as the
// driver runs them (Driver.cpp): the pre-pass, Clang's parse, the analyses,
// the emission. Clang runs in this process on an in-memory file system that
// holds the file and stand-ins for the runtime's headers the lowerings
// include (empty: the real ones take seconds to parse, and the fuzzer is
// after ocepp, not the runtime), so a run takes milliseconds and reads no
// disk. Beyond not crashing:
//  - ocepp either succeeds or reports an error: stage 1 failing reports one,
//    and Clang that could not run reports why;
//  - every diagnostic about the file names a line and column it has;
//  - -verify (the expected-... comments of the input against the run's
//    diagnostics) reports every mismatch it finds;
//  - when no error was reported, the C++ ocepp emits (#line directives and
//    all) parses again without an error: ocepp never emits C++ it did not
//    check.
//
//===----------------------------------------------------------------------===//

#include "FuzzSupport.h"

#include "ocepp/Analysis/Analysis.h"
#include "ocepp/Basic/Version.h"
#include "ocepp/Emit/Emitter.h"
#include "ocepp/Frontend/ClangParser.h"
#include "ocepp/Prepass/ConstraintLowering.h"
#include "ocepp/Prepass/EventGraphLowering.h"
#include "ocepp/Verify/Verifier.h"

#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/VirtualFileSystem.h"

#include <cstddef>
#include <cstdint>

using namespace ocepp;
using namespace ocepp::fuzz;

namespace {

/// Undimensioned arithmetic and a few dimensioned types for the dimension
/// check to work on (as test/lit/dimensions/Inputs/scalar.h).
constexpr const char *Prelude = R"(struct Scalar {
  double v;
  Scalar(double x = 0) : v(x) {}
};
inline Scalar operator+(Scalar a, Scalar b) { return a.v + b.v; }
inline Scalar operator-(Scalar a, Scalar b) { return a.v - b.v; }
inline Scalar operator*(Scalar a, Scalar b) { return a.v * b.v; }
inline Scalar operator/(Scalar a, Scalar b) { return a.v / b.v; }
inline Scalar operator-(Scalar a) { return -a.v; }
inline bool operator<(Scalar a, Scalar b) { return a.v < b.v; }
inline bool operator<=(Scalar a, Scalar b) { return a.v <= b.v; }
inline bool operator==(Scalar a, Scalar b) { return a.v == b.v; }
Scalar sqrt(Scalar a);
Scalar pow(Scalar a, double e);
Scalar abs(Scalar a);
Scalar exp(Scalar a);
Scalar sin(Scalar a);
struct Length : Scalar { dimension: L; using Scalar::Scalar; Length(Scalar s) : Scalar(s) {} };
struct Time : Scalar { dimension: T; using Scalar::Scalar; Time(Scalar s) : Scalar(s) {} };
struct Mass : Scalar { dimension: M; using Scalar::Scalar; Mass(Scalar s) : Scalar(s) {} };
struct Velocity : Scalar { dimension: LT-1; using Scalar::Scalar; Velocity(Scalar s) : Scalar(s) {} };
struct Force : Scalar { dimension: MLT-2; using Scalar::Scalar; Force(Scalar s) : Scalar(s) {} };
)";

constexpr const char *MainPath = "/fuzz/input.oce";
constexpr const char *IncludeDir = "/fuzz/include";

/// The file system Clang sees: the stand-in headers and nothing else (the
/// input itself is laid over it by parseAndAnalyze).
llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> headers() {
  llvm::IntrusiveRefCntPtr<llvm::vfs::InMemoryFileSystem> FS(
      new llvm::vfs::InMemoryFileSystem);
  for (const char *Header : {EventGraphHeader, ConstraintHeader}) {
    std::string Path = std::string(IncludeDir) + "/" + Header;
    FS->addFile(Path, 0,
                llvm::MemoryBuffer::getMemBufferCopy(
                    "// A stand-in for the runtime's header.\n", Path));
  }
  FS->setCurrentWorkingDirectory("/fuzz");
  return FS;
}

ParseOptions parseOptions() {
  ParseOptions Opts;
  Opts.ResourceDir = OCEPP_DEFAULT_RESOURCE_DIR;
  Opts.Includes = {IncludeDir};
  Opts.FreeMemory = true;
  return Opts;
}

void checkLevels(const DiagnosticSink &Diags) {
  bool Error = false;
  for (const Diagnostic &D : Diags.diagnostics())
    Error |= D.Severity == Level::Error || D.Severity == Level::Fatal;
  OCE_FUZZ_CHECK(Error == Diags.hasErrors(),
                 "the error count and the diagnostics disagree");
}

std::string messagesOf(const DiagnosticSink &Diags) {
  std::string S;
  for (const Diagnostic &D : Diags.diagnostics())
    S += std::to_string(D.Loc.Line) + ":" + std::to_string(D.Loc.Column) +
         ": " + levelName(D.Severity) + ": " + D.Message + "\n";
  return S;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  std::string Text = Prelude;
  Text.append(reinterpret_cast<const char *>(Data), Size);
  SourceFile File(MainPath, normalizeLoneCarriageReturns(std::move(Text)));
  std::string Ignored;
  llvm::raw_string_ostream OS(Ignored);
  DiagnosticSink Diags(OS);
  Diags.setBuffering(true);

  PrepassResult Prepass = runPrepass(File, Diags, createDefaultLowerings());
  OCE_FUZZ_CHECK(Prepass.Success == !Diags.hasErrors(),
                 "stage 1 failed without an error");
  if (Prepass.Success) {
    ParseOptions Opts = parseOptions();
    Opts.FileSystem = headers();
    auto Analyses = createDefaultAnalyses();
    bool Ran = parseAndAnalyze(File, Prepass, Opts, Analyses, Diags);
    OCE_FUZZ_CHECK(Ran, "Clang did not run: " + messagesOf(Diags));
  }
  checkLevels(Diags);
  checkLocations(File, Diags);

  // -verify over the same run: a mismatch is always reported.
  DiagnosticSink Report(OS);
  Report.setBuffering(true);
  VerifyDirectives Directives =
      parseVerifyDirectives(File, Prepass.Tokens, Report);
  bool Agree = verifyDiagnostics(Directives, Diags.diagnostics(), Report);
  OCE_FUZZ_CHECK(Agree || Report.hasErrors(),
                 "-verify failed without reporting why");
  if (Diags.hasErrors())
    return 0;

  // What ocepp writes, parsed as plain C++ (no lowering, no analysis).
  SourceFile Emitted("/fuzz/emitted.cpp", emitCpp(File, Prepass.Lowered));
  PrepassResult Plain;
  Plain.Lowered.Text = Emitted.text().str();
  Plain.Lowered.Map = SourceMap::identity(Emitted.size());
  DiagnosticSink Again(OS);
  Again.setBuffering(true);
  ParseOptions Opts = parseOptions();
  Opts.FileSystem = headers();
  parseAndAnalyze(Emitted, Plain, Opts, {}, Again);
  OCE_FUZZ_CHECK(
      !Again.hasErrors(),
      "ocepp accepted the input, but the C++ it emits has errors:\n" +
          messagesOf(Again) + Emitted.text().str());
  return 0;
}
