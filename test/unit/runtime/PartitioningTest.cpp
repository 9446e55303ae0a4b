//===- PartitioningTest.cpp - Independent and sequenced subsystems --------===//

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/partitioning/IndependentSubsystems.h"
#include "oce/partitioning/SequencedSubsystems.h"
#include "oce/partitioning/ThreadPool.h"
#include "oce/sequencing/EventGraph.h"
#include "oce/structuring/Path.h"

#include "FallingBall.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using oce::Vector3;

TEST(ThreadPool, RunsTasksAndReturnsTheirResults) {
  oce::ThreadPool Pool(3);
  EXPECT_EQ(Pool.threads(), 3u);
  std::vector<std::future<int>> F;
  for (int I = 0; I < 100; ++I)
    F.push_back(Pool.submit([I] { return I * I; }));
  for (int I = 0; I < 100; ++I)
    EXPECT_EQ(F[I].get(), I * I);
}

TEST(ThreadPool, ATaskExceptionReachesItsFuture) {
  oce::ThreadPool Pool(2);
  auto F = Pool.submit([]() -> int { throw std::domain_error("no answer"); });
  EXPECT_THROW(F.get(), std::domain_error);
  EXPECT_EQ(Pool.submit([] { return 7; }).get(), 7); // the worker survived
}

TEST(ThreadPool, ZeroThreadsIsAnError) {
  EXPECT_THROW(oce::ThreadPool(0), oce::Error);
}

TEST(ThreadPool, TheDestructorFinishesQueuedTasks) {
  std::atomic<int> Done{0};
  {
    oce::ThreadPool Pool(1);
    for (int I = 0; I < 20; ++I)
      Pool.submit([&Done] {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ++Done;
      });
  }
  EXPECT_EQ(Done.load(), 20);
}

/// Two subsystems that each wait for the other to have started: they finish
/// only if they run at the same time (a sequential run would time out).
TEST(IndependentSubsystems, TwoThreadsSolveTwoSubsystemsAtOnce) {
  std::mutex M;
  std::condition_variable CV;
  int Started = 0;
  bool BothSeen[2] = {false, false};
  auto Meet = [&](int Me) {
    std::unique_lock<std::mutex> L(M);
    ++Started;
    CV.notify_all();
    BothSeen[Me] =
        CV.wait_for(L, std::chrono::seconds(20), [&] { return Started == 2; });
  };
  oce::IndependentSubsystems Parts;
  Parts.add("a", [&] { Meet(0); }).add("b", [&] { Meet(1); });
  oce::ThreadPool Pool(2);
  Parts.solve(Pool);
  EXPECT_TRUE(BothSeen[0]);
  EXPECT_TRUE(BothSeen[1]);
}

/// A box pendulum nailed at one end under gravity, released at an angle.
struct Pendulum {
  oce::ID_Box Box;
  oce::ID_Nail Nail{Vector3(0, 0, 0)};
  oce::ID_Point End;
  oce::Field_Force Gravity{Vector3(0, 0, -9.81)};
  oce::InverseDynamics System;
  Pendulum(double Length, double Angle)
      : Box(1.0, Vector3(Length, 0.05, 0.05),
            Vector3(Length / 2 * std::cos(Angle), 0,
                    -Length / 2 * std::sin(Angle))),
        End(Vector3(-Length / 2, 0, 0), Box) {
    Box.set_orientation(oce::Rotation::fromAxisAngle(Vector3(0, 1, 0), Angle));
    Box.add_force(Gravity);
    System.add_body(Box);
    System.PointToNail(Nail, End);
    System.setName("pendulum " + std::to_string(Length));
  }
};

std::vector<std::unique_ptr<Pendulum>> pendulums(int K) {
  std::vector<std::unique_ptr<Pendulum>> P;
  for (int I = 0; I < K; ++I)
    P.push_back(std::make_unique<Pendulum>(0.3 + 0.1 * I, 0.2 + 0.15 * I));
  return P;
}

std::vector<oce::StateArchive>
simulated(const std::vector<std::unique_ptr<Pendulum>> &P,
          oce::ThreadPool *Pool) {
  oce::IndependentSubsystems Parts;
  for (const auto &X : P)
    Parts.add(X->System);
  if (Pool)
    Parts.simulate(0.0, 2.0, 0.01, *Pool);
  else
    Parts.simulate(0.0, 2.0, 0.01);
  std::vector<oce::StateArchive> S;
  for (const auto &X : P)
    S.push_back(X->System.snapshot());
  return S;
}

TEST(IndependentSubsystems, ConcurrentStatesAreBitIdenticalToSequential) {
  auto Sequential = pendulums(5), Two = pendulums(5), Three = pendulums(5);
  std::vector<oce::StateArchive> S = simulated(Sequential, nullptr);
  oce::ThreadPool Pool2(2), Pool3(3);
  std::vector<oce::StateArchive> C2 = simulated(Two, &Pool2);
  std::vector<oce::StateArchive> C3 = simulated(Three, &Pool3);
  for (std::size_t I = 0; I < S.size(); ++I) {
    EXPECT_GT(S[I].size(), 0u);
    EXPECT_TRUE(S[I] == C2[I]) << "pendulum " << I << " on 2 threads";
    EXPECT_TRUE(S[I] == C3[I]) << "pendulum " << I << " on 3 threads";
    // The bodies moved: the comparison is of a real simulation.
    EXPECT_GT(std::fabs(Sequential[I]->Box.velocity().x()), 1e-3);
    EXPECT_EQ(Sequential[I]->Box.cm().x(), Two[I]->Box.cm().x());
    EXPECT_EQ(Sequential[I]->Box.cm().z(), Three[I]->Box.cm().z());
  }
  // Different pendulums do different things.
  EXPECT_FALSE(S[0] == S[1]);
}

/// A bouncing ball (fig. 6.3) with restitution E, from height H.
struct Bouncer {
  double Y, V = 0.0;
  int Bounces = 0;
  oce::EventGraph G;
  Bouncer(double H, double E) : Y(H), G("ball from " + std::to_string(H)) {
    oce::EventUnit &Fall = G.addUnit(std::make_unique<oce::OdeBehavior>(
        "fall", oce::testing::freeFall(*this)));
    oce::EventUnit &Bounce = G.addUnit(std::make_unique<oce::InstantBehavior>(
        "bounce", [this, E](const oce::Clock &) {
          V = -E * V;
          ++Bounces;
        }));
    G.start(Fall);
    G.transition(Fall,
                 oce::Condition::rising(
                     [this](const oce::Clock &) { return -Y; }, "y <= 0"),
                 Bounce);
    G.transition(Bounce, Fall);
  }
};

TEST(IndependentSubsystems, EventGraphsToo) {
  auto Balls = [] {
    std::vector<std::unique_ptr<Bouncer>> B;
    B.push_back(std::make_unique<Bouncer>(10.0, 0.9));
    B.push_back(std::make_unique<Bouncer>(5.0, 0.8));
    B.push_back(std::make_unique<Bouncer>(2.0, 0.9));
    return B;
  };
  auto A = Balls(), B = Balls();
  oce::IndependentSubsystems Seq, Conc;
  for (auto &X : A)
    Seq.add(X->G);
  for (auto &X : B)
    Conc.add(X->G);
  EXPECT_EQ(Seq.name(1), "ball from 5.000000");
  oce::ThreadPool Pool(2);
  Seq.simulate(0.0, 6.0, 0.05);
  Conc.simulate(0.0, 6.0, 0.05, Pool);
  for (std::size_t I = 0; I < A.size(); ++I) {
    EXPECT_GT(A[I]->Bounces, 0);
    EXPECT_EQ(A[I]->Bounces, B[I]->Bounces);
    EXPECT_EQ(A[I]->Y, B[I]->Y);
    EXPECT_EQ(A[I]->V, B[I]->V);
  }
}

TEST(IndependentSubsystems, FailuresAreReportedByNameAndTheOthersFinish) {
  for (bool Concurrent : {false, true}) {
    std::atomic<int> Finished{0};
    oce::IndependentSubsystems Parts;
    Parts.add("first", [&] { ++Finished; })
        .add("broken", []() { throw std::runtime_error("diverged"); })
        .add("third", [&](double, double, double) { ++Finished; })
        .add("odd", []() { throw 42; });
    oce::ThreadPool Pool(2);
    try {
      if (Concurrent)
        Parts.simulate(0, 1, 0.1, Pool);
      else
        Parts.simulate(0, 1, 0.1);
      ADD_FAILURE() << "no exception";
    } catch (const oce::SubsystemError &E) {
      std::string What = E.what();
      EXPECT_NE(What.find("2 of 4"), std::string::npos) << What;
      EXPECT_NE(What.find("'broken': diverged"), std::string::npos) << What;
      EXPECT_NE(What.find("'odd': an exception that is not"), std::string::npos)
          << What;
      ASSERT_EQ(E.failures().size(), 2u);
      EXPECT_EQ(E.failures()[0].Subsystem, "broken");
      EXPECT_THROW(std::rethrow_exception(E.failures()[0].Exception),
                   std::runtime_error);
    }
    EXPECT_EQ(Finished.load(), 2);
  }
}

TEST(IndependentSubsystems, AnInverseDynamicsFailureNamesTheSystem) {
  Pendulum P(0.5, 0.3);
  oce::InverseDynamics Empty; // no bodies: its simulate refuses
  Empty.setName("empty");
  oce::IndependentSubsystems Parts;
  Parts.add(P.System).add(Empty);
  EXPECT_EQ(Parts.name(1), "InverseDynamics 'empty'");
  oce::ThreadPool Pool(2);
  try {
    Parts.simulate(0.0, 0.5, 0.1, Pool);
    ADD_FAILURE() << "no exception";
  } catch (const oce::SubsystemError &E) {
    EXPECT_NE(std::string(E.what()).find(
                  "'InverseDynamics 'empty'': InverseDynamics: no bodies"),
              std::string::npos)
        << E.what();
  }
  EXPECT_EQ(P.System.time(), 0.5); // the other one finished
}

TEST(IndependentSubsystems, BadInputIsAClearError) {
  oce::IndependentSubsystems Parts;
  Parts.add("a", [] {});
  EXPECT_THROW(Parts.add("a", [] {}), oce::Error);
  EXPECT_THROW(Parts.add("", [] {}), oce::Error);
  EXPECT_THROW(Parts.add("empty", std::function<void()>()), oce::Error);
  EXPECT_THROW(Parts.simulate(1.0, 0.0, 0.1), oce::Error);
  EXPECT_THROW(Parts.simulate(0.0, 1.0, 0.0), oce::Error);
  EXPECT_THROW(Parts.simulate(0.0, NAN, 0.1), oce::Error);
}

TEST(IndependentSubsystems, NestedPartitioningOnTheSamePoolRunsInline) {
  oce::ThreadPool Pool(1); // one worker: waiting on it from it would hang
  std::atomic<int> Inner{0};
  oce::IndependentSubsystems Outer;
  Outer.add("outer", [&] {
    oce::IndependentSubsystems In;
    In.add("x", [&] { ++Inner; }).add("y", [&] { ++Inner; });
    In.solve(Pool);
  });
  Outer.solve(Pool);
  EXPECT_EQ(Inner.load(), 2);
}

/// A stage's result: an object to move along a path, and how it went.
struct Scene : oce::OCE_Object {
  Vector3 From, To;
  Scene(Vector3 F, Vector3 T) : From(F), To(T) {}
  void save(oce::StateArchive &) const override {}
  void restore(oce::StateArchive &) override {}
};
struct Motion : oce::OCE_Object {
  std::vector<Vector3> Samples;
  void save(oce::StateArchive &) const override {}
  void restore(oce::StateArchive &) override {}
  std::string typeName() const override { return "Motion"; }
};

/// Path, then a motion on it at constant speed (the shape of fig. 5.3).
oce::SequencedSubsystems pathThenMotion(std::vector<int> *Order = nullptr) {
  oce::SequencedSubsystems Plan;
  Plan.add<Scene>("path",
                  [](const Scene &S) {
                    Vector3 Mid = (S.From + S.To) / 2 + Vector3(0, 0, 1);
                    return oce::LinPath({S.From, Mid, S.To}, {0, 1, 2});
                  })
      .add<oce::LinPath>("motion", [Order](const oce::LinPath &P) {
        if (Order)
          Order->push_back(static_cast<int>(P.position(0).x()));
        auto M = std::make_unique<Motion>();
        for (int I = 0; I <= 20; ++I)
          M->Samples.push_back(P.position(0.1 * I));
        return M;
      });
  return Plan;
}

TEST(SequencedSubsystems, EachStageConsumesThePreviousResult) {
  oce::SequencedSubsystems Plan = pathThenMotion();
  Scene S(Vector3(0, 0, 0), Vector3(2, 0, 0));
  oce::SequencedResult R = Plan.solve(S);
  const oce::LinPath &Path = R.stage<oce::LinPath>(0);
  EXPECT_DOUBLE_EQ(Path.length(), 2 * std::sqrt(2.0));
  const Motion &M = R.final<Motion>();
  ASSERT_EQ(M.Samples.size(), 21u);
  EXPECT_EQ(M.Samples[10].z(), 1.0); // the path's middle point at t = 1
  EXPECT_EQ(M.Samples[20].x(), 2.0);
  EXPECT_THROW(R.stage<Scene>(1), oce::Error);
  EXPECT_THROW(R.stage<Motion>(5), oce::Error);
}

TEST(SequencedSubsystems, ThePipelineGivesTheSequentialResultsInOrder) {
  std::vector<Scene> Scenes;
  for (int I = 0; I < 7; ++I)
    Scenes.emplace_back(Vector3(I, 0, 0), Vector3(I + 1, I, 0));
  std::vector<const oce::OCE_Object *> In;
  for (const Scene &S : Scenes)
    In.push_back(&S);
  std::vector<int> OrderSeq, OrderPipe;
  oce::SequencedSubsystems Seq = pathThenMotion(&OrderSeq),
                           Pipe = pathThenMotion(&OrderPipe);
  oce::ThreadPool Pool(2);
  std::vector<oce::SequencedResult> A = Seq.solve(In), B = Pipe.solve(In, Pool);
  ASSERT_EQ(A.size(), 7u);
  ASSERT_EQ(B.size(), 7u);
  for (std::size_t I = 0; I < A.size(); ++I) {
    const auto &MA = A[I].final<Motion>(), &MB = B[I].final<Motion>();
    ASSERT_EQ(MA.Samples.size(), MB.Samples.size());
    for (std::size_t J = 0; J < MA.Samples.size(); ++J)
      EXPECT_TRUE(MA.Samples[J] == MB.Samples[J]);
  }
  // The motion stage saw the inputs in order, both ways.
  EXPECT_EQ(OrderSeq, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(OrderPipe, OrderSeq);
}

TEST(SequencedSubsystems, AWrongInputOrAFailureNamesTheStage) {
  oce::SequencedSubsystems Plan = pathThenMotion();
  Motion NotAScene;
  try {
    Plan.solve(NotAScene);
    ADD_FAILURE() << "no exception";
  } catch (const oce::SubsystemError &E) {
    std::string What = E.what();
    EXPECT_NE(What.find("stage 'path' of input 0"), std::string::npos) << What;
    EXPECT_NE(What.find("stage 'path' needs a (anonymous namespace)::Scene, "
                        "not Motion"),
              std::string::npos)
        << What;
  }
  oce::SequencedSubsystems Failing;
  Failing.add<Scene>(
      "path", [](const Scene &) -> std::unique_ptr<Motion> { return nullptr; });
  Scene S(Vector3(), Vector3(1, 0, 0));
  EXPECT_THROW(Failing.solve(S), oce::SubsystemError);
  oce::SequencedSubsystems Empty;
  EXPECT_THROW(Empty.solve(S), oce::Error);
  EXPECT_THROW(Plan.solve(std::vector<const oce::OCE_Object *>{nullptr}),
               oce::Error);
  EXPECT_THROW(Plan.add<Scene>("path", [](const Scene &S) { return S; }),
               oce::Error);
}

} // namespace
