//===- oce/approaches/Robot3.h - IK_robot3, the arm of fig. 4.3 -*- C++ -*-===//
//
// Layer 2 (thesis §4.1.2 and figure 4.3, §8.2): the three-jointed robot whose
// angles theta1, theta2 and theta3 place its tool T, solved in closed form:
//
//   IK_robot3 robot;                  /* a 0.5 m column, arms of 0.5 m */
//   robot.compute_angles(sp.cm());    /* the joint angles for a point */
//
// The arm: a column of height L1 on the base turns by theta1 about the
// base's z axis (the waist); at its top, the shoulder, the upper arm L2 is
// raised by theta2 from the horizontal; the forearm L3 is turned by theta3
// from the upper arm in the same vertical plane; T is the forearm's end.
// In the base's axes, with c1 = cos theta1 and so on,
//
//   elbow = (0, 0, L1) + L2 (c2 c1, c2 s1, s2)
//   T     = elbow + L3 (c23 c1, c23 s1, s23),   c23 = cos(theta2 + theta3)
//
// A reachable target has up to four solutions: the shoulder facing it
// (front) or turned away by pi (back, the arm reaching over the top), each
// with the elbow above or below the line from the shoulder to T. On the
// column's axis theta1 is free: the current one is kept. compute_angles()
// picks the solution nearest the current angles (so a tool following a
// path, figure 4.3b, moves continuously, its angles unwrapped) or the
// branch asked for;
// solutions() lists every branch within the joint limits. A target out of
// reach (nearer to or farther from the shoulder than |L2 - L3| .. L2 + L3)
// is a ReachError naming the target and the reach.
//
// The same arm as a general chain, for the numeric inverse kinematics and
// for anything that wants its Jacobian, is chain().
//
//===----------------------------------------------------------------------===//
#ifndef OCE_APPROACHES_ROBOT3_H
#define OCE_APPROACHES_ROBOT3_H

#include "oce/approaches/InverseKinematics.h"
#include "oce/core/Object.h"
#include "oce/structuring/Frame.h"
#include "oce/structuring/Vector3.h"

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace oce {

/// Which of the four solutions.
struct Robot3Branch {
  bool ShoulderFront = true; ///< theta1 faces the target (else turned by pi)
  bool ElbowUp = true;       ///< the elbow above the shoulder-tool line
};

struct Robot3Solution {
  Eigen::Vector3d Theta; ///< theta1, theta2, theta3 (radians)
  Robot3Branch Branch;
};

class IK_robot3 : public OCE_Object {
public:
  /// Column L1, upper arm L2, forearm L3 (positive; the thesis gives no
  /// sizes, so 0.5 m each by default) on \p Base (nullptr: the world).
  explicit IK_robot3(double L1 = 0.5, double L2 = 0.5, double L3 = 0.5,
                     const Frame *Base = nullptr);

  double column() const { return L1; }
  double upperArm() const { return L2; }
  double forearm() const { return L3; }
  const Frame *base() const { return Base; }
  /// The nearest and farthest the tool can be from the shoulder.
  double innerReach() const { return std::fabs(L2 - L3); }
  double reach() const { return L2 + L3; }

  /// Joint limits (radians; default none). Without limits an angle is
  /// given in (-pi, pi]; with them, as the turn theta + 2 pi k inside
  /// [lo, hi] nearest the current angle.
  void setLimits(const Eigen::Vector3d &Lower, const Eigen::Vector3d &Upper);

  // --- forward kinematics, in the world at time t -----------------------
  Vector3 shoulder(double T = 0.0) const;
  Vector3 elbow(const Eigen::Vector3d &Theta, double T = 0.0) const;
  Vector3 tool(const Eigen::Vector3d &Theta, double T = 0.0) const;
  /// The tool at the current angles.
  Vector3 tool(double T = 0.0) const { return tool(Theta, T); }

  // --- inverse kinematics ------------------------------------------------
  /// Every solution for \p Target (in the world, at time t) within the
  /// limits, front-up, front-down, back-up, back-down (coinciding ones
  /// once: at full stretch or folded, up and down are one). ReachError if
  /// the target is out of reach or no solution is within the limits.
  std::vector<Robot3Solution> solutions(const Vector3 &Target,
                                        double T = 0.0) const;
  /// The thesis's call: sets and returns the angles of the solution
  /// nearest the current ones. An unlimited angle is turned by 2 pi k to
  /// the current one, so that an arm following a path turns continuously
  /// (past pi, the waist goes on to 3.2 rather than back to -3.08).
  const Eigen::Vector3d &compute_angles(const Vector3 &Target, double T = 0.0);
  /// The same on a chosen branch (ReachError if that branch is outside the
  /// limits).
  const Eigen::Vector3d &compute_angles(const Vector3 &Target,
                                        Robot3Branch Branch, double T = 0.0);

  const Eigen::Vector3d &angles() const { return Theta; }
  void setAngles(const Eigen::Vector3d &Angles);

  /// The arm as a KinematicChain (same angles, limits and base).
  KinematicChain chain() const;

  /// Draws the robot in its present angles: base, column, upper arm and
  /// forearm as cylinders, the joints and the tool as balls.
  void render(double T) override;
  std::string typeName() const override { return "IK_robot3"; }
  /// The state: the three angles.
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

private:
  Eigen::Vector3d inBase(const Vector3 &P, double T) const;
  Vector3 toWorld(const Eigen::Vector3d &P, double T) const;
  /// Theta moved by multiples of 2 pi into the limits, nearest Near;
  /// false if no multiple fits.
  bool intoLimits(Eigen::Vector3d &Angles, const Eigen::Vector3d &Near) const;
  /// A solution's unlimited angles turned by 2 pi k to the current ones.
  Eigen::Vector3d continued(const Eigen::Vector3d &A) const;

  double L1, L2, L3;
  const Frame *Base;
  Eigen::Vector3d Theta = Eigen::Vector3d::Zero();
  Eigen::Vector3d Lower, Upper;
};

} // namespace oce

#endif // OCE_APPROACHES_ROBOT3_H
