//===- oce/mathspec/Constraint.h - Deviation-function constraints -*- C++
//-*-===//
//
// Layer 3 (thesis §4.1.3, appendix C.1; Barzel & Barr 1988): a constraint
// is a deviation D(p_1, ..., p_k, t) in R^rows of the world positions of
// its points, zero when it holds. The inverse-dynamics engine applies forces
// f_i = J_i^T lambda at the points (J_i = dD/dp_i) chosen so that D follows
// the critically damped
//
//   D'' + (2 / tau) D' + D / tau^2 = 0,
//
// i.e. D(t) = (D0 + (D0' + D0 / tau) t) e^(-t / tau). What the engine needs
// from a constraint, at given point positions and velocities: D, J,
// D' = J v + D_t, and the rest of D'' beyond J a (the curvature term
// v^T D_pp v + 2 D_pt v + D_tt).
//
// PointToNail, PointToPoint and PointToPath are the thesis's built-ins, with
// their derivatives written out; DeviationConstraint takes any deviation
// function written for any scalar type and derives everything by automatic
// differentiation (Ceres Jets; hyper-dual numbers for the curvature term).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_MATHSPEC_CONSTRAINT_H
#define OCE_MATHSPEC_CONSTRAINT_H

#include "oce/mathspec/Body.h"
#include "oce/structuring/AutoDiff.h"
#include "oce/structuring/Path.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace oce {

/// What a constraint reports at a state.
struct ConstraintTerms {
  Eigen::VectorXd D;         ///< the deviation
  Eigen::MatrixXd J;         ///< dD/dp, rows x 3k
  Eigen::VectorXd DDot;      ///< D'
  Eigen::VectorXd Curvature; ///< D'' - J a
};

class ID_Constraint {
public:
  ID_Constraint(std::string Name, std::vector<ID_Point *> Points, int Rows,
                double Tau = 0.0);
  virtual ~ID_Constraint() = default;

  const std::string &name() const { return Name; }
  int rows() const { return Rows; }
  const std::vector<ID_Point *> &points() const { return Points; }
  /// The time constant (0: the system's default).
  double tau() const { return Tau; }
  void setTau(double T);

  /// If J's block of point P is s I for a constant s in every state (the
  /// built-ins: p - nail, p1 - p2), s; else 0. Lets the engine skip the
  /// 3 x 3 products with it.
  virtual double identityJacobian(int P) const {
    (void)P;
    return 0.0;
  }

  /// Draws what the constraint holds on to (a nail, a path) on the current
  /// canvas, if any; the points themselves belong to their bodies.
  virtual void render(double T) const { (void)T; }

  /// The terms at time T, point positions Pos and velocities Vel (3k each).
  virtual void evaluate(double T, const Eigen::VectorXd &Pos,
                        const Eigen::VectorXd &Vel,
                        ConstraintTerms &Out) const = 0;

private:
  std::string Name;
  std::vector<ID_Point *> Points;
  int Rows;
  double Tau;
};

/// A point on a body held at a nail: D = p - nail.
class PointToNail : public ID_Constraint {
public:
  PointToNail(const ID_Nail &N, ID_Point &P, double Tau = 0.0);
  double identityJacobian(int) const override { return 1.0; }
  void evaluate(double T, const Eigen::VectorXd &Pos,
                const Eigen::VectorXd &Vel,
                ConstraintTerms &Out) const override;
  void render(double T) const override;

private:
  const ID_Nail *Nail;
};

/// Two points joined: D = p1 - p2.
class PointToPoint : public ID_Constraint {
public:
  PointToPoint(ID_Point &P1, ID_Point &P2, double Tau = 0.0);
  double identityJacobian(int P) const override { return P == 0 ? 1.0 : -1.0; }
  void evaluate(double T, const Eigen::VectorXd &Pos,
                const Eigen::VectorXd &Vel,
                ConstraintTerms &Out) const override;
};

/// A point following a path in time: D = p - path(t) (the path's end
/// position after its end time).
class PointToPath : public ID_Constraint {
public:
  PointToPath(ID_Point &P, const GenericPath &Path, double Tau = 0.0);
  double identityJacobian(int) const override { return 1.0; }
  void evaluate(double T, const Eigen::VectorXd &Pos,
                const Eigen::VectorXd &Vel,
                ConstraintTerms &Out) const override;
  void render(double T) const override;

private:
  const GenericPath *Path;
};

/// The terms of constraint \p C whose deviation is \p Deviation(z), z =
/// (p_1, ..., p_k, t): D and its Jacobian by AD (Jets), the curvature term
/// by one hyper-dual evaluation.
template <typename F>
void evaluateDeviation(const F &Deviation, const ID_Constraint &C, double T,
                       const Eigen::VectorXd &Pos, const Eigen::VectorXd &Vel,
                       ConstraintTerms &Out) {
  const Eigen::Index N = Pos.size();
  Eigen::VectorXd Z(N + 1);
  Z << Pos, T;
  Eigen::MatrixXd JZ;
  jacobian(Deviation, Z, Out.D, JZ);
  if (Out.D.size() != C.rows())
    throw Error("constraint '" + C.name() + "': the deviation has " +
                std::to_string(Out.D.size()) + " values, declared " +
                std::to_string(C.rows()));
  Out.J = JZ.leftCols(N);
  Out.DDot = Out.J * Vel + JZ.col(N);
  // z' = (v, 1), z'' = 0: the curvature term is z'^T D_zz z', the second
  // derivative of D along the straight line z + s z'.
  Eigen::VectorXd ZDot(N + 1), Value, First;
  ZDot << Vel, 1.0;
  curveDerivatives(Deviation, Z, ZDot, Eigen::VectorXd::Zero(N + 1), Value,
                   First, Out.Curvature);
}

/// A constraint from a deviation function F(z) of z = (p_1, ..., p_k, t)
/// (3k + 1 values) returning `Rows` values, written for any scalar type:
///
///   auto Rod = [L](const auto &Z) {  // |p1 - p2| = L
///     using T = typename std::decay_t<decltype(Z)>::Scalar;
///     oce::VectorX<T> D(1);
///     D[0] = (Z.template segment<3>(0) - Z.template segment<3>(3)).norm() - L;
///     return D;
///   };
template <typename F> class DeviationConstraint : public ID_Constraint {
public:
  DeviationConstraint(std::string Name, std::vector<ID_Point *> Points,
                      int Rows, F Deviation, double Tau = 0.0)
      : ID_Constraint(std::move(Name), std::move(Points), Rows, Tau),
        Deviation(std::move(Deviation)) {}

  void evaluate(double T, const Eigen::VectorXd &Pos,
                const Eigen::VectorXd &Vel,
                ConstraintTerms &Out) const override {
    evaluateDeviation(Deviation, *this, T, Pos, Vel, Out);
  }

private:
  F Deviation;
};

} // namespace oce

#endif // OCE_MATHSPEC_CONSTRAINT_H
