//===- GeneralizedFrame.cpp - Generalized coordinates to Cartesian --------===//

#include "oce/structuring/GeneralizedFrame.h"

namespace oce {

PointState GeneralizedKinematics::point(int K) const {
  return {Vector3(Position.segment<3>(3 * K)),
          Vector3(Velocity.segment<3>(3 * K)),
          Vector3(Acceleration.segment<3>(3 * K))};
}

void GeneralizedFrame::checkCoordinates(const Eigen::VectorXd &X,
                                        const char *What) const {
  if (X.size() != N)
    throw Error("GeneralizedFrame: " + std::string(What) + " has " +
                std::to_string(X.size()) + " numbers, the frame " +
                std::to_string(N) + " coordinates");
  if (!X.allFinite())
    throw Error("GeneralizedFrame: " + std::string(What) +
                " is not finite (NaN or Inf)");
}

void GeneralizedFrame::checkPoint(int K) const {
  if (K < 0 || K >= M)
    throw Error("GeneralizedFrame: no point " + std::to_string(K) +
                " (the map gives " + std::to_string(M) + ")");
}

void GeneralizedFrame::checkValues(Eigen::Index Size) const {
  if (Size != 3 * M)
    throw Error("GeneralizedFrame: the map gave " + std::to_string(Size) +
                " numbers, earlier " + std::to_string(3 * M));
}

Eigen::VectorXd GeneralizedFrame::positions(const Eigen::VectorXd &X) const {
  checkCoordinates(X, "q");
  Eigen::VectorXd P = Value(X);
  checkValues(P.size());
  return P;
}

Eigen::MatrixXd GeneralizedFrame::jacobian(const Eigen::VectorXd &X) const {
  checkCoordinates(X, "q");
  Eigen::VectorXd P;
  Eigen::MatrixXd J;
  Jacobian(X, P, J);
  checkValues(P.size());
  return J;
}

Eigen::VectorXd
GeneralizedFrame::jacobianRate(const Eigen::VectorXd &X,
                               const Eigen::VectorXd &XDot) const {
  checkCoordinates(X, "q");
  checkCoordinates(XDot, "q'");
  Eigen::VectorXd P, V, A;
  Curve(X, XDot, Eigen::VectorXd::Zero(N), P, V, A);
  checkValues(P.size());
  return A;
}

GeneralizedKinematics
GeneralizedFrame::kinematics(const Eigen::VectorXd &X,
                             const Eigen::VectorXd &XDot,
                             const Eigen::VectorXd &XDDot) const {
  checkCoordinates(X, "q");
  checkCoordinates(XDot, "q'");
  checkCoordinates(XDDot, "q''");
  GeneralizedKinematics K;
  Jacobian(X, K.Position, K.Jacobian);
  checkValues(K.Position.size());
  // One hyper-dual pass along q' alone gives J' q'; the acceleration adds
  // J q'' to it (the same as a pass seeded with q'', without a second one).
  Eigen::VectorXd P, V;
  Curve(X, XDot, Eigen::VectorXd::Zero(N), P, V, K.JacobianRate);
  checkValues(P.size());
  K.Velocity = K.Jacobian * XDot;
  K.Acceleration = K.Jacobian * XDDot + K.JacobianRate;
  return K;
}

void GeneralizedFrame::setState(const Eigen::VectorXd &X,
                                const Eigen::VectorXd &XDot,
                                const Eigen::VectorXd &XDDot) {
  Eigen::VectorXd V = XDot.size() ? XDot : Eigen::VectorXd::Zero(N);
  Eigen::VectorXd A = XDDot.size() ? XDDot : Eigen::VectorXd::Zero(N);
  Kin = kinematics(X, V, A); // checks them before anything changes
  Q = X;
  QDot = std::move(V);
  QDDot = std::move(A);
}

PointState GeneralizedFrame::point(int K) const {
  checkPoint(K);
  return Kin.point(K);
}

PointState GeneralizedFrame::pointInWorld(int K, double T) const {
  PointState P = point(K);
  return Parent ? Parent->toWorld(P, T) : P;
}

PointState GeneralizedFrame::pointIn(const Frame &Other, int K,
                                     double T) const {
  return Other.fromWorld(pointInWorld(K, T), T);
}

Eigen::VectorXd
GeneralizedFrame::generalizedForces(const Eigen::VectorXd &F) const {
  if (F.size() != 3 * M)
    throw Error(
        "GeneralizedFrame::generalizedForces: " + std::to_string(F.size()) +
        " numbers, not 3 per point (" + std::to_string(3 * M) + ")");
  return Kin.Jacobian.transpose() * F;
}

Eigen::VectorXd GeneralizedFrame::generalizedForce(const Vector3 &F,
                                                   int K) const {
  checkPoint(K);
  return Kin.Jacobian.middleRows<3>(3 * K).transpose() * F.eigen();
}

Eigen::VectorXd GeneralizedFrame::generalizedForceFromWorld(const Vector3 &F,
                                                            int K,
                                                            double T) const {
  // A virtual displacement d of the point in the parent's axes is R d in
  // the world's (time held fixed): F . R d = (R^T F) . d.
  if (!Parent)
    return generalizedForce(F, K);
  Rotation Back = Parent->worldMotion(T).Orientation.inverse();
  return generalizedForce(Back * F, K);
}

void GeneralizedFrame::save(StateArchive &Out) const {
  auto Write = [&](const Eigen::VectorXd &X) {
    Out.write(std::vector<double>(X.data(), X.data() + X.size()));
  };
  Write(Q);
  Write(QDot);
  Write(QDDot);
}

void GeneralizedFrame::restore(StateArchive &In) {
  auto Read = [&](const char *What) {
    std::vector<double> V = In.readReals();
    if (V.size() != static_cast<size_t>(N))
      throw StateError("GeneralizedFrame::restore: expected " +
                       std::to_string(N) + " numbers for " + What + ", got " +
                       std::to_string(V.size()));
    return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(V.data(), N));
  };
  Eigen::VectorXd X = Read("q"), V = Read("q'"), A = Read("q''");
  setState(X, V, A);
}

} // namespace oce
