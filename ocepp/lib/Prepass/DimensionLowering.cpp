//===- DimensionLowering.cpp - 'dimension: MLT-2;' to C++ -----------------===//

#include "ocepp/Prepass/DimensionLowering.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Dimension/Dimension.h"
#include "ocepp/Prepass/Scopes.h"

#include <vector>

namespace ocepp {

namespace {

struct ClassState {
  Scope S;
  llvm::StringRef Access;     ///< "public", "protected" or "private"
  unsigned DimensionAt = ~0u; ///< offset of its dimension declaration
};

class Lowerer {
public:
  Lowerer(const SourceFile &File, llvm::ArrayRef<Token> Tokens, Rewriter &Edits,
          DiagnosticSink &Diags)
      : File(File), Text(File.text()), Tokens(Tokens), Edits(Edits),
        Diags(Diags) {}

  void run() {
    Stack.push_back({});
    for (unsigned I = 0; I < Tokens.size(); ++I) {
      const Token &T = Tokens[I];
      if (isTrivia(T))
        continue;
      if (T.isPunct(Text, '{')) {
        ClassState C;
        C.S = classifyBrace(Text, Tokens, I);
        C.Access = C.S.DefaultPublic ? "public" : "private";
        Stack.push_back(C);
        continue;
      }
      if (T.isPunct(Text, '}')) {
        if (Stack.size() > 1)
          Stack.pop_back();
        continue;
      }
      if (T.Kind != TokenKind::Identifier)
        continue;
      llvm::StringRef Word = T.spelling(Text);
      if (Stack.back().S.Kind == ScopeKind::Class &&
          (Word == "public" || Word == "protected" || Word == "private") &&
          isSingleColon(next(I))) {
        Stack.back().Access = Word;
        continue;
      }
      if (Word == "dimension")
        I = lowerDeclaration(I);
    }
    if (Lowered) {
      // Before everything (after a byte-order mark): no header needed.
      Edits.insert(File.hasByteOrderMark() ? 3 : 0,
                   "namespace oce { template <int, int, int, int, int, int, "
                   "int> struct Dimension; }\n");
    }
  }

private:
  /// The index of the next significant token after \p I, or Tokens.size().
  unsigned next(unsigned I) const {
    for (++I; I < Tokens.size(); ++I)
      if (!isTrivia(Tokens[I]))
        return I;
    return static_cast<unsigned>(Tokens.size());
  }

  /// A ':' that is not half of '::'.
  bool isSingleColon(unsigned I) const {
    if (I >= Tokens.size() || !Tokens[I].isPunct(Text, ':'))
      return false;
    unsigned N = I + 1;
    if (N < Tokens.size() && Tokens[N].isPunct(Text, ':') &&
        Tokens[N].Begin == Tokens[I].End)
      return false;
    return I == 0 || !Tokens[I - 1].isPunct(Text, ':') ||
           Tokens[I - 1].End != Tokens[I].Begin;
  }

  /// True when the token at \p I starts a member declaration (or a
  /// statement): nothing significant before it in its scope, or a ';', '{',
  /// '}' or an access specifier's ':'.
  bool startsDeclaration(unsigned I) const {
    for (unsigned P = I; P-- > 0;) {
      const Token &T = Tokens[P];
      if (isTrivia(T))
        continue;
      if (T.isPunct(Text, ';') || T.isPunct(Text, '{') || T.isPunct(Text, '}'))
        return true;
      if (T.isPunct(Text, ':') && isSingleColon(P)) {
        for (unsigned Q = P; Q-- > 0;) {
          if (isTrivia(Tokens[Q]))
            continue;
          llvm::StringRef W = Tokens[Q].spelling(Text);
          return W == "public" || W == "protected" || W == "private";
        }
      }
      return false;
    }
    return true;
  }

  /// Lowers the declaration whose 'dimension' is at \p I (if it is one);
  /// returns the index of the last token it used.
  unsigned lowerDeclaration(unsigned I) {
    unsigned Colon = next(I);
    if (!isSingleColon(Colon) || !startsDeclaration(I))
      return I; // a name, a bit-field, a '?:' operand: plain C++
    ClassState &C = Stack.back();
    if (C.S.Kind == ScopeKind::Other)
      return I; // a label in a function body
    const Token &Dim = Tokens[I];
    // The declaration ends at the next ';' of the same scope.
    unsigned Semi = Colon;
    for (Semi = next(Colon); Semi < Tokens.size(); Semi = next(Semi))
      if (Tokens[Semi].isPunct(Text, ';') || Tokens[Semi].isPunct(Text, '{') ||
          Tokens[Semi].isPunct(Text, '}'))
        break;
    if (Semi >= Tokens.size() || !Tokens[Semi].isPunct(Text, ';')) {
      unsigned At = Semi < Tokens.size() ? Tokens[Semi].Begin : File.size();
      Diags.report(DiagID::err_dim_missing_semi, &File, At);
      return Semi < Tokens.size() ? Semi - 1 : Semi;
    }
    if (C.S.Kind != ScopeKind::Class) {
      Diags.report(DiagID::err_dim_outside_class, &File, Dim.Begin);
      return Semi;
    }
    unsigned SpecBegin = Tokens[Colon].End;
    DimensionParse P =
        parseDimension(Text.slice(SpecBegin, Tokens[Semi].Begin));
    if (!P.Value) {
      Diags.report(DiagID::err_dim_malformed, &File, SpecBegin + P.ErrorOffset,
                   {P.Error});
      return Semi;
    }
    if (C.DimensionAt != ~0u) {
      std::string Name = C.S.ClassName.empty() ? "(anonymous)" : C.S.ClassName;
      Diags.report(DiagID::err_dim_duplicate, &File, Dim.Begin, {Name});
      Diags.report(DiagID::note_dim_previous, &File, C.DimensionAt);
      return Semi;
    }
    C.DimensionAt = Dim.Begin;
    std::string Lowering;
    if (C.Access != "public")
      Lowering += "public: ";
    Lowering += "using ";
    Lowering += DimensionAliasName;
    Lowering += " = ::oce::";
    Lowering += DimensionTemplateName;
    Lowering += "<";
    auto Powers = P.Value->integerPowers();
    for (unsigned K = 0; K < Powers.size(); ++K)
      Lowering += (K ? ", " : "") + std::to_string(Powers[K]);
    Lowering += ">;";
    if (C.Access != "public")
      Lowering += " " + C.Access.str() + ":";
    Edits.replace(Dim.Begin, Tokens[Semi].End - Dim.Begin, Lowering);
    Lowered = true;
    return Semi;
  }

  const SourceFile &File;
  llvm::StringRef Text;
  llvm::ArrayRef<Token> Tokens;
  Rewriter &Edits;
  DiagnosticSink &Diags;
  std::vector<ClassState> Stack;
  bool Lowered = false;
};

} // namespace

void DimensionLowering::lower(const SourceFile &File,
                              llvm::ArrayRef<Token> Tokens, Rewriter &Edits,
                              DiagnosticSink &Diags) {
  Lowerer(File, Tokens, Edits, Diags).run();
}

} // namespace ocepp
