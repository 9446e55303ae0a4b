//===- InverseKinematicsTest.cpp - Numeric IK of serial chains ------------===//

#include "oce/approaches/InverseKinematics.h"
#include "oce/approaches/Robot3.h"
#include "oce/core/Error.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using oce::IKResult;
using oce::KinematicChain;
using oce::ReachError;
using oce::Vector3;
using oce::testing::distance;

/// A planar arm of N revolute joints about z, links of length L along x,
/// each joint limited to +-Limit (the first to +-Base).
KinematicChain planar(int N, double L, double Limit, double Base = 0.0) {
  KinematicChain C;
  for (int I = 0; I < N; ++I) {
    const double Range = I == 0 && Base > 0 ? Base : Limit;
    C.addRevolute(Vector3(I == 0 ? 0.0 : L, 0, 0), Vector3(0, 0, 1), -Range,
                  Range);
  }
  C.setTool(Vector3(L, 0, 0));
  return C;
}

TEST(InverseKinematics, ForwardKinematicsAndJacobianOfAPlanarArm) {
  KinematicChain Arm = planar(2, 1.0, M_PI);
  VectorXd Q(2);
  Q << 0.3, 0.9;
  const Vector3 P = Arm.toolPosition(Q);
  EXPECT_NEAR(P.x(), std::cos(0.3) + std::cos(1.2), 1e-15);
  EXPECT_NEAR(P.y(), std::sin(0.3) + std::sin(1.2), 1e-15);
  MatrixXd J = Arm.jacobian(Q);
  EXPECT_NEAR(J(0, 0), -std::sin(0.3) - std::sin(1.2), 1e-15);
  EXPECT_NEAR(J(0, 1), -std::sin(1.2), 1e-15);
  EXPECT_NEAR(J(1, 0), std::cos(0.3) + std::cos(1.2), 1e-15);
  EXPECT_NEAR(J(1, 1), std::cos(1.2), 1e-15);
  EXPECT_NEAR(J.row(2).norm(), 0.0, 1e-15);
  const auto All = Arm.positionsInBase(Q);
  ASSERT_EQ(All.size(), 3u);
  EXPECT_LT(distance(All[2], P), 1e-15);
  EXPECT_DOUBLE_EQ(Arm.reach(), 2.0);
}

// The numeric solution on IK_robot3's chain is one of its closed-form ones.
TEST(InverseKinematics, AgreesWithTheClosedFormArm) {
  oce::IK_robot3 Robot(0.4, 0.6, 0.45);
  const KinematicChain Chain = Robot.chain();
  const Vector3 Target(0.5, 0.3, 0.6);
  VectorXd Q(3);
  Q << 0.2, 0.3, -0.5;
  IKResult R = oce::inverse_kinematics(Chain, Target, Q);
  EXPECT_LT(R.Error, 1e-10);
  EXPECT_LT(distance(Chain.toolPosition(Q), Target), 1e-10);
  double Nearest = 1e9;
  for (const auto &S : Robot.solutions(Target))
    Nearest = std::min(Nearest, (S.Theta - Q).norm());
  EXPECT_LT(Nearest, 1e-8);
}

// Seven joints for a point in the plane: redundant; every answer within the
// limits and on the target. The first joint turns freely (a turntable),
// the others by at most 1.2 rad: targets from 0.6 to 1.8 from the base.
TEST(InverseKinematics, RedundantChainWithinItsLimits) {
  const double Limit = 1.2;
  KinematicChain Arm = planar(7, 0.3, Limit, M_PI);
  int Solved = 0;
  for (int K = 0; K < 30; ++K) {
    const double A = 0.21 * K, R = 0.6 + 1.2 * std::fmod(0.37 * K, 1.0);
    const Vector3 Target(R * std::cos(A), R * std::sin(A), 0.0);
    VectorXd Q = VectorXd::Constant(7, 0.1);
    IKResult Res = oce::inverse_kinematics(Arm, Target, Q);
    EXPECT_LT(distance(Arm.toolPosition(Q), Target), 1e-10) << "target " << K;
    EXPECT_LE(Q.tail(6).cwiseAbs().maxCoeff(), Limit) << "target " << K;
    EXPECT_LE(std::fabs(Q[0]), M_PI) << "target " << K;
    EXPECT_EQ(Res.Q, Q);
    ++Solved;
  }
  EXPECT_EQ(Solved, 30);
}

// A limit that binds: a two-link arm whose elbow may only bend one way
// reaches a target on the other side with the shoulder instead.
TEST(InverseKinematics, ALimitThatBindsIsRespected) {
  KinematicChain Arm;
  Arm.addRevolute(Vector3(0, 0, 0), Vector3(0, 0, 1), -M_PI, M_PI)
      .addRevolute(Vector3(1, 0, 0), Vector3(0, 0, 1), 0.0, 2.5)
      .setTool(Vector3(1, 0, 0));
  const Vector3 Target(1.2, -0.5, 0.0);
  // From an elbow bent the forbidden way.
  VectorXd Q(2);
  Q << 0.0, -0.8;
  IKResult R = oce::inverse_kinematics(Arm, Target, Q);
  EXPECT_LT(R.Error, 1e-10);
  EXPECT_GE(Q[1], 0.0);
  EXPECT_LE(Q[1], 2.5);
  // A target where the elbow must be at its lower limit, and says so.
  KinematicChain Bent;
  Bent.addRevolute(Vector3(0, 0, 0), Vector3(0, 0, 1), -M_PI, M_PI)
      .addRevolute(Vector3(1, 0, 0), Vector3(0, 0, 1), 0.5, 2.5)
      .setTool(Vector3(1, 0, 0));
  VectorXd AtLower(2);
  AtLower << 0.4, 0.5;
  const Vector3 Edge = Bent.toolPosition(AtLower);
  Q << 1.0, 1.0;
  R = oce::inverse_kinematics(Bent, Edge, Q);
  EXPECT_LT(R.Error, 1e-10);
  EXPECT_GE(Q[1], 0.5);
  ASSERT_EQ(R.AtLimit.size(), 1u);
  EXPECT_EQ(R.AtLimit[0], 1);
}

TEST(InverseKinematics, PrismaticJoints) {
  // A turntable, a lift and a telescopic arm.
  KinematicChain Arm;
  Arm.addRevolute(Vector3(0, 0, 0), Vector3(0, 0, 1))
      .addPrismatic(Vector3(0, 0, 0), Vector3(0, 0, 1), 0.0, 1.0)
      .addPrismatic(Vector3(0, 0, 0), Vector3(1, 0, 0), 0.2, 0.8);
  const Vector3 Target(-0.3, 0.4, 0.7);
  VectorXd Q = Arm.restPose();
  EXPECT_DOUBLE_EQ(Q[2], 0.2);
  oce::inverse_kinematics(Arm, Target, Q);
  EXPECT_LT(distance(Arm.toolPosition(Q), Target), 1e-10);
  EXPECT_NEAR(Q[1], 0.7, 1e-10);
  EXPECT_NEAR(Q[2], 0.5, 1e-10);
  EXPECT_DOUBLE_EQ(Arm.reach(), 1.8);
}

TEST(InverseKinematics, UnreachableTargetsAreAnError) {
  KinematicChain Arm = planar(3, 0.5, M_PI);
  const Vector3 Far(3.0, 1.0, 0.0);
  VectorXd Q = VectorXd::Constant(3, 0.2);
  const VectorXd Start = Q;
  try {
    oce::inverse_kinematics(Arm, Far, Q);
    FAIL() << "no error for a target out of reach";
  } catch (const ReachError &E) {
    const std::string M = E.what();
    EXPECT_NE(M.find("(3, 1, 0)"), std::string::npos) << M;
    EXPECT_NE(M.find("out of reach"), std::string::npos) << M;
    EXPECT_DOUBLE_EQ(E.reach(), 1.5);
    // The closest point is the stretched arm pointing at the target.
    EXPECT_NEAR(E.closest().eigen().norm(), 1.5, 1e-6);
    EXPECT_NEAR(E.closest().eigen().normalized().dot(Far.eigen().normalized()),
                1.0, 1e-6);
  }
  EXPECT_EQ(Q, Start);
  // Within reach of the links but not of the limits: the elbow cannot fold.
  KinematicChain Stiff = planar(2, 1.0, 0.3);
  VectorXd Q2 = VectorXd::Zero(2);
  EXPECT_THROW(oce::inverse_kinematics(Stiff, Vector3(0.2, 0.0, 0.0), Q2),
               ReachError);
}

TEST(InverseKinematics, BadInputIsAClearError) {
  KinematicChain Arm;
  EXPECT_THROW(Arm.addRevolute(Vector3(0, 0, 0), Vector3(0, 0, 0)), oce::Error);
  EXPECT_THROW(Arm.addRevolute(Vector3(0, 0, 0), Vector3(0, 0, 1), 1.0, 0.0),
               oce::Error);
  VectorXd Q(1);
  Q << 0.0;
  EXPECT_THROW(oce::inverse_kinematics(Arm, Vector3(1, 0, 0), Q), oce::Error);
  Arm.addRevolute(Vector3(0, 0, 0), Vector3(0, 0, 1)).setTool(Vector3(1, 0, 0));
  VectorXd Wrong(2);
  EXPECT_THROW(oce::inverse_kinematics(Arm, Vector3(1, 0, 0), Wrong),
               oce::Error);
  EXPECT_THROW(Arm.toolPosition(Wrong), oce::Error);
  EXPECT_THROW(oce::inverse_kinematics(Arm, Vector3(NAN, 0, 0), Q), oce::Error);
}

} // namespace
