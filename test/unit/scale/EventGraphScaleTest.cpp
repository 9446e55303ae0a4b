//===- EventGraphScaleTest.cpp - An event graph of 10,000 units -----------===//
//
// Issue 9, item 5: a graph of 10,000 units is built, checked and run, and
// its answer is the closed form. The units pass a token round a ring: the
// token oscillates, x'' = -pi^2 x from x = -1 at rest (x = -cos(pi t)); an
// ODE unit runs until x next rises through 0 (t = 0.5, 2.5, 4.5, ...), then a
// zero-time unit counts the pass and hands over to the next ODE unit
// (RingToken.h). The same ring written in the eventgraph syntax goes through
// ocepp in EventGraphRing (generate_ring.py).
// A graph whose building, checking or running visited every unit at every
// unit would take minutes here (bench/sequencing/EventGraphScaleBench.cpp
// measures it; docs/performance.md).
//
//===----------------------------------------------------------------------===//

#include "RingCheck.h"

#include "oce/sequencing/EventGraph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

using oce::Condition;
using oce::EventGraph;
using oce::EventUnit;

TEST(EventGraphScale, ARingOfTenThousandUnitsPassesItsToken) {
  constexpr int Units = 10000, Laps = 2;
  constexpr long Pairs = Units / 2;
  Token K;
  EventGraph G("ring");
  std::vector<EventUnit *> Run, Pass;
  for (int I = 0; I < Pairs; ++I) {
    Run.push_back(&G.addUnit(std::make_unique<oce::OdeBehavior>(
        "run" + std::to_string(I), K.oscillator())));
    Pass.push_back(&G.addUnit(std::make_unique<oce::InstantBehavior>(
        "pass" + std::to_string(I), [&K](const oce::Clock &) { ++K.passes; })));
  }
  G.start(*Run[0]);
  for (int I = 0; I < Pairs; ++I) {
    G.transition(
        *Run[I],
        Condition::rising([&K](const oce::Clock &) { return K.x; }, "x >= 0"),
        *Pass[I]);
    if (I + 1 < Pairs) {
      G.transition(*Pass[I], *Run[I + 1]);
      continue;
    }
    // The last pass closes the ring, or stops after the last lap.
    G.transition(
        *Pass[I],
        Condition::discrete(
            [&K](const oce::Clock &) { return K.passes == Laps * Pairs; },
            "laps done"),
        G.stop());
    G.transition(*Pass[I], *Run[0]);
  }
  checkRing(G, K, Pairs, Laps);
}

TEST(EventGraphScale, TenThousandZeroTimeUnitsInOneInstant) {
  // A chain of zero-time units joined by unconditional transitions: the
  // check for zero-time cycles walks it to its end (10,000 deep), and the
  // run takes 10,000 zero-time transitions at t = 0, the default bound.
  constexpr int Units = 10000;
  long Count = 0;
  EventGraph G("chain");
  std::vector<EventUnit *> U;
  for (int I = 0; I < Units; ++I)
    U.push_back(&G.addUnit(std::make_unique<oce::InstantBehavior>(
        "u" + std::to_string(I),
        [&Count, I](const oce::Clock &) { Count += I + 1; })));
  G.start(*U[0]);
  for (int I = 0; I + 1 < Units; ++I)
    G.transition(*U[I], *U[I + 1]);
  G.transition(*U[Units - 1], G.stop());
  ASSERT_EQ(G.options().MaxZeroTimeTransitions, Units);
  ASSERT_NO_THROW(G.validate());

  G.simulate(0.0, 1.0, 0.5);

  EXPECT_TRUE(G.stopped());
  EXPECT_EQ(G.time(), 0.0);
  EXPECT_EQ(Count, long(Units) * (Units + 1) / 2);
  ASSERT_EQ(G.events().size(), std::size_t(Units));
  EXPECT_EQ(G.events().back().From, "u" + std::to_string(Units - 1));
  EXPECT_EQ(G.events().back().To, "stop");

  // Closing the chain into a ring is a zero-time cycle, named from the
  // unit where it closes.
  G.transition(*U[Units - 1], *U[0]);
  try {
    G.validate();
    FAIL() << "a zero-time cycle passed validate()";
  } catch (const oce::EventError &E) {
    const std::string M = E.what();
    EXPECT_NE(M.find("zero-time cycle with no condition: u0 -> u1 -> "),
              std::string::npos)
        << M;
    EXPECT_NE(M.find("u9999 -> u0"), std::string::npos) << M;
  }
}

TEST(EventGraphScale, DuplicateNamesAreFoundAmongManyUnits) {
  EventGraph G("names");
  for (int I = 0; I < 10000; ++I)
    G.addUnit(std::make_unique<oce::InstantBehavior>(
        "u" + std::to_string(I), [](const oce::Clock &) {}));
  try {
    G.addUnit(std::make_unique<oce::InstantBehavior>(
        "u4711", [](const oce::Clock &) {}));
    FAIL() << "a second unit u4711 was accepted";
  } catch (const oce::EventError &E) {
    EXPECT_NE(std::string(E.what()).find("two units named 'u4711'"),
              std::string::npos)
        << E.what();
  }
}

} // namespace
