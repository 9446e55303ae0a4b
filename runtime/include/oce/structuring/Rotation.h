//===- oce/structuring/Rotation.h - Rotations as unit quaternions -*- C++ -*-=//
//
// Layer 5 (thesis §7.2.2, appendix A.2): a rotation, stored as a unit
// quaternion (Eigen::Quaterniond), built from and converted to a rotation
// matrix, an axis and angle, a quaternion, or roll-pitch-yaw angles. It
// rotates vectors and second-order tensors (R I R^T) with one call,
// rotate(), whatever it was built from.
//
// Roll-pitch-yaw (xyz): rotations about the fixed x, y and z axes, applied in
// that order, so R = Rz(yaw) Ry(pitch) Rx(roll). Angles are in radians.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_ROTATION_H
#define OCE_STRUCTURING_ROTATION_H

#include "oce/structuring/Vector3.h"

#include <Eigen/Geometry>

namespace oce {

struct RollPitchYaw {
  double Roll = 0, Pitch = 0, Yaw = 0;
};

class Rotation {
public:
  /// The identity.
  Rotation() : Q(Eigen::Quaterniond::Identity()) {}

  /// From a proper rotation matrix (orthonormal, determinant +1, to 1e-9);
  /// anything else is an oce::Error.
  static Rotation fromMatrix(const Eigen::Matrix3d &R);
  /// A right-handed rotation by Angle about Axis (any non-zero length).
  static Rotation fromAxisAngle(const Vector3 &Axis, double Angle);
  /// From a quaternion w + xi + yj + zk of any non-zero norm (normalized).
  static Rotation fromQuaternion(double W, double X, double Y, double Z);
  static Rotation fromQuaternion(const Eigen::Quaterniond &Q);
  static Rotation fromRollPitchYaw(double Roll, double Pitch, double Yaw);

  Eigen::Matrix3d matrix() const { return Q.toRotationMatrix(); }
  const Eigen::Quaterniond &quaternion() const { return Q; }
  /// The angle in [0, pi] and a unit axis (x for the identity).
  double angle() const;
  Vector3 axis() const;
  /// Roll and yaw in (-pi, pi], pitch in [-pi/2, pi/2]; at pitch = +-pi/2
  /// (gimbal lock) roll is 0 and yaw carries the rest.
  RollPitchYaw rollPitchYaw() const;

  Vector3 rotate(const Vector3 &V) const { return Vector3(Q * V.eigen()); }
  /// R T R^T: a tensor (an inertia, say) expressed in the rotated frame.
  Eigen::Matrix3d rotate(const Eigen::Matrix3d &T) const {
    Eigen::Matrix3d R = matrix();
    return R * T * R.transpose();
  }
  Vector3 operator*(const Vector3 &V) const { return rotate(V); }
  /// This after O: (this * O).rotate(v) == rotate(O.rotate(v)).
  Rotation operator*(const Rotation &O) const;
  Rotation inverse() const;
  /// The angle of the rotation that takes this one to O.
  double angleTo(const Rotation &O) const;

private:
  explicit Rotation(const Eigen::Quaterniond &Unit) : Q(Unit) {}
  Eigen::Quaterniond Q;
};

} // namespace oce

#endif // OCE_STRUCTURING_ROTATION_H
