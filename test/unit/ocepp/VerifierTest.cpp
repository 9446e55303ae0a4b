//===- VerifierTest.cpp - -verify directives and matching -----------------===//

#include "ocepp/Verify/Verifier.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Scanner.h"

#include <gtest/gtest.h>

using namespace ocepp;

namespace {

struct Parsed {
  VerifyDirectives Directives;
  std::string Errors;
};

Parsed directives(const std::string &Text) {
  Parsed R;
  llvm::raw_string_ostream OS(R.Errors);
  DiagnosticSink Diags(OS);
  SourceFile F("t.oce", Text);
  R.Directives = parseVerifyDirectives(F, scanTokens(F, Diags), Diags);
  OS.flush();
  return R;
}

Diagnostic diag(Level L, unsigned Line, std::string Msg,
                std::string File = "t.oce") {
  Diagnostic D;
  D.Severity = L;
  D.Loc = {std::move(File), Line, 1};
  D.Message = std::move(Msg);
  return D;
}

bool verify(const VerifyDirectives &V, std::vector<Diagnostic> Seen,
            std::string *Out = nullptr) {
  std::string S;
  llvm::raw_string_ostream OS(S);
  DiagnosticSink Report(OS);
  bool Ok = verifyDiagnostics(V, Seen, Report);
  OS.flush();
  if (Out)
    *Out = S;
  return Ok;
}

TEST(Verifier, ParsesEveryForm) {
  Parsed R =
      directives("int a; // expected-error {{one}}\n"
                 "// expected-warning@+1 2 {{two}}\n"
                 "int b; /* expected-note@-2 {{three}} */\n"
                 "// expected-error@h.h:7 {{four}} expected-remark@1 {{5}}\n");
  ASSERT_TRUE(R.Errors.empty()) << R.Errors;
  const auto &E = R.Directives.Expected;
  ASSERT_EQ(E.size(), 5u);
  EXPECT_EQ(E[0].Severity, Level::Error);
  EXPECT_EQ(E[0].Line, 1u);
  EXPECT_EQ(E[0].Text, "one");
  EXPECT_EQ(E[1].Line, 3u);
  EXPECT_EQ(E[1].Count, 2u);
  EXPECT_EQ(E[2].Severity, Level::Note);
  EXPECT_EQ(E[2].Line, 1u);
  EXPECT_EQ(E[3].File, "h.h");
  EXPECT_TRUE(E[3].FileIsSuffix);
  EXPECT_EQ(E[3].Line, 7u);
  EXPECT_EQ(E[4].Severity, Level::Remark);
  EXPECT_EQ(E[4].Line, 1u);
}

TEST(Verifier, DirectivesInStringsAreNotDirectives) {
  Parsed R = directives("const char *s = \"expected-error {{x}}\";\n");
  EXPECT_TRUE(R.Directives.Expected.empty());
}

TEST(Verifier, MalformedDirectivesAreReported) {
  Parsed R = directives("// expected-error oops\n// expected-error@+x {{a}}\n"
                        "// expected-error {{unclosed\n");
  EXPECT_TRUE(R.Directives.Malformed);
  EXPECT_NE(R.Errors.find("t.oce:1:4: error: malformed verify directive: "
                          "expected '{{'"),
            std::string::npos)
      << R.Errors;
  EXPECT_NE(R.Errors.find("bad location '@+x'"), std::string::npos);
  EXPECT_NE(R.Errors.find("no closing '}}'"), std::string::npos);
}

TEST(Verifier, MatchesBySubstringLineAndLevel) {
  Parsed R = directives("x // expected-error {{undeclared}}\n");
  EXPECT_TRUE(verify(R.Directives,
                     {diag(Level::Error, 1, "use of undeclared identifier")}));
  std::string Out;
  EXPECT_FALSE(verify(R.Directives,
                      {diag(Level::Warning, 1, "use of undeclared identifier")},
                      &Out));
  EXPECT_NE(Out.find("'error' diagnostics expected but not seen:\n  File "
                     "t.oce Line 1: undeclared"),
            std::string::npos)
      << Out;
  EXPECT_NE(Out.find("'warning' diagnostics seen but not expected:\n  File "
                     "t.oce Line 1: use of undeclared identifier"),
            std::string::npos)
      << Out;
  EXPECT_FALSE(verify(R.Directives, {diag(Level::Error, 2, "undeclared")}));
}

TEST(Verifier, CountsMustMatchExactly) {
  Parsed R = directives("// expected-error@+1 2 {{bad}}\nx\n");
  Diagnostic D = diag(Level::Error, 2, "bad thing");
  EXPECT_FALSE(verify(R.Directives, {D}));
  EXPECT_TRUE(verify(R.Directives, {D, D}));
  EXPECT_FALSE(verify(R.Directives, {D, D, D}));
}

TEST(Verifier, FatalErrorsCountAsErrorsAndHeadersMatchBySuffix) {
  Parsed R = directives("// expected-error@inc/h.h:3 {{boom}}\n");
  EXPECT_TRUE(
      verify(R.Directives, {diag(Level::Fatal, 3, "boom", "/abs/inc/h.h")}));
  EXPECT_FALSE(
      verify(R.Directives, {diag(Level::Fatal, 3, "boom", "/abs/xinc/h.h")}));
}

TEST(Verifier, NoDirectivesAtAllIsAnError) {
  Parsed R = directives("int a;\n");
  std::string Out;
  EXPECT_FALSE(verify(R.Directives, {}, &Out));
  EXPECT_NE(Out.find("no expected directives found"), std::string::npos);
  Parsed N = directives("// expected-no-diagnostics\n");
  EXPECT_TRUE(verify(N.Directives, {}));
  EXPECT_FALSE(verify(N.Directives, {diag(Level::Warning, 1, "w")}));
}

} // namespace
