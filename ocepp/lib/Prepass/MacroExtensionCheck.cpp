//===- MacroExtensionCheck.cpp - Extension syntax in macros ---------------===//

#include "ocepp/Prepass/MacroExtensionCheck.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/SignificantTokens.h"

#include <string>
#include <vector>

namespace ocepp {

namespace {

class Checker : SignificantTokens {
public:
  Checker(const SourceFile &File, llvm::ArrayRef<Token> Tokens,
          DiagnosticSink &Diags)
      : SignificantTokens(File, Tokens), Diags(Diags) {}

  void run() {
    for (unsigned I = 0; I < Tokens.size(); ++I)
      if (Tokens[I].InDirective && Tokens[I].isPunct(Text, '#'))
        I = directive(I);
  }

private:
  /// Checks the directive whose '#' is token \p Hash; returns its last
  /// token.
  unsigned directive(unsigned Hash) {
    // The directive's tokens, comments left out: up to the next '#' that
    // starts a line (a directive of its own) or the first token outside.
    std::vector<unsigned> D;
    unsigned I = Hash + 1;
    for (; I < Tokens.size() && Tokens[I].InDirective; ++I) {
      if (Tokens[I].isPunct(Text, '#') && startsLine(Tokens[I].Begin))
        break;
      if (!Tokens[I].isComment())
        D.push_back(I);
    }
    if (D.size() >= 2 && is(D[0], "define") &&
        Tokens[D[1]].Kind == TokenKind::Identifier)
      body(D, Tokens[D[1]].spelling(Text));
    return I - 1;
  }

  /// The macro is expanded somewhere in the code (a macro never used, say
  /// in an '#if 0' region, makes nothing).
  bool used(llvm::StringRef Name) const {
    for (unsigned P = 0; P < size(); ++P)
      if (word(P, Name))
        return true;
    return false;
  }

  bool startsLine(unsigned Offset) const {
    while (Offset > 0 && (Text[Offset - 1] == ' ' || Text[Offset - 1] == '\t'))
      --Offset;
    return Offset == 0 || Text[Offset - 1] == '\n';
  }

  bool is(unsigned T, llvm::StringRef W) const {
    return Tokens[T].Kind == TokenKind::Identifier &&
           Tokens[T].spelling(Text) == W;
  }
  bool punctAt(const std::vector<unsigned> &D, unsigned K, char C) const {
    return K < D.size() && Tokens[D[K]].isPunct(Text, C);
  }
  bool wordAt(const std::vector<unsigned> &D, unsigned K) const {
    return K < D.size() && Tokens[D[K]].Kind == TokenKind::Identifier;
  }
  /// "(...) {" from D[K].
  bool headAt(const std::vector<unsigned> &D, unsigned K) const {
    if (!punctAt(D, K, '('))
      return false;
    int Depth = 0;
    for (; K < D.size(); ++K) {
      Depth += punctAt(D, K, '(') ? 1 : punctAt(D, K, ')') ? -1 : 0;
      if (Depth == 0)
        return punctAt(D, K + 1, '{');
    }
    return false;
  }

  /// The replacement list of a macro named \p Name: D[2...] (after the
  /// parameters of a function-like macro, whose '(' touches the name).
  void body(const std::vector<unsigned> &D, llvm::StringRef Name) {
    unsigned K = 2;
    if (punctAt(D, K, '(') && Tokens[D[K]].Begin == Tokens[D[1]].End)
      while (K < D.size() && !punctAt(D, K++, ')'))
        ;
    const unsigned First = K;
    for (; K < D.size(); ++K) {
      const char *What = nullptr;
      const bool AtStatement = K == First || punctAt(D, K - 1, ';') ||
                               punctAt(D, K - 1, '{') || punctAt(D, K - 1, '}');
      if (is(D[K], "dimension") && AtStatement && punctAt(D, K + 1, ':') &&
          !punctAt(D, K + 2, ':') && !definesMacro("dimension"))
        What = "a dimension declaration";
      else if (is(D[K], "eventgraph") && AtStatement && wordAt(D, K + 1) &&
               headAt(D, K + 2) && !declaresWord("eventgraph"))
        What = "an eventgraph";
      else if (is(D[K], "constraint") && AtStatement && wordAt(D, K + 1) &&
               headAt(D, K + 2) && !declaresWord("constraint"))
        What = "a constraint declaration";
      else if (is(D[K], "constraints") && AtStatement && headAt(D, K + 1) &&
               !declaresWord("constraints"))
        What = "a constraints block";
      if (What && used(Name)) {
        Diags.report(DiagID::err_extension_in_macro, &File, Tokens[D[K]].Begin,
                     {std::string(What), Name.str()});
        return; // one report per macro
      }
    }
  }

  DiagnosticSink &Diags;
};

} // namespace

void MacroExtensionCheck::lower(const SourceFile &File,
                                llvm::ArrayRef<Token> Tokens, Rewriter &,
                                DiagnosticSink &Diags) {
  Checker(File, Tokens, Diags).run();
}

} // namespace ocepp
