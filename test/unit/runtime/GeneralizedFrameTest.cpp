//===- GeneralizedFrameTest.cpp - Generalized coordinates to Cartesian ----===//

#include "oce/structuring/GeneralizedFrame.h"
#include "oce/core/Error.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using oce::Frame;
using oce::FrameMotion;
using oce::GeneralizedFrame;
using oce::PointState;
using oce::Rotation;
using oce::Vector3;

using oce::testing::distance;

constexpr double L1 = 1.3, L2 = 0.8;

/// Thesis figure 5.6: a double pendulum by the angles of its two links from
/// the downward vertical, in the parent's xy plane.
auto DoublePendulum = [](const auto &Q) {
  using T = typename std::decay_t<decltype(Q)>::Scalar;
  using std::cos;
  using std::sin;
  oce::VectorX<T> P(6);
  P << L1 * sin(Q[0]), -L1 * cos(Q[0]), T(0.0), L1 * sin(Q[0]) + L2 * sin(Q[1]),
      -L1 * cos(Q[0]) - L2 * cos(Q[1]), T(0.0);
  return P;
};

/// Three points of a map with every kind of term (products, exp, atan2,
/// sqrt) in three dimensions.
auto Twisted = [](const auto &Q) {
  using T = typename std::decay_t<decltype(Q)>::Scalar;
  using std::atan2;
  using std::exp;
  using std::sin;
  using std::sqrt;
  oce::VectorX<T> P(9);
  P << Q[0] * Q[1] * Q[1], exp(Q[0]) * sin(Q[1]),
      atan2(Q[1], 1.0 + Q[0] * Q[0]), sqrt(2.0 + Q[0] * Q[1]),
      Q[0] / (1.5 + Q[1] * Q[1]), T(3.0), sin(Q[0] + 2.0 * Q[1]),
      Q[1] * Q[1] * Q[1], exp(-Q[0] * Q[1]);
  return P;
};

/// q(t) = (sin t, cos 2t) and its derivatives.
VectorXd q(double T) { return Eigen::Vector2d(std::sin(T), std::cos(2 * T)); }
VectorXd qDot(double T) {
  return Eigen::Vector2d(std::cos(T), -2 * std::sin(2 * T));
}
VectorXd qDDot(double T) {
  return Eigen::Vector2d(-std::sin(T), -4 * std::cos(2 * T));
}

TEST(GeneralizedFrame, DoublePendulumMatchesHandDerivedFormulas) {
  GeneralizedFrame F(2, DoublePendulum);
  EXPECT_EQ(F.coordinates(), 2);
  EXPECT_EQ(F.points(), 2);
  for (double T : {0.0, 0.4, 1.1, 2.9}) {
    double A = std::sin(T), B = 0.5 - T; // the angles
    double Ad = 0.7, Bd = -1.9, Add = 0.3, Bdd = 2.2;
    F.setState(Eigen::Vector2d(A, B), Eigen::Vector2d(Ad, Bd),
               Eigen::Vector2d(Add, Bdd));
    // The elbow and the tip.
    Vector3 P1(L1 * std::sin(A), -L1 * std::cos(A), 0);
    Vector3 V1(L1 * std::cos(A) * Ad, L1 * std::sin(A) * Ad, 0);
    Vector3 A1(L1 * (std::cos(A) * Add - std::sin(A) * Ad * Ad),
               L1 * (std::sin(A) * Add + std::cos(A) * Ad * Ad), 0);
    Vector3 P2 = P1 + Vector3(L2 * std::sin(B), -L2 * std::cos(B), 0);
    Vector3 V2 = V1 + Vector3(L2 * std::cos(B) * Bd, L2 * std::sin(B) * Bd, 0);
    Vector3 A2 =
        A1 + Vector3(L2 * (std::cos(B) * Bdd - std::sin(B) * Bd * Bd),
                     L2 * (std::sin(B) * Bdd + std::cos(B) * Bd * Bd), 0);
    PointState E = F.point(0), Tip = F.point(1);
    EXPECT_LT(distance(E.Position, P1), 1e-15);
    EXPECT_LT(distance(E.Velocity, V1), 1e-14);
    EXPECT_LT(distance(E.Acceleration, A1), 1e-14);
    EXPECT_LT(distance(Tip.Position, P2), 1e-15);
    EXPECT_LT(distance(Tip.Velocity, V2), 1e-14);
    EXPECT_LT(distance(Tip.Acceleration, A2), 1e-14);
    // The Jacobian column by column: the elbow moves with the first angle
    // only, the tip with both.
    MatrixXd J = F.current().Jacobian, Expected(6, 2);
    Expected << L1 * std::cos(A), 0, L1 * std::sin(A), 0, 0, 0,
        L1 * std::cos(A), L2 * std::cos(B), L1 * std::sin(A), L2 * std::sin(B),
        0, 0;
    EXPECT_LT((J - Expected).norm(), 1e-15);
    // J' q' is the acceleration at q'' = 0: the centripetal terms.
    VectorXd R = F.jacobianRate(F.q(), F.qDot());
    EXPECT_NEAR(R[0], -L1 * std::sin(A) * Ad * Ad, 1e-14);
    EXPECT_NEAR(R[4], L1 * std::cos(A) * Ad * Ad + L2 * std::cos(B) * Bd * Bd,
                1e-14);
  }
}

template <typename Map> void checkAgainstFiniteDifferences(Map M, int Points) {
  GeneralizedFrame F(2, M);
  ASSERT_EQ(F.points(), Points);
  for (double T : {0.2, 1.0, 2.5}) {
    oce::GeneralizedKinematics K = F.kinematics(q(T), qDot(T), qDDot(T));
    // The Jacobian against central differences in q.
    const double Hq = 1e-6;
    for (int C = 0; C < 2; ++C) {
      VectorXd E = VectorXd::Unit(2, C) * Hq;
      VectorXd D = (F.positions(q(T) + E) - F.positions(q(T) - E)) / (2 * Hq);
      EXPECT_LT((K.Jacobian.col(C) - D).norm(), 1e-8) << "t = " << T;
    }
    // Velocity and acceleration against differences of the positions over
    // time along q(t). The differences are off by their truncation error
    // (it falls as the step squared): up to 3.3e-9 for the first
    // differences, 3.6e-7 for the second.
    auto P = [&](double S) { return F.positions(q(S)); };
    const double H1 = 1e-5, H2 = 1e-4;
    VectorXd V = (P(T + H1) - P(T - H1)) / (2 * H1);
    VectorXd A = (P(T + H2) - 2 * P(T) + P(T - H2)) / (H2 * H2);
    EXPECT_LT((K.Velocity - V).norm(), 1e-8) << "t = " << T;
    EXPECT_LT((K.Acceleration - A).norm(), 1e-6) << "t = " << T;
    // J' q' against the time difference of J(q(t)), times q'.
    MatrixXd JDot = (F.jacobian(q(T + H1)) - F.jacobian(q(T - H1))) / (2 * H1);
    EXPECT_LT((K.JacobianRate - JDot * qDot(T)).norm(), 1e-8) << "t = " << T;
    // And the one-pass acceleration of curveDerivatives agrees exactly.
    VectorXd Value, First, Second;
    oce::curveDerivatives(M, q(T), qDot(T), qDDot(T), Value, First, Second);
    EXPECT_LT((Value - K.Position).norm(), 1e-15);
    EXPECT_LT((First - K.Velocity).norm(), 1e-13);
    EXPECT_LT((Second - K.Acceleration).norm(), 1e-13);
  }
}

TEST(GeneralizedFrame, DerivativesMatchFiniteDifferencesAlongATrajectory) {
  checkAgainstFiniteDifferences(DoublePendulum, 2);
  checkAgainstFiniteDifferences(Twisted, 3);
}

TEST(GeneralizedFrame, PolarCoordinates) {
  // (r, phi): a = (r'' - r phi'^2) e_r + (r phi'' + 2 r' phi') e_phi.
  GeneralizedFrame F(2, [](const auto &Q) {
    using std::cos;
    using std::sin;
    using T = typename std::decay_t<decltype(Q)>::Scalar;
    return Eigen::Matrix<T, 3, 1>(Q[0] * cos(Q[1]), Q[0] * sin(Q[1]), T(0.0));
  });
  ASSERT_EQ(F.points(), 1);
  double R = 2.5, Phi = 0.9, Rd = -0.4, Phid = 1.7, Rdd = 0.6, Phidd = -0.8;
  F.setState(Eigen::Vector2d(R, Phi), Eigen::Vector2d(Rd, Phid),
             Eigen::Vector2d(Rdd, Phidd));
  Vector3 Er(std::cos(Phi), std::sin(Phi), 0),
      Ep(-std::sin(Phi), std::cos(Phi), 0);
  PointState P = F.point();
  EXPECT_LT(distance(P.Position, R * Er), 1e-15);
  EXPECT_LT(distance(P.Velocity, Rd * Er + R * Phid * Ep), 1e-15);
  EXPECT_LT(distance(P.Acceleration, (Rdd - R * Phid * Phid) * Er +
                                         (R * Phidd + 2 * Rd * Phid) * Ep),
            1e-14);
}

TEST(GeneralizedFrame, SphericalCoordinates) {
  // (r, theta from +z, phi about z).
  GeneralizedFrame F(3, [](const auto &Q) {
    using std::cos;
    using std::sin;
    using T = typename std::decay_t<decltype(Q)>::Scalar;
    return Eigen::Matrix<T, 3, 1>(Q[0] * sin(Q[1]) * cos(Q[2]),
                                  Q[0] * sin(Q[1]) * sin(Q[2]),
                                  Q[0] * cos(Q[1]));
  });
  const double R = 1.7, Th = 1.1, Ph = -2.3;
  const double Rd = 0.3, Thd = -0.9, Phd = 1.4;
  const double Rdd = -1.2, Thdd = 0.5, Phdd = 0.8;
  F.setState(Eigen::Vector3d(R, Th, Ph), Eigen::Vector3d(Rd, Thd, Phd),
             Eigen::Vector3d(Rdd, Thdd, Phdd));
  using std::cos;
  using std::sin;
  Vector3 Er(sin(Th) * cos(Ph), sin(Th) * sin(Ph), cos(Th));
  Vector3 Et(cos(Th) * cos(Ph), cos(Th) * sin(Ph), -sin(Th));
  Vector3 Ep(-sin(Ph), cos(Ph), 0);
  PointState P = F.point();
  EXPECT_LT(distance(P.Position, R * Er), 1e-15);
  EXPECT_LT(
      distance(P.Velocity, Rd * Er + R * Thd * Et + R * sin(Th) * Phd * Ep),
      1e-14);
  Vector3 A =
      (Rdd - R * Thd * Thd - R * Phd * Phd * sin(Th) * sin(Th)) * Er +
      (R * Thdd + 2 * Rd * Thd - R * Phd * Phd * sin(Th) * cos(Th)) * Et +
      (R * Phdd * sin(Th) + 2 * Rd * Phd * sin(Th) +
       2 * R * Thd * Phd * cos(Th)) *
          Ep;
  EXPECT_LT(distance(P.Acceleration, A), 1e-14);
  // The volume element: det J = r^2 sin(theta).
  EXPECT_NEAR(F.current().Jacobian.determinant(), R * R * sin(Th), 1e-14);
}

/// A parent spinning about z at 0.7 rad/s while its origin accelerates, and
/// tilted about x by 0.3 rad.
FrameMotion spinning(double T) {
  FrameMotion M;
  M.Origin = Vector3(T, 0.5 * T * T, 0.2);
  M.Velocity = Vector3(1.0, T, 0.0);
  M.Acceleration = Vector3(0.0, 1.0, 0.0);
  M.Orientation = Rotation::fromAxisAngle(Vector3(0, 0, 1), 0.7 * T) *
                  Rotation::fromAxisAngle(Vector3(1, 0, 0), 0.3);
  M.AngularVelocity = Vector3(0, 0, 0.7);
  return M;
}

TEST(GeneralizedFrame, InAMovingParentAgreesWithAChainOfFrames) {
  // The same double pendulum as two nested moving frames: link 1 turned
  // by theta1 about the parent's z, link 2 at the elbow (0, -L1) of link 1
  // turned by theta2 - theta1; the tip is (0, -L2) in link 2.
  Frame Parent(nullptr, spinning);
  const Vector3 Z(0, 0, 1);
  Frame Link1(&Parent, [&](double T) {
    FrameMotion M;
    M.Orientation = Rotation::fromAxisAngle(Z, q(T)[0]);
    M.AngularVelocity = qDot(T)[0] * Z;
    M.AngularAcceleration = qDDot(T)[0] * Z;
    return M;
  });
  Frame Link2(&Link1, [&](double T) {
    FrameMotion M;
    M.Origin = Vector3(0, -L1, 0);
    M.Orientation = Rotation::fromAxisAngle(Z, q(T)[1] - q(T)[0]);
    M.AngularVelocity = (qDot(T)[1] - qDot(T)[0]) * Z;
    M.AngularAcceleration = (qDDot(T)[1] - qDDot(T)[0]) * Z;
    return M;
  });
  GeneralizedFrame F(&Parent, 2, DoublePendulum);
  EXPECT_EQ(F.parent(), &Parent);
  Frame Observer(nullptr, Vector3(3, -1, 2),
                 Rotation::fromRollPitchYaw(0.2, -0.4, 1.0));
  for (double T : {0.0, 0.6, 1.9}) {
    F.setState(q(T), qDot(T), qDDot(T));
    PointState Elbow = F.pointInWorld(0, T), Tip = F.pointInWorld(1, T);
    PointState ElbowByFrames =
        Link1.toWorld(PointState{Vector3(0, -L1, 0), {}, {}}, T);
    PointState TipByFrames =
        Link2.toWorld(PointState{Vector3(0, -L2, 0), {}, {}}, T);
    EXPECT_LT(distance(Elbow.Position, ElbowByFrames.Position), 1e-14);
    EXPECT_LT(distance(Elbow.Velocity, ElbowByFrames.Velocity), 1e-14);
    EXPECT_LT(distance(Elbow.Acceleration, ElbowByFrames.Acceleration), 1e-13);
    EXPECT_LT(distance(Tip.Position, TipByFrames.Position), 1e-14);
    EXPECT_LT(distance(Tip.Velocity, TipByFrames.Velocity), 1e-14);
    EXPECT_LT(distance(Tip.Acceleration, TipByFrames.Acceleration), 1e-13);
    // And in another frame.
    PointState Seen = F.pointIn(Observer, 1, T);
    PointState SeenByFrames =
        Link2.to(Observer, PointState{Vector3(0, -L2, 0), {}, {}}, T);
    EXPECT_LT(distance(Seen.Position, SeenByFrames.Position), 1e-14);
    EXPECT_LT(distance(Seen.Acceleration, SeenByFrames.Acceleration), 1e-13);
  }
  // The world velocity of the tip against differences over time, where the
  // parent's motion and the pendulum's add their terms.
  auto X = [&](double S) {
    GeneralizedFrame G(&Parent, 2, DoublePendulum);
    G.setState(q(S));
    return G.pointInWorld(1, S).Position;
  };
  const double T = 1.3, H = 1e-4;
  F.setState(q(T), qDot(T), qDDot(T));
  PointState W = F.pointInWorld(1, T);
  EXPECT_LT(distance(W.Velocity, (X(T + H) - X(T - H)) / (2 * H)), 1e-7);
  EXPECT_LT(
      distance(W.Acceleration, (X(T + H) - 2.0 * X(T) + X(T - H)) / (H * H)),
      1e-5);
}

TEST(GeneralizedFrame, GeneralizedForcesDoTheSameVirtualWork) {
  Frame Parent(nullptr, spinning);
  GeneralizedFrame F(&Parent, 2, DoublePendulum);
  const double T = 0.8, H = 1e-6;
  const VectorXd Q0 = Eigen::Vector2d(0.4, -1.2);
  F.setState(Q0);
  const VectorXd Dq = Eigen::Vector2d(0.3, -0.7);
  // Forces on both points, in the parent's axes: Q . dq = sum F . dp, with
  // dp by central differences of the positions.
  VectorXd Forces(6);
  Forces << 1.5, -2.0, 0.4, -0.3, 0.9, 2.2;
  VectorXd Dp = (F.positions(Q0 + H * Dq) - F.positions(Q0 - H * Dq)) / (2 * H);
  VectorXd Q = F.generalizedForces(Forces);
  EXPECT_NEAR(Q.dot(Dq), Forces.dot(Dp), 1e-8);
  // One force on one point: the same as the stacked form with zeros.
  Vector3 Push(0.7, -0.2, 1.1);
  VectorXd Stacked = VectorXd::Zero(6);
  Stacked.segment<3>(3) = Push.eigen();
  EXPECT_LT((F.generalizedForce(Push, 1) - F.generalizedForces(Stacked)).norm(),
            1e-15);
  // A force given in the world's axes: the world displacement of the tip.
  auto TipInWorld = [&](const VectorXd &X) {
    GeneralizedFrame G(&Parent, 2, DoublePendulum);
    G.setState(X);
    return G.pointInWorld(1, T).Position;
  };
  Vector3 DpWorld =
      (TipInWorld(Q0 + H * Dq) - TipInWorld(Q0 - H * Dq)) / (2 * H);
  EXPECT_NEAR(F.generalizedForceFromWorld(Push, 1, T).dot(Dq),
              dot(Push, DpWorld), 1e-8);
  // Gravity m g down the parent's y on both bobs is minus the gradient of
  // the potential V = g (m1 y1 + m2 y2):
  // Q = -((m1 + m2) g L1 sin(theta1), m2 g L2 sin(theta2)).
  const double M1 = 2.0, M2 = 0.5, G = 9.81;
  VectorXd Weights(6);
  Weights << 0, -M1 * G, 0, 0, -M2 * G, 0;
  VectorXd Qg = F.generalizedForces(Weights);
  EXPECT_NEAR(Qg[0], -(M1 + M2) * G * L1 * std::sin(Q0[0]), 1e-13);
  EXPECT_NEAR(Qg[1], -M2 * G * L2 * std::sin(Q0[1]), 1e-13);
}

TEST(GeneralizedFrame, SavesAndRestoresItsCoordinates) {
  GeneralizedFrame F(2, DoublePendulum);
  F.setState(Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.3, 0.4),
             Eigen::Vector2d(0.5, 0.6));
  PointState Before = F.point(1);
  oce::StateArchive Saved = F.snapshot();
  F.setState(Eigen::Vector2d(-1.0, 2.0));
  EXPECT_GT(distance(F.point(1).Position, Before.Position), 0.1);
  F.rollback(Saved);
  EXPECT_EQ(F.qDot(), Eigen::Vector2d(0.3, 0.4));
  EXPECT_EQ(F.point(1).Position, Before.Position);
  EXPECT_EQ(F.point(1).Acceleration, Before.Acceleration);
}

TEST(GeneralizedFrame, BadInputIsAnError) {
  EXPECT_THROW(GeneralizedFrame(0, DoublePendulum), oce::Error);
  auto FourNumbers = [](const auto &Q) {
    using T = typename std::decay_t<decltype(Q)>::Scalar;
    oce::VectorX<T> P(4);
    P << Q[0], Q[0], Q[0], Q[0];
    return P;
  };
  EXPECT_THROW(GeneralizedFrame(1, FourNumbers), oce::Error);
  GeneralizedFrame F(2, DoublePendulum);
  EXPECT_THROW(F.setState(Eigen::Vector3d(1, 2, 3)), oce::Error);
  EXPECT_THROW(F.setState(Eigen::Vector2d(1, NAN)), oce::Error);
  EXPECT_THROW(F.setState(Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 2, 3)),
               oce::Error);
  EXPECT_THROW(F.point(2), oce::Error);
  EXPECT_THROW(F.generalizedForces(VectorXd::Zero(3)), oce::Error);
  try {
    F.jacobian(VectorXd::Zero(1));
    FAIL();
  } catch (const oce::Error &E) {
    EXPECT_STREQ(E.what(),
                 "GeneralizedFrame: q has 1 numbers, the frame 2 coordinates");
  }
}

} // namespace
