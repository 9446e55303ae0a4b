//===- Scopes.h - What each brace of the pre-pass's tokens opens -*- C++
//-*-===//
//
// Extension syntax is allowed in some scopes only (a dimension declaration in
// a class body). The pre-pass has tokens, not a parse, so it classifies each
// '{' from the tokens before it: a class head (class-key, name, bases), a
// namespace or linkage block, or anything else (function bodies, lambdas,
// initializers, enum bodies, blocks).
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_SCOPES_H
#define OCEPP_PREPASS_SCOPES_H

#include "ocepp/Prepass/Token.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"

#include <string>

namespace ocepp {

enum class ScopeKind { File, Namespace, Class, Other };

struct Scope {
  ScopeKind Kind = ScopeKind::File;
  unsigned OpenToken = ~0u;   ///< index of its '{' (none for the file)
  std::string ClassName;      ///< for classes: the name, or "" if anonymous
  bool DefaultPublic = false; ///< struct or union (class members are private)
};

/// Classifies the '{' at \p Index of \p Tokens.
Scope classifyBrace(llvm::StringRef Text, llvm::ArrayRef<Token> Tokens,
                    unsigned Index);

/// True for the tokens the pre-pass's syntax ignores: comments and
/// preprocessor directives.
inline bool isTrivia(const Token &T) { return T.isComment() || T.InDirective; }

} // namespace ocepp

#endif // OCEPP_PREPASS_SCOPES_H
