//===- SubsystemsTest.cpp - Subsystems joined only by events --------------===//

#include "oce/sequencing/Subsystems.h"

#include "FallingBall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

using oce::Condition;
using oce::EventGraph;
using oce::EventUnit;

struct Ball {
  double Y = 10.0, V = 0.0;
  bool Hit = false; ///< the signal another subsystem watches
};

/// The bouncing ball (fig. 6.3); its bounce raises Ball::Hit.
void buildBall(EventGraph &G, Ball &B) {
  EventUnit &Fall = G.addUnit(
      std::make_unique<oce::OdeBehavior>("fall", oce::testing::freeFall(B)));
  EventUnit &Bounce = G.addUnit(std::make_unique<oce::InstantBehavior>(
      "bounce", [&B](const oce::Clock &) {
        B.V = -0.9 * B.V;
        B.Hit = true;
      }));
  G.start(Fall);
  G.transition(
      Fall,
      Condition::rising([&B](const oce::Clock &) { return -B.Y; }, "y <= 0"),
      Bounce);
  G.transition(Bounce, Fall);
}

/// A lamp that flashes at each impact and fades fast (tau = 10 ms): its
/// own, much shorter time constant.
struct Lamp {
  double X = 0.0;
  std::vector<double> Flashes;
};
constexpr double Tau = 0.01;

void buildLamp(EventGraph &G, Lamp &L, Ball &B) {
  oce::OdeModel M;
  M.Size = 1;
  M.Tolerance = 1e-10;
  M.Get = [&L](Eigen::VectorXd &Y) { Y << L.X; };
  M.Set = [&L](const Eigen::VectorXd &Y) { L.X = Y[0]; };
  M.F = [](double, const Eigen::VectorXd &Y, Eigen::VectorXd &D) {
    D << -Y[0] / Tau;
  };
  EventUnit &Glow = G.addUnit(std::make_unique<oce::OdeBehavior>("glow", M));
  EventUnit &Flash = G.addUnit(std::make_unique<oce::InstantBehavior>(
      "flash", [&L, &B](const oce::Clock &C) {
        L.X = 1.0;
        L.Flashes.push_back(C.Global);
        B.Hit = false;
      }));
  G.start(Glow);
  G.transition(
      Glow,
      Condition::discrete([&B](const oce::Clock &) { return B.Hit; }, "hit"),
      Flash);
  G.transition(Flash, Glow);
}

TEST(Subsystems, InteractOnlyThroughEventsEachWithItsOwnSteps) {
  // The ball alone, for reference.
  Ball Alone;
  EventGraph Reference("ball");
  buildBall(Reference, Alone);
  std::vector<double> RefY;
  Reference.simulate(0.0, 12.0, 0.05, [&](double) { RefY.push_back(Alone.Y); });

  Ball B;
  Lamp L;
  EventGraph BallG("ball"), LampG("lamp");
  buildBall(BallG, B);
  buildLamp(LampG, L, B);
  oce::Subsystems Cell;
  Cell.add(BallG);
  Cell.add(LampG);
  Cell.link(BallG, LampG);
  std::vector<double> Ys, Xs, Ts;
  Cell.simulate(0.0, 12.0, 0.05, [&](double T) {
    Ts.push_back(T);
    Ys.push_back(B.Y);
    Xs.push_back(L.X);
  });

  // The lamp flashed exactly at the impacts.
  std::vector<double> Impacts;
  for (const oce::EventRecord &R : BallG.events())
    if (R.To == "bounce")
      Impacts.push_back(R.Time);
  ASSERT_GE(Impacts.size(), 5u);
  ASSERT_EQ(L.Flashes.size(), Impacts.size());
  for (std::size_t I = 0; I < Impacts.size(); ++I)
    EXPECT_EQ(L.Flashes[I], Impacts[I]);
  // The ball was never cut short by the lamp's many short steps: the same
  // steps and the same states as alone.
  EXPECT_EQ(BallG.statistics().Steps, Reference.statistics().Steps);
  ASSERT_EQ(Ys.size(), RefY.size());
  for (std::size_t I = 0; I < Ys.size(); ++I)
    EXPECT_EQ(Ys[I], RefY[I]) << "frame " << I;
  // The lamp's steps were cut at the impacts, and at every frame it shows
  // the fade since the last flash.
  EXPECT_GT(Cell.truncations(), 0);
  EXPECT_GT(LampG.statistics().Steps, 5 * BallG.statistics().Steps);
  for (std::size_t I = 0; I < Ts.size(); ++I) {
    double Last = -1;
    for (double F : L.Flashes)
      if (F <= Ts[I])
        Last = F;
    double Expected = Last < 0 ? 0.0 : std::exp(-(Ts[I] - Last) / Tau);
    EXPECT_NEAR(Xs[I], Expected, 1e-7) << "t = " << Ts[I];
  }
}

TEST(Subsystems, MisuseIsAnError) {
  oce::Subsystems S;
  EXPECT_THROW(S.simulate(0, 1, 0.1), oce::EventError);
  EventGraph G("g");
  S.add(G);
  EXPECT_THROW(S.add(G), oce::EventError);
  EventGraph Other("other");
  EXPECT_THROW(S.link(G, Other), oce::EventError);
}

} // namespace
