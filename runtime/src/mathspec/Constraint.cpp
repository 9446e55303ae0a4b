//===- Constraint.cpp - The built-in constraints --------------------------===//

#include "oce/mathspec/Constraint.h"

#include <algorithm>
#include <cmath>

namespace oce {

ID_Constraint::ID_Constraint(std::string N, std::vector<ID_Point *> Pts, int R,
                             double T)
    : Name(std::move(N)), Points(std::move(Pts)), Rows(R), Tau(0.0) {
  if (Points.empty())
    throw Error("constraint '" + Name + "': no points");
  for (ID_Point *P : Points)
    if (!P)
      throw Error("constraint '" + Name + "': a null point");
  if (R <= 0)
    throw Error("constraint '" + Name + "': needs at least one row");
  setTau(T);
}

void ID_Constraint::setTau(double T) {
  if (!(T >= 0) || !std::isfinite(T))
    throw Error("constraint '" + Name +
                "': the time constant must be positive (or 0 for the "
                "system's default), not " +
                std::to_string(T));
  Tau = T;
}

PointToNail::PointToNail(const ID_Nail &N, ID_Point &P, double Tau)
    : ID_Constraint("PointToNail", {&P}, 3, Tau), Nail(&N) {}

void PointToNail::evaluate(double, const Eigen::VectorXd &Pos,
                           const Eigen::VectorXd &Vel,
                           ConstraintTerms &Out) const {
  Out.D = Pos - Nail->position().eigen();
  Out.J = Eigen::Matrix3d::Identity();
  Out.DDot = Vel;
  Out.Curvature = Eigen::Vector3d::Zero();
}

PointToPoint::PointToPoint(ID_Point &P1, ID_Point &P2, double Tau)
    : ID_Constraint("PointToPoint", {&P1, &P2}, 3, Tau) {}

void PointToPoint::evaluate(double, const Eigen::VectorXd &Pos,
                            const Eigen::VectorXd &Vel,
                            ConstraintTerms &Out) const {
  Out.D = Pos.head<3>() - Pos.tail<3>();
  Out.J.resize(3, 6);
  Out.J << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
  Out.DDot = Vel.head<3>() - Vel.tail<3>();
  Out.Curvature = Eigen::Vector3d::Zero();
}

PointToPath::PointToPath(ID_Point &P, const GenericPath &Path, double Tau)
    : ID_Constraint("PointToPath", {&P}, 3, Tau), Path(&Path) {}

void PointToPath::evaluate(double T, const Eigen::VectorXd &Pos,
                           const Eigen::VectorXd &Vel,
                           ConstraintTerms &Out) const {
  // Before its start and after its end the path holds its end points.
  double S = std::clamp(T, Path->startTime(), Path->endTime());
  bool Moving = T > Path->startTime() && T < Path->endTime();
  Out.D = Pos - Path->position(S).eigen();
  Out.J = Eigen::Matrix3d::Identity();
  Out.DDot = Vel;
  Out.Curvature = Eigen::Vector3d::Zero();
  if (Moving) {
    Out.DDot -= Path->derivative(S, 1).eigen();
    Out.Curvature = -Path->derivative(S, 2).eigen();
  }
}

} // namespace oce
