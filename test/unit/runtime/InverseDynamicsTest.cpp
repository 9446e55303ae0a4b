//===- InverseDynamicsTest.cpp - Barzel-Barr dynamics against references --===//

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/FlexibleBody.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/structuring/Path.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace {

using oce::Vector3;
using oce::testing::distance;

constexpr double G = 9.81;

TEST(InverseDynamics, AViolatedConstraintDecaysCriticallyDamped) {
  // A free sphere off its nail, moving: D(t) = (D0 + (D0' + D0/tau) t)
  // e^(-t/tau) for each component.
  oce::ID_Sphere Ball(2.0, 0.1, Vector3(0.3, -0.2, 0.1));
  Ball.set_velocity(Vector3(0.5, 0.0, -1.0));
  oce::ID_Nail Nail(Vector3(0, 0, 0));
  oce::ID_Point Centre(Vector3(), Ball);
  oce::InverseDynamics System;
  System.add_body(Ball);
  auto &C = System.PointToNail(Nail, Centre);
  const double Tau = 0.1;
  C.setTau(Tau);
  const Vector3 D0(0.3, -0.2, 0.1), V0(0.5, 0.0, -1.0);
  double Worst = 0;
  System.simulate(0.0, 1.0, 0.01, [&](double T) {
    Vector3 Expected = (D0 + (V0 + D0 / Tau) * T) * std::exp(-T / Tau);
    Worst = std::max(Worst, distance(Vector3(System.deviation(C)), Expected));
  });
  EXPECT_LT(Worst, 0.01 * magnitude(D0)); // within 1 %
}

/// The thesis's box pendulum: 0.5 x 0.05 x 0.05 m, 1 kg, nailed at one end,
/// released horizontal.
struct Pendulum {
  oce::ID_Box Box{1.0, Vector3(0.5, 0.05, 0.05), Vector3(0.25, 0, 0)};
  oce::ID_Nail Nail{Vector3(0, 0, 0)};
  oce::ID_Point End{Vector3(-0.25, 0, 0), Box};
  oce::Field_Force Gravity{Vector3(0, 0, -G)};
  oce::InverseDynamics System;
  Pendulum() {
    Box.add_force(Gravity);
    System.add_body(Box);
    System.PointToNail(Nail, End);
  }
};

TEST(InverseDynamics, PhysicalPendulumPeriodAndEnergy) {
  Pendulum P;
  // Half-periods from the sign changes of the centre's x velocity.
  std::vector<double> Turns;
  double LastT = 0, LastVx = 0;
  double E0 = P.System.energy(), WorstE = 0;
  const double Scale = 1.0 * G * 0.25; // the energy of the drop to the bottom
  P.System.simulate(0.0, 10.0, 1e-3, [&](double T) {
    double Vx = P.Box.velocity().x();
    if (T > 0.1 && LastVx != 0 && (Vx > 0) != (LastVx > 0))
      Turns.push_back(LastT + (T - LastT) * LastVx / (LastVx - Vx));
    LastT = T;
    LastVx = Vx;
    WorstE = std::max(WorstE, std::fabs(P.System.energy() - E0) / Scale);
  });
  ASSERT_GE(Turns.size(), 4u);
  double Period = Turns[2] - Turns[0];
  EXPECT_NEAR(Period / 1.368782, 1.0, 1e-4);
  EXPECT_LE(WorstE, 1e-4);
  // The nail holds.
  EXPECT_LT(distance(P.End.world(), P.Nail.position()), 1e-6);
}

TEST(InverseDynamics, FreeRigidBodyTumblesAboutItsMiddleAxis) {
  Eigen::Matrix3d I = Eigen::Vector3d(1, 2, 3).asDiagonal();
  oce::ID_RigidBody Body(1.0, I);
  Body.set_omega(Vector3(1e-3, 2, 1e-3));
  oce::InverseDynamics System;
  System.add_body(Body);
  const double L0 = magnitude(Body.angularMomentum());
  int SignChanges = 0;
  double Last = Body.omega().y(), WorstL = 0;
  // The body's own angular velocity (in body axes) for the sign of w_y.
  auto OmegaBody = [&Body] {
    return Body.orientation().inverse().rotate(Body.omega());
  };
  Last = OmegaBody().y();
  System.simulate(0.0, 100.0, 0.01, [&](double) {
    double Wy = OmegaBody().y();
    if ((Wy > 0) != (Last > 0))
      ++SignChanges;
    Last = Wy;
    WorstL = std::max(WorstL,
                      std::fabs(magnitude(Body.angularMomentum()) - L0) / L0);
  });
  EXPECT_EQ(SignChanges, 7);
  EXPECT_LE(WorstL, 1e-6);
}

TEST(InverseDynamics, PointTracksItsPath) {
  // A sphere pulled along a circle of radius 0.5 m in 2 s, starting on it.
  std::vector<Vector3> Points;
  std::vector<double> Times;
  for (int K = 0; K <= 8; ++K) {
    double A = 2 * M_PI * K / 8;
    Points.push_back(Vector3(0.5 * std::cos(A), 0.5 * std::sin(A), 0));
    Times.push_back(2.0 * K / 8);
  }
  oce::BezPath Path(Points, Times);
  oce::ID_Sphere Ball(1.0, 0.05, Path.position(0));
  Ball.set_velocity(Path.derivative(0, 1));
  oce::ID_Point Centre(Vector3(), Ball);
  oce::Field_Force Gravity(Vector3(0, 0, -G));
  Ball.add_force(Gravity);
  oce::InverseDynamics System;
  System.add_body(Ball);
  System.PointToPath(Centre, Path);
  double Worst = 0;
  System.simulate(0.0, 2.0, 0.01, [&](double T) {
    Worst = std::max(Worst, distance(Centre.world(), Path.position(T)));
  });
  EXPECT_LE(Worst, 1e-6);
}

TEST(InverseDynamics, BuiltInJacobiansAreTheIdentitiesTheyDeclare) {
  // The engine uses identityJacobian(P) = s instead of J's block s I.
  oce::ID_Sphere A(1.0, 0.1, Vector3(0, 0, 0)), B(1.0, 0.1, Vector3(1, 0, 0));
  oce::ID_Point PA(Vector3(), A), PB(Vector3(), B);
  oce::ID_Nail Nail(Vector3(0.2, 0.1, 0));
  oce::BezPath Line({Vector3(0, 0, 0), Vector3(0.5, 1, 0), Vector3(1, 1, 1)},
                    {0.0, 0.5, 1.0});
  oce::PointToNail ToNail(Nail, PA);
  oce::PointToPoint ToPoint(PA, PB);
  oce::PointToPath ToPath(PA, Line);
  Eigen::VectorXd Pos(6), Vel(6);
  Pos << 0.3, -0.2, 0.5, 1.1, 0.4, -0.3;
  Vel << 0.1, 0.2, -0.3, 0.4, -0.5, 0.6;
  for (const oce::ID_Constraint *C :
       std::vector<const oce::ID_Constraint *>{&ToNail, &ToPoint, &ToPath}) {
    const Eigen::Index K = 3 * static_cast<Eigen::Index>(C->points().size());
    oce::ConstraintTerms Tm;
    const Eigen::VectorXd P0 = Pos.head(K), V0 = Vel.head(K);
    C->evaluate(0.3, P0, V0, Tm);
    for (std::size_t P = 0; P < C->points().size(); ++P) {
      const double S = C->identityJacobian(static_cast<int>(P));
      ASSERT_NE(S, 0.0) << C->name();
      EXPECT_EQ(Tm.J.middleCols<3>(3 * P), S * Eigen::Matrix3d::Identity())
          << C->name() << " point " << P;
    }
  }
}

TEST(InverseDynamics, RedundantConstraintsRunWithoutNaNAndWarn) {
  Pendulum P;
  P.System.PointToNail(P.Nail, P.End); // the same point nailed twice
  std::vector<std::string> Seen;
  P.System.onWarning([&Seen](const std::string &W) { Seen.push_back(W); });
  P.System.simulate(0.0, 1.0, 0.01);
  EXPECT_TRUE(P.Box.cm().eigen().allFinite());
  EXPECT_LT(distance(P.End.world(), P.Nail.position()), 1e-6);
  ASSERT_FALSE(Seen.empty());
  EXPECT_NE(Seen[0].find("PointToNail"), std::string::npos) << Seen[0];
  // With the singular system's condition estimate (infinite or huge).
  EXPECT_NE(Seen[0].find("singular or ill-conditioned: condition estimate "),
            std::string::npos)
      << Seen[0];
  EXPECT_GT(P.System.statistics().LeastSquares, 0);
}

TEST(InverseDynamics, ConflictingConstraintsAreALeastSquaresCompromise) {
  Pendulum P;
  oce::ID_Nail Other(Vector3(0.0, 0.1, 0.0));
  P.System.PointToNail(Other, P.End); // the same point, another nail
  P.System.onWarning([](const std::string &) {});
  P.System.simulate(0.0, 1.0, 0.01);
  EXPECT_TRUE(P.Box.cm().eigen().allFinite());
  // The point settles between the two nails.
  EXPECT_LT(distance(P.End.world(), Vector3(0, 0.05, 0)), 0.02);
}

TEST(InverseDynamics, UserDeviationWithDerivativesByAD) {
  // A ball on a massless rod of length 0.5 to a nail at the origin, as a
  // deviation |p - n| - L: a spherical pendulum swinging around.
  oce::ID_Sphere Ball(1.0, 0.02, Vector3(0.5, 0, 0));
  Ball.set_velocity(Vector3(0, 1.5, 0));
  oce::Field_Force Gravity(Vector3(0, 0, -G));
  Ball.add_force(Gravity);
  oce::ID_Point Centre(Vector3(), Ball);
  auto Rod = [](const auto &Z) {
    using T = typename std::decay_t<decltype(Z)>::Scalar;
    oce::VectorX<T> D(1);
    D[0] = sqrt(Z[0] * Z[0] + Z[1] * Z[1] + Z[2] * Z[2]) - 0.5;
    return D;
  };
  oce::InverseDynamics System;
  System.add_body(Ball);
  auto &C = System.add_constraint(
      std::make_unique<oce::DeviationConstraint<decltype(Rod)>>(
          "rod", std::vector<oce::ID_Point *>{&Centre}, 1, Rod));
  double Worst = 0, E0 = System.energy(), WorstE = 0;
  System.simulate(0.0, 5.0, 0.01, [&](double) {
    Worst = std::max(Worst, std::fabs(System.deviation(C)[0]));
    WorstE = std::max(WorstE, std::fabs(System.energy() - E0));
  });
  // Without the curvature term (v^T D_pp v) the rod would stretch by
  // centimetres; with it the deviation stays at the integrator's error.
  EXPECT_LT(Worst, 1e-6);
  EXPECT_LT(WorstE / (1.0 * G * 0.5), 1e-4);
}

TEST(InverseDynamics, FlexibleBodyForcesAreThoseOfEverySpring) {
  // A 4 x 3 x 3 lattice, deformed and moving: the forces (computed on the
  // joined springs) against the sum over the thesis's 28 springs of every
  // hexahedron, damping included, and the spring energy's gradient.
  const double K = 250.0, C = 0.7;
  oce::ID_FBody Cube(2.0, Vector3(0, 0, 0), Vector3(1.0, 0.8, 0.6), 4, 3, 3, K,
                     C);
  const int N = Cube.nodeCount();
  ASSERT_EQ(Cube.springs().size(), 3u * 2u * 2u * 28u);
  // Unique pairs: 3 * 3 * 3 edges in x, ... fewer than the thesis's list.
  EXPECT_LT(Cube.joinedSprings().size(), Cube.springs().size());
  std::vector<double> Y(Cube.stateSize());
  Cube.writeState(Y.data());
  for (int I = 0; I < N; ++I)
    for (int A = 0; A < 3; ++A) {
      Y[6 * I + A] += 0.05 * std::sin(1.7 * I + 2.3 * A);    // position
      Y[6 * I + 3 + A] = 0.01 * std::cos(0.9 * I + 1.1 * A); // momentum
    }
  Cube.readState(Y.data());
  Cube.computeExternalForces(0.0);
  std::vector<double> DY(Y.size());
  Cube.derivative(DY.data());
  const double M = 2.0 / N;
  std::vector<Eigen::Vector3d> Expected(N, Eigen::Vector3d::Zero());
  double Energy = 0;
  for (const oce::F_Spring &S : Cube.springs()) {
    Eigen::Vector3d D =
        Cube.nodePosition(S.B).eigen() - Cube.nodePosition(S.A).eigen();
    Eigen::Vector3d U = D.normalized();
    Eigen::Vector3d Dv =
        Cube.nodeVelocity(S.B).eigen() - Cube.nodeVelocity(S.A).eigen();
    double Tension = K * (D.norm() - S.RestLength) + C * U.dot(Dv);
    Expected[S.A] += Tension * U;
    Expected[S.B] -= Tension * U;
    Energy += 0.5 * K * std::pow(D.norm() - S.RestLength, 2);
  }
  double Worst = 0, Scale = 0;
  for (int I = 0; I < N; ++I) {
    Eigen::Vector3d F(DY[6 * I + 3], DY[6 * I + 4], DY[6 * I + 5]);
    Worst = std::max(Worst, (F - Expected[I]).norm());
    Scale = std::max(Scale, Expected[I].norm());
    EXPECT_NEAR(DY[6 * I], Y[6 * I + 3] / M, 1e-12);
  }
  ASSERT_GT(Scale, 1.0);
  EXPECT_LT(Worst, 1e-12 * Scale);
  EXPECT_NEAR(Cube.potentialEnergy(), Energy, 1e-12 * Energy);
  // The elastic force is -dU/dx (central differences on one coordinate).
  oce::ID_FBody Still(2.0, Vector3(0, 0, 0), Vector3(1.0, 0.8, 0.6), 4, 3, 3,
                      K);
  for (int I = 0; I < N; ++I)
    for (int A = 3; A < 6; ++A)
      Y[6 * I + A] = 0;
  const int Node = 17, Axis = 1;
  const double H = 1e-6;
  Y[6 * Node + Axis] += H;
  Still.readState(Y.data());
  double Up = Still.potentialEnergy();
  Y[6 * Node + Axis] -= 2 * H;
  Still.readState(Y.data());
  double Down = Still.potentialEnergy();
  Y[6 * Node + Axis] += H;
  Still.readState(Y.data());
  Still.computeExternalForces(0.0);
  Still.derivative(DY.data());
  EXPECT_NEAR(DY[6 * Node + 3 + Axis], -(Up - Down) / (2 * H), 1e-6);
}

TEST(InverseDynamics, FlexibleCubeHangsFromANail) {
  oce::ID_FBody Cube(1.0, Vector3(0, 0, -1), Vector3(1, 1, 0), 3, 3, 3, 300.0,
                     0.5);
  oce::Field_Force Gravity(Vector3(0, 0, -G));
  Cube.add_force(Gravity);
  oce::ID_Nail Nail(Vector3(0, 0, 0));
  oce::ID_Point Corner(Vector3(0, 0, 0), Cube); // a rest-shape corner
  oce::InverseDynamics System;
  System.add_body(Cube);
  System.PointToNail(Nail, Corner);
  EXPECT_EQ(Cube.springs().size(), 8u * 28u);
  System.simulate(0.0, 2.0, 0.01);
  for (int N = 0; N < Cube.nodeCount(); ++N)
    ASSERT_TRUE(Cube.nodePosition(N).eigen().allFinite());
  EXPECT_LT(distance(Corner.world(), Nail.position()), 1e-6);
  // It hangs: the far corner fell below the nail.
  EXPECT_LT(Cube.nodePosition(Cube.node(2, 2, 2)).z(), -0.1);
}

TEST(InverseDynamics, StiffLatticeNeedsAnImplicitIntegrator) {
  // A 6^3 cube nailed at a corner, springs 10x scene S2's (no damping):
  // its fastest modes are near 6000 rad/s, several times 1 / (1 ms). The
  // system is conservative, so its energy must not grow. Adams with its
  // fixed-point iteration feeds those modes (here by about 0.09 m g L in
  // the first second, and on); BDF of order 2 with GMRES keeps the energy
  // and the nail.
  auto Run = [](oce::OdeMethod M, double Tol, int Order, double &Rise,
                double &Nail) {
    oce::ID_FBody Cube(1.0, Vector3(0, 0, -1), Vector3(1, 1, 0), 6, 6, 6,
                       10 * 3000.0 / 5);
    oce::Field_Force Gravity(Vector3(0, 0, -G));
    Cube.add_force(Gravity);
    oce::ID_Nail Pin(Vector3(0, 0, 0));
    oce::ID_Point Corner(Vector3(0, 0, 0), Cube);
    oce::InverseDynamics System;
    System.setIntegrator(M, Tol, Order);
    System.add_body(Cube);
    System.PointToNail(Pin, Corner);
    const double E0 = System.energy();
    Rise = Nail = 0;
    System.simulate(0.0, 1.0, 1e-3, [&](double) {
      Rise = std::max(Rise, (System.energy() - E0) / (1.0 * G * 1.0));
      Nail = std::max(Nail, distance(Corner.world(), Pin.position()));
    });
    return System.statistics();
  };
  double Rise = 0, Nail = 0;
  oce::InverseDynamicsStatistics St =
      Run(oce::OdeMethod::BDFKrylov, 1e-6, 2, Rise, Nail);
  EXPECT_GT(St.Integrator.LinearIterations, 0);
  EXPECT_LT(Rise, 1e-5); // of m g L
  EXPECT_LT(Nail, 1e-9);
  Run(oce::OdeMethod::Adams, 1e-6, 0, Rise, Nail);
  EXPECT_GT(Rise, 0.01);
  EXPECT_THROW(
      oce::InverseDynamics().setIntegrator(oce::OdeMethod::BDF, 1e-6, -1),
      oce::Error);
}

TEST(InverseDynamics, FlexibleBodyPreconditionerInvertsItsNewtonMatrix) {
  // A damped 4 x 3 x 3 lattice stretched by 10 % (every spring in tension)
  // and at rest: there the preconditioner's matrix is exactly
  // I - gamma J, J the Jacobian of the body's derivative, here by central
  // differences. Then moving and compressed: still close to it.
  oce::ID_FBody Cube(2.0, Vector3(0, 0, 0), Vector3(1.0, 0.8, 0.6), 4, 3, 3,
                     250.0, 0.7);
  const int N = Cube.stateSize();
  std::vector<double> Y(N);
  Cube.writeState(Y.data());
  for (int I = 0; I < N; I += 6)
    for (int A = 0; A < 3; ++A)
      Y[I + A] *= 1.1;
  auto Jacobian = [&Cube, N](std::vector<double> At) {
    Eigen::MatrixXd J(N, N);
    std::vector<double> Up(N), Down(N);
    for (int C = 0; C < N; ++C) {
      const double H = 1e-6, Y0 = At[C];
      At[C] = Y0 + H;
      Cube.readState(At.data());
      Cube.computeExternalForces(0.0);
      Cube.derivative(Up.data());
      At[C] = Y0 - H;
      Cube.readState(At.data());
      Cube.computeExternalForces(0.0);
      Cube.derivative(Down.data());
      At[C] = Y0;
      for (int R = 0; R < N; ++R)
        J(R, C) = (Up[R] - Down[R]) / (2 * H);
    }
    Cube.readState(At.data());
    return J;
  };
  auto Error = [&](const std::vector<double> &At, double Gamma) {
    const Eigen::MatrixXd M =
        Eigen::MatrixXd::Identity(N, N) - Gamma * Jacobian(At);
    EXPECT_TRUE(Cube.preconditionerSetup(Gamma, true));
    EXPECT_FALSE(Cube.preconditionerSetup(Gamma, false)); // J kept
    double Worst = 0;
    Eigen::VectorXd V(N), Z(N);
    for (int K = 0; K < 4; ++K) {
      for (int I = 0; I < N; ++I)
        V[I] = std::sin(1.3 * I + 0.7 * K);
      const Eigen::VectorXd R = M * V;
      Cube.preconditionerSolve(R.data(), Z.data());
      Worst = std::max(Worst, (Z - V).norm() / V.norm());
    }
    return Worst;
  };
  // gamma about 2/3 h at h = 1 ms and 10 ms.
  EXPECT_LT(Error(Y, 6.7e-4), 1e-6);
  EXPECT_LT(Error(Y, 6.7e-3), 1e-6);
  oce::ID_FBody Fresh(2.0, Vector3(0, 0, 0), Vector3(1.0, 0.8, 0.6), 4, 3, 3,
                      250.0, 0.7);
  Fresh.writeState(Y.data());
  for (int I = 0; I < N; ++I)
    Y[I] += (I % 6 < 3 ? 0.03 : 0.01) * std::sin(1.7 * I);
  // Left out there: a compressed spring's negative (T / l)(I - u u^T) and
  // the dampers' turning with the springs.
  EXPECT_LT(Error(Y, 6.7e-4), 0.1);
  // A rigid body's default: z = r.
  oce::ID_Sphere Ball(1.0, 0.1, Vector3(0, 0, 0));
  EXPECT_FALSE(Ball.preconditionerSetup(1e-3, false));
  double R[13], Z[13];
  for (int I = 0; I < 13; ++I)
    R[I] = I;
  Ball.preconditionerSolve(R, Z);
  for (int I = 0; I < 13; ++I)
    EXPECT_EQ(Z[I], R[I]);
}

TEST(InverseDynamics, PreconditionedLatticeAgreesWithTheUnpreconditioned) {
  // A 5^3 cube hanging from a nail, scene S2's springs, BDFKrylov of order
  // 2: with the lattice's Newton matrix as preconditioner GMRES converges
  // in far fewer iterations, and the motion is the same.
  auto Run = [](bool Precondition, std::vector<Vector3> &Nodes) {
    oce::ID_FBody Cube(1.0, Vector3(0, 0, -1), Vector3(1, 1, 0), 5, 5, 5,
                       3000.0 / 4);
    oce::Field_Force Gravity(Vector3(0, 0, -G));
    Cube.add_force(Gravity);
    oce::ID_Nail Pin(Vector3(0, 0, 0));
    oce::ID_Point Corner(Vector3(0, 0, 0), Cube);
    oce::InverseDynamics System;
    System.setIntegrator(oce::OdeMethod::BDFKrylov, 1e-6, 2);
    EXPECT_FALSE(System.preconditioning());
    System.setPreconditioning(Precondition);
    System.add_body(Cube);
    System.PointToNail(Pin, Corner);
    const double E0 = System.energy();
    double Rise = 0;
    System.simulate(0.0, 0.5, 1e-3, [&](double) {
      Rise = std::max(Rise, (System.energy() - E0) / (1.0 * G * 1.0));
    });
    EXPECT_LT(Rise, 1e-5);
    // Held to about the tolerance times the root of the state's size (750):
    // the error test is a root mean square, and the preconditioned steps
    // are long enough for it to matter.
    EXPECT_LT(distance(Corner.world(), Pin.position()), 3e-5);
    Nodes.clear();
    for (int I = 0; I < Cube.nodeCount(); ++I)
      Nodes.push_back(Cube.nodePosition(I));
    return System.statistics().Integrator;
  };
  std::vector<Vector3> Plain, Preconditioned;
  oce::OdeStatistics Without = Run(false, Plain);
  oce::OdeStatistics With = Run(true, Preconditioned);
  EXPECT_EQ(Without.PreconditionerSolves, 0);
  EXPECT_GT(With.PreconditionerEvaluations, 0);
  EXPECT_GT(With.PreconditionerSolves, 0);
  EXPECT_LT(With.LinearIterations, Without.LinearIterations / 2)
      << With.LinearIterations << " against " << Without.LinearIterations;
  double Worst = 0;
  for (std::size_t I = 0; I < Plain.size(); ++I)
    Worst = std::max(Worst, distance(Plain[I], Preconditioned[I]));
  EXPECT_LT(Worst, 1e-4); // m, of a cube that swung about 0.5 m
}

TEST(InverseDynamics, LooserKrylovSettingsKeepTheLatticesAccuracy) {
  // The cube above, unpreconditioned: GMRES with a Krylov dimension of 8
  // stopping at 0.5 of Newton's tolerance (setKrylov) takes fewer
  // evaluations than SUNDIALS' 5 and 0.05, and is as close to a reference
  // (Dormand-Prince at 1e-10).
  auto Run = [](oce::OdeMethod Method, double Tol, int Dimension, double Factor,
                std::vector<Vector3> &Nodes) {
    oce::ID_FBody Cube(1.0, Vector3(0, 0, -1), Vector3(1, 1, 0), 5, 5, 5,
                       3000.0 / 4);
    oce::Field_Force Gravity(Vector3(0, 0, -G));
    Cube.add_force(Gravity);
    oce::ID_Nail Pin(Vector3(0, 0, 0));
    oce::ID_Point Corner(Vector3(0, 0, 0), Cube);
    oce::InverseDynamics System;
    System.setIntegrator(Method, Tol, 2);
    System.setKrylov(Dimension, Factor);
    System.add_body(Cube);
    System.PointToNail(Pin, Corner);
    const double E0 = System.energy();
    double Rise = 0;
    System.simulate(0.0, 0.5, 1e-3, [&](double) {
      Rise = std::max(Rise, (System.energy() - E0) / (1.0 * G * 1.0));
    });
    EXPECT_LT(Rise, 1e-5);
    EXPECT_LT(distance(Corner.world(), Pin.position()), 1e-9);
    Nodes.clear();
    for (int I = 0; I < Cube.nodeCount(); ++I)
      Nodes.push_back(Cube.nodePosition(I));
    return System.statistics().Evaluations;
  };
  auto Worst = [](const std::vector<Vector3> &A,
                  const std::vector<Vector3> &B) {
    double W = 0;
    for (std::size_t I = 0; I < A.size(); ++I)
      W = std::max(W, distance(A[I], B[I]));
    return W;
  };
  std::vector<Vector3> Reference, Default, Looser;
  Run(oce::OdeMethod::RungeKutta5, 1e-10, 0, 0.0, Reference);
  const long Before = Run(oce::OdeMethod::BDFKrylov, 1e-6, 0, 0.0, Default);
  const long After = Run(oce::OdeMethod::BDFKrylov, 1e-6, 8, 0.5, Looser);
  EXPECT_LT(After, Before);
  const double ErrorBefore = Worst(Default, Reference),
               ErrorAfter = Worst(Looser, Reference);
  EXPECT_LT(ErrorAfter, std::max(2 * ErrorBefore, 1e-5))
      << ErrorAfter << " m against " << ErrorBefore << " m";
  oce::InverseDynamics System;
  EXPECT_THROW(System.setKrylov(-1, 0.5), oce::Error);
  EXPECT_THROW(System.setKrylov(8, -0.5), oce::Error);
}

TEST(InverseDynamics, RigidAndFlexibleBodiesMix) {
  // Thesis fig. 8.3: a cylinder pendulum nailed at one end, a flexible
  // cube hanging from its free end.
  oce::ID_Cylinder Rod(1.0, 0.03, Vector3(0, 0, 0), Vector3(0.6, 0, 0));
  oce::ID_FBody Cube(0.5, Vector3(0.5, -0.1, -0.2), Vector3(0.7, 0.1, 0.0), 2,
                     2, 2, 200.0, 0.2);
  oce::Field_Force Gravity(Vector3(0, 0, -G));
  Rod.add_force(Gravity);
  Cube.add_force(Gravity);
  oce::ID_Nail Nail(Vector3(0, 0, 0));
  oce::ID_Point RodStart(Rod.end1(), Rod), RodEnd(Rod.end2(), Rod);
  oce::ID_Point CubeTop(Vector3(0.6, 0.0, 0.0), Cube);
  oce::InverseDynamics System;
  System.add_body(Rod);
  System.add_body(Cube);
  System.PointToNail(Nail, RodStart);
  System.PointToPoint(RodEnd, CubeTop);
  System.simulate(0.0, 2.0, 0.01);
  EXPECT_LT(distance(RodStart.world(), Nail.position()), 1e-5);
  EXPECT_LT(distance(RodEnd.world(), CubeTop.world()), 1e-5);
  EXPECT_LT(Rod.cm().z(), -0.05); // it swung down
}

TEST(InverseDynamics, BadSetUpIsAnError) {
  oce::InverseDynamics Empty;
  EXPECT_THROW(Empty.simulate(0, 1, 0.1), oce::Error);
  oce::ID_Sphere A(1.0, 0.1, Vector3()), B(1.0, 0.1, Vector3(1, 0, 0));
  oce::ID_Point PB(Vector3(), B);
  oce::ID_Nail N{Vector3()};
  oce::InverseDynamics System;
  System.add_body(A);
  System.PointToNail(N, PB); // B was never added
  EXPECT_THROW(System.simulate(0, 1, 0.1), oce::Error);
  EXPECT_THROW(oce::ID_Sphere(-1.0, 0.1, Vector3()), oce::Error);
  EXPECT_THROW(System.add_body(A), oce::Error);
}

} // namespace

namespace {

// A force that turns NaN at t = 0.3 s: the run must stop there, naming the
// time, the body and the variable, not carry on with garbage.
TEST(InverseDynamics, NonFiniteForceStopsTheRunNamingTimeBodyAndVariable) {
  oce::ID_Sphere Ball(1.0, 0.1, Vector3(0, 0, 0));
  Ball.setName("ball");
  oce::ID_Point Centre(Vector3(0, 0, 0), Ball);
  oce::Point_force Push(Centre, [](double T) {
    return T < 0.3 ? Vector3(0, 1, 0) : Vector3(0, std::nan(""), 0);
  });
  Ball.add_force(Push);
  oce::InverseDynamics System;
  System.add_body(Ball);
  double LastFrame = -1;
  try {
    System.simulate(0.0, 1.0, 0.01, [&](double T) { LastFrame = T; });
    FAIL() << "no error";
  } catch (const oce::NonFiniteStateError &E) {
    const std::string M = E.what();
    std::cout << "the message: " << M << "\n";
    EXPECT_NE(M.find("ID_Sphere 'ball'"), std::string::npos) << M;
    EXPECT_NE(M.find("momentum y"), std::string::npos) << M;
    EXPECT_NE(M.find("NaN"), std::string::npos) << M;
    // The time named is where the force went bad (an evaluation just past
    // 0.3 s), and no frame after it was drawn.
    const double At = std::stod(M.substr(M.find("t = ") + 4));
    EXPECT_GE(At, 0.3);
    EXPECT_LT(At, 0.32);
    EXPECT_LT(LastFrame, 0.3 + 1e-12);
  }
}

TEST(InverseDynamics, StateNamesSayWhichVariable) {
  oce::ID_Box Brick(1.0, Vector3(1, 1, 1), Vector3(0, 0, 0));
  EXPECT_EQ(Brick.stateName(0), "position x");
  EXPECT_EQ(Brick.stateName(8), "momentum y");
  EXPECT_EQ(Brick.stateName(12), "angular momentum z");
  oce::ID_FBody Jelly(1.0, Vector3(0, 0, 0), Vector3(1, 1, 1), 2, 3, 4);
  // Node 7 is (1, 0, 1) on a 2 x 3 lattice; its fifth value is momentum y.
  EXPECT_EQ(Jelly.stateName(6 * 7 + 4), "node 7 (1, 0, 1) momentum y");
}

} // namespace
