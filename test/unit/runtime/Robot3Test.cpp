//===- Robot3Test.cpp - IK_robot3's branches against forward kinematics ---===//

#include "oce/approaches/Robot3.h"
#include "oce/core/Error.h"
#include "oce/core/StateArchive.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Eigen::Vector3d;
using oce::IK_robot3;
using oce::ReachError;
using oce::Robot3Solution;
using oce::Vector3;
using oce::testing::distance;

/// Deterministic points spread through a box.
Vector3 spread(int K, double Size) {
  auto U = [K](int Salt) {
    return std::fmod(0.618033988749895 * (K + 1) * (Salt + 1) + 0.1 * Salt,
                     1.0);
  };
  return Vector3(Size * (2 * U(0) - 1), Size * (2 * U(1) - 1),
                 Size * (2 * U(2) - 1));
}

/// Which side of the shoulder-tool line the elbow is on, in the arm's
/// vertical plane, and whether the shoulder faces the target.
void expectBranch(const IK_robot3 &R, const Robot3Solution &S,
                  const Vector3 &Target) {
  const Vector3d D = Target.eigen() - R.shoulder().eigen();
  const Vector3d E = R.elbow(S.Theta).eigen() - R.shoulder().eigen();
  const double Rho = std::hypot(D.x(), D.y());
  const Vector3d U = Vector3d(D.x(), D.y(), 0) / Rho;
  const double Side = Rho * E.z() - D.z() * E.dot(U);
  EXPECT_EQ(Side > 0, S.Branch.ElbowUp) << "side " << Side;
  const double Facing =
      std::cos(S.Theta[0]) * D.x() + std::sin(S.Theta[0]) * D.y();
  EXPECT_EQ(Facing > 0, S.Branch.ShoulderFront);
}

TEST(IK_robot3, EveryBranchReachesTheTarget) {
  IK_robot3 Robot(0.4, 0.6, 0.45);
  int Checked = 0;
  for (int K = 0; K < 400; ++K) {
    const Vector3 Target = spread(K, 1.0) + Vector3(0, 0, 0.4);
    const double D = distance(Target, Robot.shoulder());
    if (D > Robot.reach() * 0.999 || D < Robot.innerReach() * 1.001)
      continue;
    if (std::hypot(Target.x(), Target.y()) < 1e-3)
      continue;
    const auto All = Robot.solutions(Target);
    ASSERT_EQ(All.size(), 4u) << "target " << K;
    for (std::size_t I = 0; I < All.size(); ++I) {
      EXPECT_LT(distance(Robot.tool(All[I].Theta), Target), 1e-12)
          << "target " << K << ", solution " << I;
      expectBranch(Robot, All[I], Target);
      for (std::size_t J = 0; J < I; ++J)
        EXPECT_GT((All[I].Theta - All[J].Theta).norm(), 1e-6);
    }
    ++Checked;
  }
  EXPECT_GT(Checked, 100);
}

TEST(IK_robot3, StretchedAndOnTheAxis) {
  IK_robot3 Robot(0.5, 0.5, 0.3);
  // At full stretch up and down coincide: one solution per shoulder.
  const Vector3 Far = Robot.shoulder() + Vector3(0.8 * 0.6, 0.8 * 0.8, 0.0);
  const auto Stretched = Robot.solutions(Far);
  ASSERT_EQ(Stretched.size(), 2u);
  for (const auto &S : Stretched) {
    EXPECT_LT(distance(Robot.tool(S.Theta), Far), 1e-12);
    EXPECT_NEAR(std::sin(S.Theta[2]), 0.0, 1e-15);
  }
  // Straight above the column the waist keeps its angle.
  Robot.setAngles(Vector3d(0.7, 0.0, 0.0));
  const Vector3 Above(0.0, 0.0, 1.1);
  const Vector3d &A = Robot.compute_angles(Above);
  EXPECT_DOUBLE_EQ(A[0], 0.7);
  EXPECT_LT(distance(Robot.tool(), Above), 1e-12);
}

TEST(IK_robot3, OutOfReachNamesTheTargetAndTheReach) {
  IK_robot3 Robot(0.5, 0.6, 0.3);
  const Vector3 Far(2.0, 1.0, 0.5);
  try {
    Robot.compute_angles(Far);
    FAIL() << "no error for a target out of reach";
  } catch (const ReachError &E) {
    const std::string M = E.what();
    EXPECT_NE(M.find("(2, 1, 0.5)"), std::string::npos) << M;
    EXPECT_NE(M.find("out of reach"), std::string::npos) << M;
    EXPECT_NE(M.find("0.9"), std::string::npos) << M; // L2 + L3
    EXPECT_DOUBLE_EQ(E.reach(), 0.9);
    EXPECT_NEAR(distance(E.closest(), Robot.shoulder()), 0.9, 1e-12);
    EXPECT_LT(distance(E.target(), Far), 0.0 + 1e-15);
  }
  // Nearer to the shoulder than |L2 - L3|.
  EXPECT_THROW(Robot.solutions(Robot.shoulder() + Vector3(0.1, 0.1, 0.0)),
               ReachError);
  EXPECT_THROW(Robot.solutions(Vector3(NAN, 0, 0)), oce::Error);
  EXPECT_THROW(IK_robot3(0.5, 0.0, 0.3), oce::Error);
}

TEST(IK_robot3, FollowingAPathMovesTheJointsContinuously) {
  IK_robot3 Robot;
  Robot.compute_angles(Vector3(0.6, -0.3, 0.4), oce::Robot3Branch{true, true});
  Vector3d Last = Robot.angles();
  double WorstJump = 0.0;
  for (int K = 1; K <= 400; ++K) {
    const double S = K / 400.0;
    // Across the front of the robot, passing 0.08 from the column's axis.
    const Vector3 Target(0.6 - 0.9 * S, -0.3 + 0.6 * S, 0.4 + 0.3 * S * S);
    Robot.compute_angles(Target);
    EXPECT_LT(distance(Robot.tool(), Target), 1e-12);
    WorstJump =
        std::max(WorstJump, (Robot.angles() - Last).cwiseAbs().maxCoeff());
    Last = Robot.angles();
  }
  EXPECT_LT(WorstJump, 0.05);
  // Once round the column: the waist turns on past pi, by 2 pi in all.
  const double Start = Robot.compute_angles(Vector3(0.6, 0.0, 0.5))[0];
  for (int K = 1; K <= 360; ++K) {
    const double A = 2 * M_PI * K / 360.0;
    Robot.compute_angles(Vector3(0.6 * std::cos(A), 0.6 * std::sin(A), 0.5));
  }
  EXPECT_NEAR(Robot.angles()[0] - Start, 2 * M_PI, 1e-12);
}

TEST(IK_robot3, BranchesOutsideTheLimitsAreDropped) {
  IK_robot3 Robot(0.5, 0.5, 0.5);
  const Vector3 Target(0.4, 0.3, 0.7);
  ASSERT_EQ(Robot.solutions(Target).size(), 4u);
  // theta3 only negative and theta2 in [0, 2.6]: the front elbow-up branch.
  Robot.setLimits(Vector3d(-M_PI, 0.0, -M_PI), Vector3d(M_PI, 2.6, 0.0));
  const auto Left = Robot.solutions(Target);
  for (const auto &S : Left) {
    EXPECT_GE(S.Theta[1], 0.0);
    EXPECT_LE(S.Theta[1], 2.6);
    EXPECT_LE(S.Theta[2], 0.0);
  }
  ASSERT_LT(Left.size(), 4u);
  EXPECT_THROW(Robot.compute_angles(Target, oce::Robot3Branch{true, false}),
               ReachError);
  // A waist limited to [0, 2 pi] gives angles in that range.
  Robot.setLimits(Vector3d(0.0, -M_PI, -M_PI), Vector3d(2 * M_PI, M_PI, M_PI));
  for (const auto &S : Robot.solutions(Vector3(0.4, -0.3, 0.7))) {
    EXPECT_GE(S.Theta[0], 0.0);
    EXPECT_LE(S.Theta[0], 2 * M_PI);
    EXPECT_LT(distance(Robot.tool(S.Theta), Vector3(0.4, -0.3, 0.7)), 1e-12);
  }
  // Nothing within the limits.
  Robot.setLimits(Vector3d(-0.1, -0.1, -0.1), Vector3d(0.1, 0.1, 0.1));
  EXPECT_THROW(Robot.solutions(Target), ReachError);
}

TEST(IK_robot3, OnAMovedBaseAndAsAChain) {
  oce::Frame Base(nullptr, Vector3(1.0, 2.0, 0.5),
                  oce::Rotation::fromAxisAngle(Vector3(0.3, 0.1, 1.0), 0.8));
  IK_robot3 Robot(0.4, 0.5, 0.5, &Base);
  const Vector3 Target(1.3, 2.4, 1.1);
  for (const auto &S : Robot.solutions(Target))
    EXPECT_LT(distance(Robot.tool(S.Theta), Target), 1e-12);
  const oce::KinematicChain Chain = Robot.chain();
  for (int K = 0; K < 20; ++K) {
    const Vector3d A = spread(K, 3.0).eigen();
    EXPECT_LT(distance(Chain.toolPosition(A), Robot.tool(A)), 1e-14);
  }
  oce::StateArchive Ar;
  Robot.compute_angles(Target);
  Robot.save(Ar);
  const Vector3d Saved = Robot.angles();
  Robot.setAngles(Vector3d::Zero());
  Ar.rewind();
  Robot.restore(Ar);
  EXPECT_EQ(Robot.angles(), Saved);
}

} // namespace
