//===- oce/approaches/InverseDynamics.h - Barzel-Barr dynamics --*- C++ -*-===//
//
// Layer 2 (thesis §8.1, appendices B.3 and C.1; Barzel & Barr 1988): bodies
// moved by their equations of motion under the forces that make every
// constraint's deviation decay critically damped with its time constant:
//
//   InverseDynamics system;
//   system.add_body(box);
//   system.PointToNail(nail, corner);
//   system.simulate(0, 10, 1.0 / 30);
//
// At each evaluation the forces are the solution lambda of the thesis's
// M F + B = 0: for constraints c, c' sharing a body,
//
//   A_cc' = sum J_c,i K_ij J_c',j^T      (K: the body's mobility)
//   A lambda = -(J a_free + curvature + (2/tau) D' + D / tau^2)
//
// a sparse symmetric positive semidefinite system, factorised by a sparse
// LDL^T whose symbolic analysis is done once and reused at every step. When
// its pivots show the constraints are redundant or conflicting, the system
// is solved in the least-squares sense by sparse QR instead (no NaN), and a
// warning names the constraints. The bodies' state is integrated by
// GenericOde (layer 4).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_APPROACHES_INVERSEDYNAMICS_H
#define OCE_APPROACHES_INVERSEDYNAMICS_H

#include "oce/core/Object.h"
#include "oce/generic/Ode.h"
#include "oce/mathspec/Body.h"
#include "oce/mathspec/Constraint.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <functional>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

namespace oce {

struct InverseDynamicsStatistics {
  long Evaluations = 0;     ///< constraint-force solves
  long LeastSquares = 0;    ///< of those, by sparse QR (rank deficient)
  OdeStatistics Integrator; ///< the ODE layer's counts
};

/// A state variable or its rate became NaN or infinite: the message names
/// the time, the body and the variable.
class NonFiniteStateError : public Error {
public:
  using Error::Error;
};

class InverseDynamics : public OCE_Object {
public:
  using FrameFunction = std::function<void(double T)>;
  using WarningFunction = std::function<void(const std::string &)>;

  InverseDynamics();
  ~InverseDynamics() override;

  // The thesis's interface (§7.2.3, appendix C.1).
  void add_body(ID_Body &B);
  /// A constraint the caller owns, or one the system keeps.
  void add_constraint(ID_Constraint &C);
  ID_Constraint &add_constraint(std::unique_ptr<ID_Constraint> C);
  oce::PointToNail &PointToNail(const ID_Nail &N, ID_Point &P);
  oce::PointToPoint &PointToPoint(ID_Point &P1, ID_Point &P2);
  oce::PointToPath &PointToPath(ID_Point &P, const GenericPath &Path);

  /// Simulates from T0 (the bodies' current state) to T1, with frames at T0,
  /// T0 + Dt, ... and T1 (Frame, or render(t) when none is given).
  void simulate(double T0, double T1, double Dt, FrameFunction Frame = {});
  /// Advances from the current time to T1 (the thesis's loop of solve()
  /// calls); Dt is the frame step (no frames are drawn).
  void solve(double T0, double T1, double Dt);
  /// Renders every body at time T.
  void render(double T) override;

  /// The default time constant of constraints that give none (0.01 s).
  void setTimeConstant(double Tau);
  double timeConstant() const { return DefaultTau; }
  /// The integrator, its tolerance and its highest order (Adams, 1e-9 and
  /// the method's own limit by default; see docs/dynamics.md for which to
  /// choose for flexible bodies).
  void setIntegrator(OdeMethod M, double Tolerance, int MaxOrder = 0);
  /// BDFKrylov: precondition GMRES with the bodies' own Newton matrices
  /// (a flexible body's springs; see ID_Body::preconditionerSetup). Off by
  /// default. The constraints are left to GMRES. On a lattice it takes
  /// steps several times longer (held by the tolerance, not by GMRES), so
  /// the constraints are kept only to about the tolerance times the root
  /// of the state's size (docs/dynamics.md).
  void setPreconditioning(bool On);
  bool preconditioning() const { return Preconditioning; }
  /// BDFKrylov: GMRES's largest Krylov subspace and its stopping factor
  /// (GenericOde::setKrylovDimension, setLinearToleranceFactor; 0 and 0:
  /// SUNDIALS' 5 and 0.05). On a mass-spring lattice 10 and 0.5 take 25
  /// to 40 % fewer evaluations at the same accuracy (docs/dynamics.md, S2).
  void setKrylov(int Dimension, double LinearToleranceFactor);

  const std::vector<ID_Body *> &bodies() const { return Bodies; }
  const std::vector<ID_Constraint *> &constraints() const {
    return Constraints;
  }
  /// The deviation of a constraint in the current state.
  Eigen::VectorXd deviation(const ID_Constraint &C) const;
  /// The constraint forces (lambda) of the last evaluation, by constraint.
  Eigen::VectorXd lambda(const ID_Constraint &C) const;
  /// Total kinetic and potential energy of the bodies.
  double energy() const;
  double time() const { return Now; }

  const std::vector<std::string> &warnings() const { return Warnings; }
  void onWarning(WarningFunction F) { WarningHook = std::move(F); }
  InverseDynamicsStatistics statistics() const;

  std::string typeName() const override { return "InverseDynamics"; }
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

  struct Solver; ///< the assembly and factorisation (src/)

private:
  void prepare();
  void readState(const Eigen::VectorXd &Y) const;
  void evaluate(double T, const Eigen::VectorXd &Y, Eigen::VectorXd &DY);
  [[noreturn]] void throwNonFinite(double T, const Eigen::VectorXd &Y,
                                   const Eigen::VectorXd &DY) const;
  bool setupPreconditioner(const Eigen::Ref<const Eigen::VectorXd> &Y,
                           bool JacobianOk, double Gamma);
  void solvePreconditioner(const Eigen::Ref<const Eigen::VectorXd> &R,
                           Eigen::Ref<Eigen::VectorXd> Z) const;
  void warn(const std::string &Message);

  std::vector<ID_Body *> Bodies;
  std::unordered_set<const ID_Body *> Added; ///< Bodies, to find one at once
  std::vector<ID_Constraint *> Constraints;
  std::vector<std::unique_ptr<ID_Constraint>> Owned;
  std::vector<int> Offsets; ///< each body's place in the state vector
  double DefaultTau = 0.01;
  OdeMethod Method = OdeMethod::Adams;
  double Tolerance = 1e-9;
  int MaxOrder = 0;
  bool Preconditioning = false;
  int KrylovDimension = 0;
  double LinearToleranceFactor = 0;
  double Now = 0.0;
  bool Started = false;
  std::unique_ptr<GenericOde> Ode;
  std::unique_ptr<Solver> S;
  std::vector<std::string> Warnings;
  WarningFunction WarningHook;
};

} // namespace oce

#endif // OCE_APPROACHES_INVERSEDYNAMICS_H
