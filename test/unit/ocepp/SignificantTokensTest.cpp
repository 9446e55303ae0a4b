//===- SignificantTokensTest.cpp - Bracket matching of the pre-pass -------===//
//
// close() remembers every closer it finds and steps over a bracket it has
// matched before; these check that it answers as a fresh scan would, in
// any order of questions and for any limit.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Prepass/SignificantTokens.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Scanner.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

using namespace ocepp;

namespace {

/// A text's significant tokens, with what they point into kept alive.
struct Tokens {
  explicit Tokens(std::string Text) : File("t.oce", std::move(Text)) {
    std::string Errors;
    llvm::raw_string_ostream OS(Errors);
    DiagnosticSink Diags(OS);
    All = scanTokens(File, Diags);
    Sig = std::make_unique<SignificantTokens>(File, All);
  }
  SourceFile File;
  std::vector<Token> All;
  std::unique_ptr<SignificantTokens> Sig;
};

void expectClosing(const SignificantTokens::Closing &C, unsigned At,
                   unsigned Opener, bool Ok) {
  EXPECT_EQ(C.At, At);
  EXPECT_EQ(C.Opener, Opener);
  EXPECT_EQ(C.Ok, Ok);
}

// ( a ( b ) [ c ] { d } )
// 0 1 2 3 4 5 6 7 8 9 10 11
const char *const Nested = "(a(b)[c]{d})";

TEST(SignificantTokens, OuterFirstThenInner) {
  Tokens T(Nested);
  expectClosing(T.Sig->close(0, T.Sig->size()), 11, 0, true);
  expectClosing(T.Sig->close(2, T.Sig->size()), 4, 2, true);
  expectClosing(T.Sig->close(5, T.Sig->size()), 7, 5, true);
  expectClosing(T.Sig->close(8, T.Sig->size()), 10, 8, true);
}

TEST(SignificantTokens, InnerFirstThenOuter) {
  Tokens T(Nested);
  expectClosing(T.Sig->close(8, T.Sig->size()), 10, 8, true);
  expectClosing(T.Sig->close(2, T.Sig->size()), 4, 2, true);
  expectClosing(T.Sig->close(0, T.Sig->size()), 11, 0, true);
}

TEST(SignificantTokens, AMatchBeyondTheLimitIsNotTaken) {
  Tokens T(Nested);
  expectClosing(T.Sig->close(0, T.Sig->size()), 11, 0, true);
  // Every closer is known now; a limit before one leaves its opener open.
  expectClosing(T.Sig->close(0, 11), 11, 0, false);
  expectClosing(T.Sig->close(2, 4), 4, 2, false);
  expectClosing(T.Sig->close(0, 7), 7, 5, false);
  expectClosing(T.Sig->close(0, 8), 8, 0, false);
  // And the full answers are unchanged.
  expectClosing(T.Sig->close(0, T.Sig->size()), 11, 0, true);
  expectClosing(T.Sig->close(5, T.Sig->size()), 7, 5, true);
}

TEST(SignificantTokens, AMismatchAfterAMatchedBracketIsFound) {
  // ( ( a ) [ b ) ]
  // 0 1 2 3 4 5 6 7
  Tokens T("((a)[b)]");
  expectClosing(T.Sig->close(1, T.Sig->size()), 3, 1, true);
  expectClosing(T.Sig->close(0, T.Sig->size()), 6, 4, false);
  expectClosing(T.Sig->close(4, T.Sig->size()), 6, 4, false);
}

TEST(SignificantTokens, DeepNestingMatchesAtEveryDepth) {
  const unsigned Depth = 20000;
  Tokens T(std::string(Depth, '(') + "x" + std::string(Depth, ')'));
  ASSERT_EQ(T.Sig->size(), 2 * Depth + 1);
  for (unsigned P = 0; P < Depth; ++P) {
    SignificantTokens::Closing C = T.Sig->close(P, T.Sig->size());
    ASSERT_TRUE(C.Ok) << P;
    ASSERT_EQ(C.At, 2 * Depth - P) << P;
  }
}

} // namespace
