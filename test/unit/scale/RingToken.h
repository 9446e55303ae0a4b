//===- RingToken.h - The token of the 10,000-unit ring -----------*- C++
//-*-===//
//
// What the ring of units of EventGraphScaleTest.cpp, of the generated
// eventgraph (generate_ring.py) and of bench/scale runs, and the closed form
// its events are checked against: x'' = -pi^2 x from x = -1 at rest, so
// x = -cos(pi t) rises through 0 at t = 2k - 1.5 (pass k, 1-based).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_TEST_SCALE_RINGTOKEN_H
#define OCE_TEST_SCALE_RINGTOKEN_H

#include "oce/sequencing/EventGraph.h"

#include <cmath>

struct Token {
  double x = -1.0, v = 0.0;
  long passes = 0; ///< zero-time units run

  oce::OdeModel oscillator() {
    const double Pi = std::acos(-1.0);
    oce::OdeModel M;
    M.Size = 2;
    M.Get = [this](Eigen::VectorXd &Y) { Y << x, v; };
    M.Set = [this](const Eigen::VectorXd &Y) {
      x = Y[0];
      v = Y[1];
    };
    M.F = [Pi](double, const Eigen::VectorXd &Y, Eigen::VectorXd &DyDt) {
      DyDt << Y[1], -Pi * Pi * Y[0];
    };
    return M;
  }
};

/// Pass k (1-based): the k-th time x rises through 0.
inline double passTime(long K) { return 2.0 * K - 1.5; }

#endif // OCE_TEST_SCALE_RINGTOKEN_H
