//===- FuzzSupport.h - What the fuzz targets check --------------*- C++ -*-===//
//
// The properties the fuzz targets of ocepp's stages check on every input,
// beyond "no crash, no leak, no undefined behaviour" (which the sanitizers
// check). A property that does not hold prints what was wrong and aborts, so
// that libFuzzer saves the input as a crash (docs/fuzzing.md).
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_TEST_FUZZ_FUZZSUPPORT_H
#define OCEPP_TEST_FUZZ_FUZZSUPPORT_H

#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Prepass.h"
#include "ocepp/Prepass/Rewriter.h"
#include "ocepp/Prepass/Scanner.h"

#include "llvm/Support/raw_ostream.h"

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

namespace ocepp::fuzz {

[[noreturn]] inline void fail(const std::string &What) {
  llvm::errs() << "fuzz property violated: " << What << "\n";
  llvm::errs().flush();
  std::abort();
}

#define OCE_FUZZ_CHECK(Cond, What)                                             \
  do {                                                                         \
    if (!(Cond))                                                               \
      ::ocepp::fuzz::fail(std::string(#Cond) + ": " + (What));                 \
  } while (false)

/// The input as ocepp's driver reads a file: lone CRs become LFs.
inline SourceFile sourceOf(const uint8_t *Data, size_t Size,
                           std::string Name = "fuzz.oce") {
  return SourceFile(std::move(Name),
                    normalizeLoneCarriageReturns(std::string(
                        reinterpret_cast<const char *>(Data), Size)));
}

/// Every diagnostic a stage reported about \p File names a place in it: a
/// line it has and a column on that line (one past its end at most).
inline void checkLocations(const SourceFile &File,
                           const DiagnosticSink &Diags) {
  for (const Diagnostic &D : Diags.diagnostics()) {
    if (D.Loc.File != File.name())
      continue;
    OCE_FUZZ_CHECK(D.Loc.Line >= 1 && D.Loc.Line <= File.lineCount(),
                   "line " + std::to_string(D.Loc.Line) + " of " +
                       std::to_string(File.lineCount()) + ": " + D.Message);
    unsigned Length = File.lineText(D.Loc.Line).size();
    // A line's terminator (and a CR before it) is a place too.
    OCE_FUZZ_CHECK(D.Loc.Column >= 1 && D.Loc.Column <= Length + 3,
                   "column " + std::to_string(D.Loc.Column) + " of a line of " +
                       std::to_string(Length) + " bytes: " + D.Message);
    OCE_FUZZ_CHECK(!D.Message.empty(), "a diagnostic without a message");
  }
}

/// One run of the pre-pass over a file, its diagnostics kept as text.
struct PrepassRun {
  std::string Messages;
  llvm::raw_string_ostream OS{Messages};
  DiagnosticSink Diags{OS};
  PrepassResult Result;

  PrepassRun(const SourceFile &File,
             llvm::ArrayRef<std::unique_ptr<Lowering>> Lowerings)
      : Result(runPrepass(File, Diags, Lowerings)) {}
  PrepassRun(const PrepassRun &) = delete;
  PrepassRun &operator=(const PrepassRun &) = delete;

  const std::string &messages() { return OS.str(); }
};

/// What every run of the pre-pass holds: it succeeded exactly when it
/// reported no error, and each diagnostic names a place in \p File.
inline void checkRun(const SourceFile &File, PrepassRun &Run) {
  OCE_FUZZ_CHECK(Run.Result.Success == !Run.Diags.hasErrors(),
                 "success and errors disagree: " + Run.messages());
  checkLocations(File, Run.Diags);
}

inline unsigned newlines(llvm::StringRef Text) {
  return static_cast<unsigned>(Text.count('\n'));
}

/// The lowered text and its source map agree with the original:
///  - the segments tile the lowered text and the original, in order;
///  - a verbatim segment is a copy of its original text;
///  - every lowered offset maps into the original, monotonically;
///  - text copied verbatim stays on its line in the emitted C++, whose #line
///    directives announce each lowered line at the original line of its
///    first byte (Emitter.cpp), so that the C++ compiler's messages name the
///    line the user wrote; only lowered text before it on the same line that
///    took up several lines moves it up (by as many lines at most).
inline void checkLowered(const SourceFile &File, const LoweredText &L) {
  llvm::StringRef In = File.text(), Out = L.Text;
  unsigned OutAt = 0, InAt = 0;
  for (const SourceMap::Segment &S : L.Map.segments()) {
    OCE_FUZZ_CHECK(S.OutBegin == OutAt, "segments leave a gap in the output");
    OCE_FUZZ_CHECK(S.InBegin == InAt, "segments leave a gap in the input");
    OCE_FUZZ_CHECK(S.OutBegin + S.OutLength <= Out.size(),
                   "a segment past the end of the output");
    OCE_FUZZ_CHECK(S.InBegin + S.InLength <= In.size(),
                   "a segment past the end of the input");
    llvm::StringRef OutText = Out.substr(S.OutBegin, S.OutLength);
    llvm::StringRef InText = In.substr(S.InBegin, S.InLength);
    if (S.Verbatim)
      OCE_FUZZ_CHECK(OutText == InText, "a verbatim segment differs");
    OutAt += S.OutLength;
    InAt += S.InLength;
  }
  OCE_FUZZ_CHECK(OutAt == Out.size(), "segments do not cover the output");
  OCE_FUZZ_CHECK(InAt == In.size(), "segments do not cover the input");
  // The line each lowered line is announced at in the emitted C++ (Emitter:
  // the original line of its first byte). A verbatim byte on it comes from
  // that line, or from a later one only as far as replacements before it on
  // the lowered line took up more lines than they give (a declaration
  // written over several lines is lowered to one).
  unsigned Previous = 0, Announced = 0, Collapsed = 0;
  bool AtLineStart = true;
  for (const SourceMap::Segment &S : L.Map.segments()) {
    unsigned SpanLines = newlines(In.substr(S.InBegin, S.InLength));
    if (!S.Verbatim) {
      unsigned OutLines = newlines(Out.substr(S.OutBegin, S.OutLength));
      if (SpanLines > OutLines)
        Collapsed += SpanLines - OutLines;
    }
    for (unsigned O = S.OutBegin; O < S.OutBegin + S.OutLength; ++O) {
      unsigned I = L.Map.toOriginal(O);
      OCE_FUZZ_CHECK(I <= In.size(), "offset " + std::to_string(O) +
                                         " maps past the input's end");
      OCE_FUZZ_CHECK(I >= Previous,
                     "the map goes backwards at offset " + std::to_string(O));
      Previous = I;
      if (AtLineStart) {
        Announced = File.lineOf(I);
        AtLineStart = false;
      }
      if (L.Map.isVerbatim(O)) {
        OCE_FUZZ_CHECK(Out[O] == In[I], "verbatim offset " + std::to_string(O) +
                                            " maps to another byte");
        unsigned Line = File.lineOf(I);
        OCE_FUZZ_CHECK(
            Line >= Announced && Line <= Announced + Collapsed,
            "verbatim offset " + std::to_string(O) + " of line " +
                std::to_string(Line) + " is emitted on a line announced as " +
                std::to_string(Announced) + " (" + std::to_string(Collapsed) +
                " lines taken up by lowered text before it)");
      }
      if (Out[O] == '\n') {
        AtLineStart = true;
        // A line that starts inside a replacement is announced at the
        // replacement's start, which may lie on any of its lines.
        Collapsed = S.Verbatim ? 0 : SpanLines;
      }
    }
  }
  OCE_FUZZ_CHECK(L.Map.toOriginal(Out.size()) <= In.size(),
                 "the end of the output maps past the input's end");
}

/// The tokens of \p File are in order, inside it, and not empty.
inline void checkTokens(const SourceFile &File, llvm::ArrayRef<Token> Tokens) {
  unsigned At = 0;
  for (const Token &T : Tokens) {
    OCE_FUZZ_CHECK(T.Begin >= At && T.Begin < T.End && T.End <= File.size(),
                   "token [" + std::to_string(T.Begin) + ", " +
                       std::to_string(T.End) + ") after offset " +
                       std::to_string(At));
    At = T.End;
  }
}

/// The balance of braces and parentheses of \p Text's code (comments,
/// literals and directives excluded), as the pre-pass's scanner reads it.
struct Balance {
  long Braces = 0, Parens = 0;
  bool operator==(const Balance &O) const {
    return Braces == O.Braces && Parens == O.Parens;
  }
};

inline Balance balanceOf(const SourceFile &File, llvm::ArrayRef<Token> Tokens) {
  Balance B;
  llvm::StringRef Text = File.text();
  for (const Token &T : Tokens) {
    if (T.Kind != TokenKind::Punctuator || T.InDirective)
      continue;
    switch (Text[T.Begin]) {
    case '{':
      ++B.Braces;
      break;
    case '}':
      --B.Braces;
      break;
    case '(':
      ++B.Parens;
      break;
    case ')':
      --B.Parens;
      break;
    default:
      break;
    }
  }
  return B;
}

} // namespace ocepp::fuzz

#endif // OCEPP_TEST_FUZZ_FUZZSUPPORT_H
