//===- EventGraphTest.cpp - Event location against closed forms -----------===//

#include "oce/sequencing/EventGraph.h"

#include "FallingBall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

using oce::Condition;
using oce::EventGraph;
using oce::EventUnit;

using oce::testing::freeFall;
using oce::testing::Gravity;

struct Ball {
  double Y = 10.0, V = 0.0;
};

/// The thesis's fig. 6.3: fall, a zero-time momentum transfer, fall again.
struct Bouncing {
  Ball B;
  EventGraph G{"bouncing"};
  EventUnit *Fall, *Bounce;
  explicit Bouncing(double Restitution, double Height = 10.0) {
    B.Y = Height;
    Fall = &G.addUnit(std::make_unique<oce::OdeBehavior>("fall", freeFall(B)));
    Bounce = &G.addUnit(std::make_unique<oce::InstantBehavior>(
        "bounce",
        [this, Restitution](const oce::Clock &) { B.V = -Restitution * B.V; }));
    G.start(*Fall);
    G.transition(*Fall,
                 Condition::rising([this](const oce::Clock &) { return -B.Y; },
                                   "y <= 0"),
                 *Bounce);
    G.transition(*Bounce, *Fall);
  }
  std::vector<double> impacts() const {
    std::vector<double> T;
    for (const oce::EventRecord &R : G.events())
      if (R.From == "fall" && R.To == "bounce")
        T.push_back(R.Time);
    return T;
  }
};

/// Impact k (0-based) of a ball dropped from H with restitution E.
double impactTime(int K, double H, double E) {
  double T1 = std::sqrt(2 * H / Gravity);
  double T = T1;
  for (int I = 1; I <= K; ++I)
    T += 2 * std::pow(E, I) * T1;
  return T;
}

TEST(EventGraph, BouncingBallImpactsMatchTheClosedForm) {
  Bouncing S(0.9);
  // Before the accumulation point, 19 t1 = 27.1 s (after it: a Zeno error).
  S.G.simulate(0.0, 24.5, 1.0 / 30);
  std::vector<double> T = S.impacts();
  ASSERT_GE(T.size(), 20u);
  for (int K = 0; K < 20; ++K)
    EXPECT_NEAR(T[K] / impactTime(K, 10.0, 0.9), 1.0, 1e-10) << "impact " << K;
  // Each bounce starts from the state just before the impact.
  EXPECT_FALSE(S.G.stopped());
}

TEST(EventGraph, LocatingAnEventCostsFewConditionEvaluations) {
  Bouncing S(0.9);
  S.G.simulate(0.0, 20.0, 0.1);
  const oce::EventStatistics &St = S.G.statistics();
  ASSERT_GE(St.Events, 10);
  double PerEvent = static_cast<double>(St.LocationEvaluations) /
                    static_cast<double>(S.impacts().size());
  EXPECT_LE(PerEvent, 20.0);
}

TEST(EventGraph, ZenoAccumulationMovesToTheDeclaredUnit) {
  Bouncing S(0.5);
  EventUnit &Rest = S.G.addUnit(std::make_unique<oce::KinematicBehavior>(
      "rest", [&S](const oce::Clock &) {
        S.B.Y = 0;
        S.B.V = 0;
      }));
  S.G.onZeno(*S.Fall, Rest);
  S.G.simulate(0.0, 5.0, 0.1);
  const std::vector<oce::EventRecord> &E = S.G.events();
  ASSERT_FALSE(E.empty());
  auto It = std::find_if(E.begin(), E.end(),
                         [](const oce::EventRecord &R) { return R.Zeno; });
  ASSERT_NE(It, E.end());
  double Accumulation = 3.0 * std::sqrt(2 * 10.0 / Gravity);
  EXPECT_NEAR(It->Time / Accumulation, 1.0, 1e-9);
  EXPECT_EQ(It->To, "rest");
  EXPECT_EQ(S.G.current()->name(), "rest");
  EXPECT_EQ(S.B.Y, 0.0);
}

TEST(EventGraph, EachSeriesOfEventsIsJudgedOnItsOwn) {
  // Six bounces, then the ball is carried up for 20 s and dropped again:
  // never seven bounces in a row, so never an accumulation. The earlier
  // series must not count towards the next one.
  Bouncing S(0.5);
  int Bounces = 0;
  S.G.onEvent([&Bounces](const oce::EventRecord &R) {
    if (R.To == "bounce")
      ++Bounces;
  });
  EventUnit &Carry = S.G.addUnit(std::make_unique<oce::KinematicBehavior>(
      "carry", [&S](const oce::Clock &) {
        S.B.Y = 10.0;
        S.B.V = 0;
      }));
  EventUnit &Drop = S.G.addUnit(std::make_unique<oce::InstantBehavior>(
      "drop", [&Bounces](const oce::Clock &) { Bounces = 0; }));
  S.G.transition(*S.Fall,
                 Condition::discrete(
                     [&Bounces](const oce::Clock &) { return Bounces >= 6; },
                     "six bounces"),
                 Carry);
  S.G.transition(Carry, Condition::after(20.0), Drop);
  S.G.transition(Drop, *S.Fall);
  EXPECT_NO_THROW(S.G.simulate(0.0, 73.0, 0.5));
  EXPECT_EQ(S.impacts().size(), 18u); // three series of six
}

TEST(EventGraph, ZenoWithNowhereToGoNamesTheCycleAndTime) {
  Bouncing S(0.5);
  try {
    S.G.simulate(0.0, 5.0, 0.1);
    FAIL() << "no error";
  } catch (const oce::EventError &Err) {
    std::string M = Err.what();
    EXPECT_NE(M.find("Zeno"), std::string::npos) << M;
    EXPECT_NE(M.find("fall -> bounce -> fall"), std::string::npos) << M;
    EXPECT_NE(M.find("t = 4.28"), std::string::npos) << M;
  }
}

/// A relay with a hysteresis of 1e-11 around x = 0: once x reaches it, the
/// two units switch every 2e-11 s (chattering).
struct Relay {
  double X = -1.0;
  EventGraph G{"relay"};
  EventUnit *Up, *Down;
  static oce::OdeModel drive(double &X, double Speed) {
    oce::OdeModel M;
    M.Size = 1;
    M.Get = [&X](Eigen::VectorXd &Y) { Y << X; };
    M.Set = [&X](const Eigen::VectorXd &Y) { X = Y[0]; };
    M.F = [Speed](double, const Eigen::VectorXd &, Eigen::VectorXd &D) {
      D << Speed;
    };
    return M;
  }
  Relay() {
    Up = &G.addUnit(std::make_unique<oce::OdeBehavior>("up", drive(X, 1.0)));
    Down =
        &G.addUnit(std::make_unique<oce::OdeBehavior>("down", drive(X, -1.0)));
    G.start(*Up);
    G.transition(
        *Up,
        Condition::rising([this](const oce::Clock &) { return X - 1e-11; },
                          "x >= e"),
        *Down);
    G.transition(
        *Down,
        Condition::falling([this](const oce::Clock &) { return X + 1e-11; },
                           "x <= -e"),
        *Up);
  }
};

TEST(EventGraph, ChatteringMovesToTheDeclaredUnit) {
  Relay R;
  EventUnit &Slide = R.G.addUnit(std::make_unique<oce::KinematicBehavior>(
      "slide", [&R](const oce::Clock &) { R.X = 0; }));
  R.G.onZeno(*R.Up, Slide);
  R.G.simulate(0.0, 2.0, 0.1);
  ASSERT_EQ(R.G.current()->name(), "slide");
  const oce::EventRecord &Last = R.G.events().back();
  EXPECT_TRUE(Last.Zeno);
  EXPECT_NEAR(Last.Time, 1.0, 1e-8);
  EXPECT_EQ(R.X, 0.0);
}

TEST(EventGraph, ChatteringWithNowhereToGoIsAnError) {
  Relay R;
  try {
    R.G.simulate(0.0, 2.0, 0.1);
    FAIL() << "no error";
  } catch (const oce::EventError &E) {
    EXPECT_NE(std::string(E.what()).find("chattering"), std::string::npos)
        << E.what();
  }
}

TEST(EventGraph, FramesDoNotChangeTheStates) {
  // The state at t = 0, 0.2, 0.4, ... is the same for every frame step.
  std::vector<std::vector<double>> Runs;
  for (double Dt : {0.2, 0.1, 0.05, 0.025}) {
    Bouncing S(0.8);
    std::vector<double> Ys;
    int Every = static_cast<int>(std::lround(0.2 / Dt));
    int K = 0;
    S.G.simulate(0.0, 8.0, Dt, [&](double) {
      if (K++ % Every == 0)
        Ys.push_back(S.B.Y);
    });
    Runs.push_back(Ys);
  }
  for (std::size_t R = 1; R < Runs.size(); ++R) {
    ASSERT_EQ(Runs[R].size(), Runs[0].size());
    for (std::size_t I = 0; I < Runs[0].size(); ++I)
      EXPECT_EQ(Runs[R][I], Runs[0][I]) << "run " << R << " frame " << I;
  }
}

/// Peaks of y = sin t above 0.9999 over ten periods, found with the given
/// number of condition samples per step; the state at each located event.
std::vector<double> peaksAbove(int SamplesPerStep) {
  // y = sin t, with loose tolerances (long steps); y >= 0.9999 holds only
  // for |t - pi/2 - 2 pi k| < 0.0141: a step jumps over both crossings.
  struct Osc {
    double Y = 0, V = 1;
  } O;
  oce::OdeModel M;
  M.Size = 2;
  M.Tolerance = 1e-6;
  M.Get = [&O](Eigen::VectorXd &Y) { Y << O.Y, O.V; };
  M.Set = [&O](const Eigen::VectorXd &Y) {
    O.Y = Y[0];
    O.V = Y[1];
  };
  M.F = [](double, const Eigen::VectorXd &Y, Eigen::VectorXd &D) {
    D << Y[1], -Y[0];
  };
  EventGraph G("peaks");
  EventUnit &Swing =
      G.addUnit(std::make_unique<oce::OdeBehavior>("swing", std::move(M)));
  int Peaks = 0;
  EventUnit &Count = G.addUnit(std::make_unique<oce::InstantBehavior>(
      "count", [&Peaks](const oce::Clock &) { ++Peaks; }));
  G.start(Swing);
  G.transition(Swing,
               Condition::rising(
                   [&O](const oce::Clock &) { return O.Y - 0.9999; }, "peak"),
               Count);
  G.transition(Count, Swing);
  std::vector<double> AtEvent;
  G.onEvent([&](const oce::EventRecord &R) {
    if (R.To == "count")
      AtEvent.push_back(O.Y);
  });
  G.options().SamplesPerStep = SamplesPerStep;
  G.simulate(0.0, 10 * 2 * M_PI, 0.5);
  // y = sin t peaks at pi/2 + 2 pi k: ten peaks, each located where the
  // integrated y is 0.9999 (the integrator's own phase error over ten
  // periods is ~1e-3, so compare with the located state, not sin t).
  EXPECT_EQ(static_cast<std::size_t>(Peaks), AtEvent.size());
  return AtEvent;
}

TEST(EventGraph, TwoCrossingsInsideOneStepAreNotMissed) {
  std::vector<double> AtEvent = peaksAbove(3);
  ASSERT_EQ(AtEvent.size(), 10u);
  for (double Y : AtEvent)
    EXPECT_NEAR(Y, 0.9999, 1e-12);
  // The steps are longer than the window above 0.9999 (0.028 wide): looking
  // only at step ends, as CVODE's own root finding does, misses peaks.
  EXPECT_LT(peaksAbove(0).size(), 10u);
}

TEST(EventGraph, SimultaneousConditionsFireAsOneSetInPriority) {
  double X = 0;
  EventGraph G("line");
  EventUnit &Move = G.addUnit(std::make_unique<oce::KinematicBehavior>(
      "move", [&X](const oce::Clock &C) { X = 0.5 * C.Local; }, 0.3));
  EventUnit &A = G.addUnit(
      std::make_unique<oce::KinematicBehavior>("a", [](const oce::Clock &) {}));
  EventUnit &B = G.addUnit(
      std::make_unique<oce::KinematicBehavior>("b", [](const oce::Clock &) {}));
  G.start(Move);
  G.transition(
      Move,
      Condition::rising([&X](const oce::Clock &) { return X - 1; }, "x >= 1"),
      A);
  G.transition(Move,
               Condition::rising([&X](const oce::Clock &) { return 2 * X - 2; },
                                 "2x >= 2"),
               B);
  G.simulate(0.0, 3.0, 0.5);
  ASSERT_EQ(G.events().size(), 1u);
  const oce::EventRecord &R = G.events()[0];
  EXPECT_NEAR(R.Time, 2.0, 1e-13);
  EXPECT_EQ(R.To, "a");
  ASSERT_EQ(R.Simultaneous.size(), 2u);
  EXPECT_EQ(R.Simultaneous[1], "2x >= 2");
}

TEST(EventGraph, AConditionAtZeroWhenAUnitStartsIsNotAnEvent) {
  // The ball starts on the floor moving up: y <= 0 holds at t = 0 but only
  // the landing later is an event.
  Bouncing S(0.5);
  S.B.Y = 0.0;
  S.B.V = 5.0;
  S.G.simulate(0.0, 1.5, 0.1);
  std::vector<double> T = S.impacts();
  ASSERT_GE(T.size(), 1u);
  EXPECT_NEAR(T[0], 2 * 5.0 / Gravity, 1e-12);
}

TEST(EventGraph, NoDoubleFiringAfterAReset) {
  // A reset that leaves the ball moving down (restitution 0: it stops on
  // the floor) must not fire y <= 0 again and again.
  Bouncing S(0.0, 1.0);
  S.G.simulate(0.0, 2.0, 0.1);
  EXPECT_EQ(S.impacts().size(), 1u);
}

/// A body moving at constant speed, stepped by the user's own stepper.
class Slider : public oce::OCE_Object {
public:
  double X = 0, V = 0.3;
  void save(oce::StateArchive &Out) const override {
    Out.write(X);
    Out.write(V);
  }
  void restore(oce::StateArchive &In) override {
    X = In.readReal();
    V = In.readReal();
  }
};

TEST(EventGraph, BehaviorsWithoutDenseOutputAreResimulated) {
  Slider S;
  EventGraph G("slide");
  auto Stepper = std::make_unique<oce::SteppedBehavior>(
      "slide", [&S](const oce::Clock &, double Dt) { S.X += S.V * Dt; }, 0.25,
      std::vector<oce::OCE_Object *>{&S});
  oce::SteppedBehavior *Raw = Stepper.get();
  EventUnit &Slide = G.addUnit(std::move(Stepper));
  EventUnit &Halt = G.addUnit(std::make_unique<oce::KinematicBehavior>(
      "halt", [](const oce::Clock &) {}));
  G.start(Slide);
  G.transition(
      Slide,
      Condition::rising([&S](const oce::Clock &) { return S.X - 1; }, "x >= 1"),
      Halt);
  G.simulate(0.0, 5.0, 1.0);
  ASSERT_EQ(G.events().size(), 1u);
  EXPECT_NEAR(G.events()[0].Time, 1.0 / 0.3, 1e-12);
  EXPECT_NEAR(S.X, 1.0, 1e-12);
  EXPECT_GT(Raw->resimulations(), 0);
}

TEST(EventGraph, NestedGraphsArePreemptedByTheOuterGraph) {
  Bouncing Inner(0.9);
  EventGraph Outer("outer");
  Ball &B = Inner.B;
  // The inner graph is a behavior of the outer one: it is owned by the
  // test, so wrap it in a forwarding unit.
  struct Nested : oce::Behavior {
    EventGraph &G;
    explicit Nested(EventGraph &G) : Behavior("bouncing"), G(G) {}
    Kind kind() const override { return Kind::Graph; }
    void enter(double T) override {
      Behavior::enter(T);
      G.enter(T);
    }
    double step(double T) override { return G.step(T); }
    void setState(double T) override { G.setState(T); }
    void truncate(double T) override { G.truncate(T); }
    bool completed() const override { return G.completed(); }
  };
  EventUnit &Play = Outer.addUnit(std::make_unique<Nested>(Inner.G));
  double Frozen = 0;
  EventUnit &Freeze = Outer.addUnit(std::make_unique<oce::KinematicBehavior>(
      "freeze", [&](const oce::Clock &) { B.Y = Frozen; }));
  Outer.start(Play);
  Outer.transition(Play, Condition::at(2.5), Freeze);
  Outer.simulate(0.0, 4.0, 0.5, [&](double T) {
    if (T <= 2.5)
      Frozen = B.Y;
  });
  ASSERT_FALSE(Outer.events().empty());
  EXPECT_NEAR(Outer.events().back().Time, 2.5, 1e-13);
  EXPECT_EQ(Outer.current()->name(), "freeze");
  // The first impact happened inside, before the outer event.
  ASSERT_FALSE(Inner.impacts().empty());
  EXPECT_NEAR(Inner.impacts()[0], impactTime(0, 10.0, 0.9), 1e-12);
}

TEST(EventGraph, TheThesisConnectForm) {
  Bouncing Ref(0.9);
  Ref.G.simulate(0.0, 5.0, 0.5);

  Ball B;
  EventUnit Fall("fall",
                 std::make_unique<oce::OdeBehavior>("fall", freeFall(B)));
  EventUnit Bounce(
      "bounce", std::make_unique<oce::InstantBehavior>(
                    "bounce", [&B](const oce::Clock &) { B.V = -0.9 * B.V; }));
  Fall.addEvent(
      Condition::rising([&B](const oce::Clock &) { return -B.Y; }, "y <= 0"));
  EventGraph G;
  G.start(Fall);
  G.connect(Fall, Bounce);
  G.connect(Bounce, Fall);
  G.simulate(0.0, 5.0, 0.5);
  ASSERT_EQ(G.events().size(), Ref.G.events().size());
  for (std::size_t I = 0; I < G.events().size(); ++I)
    EXPECT_EQ(G.events()[I].Time, Ref.G.events()[I].Time);
}

TEST(EventGraph, TerminationEventStopsTheSimulation) {
  Bouncing S(0.9);
  S.G.transition(*S.Fall, Condition::at(3.0), S.G.stop());
  double Last = 0;
  S.G.simulate(0.0, 10.0, 0.5, [&Last](double T) { Last = T; });
  EXPECT_TRUE(S.G.stopped());
  EXPECT_NEAR(S.G.time(), 3.0, 1e-13);
  EXPECT_EQ(Last, 3.0);
  EXPECT_EQ(S.G.events().back().To, "stop");
}

TEST(EventGraph, ValidateRejectsBadGraphs) {
  auto Instant = [](const char *N) {
    return std::make_unique<oce::InstantBehavior>(N, [](const oce::Clock &) {});
  };
  {
    EventGraph G("cycle");
    EventUnit &A = G.addUnit(Instant("a"));
    EventUnit &B = G.addUnit(Instant("b"));
    G.start(A);
    G.transition(A, B);
    G.transition(B, A);
    EXPECT_THROW(
        {
          try {
            G.validate();
          } catch (const oce::EventError &E) {
            EXPECT_NE(std::string(E.what()).find("a -> b -> a"),
                      std::string::npos)
                << E.what();
            throw;
          }
        },
        oce::EventError);
  }
  {
    EventGraph G("unreachable");
    EventUnit &A = G.addUnit(Instant("a"));
    G.addUnit(Instant("island"));
    G.start(A);
    G.transition(A, G.stop());
    EXPECT_THROW(G.validate(), oce::EventError);
  }
  {
    EventGraph G("dead end");
    EventUnit &A = G.addUnit(Instant("a"));
    G.start(A);
    EXPECT_THROW(G.validate(), oce::EventError);
  }
  {
    EventGraph G("none");
    EXPECT_THROW(G.validate(), oce::EventError);
  }
}

TEST(EventGraph, ZeroTimeCyclesAreBoundedAtRunTime) {
  // Guarded by conditions that always hold: not caught statically.
  EventGraph G("spin");
  auto Instant = [](const char *N) {
    return std::make_unique<oce::InstantBehavior>(N, [](const oce::Clock &) {});
  };
  EventUnit &A = G.addUnit(Instant("a"));
  EventUnit &B = G.addUnit(Instant("b"));
  auto Yes =
      Condition::discrete([](const oce::Clock &) { return true; }, "yes");
  G.start(A);
  G.transition(A, Yes, B);
  G.transition(B, Yes, A);
  G.options().MaxZeroTimeTransitions = 100;
  EXPECT_THROW(G.simulate(0.0, 1.0, 0.1), oce::EventError);
}

TEST(EventGraph, ANaNConditionIsAnErrorNamingIt) {
  Ball B;
  EventGraph G("nan");
  EventUnit &Fall =
      G.addUnit(std::make_unique<oce::OdeBehavior>("fall", freeFall(B)));
  G.start(Fall);
  G.transition(Fall,
               Condition::rising(
                   [](const oce::Clock &C) {
                     return C.Global > 0.5 ? std::nan("") : -1.0;
                   },
                   "broken"),
               G.stop());
  try {
    G.simulate(0.0, 1.0, 0.1);
    FAIL() << "no error";
  } catch (const oce::EventError &E) {
    std::string M = E.what();
    EXPECT_NE(M.find("'broken'"), std::string::npos) << M;
    EXPECT_NE(M.find("NaN"), std::string::npos) << M;
    EXPECT_NE(M.find("'fall'"), std::string::npos) << M;
  }
}

/// y' = -y from 1 over 20 time constants, as one ODE behavior.
oce::OdeModel decay(double &Y) {
  oce::OdeModel M;
  M.Size = 1;
  M.Get = [&Y](Eigen::VectorXd &S) { S << Y; };
  M.Set = [&Y](const Eigen::VectorXd &S) { Y = S[0]; };
  M.F = [](double, const Eigen::VectorXd &S, Eigen::VectorXd &D) {
    D << -S[0];
  };
  M.Tolerance = 1e-8;
  return M;
}

long behaviorSteps(const oce::OdeModel &M) {
  EventGraph G("decay");
  auto B = std::make_unique<oce::OdeBehavior>("decay", M);
  oce::OdeBehavior *Raw = B.get();
  G.start(G.addUnit(std::move(B)));
  G.simulate(0.0, 20.0, 1.0);
  return Raw->statistics().Steps;
}

TEST(EventGraph, OdeBehaviorsTakePerComponentAbsoluteTolerances) {
  double Y = 1.0;
  long Scalar = behaviorSteps(decay(Y));
  // An absolute tolerance of 1e-3 on y: far fewer steps once y is small,
  // exactly the steps GenericOde takes with the same tolerances.
  Y = 1.0;
  oce::OdeModel Loose = decay(Y);
  Loose.AbsoluteTolerances = Eigen::VectorXd::Constant(1, 1e-3);
  long Vector = behaviorSteps(Loose);
  EXPECT_LT(Vector, Scalar);
  Y = 1.0;
  oce::GenericOde Direct(oce::OdeMethod::Adams, 1, 0.0, Loose.F, 1e-8);
  Direct.setTolerances(1e-8, Loose.AbsoluteTolerances);
  Eigen::VectorXd S(1);
  S << 1.0;
  while (Direct.x() < 20.0)
    Direct.step(20.0, S);
  EXPECT_EQ(Vector, Direct.statistics().Steps);
  // One tolerance per component, each positive.
  oce::OdeModel Wrong = decay(Y);
  Wrong.AbsoluteTolerances = Eigen::VectorXd::Constant(2, 1e-3);
  EXPECT_THROW(oce::OdeBehavior("decay", Wrong), oce::EventError);
  Wrong.AbsoluteTolerances = Eigen::VectorXd::Constant(1, 0.0);
  EXPECT_THROW(oce::OdeBehavior("decay", Wrong), oce::EventError);
}

} // namespace
