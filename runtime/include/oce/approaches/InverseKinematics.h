//===- oce/approaches/InverseKinematics.h - Joints for a target -*- C++ -*-===//
//
// Layer 2 (thesis §4.1.2 "Inverse Kinematics"): the joint values of a serial
// chain that put its tool point at a target, P_T(q) = target. A chain is a
// base frame and joints, each turning about (revolute) or sliding along
// (prismatic) an axis of the link before it, at an offset in that link:
//
//   oce::KinematicChain arm(&base);
//   arm.addRevolute(Vector3(0, 0, 0), Vector3(0, 0, 1), -M_PI, M_PI)
//      .addRevolute(Vector3(0, 0, 0.5), Vector3(0, 1, 0))
//      .setTool(Vector3(0.4, 0, 0));
//   Eigen::VectorXd q = arm.restPose();          // start in, answer out
//   oce::IKResult r = oce::inverse_kinematics(arm, target, q);
//
// The forward map is written once for any scalar type, so its Jacobian is
// exact (Ceres Jets); the problem |P_T(q) - target|^2 with the joint limits
// as bounds goes to oce::minimize, whose Levenberg-Marquardt is a damped
// least-squares method with bounds. A redundant chain (more joints than
// the target's 3 numbers) converges to the solution the damping reaches
// from the start, the nearest one in practice. A start that ends in a local
// minimum is retried from others (IKOptions::Restarts). A target the chain
// cannot reach, or not within its limits, is a ReachError naming the target,
// the closest point found and the chain's reach; never a wrong answer.
//
// The closed-form three-joint arm of figure 4.3 is IK_robot3 (Robot3.h).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_APPROACHES_INVERSEKINEMATICS_H
#define OCE_APPROACHES_INVERSEKINEMATICS_H

#include "oce/core/Error.h"
#include "oce/structuring/AutoDiff.h"
#include "oce/structuring/Frame.h"
#include "oce/structuring/Vector3.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

namespace oce {

/// A target out of reach: where it is, how close the chain came, its reach.
class ReachError : public Error {
public:
  ReachError(const std::string &What, Vector3 Target, Vector3 Closest,
             double Reach)
      : Error(What), Target(Target), Closest(Closest), Reach(Reach) {}
  /// The target, in the world.
  const Vector3 &target() const { return Target; }
  /// The nearest tool position found (in the world).
  const Vector3 &closest() const { return Closest; }
  /// The farthest the tool can be from the first joint.
  double reach() const { return Reach; }

private:
  Vector3 Target, Closest;
  double Reach;
};

enum class JointType { Revolute, Prismatic };

struct Joint {
  JointType Type = JointType::Revolute;
  Vector3 Offset; ///< the joint in the previous link's axes
  Vector3 Axis;   ///< unit axis in the previous link's axes
  double Lower = -std::numeric_limits<double>::infinity();
  double Upper = std::numeric_limits<double>::infinity();
};

class KinematicChain {
public:
  /// A chain on \p Base (nullptr: the world), tool at the last joint.
  explicit KinematicChain(const Frame *Base = nullptr) : Base(Base) {}

  /// A joint turning by q about \p Axis at \p Offset, q in [Lower, Upper].
  KinematicChain &
  addRevolute(const Vector3 &Offset, const Vector3 &Axis,
              double Lower = -std::numeric_limits<double>::infinity(),
              double Upper = std::numeric_limits<double>::infinity());
  /// A joint sliding by q along \p Axis at \p Offset.
  KinematicChain &
  addPrismatic(const Vector3 &Offset, const Vector3 &Axis,
               double Lower = -std::numeric_limits<double>::infinity(),
               double Upper = std::numeric_limits<double>::infinity());
  /// The tool point in the last link's axes.
  KinematicChain &setTool(const Vector3 &Offset);

  int joints() const { return static_cast<int>(Joints.size()); }
  const Joint &joint(int I) const { return Joints.at(I); }
  const Frame *base() const { return Base; }
  const Vector3 &tool() const { return Tool; }
  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;
  /// q = 0 clamped into the limits.
  Eigen::VectorXd restPose() const;
  /// The farthest the tool can get from the first joint: the links'
  /// lengths and the prismatic joints' largest extensions (infinite for a
  /// prismatic joint without an upper limit).
  double reach() const;

  /// The tool in the base's axes, for any scalar type (Jets for the
  /// Jacobian).
  template <typename T>
  Eigen::Matrix<T, 3, 1> toolInBase(const VectorX<T> &Q) const;
  /// Every joint's position and then the tool's, in the base's axes.
  std::vector<Vector3> positionsInBase(const Eigen::VectorXd &Q) const;
  /// The tool in the world at time t (through the base's motion).
  Vector3 toolPosition(const Eigen::VectorXd &Q, double T = 0.0) const;
  /// dP_T/dq in the base's axes (3 x n), exact.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd &Q) const;

private:
  void checkQ(const Eigen::VectorXd &Q, const char *Caller) const;
  KinematicChain &add(JointType Type, const Vector3 &Offset,
                      const Vector3 &Axis, double Lower, double Upper);

  const Frame *Base;
  std::vector<Joint> Joints;
  Vector3 Tool;
};

template <typename T>
Eigen::Matrix<T, 3, 1> KinematicChain::toolInBase(const VectorX<T> &Q) const {
  // R, P: the current link's orientation and origin in the base.
  Eigen::Matrix<T, 3, 3> R = Eigen::Matrix<T, 3, 3>::Identity();
  Eigen::Matrix<T, 3, 1> P = Eigen::Matrix<T, 3, 1>::Zero();
  for (std::size_t I = 0; I < Joints.size(); ++I) {
    const Joint &J = Joints[I];
    const Eigen::Matrix<T, 3, 1> Axis = J.Axis.eigen().cast<T>();
    P += R * J.Offset.eigen().cast<T>();
    if (J.Type == JointType::Revolute)
      R = R * Eigen::AngleAxis<T>(Q[I], Axis).toRotationMatrix();
    else
      P += R * (Axis * Q[I]);
  }
  return P + R * Tool.eigen().cast<T>();
}

struct IKOptions {
  /// The tool must end within this distance of the target (the chain's
  /// length unit).
  double Tolerance = 1e-10;
  /// Levenberg-Marquardt iterations per start.
  int MaxIterations = 200;
  /// Further starts spread inside the limits, tried when the given start,
  /// the rest pose and the limits' midpoints all end short of the target
  /// (a local minimum: a fold or a limit in the way).
  int Restarts = 16;
};

struct IKResult {
  Eigen::VectorXd Q;  ///< the joint values
  double Error = 0.0; ///< |P_T(Q) - target|
  int Iterations = 0; ///< of Levenberg-Marquardt
  /// Joints at a limit at the answer (within 1e-9 of it).
  std::vector<int> AtLimit;
};

/// Joint values that put \p Chain's tool at \p Target (in the world, at time
/// t). \p Q: the start in (clamped into the limits), the answer out; left as
/// given on a ReachError.
IKResult inverse_kinematics(const KinematicChain &Chain, const Vector3 &Target,
                            Eigen::VectorXd &Q,
                            const IKOptions &Options = IKOptions(),
                            double T = 0.0);

} // namespace oce

#endif // OCE_APPROACHES_INVERSEKINEMATICS_H
