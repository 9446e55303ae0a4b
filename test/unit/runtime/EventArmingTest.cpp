//===- EventArmingTest.cpp - Conditions crossed inside a unit's first step ===//
//
// A condition is armed only once it has been seen strictly on its pre-event
// side later than the unit's entry (docs/sequencing.md, "No double
// firing"). When the unit's first step already ends beyond the crossing,
// no sample inside it is on the pre-event side: the crossing must still be
// found (it starts on the pre-event side at entry), at the located time.
//
//===----------------------------------------------------------------------===//

#include "oce/sequencing/EventGraph.h"
#include "oce/sequencing/Subsystems.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using oce::Condition;
using oce::Crossing;
using oce::EventGraph;
using oce::EventUnit;

/// y' = Rate.
oce::OdeModel ramp(double &Y, double Rate) {
  oce::OdeModel M;
  M.Size = 1;
  M.Get = [&Y](Eigen::VectorXd &V) { V << Y; };
  M.Set = [&Y](const Eigen::VectorXd &V) { Y = V[0]; };
  M.F = [Rate](double, const Eigen::VectorXd &, Eigen::VectorXd &D) {
    D << Rate;
  };
  return M;
}

/// A guard on y in direction D, whose zero is y = Level (sigma says which
/// side of the level is "before" for Rising and Falling).
Condition guard(double &Y, Crossing D, double Level, double Sigma) {
  auto H = [&Y, Level, Sigma](const oce::Clock &) {
    return Sigma * (Y - Level);
  };
  switch (D) {
  case Crossing::Rising:
    return Condition::rising(H, "y crosses");
  case Crossing::Falling:
    return Condition::falling(H, "y crosses");
  default:
    return Condition::either(H, "y == level");
  }
}

struct RampRun {
  std::vector<oce::EventRecord> Events;
  long Steps = 0;
  double YAtEvent = std::nan("");
};

/// y' = Rate from Y0 until the guard fires (-> stop) or TEnd.
RampRun rampUntil(double Y0, double Rate, Crossing D, double Level,
                  double Sigma, double TEnd) {
  double Y = Y0;
  EventGraph G("ramp");
  EventUnit &Go =
      G.addUnit(std::make_unique<oce::OdeBehavior>("go", ramp(Y, Rate)));
  G.start(Go);
  G.transition(Go, guard(Y, D, Level, Sigma), G.stop());
  RampRun R;
  G.onEvent([&](const oce::EventRecord &) { R.YAtEvent = Y; });
  G.simulate(0.0, TEnd, TEnd);
  R.Events = G.events();
  R.Steps = G.statistics().Steps;
  return R;
}

TEST(EventArming, ACrossingInsideTheFirstOdeStepFires) {
  // y' = rate is integrated exactly in one step of any length, and CVODE's
  // first step is at most a tenth of |y| / |y'|: from y0 = 1000 the first
  // step is far beyond the crossing at t = 0.5 (from y0 = 0 it is tiny and
  // the step sizes grow up to the crossing).
  struct Case {
    Crossing D;
    double Sigma;
  };
  // y >= level (rising), level - y falls to 0 (falling), y == level from
  // either side of zero.
  const Case Cases[] = {{Crossing::Rising, 1.0},
                        {Crossing::Falling, -1.0},
                        {Crossing::Either, 1.0},
                        {Crossing::Either, -1.0}};
  for (double Y0 : {0.0, 1e3, -1e3})
    for (double Rate : {1.0, 3.0, 1e-3, 250.0})
      for (double TEnd : {2.0, 10.0, 1e3, 1e6})
        for (Case C : Cases)
          for (double Sign : {1.0, -1.0}) {
            // Sign -1: y' = -rate, the level below y0 (mirrored).
            double Level = Y0 + Sign * 0.5 * Rate; // crossed at t = 0.5
            RampRun R =
                rampUntil(Y0, Sign * Rate, C.D, Level, Sign * C.Sigma, TEnd);
            std::string What = "y0 " + std::to_string(Y0) + ", rate " +
                               std::to_string(Sign * Rate) + ", end " +
                               std::to_string(TEnd) + ", kind " +
                               std::to_string(static_cast<int>(C.D)) +
                               ", sigma " + std::to_string(Sign * C.Sigma);
            if (R.Events.size() != 1u) {
              ADD_FAILURE() << R.Events.size() << " events: " << What;
              continue;
            }
            EXPECT_EQ(R.Events[0].To, "stop") << What;
            // y near y0 is known to an ulp of y0: t to that over the rate.
            double TimeTol =
                1e-13 + 4 * std::numeric_limits<double>::epsilon() *
                            std::fabs(Y0) / Rate;
            EXPECT_NEAR(R.Events[0].Time, 0.5, TimeTol) << What;
            EXPECT_NEAR(R.YAtEvent, Level, 1e-13 * (std::fabs(Y0) + Rate))
                << What;
          }
  // The case of the bug: the unit's first step is already beyond the
  // crossing, and the event is found in that step.
  RampRun R = rampUntil(1e3, 1e-3, Crossing::Rising, 1e3 + 0.5e-3, 1.0, 1e6);
  EXPECT_EQ(R.Steps, 1L);
}

TEST(EventArming, AConditionTrueAtEntryWaitsForAFallAndARise) {
  // y = (t - 1)^2 from 1: y >= 1/4 holds at entry (not an event), stops
  // holding at t = 1/2 and becomes true again at t = 3/2: that is the event.
  for (double TEnd : {2.0, 100.0, 1e6}) {
    double Y = 1.0;
    oce::OdeModel M;
    M.Size = 1;
    M.Get = [&Y](Eigen::VectorXd &V) { V << Y; };
    M.Set = [&Y](const Eigen::VectorXd &V) { Y = V[0]; };
    M.F = [](double T, const Eigen::VectorXd &, Eigen::VectorXd &D) {
      D << 2 * (T - 1);
    };
    EventGraph G("dip");
    EventUnit &Go = G.addUnit(std::make_unique<oce::OdeBehavior>("go", M));
    G.start(Go);
    G.transition(Go,
                 Condition::rising(
                     [&Y](const oce::Clock &) { return Y - 0.25; }, "y >= 1/4"),
                 G.stop());
    G.simulate(0.0, TEnd, 0.5);
    ASSERT_EQ(G.events().size(), 1u) << "end " << TEnd;
    EXPECT_NEAR(G.events()[0].Time, 1.5, 1e-9) << "end " << TEnd;
  }
}

TEST(EventArming, KinematicAndSteppedUnitsFireInsideTheirFirstStep) {
  // x = t, sampled every 10 s (kinematic) or stepped by 10 s: x >= 0.5 and
  // local_t >= 0.25 are crossed inside the first step.
  for (double Every : {1.0, 10.0, 1e4}) {
    for (bool Stepped : {false, true}) {
      for (int Which = 0; Which < 2; ++Which) {
        struct Slider : oce::OCE_Object {
          double X = 0;
          void save(oce::StateArchive &Out) const override { Out.write(X); }
          void restore(oce::StateArchive &In) override { X = In.readReal(); }
        } S;
        EventGraph G("slide");
        std::unique_ptr<oce::Behavior> B;
        if (Stepped)
          B = std::make_unique<oce::SteppedBehavior>(
              "slide", [&S](const oce::Clock &, double Dt) { S.X += Dt; },
              Every, std::vector<oce::OCE_Object *>{&S});
        else
          B = std::make_unique<oce::KinematicBehavior>(
              "slide", [&S](const oce::Clock &C) { S.X = C.Local; }, Every);
        EventUnit &Slide = G.addUnit(std::move(B));
        G.start(Slide);
        double Expected = Which == 0 ? 0.5 : 0.25;
        G.transition(Slide,
                     Which == 0
                         ? Condition::rising(
                               [&S](const oce::Clock &) { return S.X - 0.5; },
                               "x >= 0.5")
                         : Condition::after(0.25),
                     G.stop());
        G.simulate(0.0, 2e4, 2e4);
        std::string What = std::string(Stepped ? "stepped" : "kinematic") +
                           " every " + std::to_string(Every) + ", " +
                           (Which == 0 ? "x >= 0.5" : "after(0.25)");
        if (G.events().size() != 1u) {
          ADD_FAILURE() << G.events().size() << " events: " << What;
          continue;
        }
        EXPECT_NEAR(G.events()[0].Time, Expected, 1e-13) << What;
        EXPECT_NEAR(S.X, Expected, 1e-13) << What;
      }
    }
  }
}

TEST(EventArming, ACrossingAfterALinkedEventFiresInTheFirstStepAfterIt) {
  // y' = rate, with rate 0 until another subsystem's event at t = 1 sets it
  // to 1e-3: the integrator restarts there from y = 1000 and its first step
  // jumps far beyond the crossing of y >= 1000 + 5e-4 at t = 1.5.
  double Y = 1e3, Rate = 0.0;
  oce::OdeModel M;
  M.Size = 1;
  M.Get = [&Y](Eigen::VectorXd &V) { V << Y; };
  M.Set = [&Y](const Eigen::VectorXd &V) { Y = V[0]; };
  M.F = [&Rate](double, const Eigen::VectorXd &, Eigen::VectorXd &D) {
    D << Rate;
  };
  EventGraph Tank("tank"), Valve("valve");
  EventUnit &Fill = Tank.addUnit(std::make_unique<oce::OdeBehavior>("fill", M));
  Tank.start(Fill);
  Tank.transition(
      Fill,
      Condition::rising([&Y](const oce::Clock &) { return Y - (1e3 + 5e-4); },
                        "y >= 1000.0005"),
      Tank.stop());
  EventUnit &Wait = Valve.addUnit(std::make_unique<oce::KinematicBehavior>(
      "wait", [](const oce::Clock &) {}, 0.25));
  EventUnit &Open = Valve.addUnit(std::make_unique<oce::InstantBehavior>(
      "open", [&Rate](const oce::Clock &) { Rate = 1e-3; }));
  Valve.start(Wait);
  Valve.transition(Wait, Condition::at(1.0), Open);
  Valve.transition(Open, Valve.stop());
  oce::Subsystems Cell;
  Cell.add(Tank);
  Cell.add(Valve);
  Cell.link(Valve, Tank);
  Cell.simulate(0.0, 1e6, 1e5);
  ASSERT_EQ(Tank.events().size(), 1u);
  EXPECT_NEAR(Tank.events()[0].Time, 1.5, 1e-9);
  EXPECT_TRUE(Tank.stopped());
}

/// Events of `t >= 5 && t <= 5.001` (a window 1 ms long) out of y' = 1e-3
/// from y = 1000 up to t = 20, with the given bound on the steps.
std::size_t windowEvents(double MaxStep) {
  double Y = 1e3;
  EventGraph G("window");
  EventUnit &Go =
      G.addUnit(std::make_unique<oce::OdeBehavior>("go", ramp(Y, 1e-3)));
  G.start(Go);
  G.transition(Go,
               Condition::rising(
                   [](const oce::Clock &C) {
                     return oce::guard_and(C.Global - 5, 5.001 - C.Global);
                   },
                   "t >= 5 && t <= 5.001"),
               G.stop());
  G.options().MaxStep = MaxStep;
  G.simulate(0.0, 20.0, 1.0);
  if (!G.events().empty())
    EXPECT_NEAR(G.events()[0].Time, 5.0, 1e-12);
  return G.events().size();
}

TEST(EventArming, MaxStepBoundsTheTimeBetweenConditionSamples) {
  // The integrator's steps are seconds long here (y changes slowly and
  // smoothly): a window of 1 ms between two samples is not seen...
  EXPECT_EQ(windowEvents(std::numeric_limits<double>::infinity()), 0u);
  // ...unless the samples are at most 1 ms apart: 4 ms steps, 3 samples
  // inside each.
  EXPECT_EQ(windowEvents(4e-3), 1u);
  // A bound must be positive.
  EXPECT_THROW(windowEvents(0.0), oce::EventError);
  EXPECT_THROW(windowEvents(std::nan("")), oce::EventError);
  // A crossing and a re-crossing inside the first step of a kinematic unit
  // sampled every 10 s: x = sin t is above 0.9 for 0.90 s around pi / 2,
  // between the samples at 0 and 2.5, which do not bend towards it. With
  // MaxStep = 0.5 the samples are 0.125 apart and the first crossing, at
  // asin 0.9, is the event.
  auto FirstAbove = [](double Bound) {
    double X = 0;
    EventGraph G("sine");
    EventUnit &Swing = G.addUnit(std::make_unique<oce::KinematicBehavior>(
        "swing", [&X](const oce::Clock &C) { X = std::sin(C.Local); }, 10.0));
    G.start(Swing);
    G.transition(Swing,
                 Condition::rising([&X](const oce::Clock &) { return X - 0.9; },
                                   "x >= 0.9"),
                 G.stop());
    G.options().MaxStep = Bound;
    G.simulate(0.0, 20.0, 1.0);
    return G.events().empty() ? std::nan("") : G.events()[0].Time;
  };
  EXPECT_NEAR(FirstAbove(0.5), std::asin(0.9), 1e-13);
  EXPECT_FALSE(std::fabs(FirstAbove(std::numeric_limits<double>::infinity()) -
                         std::asin(0.9)) < 1e-6);
  // ...and large enough to move the time: 1e-18 s is below the resolution
  // of t = 1.
  EventGraph G("tiny");
  G.start(G.addUnit(std::make_unique<oce::KinematicBehavior>(
      "wait", [](const oce::Clock &) {}, 1.0)));
  G.options().MaxStep = 1e-18;
  try {
    G.simulate(1.0, 2.0, 1.0);
    ADD_FAILURE() << "no error";
  } catch (const oce::EventError &E) {
    EXPECT_NE(std::string(E.what()).find(
                  "'wait': options().MaxStep = 1.0000000000000001e-18 is too "
                  "small to advance from t = 1"),
              std::string::npos)
        << E.what();
  }
}

} // namespace
