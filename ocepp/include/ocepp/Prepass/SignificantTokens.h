//===- SignificantTokens.h - Tokens as a construct's lowering reads them -===//
//
// The extension constructs (eventgraph, constraint, constraints) are read
// from the significant tokens: comments and directives left out. This is
// the view both lowerings share: positions among those tokens, the words
// and punctuation at them, bracket matching, and where a declaration may
// start.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_SIGNIFICANTTOKENS_H
#define OCEPP_PREPASS_SIGNIFICANTTOKENS_H

#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Prepass/Token.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"

#include <string>
#include <utility>
#include <vector>

namespace ocepp {

class Rewriter;
class SourceFile;

/// \p S as the body of a C string literal.
std::string cString(llvm::StringRef S);

class SignificantTokens {
public:
  SignificantTokens(const SourceFile &File, llvm::ArrayRef<Token> Tokens);

  unsigned size() const { return static_cast<unsigned>(Sig.size()); }
  const Token &tok(unsigned P) const { return Tokens[Sig[P]]; }
  llvm::StringRef spell(unsigned P) const {
    return P < Sig.size() ? tok(P).spelling(Text) : llvm::StringRef();
  }
  bool isWord(unsigned P) const {
    return P < Sig.size() && tok(P).Kind == TokenKind::Identifier;
  }
  bool word(unsigned P, llvm::StringRef W) const {
    return isWord(P) && spell(P) == W;
  }
  bool punct(unsigned P, char C) const {
    return P < Sig.size() && tok(P).isPunct(Text, C);
  }
  /// The tokens at P and P + 1 touch ("->", "&&", "<=").
  bool joined(unsigned P) const {
    return P + 1 < Sig.size() && tok(P).End == tok(P + 1).Begin;
  }
  bool punct2(unsigned P, char A, char B) const {
    return punct(P, A) && joined(P) && punct(P + 1, B);
  }
  bool arrow(unsigned P) const { return punct2(P, '-', '>'); }
  /// An '=' on its own (not part of ==, <=, +=, ...).
  bool isAssign(unsigned P) const;
  /// A ':' that is not half of '::'.
  bool isSingleColon(unsigned P) const;
  unsigned begin(unsigned P) const;
  unsigned end(unsigned P) const { return tok(P).End; }
  bool isOpener(unsigned P) const {
    return punct(P, '(') || punct(P, '[') || punct(P, '{');
  }
  bool isCloser(unsigned P) const {
    return punct(P, ')') || punct(P, ']') || punct(P, '}');
  }

  struct Closing {
    unsigned At;     ///< the matching closer, a mismatched one, or Limit
    unsigned Opener; ///< on a mismatch: the opener left open
    bool Ok;
  };
  /// The bracket that closes the opener at \p P, before \p Limit.
  Closing close(unsigned P, unsigned Limit) const;
  /// The first '{', '}' or ';' in [B, E), or E: a parameter list holds
  /// none, so one there means the list's '(' was left open.
  unsigned statementBreak(unsigned B, unsigned E) const;
  /// The '(' at \p LP, closed by \p PC (close(LP, size())), was left open
  /// where a construct's head needs it closed: a '{', '}' or ';' comes
  /// before its closer (or the end), and a body follows the closer or
  /// there is none. Then the closer, if any, is another construct's.
  bool leftOpen(unsigned LP, const Closing &PC) const {
    const unsigned Limit = PC.Ok ? PC.At : size();
    return statementBreak(LP + 1, Limit) != Limit &&
           (!PC.Ok || punct(PC.At + 1, '{'));
  }
  /// The position after \p P's bracket group if it opens one, else P + 1.
  unsigned skip(unsigned P, unsigned Limit) const;
  /// The arguments of a bracket group (Open, Close), split at its commas.
  std::vector<std::pair<unsigned, unsigned>> arguments(unsigned Open,
                                                       unsigned Close) const;
  /// The text of [B, E) as written, comments dropped and blanks as one
  /// space.
  std::string normalized(unsigned B, unsigned E) const;

  /// Nothing before \p P in its scope, or a ';', '{', '}' or an access
  /// specifier's ':'.
  bool startsDeclaration(unsigned P) const;
  /// The first head of an eventgraph or a constraint declaration in
  /// [B, E) ('eventgraph N(...) {' or 'constraint N(...) {' where a
  /// declaration starts, in a file that leaves the word to OCE), or E.
  /// \p What names the construct.
  unsigned constructHead(unsigned B, unsigned E, std::string &What) const;
  /// A file that declares \p W (a type, an alias, a macro, a namespace)
  /// uses the word as C++: the construct it would start is off in it.
  bool declaresWord(llvm::StringRef W) const;
  /// A '#define W' or '#undef W' in the file.
  bool definesMacro(llvm::StringRef W) const;
  /// True when an #include names \p Header or the runtime's oce/oce.h.
  bool includesHeader(llvm::StringRef Header) const;

protected:
  const SourceFile &File;
  llvm::StringRef Text;
  llvm::ArrayRef<Token> Tokens;
  std::vector<unsigned> Sig; ///< the significant tokens' indices
  /// Matched[Q]: the closer close() found for the opener at Q, once found
  /// (NoMatch before). The brackets between are balanced, so a later scan
  /// steps over them at once: without this, a guard in 10,000 nested
  /// parentheses was 10,000 scans of the rest of it (3.3 s of CPU).
  static constexpr unsigned NoMatch = ~0u;
  mutable std::vector<unsigned> Matched;
};

/// What a construct's lowering needs besides the tokens: its reports and
/// its edits. An edit the Rewriter refuses (it would overlap another) is
/// remembered in EditFailed, never silently lost.
class ConstructLowerer : protected SignificantTokens {
protected:
  ConstructLowerer(const SourceFile &File, llvm::ArrayRef<Token> Tokens,
                   Rewriter &Edits, DiagnosticSink &Diags)
      : SignificantTokens(File, Tokens), Edits(Edits), Diags(Diags) {}

  void report(DiagID ID, unsigned Offset, llvm::ArrayRef<std::string> Args);
  void replace(unsigned Begin, unsigned Length, std::string With);
  void insert(unsigned At, std::string With) {
    replace(At, 0, std::move(With));
  }
  /// '#include <Header>' as the file's first line, unless it includes it.
  void includeFirst(llvm::StringRef Header);
  /// A construct's head, "(...)" at \p LP and then "{", cut off by the end
  /// of the file (a half-written file): reported as \p What's with what
  /// is missing (\p Inside names what the parentheses hold), and true.
  /// False when the head is complete or is cut off by something else
  /// (which may be C++: 'constraint make(int);').
  bool reportTruncatedHead(unsigned LP, const std::string &What,
                           llvm::StringRef Inside);

  Rewriter &Edits;
  DiagnosticSink &Diags;
  bool EditFailed = false;
};

} // namespace ocepp

#endif // OCEPP_PREPASS_SIGNIFICANTTOKENS_H
