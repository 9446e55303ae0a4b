//===- DimensionTest.cpp - Dimensions, their parser, the pre-pass's scopes ===//

#include "ocepp/Dimension/Dimension.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Scanner.h"
#include "ocepp/Prepass/Scopes.h"

#include <gtest/gtest.h>

using namespace ocepp;

namespace {

//===----------------------------------------------------------------------===//
// Rational
//===----------------------------------------------------------------------===//

TEST(Rational, IsInLowestTermsWithAPositiveDenominator) {
  Rational A(2, 4);
  EXPECT_EQ(A.Num, 1);
  EXPECT_EQ(A.Den, 2);
  Rational B(3, -6);
  EXPECT_EQ(B.Num, -1);
  EXPECT_EQ(B.Den, 2);
  Rational C(-4, -2);
  EXPECT_EQ(C.Num, 2);
  EXPECT_EQ(C.Den, 1);
  EXPECT_TRUE(C.isInteger());
  EXPECT_FALSE(A.isInteger());
}

TEST(Rational, ZeroIsZeroOverOne) {
  Rational Z(0, 5);
  EXPECT_TRUE(Z.isZero());
  EXPECT_EQ(Z.Den, 1);
  EXPECT_EQ(Z, Rational());
  EXPECT_EQ(Rational(0, -3), Rational(0));
}

TEST(Rational, Arithmetic) {
  EXPECT_EQ(Rational(1, 2) + Rational(1, 3), Rational(5, 6));
  EXPECT_EQ(Rational(1, 2) + Rational(1, 2), Rational(1));
  EXPECT_EQ(Rational(1, 2) + -Rational(1, 2), Rational(0));
  EXPECT_EQ(Rational(2, 3) * Rational(3, 4), Rational(1, 2));
  EXPECT_EQ(Rational(-2) * Rational(1, 2), Rational(-1));
  EXPECT_EQ(-Rational(3, 7), Rational(-3, 7));
  EXPECT_NE(Rational(1, 2), Rational(1, 3));
  EXPECT_EQ(Rational(6, 4), Rational(3, 2));
}

//===----------------------------------------------------------------------===//
// Dimension
//===----------------------------------------------------------------------===//

Dimension dim(long M, long L, long T, long I = 0, long K = 0, long N = 0,
              long J = 0) {
  return Dimension::fromPowers({M, L, T, I, K, N, J});
}

TEST(Dimension, LettersAreTheSevenBaseDimensions) {
  EXPECT_STREQ(Dimension::Letters, "MLTIKNJ");
  EXPECT_EQ(Dimension::NumBase, 7u);
  EXPECT_EQ(baseDimensionIndex('M'), 0);
  EXPECT_EQ(baseDimensionIndex('L'), 1);
  EXPECT_EQ(baseDimensionIndex('T'), 2);
  EXPECT_EQ(baseDimensionIndex('I'), 3);
  EXPECT_EQ(baseDimensionIndex('K'), 4);
  EXPECT_EQ(baseDimensionIndex('N'), 5);
  EXPECT_EQ(baseDimensionIndex('J'), 6);
  EXPECT_EQ(baseDimensionIndex('m'), -1);
  EXPECT_EQ(baseDimensionIndex('X'), -1);
  EXPECT_EQ(baseDimensionIndex('1'), -1);
}

TEST(Dimension, StrUsesTheDeclarationNotation) {
  EXPECT_EQ(dim(1, 1, -2).str(), "MLT-2");
  EXPECT_EQ(dim(1, 2, -2).str(), "ML2T-2");
  EXPECT_EQ(dim(0, 0, -1).str(), "T-1");
  EXPECT_EQ(dim(-1, -3, 2).str(), "M-1L-3T2");
  EXPECT_EQ(dim(0, 0, 0).str(), "1");
  EXPECT_EQ(Dimension().str(), "1");
  EXPECT_EQ(dim(1, 1, 1, 1, 1, 1, 1).str(), "MLTIKNJ");
  EXPECT_EQ(dim(0, 0, 0, 0, -1, 0, 2).str(), "K-1J2");
  EXPECT_EQ(dim(0, 1, 0).pow(Rational(1, 2)).str(), "L1/2");
  EXPECT_EQ(dim(0, 0, -1).pow(Rational(1, 2)).str(), "T-1/2");
  EXPECT_EQ(dim(0, 2, 0).pow(Rational(1, 3)).str(), "L2/3");
}

TEST(Dimension, ProductsAndQuotientsAddAndSubtractPowers) {
  Dimension Mass = dim(1, 0, 0), Length = dim(0, 1, 0), Time = dim(0, 0, 1);
  Dimension Force = Mass * Length / (Time * Time);
  EXPECT_EQ(Force, dim(1, 1, -2));
  EXPECT_EQ(Force * Length, dim(1, 2, -2));
  EXPECT_EQ(Length / Length, Dimension());
  EXPECT_TRUE((Length / Length).isDimensionless());
  EXPECT_FALSE(Force.isDimensionless());
  EXPECT_EQ(Length * Time, Time * Length);
  EXPECT_NE(Length, Time);
  EXPECT_EQ(Force.power(0), Rational(1));
  EXPECT_EQ(Force.power(2), Rational(-2));
  EXPECT_EQ(Force.power(3), Rational(0));
}

TEST(Dimension, PowersAreExactRationals) {
  Dimension Length = dim(0, 1, 0), Area = dim(0, 2, 0);
  EXPECT_EQ(Area.pow(Rational(1, 2)), Length);
  EXPECT_TRUE(Area.pow(Rational(1, 2)).isIntegral());
  Dimension Root = Length.pow(Rational(1, 2));
  EXPECT_FALSE(Root.isIntegral());
  EXPECT_EQ(Root.power(1), Rational(1, 2));
  EXPECT_EQ(Root * Root, Length);
  EXPECT_TRUE((Root * Root).isIntegral());
  EXPECT_EQ(dim(0, 3, 0).pow(Rational(1, 3)), Length);
  EXPECT_EQ(Length.pow(Rational(0)), Dimension());
  EXPECT_EQ(Length.pow(Rational(-2)), dim(0, -2, 0));
  Dimension D;
  D.setPower(4, Rational(3, 2));
  EXPECT_EQ(D.str(), "K3/2");
}

TEST(Dimension, PowersBeyondTheRangeAreOutOfRangeNotOverflowed) {
  // Found with the fuzz build (UBSan): pow of pow with huge exponents and
  // sqrt nested 63 deep overflowed the powers' longs.
  Dimension Length = dim(0, 1, 0);
  Dimension Big = Length.pow(Rational(999999)).pow(Rational(999999));
  EXPECT_TRUE(Big.isOutOfRange());
  EXPECT_EQ(Big.str(), "out of range");
  EXPECT_FALSE(Big.isDimensionless());
  EXPECT_NE(Big, Dimension());
  EXPECT_TRUE(Big.pow(Rational(0)).isOutOfRange()); // and stays so
  EXPECT_TRUE((Big / Big).isOutOfRange());
  EXPECT_TRUE((Length * Big).isOutOfRange());
  Dimension Root = Length;
  for (int I = 0; I < 30; ++I)
    Root = Root.pow(Rational(1, 2));
  EXPECT_FALSE(Root.isOutOfRange());
  EXPECT_EQ(Root.power(1), Rational(1, Dimension::MaxPowerTerm));
  EXPECT_TRUE(Root.pow(Rational(1, 2)).isOutOfRange());
  // The edge: 2^30 is in range, a sum beyond it is not.
  Dimension Edge = Length.pow(Rational(Dimension::MaxPowerTerm));
  EXPECT_FALSE(Edge.isOutOfRange());
  EXPECT_TRUE((Edge * Length).isOutOfRange());
  EXPECT_EQ(Edge / Length, Length.pow(Rational(Dimension::MaxPowerTerm - 1)));
  // A power set out of range by hand is caught by the next operation.
  Dimension Hand;
  Hand.setPower(0, Rational(Dimension::MaxPowerTerm + 1));
  EXPECT_TRUE((Hand * Dimension()).isOutOfRange());
}

TEST(Dimension, IntegerPowersInLetterOrder) {
  auto P = dim(1, -1, 2, 0, 3, 0, -4).integerPowers();
  EXPECT_EQ(P, (std::array<long, Dimension::NumBase>{1, -1, 2, 0, 3, 0, -4}));
}

//===----------------------------------------------------------------------===//
// parseDimension
//===----------------------------------------------------------------------===//

std::string parsed(llvm::StringRef Text) {
  DimensionParse P = parseDimension(Text);
  return P.Value ? P.Value->str() : "error: " + P.Error;
}

TEST(ParseDimension, EveryForm) {
  EXPECT_EQ(parsed("MLT-2"), "MLT-2");
  EXPECT_EQ(parsed("ML2T-2"), "ML2T-2");
  EXPECT_EQ(parsed("T-1"), "T-1");
  EXPECT_EQ(parsed("M-1L-3T2"), "M-1L-3T2");
  EXPECT_EQ(parsed("M L2 T-2"), "ML2T-2");
  EXPECT_EQ(parsed("  L  "), "L");
  EXPECT_EQ(parsed("\tM\n L\r\n"), "ML");
  EXPECT_EQ(parsed("1"), "1");
  EXPECT_EQ(parsed(" 1 "), "1");
  EXPECT_EQ(parsed("MLTIKNJ"), "MLTIKNJ");
  EXPECT_EQ(parsed("J-1N2K3I-4T5L-6M7"), "M7L-6T5I-4K3N2J-1");
  EXPECT_EQ(parsed("T-2LM"), "MLT-2");
  EXPECT_EQ(parsed("L1"), "L");
  EXPECT_EQ(parsed("L99"), "L99");
  EXPECT_EQ(parsed("L-99"), "L-99");
}

TEST(ParseDimension, PowersAreIntegers) {
  DimensionParse P = parseDimension("M L2 T-2");
  ASSERT_TRUE(P.Value);
  EXPECT_EQ(P.Value->power(0), Rational(1));
  EXPECT_EQ(P.Value->power(1), Rational(2));
  EXPECT_EQ(P.Value->power(2), Rational(-2));
  EXPECT_TRUE(P.Value->isIntegral());
  EXPECT_TRUE(parseDimension("1").Value->isDimensionless());
}

struct Failure {
  const char *Text;
  unsigned Offset;
  const char *Message; ///< a part of the error
};

TEST(ParseDimension, ErrorsSayWhyAndWhere) {
  const Failure Cases[] = {
      {"", 0, "expected a dimension"},
      {"   ", 3, "expected a dimension"},
      {"X", 0, "unknown dimension letter 'X'"},
      {"l", 0, "unknown dimension letter 'l'"},
      {"ML t", 3, "unknown dimension letter 't'"},
      {"L*T", 1, "unknown dimension letter '*'"},
      {"L1/2", 2, "unknown dimension letter '/'"},
      {"\xC2\xB5", 0, "unknown dimension letter 'non-ASCII character'"},
      {"L--1", 1, "expected digits after '-' in a power"},
      {"L-", 1, "expected digits after '-' in a power"},
      {"L+2", 1, "write a positive power without '+'"},
      {"M0", 1, "power 0 of 'M'; leave the letter out"},
      {"L-0", 1, "power 0 of 'L'"},
      {"L100", 1, "power 100 is out of range (at most 99 in magnitude)"},
      {"T-100", 1, "power -100 is out of range"},
      {"L12345678901234567890", 1, "is out of range"},
      {"2", 0, "a power must follow a dimension letter"},
      {"-1", 0, "a power must follow a dimension letter"},
      {"L 2", 2, "a power must follow a dimension letter"},
      {"LTL", 2, "dimension letter 'L' appears twice"},
      {"M L M2", 4, "dimension letter 'M' appears twice"},
      {"1 L", 2, "'1' (dimensionless) stands alone"},
      {"1 1", 2, "'1' (dimensionless) stands alone"},
  };
  for (const Failure &C : Cases) {
    SCOPED_TRACE(C.Text);
    DimensionParse P = parseDimension(C.Text);
    EXPECT_FALSE(P.Value);
    EXPECT_EQ(P.ErrorOffset, C.Offset);
    EXPECT_NE(P.Error.find(C.Message), std::string::npos) << P.Error;
  }
}

TEST(ParseDimension, UnknownLetterListsTheLetters) {
  DimensionParse P = parseDimension("Q");
  EXPECT_EQ(P.Error, "unknown dimension letter 'Q'; the letters are M (mass), "
                     "L (length), T (time), I (current), K (temperature), N "
                     "(amount), J (luminous intensity)");
}

//===----------------------------------------------------------------------===//
// classifyBrace
//===----------------------------------------------------------------------===//

/// What each '{' of \p Text opens, in order.
std::vector<Scope> scopes(const std::string &Text) {
  std::string Errors;
  llvm::raw_string_ostream OS(Errors);
  DiagnosticSink Diags(OS);
  SourceFile F("t.oce", Text);
  std::vector<Token> Tokens = scanTokens(F, Diags);
  std::vector<Scope> R;
  for (unsigned I = 0; I < Tokens.size(); ++I)
    if (!isTrivia(Tokens[I]) && Tokens[I].isPunct(F.text(), '{'))
      R.push_back(classifyBrace(F.text(), Tokens, I));
  return R;
}

ScopeKind kind(const std::string &Text) {
  std::vector<Scope> S = scopes(Text);
  EXPECT_FALSE(S.empty()) << Text;
  return S.empty() ? ScopeKind::File : S.back().Kind;
}

TEST(ClassifyBrace, ClassHeads) {
  std::vector<Scope> S = scopes("class C {}; struct S {}; union U {};");
  ASSERT_EQ(S.size(), 3u);
  for (const Scope &X : S)
    EXPECT_EQ(X.Kind, ScopeKind::Class);
  EXPECT_EQ(S[0].ClassName, "C");
  EXPECT_FALSE(S[0].DefaultPublic);
  EXPECT_EQ(S[1].ClassName, "S");
  EXPECT_TRUE(S[1].DefaultPublic);
  EXPECT_EQ(S[2].ClassName, "U");
  EXPECT_TRUE(S[2].DefaultPublic);
}

TEST(ClassifyBrace, ClassHeadsWithEverything) {
  const char *Cases[] = {
      "struct D : Base {",
      "class D : public B, private virtual C {",
      "struct D final : B {",
      "struct alignas(16) D {",
      "struct [[nodiscard]] D {",
      "struct __attribute__((packed)) D {",
      "struct __declspec(dllexport) D {",
      "template <class T> struct D {",
      "template <class T, class U = int> class D : T {",
      "template <> struct D<char> {",
      "template <class T> struct D<T *> {",
      "template <int N> struct D<(N > 2)> {",
      "struct ns::D {",
      "struct D : std::integral_constant<int, (3 > 2)> {",
      "struct D : B<1 < 2> {",
  };
  for (const char *C : Cases) {
    SCOPED_TRACE(C);
    std::vector<Scope> S = scopes(C);
    ASSERT_EQ(S.size(), 1u);
    EXPECT_EQ(S[0].Kind, ScopeKind::Class);
    EXPECT_EQ(S[0].ClassName, "D");
  }
}

TEST(ClassifyBrace, AnonymousClasses) {
  std::vector<Scope> S = scopes("struct { int a; } s; typedef union {} U;");
  ASSERT_EQ(S.size(), 2u);
  EXPECT_EQ(S[0].Kind, ScopeKind::Class);
  EXPECT_EQ(S[0].ClassName, "");
  EXPECT_EQ(S[1].Kind, ScopeKind::Class);
  EXPECT_EQ(S[1].ClassName, "");
}

TEST(ClassifyBrace, NamespacesAndLinkage) {
  EXPECT_EQ(kind("namespace n {"), ScopeKind::Namespace);
  EXPECT_EQ(kind("namespace {"), ScopeKind::Namespace);
  EXPECT_EQ(kind("inline namespace v1 {"), ScopeKind::Namespace);
  EXPECT_EQ(kind("namespace a::b {"), ScopeKind::Namespace);
  EXPECT_EQ(kind("extern \"C\" {"), ScopeKind::Namespace);
  EXPECT_EQ(kind("extern \"C++\" {"), ScopeKind::Namespace);
}

TEST(ClassifyBrace, EverythingElse) {
  const char *Cases[] = {
      "void f() {",
      "int S::f() const {",
      "struct S f() {",        // a function returning S
      "struct S *f() {",       // a function returning S *
      "struct S s {",          // a variable, braced
      "struct S s = {",        // a variable, copy-list
      "enum E {",              //
      "enum class E {",        //
      "enum struct E : int {", //
      "auto l = [] {",         // a lambda
      "int a[] = {",           // an initializer
      "S() : x{",              // a member initializer
      "if (x) {",              //
      "for (;;) {",            //
      "{",                     // a block
  };
  for (const char *C : Cases) {
    SCOPED_TRACE(C);
    EXPECT_EQ(kind(C), ScopeKind::Other);
  }
}

TEST(ClassifyBrace, NestedBraces) {
  std::vector<Scope> S =
      scopes("namespace n { struct A { void f() { struct L {}; } }; }");
  ASSERT_EQ(S.size(), 4u);
  EXPECT_EQ(S[0].Kind, ScopeKind::Namespace);
  EXPECT_EQ(S[1].Kind, ScopeKind::Class);
  EXPECT_EQ(S[1].ClassName, "A");
  EXPECT_EQ(S[2].Kind, ScopeKind::Other);
  EXPECT_EQ(S[3].Kind, ScopeKind::Class);
  EXPECT_EQ(S[3].ClassName, "L");
}

TEST(ClassifyBrace, TheHeadStartsAfterTheLastStatement) {
  // The head of the second brace is only "struct B", not the whole line.
  std::vector<Scope> S = scopes("int x = f(a, b); struct B {};");
  ASSERT_EQ(S.size(), 1u);
  EXPECT_EQ(S[0].Kind, ScopeKind::Class);
  EXPECT_EQ(S[0].ClassName, "B");
  // A ';' inside parentheses does not end it.
  S = scopes("for (int i = 0; i < 3; ++i) {");
  ASSERT_EQ(S.size(), 1u);
  EXPECT_EQ(S[0].Kind, ScopeKind::Other);
  // Comments and directives are not part of it.
  S = scopes("struct /* c */ C // d\n#define X 1\n{");
  ASSERT_EQ(S.size(), 1u);
  EXPECT_EQ(S[0].Kind, ScopeKind::Class);
  EXPECT_EQ(S[0].ClassName, "C");
}

TEST(ClassifyBrace, RecordsItsToken) {
  std::string Errors;
  llvm::raw_string_ostream OS(Errors);
  DiagnosticSink Diags(OS);
  SourceFile F("t.oce", "struct S {");
  std::vector<Token> Tokens = scanTokens(F, Diags);
  ASSERT_EQ(Tokens.size(), 3u);
  Scope S = classifyBrace(F.text(), Tokens, 2);
  EXPECT_EQ(S.OpenToken, 2u);
  EXPECT_EQ(classifyBrace(F.text(), Tokens, 0).Kind, ScopeKind::Other);
}

} // namespace
