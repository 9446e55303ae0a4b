//===- Robot3.cpp - The three-joint arm's closed-form inverse kinematics --===//

#include "oce/approaches/Robot3.h"
#include "oce/render/Canvas.h"

#include "core/Describe.h"

#include "oce/core/StateArchive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace oce {

namespace {

using detail::str;

/// An angle in (-pi, pi].
double wrap(double A) {
  A = std::remainder(A, 2.0 * M_PI);
  return A <= -M_PI ? A + 2.0 * M_PI : A;
}

double angularDistance(const Eigen::Vector3d &A, const Eigen::Vector3d &B) {
  double D = 0.0;
  for (int I = 0; I < 3; ++I)
    D += std::fabs(wrap(A[I] - B[I]));
  return D;
}

} // namespace

IK_robot3::IK_robot3(double L1, double L2, double L3, const Frame *Base)
    : OCE_Object("robot"), L1(L1), L2(L2), L3(L3), Base(Base),
      Lower(
          Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())),
      Upper(
          Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())) {
  if (!(L1 >= 0) || !(L2 > 0) || !(L3 > 0) || !std::isfinite(L1 + L2 + L3))
    throw Error("IK_robot3: the column must be finite and >= 0, the arms "
                "finite and > 0; got L1 = " +
                std::to_string(L1) + ", L2 = " + std::to_string(L2) +
                ", L3 = " + std::to_string(L3));
}

void IK_robot3::setLimits(const Eigen::Vector3d &Lo,
                          const Eigen::Vector3d &Hi) {
  for (int I = 0; I < 3; ++I)
    if (std::isnan(Lo[I]) || std::isnan(Hi[I]) || Lo[I] > Hi[I])
      throw Error("IK_robot3::setLimits: theta" + std::to_string(I + 1) +
                  "'s limits [" + std::to_string(Lo[I]) + ", " +
                  std::to_string(Hi[I]) + "] are not an interval");
  Lower = Lo;
  Upper = Hi;
}

Eigen::Vector3d IK_robot3::inBase(const Vector3 &P, double T) const {
  return (Base ? Base->fromWorld(PointState{P, {}, {}}, T).Position : P)
      .eigen();
}

Vector3 IK_robot3::toWorld(const Eigen::Vector3d &P, double T) const {
  return Base ? Base->toWorld(Vector3(P), T) : Vector3(P);
}

void IK_robot3::render(double T) {
  Canvas *C = Canvas::current();
  if (!C)
    return;
  const Eigen::Vector3d Foot = toWorld(Eigen::Vector3d::Zero(), T).eigen();
  const Eigen::Vector3d Shoulder = shoulder(T).eigen();
  const Eigen::Vector3d Elbow = elbow(Theta, T).eigen();
  const Eigen::Vector3d Tool = tool(Theta, T).eigen();
  const double R = 0.04 * (L1 + L2 + L3) / 1.5; // thick enough to see
  const std::string Me = describe();
  C->cylinder({this, 0}, Me + " base", Foot - Eigen::Vector3d(0, 0, 0.02),
              Foot + Eigen::Vector3d(0, 0, 0.02), 3 * R, surfaces::dark());
  C->cylinder({this, 1}, Me + " column", Foot, Shoulder, R, surfaces::grey());
  C->cylinder({this, 2}, Me + " upper arm", Shoulder, Elbow, 0.8 * R,
              surfaces::blue());
  C->cylinder({this, 3}, Me + " forearm", Elbow, Tool, 0.6 * R,
              surfaces::blue());
  C->sphere({this, 4}, Me + " shoulder", Shoulder, 1.3 * R, surfaces::dark());
  C->sphere({this, 5}, Me + " elbow", Elbow, 1.1 * R, surfaces::dark());
  C->sphere({this, 6}, Me + " tool", Tool, 0.9 * R, surfaces::yellow());
}

Vector3 IK_robot3::shoulder(double T) const {
  return toWorld(Eigen::Vector3d(0.0, 0.0, L1), T);
}

Vector3 IK_robot3::elbow(const Eigen::Vector3d &A, double T) const {
  const double C1 = std::cos(A[0]), S1 = std::sin(A[0]), C2 = std::cos(A[1]),
               S2 = std::sin(A[1]);
  return toWorld(Eigen::Vector3d(L2 * C2 * C1, L2 * C2 * S1, L1 + L2 * S2), T);
}

Vector3 IK_robot3::tool(const Eigen::Vector3d &A, double T) const {
  const double C1 = std::cos(A[0]), S1 = std::sin(A[0]), C2 = std::cos(A[1]),
               S2 = std::sin(A[1]), C23 = std::cos(A[1] + A[2]),
               S23 = std::sin(A[1] + A[2]);
  const double R = L2 * C2 + L3 * C23;
  return toWorld(Eigen::Vector3d(R * C1, R * S1, L1 + L2 * S2 + L3 * S23), T);
}

bool IK_robot3::intoLimits(Eigen::Vector3d &A,
                           const Eigen::Vector3d &Near) const {
  for (int I = 0; I < 3; ++I) {
    if (Upper[I] - Lower[I] >= 2.0 * M_PI && Lower[I] <= -M_PI &&
        Upper[I] >= M_PI)
      continue; // no limit: the angle in (-pi, pi]
    // The representative A + 2 pi k inside [Lower, Upper] nearest Near.
    bool Found = false;
    double Best = 0.0;
    for (int K = -3; K <= 3; ++K) {
      const double V = A[I] + 2.0 * M_PI * K;
      if (V < Lower[I] - 1e-12 || V > Upper[I] + 1e-12)
        continue;
      if (!Found || std::fabs(V - Near[I]) < std::fabs(Best - Near[I]))
        Best = V;
      Found = true;
    }
    if (!Found)
      return false;
    A[I] = std::min(std::max(Best, Lower[I]), Upper[I]);
  }
  return true;
}

std::vector<Robot3Solution> IK_robot3::solutions(const Vector3 &Target,
                                                 double T) const {
  if (!Target.eigen().allFinite())
    throw Error("IK_robot3: the target " + str(Target) + " is not finite");
  const Eigen::Vector3d D = inBase(Target, T) - Eigen::Vector3d(0, 0, L1);
  const double Rho = std::hypot(D.x(), D.y()), H = D.z();
  const double Distance = D.norm();
  const double Slack = 1e-12 * (L2 + L3);
  if (Distance > reach() + Slack || Distance < innerReach() - Slack) {
    const Eigen::Vector3d Dir =
        Distance > 0 ? Eigen::Vector3d(D / Distance) : Eigen::Vector3d::UnitX();
    const double R = Distance > reach() ? reach() : innerReach();
    std::ostringstream S;
    S << "IK_robot3: target " << str(Target) << " is out of reach: it is "
      << Distance << " from the shoulder " << str(shoulder(T))
      << ", the arm reaches from " << innerReach() << " to " << reach()
      << " (L2 = " << L2 << ", L3 = " << L3 << ")";
    throw ReachError(S.str(), Target,
                     toWorld(Eigen::Vector3d(0, 0, L1) + R * Dir, T), reach());
  }
  // On the column's axis the waist angle is free: keep the current one.
  const double Phi = Rho > Slack ? std::atan2(D.y(), D.x()) : Theta[0];
  const double C = std::clamp(
      (Distance * Distance - L2 * L2 - L3 * L3) / (2.0 * L2 * L3), -1.0, 1.0);
  const double S = std::sqrt((1.0 - C) * (1.0 + C));
  std::vector<Robot3Solution> Out;
  for (bool Front : {true, false}) {
    const double R = Front ? Rho : -Rho;
    for (bool Up : {true, false}) {
      if (S == 0.0 && !Up)
        continue; // stretched or folded: up and down coincide
      // Bending the forearm down (theta3 < 0) lifts the elbow when the
      // shoulder faces the target; turned round, the other way.
      const double Theta3 = (Front == Up ? -1.0 : 1.0) * std::atan2(S, C);
      const double Theta2 =
          std::atan2(H, R) -
          std::atan2(L3 * std::sin(Theta3), L2 + L3 * std::cos(Theta3));
      Eigen::Vector3d A(wrap(Front ? Phi : Phi + M_PI), wrap(Theta2),
                        wrap(Theta3));
      if (!intoLimits(A, Theta))
        continue;
      Out.push_back(Robot3Solution{A, Robot3Branch{Front, Up}});
    }
  }
  if (Out.empty()) {
    std::ostringstream M;
    M << "IK_robot3: target " << str(Target)
      << " is within reach but no solution is within the joint limits";
    throw ReachError(M.str(), Target, tool(T), reach());
  }
  return Out;
}

const Eigen::Vector3d &IK_robot3::compute_angles(const Vector3 &Target,
                                                 double T) {
  const std::vector<Robot3Solution> All = solutions(Target, T);
  const Robot3Solution *Best = &All.front();
  for (const Robot3Solution &S : All)
    if (angularDistance(S.Theta, Theta) < angularDistance(Best->Theta, Theta))
      Best = &S;
  Theta = continued(Best->Theta);
  return Theta;
}

const Eigen::Vector3d &IK_robot3::compute_angles(const Vector3 &Target,
                                                 Robot3Branch Branch,
                                                 double T) {
  const std::vector<Robot3Solution> All = solutions(Target, T);
  for (const Robot3Solution &S : All)
    if (S.Branch.ShoulderFront == Branch.ShoulderFront &&
        (S.Branch.ElbowUp == Branch.ElbowUp ||
         std::sin(S.Theta[2]) == 0.0)) { // up and down coincide
      Theta = continued(S.Theta);
      return Theta;
    }
  std::ostringstream M;
  M << "IK_robot3: target " << str(Target) << " has no "
    << (Branch.ShoulderFront ? "shoulder-front" : "shoulder-back") << ", "
    << (Branch.ElbowUp ? "elbow-up" : "elbow-down")
    << " solution within the joint limits";
  throw ReachError(M.str(), Target, tool(T), reach());
}

Eigen::Vector3d IK_robot3::continued(const Eigen::Vector3d &A) const {
  Eigen::Vector3d Out = A;
  for (int I = 0; I < 3; ++I)
    if (std::isinf(Lower[I]) && std::isinf(Upper[I]))
      Out[I] = Theta[I] + wrap(A[I] - Theta[I]);
  return Out;
}

void IK_robot3::setAngles(const Eigen::Vector3d &Angles) {
  if (!Angles.allFinite())
    throw Error("IK_robot3::setAngles: the angles hold NaN or Inf");
  Theta = Angles;
}

KinematicChain IK_robot3::chain() const {
  // Raising the arm turns its x axis towards z: a rotation about -y.
  KinematicChain C(Base);
  C.addRevolute(Vector3(0, 0, 0), Vector3(0, 0, 1), Lower[0], Upper[0])
      .addRevolute(Vector3(0, 0, L1), Vector3(0, -1, 0), Lower[1], Upper[1])
      .addRevolute(Vector3(L2, 0, 0), Vector3(0, -1, 0), Lower[2], Upper[2])
      .setTool(Vector3(L3, 0, 0));
  return C;
}

void IK_robot3::save(StateArchive &Out) const { Out.write(Theta.data(), 3); }

void IK_robot3::restore(StateArchive &In) {
  std::vector<double> V = In.readReals();
  if (V.size() != 3)
    throw StateError("IK_robot3::restore: expected 3 angles, got " +
                     std::to_string(V.size()));
  setAngles(Eigen::Vector3d(V[0], V[1], V[2]));
}

} // namespace oce
