//===- Token.h - Tokens of the dialect pre-pass -----------------*- C++ -*-===//
#ifndef OCEPP_PREPASS_TOKEN_H
#define OCEPP_PREPASS_TOKEN_H

#include "llvm/ADT/StringRef.h"

namespace ocepp {

enum class TokenKind {
  Identifier,   ///< also keywords; UTF-8 letters allowed
  Number,       ///< a pp-number, digit separators included (1'000)
  Punctuator,   ///< one character of punctuation: { } ( ) ; : , # ...
  String,       ///< "..." with any encoding prefix and ud-suffix
  RawString,    ///< R"delim(...)delim"
  Char,         ///< '...'
  LineComment,  ///< // ... (continued by a trailing backslash)
  BlockComment, ///< /* ... */
  Unknown,      ///< a byte no other kind covers (e.g. a stray backslash)
};

/// One token of the original text. Whitespace is not a token.
struct Token {
  TokenKind Kind;
  unsigned Begin; ///< offset of the first byte
  unsigned End;   ///< offset one past the last byte
  /// Depth of braces '{' '}' in code before this token (directives excluded).
  unsigned BraceDepth;
  /// True inside a preprocessor directive (from '#' to the end of its line).
  bool InDirective;
  /// For String and Char: no closing quote before the end of the line.
  bool Unterminated;

  unsigned length() const { return End - Begin; }
  bool isComment() const {
    return Kind == TokenKind::LineComment || Kind == TokenKind::BlockComment;
  }
  bool isPunct(llvm::StringRef Text, char C) const {
    return Kind == TokenKind::Punctuator && Text[Begin] == C;
  }
  llvm::StringRef spelling(llvm::StringRef Text) const {
    return Text.slice(Begin, End);
  }
};

} // namespace ocepp

#endif // OCEPP_PREPASS_TOKEN_H
