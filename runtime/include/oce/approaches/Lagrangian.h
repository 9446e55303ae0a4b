//===- oce/approaches/Lagrangian.h - Lagrange's equations -------*- C++ -*-===//
//
// Layer 2 (thesis appendix B.6, figure 4.4): forward dynamics in generalized
// coordinates. The user gives the Lagrangian L(q, q') = T - V once, written
// for any scalar type, and the equations of motion
//
//   d/dt (dL/dq') - dL/dq = Q(t, q, q')
//
// are derived from it by automatic differentiation and integrated by the
// generic ODE layer:
//
//   oce::Lagrangian pendulum(2, [](const auto &q, const auto &qd) {
//     using std::cos;
//     return 0.5 * qd[0] * qd[0] + ... - (-g * cos(q[0]) ...);
//   });
//   pendulum.setState(q0, qd0);
//   pendulum.simulate(0, 10, 1.0 / 30, [&](double t) { ... });
//
// Expanding the time derivative along the motion gives the ODE solved at
// each evaluation,
//
//   M q'' = dL/dq - C q' + Q,   M = d^2L/dq'^2,   C = d^2L/dq'dq,
//
// with dL/dq from Ceres Jets (oce::gradient) and the entries of M and C q'
// from hyper-dual numbers (oce::secondDerivative), all exact; M q'' = b is
// solved by solve_linear_system (a singular M, a degenerate Lagrangian, is
// an error saying so). The state y = (q, q') goes to GenericOde (Adams,
// 1e-10 by default). T(q, q') and V(q) may be given separately
// (kineticMinusPotential). L has no explicit time: forces that depend on
// time or dissipate come in as generalized forces Q (for instance
// GeneralizedFrame::generalizedForce of a Cartesian force on a point).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_APPROACHES_LAGRANGIAN_H
#define OCE_APPROACHES_LAGRANGIAN_H

#include "oce/core/Error.h"
#include "oce/core/Object.h"
#include "oce/generic/Ode.h"
#include "oce/structuring/AutoDiff.h"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

namespace oce {

/// L = T - V from a kinetic energy T(q, q') and a potential V(q), both
/// written for any scalar type.
template <typename TFn, typename VFn> auto kineticMinusPotential(TFn T, VFn V) {
  return [T = std::move(T), V = std::move(V)](const auto &Q, const auto &QDot) {
    return T(Q, QDot) - V(Q);
  };
}

class Lagrangian : public OCE_Object {
public:
  using FrameFunction = std::function<void(double T)>;
  /// Non-conservative generalized forces Q(t, q, q'), written into Out
  /// (sized n).
  using ForceFunction =
      std::function<void(double T, const Eigen::VectorXd &Q,
                         const Eigen::VectorXd &QDot, Eigen::VectorXd &Out)>;

  /// n = \p Coordinates generalized coordinates whose Lagrangian is
  /// \p L(q, q'): a scalar function of two Eigen vectors of some scalar
  /// type (called with double, Ceres Jets and hyper-dual numbers). The
  /// state starts at q = 0 at rest, t = 0.
  template <typename LFn> Lagrangian(int Coordinates, LFn L);
  ~Lagrangian() override;
  Lagrangian(const Lagrangian &) = delete;
  Lagrangian &operator=(const Lagrangian &) = delete;

  int coordinates() const { return N; }

  // --- at any (q, q') (no state) ----------------------------------------
  /// L(q, q').
  double value(const Eigen::VectorXd &Q, const Eigen::VectorXd &QDot) const;
  /// The generalized momenta p = dL/dq'.
  Eigen::VectorXd momenta(const Eigen::VectorXd &Q,
                          const Eigen::VectorXd &QDot) const;
  /// M = d^2L/dq'^2 (n x n, symmetric).
  Eigen::MatrixXd massMatrix(const Eigen::VectorXd &Q,
                             const Eigen::VectorXd &QDot) const;
  /// The energy function h = q' . dL/dq' - L (T + V for a kinetic energy
  /// quadratic in q'), conserved when no generalized forces act.
  double energy(const Eigen::VectorXd &Q, const Eigen::VectorXd &QDot) const;
  /// q'' from Lagrange's equations at (t, q, q').
  Eigen::VectorXd accelerations(double T, const Eigen::VectorXd &Q,
                                const Eigen::VectorXd &QDot) const;
  /// y' = f(t, y) for y = (q, q'), 2n numbers: the equations of motion for
  /// an integrator of the caller's (GenericOde, with root functions).
  OdeFunction odeFunction() const;

  // --- the system's state -----------------------------------------------
  void setForces(ForceFunction F) { Forces = std::move(F); }
  /// Sets q and q' (empty: at rest) at time \p T; the next solve starts
  /// from them.
  void setState(const Eigen::VectorXd &Q,
                const Eigen::VectorXd &QDot = Eigen::VectorXd(),
                double T = 0.0);
  const Eigen::VectorXd &q() const { return Q; }
  const Eigen::VectorXd &qDot() const { return QDot; }
  double time() const { return Now; }
  /// The energy function at the current state.
  double energy() const { return energy(Q, QDot); }

  /// The integrator and its relative and absolute tolerance (Adams, 1e-10).
  void setIntegrator(OdeMethod M, double Tolerance);
  /// Advances from the current time to \p T1.
  void solve(double T1);
  /// Simulates from T0 (the current state, taken to be at T0) to T1 with
  /// frames at T0, T0 + Dt, ... and T1 (Frame, or render(t) when none is
  /// given), as InverseDynamics::simulate does.
  void simulate(double T0, double T1, double Dt, FrameFunction Frame = {});
  OdeStatistics statistics() const;

  std::string typeName() const override { return "Lagrangian"; }
  /// The state: t, q, q'.
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

private:
  /// L as a function of z = (q, q') in each scalar type it is used with.
  std::function<double(const Eigen::VectorXd &)> Value;
  std::function<double(const Eigen::VectorXd &, Eigen::VectorXd &)> Gradient;
  std::function<double(const Eigen::VectorXd &, const Eigen::VectorXd &,
                       const Eigen::VectorXd &)>
      Second;

  Eigen::VectorXd stack(const Eigen::VectorXd &Q, const Eigen::VectorXd &QDot,
                        const char *Caller) const;
  void evaluate(double T, const Eigen::VectorXd &Y, Eigen::VectorXd &DY) const;

  int N = 0;
  Eigen::VectorXd Q, QDot;
  double Now = 0.0;
  ForceFunction Forces;
  OdeMethod Method = OdeMethod::Adams;
  double Tolerance = 1e-10;
  std::unique_ptr<GenericOde> Ode;
};

template <typename LFn> Lagrangian::Lagrangian(int Coordinates, LFn L) {
  if (Coordinates < 1)
    throw Error("Lagrangian: at least one generalized coordinate, not " +
                std::to_string(Coordinates));
  N = Coordinates;
  // One function of z = (q, q') for the AD helpers; q and q' are handed to
  // the user as vectors of their own, not as blocks of z.
  auto OfZ = [L = std::move(L), N = N](const auto &Z) {
    using T = typename std::decay_t<decltype(Z)>::Scalar;
    VectorX<T> Qs = Z.head(N), QDots = Z.tail(N);
    return T(L(std::as_const(Qs), std::as_const(QDots)));
  };
  static_assert(isAutoDifferentiable<decltype(OfZ)>,
                "oce::Lagrangian needs L written for any scalar type (a "
                "generic lambda taking 'const auto &q, const auto &qdot')");
  auto Shared = std::make_shared<decltype(OfZ)>(std::move(OfZ));
  Value = [Shared](const Eigen::VectorXd &Z) { return (*Shared)(Z); };
  Gradient = [Shared](const Eigen::VectorXd &Z, Eigen::VectorXd &G) {
    return oce::gradient(*Shared, Z, G);
  };
  Second = [Shared](const Eigen::VectorXd &Z, const Eigen::VectorXd &U,
                    const Eigen::VectorXd &W) {
    return secondDerivative(*Shared, Z, U, W);
  };
  Q = Eigen::VectorXd::Zero(N);
  QDot = Eigen::VectorXd::Zero(N);
}

} // namespace oce

#endif // OCE_APPROACHES_LAGRANGIAN_H
