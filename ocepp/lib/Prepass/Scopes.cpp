//===- Scopes.cpp - What each brace of the pre-pass's tokens opens --------===//

#include "ocepp/Prepass/Scopes.h"

#include <vector>

namespace ocepp {

namespace {

bool isIdent(const Token &T, llvm::StringRef Text, llvm::StringRef Word) {
  return T.Kind == TokenKind::Identifier && T.spelling(Text) == Word;
}

bool isClassKey(const Token &T, llvm::StringRef Text) {
  return isIdent(T, Text, "class") || isIdent(T, Text, "struct") ||
         isIdent(T, Text, "union");
}

/// The significant tokens of the declaration head before the '{' at Index:
/// back to the previous ';', '{' or '}' outside parentheses and brackets.
std::vector<unsigned> headTokens(llvm::StringRef Text,
                                 llvm::ArrayRef<Token> Tokens, unsigned Index) {
  std::vector<unsigned> Head;
  int Nesting = 0; // () and [] groups, walked backwards
  for (unsigned I = Index; I-- > 0;) {
    const Token &T = Tokens[I];
    if (isTrivia(T))
      continue;
    if (T.Kind == TokenKind::Punctuator) {
      char C = Text[T.Begin];
      if (C == ')' || C == ']')
        ++Nesting;
      else if ((C == '(' || C == '[') && Nesting > 0)
        --Nesting;
      else if (Nesting == 0 && (C == ';' || C == '{' || C == '}'))
        break;
    }
    Head.push_back(I);
  }
  return {Head.rbegin(), Head.rend()};
}

/// After the class-key: name (qualified, template-id), 'final', attributes,
/// then the '{' or a base clause. Anything else (two names in a row, '=',
/// a call) means the class-key began a declaration, not a definition.
bool isClassHeadTail(llvm::StringRef Text, llvm::ArrayRef<Token> Tokens,
                     llvm::ArrayRef<unsigned> Tail, std::string &Name) {
  bool LastWasName = false;
  int Angles = 0, Nesting = 0;
  for (size_t K = 0; K < Tail.size(); ++K) {
    const Token &T = Tokens[Tail[K]];
    llvm::StringRef S = T.spelling(Text);
    if (Nesting > 0 || Angles > 0) {
      if (S == "(" || S == "[")
        ++Nesting;
      else if (S == ")" || S == "]")
        --Nesting;
      else if (S == "<" && Nesting == 0)
        ++Angles;
      else if (S == ">" && Nesting == 0)
        --Angles;
      continue;
    }
    if (S == ":") {
      bool Scope =
          (K + 1 < Tail.size() && Tokens[Tail[K + 1]].spelling(Text) == ":" &&
           Tokens[Tail[K + 1]].Begin == T.End) ||
          (K > 0 && Tokens[Tail[K - 1]].spelling(Text) == ":" &&
           Tokens[Tail[K - 1]].End == T.Begin);
      if (!Scope)
        return true; // the base clause: anything may follow
      LastWasName = false;
      continue;
    }
    if (T.Kind == TokenKind::Identifier) {
      if (S == "final" || S == "alignas")
        continue;
      // Before the name, a word with a parenthesized group is an attribute
      // or an attribute macro: __attribute__((packed)), __declspec(...),
      // EXPORT(x). After the name it would be a function: "struct S f()".
      if (!LastWasName && K + 1 < Tail.size() &&
          Tokens[Tail[K + 1]].spelling(Text) == "(")
        continue;
      if (LastWasName)
        return false; // "struct S s {...}": a variable
      LastWasName = true;
      Name = S.str();
      continue;
    }
    if (S == "<") {
      ++Angles;
      continue;
    }
    if (S == "[" || S == "(") { // attributes, alignas(...)
      ++Nesting;
      continue;
    }
    return false; // '=', '*', '&', ... : not a class head
  }
  return true;
}

} // namespace

Scope classifyBrace(llvm::StringRef Text, llvm::ArrayRef<Token> Tokens,
                    unsigned Index) {
  Scope S;
  S.Kind = ScopeKind::Other;
  S.OpenToken = Index;
  std::vector<unsigned> Head = headTokens(Text, Tokens, Index);
  if (Head.empty())
    return S;
  // namespace N {, inline namespace N {, namespace {, extern "C" {
  for (unsigned I : Head) {
    if (isIdent(Tokens[I], Text, "inline"))
      continue;
    if (isIdent(Tokens[I], Text, "namespace"))
      S.Kind = ScopeKind::Namespace;
    break;
  }
  if (Head.size() == 2 && isIdent(Tokens[Head[0]], Text, "extern") &&
      Tokens[Head[1]].Kind == TokenKind::String)
    S.Kind = ScopeKind::Namespace;
  if (S.Kind == ScopeKind::Namespace)
    return S;

  // The last class-key outside template parameter lists that is not part of
  // 'enum class' heads a class definition if what follows it fits.
  for (size_t K = Head.size(); K-- > 0;) {
    const Token &T = Tokens[Head[K]];
    if (!isClassKey(T, Text))
      continue;
    if (K > 0) {
      llvm::StringRef Before = Tokens[Head[K - 1]].spelling(Text);
      if (Before == "enum" || Before == "<" || Before == ",")
        continue; // enum class, or template <class T, class U>
    }
    std::string Name;
    if (!isClassHeadTail(Text, Tokens,
                         llvm::ArrayRef<unsigned>(Head).drop_front(K + 1),
                         Name))
      return S;
    S.Kind = ScopeKind::Class;
    S.ClassName = Name;
    S.DefaultPublic = T.spelling(Text) != "class";
    return S;
  }
  return S;
}

} // namespace ocepp
