//===- InverseKinematics.cpp - A serial chain's joints for a target -------===//

#include "oce/approaches/InverseKinematics.h"

#include "core/Describe.h"

#include "oce/generic/Optimize.h"

#include <cmath>
#include <sstream>

namespace oce {

namespace {

using detail::str;

} // namespace

KinematicChain &KinematicChain::add(JointType Type, const Vector3 &Offset,
                                    const Vector3 &Axis, double Lower,
                                    double Upper) {
  const double Norm = Axis.eigen().norm();
  if (!Offset.eigen().allFinite() || !(Norm > 0) || !std::isfinite(Norm))
    throw Error("KinematicChain: joint " + std::to_string(joints()) +
                " needs a finite offset and a non-zero axis, not offset " +
                str(Offset) + " and axis " + str(Axis));
  if (std::isnan(Lower) || std::isnan(Upper) || Lower > Upper)
    throw Error("KinematicChain: joint " + std::to_string(joints()) +
                "'s limits [" + std::to_string(Lower) + ", " +
                std::to_string(Upper) + "] are not an interval");
  Joint J;
  J.Type = Type;
  J.Offset = Offset;
  J.Axis = Vector3(Axis.eigen() / Norm);
  J.Lower = Lower;
  J.Upper = Upper;
  Joints.push_back(J);
  return *this;
}

KinematicChain &KinematicChain::addRevolute(const Vector3 &Offset,
                                            const Vector3 &Axis, double Lower,
                                            double Upper) {
  return add(JointType::Revolute, Offset, Axis, Lower, Upper);
}

KinematicChain &KinematicChain::addPrismatic(const Vector3 &Offset,
                                             const Vector3 &Axis, double Lower,
                                             double Upper) {
  return add(JointType::Prismatic, Offset, Axis, Lower, Upper);
}

KinematicChain &KinematicChain::setTool(const Vector3 &Offset) {
  if (!Offset.eigen().allFinite())
    throw Error("KinematicChain::setTool: the tool offset " + str(Offset) +
                " is not finite");
  Tool = Offset;
  return *this;
}

Eigen::VectorXd KinematicChain::lowerLimits() const {
  Eigen::VectorXd L(joints());
  for (int I = 0; I < joints(); ++I)
    L[I] = Joints[I].Lower;
  return L;
}

Eigen::VectorXd KinematicChain::upperLimits() const {
  Eigen::VectorXd U(joints());
  for (int I = 0; I < joints(); ++I)
    U[I] = Joints[I].Upper;
  return U;
}

Eigen::VectorXd KinematicChain::restPose() const {
  return Eigen::VectorXd::Zero(joints())
      .cwiseMax(lowerLimits())
      .cwiseMin(upperLimits());
}

double KinematicChain::reach() const {
  // The first joint's own offset does not count: reach is measured from it.
  double R = Tool.eigen().norm();
  for (int I = 0; I < joints(); ++I) {
    if (I > 0)
      R += Joints[I].Offset.eigen().norm();
    if (Joints[I].Type == JointType::Prismatic)
      R += std::max(std::fabs(Joints[I].Lower), std::fabs(Joints[I].Upper));
  }
  return R;
}

void KinematicChain::checkQ(const Eigen::VectorXd &Q,
                            const char *Caller) const {
  if (Q.size() != joints())
    throw Error(std::string("KinematicChain::") + Caller + ": " +
                std::to_string(joints()) + " joint values needed, not " +
                std::to_string(Q.size()));
  if (!Q.allFinite())
    throw Error(std::string("KinematicChain::") + Caller +
                ": the joint values hold NaN or Inf");
}

std::vector<Vector3>
KinematicChain::positionsInBase(const Eigen::VectorXd &Q) const {
  checkQ(Q, "positionsInBase");
  std::vector<Vector3> Out;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d P = Eigen::Vector3d::Zero();
  for (int I = 0; I < joints(); ++I) {
    const Joint &J = Joints[I];
    P += R * J.Offset.eigen();
    Out.emplace_back(P);
    if (J.Type == JointType::Revolute)
      R = R * Eigen::AngleAxisd(Q[I], J.Axis.eigen()).toRotationMatrix();
    else
      P += R * (J.Axis.eigen() * Q[I]);
  }
  Out.emplace_back(Eigen::Vector3d(P + R * Tool.eigen()));
  return Out;
}

Vector3 KinematicChain::toolPosition(const Eigen::VectorXd &Q, double T) const {
  checkQ(Q, "toolPosition");
  const Vector3 P(toolInBase(VectorX<double>(Q)));
  return Base ? Base->toWorld(P, T) : P;
}

Eigen::MatrixXd KinematicChain::jacobian(const Eigen::VectorXd &Q) const {
  checkQ(Q, "jacobian");
  Eigen::VectorXd Value;
  Eigen::MatrixXd J;
  oce::jacobian([this](const auto &X) { return toolInBase(X); }, Q, Value, J);
  return J;
}

IKResult inverse_kinematics(const KinematicChain &Chain, const Vector3 &Target,
                            Eigen::VectorXd &Q, const IKOptions &Options,
                            double T) {
  const int N = Chain.joints();
  if (N == 0)
    throw Error("inverse_kinematics: the chain has no joints");
  if (Q.size() != N || !Q.allFinite())
    throw Error("inverse_kinematics: the start needs " + std::to_string(N) +
                " finite joint values (got " + std::to_string(Q.size()) + ")");
  if (!Target.eigen().allFinite())
    throw Error("inverse_kinematics: the target " + str(Target) +
                " is not finite");
  if (!(Options.Tolerance > 0) || Options.MaxIterations < 1 ||
      Options.Restarts < 0)
    throw Error("inverse_kinematics: the tolerance and the iteration limit "
                "must be positive, the restarts not negative");
  const Eigen::Vector3d Goal =
      (Chain.base()
           ? Chain.base()->fromWorld(PointState{Target, {}, {}}, T).Position
           : Target)
          .eigen();
  OptimizationProblem P(N);
  P.setResiduals([&Chain, Goal](const auto &X) {
    using S = typename std::decay_t<decltype(X)>::Scalar;
    const VectorX<S> Xs = X;
    return Eigen::Matrix<S, 3, 1>(Chain.toolInBase(Xs) - Goal.cast<S>());
  });
  const Eigen::VectorXd Lower = Chain.lowerLimits(),
                        Upper = Chain.upperLimits();
  if (Lower.array().isFinite().any() || Upper.array().isFinite().any())
    P.setBounds(Lower, Upper);
  OptimizationOptions O;
  O.MaxIterations = Options.MaxIterations;
  // A zero residual is the goal: stop on the step, not on the cost's change.
  O.FunctionTolerance = 1e-16;
  O.ParameterTolerance = 1e-14;
  O.GradientTolerance = 1e-14;

  // From the caller's start first; a start that ends in a local minimum
  // (a limit or a fold in the way) is retried from the rest pose, the
  // limits' midpoints and then spread starts inside the limits (a
  // golden-ratio sequence, so that runs repeat).
  std::vector<Eigen::VectorXd> Starts{Q, Chain.restPose()};
  Eigen::VectorXd Mid = Chain.restPose();
  for (int I = 0; I < N; ++I)
    if (std::isfinite(Lower[I]) && std::isfinite(Upper[I]))
      Mid[I] = 0.5 * (Lower[I] + Upper[I]);
  Starts.push_back(Mid);
  for (int K = 1; K <= Options.Restarts; ++K) {
    Eigen::VectorXd S(N);
    for (int I = 0; I < N; ++I) {
      const double U = std::fmod(
          0.6180339887498949 * K * (I + 1) + 0.7548776662466927 * (I + 1), 1.0);
      // Unlimited: a turn in [-pi, pi], a slide within the reach.
      const double Span = Chain.joint(I).Type == JointType::Revolute
                              ? 3.141592653589793
                              : Chain.reach();
      const double Lo = std::isfinite(Lower[I]) ? Lower[I] : -Span;
      const double Hi = std::isfinite(Upper[I]) ? Upper[I] : Span;
      S[I] = Lo + U * (Hi - Lo);
    }
    Starts.push_back(S);
  }
  double Best = kInfinity;
  Eigen::VectorXd BestQ = Q;
  int Iterations = 0;
  std::string Stopped;
  for (const Eigen::VectorXd &Start : Starts) {
    Eigen::VectorXd X = Start.cwiseMax(Lower).cwiseMin(Upper);
    try {
      OptimizationResult R =
          minimize(P, X, OptimizationMethod::LevenbergMarquardt, O);
      Iterations += std::max(R.Iterations, 0);
    } catch (const OptimizationError &E) {
      X = E.lastIterate();
      Stopped = E.what();
    }
    const double D = (Chain.toolInBase(VectorX<double>(X)) - Goal).norm();
    if (D < Best) {
      Best = D;
      BestQ = X;
    }
    if (Best <= Options.Tolerance)
      break;
  }
  if (!(Best <= Options.Tolerance)) {
    const Vector3 Closest = Chain.toolPosition(BestQ, T);
    const Vector3 First = Chain.base()
                              ? Chain.base()->toWorld(Chain.joint(0).Offset, T)
                              : Chain.joint(0).Offset;
    const double Distance = (Target - First).eigen().norm();
    std::ostringstream S;
    S << "inverse_kinematics: target " << str(Target)
      << " not reached: the closest tool position found is " << str(Closest)
      << ", " << Best << " away; the target is " << Distance
      << " from the first joint and the chain reaches " << Chain.reach()
      << (Distance > Chain.reach() ? " (out of reach)"
                                   : " (a joint limit in the way?)");
    if (!Stopped.empty())
      S << "; the solver: " << Stopped;
    throw ReachError(S.str(), Target, Closest, Chain.reach());
  }
  IKResult Result;
  Result.Q = BestQ;
  Result.Error = Best;
  Result.Iterations = Iterations;
  for (int I = 0; I < N; ++I)
    if (std::fabs(BestQ[I] - Lower[I]) <= 1e-9 ||
        std::fabs(BestQ[I] - Upper[I]) <= 1e-9)
      Result.AtLimit.push_back(I);
  Q = BestQ;
  return Result;
}

} // namespace oce
