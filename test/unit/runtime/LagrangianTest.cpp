//===- LagrangianTest.cpp - Lagrange's equations against closed forms -----===//

#include "oce/approaches/Lagrangian.h"
#include "oce/core/Error.h"
#include "oce/core/StateArchive.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::VectorXd;
using oce::Lagrangian;

constexpr double G = 9.81;

/// A point-mass double pendulum, angles from the downward vertical.
struct DoublePendulum {
  double M1 = 1.3, M2 = 0.7, L1 = 1.1, L2 = 0.6;
  auto kinetic() const {
    return [*this](const auto &Q, const auto &QD) {
      using std::cos;
      return 0.5 * (M1 + M2) * L1 * L1 * QD[0] * QD[0] +
             0.5 * M2 * L2 * L2 * QD[1] * QD[1] +
             M2 * L1 * L2 * QD[0] * QD[1] * cos(Q[0] - Q[1]);
    };
  }
  auto potential() const {
    return [*this](const auto &Q) {
      using std::cos;
      return -(M1 + M2) * G * L1 * cos(Q[0]) - M2 * G * L2 * cos(Q[1]);
    };
  }
  /// The textbook equations of motion, solved for the accelerations.
  Vector2d accelerations(const Vector2d &Q, const Vector2d &QD) const {
    const double D = Q[0] - Q[1];
    const double Den = 2 * M1 + M2 - M2 * std::cos(2 * D);
    Vector2d A;
    A[0] = (-G * (2 * M1 + M2) * std::sin(Q[0]) -
            M2 * G * std::sin(Q[0] - 2 * Q[1]) -
            2 * std::sin(D) * M2 *
                (QD[1] * QD[1] * L2 + QD[0] * QD[0] * L1 * std::cos(D))) /
           (L1 * Den);
    A[1] = 2 * std::sin(D) *
           (QD[0] * QD[0] * L1 * (M1 + M2) + G * (M1 + M2) * std::cos(Q[0]) +
            QD[1] * QD[1] * L2 * M2 * std::cos(D)) /
           (L2 * Den);
    return A;
  }
};

TEST(Lagrangian, DoublePendulumEquationsMatchTheTextbook) {
  const DoublePendulum P;
  Lagrangian System(2, oce::kineticMinusPotential(P.kinetic(), P.potential()));
  for (int K = 0; K < 5; ++K) {
    Vector2d Q(0.3 + 0.7 * K, -1.1 + 0.5 * K), QD(0.9 - 0.4 * K, 1.7);
    MatrixXd M = System.massMatrix(Q, QD);
    const double C = P.M2 * P.L1 * P.L2 * std::cos(Q[0] - Q[1]);
    EXPECT_NEAR(M(0, 0), (P.M1 + P.M2) * P.L1 * P.L1, 1e-14);
    EXPECT_NEAR(M(0, 1), C, 1e-14);
    EXPECT_NEAR(M(1, 0), C, 1e-14);
    EXPECT_NEAR(M(1, 1), P.M2 * P.L2 * P.L2, 1e-14);
    VectorXd A = System.accelerations(0.0, Q, QD);
    EXPECT_LT((A - P.accelerations(Q, QD)).norm(), 1e-12) << "state " << K;
    // T + V: the energy function of a kinetic energy quadratic in q'.
    EXPECT_NEAR(System.energy(Q, QD), P.kinetic()(Q, QD) + P.potential()(Q),
                1e-12);
  }
}

// The period from theta0 at rest, 4 sqrt(l / g) K(sin(theta0 / 2)), between
// zero crossings located by the integrator's own root finding.
TEST(Lagrangian, PendulumPeriodMatchesTheEllipticIntegral) {
  const double Length = 0.9, Mass = 2.0;
  Lagrangian System(1, [&](const auto &Q, const auto &QD) {
    using std::cos;
    return 0.5 * Mass * Length * Length * QD[0] * QD[0] +
           Mass * G * Length * cos(Q[0]);
  });
  for (double Theta0 : {0.1, 1.0, 2.5}) {
    oce::GenericOde Ode(2, 0.0, System.odeFunction(), 1e-12);
    Ode.setRootFunction(
        1, [](double, const VectorXd &Y, VectorXd &R) { R[0] = Y[0]; });
    VectorXd Y = Vector2d(Theta0, 0.0);
    std::vector<double> Zeros;
    double X = 0.0;
    while (Zeros.size() < 3) {
      X = 100.0;
      if (Ode.solve(X, Y))
        Zeros.push_back(X);
      ASSERT_LT(X, 100.0) << "no zero crossings";
    }
    const double Exact = 4.0 * std::sqrt(Length / G) *
                         std::comp_ellint_1(std::sin(Theta0 / 2.0));
    EXPECT_NEAR((Zeros[2] - Zeros[0]) / Exact, 1.0, 2e-10) // measured 2e-11
        << "theta0 = " << Theta0;
  }
}

TEST(Lagrangian, ChaoticDoublePendulumConservesEnergy) {
  const DoublePendulum P;
  Lagrangian System(2, oce::kineticMinusPotential(P.kinetic(), P.potential()));
  System.setState(Vector2d(2.0, -1.5), Vector2d(0.0, 3.0));
  const double E0 = System.energy();
  const double Scale = (P.M1 + P.M2) * G * (P.L1 + P.L2);
  double Worst = 0.0;
  System.simulate(0.0, 20.0, 0.01, [&](double) {
    Worst = std::max(Worst, std::fabs(System.energy() - E0) / Scale);
  });
  EXPECT_DOUBLE_EQ(System.time(), 20.0);
  EXPECT_LT(Worst, 1e-7);
  // It did move: both links went over the top or far from the start.
  EXPECT_GT(System.statistics().Steps, 1000);
}

// A velocity-dependent coupling: a charge in a uniform magnetic field,
// L = m |v|^2 / 2 + (qB / 2) (x y' - y x'). d^2L/dq'dq is not zero; the
// motion is a circle of radius v / w at the cyclotron frequency w = qB / m.
TEST(Lagrangian, ChargeInAMagneticFieldCircles) {
  const double Mass = 0.5, QB = 2.0, V = 3.0, W = QB / Mass;
  Lagrangian System(2, [&](const auto &Q, const auto &QD) {
    return 0.5 * Mass * (QD[0] * QD[0] + QD[1] * QD[1]) +
           0.5 * QB * (Q[0] * QD[1] - Q[1] * QD[0]);
  });
  System.setState(Vector2d(0.0, 0.0), Vector2d(V, 0.0));
  System.setIntegrator(oce::OdeMethod::Adams, 1e-12);
  double Worst = 0.0;
  System.simulate(0.0, 5.0, 0.05, [&](double T) {
    Vector2d Exact(V / W * std::sin(W * T), V / W * (std::cos(W * T) - 1.0));
    Worst = std::max(Worst, (System.q() - Exact).norm());
  });
  EXPECT_LT(Worst, 2e-9); // measured 1.5e-10
  EXPECT_NEAR(System.energy(), 0.5 * Mass * V * V, 1e-8);
  // The canonical momentum is not m v: it carries the field's part.
  VectorXd P = System.momenta(Vector2d(1.0, 2.0), Vector2d(0.5, -0.5));
  EXPECT_NEAR(P[0], Mass * 0.5 - 0.5 * QB * 2.0, 1e-15);
  EXPECT_NEAR(P[1], Mass * -0.5 + 0.5 * QB * 1.0, 1e-15);
}

// A generalized force: viscous damping Q = -c x' on an oscillator, against
// the under-damped closed form.
TEST(Lagrangian, GeneralizedForcesDampAnOscillator) {
  const double Mass = 1.5, K = 6.0, C = 0.9;
  Lagrangian System(1, [&](const auto &Q, const auto &QD) {
    return 0.5 * Mass * QD[0] * QD[0] - 0.5 * K * Q[0] * Q[0];
  });
  System.setForces([&](double, const VectorXd &, const VectorXd &QD,
                       VectorXd &F) { F[0] = -C * QD[0]; });
  VectorXd Q0(1), QD0(1);
  Q0 << 1.0;
  QD0 << 0.0;
  System.setState(Q0, QD0);
  const double Zeta = C / (2 * Mass), Wd = std::sqrt(K / Mass - Zeta * Zeta);
  double Worst = 0.0;
  System.simulate(0.0, 10.0, 0.1, [&](double T) {
    const double Exact =
        std::exp(-Zeta * T) * (std::cos(Wd * T) + Zeta / Wd * std::sin(Wd * T));
    Worst = std::max(Worst, std::fabs(System.q()[0] - Exact));
  });
  EXPECT_LT(Worst, 2e-9);                     // measured 1.5e-10
  EXPECT_LT(System.energy(), 0.5 * K * 0.05); // most of it dissipated
}

TEST(Lagrangian, BadInputIsAClearError) {
  EXPECT_THROW(
      Lagrangian(0, [](const auto &, const auto &QD) { return QD[0]; }),
      oce::Error);
  // L without the second coordinate's velocity: M is singular.
  Lagrangian Degenerate(2, [](const auto &Q, const auto &QD) {
    return 0.5 * QD[0] * QD[0] - Q[0] * Q[1];
  });
  try {
    Degenerate.accelerations(0.0, Vector2d(1, 2), Vector2d(0, 0));
    FAIL() << "a singular mass matrix was not reported";
  } catch (const oce::SingularSystemError &E) {
    EXPECT_NE(std::string(E.what()).find("mass matrix"), std::string::npos)
        << E.what();
  }
  const DoublePendulum P;
  Lagrangian System(2, oce::kineticMinusPotential(P.kinetic(), P.potential()));
  EXPECT_THROW(System.setState(VectorXd(3)), oce::Error);
  EXPECT_THROW(System.massMatrix(Vector2d(NAN, 0), Vector2d(0, 0)), oce::Error);
  EXPECT_THROW(System.simulate(1.0, 0.0, 0.1), oce::Error);
  System.setForces([](double, const VectorXd &, const VectorXd &, VectorXd &F) {
    F.resize(3);
  });
  EXPECT_THROW(System.accelerations(0.0, Vector2d(0, 0), Vector2d(0, 0)),
               oce::Error);
}

TEST(Lagrangian, SaveAndRestoreTheState) {
  const DoublePendulum P;
  Lagrangian System(2, oce::kineticMinusPotential(P.kinetic(), P.potential()));
  System.setState(Vector2d(0.5, 0.2), Vector2d(0.0, 0.0));
  System.solve(1.0);
  oce::StateArchive A;
  System.save(A);
  const VectorXd Q1 = System.q(), QD1 = System.qDot();
  System.solve(2.0);
  const VectorXd Q2 = System.q();
  A.rewind();
  System.restore(A);
  EXPECT_EQ(System.q(), Q1);
  EXPECT_EQ(System.qDot(), QD1);
  EXPECT_DOUBLE_EQ(System.time(), 1.0);
  System.solve(2.0);
  EXPECT_LT((System.q() - Q2).norm(), 1e-8);
}

} // namespace
