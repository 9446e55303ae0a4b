//===- ScannerTest.cpp - The pre-pass's token-aware scanner ---------------===//

#include "ocepp/Prepass/Scanner.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"

#include <gtest/gtest.h>

using namespace ocepp;

namespace {

struct Scanned {
  std::vector<Token> Tokens;
  std::string Text;
  std::string Errors;
  std::string spelling(size_t I) const {
    return Tokens[I].spelling(Text).str();
  }
};

Scanned scan(const std::string &Text) {
  Scanned S;
  S.Text = Text;
  llvm::raw_string_ostream OS(S.Errors);
  DiagnosticSink Diags(OS);
  SourceFile F("t.oce", Text);
  S.Tokens = scanTokens(F, Diags);
  OS.flush();
  return S;
}

std::vector<TokenKind> kinds(const Scanned &S) {
  std::vector<TokenKind> K;
  for (const Token &T : S.Tokens)
    K.push_back(T.Kind);
  return K;
}

TEST(Scanner, SplitsCodeIntoTokens) {
  Scanned S = scan("int x = 42;");
  ASSERT_EQ(S.Tokens.size(), 5u);
  EXPECT_EQ(S.spelling(0), "int");
  EXPECT_EQ(S.spelling(1), "x");
  EXPECT_EQ(S.spelling(3), "42");
  EXPECT_EQ(S.Tokens[3].Kind, TokenKind::Number);
  EXPECT_TRUE(S.Errors.empty());
}

TEST(Scanner, CommentsHideBracesAndQuotes) {
  Scanned S = scan("a // { \"x\n/* } ' */ b");
  EXPECT_EQ(kinds(S), (std::vector<TokenKind>{
                          TokenKind::Identifier, TokenKind::LineComment,
                          TokenKind::BlockComment, TokenKind::Identifier}));
  EXPECT_EQ(S.Tokens[3].BraceDepth, 0u);
}

TEST(Scanner, LineCommentContinuesAfterBackslashNewline) {
  Scanned S = scan("// one \\\n two\nx");
  ASSERT_EQ(S.Tokens.size(), 2u);
  EXPECT_EQ(S.spelling(0), "// one \\\n two");
  EXPECT_EQ(S.spelling(1), "x");
}

TEST(Scanner, StringsWithEscapesPrefixesAndSuffixes) {
  Scanned S = scan(R"(u8"a\"{" L'x' "s"_sv '\'')");
  ASSERT_EQ(S.Tokens.size(), 4u);
  EXPECT_EQ(S.Tokens[0].Kind, TokenKind::String);
  EXPECT_EQ(S.spelling(0), R"(u8"a\"{")");
  EXPECT_EQ(S.Tokens[1].Kind, TokenKind::Char);
  EXPECT_EQ(S.spelling(2), "\"s\"_sv");
  EXPECT_EQ(S.spelling(3), R"('\'')");
  EXPECT_EQ(S.Tokens[3].BraceDepth, 0u);
}

TEST(Scanner, RawStringsKeepEverythingUpToTheirDelimiter) {
  Scanned S = scan("R\"xy(a)\" }{ )\"\n)xy\" q");
  ASSERT_EQ(S.Tokens.size(), 2u);
  EXPECT_EQ(S.Tokens[0].Kind, TokenKind::RawString);
  EXPECT_EQ(S.spelling(0), "R\"xy(a)\" }{ )\"\n)xy\"");
  EXPECT_EQ(S.Tokens[1].BraceDepth, 0u);
}

TEST(Scanner, DigitSeparatorsAreNotCharacterLiterals) {
  Scanned S = scan("x = 1'000'000 + 0x1p-3 + 1e+5; {");
  ASSERT_EQ(S.Tokens.size(), 9u);
  EXPECT_EQ(S.spelling(2), "1'000'000");
  EXPECT_EQ(S.spelling(4), "0x1p-3");
  EXPECT_EQ(S.spelling(6), "1e+5");
}

TEST(Scanner, TracksBraceDepthOutsideDirectives) {
  Scanned S = scan("struct A {\n#define OPEN {\n int b; };\nc");
  const Token &B = S.Tokens[S.Tokens.size() - 5]; // b
  EXPECT_EQ(B.spelling(S.Text), "b");
  EXPECT_EQ(B.BraceDepth, 1u);
  EXPECT_EQ(S.Tokens.back().BraceDepth, 0u);
}

TEST(Scanner, MarksPreprocessorDirectives) {
  Scanned S = scan("#include <x.h>\n  # define M(a) \\\n  a\nint");
  for (size_t I = 0; I + 1 < S.Tokens.size(); ++I)
    EXPECT_TRUE(S.Tokens[I].InDirective) << S.spelling(I);
  EXPECT_FALSE(S.Tokens.back().InDirective);
  // '#' not at a line start is not a directive.
  Scanned T = scan("a # b");
  EXPECT_FALSE(T.Tokens[1].InDirective);
}

TEST(Scanner, UnterminatedStringEndsAtItsLineWithoutAnError) {
  // It may sit in an #if 0 block, which is valid C++: Clang decides.
  Scanned S = scan("#if 0\ndon't\n#endif\nint");
  EXPECT_TRUE(S.Errors.empty()) << S.Errors;
  EXPECT_EQ(S.Tokens.back().spelling(S.Text), "int");
  bool SawUnterminated = false;
  for (const Token &T : S.Tokens)
    SawUnterminated |= T.Unterminated;
  EXPECT_TRUE(SawUnterminated);
}

TEST(Scanner, UnterminatedBlockCommentIsAnErrorAtItsStart) {
  Scanned S = scan("int a;\n  /* never closed\n");
  EXPECT_NE(S.Errors.find("t.oce:2:3: error: unterminated /* comment"),
            std::string::npos)
      << S.Errors;
}

TEST(Scanner, UnterminatedRawStringIsAnError) {
  Scanned S = scan("auto s = R\"d(abc)\";\n");
  EXPECT_NE(S.Errors.find("t.oce:1:10: error: unterminated raw string "
                          "literal: no closing ')d\"'"),
            std::string::npos)
      << S.Errors;
}

TEST(Scanner, NonAsciiIdentifiers) {
  Scanned S = scan("double \xCF\x89 = 1;");
  ASSERT_EQ(S.Tokens.size(), 5u);
  EXPECT_EQ(S.spelling(1), "\xCF\x89");
  EXPECT_EQ(S.Tokens[1].Kind, TokenKind::Identifier);
}

} // namespace
