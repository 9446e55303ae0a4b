//===- RotationTest.cpp - Rotations: known answers and round trips --------===//

#include "oce/structuring/Rotation.h"
#include "oce/core/Error.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using oce::Rotation;
using oce::Vector3;
constexpr double Pi = 3.14159265358979323846;

using oce::testing::distance;

TEST(Rotation, QuarterTurnAboutZ) {
  Rotation R = Rotation::fromAxisAngle(Vector3(0, 0, 2), Pi / 2);
  EXPECT_LT(distance(R * Vector3(1, 0, 0), Vector3(0, 1, 0)), 1e-15);
  EXPECT_LT(distance(R.rotate(Vector3(0, 1, 0)), Vector3(-1, 0, 0)), 1e-15);
  EXPECT_NEAR(R.angle(), Pi / 2, 1e-15);
  EXPECT_LT(distance(R.axis(), Vector3(0, 0, 1)), 1e-15);
}

TEST(Rotation, TensorsRotateAsRIRt) {
  // An inertia diag(1, 2, 3) turned a quarter about z swaps its x and y.
  Rotation R = Rotation::fromAxisAngle(Vector3(0, 0, 1), Pi / 2);
  Eigen::Matrix3d I = Eigen::Vector3d(1, 2, 3).asDiagonal();
  Eigen::Matrix3d Expected = Eigen::Vector3d(2, 1, 3).asDiagonal();
  EXPECT_LT((R.rotate(I) - Expected).norm(), 1e-14);
  // The same syntax whatever the rotation was built from.
  Rotation FromMatrix = Rotation::fromMatrix(R.matrix());
  EXPECT_LT((FromMatrix.rotate(I) - Expected).norm(), 1e-14);
}

TEST(Rotation, RollPitchYawIsFixedAxesXYZ) {
  // Roll a quarter about x, then yaw a quarter about z: x -> x -> y,
  // y -> z -> z.
  Rotation R = Rotation::fromRollPitchYaw(Pi / 2, 0, Pi / 2);
  EXPECT_LT(distance(R * Vector3(1, 0, 0), Vector3(0, 1, 0)), 1e-15);
  EXPECT_LT(distance(R * Vector3(0, 1, 0), Vector3(0, 0, 1)), 1e-15);
  oce::RollPitchYaw A = R.rollPitchYaw();
  EXPECT_NEAR(A.Roll, Pi / 2, 1e-14);
  EXPECT_NEAR(A.Pitch, 0, 1e-14);
  EXPECT_NEAR(A.Yaw, Pi / 2, 1e-14);
}

TEST(Rotation, GimbalLockGivesAnEquivalentRotation) {
  Rotation R = Rotation::fromRollPitchYaw(0.3, Pi / 2, 0.2);
  oce::RollPitchYaw A = R.rollPitchYaw();
  EXPECT_NEAR(A.Pitch, Pi / 2, 1e-12);
  EXPECT_EQ(A.Roll, 0.0);
  Rotation Back = Rotation::fromRollPitchYaw(A.Roll, A.Pitch, A.Yaw);
  EXPECT_LT(R.angleTo(Back), 1e-7);
}

TEST(Rotation, EveryRepresentationRoundTrips) {
  std::mt19937 Gen(20261213);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int K = 0; K < 500; ++K) {
    Rotation R = Rotation::fromQuaternion(U(Gen), U(Gen), U(Gen), U(Gen));
    Rotation M = Rotation::fromMatrix(R.matrix());
    Rotation AA = Rotation::fromAxisAngle(R.axis(), R.angle());
    oce::RollPitchYaw A = R.rollPitchYaw();
    Rotation E = Rotation::fromRollPitchYaw(A.Roll, A.Pitch, A.Yaw);
    const Eigen::Quaterniond &Q = R.quaternion();
    Rotation Q2 = Rotation::fromQuaternion(Q.w(), Q.x(), Q.y(), Q.z());
    for (const Rotation *Other : {&M, &AA, &E, &Q2})
      EXPECT_LT(R.angleTo(*Other), 1e-12) << "rotation " << K;
    Vector3 V(U(Gen), U(Gen), U(Gen));
    EXPECT_LT(distance(R * V, Vector3(R.matrix() * V.eigen())), 1e-14);
    EXPECT_LT(distance(R.inverse() * (R * V), V), 1e-14);
  }
}

TEST(Rotation, ComposesLikeMatrices) {
  Rotation A = Rotation::fromAxisAngle(Vector3(1, 2, 3), 0.7);
  Rotation B = Rotation::fromRollPitchYaw(0.1, -0.4, 2.0);
  Eigen::Matrix3d AB = A.matrix() * B.matrix();
  EXPECT_LT(((A * B).matrix() - AB).norm(), 1e-14);
  EXPECT_LT((A * A.inverse()).angle(), 1e-15);
}

TEST(Rotation, InvalidInputIsAnError) {
  Eigen::Matrix3d Scaled = 2.0 * Eigen::Matrix3d::Identity();
  EXPECT_THROW(Rotation::fromMatrix(Scaled), oce::Error);
  Eigen::Matrix3d Reflection = Eigen::Matrix3d::Identity();
  Reflection(2, 2) = -1;
  try {
    Rotation::fromMatrix(Reflection);
    FAIL() << "a reflection is no rotation";
  } catch (const oce::Error &E) {
    EXPECT_NE(std::string(E.what()).find("det R = -1"), std::string::npos)
        << E.what();
  }
  EXPECT_THROW(Rotation::fromAxisAngle(Vector3(0, 0, 0), 1.0), oce::Error);
  EXPECT_THROW(Rotation::fromQuaternion(0, 0, 0, 0), oce::Error);
  EXPECT_THROW(Rotation::fromRollPitchYaw(NAN, 0, 0), oce::Error);
}

} // namespace
