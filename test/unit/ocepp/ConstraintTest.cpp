//===- ConstraintTest.cpp - constraint and constraints in the pre-pass ----===//

#include "PrepassHarness.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace ocepp;
using ocepp::testing::prepass;
using ocepp::testing::Read;

namespace {

const char *Declaration = R"(struct ID_Point {};
constraint Rod(ID_Point &a, ID_Point &b, double L = 1.0) {
  deviation: norm(a.world() - b.world()) - L;
  tau: 0.05;
}
int after = 1;
)";

const char *Block = R"(void f(System &system, ID_Point &p, ID_Point &q) {
  constraints (system) {
    p == nail;
    p == q within 0.1;
    q on path;
    Rod(p, q, 0.5) within 0.2;
  }
}
int after = 1;
)";

size_t lines(const std::string &S) {
  return std::count(S.begin(), S.end(), '\n');
}

TEST(ConstraintPrepass, LowersAndKeepsTheLines) {
  for (const char *Text : {Declaration, Block}) {
    Read R = prepass(Text);
    ASSERT_EQ(R.Errors, 0u) << R.Messages;
    const std::string &L = R.Result.Lowered.Text;
    EXPECT_EQ(L.rfind("#include <oce/approaches/ConstraintStatements.h>\n", 0),
              0u)
        << L;
    EXPECT_EQ(L.find("constraint "), std::string::npos) << L;
    EXPECT_EQ(lines(L), lines(Text) + 1);
    size_t After = L.find("int after = 1;");
    ASSERT_NE(After, std::string::npos);
    EXPECT_EQ(R.Result.Lowered.Map.toOriginal(static_cast<unsigned>(After)),
              std::string(Text).find("int after = 1;"));
  }
}

TEST(ConstraintPrepass, EveryCutInsideTheBodyIsAnError) {
  // A file that ends anywhere inside a construct's body is reported, never
  // lowered as if it were whole, and never crashes the pre-pass.
  for (std::string Full : {std::string(Declaration), std::string(Block)}) {
    size_t Word = Full.find("constraint");
    size_t Open = Full.find('{', Word);
    size_t Close = Full.find("\n}\n", Word) + 1;
    if (Full == Block)
      Close = Full.find("  }\n", Word) + 2;
    for (size_t N = 0; N <= Full.size(); ++N) {
      Read R = prepass(Full.substr(0, N));
      if (N > Open && N <= Close)
        EXPECT_GT(R.Errors, 0u) << "cut at " << N << ": '"
                                << Full.substr(N > 20 ? N - 20 : 0, 20) << "'";
      if (N > Close + 2)
        EXPECT_EQ(R.Errors, 0u) << "cut at " << N << "\n" << R.Messages;
    }
  }
}

TEST(ConstraintPrepass, LeavingOutAnyTokenNeverCrashes) {
  // Every token removed in turn: an error, or text that is still lowered
  // or left to Clang; the removals that break a construct are reported.
  for (std::string Full : {std::string(Declaration), std::string(Block)}) {
    auto Words = ocepp::testing::words(Full);
    unsigned Reported = 0;
    for (const auto &W : Words) {
      std::string Cut = Full;
      Cut.erase(W.first, W.second);
      Read R = prepass(Cut);
      Reported += R.Errors > 0;
    }
    EXPECT_GT(Reported, Words.size() / 5) << Full;
  }
}

TEST(ConstraintPrepass, FilesWithoutTheConstructsAreUnchanged) {
  for (const char *Text :
       {"int constraint = 1;\n", "struct constraint {}; constraint f() {}\n",
        "constraint make(int);\n", "#define constraint int\n",
        "void f() { int on = 0, within = on, tau = within; (void)tau; }\n",
        "void f(L &l) { l.constraints(1); }\n",
        "constraint g(int x) { return x; }\n"}) {
    Read R = prepass(Text);
    EXPECT_EQ(R.Errors, 0u) << Text;
    EXPECT_EQ(R.Result.Lowered.Text, Text);
  }
}

} // namespace
