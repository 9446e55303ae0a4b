//===- EventGraphTest.cpp - The eventgraph construct in the pre-pass ------===//

#include "PrepassHarness.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

using namespace ocepp;

namespace {

using ocepp::testing::prepass;
using ocepp::testing::Read;

const char *Bouncing = R"(struct Ball { double y = 1, v = 0; };
oce::OdeModel fallOf(Ball &b);
eventgraph Bouncing(Ball &ball, double e = 0.9) {
  behavior fall = ode(fallOf(ball));
  behavior bounce = instant { ball.v = -e * ball.v; };
  behavior rest = kinematic([&](const oce::Clock &) { ball.y = 0; }, 0.1);
  start -> fall;
  fall when (ball.y <= 0 && ball.v < 0) -> bounce;
  bounce -> fall;
  fall when zeno -> rest;
  rest when (ball.y > 1 || done(ball)) -> stop;
  rest when (done(ball)) -> stop;
}
int after = 1;
)";

TEST(EventGraphPrepass, ReadsUnitsAndTransitionsInTheOrderWritten) {
  Read R = prepass(Bouncing);
  ASSERT_EQ(R.Errors, 0u) << R.Messages;
  ASSERT_EQ(R.Result.EventGraphs.size(), 1u);
  const EventGraphDecl &G = R.Result.EventGraphs[0];
  EXPECT_EQ(G.Name, "Bouncing");
  EXPECT_EQ(G.Parameters, "Ball &ball, double e = 0.9");
  EXPECT_EQ(std::string(Bouncing).substr(G.Offset, 8), "Bouncing");
  ASSERT_EQ(G.Units.size(), 3u);
  EXPECT_EQ(G.Units[0].Name, "fall");
  EXPECT_EQ(G.Units[0].Kind, BehaviorKind::Ode);
  EXPECT_EQ(G.Units[1].Kind, BehaviorKind::Instant);
  EXPECT_EQ(G.Units[2].Kind, BehaviorKind::Kinematic);
  EXPECT_EQ(std::string(Bouncing).substr(G.Units[1].Offset, 6), "bounce");

  using T = EventGraphTransition;
  ASSERT_EQ(G.Transitions.size(), 6u);
  EXPECT_EQ(G.Transitions[0].K, T::Start);
  EXPECT_EQ(G.Transitions[0].From, T::StartUnit);
  EXPECT_EQ(G.Transitions[0].To, 0);
  EXPECT_EQ(G.Transitions[1].K, T::Guarded);
  EXPECT_EQ(G.Transitions[1].Guard, "ball.y <= 0 && ball.v < 0");
  EXPECT_FALSE(G.Transitions[1].Discrete);
  EXPECT_EQ(G.Transitions[1].From, 0);
  EXPECT_EQ(G.Transitions[1].To, 1);
  EXPECT_EQ(G.Transitions[2].K, T::Always);
  EXPECT_EQ(G.Transitions[3].K, T::Zeno);
  EXPECT_EQ(G.Transitions[3].To, 2);
  EXPECT_EQ(G.Transitions[4].To, T::StopUnit);
  EXPECT_FALSE(G.Transitions[4].Discrete); // one side compares
  EXPECT_TRUE(G.Transitions[5].Discrete);  // nothing compares
  // Two comparisons in the guards, each at its operator.
  ASSERT_EQ(R.Result.GuardComparisons.size(), 3u);
  EXPECT_EQ(
      std::string(Bouncing).substr(R.Result.GuardComparisons[0].Offset, 2),
      "<=");
  EXPECT_EQ(R.Result.GuardComparisons[0].Guard, "ball.y <= 0 && ball.v < 0");
}

TEST(EventGraphPrepass, LowersToOneClassAndKeepsTheLines) {
  Read R = prepass(Bouncing);
  ASSERT_EQ(R.Errors, 0u) << R.Messages;
  const std::string &L = R.Result.Lowered.Text;
  EXPECT_EQ(L.rfind("#include <oce/sequencing/EventGraph.h>\n", 0), 0u) << L;
  EXPECT_NE(L.find("class Bouncing : public ::oce::EventGraph {"),
            std::string::npos);
  EXPECT_EQ(L.find("eventgraph"), std::string::npos);
  EXPECT_EQ(L.find("behavior "), std::string::npos);
  // One line added (the #include), none lost: 'after' keeps its line.
  auto Lines = [](const std::string &S) {
    return std::count(S.begin(), S.end(), '\n');
  };
  EXPECT_EQ(Lines(L), Lines(Bouncing) + 1);
  size_t After = L.find("int after = 1;");
  ASSERT_NE(After, std::string::npos);
  EXPECT_EQ(R.Result.Lowered.Map.toOriginal(static_cast<unsigned>(After)),
            std::string(Bouncing).find("int after = 1;"));
}

TEST(EventGraphPrepass, EveryCutInsideTheGraphIsAnError) {
  // A file that ends anywhere inside the eventgraph is reported, never
  // lowered as if it were whole, and never crashes the pre-pass.
  std::string Full = Bouncing;
  size_t Open = Full.find('{', Full.find("eventgraph"));
  size_t Close = Full.find("\n}\n") + 1;
  for (size_t N = 0; N <= Full.size(); ++N) {
    Read R = prepass(Full.substr(0, N));
    if (N > Open && N <= Close)
      EXPECT_GT(R.Errors, 0u) << "cut at " << N << ": '"
                              << Full.substr(N > 20 ? N - 20 : 0, 20) << "'";
    if (N > Close)
      EXPECT_EQ(R.Errors, 0u) << "cut at " << N << "\n" << R.Messages;
  }
}

TEST(EventGraphPrepass, LeavingOutAnyTokenIsReportedOrStillAGraph) {
  // Every single token removed in turn: an error, or a graph that is still
  // read whole (a removed comment, a removed default); never a crash.
  std::string Full = Bouncing;
  std::vector<std::pair<size_t, size_t>> Words = ocepp::testing::words(Full);
  unsigned Reported = 0;
  for (const auto &W : Words) {
    std::string Cut = Full;
    Cut.erase(W.first, W.second);
    Read R = prepass(Cut);
    if (R.Errors)
      ++Reported;
    else if (!R.Result.EventGraphs.empty())
      EXPECT_GE(R.Result.EventGraphs[0].Units.size(), 3u) << Cut;
  }
  // Most removals break the construct (the others are Clang's to judge).
  EXPECT_GT(Reported, Words.size() / 3);
}

TEST(EventGraphPrepass, FilesWithoutTheConstructAreUnchanged) {
  for (const char *Text :
       {"int eventgraph = 1;\n", "struct eventgraph {}; eventgraph f() {}\n",
        "void start() { int when = 0, zeno = when; (void)zeno; }\n",
        "eventgraph make(int);\n", "#define eventgraph int\n"}) {
    Read R = prepass(Text);
    EXPECT_EQ(R.Errors, 0u) << Text;
    EXPECT_EQ(R.Result.Lowered.Text, Text);
    EXPECT_TRUE(R.Result.EventGraphs.empty());
  }
}

TEST(EventGraphPrepass, AnIncludedHeaderIsNotIncludedTwice) {
  std::string Text = std::string("#include <oce/oce.h>\n") + Bouncing;
  Read R = prepass(Text);
  ASSERT_EQ(R.Errors, 0u) << R.Messages;
  EXPECT_EQ(R.Result.Lowered.Text.find("oce/sequencing/EventGraph.h"),
            std::string::npos);
}

} // namespace
