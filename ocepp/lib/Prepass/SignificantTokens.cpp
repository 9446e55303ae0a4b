//===- SignificantTokens.cpp - Tokens as a construct's lowering reads them ===//

#include "ocepp/Prepass/SignificantTokens.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Rewriter.h"
#include "ocepp/Prepass/Scopes.h"

namespace ocepp {

/// \p S as the body of a C string literal.
std::string cString(llvm::StringRef S) {
  std::string Out;
  for (char C : S) {
    unsigned char U = static_cast<unsigned char>(C);
    if (C == '\\' || C == '"') {
      Out.push_back('\\');
      Out.push_back(C);
    } else if (C == '\n') {
      Out += "\\n";
    } else if (U < 0x20 || U == 0x7f) {
      const char Oct[] = {'\\', static_cast<char>('0' + (U >> 6)),
                          static_cast<char>('0' + ((U >> 3) & 7)),
                          static_cast<char>('0' + (U & 7)), 0};
      Out += Oct;
    } else {
      Out.push_back(C);
    }
  }
  return Out;
}

SignificantTokens::SignificantTokens(const SourceFile &File,
                                     llvm::ArrayRef<Token> Tokens)
    : File(File), Text(File.text()), Tokens(Tokens) {
  for (unsigned I = 0; I < Tokens.size(); ++I)
    if (!isTrivia(Tokens[I]))
      Sig.push_back(I);
  Matched.assign(Sig.size(), NoMatch);
}

bool SignificantTokens::isAssign(unsigned P) const {
  if (!punct(P, '='))
    return false;
  if (joined(P) && punct(P + 1, '='))
    return false;
  if (P > 0 && joined(P - 1) && tok(P - 1).Kind == TokenKind::Punctuator &&
      llvm::StringRef("=<>!+-*/%&|^").contains(Text[tok(P - 1).Begin]))
    return false;
  return true;
}

bool SignificantTokens::isSingleColon(unsigned P) const {
  return punct(P, ':') && !(joined(P) && punct(P + 1, ':')) &&
         !(P > 0 && joined(P - 1) && punct(P - 1, ':'));
}

unsigned SignificantTokens::begin(unsigned P) const {
  return P < Sig.size() ? tok(P).Begin : File.size();
}

SignificantTokens::Closing SignificantTokens::close(unsigned P,
                                                    unsigned Limit) const {
  if (P < Matched.size() && Matched[P] < Limit)
    return {Matched[P], P, true};
  std::vector<unsigned> Stack{P};
  for (unsigned Q = P + 1; Q < Limit; ++Q) {
    if (tok(Q).Kind != TokenKind::Punctuator)
      continue;
    char C = Text[tok(Q).Begin];
    if (C == '(' || C == '[' || C == '{') {
      if (Matched[Q] < Limit)
        Q = Matched[Q]; // balanced up to its closer: as if pushed and popped
      else
        Stack.push_back(Q);
      continue;
    }
    if (C != ')' && C != ']' && C != '}')
      continue;
    char Want = C == ')' ? '(' : C == ']' ? '[' : '{';
    if (Text[tok(Stack.back()).Begin] != Want)
      return {Q, Stack.back(), false};
    Matched[Stack.back()] = Q;
    Stack.pop_back();
    if (Stack.empty())
      return {Q, P, true};
  }
  return {Limit, Stack.back(), false};
}

unsigned SignificantTokens::skip(unsigned P, unsigned Limit) const {
  if (!isOpener(P))
    return P + 1;
  Closing C = close(P, Limit);
  return C.Ok ? C.At + 1 : Limit;
}

std::vector<std::pair<unsigned, unsigned>>
SignificantTokens::arguments(unsigned Open, unsigned Close) const {
  std::vector<std::pair<unsigned, unsigned>> Args;
  unsigned Start = Open + 1;
  for (unsigned Q = Open + 1; Q < Close;) {
    if (punct(Q, ',')) {
      Args.push_back({Start, Q});
      Start = ++Q;
      continue;
    }
    Q = skip(Q, Close);
  }
  if (Start < Close || !Args.empty())
    Args.push_back({Start, Close});
  return Args;
}

std::string SignificantTokens::normalized(unsigned B, unsigned E) const {
  std::string S;
  for (unsigned P = B; P < E; ++P) {
    if (P > B && tok(P - 1).End != tok(P).Begin)
      S += ' ';
    S += spell(P).str();
  }
  for (char &C : S)
    if (C == '\n' || C == '\r' || C == '\t')
      C = ' ';
  return S;
}

bool SignificantTokens::startsDeclaration(unsigned P) const {
  if (P == 0)
    return true;
  unsigned B = P - 1;
  if (punct(B, ';') || punct(B, '{') || punct(B, '}'))
    return true;
  if (isSingleColon(B) && B > 0) {
    llvm::StringRef W = spell(B - 1);
    return W == "public" || W == "protected" || W == "private";
  }
  return false;
}

unsigned SignificantTokens::constructHead(unsigned B, unsigned E,
                                          std::string &What) const {
  for (unsigned P = B; P + 3 < E; ++P) {
    const bool Graph = word(P, "eventgraph");
    if ((!Graph && !word(P, "constraint")) || !startsDeclaration(P) ||
        !isWord(P + 1) || !punct(P + 2, '('))
      continue;
    Closing C = close(P + 2, E);
    if (!C.Ok || !punct(C.At + 1, '{') ||
        declaresWord(Graph ? "eventgraph" : "constraint"))
      continue;
    What = (Graph ? "eventgraph '" : "constraint '") + spell(P + 1).str() + "'";
    return P;
  }
  return E;
}

unsigned SignificantTokens::statementBreak(unsigned B, unsigned E) const {
  for (unsigned P = B; P < E; ++P)
    if (punct(P, '{') || punct(P, '}') || punct(P, ';'))
      return P;
  return E;
}

bool SignificantTokens::definesMacro(llvm::StringRef W) const {
  for (unsigned I = 0; I < Tokens.size(); ++I) {
    const Token &T = Tokens[I];
    if (T.Kind != TokenKind::Identifier || T.spelling(Text) != W ||
        !T.InDirective)
      continue;
    for (unsigned K = I; K-- > 0;) {
      if (Tokens[K].isComment())
        continue;
      llvm::StringRef W = Tokens[K].spelling(Text);
      if (Tokens[K].InDirective && (W == "define" || W == "undef"))
        return true;
      break;
    }
  }
  return false;
}

bool SignificantTokens::declaresWord(llvm::StringRef W) const {
  if (definesMacro(W))
    return true;
  for (unsigned P = 0; P < Sig.size(); ++P) {
    if (!word(P, W))
      continue;
    llvm::StringRef Before = P > 0 ? spell(P - 1) : "";
    if (P > 0 && isWord(P - 1) &&
        (Before == "class" || Before == "struct" || Before == "union" ||
         Before == "enum" || Before == "namespace" || Before == "typename"))
      return true;
    if (Before == "using" && isAssign(P + 1))
      return true;
    if (punct(P + 1, ';') || punct(P + 1, ',')) {
      for (unsigned Q = P; Q-- > 0;) {
        if (punct(Q, ';') || punct(Q, '{') || punct(Q, '}'))
          break;
        if (word(Q, "typedef"))
          return true;
      }
    }
  }
  return false;
}

bool SignificantTokens::includesHeader(llvm::StringRef Header) const {
  for (unsigned I = 0; I < Tokens.size(); ++I) {
    const Token &T = Tokens[I];
    if (!T.InDirective || T.Kind != TokenKind::Identifier ||
        T.spelling(Text) != "include")
      continue;
    llvm::StringRef Rest = Text.substr(T.End);
    Rest = Rest.take_until([](char C) { return C == '\n'; });
    if (Rest.contains(Header) || Rest.contains("oce/oce.h"))
      return true;
  }
  return false;
}

void ConstructLowerer::report(DiagID ID, unsigned Offset,
                              llvm::ArrayRef<std::string> Args) {
  Diags.report(ID, &File, Offset, Args);
}

bool ConstructLowerer::reportTruncatedHead(unsigned LP, const std::string &What,
                                           llvm::StringRef Inside) {
  if (LP >= size()) {
    report(DiagID::err_construct_truncated, end(LP - 1),
           {What, "'(' and " + Inside.str()});
    return true;
  }
  if (!punct(LP, '('))
    return false;
  Closing PC = close(LP, size());
  if (!PC.Ok) {
    // Cut off only if nothing but the parameters follows the '(': a body
    // or a statement after it means the '(' was left open.
    if (PC.At != size() || statementBreak(LP + 1, size()) != size())
      return false;
    report(DiagID::err_construct_truncated, static_cast<unsigned>(File.size()),
           {What, "')' to end " + Inside.str()});
    report(DiagID::note_construct_opened, begin(LP), {"("});
    return true;
  }
  if (PC.At + 1 < size())
    return false;
  report(DiagID::err_construct_truncated, end(PC.At),
         {What, std::string("'{' and its body")});
  return true;
}

void ConstructLowerer::replace(unsigned Begin, unsigned Length,
                               std::string With) {
  if (!Edits.replace(Begin, Length, std::move(With)))
    EditFailed = true;
}

void ConstructLowerer::includeFirst(llvm::StringRef Header) {
  if (!includesHeader(Header))
    Edits.insert(File.hasByteOrderMark() ? 3 : 0,
                 "#include <" + Header.str() + ">\n");
}

} // namespace ocepp
