//===- oce/structuring/GeneralizedFrame.h - q to Cartesian -----*- C++ -*-===//
//
// Layer 5 (thesis §5.2.2 "Generalized Coordinate Frames", figure 5.6): some
// systems are more naturally described by generalized coordinates q (the
// two angles of a double pendulum) than by Cartesian ones. A generalized
// frame maps n coordinates to the Cartesian positions of m points in a
// parent frame,
//
//   p = p(q),  v = J(q) q',  a = J(q) q'' + J'(q, q') q',  J = dp/dq,
//
// and forces on the points back to generalized forces, Q = J^T F (virtual
// work: Q . dq = F . dp). The user writes p once, for any scalar type:
//
//   oce::GeneralizedFrame pendulum(&base, 2, [](const auto &Q) {
//     using T = typename std::decay_t<decltype(Q)>::Scalar;
//     using std::cos; using std::sin;
//     oce::VectorX<T> P(6);               // two points, three numbers each
//     P << sin(Q[0]), -cos(Q[0]), T(0.0),
//          sin(Q[0]) + sin(Q[1]), -cos(Q[0]) - cos(Q[1]), T(0.0);
//     return P;                           // or an Eigen 3-vector: one point
//   });
//   pendulum.setState(q, qdot, qddot);
//   oce::PointState tip = pendulum.pointInWorld(1, t);
//
// and every derivative is exact. J comes from oce::jacobian (Ceres Jets).
// The acceleration needs the second derivative along the motion, which
// first-order dual numbers cannot give; it comes from hyper-dual numbers
// (nested dual numbers, Eigen's AutoDiffScalar of an AutoDiffScalar):
// seeding q + e1 q' + e2 q' + e1 e2 q'' and reading the e1 e2 part of p
// gives d^2/ds^2 p(q(s)) = J q'' + q'^T (d^2p/dq^2) q' exactly, in one
// evaluation. (Ceres's Jets do not nest: a double times a Jet of Jets does
// not compile, and user maps are full of constants.)
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_GENERALIZEDFRAME_H
#define OCE_STRUCTURING_GENERALIZEDFRAME_H

#include "oce/core/Error.h"
#include "oce/core/Object.h"
#include "oce/structuring/AutoDiff.h"
#include "oce/structuring/Frame.h"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

namespace oce {

/// Positions of the points and their derivatives, three numbers per point
/// (x, y, z of point 0, then point 1, ...), in the parent frame's axes.
struct GeneralizedKinematics {
  Eigen::VectorXd Position, Velocity, Acceleration; ///< 3m each
  Eigen::MatrixXd Jacobian;                         ///< dp/dq, 3m x n
  Eigen::VectorXd JacobianRate;                     ///< J' q', 3m
  /// Point k's position, velocity and acceleration.
  PointState point(int K) const;
};

class GeneralizedFrame : public OCE_Object {
public:
  /// n = \p Coordinates generalized coordinates mapped by \p Map to points
  /// in \p Parent (nullptr: the world). Map takes an Eigen vector of some
  /// scalar type T and returns an Eigen vector of T of 3m numbers (or a
  /// 3-vector: one point); it is called with double, Ceres Jets and
  /// hyper-dual numbers, so it must be written for any scalar type. It is
  /// evaluated once at q = 0 here to learn m. The state starts at q = 0 at
  /// rest.
  template <typename Map>
  GeneralizedFrame(const Frame *Parent, int Coordinates, Map M);
  template <typename Map>
  GeneralizedFrame(int Coordinates, Map M)
      : GeneralizedFrame(nullptr, Coordinates, std::move(M)) {}

  const Frame *parent() const { return Parent; }
  int coordinates() const { return N; }
  int points() const { return M; }

  // --- at any q (no state) -------------------------------------------------
  /// The points' positions p(q), 3m numbers.
  Eigen::VectorXd positions(const Eigen::VectorXd &Q) const;
  /// dp/dq at q (3m x n), exact.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd &Q) const;
  /// J'(q, q') q' = d/dt (J) q', exact: the acceleration at q'' = 0.
  Eigen::VectorXd jacobianRate(const Eigen::VectorXd &Q,
                               const Eigen::VectorXd &QDot) const;
  /// Everything at once for a motion through q with q' and q''.
  GeneralizedKinematics kinematics(const Eigen::VectorXd &Q,
                                   const Eigen::VectorXd &QDot,
                                   const Eigen::VectorXd &QDDot) const;

  // --- at the frame's state ------------------------------------------------
  /// Sets q, q' and q'' (empty: zero) and works out the kinematics.
  void setState(const Eigen::VectorXd &Q,
                const Eigen::VectorXd &QDot = Eigen::VectorXd(),
                const Eigen::VectorXd &QDDot = Eigen::VectorXd());
  const Eigen::VectorXd &q() const { return Q; }
  const Eigen::VectorXd &qDot() const { return QDot; }
  const Eigen::VectorXd &qDDot() const { return QDDot; }
  const GeneralizedKinematics &current() const { return Kin; }

  /// Point k in the parent's axes.
  PointState point(int K = 0) const;
  /// Point k in the world's axes at time t (through the parent's motion:
  /// transport, centripetal and Coriolis terms included).
  PointState pointInWorld(int K, double T) const;
  /// Point k in \p Other's axes at time t.
  PointState pointIn(const Frame &Other, int K, double T) const;

  /// Generalized forces Q = J^T F of forces F on the points (3m numbers,
  /// in the parent's axes).
  Eigen::VectorXd generalizedForces(const Eigen::VectorXd &F) const;
  /// Q of one force \p F on point k, in the parent's axes.
  Eigen::VectorXd generalizedForce(const Vector3 &F, int K = 0) const;
  /// Q of one force on point k given in the world's axes at time t.
  Eigen::VectorXd generalizedForceFromWorld(const Vector3 &F, int K,
                                            double T) const;

  std::string typeName() const override { return "GeneralizedFrame"; }
  /// The state: q, q', q''.
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

private:
  void checkCoordinates(const Eigen::VectorXd &X, const char *What) const;
  void checkPoint(int K) const;
  void checkValues(Eigen::Index Size) const;

  const Frame *Parent;
  int N = 0, M = 0;
  std::function<Eigen::VectorXd(const Eigen::VectorXd &)> Value;
  std::function<void(const Eigen::VectorXd &, Eigen::VectorXd &,
                     Eigen::MatrixXd &)>
      Jacobian;
  std::function<void(const Eigen::VectorXd &, const Eigen::VectorXd &,
                     const Eigen::VectorXd &, Eigen::VectorXd &,
                     Eigen::VectorXd &, Eigen::VectorXd &)>
      Curve;
  Eigen::VectorXd Q, QDot, QDDot;
  GeneralizedKinematics Kin;
};

template <typename Map>
GeneralizedFrame::GeneralizedFrame(const Frame *Parent, int Coordinates, Map F)
    : Parent(Parent), N(Coordinates) {
  static_assert(isAutoDifferentiable<Map>,
                "GeneralizedFrame needs a map written for any scalar type "
                "(e.g. a generic lambda taking 'const auto &q')");
  if (Coordinates < 1)
    throw Error("GeneralizedFrame: at least one generalized coordinate, not " +
                std::to_string(Coordinates));
  auto Shared = std::make_shared<Map>(std::move(F));
  Value = [Shared](const Eigen::VectorXd &X) {
    return detail::asVector<double>((*Shared)(X));
  };
  Jacobian = [Shared](const Eigen::VectorXd &X, Eigen::VectorXd &P,
                      Eigen::MatrixXd &J) { oce::jacobian(*Shared, X, P, J); };
  Curve = [Shared](const Eigen::VectorXd &X, const Eigen::VectorXd &V,
                   const Eigen::VectorXd &A, Eigen::VectorXd &P,
                   Eigen::VectorXd &D1, Eigen::VectorXd &D2) {
    curveDerivatives(*Shared, X, V, A, P, D1, D2);
  };
  Eigen::VectorXd P0 = Value(Eigen::VectorXd::Zero(N));
  if (P0.size() == 0 || P0.size() % 3 != 0)
    throw Error("GeneralizedFrame: the map must give 3 numbers per point, "
                "not " +
                std::to_string(P0.size()));
  M = static_cast<int>(P0.size() / 3);
  setState(Eigen::VectorXd::Zero(N));
}

} // namespace oce

#endif // OCE_STRUCTURING_GENERALIZEDFRAME_H
