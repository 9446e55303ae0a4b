//===- SpringLanesTest.cpp - A lattice's springs as arrays ----------------===//
//
// The lanes give the forces of a loop over the springs one by one: Hooke's
// law along each spring, the damping along it, nothing for coincident ends,
// on lattices whose rows are too short for some offsets to be springs.
//
//===----------------------------------------------------------------------===//

#include "oce/mathspec/SpringLanes.h"
#include "oce/mathspec/FlexibleBody.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

/// The forces spring by spring, as the thesis writes them.
Eigen::MatrixX3d springBySpring(const std::vector<oce::F_Spring> &Springs,
                                const Eigen::MatrixX3d &X,
                                const Eigen::MatrixX3d &P, double InvMass) {
  Eigen::MatrixX3d F = Eigen::MatrixX3d::Zero(X.rows(), 3);
  for (const oce::F_Spring &S : Springs) {
    const Eigen::Vector3d D = (X.row(S.B) - X.row(S.A)).transpose();
    const double L = D.norm();
    if (L == 0)
      continue;
    const Eigen::Vector3d U = D / L;
    const Eigen::Vector3d Dv = InvMass * (P.row(S.B) - P.row(S.A)).transpose();
    const double Tension = S.K * (L - S.RestLength) + S.Damping * U.dot(Dv);
    F.row(S.A) += Tension * U.transpose();
    F.row(S.B) -= Tension * U.transpose();
  }
  return F;
}

struct Lattice {
  oce::ID_FBody Body;
  Eigen::MatrixX3d X, P;
  explicit Lattice(int Nx, int Ny, int Nz, double Damping, unsigned Seed)
      : Body(2.0, oce::Vector3(0, 0, 0), oce::Vector3(1, 2, 3), Nx, Ny, Nz,
             50.0, Damping) {
    std::mt19937 Random(Seed);
    std::uniform_real_distribution<double> Shake(-0.05, 0.05);
    const int N = Body.nodeCount();
    X.resize(N, 3);
    P.resize(N, 3);
    for (int I = 0; I < N; ++I)
      for (int C = 0; C < 3; ++C) {
        X(I, C) = Body.nodePosition(I)[C] + Shake(Random);
        P(I, C) = Shake(Random);
      }
  }
};

void expectSameForces(const Lattice &L, double InvMass) {
  oce::SpringLanes Lanes;
  Lanes.build(L.Body.joinedSprings());
  Eigen::MatrixX3d F = Eigen::MatrixX3d::Zero(L.X.rows(), 3);
  Lanes.addForces(L.X, L.P, InvMass, F);
  const Eigen::MatrixX3d Expected =
      springBySpring(L.Body.joinedSprings(), L.X, L.P, InvMass);
  ASSERT_GT(Expected.norm(), 1.0);
  EXPECT_LE((F - Expected).cwiseAbs().maxCoeff(), 1e-12 * Expected.norm());
}

TEST(SpringLanes, HookesLawOnEveryPair) {
  expectSameForces(Lattice(5, 4, 3, 0.0, 1), 1.0);
}

TEST(SpringLanes, DampingAlongTheSpring) {
  expectSameForces(Lattice(4, 3, 5, 0.7, 2), 3.0);
}

TEST(SpringLanes, RowsOfTwoPoints) {
  // With two points in a row, the offset of (1, 0, 0) is also that of
  // (-1, 1, 0): a lane holds springs of two directions.
  expectSameForces(Lattice(2, 2, 2, 0.3, 3), 1.0);
  expectSameForces(Lattice(2, 3, 4, 0.0, 4), 1.0);
}

TEST(SpringLanes, OneLanePerOffsetOnALatticeOfHexahedra) {
  Lattice L(6, 5, 4, 0.0, 5);
  oce::SpringLanes Lanes;
  Lanes.build(L.Body.joinedSprings());
  EXPECT_EQ(Lanes.laneCount(), 13);
  // The gaps at the faces: more elements than springs, but not many more.
  const int Springs = static_cast<int>(L.Body.joinedSprings().size());
  EXPECT_GE(Lanes.elementCount(), Springs);
  EXPECT_LE(Lanes.elementCount(), 2 * Springs);
}

TEST(SpringLanes, CoincidentEndsPullNowhere) {
  Lattice L(3, 3, 3, 0.5, 6);
  L.X.row(4) = L.X.row(13); // a spring's ends at one place
  oce::SpringLanes Lanes;
  Lanes.build(L.Body.joinedSprings());
  Eigen::MatrixX3d F = Eigen::MatrixX3d::Zero(L.X.rows(), 3);
  Lanes.addForces(L.X, L.P, 1.0, F);
  EXPECT_TRUE(F.allFinite());
  const Eigen::MatrixX3d Expected =
      springBySpring(L.Body.joinedSprings(), L.X, L.P, 1.0);
  EXPECT_LE((F - Expected).cwiseAbs().maxCoeff(), 1e-12 * Expected.norm());
}

} // namespace
