//===- Scanner.cpp - The token-aware scanner of the pre-pass --------------===//

#include "ocepp/Prepass/Scanner.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"

#include "llvm/ADT/StringSwitch.h"

namespace ocepp {

namespace {

bool isIdentStart(char C) {
  unsigned char U = static_cast<unsigned char>(C);
  return (C >= 'a' && C <= 'z') || (C >= 'A' && C <= 'Z') || C == '_' ||
         C == '$' || U >= 0x80;
}
bool isDigit(char C) { return C >= '0' && C <= '9'; }
bool isIdentBody(char C) { return isIdentStart(C) || isDigit(C); }
bool isHorizontalSpace(char C) {
  return C == ' ' || C == '\t' || C == '\r' || C == '\f' || C == '\v';
}

enum class Prefix { None, Plain, Raw };

Prefix literalPrefix(llvm::StringRef Ident) {
  return llvm::StringSwitch<Prefix>(Ident)
      .Cases("u8", "u", "U", "L", Prefix::Plain)
      .Cases("R", "u8R", "uR", "UR", "LR", Prefix::Raw)
      .Default(Prefix::None);
}

class Scanner {
public:
  Scanner(const SourceFile &File, DiagnosticSink &Diags)
      : File(File), Diags(Diags), T(File.text()) {}

  std::vector<Token> run() {
    // C++ averages a token per 4-6 bytes: one allocation for most files.
    Tokens.reserve(T.size() / 4 + 16);
    while (Pos < T.size())
      step();
    return std::move(Tokens);
  }

private:
  char at(size_t I) const { return I < T.size() ? T[I] : '\0'; }

  /// Length of a backslash-newline splice at \p I, or 0.
  size_t spliceAt(size_t I) const {
    if (at(I) != '\\')
      return 0;
    if (at(I + 1) == '\n')
      return 2;
    if (at(I + 1) == '\r' && at(I + 2) == '\n')
      return 3;
    return 0;
  }

  void push(TokenKind K, size_t Begin, size_t End, bool Unterminated = false) {
    Tokens.push_back({K, static_cast<unsigned>(Begin),
                      static_cast<unsigned>(End), Depth, InDirective,
                      Unterminated});
  }

  void step() {
    char C = T[Pos];
    if (C == '\n') {
      InDirective = false;
      AtLineStart = true;
      ++Pos;
      return;
    }
    if (isHorizontalSpace(C)) {
      ++Pos;
      return;
    }
    if (size_t N = spliceAt(Pos)) {
      Pos += N; // the logical line goes on
      return;
    }
    bool LineStart = AtLineStart;
    AtLineStart = false;
    char Next = at(Pos + 1);
    if (C == '/' && Next == '/')
      return lexLineComment();
    if (C == '/' && Next == '*') {
      lexBlockComment();
      AtLineStart = LineStart; // a comment is whitespace
      return;
    }
    if (C == '#' && LineStart && !InDirective) {
      InDirective = true;
      push(TokenKind::Punctuator, Pos, Pos + 1);
      ++Pos;
      return;
    }
    if (isIdentStart(C))
      return lexIdentifierOrLiteral();
    if (isDigit(C) || (C == '.' && isDigit(Next)))
      return lexNumber();
    if (C == '"')
      return lexQuoted(Pos, Pos, '"', TokenKind::String);
    if (C == '\'')
      return lexQuoted(Pos, Pos, '\'', TokenKind::Char);
    if (C == '\\' || C == '@' || C == '`' ||
        static_cast<unsigned char>(C) < 0x20) {
      push(TokenKind::Unknown, Pos, Pos + 1);
      ++Pos;
      return;
    }
    push(TokenKind::Punctuator, Pos, Pos + 1);
    if (!InDirective) {
      if (C == '{')
        ++Depth;
      else if (C == '}' && Depth > 0)
        --Depth;
    }
    ++Pos;
  }

  void lexLineComment() {
    size_t Begin = Pos, I = Pos + 2;
    while (I < T.size()) {
      if (T[I] == '\n') {
        size_t Back = I;
        if (Back > Begin && T[Back - 1] == '\r')
          --Back;
        if (Back > Begin && T[Back - 1] == '\\') {
          ++I; // a spliced line comment continues on the next line
          continue;
        }
        break;
      }
      ++I;
    }
    push(TokenKind::LineComment, Begin, I);
    Pos = I;
  }

  void lexBlockComment() {
    size_t Begin = Pos;
    size_t Close = T.find("*/", Pos + 2);
    if (Close == llvm::StringRef::npos) {
      Diags.report(DiagID::err_unterminated_block_comment, &File,
                   static_cast<unsigned>(Begin));
      push(TokenKind::BlockComment, Begin, T.size());
      Pos = T.size();
      return;
    }
    push(TokenKind::BlockComment, Begin, Close + 2);
    Pos = Close + 2;
  }

  void lexIdentifierOrLiteral() {
    size_t Begin = Pos, I = Pos;
    while (I < T.size() && isIdentBody(T[I]))
      ++I;
    Prefix P = literalPrefix(T.slice(Begin, I));
    if (P == Prefix::Raw && at(I) == '"' && lexRawString(Begin, I))
      return;
    if (P != Prefix::None && at(I) == '"')
      return lexQuoted(Begin, I, '"', TokenKind::String);
    if (P == Prefix::Plain && at(I) == '\'')
      return lexQuoted(Begin, I, '\'', TokenKind::Char);
    push(TokenKind::Identifier, Begin, I);
    Pos = I;
  }

  void lexNumber() {
    size_t Begin = Pos, I = Pos + 1;
    while (I < T.size()) {
      char C = T[I];
      if ((C == 'e' || C == 'E' || C == 'p' || C == 'P') &&
          (at(I + 1) == '+' || at(I + 1) == '-')) {
        I += 2;
      } else if (C == '\'' && isIdentBody(at(I + 1))) {
        I += 2; // digit separator: 1'000'000
      } else if (isIdentBody(C) || C == '.') {
        ++I;
      } else {
        break;
      }
    }
    push(TokenKind::Number, Begin, I);
    Pos = I;
  }

  /// A literal delimited by \p Quote whose opening quote is at \p QuotePos.
  void lexQuoted(size_t Begin, size_t QuotePos, char Quote, TokenKind K) {
    size_t I = QuotePos + 1;
    bool Unterminated = true;
    while (I < T.size()) {
      char C = T[I];
      if (C == '\\') {
        I += spliceAt(I) ? spliceAt(I) : 2;
        continue;
      }
      if (C == '\n')
        break;
      ++I;
      if (C == Quote) {
        Unterminated = false;
        break;
      }
    }
    if (I > T.size())
      I = T.size();
    if (Unterminated && I > Begin && T[I - 1] == '\r')
      --I;
    if (!Unterminated)
      I = skipUdSuffix(I);
    push(K, Begin, I, Unterminated);
    Pos = I;
  }

  size_t skipUdSuffix(size_t I) const {
    if (I < T.size() && isIdentStart(T[I]))
      while (I < T.size() && isIdentBody(T[I]))
        ++I;
    return I;
  }

  /// R"delim( ... )delim". Returns false when the delimiter is not valid,
  /// so that the text is scanned as an ordinary string (Clang diagnoses it).
  bool lexRawString(size_t Begin, size_t QuotePos) {
    size_t I = QuotePos + 1;
    while (I < T.size() && I - QuotePos - 1 <= 16) {
      char C = T[I];
      if (C == '(')
        break;
      if (C == ' ' || C == ')' || C == '\\' || C == '\t' || C == '\v' ||
          C == '\f' || C == '\n' || C == '\r')
        return false;
      ++I;
    }
    if (at(I) != '(' || I - QuotePos - 1 > 16)
      return false;
    std::string Delim = T.slice(QuotePos + 1, I).str();
    std::string Closing = ")" + Delim + "\"";
    size_t Close = T.find(Closing, I + 1);
    if (Close == llvm::StringRef::npos) {
      Diags.report(DiagID::err_unterminated_raw_string, &File,
                   static_cast<unsigned>(Begin), {Delim});
      push(TokenKind::RawString, Begin, T.size(), true);
      Pos = T.size();
      return true;
    }
    size_t End = skipUdSuffix(Close + Closing.size());
    push(TokenKind::RawString, Begin, End);
    Pos = End;
    return true;
  }

  const SourceFile &File;
  DiagnosticSink &Diags;
  llvm::StringRef T;
  size_t Pos = 0;
  unsigned Depth = 0;
  bool InDirective = false;
  bool AtLineStart = true;
  std::vector<Token> Tokens;
};

} // namespace

std::vector<Token> scanTokens(const SourceFile &File, DiagnosticSink &Diags) {
  return Scanner(File, Diags).run();
}

} // namespace ocepp
