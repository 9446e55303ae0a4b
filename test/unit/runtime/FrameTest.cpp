//===- FrameTest.cpp - Moving frames against finite differences -----------===//

#include "oce/structuring/Frame.h"
#include "oce/core/Error.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using oce::Frame;
using oce::FrameMotion;
using oce::PointState;
using oce::Rotation;
using oce::Vector3;

using oce::testing::distance;

/// A frame turning about z at 0.7 rad/s while its origin accelerates.
FrameMotion spinning(double T) {
  FrameMotion M;
  M.Origin = Vector3(T, 0.5 * T * T, 0.0);
  M.Velocity = Vector3(1.0, T, 0.0);
  M.Acceleration = Vector3(0.0, 1.0, 0.0);
  M.Orientation = Rotation::fromAxisAngle(Vector3(0, 0, 1), 0.7 * T);
  M.AngularVelocity = Vector3(0, 0, 0.7);
  return M;
}

/// A frame at (1, 0, 0) of its parent rocking about x by sin t.
FrameMotion rocking(double T) {
  FrameMotion M;
  M.Origin = Vector3(1.0, 0.0, 0.0);
  M.Orientation = Rotation::fromAxisAngle(Vector3(1, 0, 0), std::sin(T));
  M.AngularVelocity = Vector3(std::cos(T), 0, 0);
  M.AngularAcceleration = Vector3(-std::sin(T), 0, 0);
  return M;
}

/// A point moving in the innermost frame.
PointState moving(double T) {
  return {Vector3(0.0, T, T * T), Vector3(0.0, 1.0, 2.0 * T),
          Vector3(0.0, 0.0, 2.0)};
}

TEST(Frame, VelocityAndAccelerationMatchFiniteDifferences) {
  Frame Outer(nullptr, spinning);
  Frame Inner(&Outer, rocking);
  const double H = 1e-4;
  for (double T : {0.0, 0.3, 1.7}) {
    auto X = [&](double S) { return Inner.toWorld(moving(S), S).Position; };
    PointState W = Inner.toWorld(moving(T), T);
    Vector3 V((X(T + H).eigen() - X(T - H).eigen()) / (2 * H));
    Vector3 A((X(T + H).eigen() - 2 * X(T).eigen() + X(T - H).eigen()) /
              (H * H));
    EXPECT_LT(distance(W.Velocity, V), 1e-6) << "t = " << T;
    EXPECT_LT(distance(W.Acceleration, A), 1e-4) << "t = " << T;
    // And the frame's own world motion: its origin and angular velocity.
    FrameMotion M = Inner.worldMotion(T);
    auto O = [&](double S) { return Inner.worldMotion(S).Origin; };
    Vector3 OV((O(T + H).eigen() - O(T - H).eigen()) / (2 * H));
    EXPECT_LT(distance(M.Velocity, OV), 1e-6);
    // w from R' R^T = [w]x, by differences of the orientation.
    Eigen::Matrix3d Rd = (Inner.worldMotion(T + H).Orientation.matrix() -
                          Inner.worldMotion(T - H).Orientation.matrix()) /
                         (2 * H);
    Eigen::Matrix3d Wx = Rd * M.Orientation.matrix().transpose();
    Vector3 WFromR(Wx(2, 1), Wx(0, 2), Wx(1, 0));
    EXPECT_LT(distance(M.AngularVelocity, WFromR), 1e-6);
    auto Wf = [&](double S) { return Inner.worldMotion(S).AngularVelocity; };
    Vector3 Alpha((Wf(T + H).eigen() - Wf(T - H).eigen()) / (2 * H));
    EXPECT_LT(distance(M.AngularAcceleration, Alpha), 1e-6);
  }
}

TEST(Frame, ConversionsBetweenFramesRoundTrip) {
  Frame Outer(nullptr, spinning);
  Frame Inner(&Outer, rocking);
  Frame Other(nullptr, Vector3(3, -1, 2),
              Rotation::fromRollPitchYaw(0.2, -0.5, 1.1));
  for (double T : {0.0, 0.9}) {
    PointState P = moving(T);
    PointState Back = Inner.fromWorld(Inner.toWorld(P, T), T);
    EXPECT_LT(distance(Back.Position, P.Position), 1e-13);
    EXPECT_LT(distance(Back.Velocity, P.Velocity), 1e-13);
    EXPECT_LT(distance(Back.Acceleration, P.Acceleration), 1e-12);
    PointState InOther = Inner.to(Other, P, T);
    PointState Again = Other.to(Inner, InOther, T);
    EXPECT_LT(distance(Again.Velocity, P.Velocity), 1e-12);
    EXPECT_LT(distance(Other.toWorld(InOther, T).Acceleration,
                       Inner.toWorld(P, T).Acceleration),
              1e-12);
  }
}

TEST(Frame, CoriolisAndCentripetalTerms) {
  // A point at rest at (1, 0, 0) of a frame turning at w about z: in the
  // world it moves at w on a circle and accelerates -w^2 towards the axis.
  const double W = 2.0;
  Frame Turning(nullptr, [W](double T) {
    FrameMotion M;
    M.Orientation = Rotation::fromAxisAngle(Vector3(0, 0, 1), W * T);
    M.AngularVelocity = Vector3(0, 0, W);
    return M;
  });
  PointState P = Turning.toWorld({Vector3(1, 0, 0), Vector3(), Vector3()}, 0);
  EXPECT_LT(distance(P.Velocity, Vector3(0, W, 0)), 1e-15);
  EXPECT_LT(distance(P.Acceleration, Vector3(-W * W, 0, 0)), 1e-15);
  // Moving outward at 1 m/s in the frame: the Coriolis term 2 w x v.
  P = Turning.toWorld({Vector3(1, 0, 0), Vector3(1, 0, 0), Vector3()}, 0);
  EXPECT_LT(distance(P.Acceleration, Vector3(-W * W, 2 * W, 0)), 1e-15);
}

TEST(Frame, ReparentKeepsTheWorldPose) {
  // A robot's gripper (a moving frame) picks an object off a table.
  Frame Table(nullptr, Vector3(0, 0, 1));
  Frame Gripper(nullptr, spinning);
  Frame Object(&Table, Vector3(0.5, 0.2, 0.0),
               Rotation::fromAxisAngle(Vector3(0, 0, 1), 0.3));
  const double T = 1.2;
  Vector3 Before = Object.toWorld(Vector3(0.1, 0, 0), T);
  Object.reparent(&Gripper, T);
  EXPECT_EQ(Object.parent(), &Gripper);
  EXPECT_LT(distance(Object.toWorld(Vector3(0.1, 0, 0), T), Before), 1e-14);
  EXPECT_LT(Object.worldMotion(T).Orientation.angleTo(
                Table.worldMotion(T).Orientation *
                Rotation::fromAxisAngle(Vector3(0, 0, 1), 0.3)),
            1e-14);
  // From now on it moves with the gripper.
  EXPECT_LT(
      distance(
          Object.worldMotion(T).Velocity,
          Gripper
              .toWorld({Object.localMotion(T).Origin, Vector3(), Vector3()}, T)
              .Velocity),
      1e-14);
  EXPECT_THROW(Gripper.reparent(&Object, T), oce::Error); // a cycle
  Object.reparent(nullptr, 2.0);
  EXPECT_EQ(Object.parent(), nullptr);
}

} // namespace
