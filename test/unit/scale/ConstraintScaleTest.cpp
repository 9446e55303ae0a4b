//===- ConstraintScaleTest.cpp - 100,000 constraint rows ------------------===//
//
// Issue 9, item 5: an inverse-dynamics system of 100,000 constraint rows.
// A chain of 33,334 boxes hangs from a nail, each joined to the next point
// to point (3 rows a joint, 3 for the nail: 100,002 rows). Hanging straight
// down it is in equilibrium: the force in joint i carries the weight of the
// boxes below it, (N - 1 - i) m g, the nail all N of them, and nothing moves.
// Started with every joint pulled apart, the separations decay critically
// damped, D(t) = D0 (1 + t/tau) e^(-t/tau). The times per evaluation and
// the memory are measured by bench/dynamics/ConstraintScaleBench.cpp
// (docs/performance.md).
//
//===----------------------------------------------------------------------===//

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/RigidBody.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

constexpr double Gravity = 9.81, Mass = 1.0, Length = 0.5;

/// N boxes hanging from a nail at the origin, joint i between box i's bottom
/// and box i+1's top, each joint pulled apart by Gap along z.
struct HangingChain {
  oce::Field_Force Weight{oce::Vector3(0, 0, -Gravity)};
  oce::ID_Nail Nail{oce::Vector3(0, 0, 0)};
  std::vector<std::unique_ptr<oce::ID_Box>> Boxes;
  std::vector<std::unique_ptr<oce::ID_Point>> Points;
  std::vector<oce::PointToPoint *> Joints;
  oce::PointToNail *Top = nullptr;
  oce::InverseDynamics System;

  HangingChain(int N, double Gap) {
    for (int I = 0; I < N; ++I) {
      const double Z = -(I + 0.5) * Length - I * Gap;
      Boxes.push_back(std::make_unique<oce::ID_Box>(
          Mass, oce::Vector3(0.05, 0.05, Length), oce::Vector3(0, 0, Z)));
      Boxes.back()->add_force(Weight);
      System.add_body(*Boxes.back());
    }
    Top = &System.PointToNail(Nail, point(0, +1));
    for (int I = 0; I + 1 < N; ++I)
      Joints.push_back(&System.PointToPoint(point(I, -1), point(I + 1, +1)));
  }
  /// The top (+1) or bottom (-1) of box I.
  oce::ID_Point &point(int I, int End) {
    Points.push_back(std::make_unique<oce::ID_Point>(
        oce::Vector3(0, 0, End * Length / 2), *Boxes[I]));
    return *Points.back();
  }
  int rows() const {
    int R = 0;
    for (const oce::ID_Constraint *C : System.constraints())
      R += C->rows();
    return R;
  }
};

constexpr int Links = 33334;

TEST(ConstraintScale, AHangingChainOf100000RowsCarriesItsWeight) {
  HangingChain C(Links, 0.0);
  ASSERT_EQ(C.rows(), 100002);
  C.System.simulate(0.0, 0.01, 0.01);
  EXPECT_GT(C.System.statistics().Evaluations, 0);
  EXPECT_EQ(C.System.statistics().LeastSquares, 0);
  // The nail carries the whole chain (the force on the box, up).
  const Eigen::VectorXd Top = C.System.lambda(*C.Top);
  const double W = Mass * Gravity;
  EXPECT_NEAR(std::fabs(Top[2]), Links * W, 1e-9 * Links * W);
  EXPECT_NEAR(Top[0], 0.0, 1e-9 * Links * W);
  EXPECT_NEAR(Top[1], 0.0, 1e-9 * Links * W);
  // Joint i carries the boxes below it: (N - 1 - i) m g.
  double Worst = 0, WorstDeviation = 0;
  for (int I = 0; I + 1 < Links; ++I) {
    const Eigen::VectorXd L = C.System.lambda(*C.Joints[I]);
    const double Expected = (Links - 1 - I) * W;
    Worst = std::max({Worst, std::fabs(std::fabs(L[2]) - Expected),
                      std::fabs(L[0]), std::fabs(L[1])});
    WorstDeviation = std::max(
        WorstDeviation, C.System.deviation(*C.Joints[I]).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(Worst, 1e-9 * Links * W);
  EXPECT_LE(WorstDeviation, 1e-9);
  // Nothing moved.
  EXPECT_NEAR(C.Boxes.back()->cm().z(), -(Links - 0.5) * Length, 1e-9);
}

TEST(ConstraintScale, SeparatedJointsOf100000RowsDecayCriticallyDamped) {
  // Every joint pulled apart by 1 mm, from rest: each separation follows
  // D0 (1 + t/tau) e^(-t/tau) (tau = 0.01 s), whatever the forces it takes.
  const double Gap = 1e-3, Tau = 0.01, End = 0.02;
  HangingChain C(Links, Gap);
  C.System.setTimeConstant(Tau);
  C.System.simulate(0.0, End, End);
  const double Expected = Gap * (1 + End / Tau) * std::exp(-End / Tau);
  double Lowest = 1, Highest = 0;
  for (const oce::PointToPoint *J : C.Joints) {
    const Eigen::VectorXd D = C.System.deviation(*J);
    const double Along = std::fabs(D[2]);
    Lowest = std::min(Lowest, Along);
    Highest = std::max(Highest, Along);
    ASSERT_LE(std::hypot(D[0], D[1]), 1e-9);
  }
  EXPECT_NEAR(Lowest, Expected, 1e-4 * Expected);
  EXPECT_NEAR(Highest, Expected, 1e-4 * Expected);
  EXPECT_LE(C.System.deviation(*C.Top).cwiseAbs().maxCoeff(), 1e-9);
}

} // namespace
