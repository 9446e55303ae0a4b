//===- Scanner.h - The token-aware scanner of the pre-pass ------*- C++ -*-===//
//
// Stage 1 sees the .oce text before Clang does. To find extension syntax
// safely it must know what is code and what is not: comments, string, raw
// string and character literals, preprocessor directives, and brace depth.
// The scanner splits the text into those tokens; it reports only what makes
// the rest of the text unreadable (an unterminated /* comment or raw string).
// An unterminated "..." or '...' ends at its line, as Clang recovers, and is
// left for Clang to diagnose (it may sit in an #if 0 block, which is valid).
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_SCANNER_H
#define OCEPP_PREPASS_SCANNER_H

#include "ocepp/Prepass/Token.h"

#include <vector>

namespace ocepp {

class DiagnosticSink;
class SourceFile;

/// Splits \p File into tokens; reports fatal lexical errors to \p Diags.
std::vector<Token> scanTokens(const SourceFile &File, DiagnosticSink &Diags);

} // namespace ocepp

#endif // OCEPP_PREPASS_SCANNER_H
