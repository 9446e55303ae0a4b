//===- Verifier.h - -verify: expected diagnostics in comments ---*- C++ -*-===//
//
// Like Clang's -verify, for every stage of ocepp at once. Comments in the
// .oce state the diagnostics the file must produce:
//
//   int x = ;  // expected-error {{expected expression}}
//   // expected-warning@+1 {{unused variable}}
//   // expected-note@-2 2 {{declared here}}
//   // expected-error@header.h:3 {{...}}
//   // expected-no-diagnostics
//
// A directive matches a diagnostic of the same level on the same line whose
// message contains the text; the optional count says how many must match.
// Every diagnostic must be expected and every expectation seen.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_VERIFY_VERIFIER_H
#define OCEPP_VERIFY_VERIFIER_H

#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Prepass/Token.h"

#include "llvm/ADT/ArrayRef.h"

#include <string>
#include <vector>

namespace ocepp {

class SourceFile;

struct ExpectedDiagnostic {
  Level Severity;
  std::string File; ///< the .oce's name, or the file of an @file:N form
  bool FileIsSuffix = false; ///< match File as a path suffix
  unsigned Line;
  unsigned Count = 1;
  std::string Text;
  unsigned DirectiveOffset; ///< where the directive is written
};

struct VerifyDirectives {
  std::vector<ExpectedDiagnostic> Expected;
  bool NoDiagnostics = false;
  bool Malformed = false;
};

/// Reads the directives from the comments among \p Tokens; reports malformed
/// ones to \p Diags.
VerifyDirectives parseVerifyDirectives(const SourceFile &File,
                                       llvm::ArrayRef<Token> Tokens,
                                       DiagnosticSink &Diags);

/// Compares \p Seen with \p Directives and reports every mismatch to
/// \p Report. Returns true when they agree.
bool verifyDiagnostics(const VerifyDirectives &Directives,
                       llvm::ArrayRef<Diagnostic> Seen, DiagnosticSink &Report);

} // namespace ocepp

#endif // OCEPP_VERIFY_VERIFIER_H
