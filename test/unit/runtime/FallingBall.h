//===- FallingBall.h - Free fall as an ODE model, for tests -----*- C++ -*-===//
#ifndef OCE_TEST_FALLINGBALL_H
#define OCE_TEST_FALLINGBALL_H

#include "oce/sequencing/Behavior.h"

namespace oce::testing {

constexpr double Gravity = 9.81;

/// y'' = -g over (y, v) = (B.Y, B.V), for any ball type with those members.
template <typename BallT> OdeModel freeFall(BallT &B) {
  OdeModel M;
  M.Size = 2;
  M.Get = [&B](Eigen::VectorXd &Y) { Y << B.Y, B.V; };
  M.Set = [&B](const Eigen::VectorXd &Y) {
    B.Y = Y[0];
    B.V = Y[1];
  };
  M.F = [](double, const Eigen::VectorXd &Y, Eigen::VectorXd &D) {
    D << Y[1], -Gravity;
  };
  return M;
}

} // namespace oce::testing

#endif // OCE_TEST_FALLINGBALL_H
