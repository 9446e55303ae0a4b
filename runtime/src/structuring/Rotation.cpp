//===- Rotation.cpp - Rotations as unit quaternions -----------------------===//

#include "oce/structuring/Rotation.h"
#include "oce/core/Error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace oce {

namespace {
constexpr double Tolerance = 1e-9;
/// The quaternion with w >= 0 (q and -q are the same rotation).
Eigen::Quaterniond canonical(Eigen::Quaterniond Q) {
  if (Q.w() < 0)
    Q.coeffs() = -Q.coeffs();
  return Q;
}
} // namespace

Rotation Rotation::fromMatrix(const Eigen::Matrix3d &R) {
  double Orthogonality =
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  double Det = R.determinant();
  if (!R.allFinite() || Orthogonality > Tolerance ||
      std::abs(Det - 1.0) > Tolerance) {
    std::ostringstream S;
    S << "Rotation::fromMatrix: not a rotation matrix (|R^T R - I| = "
      << Orthogonality << ", det R = " << Det << "; a rotation has 0 and 1)";
    throw Error(S.str());
  }
  return Rotation(canonical(Eigen::Quaterniond(R).normalized()));
}

Rotation Rotation::fromAxisAngle(const Vector3 &Axis, double Angle) {
  double N = Axis.eigen().norm();
  if (!std::isfinite(Angle) || !(N > 0) || !std::isfinite(N))
    throw Error("Rotation::fromAxisAngle: the axis must be a non-zero, "
                "finite vector and the angle finite");
  return Rotation(canonical(
      Eigen::Quaterniond(Eigen::AngleAxisd(Angle, Axis.eigen() / N))));
}

Rotation Rotation::fromQuaternion(double W, double X, double Y, double Z) {
  return fromQuaternion(Eigen::Quaterniond(W, X, Y, Z));
}

Rotation Rotation::fromQuaternion(const Eigen::Quaterniond &Q) {
  double N = Q.norm();
  if (!(N > 0) || !std::isfinite(N))
    throw Error("Rotation::fromQuaternion: a zero or non-finite quaternion "
                "is no rotation");
  return Rotation(canonical(Q.normalized()));
}

Rotation Rotation::fromRollPitchYaw(double Roll, double Pitch, double Yaw) {
  Eigen::Quaterniond Q = Eigen::AngleAxisd(Yaw, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(Pitch, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(Roll, Eigen::Vector3d::UnitX());
  if (!Q.coeffs().allFinite())
    throw Error("Rotation::fromRollPitchYaw: the angles must be finite");
  return Rotation(canonical(Q.normalized()));
}

double Rotation::angle() const {
  // 2 atan2(|v|, w) is accurate near 0 and pi, unlike 2 acos(w).
  return 2.0 * std::atan2(Q.vec().norm(), std::abs(Q.w()));
}

Vector3 Rotation::axis() const {
  double N = Q.vec().norm();
  if (N == 0)
    return Vector3(1, 0, 0);
  Eigen::Vector3d A = Q.vec() / N;
  return Vector3(Q.w() < 0 ? Eigen::Vector3d(-A) : A);
}

RollPitchYaw Rotation::rollPitchYaw() const {
  Eigen::Matrix3d R = matrix();
  RollPitchYaw A;
  double S = std::clamp(-R(2, 0), -1.0, 1.0);
  A.Pitch = std::asin(S);
  if (std::abs(S) > 1.0 - 1e-12) {
    // Gimbal lock: only roll - yaw (or roll + yaw) is determined.
    A.Roll = 0;
    A.Pitch = S > 0 ? M_PI / 2 : -M_PI / 2;
    A.Yaw = std::atan2(-R(0, 1), R(1, 1));
    return A;
  }
  A.Roll = std::atan2(R(2, 1), R(2, 2));
  A.Yaw = std::atan2(R(1, 0), R(0, 0));
  return A;
}

Rotation Rotation::operator*(const Rotation &O) const {
  return Rotation(canonical((Q * O.Q).normalized()));
}

Rotation Rotation::inverse() const {
  return Rotation(canonical(Q.conjugate()));
}

double Rotation::angleTo(const Rotation &O) const {
  return (inverse() * O).angle();
}

} // namespace oce
