//===- oce/mathspec/RigidBody.h - Rigid bodies (Newton-Euler) ---*- C++ -*-===//
//
// Thesis appendix B.1 and C.1. The state of a rigid body is its centre of
// mass x, orientation q (a quaternion: stabler to integrate than a matrix),
// linear momentum p and angular momentum L; velocity and angular velocity
// are derived:
//
//   x' = v = p / m        p' = F
//   q' = 1/2 (w q)        L' = T,     w = I^-1 L,  I^-1 = R I_body^-1 R^T
//
// GenericRigidBody holds that state; ID_RigidBody is a rigid body an
// inverse-dynamics system moves. ID_Sphere, ID_Cylinder and ID_Box are the
// thesis's shapes with their inertia tensors.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_MATHSPEC_RIGIDBODY_H
#define OCE_MATHSPEC_RIGIDBODY_H

#include "oce/mathspec/Body.h"
#include "oce/structuring/Rotation.h"

#include <Eigen/Geometry>

namespace oce {

class GenericRigidBody {
public:
  /// A body of mass \p Mass with inertia tensor \p InertiaBody about its
  /// centre of mass in body axes (symmetric positive definite).
  GenericRigidBody(double Mass, const Eigen::Matrix3d &InertiaBody);
  virtual ~GenericRigidBody() = default;

  double mass() const { return M; }
  const Eigen::Matrix3d &inertia() const { return IBody; }
  /// The inertia tensor in world axes, R I_body R^T.
  Eigen::Matrix3d worldInertia() const { return R * IBody * R.transpose(); }
  const Vector3 &cm() const { return X; }
  Rotation orientation() const { return Rotation::fromQuaternion(Q); }
  const Vector3 &momentum() const { return P; }
  const Vector3 &angularMomentum() const { return L; }
  Vector3 velocity() const { return P / M; }
  const Vector3 &omega() const { return W; }
  /// A point in body coordinates (relative to the centre of mass) in world
  /// coordinates, and its velocity.
  Vector3 toWorld(const Vector3 &Local) const {
    return X + Vector3(R * Local.eigen());
  }
  Vector3 velocityOf(const Vector3 &Local) const {
    return velocity() + (W ^ Vector3(R * Local.eigen()));
  }

  void set_cm(const Vector3 &Position) { X = Position; }
  void set_velocity(const Vector3 &V) { P = M * V; }
  void set_orientation(const Rotation &O);
  /// Sets L = I w for the current orientation.
  void set_omega(const Vector3 &Omega);
  void set_momentum(const Vector3 &Momentum) { P = Momentum; }
  void set_angular_momentum(const Vector3 &AngularMomentum);

protected:
  /// Recomputes R, I^-1 (world) and w from q and L.
  void update();

  double M;
  Eigen::Matrix3d IBody, IBodyInv;
  Vector3 X, P, L;
  Eigen::Quaterniond Q;
  Eigen::Matrix3d R, IInvWorld;
  Vector3 W;
};

class ID_RigidBody : public ID_Body, public GenericRigidBody {
public:
  ID_RigidBody(double Mass, const Eigen::Matrix3d &InertiaBody,
               const Vector3 &Position = Vector3(), std::string Name = "");

  double mass() const override { return M; }
  int stateSize() const override { return 13; }
  void writeState(double *Y) const override;
  void readState(const double *Y) override;
  /// x y z, the quaternion w x y z, momentum x y z, angular momentum x y z.
  std::string stateName(int I) const override;
  void computeExternalForces(double T) override;
  void derivative(double *DY) const override;

  void bind(ID_Point &) const override {}
  Vector3 pointPosition(const ID_Point &P) const override {
    return toWorld(P.local());
  }
  Vector3 pointVelocity(const ID_Point &P) const override {
    return velocityOf(P.local());
  }
  Vector3 pointAcceleration(const ID_Point &P) const override;
  Eigen::Matrix3d mobility(const ID_Point &A, const ID_Point &B) const override;
  void applyForce(const ID_Point &P, const Vector3 &F) override;

  /// The net force and torque applied so far (thesis: net_force()).
  const Vector3 &net_force() const { return F; }
  const Vector3 &net_torque() const { return T; }

  double kineticEnergy() const override;
  double potentialEnergy() const override;

  std::string typeName() const override { return "ID_RigidBody"; }
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

protected:
  /// A body of no particular shape: its equivalent box (the box of its mass
  /// with its principal moments), turned as the body is.
  void drawShape(Canvas &C) const override;

private:
  Vector3 F, T;
};

class ID_Sphere : public ID_RigidBody {
public:
  ID_Sphere(double Mass, double Radius, const Vector3 &Centre);
  double radius() const { return Radius; }
  std::string typeName() const override { return "ID_Sphere"; }

protected:
  void drawShape(Canvas &C) const override;

private:
  double Radius;
};

/// A solid cylinder from end \p P1 to end \p P2; its body z axis runs along
/// it.
class ID_Cylinder : public ID_RigidBody {
public:
  ID_Cylinder(double Mass, double Radius, const Vector3 &P1, const Vector3 &P2);
  double radius() const { return Radius; }
  double length() const { return Length; }
  /// The two ends in body coordinates.
  Vector3 end1() const { return Vector3(0, 0, -Length / 2); }
  Vector3 end2() const { return Vector3(0, 0, Length / 2); }
  std::string typeName() const override { return "ID_Cylinder"; }

protected:
  void drawShape(Canvas &C) const override;

private:
  double Radius, Length;
};

/// A solid box of edge lengths \p Size (body x, y, z) centred at \p Centre.
class ID_Box : public ID_RigidBody {
public:
  ID_Box(double Mass, const Vector3 &Size, const Vector3 &Centre,
         const Rotation &Orientation = Rotation());
  const Vector3 &size() const { return Size; }
  std::string typeName() const override { return "ID_Box"; }

protected:
  void drawShape(Canvas &C) const override;

private:
  Vector3 Size;
};

} // namespace oce

#endif // OCE_MATHSPEC_RIGIDBODY_H
