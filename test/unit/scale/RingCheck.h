//===- RingCheck.h - The ring's events against the closed form --*- C++ -*-===//
#ifndef OCE_TEST_SCALE_RINGCHECK_H
#define OCE_TEST_SCALE_RINGCHECK_H

#include "RingToken.h"

#include <gtest/gtest.h>

#include <string>

/// Runs the ring \p G of \p Pairs ODE and zero-time units for \p Laps laps
/// and checks every event against the closed form.
inline void checkRing(oce::EventGraph &G, Token &K, long Pairs, long Laps) {
  // The integrator's error over 10,000 periods at its default tolerance
  // (1e-10) grows to 1.6e-6 s.
  constexpr double TimeTolerance = 1e-5;
  ASSERT_NO_THROW(G.validate());
  const double End = passTime(Laps * Pairs);
  G.simulate(0.0, End + 1.0, 1.0);
  ASSERT_TRUE(G.stopped()) << "at t = " << G.time() << " after " << K.passes
                           << " passes and " << G.events().size() << " events";
  EXPECT_EQ(K.passes, Laps * Pairs);
  EXPECT_NEAR(G.time(), End, TimeTolerance);
  // Two transitions per pass (run -> pass, pass -> next), the last to stop.
  ASSERT_EQ(G.events().size(), std::size_t(2 * Laps * Pairs));
  for (std::size_t E = 0; E < G.events().size(); E += 2) {
    const oce::EventRecord &R = G.events()[E];
    const long Pass = long(E / 2) + 1;
    const long Unit = (Pass - 1) % Pairs;
    ASSERT_EQ(R.From, "run" + std::to_string(Unit)) << "event " << E;
    ASSERT_EQ(R.To, "pass" + std::to_string(Unit)) << "event " << E;
    ASSERT_NEAR(R.Time, passTime(Pass), TimeTolerance) << "event " << E;
    ASSERT_FALSE(R.Zeno) << "event " << E;
  }
  EXPECT_EQ(G.events().back().To, "stop");
  EXPECT_EQ(G.statistics().Events, Laps * Pairs);
}

#endif // OCE_TEST_SCALE_RINGCHECK_H
