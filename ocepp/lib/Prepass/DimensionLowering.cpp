//===- DimensionLowering.cpp - 'dimension: MLT-2;' to C++ -----------------===//

#include "ocepp/Prepass/DimensionLowering.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Dimension/Dimension.h"
#include "ocepp/Prepass/Scopes.h"
#include "ocepp/Prepass/SignificantTokens.h"

#include <cctype>
#include <optional>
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

  static bool isQuoted(const Token &T) {
    return T.Kind == TokenKind::String || T.Kind == TokenKind::RawString ||
           T.Kind == TokenKind::Char;
  }

  /// The text from \p Begin to \p End (between the declaration's ':' at
  /// token \p Colon and its end at token \p Semi), with the comments in it
  /// blanked: they separate factors like blanks, at the same offsets.
  std::string specText(unsigned Colon, unsigned Semi, unsigned Begin,
                       unsigned End) const {
    std::string Spec = Text.slice(Begin, End).str();
    for (unsigned K = Colon + 1; K < Semi && K < Tokens.size(); ++K)
      if (Tokens[K].isComment())
        for (unsigned C = Tokens[K].Begin; C < Tokens[K].End; ++C)
          if (Spec[C - Begin] != '\n')
            Spec[C - Begin] = ' ';
    return Spec;
  }

  /// The offset just past the last non-blank character of \p Spec before
  /// \p End (0 if there is none).
  static unsigned trimmedEnd(llvm::StringRef Spec, size_t End) {
    llvm::StringRef Head = Spec.take_front(End).rtrim(" \t\r\n");
    return static_cast<unsigned>(Head.size());
  }

  /// When \p Spec fails to parse (\p P) at a word that begins a line and
  /// cannot be part of a dimension ('double value;', 'void f() {}'), and the
  /// lines before it hold a valid dimension: the ';' was left out, and this
  /// is the offset just past that dimension, where it belongs.
  static std::optional<unsigned> missingSemiAt(llvm::StringRef Spec,
                                               const DimensionParse &P) {
    if (P.Value)
      return std::nullopt;
    size_t Failed = P.ErrorOffset;
    llvm::StringRef Word = Spec.substr(Failed).take_while([](char C) {
      return std::isalnum(static_cast<unsigned char>(C)) || C == '_';
    });
    if (Word.empty() ||
        Word.find_first_not_of("MLTIKNJ0123456789") == llvm::StringRef::npos)
      return std::nullopt; // factors ("L2", "M"): a malformed dimension
    size_t LineStart = Failed;
    while (LineStart > 0 &&
           (Spec[LineStart - 1] == ' ' || Spec[LineStart - 1] == '\t'))
      --LineStart;
    if (LineStart == 0 ||
        (Spec[LineStart - 1] != '\n' && Spec[LineStart - 1] != '\r'))
      return std::nullopt;
    unsigned End = trimmedEnd(Spec, LineStart);
    if (End == 0 || !parseDimension(Spec.take_front(End)).Value)
      return std::nullopt;
    return End;
  }

  /// The last significant token after \p From and before \p Limit that ends
  /// at or before offset \p At.
  unsigned lastTokenBefore(unsigned From, unsigned At, unsigned Limit) const {
    unsigned Last = From;
    for (unsigned K = From; K < Limit && K < Tokens.size(); ++K)
      if (!isTrivia(Tokens[K]) && Tokens[K].End <= At)
        Last = K;
    return Last;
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
          Tokens[Semi].isPunct(Text, '}') || isQuoted(Tokens[Semi]))
        break;
    // A quote cannot be in a dimension, and an unterminated one takes the
    // ';' with it ("L1'0;"): the quote is the error, not a missing ';'.
    if (Semi < Tokens.size() && isQuoted(Tokens[Semi])) {
      DimensionParse Q = parseDimension(
          specText(Colon, Semi, Tokens[Colon].End, Tokens[Semi].Begin + 1));
      Diags.report(DiagID::err_dim_malformed, &File,
                   Tokens[Colon].End + Q.ErrorOffset, {Q.Error});
      return Semi;
    }
    bool HasSemi = Semi < Tokens.size() && Tokens[Semi].isPunct(Text, ';');
    unsigned SpecBegin = Tokens[Colon].End;
    unsigned SpecEnd = Semi < Tokens.size() ? Tokens[Semi].Begin : File.size();
    std::string Spec = specText(Colon, Semi, SpecBegin, SpecEnd);
    DimensionParse P = parseDimension(Spec);
    // A valid dimension followed by a line that does not continue it: the
    // ';' is missing at the end of the dimension ("dimension: L" then the
    // next member).
    if (std::optional<unsigned> End = missingSemiAt(Spec, P)) {
      Diags.report(DiagID::err_dim_missing_semi, &File, SpecBegin + *End);
      return lastTokenBefore(Colon, SpecBegin + *End, Semi);
    }
    if (!HasSemi) {
      unsigned At =
          P.Value ? SpecBegin + trimmedEnd(Spec, Spec.size()) : SpecEnd;
      Diags.report(DiagID::err_dim_missing_semi, &File, At);
      return Semi < Tokens.size() ? Semi - 1 : Semi;
    }
    if (C.S.Kind != ScopeKind::Class) {
      Diags.report(DiagID::err_dim_outside_class, &File, Dim.Begin);
      return Semi;
    }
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
  // '#define dimension ...': the word is the user's macro, not the
  // extension.
  if (SignificantTokens(File, Tokens).definesMacro("dimension"))
    return;
  Lowerer(File, Tokens, Edits, Diags).run();
}

} // namespace ocepp
