//===- oce/generic/Optimize.h - minimize: one front-end ---------*- C++ -*-===//
//
// Layer 4 (thesis §7.2.2, "Interface to Optimization Problems", and appendix
// B.4): one front-end over the thesis's general problem
//
//   minimize F(x), x in R^n, subject to   l <= x    <= u     (bounds)
//                                          l <= A x  <= u     (linear)
//                                          l <= c(x) <= u     (nonlinear)
//
// with F a scalar function or a sum of squares, F = 1/2 |r(x)|^2:
//
//   oce::OptimizationProblem P(2);
//   P.setObjective([](const auto &X) {        // written for any scalar type
//     return 100.0 * (X[1] - X[0] * X[0]) * (X[1] - X[0] * X[0]) +
//            (1.0 - X[0]) * (1.0 - X[0]);
//   });
//   P.addInequalityConstraint(...);            // c(x) >= 0
//   Eigen::VectorXd x(2);  x << -1.2, 1;
//   oce::OptimizationResult R = oce::minimize(P, x); // x: start in, answer out
//
// The user gives only the functions: gradients and Jacobians come from layer
// 5 (oce/structuring/AutoDiff.h), exact by forward-mode AD for functions
// written for any scalar type, by central differences for functions of
// doubles only (the result says which). The default method follows from the
// problem class, every default can be overridden by naming a method:
//
//   least squares, at most bounds       Ceres Levenberg-Marquardt
//   scalar objective, no constraints    Ceres line search L-BFGS
//   anything else                       NLopt SLSQP
//
// Every answer is checked, whatever the library reported: finite, feasible
// and first-order (KKT) optimal. A method that does not get there throws
// OptimizationError with what happened; its last iterate is never returned
// as an answer.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_GENERIC_OPTIMIZE_H
#define OCE_GENERIC_OPTIMIZE_H

#include "oce/core/Error.h"
#include "oce/structuring/AutoDiff.h"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace oce {

/// For bounds that are absent: -kInfinity <= x <= kInfinity.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class OptimizationMethod {
  Automatic,           ///< chosen from the problem class, as above
  LevenbergMarquardt,  ///< Ceres trust region, least squares (+ bounds)
  Dogleg,              ///< Ceres trust region, Powell's dogleg (+ bounds)
  LBFGS,               ///< Ceres line search, limited-memory BFGS
  BFGS,                ///< Ceres line search, dense BFGS
  NonlinearCG,         ///< Ceres line search, Polak-Ribiere conjugate gradient
  SLSQP,               ///< NLopt sequential quadratic programming (anything)
  AugmentedLagrangian, ///< NLopt AUGLAG, bound-constrained L-BFGS inside
  COBYLA,              ///< NLopt derivative-free linear approximations
};

/// The method's name as in docs/numerics.md ("SLSQP", ...).
const char *methodName(OptimizationMethod M);

/// The most general kind of constraint a problem has.
enum class ConstraintKind {
  None,      ///< unconstrained (infinite bounds count as none)
  Bounds,    ///< finite bounds on some variables only
  Linear,    ///< linear constraints (and perhaps bounds)
  Nonlinear, ///< nonlinear constraints (and perhaps the others)
};

const char *kindName(ConstraintKind K);

/// When minimize() stops. Tolerances are relative where the library's are.
struct OptimizationOptions {
  /// Iterations of a Ceres method (trust region or line search steps).
  int MaxIterations = 1000;
  /// Objective evaluations of an NLopt method (NLopt counts no iterations).
  int MaxEvaluations = 20000;
  /// Converged when an iteration changes the objective by less than this,
  /// relative to it (Ceres function_tolerance, NLopt ftol_rel).
  double FunctionTolerance = 1e-12;
  /// Converged when a step changes x by less than this, relative to |x|
  /// (Ceres parameter_tolerance, NLopt xtol_rel).
  double ParameterTolerance = 1e-10;
  /// Converged when the largest gradient component (projected on the
  /// bounds for least squares) is below this (Ceres only).
  double GradientTolerance = 1e-10;
  /// A constraint is satisfied when violated by at most this (absolute);
  /// an answer that violates any constraint by more is an error.
  double ConstraintTolerance = 1e-8;
  /// An answer must be first-order optimal to this, whatever the library
  /// reported: the largest component of grad F that multipliers of the
  /// right sign on the active constraints' gradients leave unexplained,
  /// relative to the larger |grad F| at the answer and at the start.
  double StationarityTolerance = 1e-4;
};

/// What minimize() found: always a converged, feasible, first-order point.
struct OptimizationResult {
  Eigen::VectorXd X;      ///< the minimiser
  double Objective = 0.0; ///< F(X) (1/2 |r|^2 for least squares)
  /// The method used (what Automatic chose).
  OptimizationMethod Method = OptimizationMethod::Automatic;
  /// How the derivatives of the problem's functions were obtained: by AD,
  /// or by central differences when any function is of doubles only.
  Differentiation Derivatives = Differentiation::Automatic;
  int Iterations = -1;          ///< -1 where the method counts none (NLopt)
  long FunctionEvaluations = 0; ///< evaluations of F (or of r)
  long GradientEvaluations = 0; ///< evaluations of F's gradient (r's Jacobian)
  double ConstraintViolation = 0.0; ///< the largest, at X (absolute)
  /// The first-order residual at X, as StationarityTolerance measures it.
  double Stationarity = 0.0;
  std::string Status; ///< why the method stopped, in words
};

/// A method that stopped without an answer: iteration or evaluation limit,
/// no feasible point, a numerical failure. Says what happened; carries the
/// last iterate for a deliberate restart, never as an answer.
class OptimizationError : public Error {
public:
  OptimizationError(const std::string &What, OptimizationMethod Method,
                    Eigen::VectorXd LastIterate, double LastObjective,
                    double ConstraintViolation)
      : Error(What), Method(Method), Last(std::move(LastIterate)),
        LastObjective(LastObjective), Violation(ConstraintViolation) {}
  OptimizationMethod method() const { return Method; }
  const Eigen::VectorXd &lastIterate() const { return Last; }
  double lastObjective() const { return LastObjective; }
  double constraintViolation() const { return Violation; }

private:
  OptimizationMethod Method;
  Eigen::VectorXd Last;
  double LastObjective;
  double Violation;
};

namespace detail {

/// A function of x with, on request, its Jacobian: the problem's functions
/// after layer 5 has made them differentiable.
struct DifferentiableFunction {
  std::function<void(const Eigen::VectorXd &X, Eigen::VectorXd &Value,
                     Eigen::MatrixXd *Jacobian)>
      Evaluate;
  Differentiation Derivatives = Differentiation::Automatic;
};

template <typename F> DifferentiableFunction differentiable(F Function) {
  DifferentiableFunction D;
  D.Derivatives = isAutoDifferentiable<F> ? Differentiation::Automatic
                                          : Differentiation::FiniteDifference;
  D.Evaluate = [Function = std::move(Function)](const Eigen::VectorXd &X,
                                                Eigen::VectorXd &Value,
                                                Eigen::MatrixXd *J) {
    if (J)
      differentiate(Function, X, Value, *J);
    else
      Value = asVector<double>(Function(X));
  };
  return D;
}

/// l <= c(x) <= u; for the = 0 and >= 0 forms the size of c is learnt from
/// c(x0).
struct NonlinearConstraint {
  enum Form { Ranged, Equality, Inequality };
  DifferentiableFunction C;
  Form Kind = Ranged;
  Eigen::VectorXd Lower, Upper; ///< Ranged only
};

} // namespace detail

/// The thesis's general problem, built up one part at a time. Functions take
/// an Eigen vector of some scalar type T (write `const auto &X`) and return a
/// T (objective) or an Eigen vector of T (residuals, constraints).
class OptimizationProblem {
public:
  /// A problem in N variables (N >= 1).
  explicit OptimizationProblem(int N);

  int size() const { return N; }

  /// F(x), a scalar. Replaces any objective or residuals set before.
  template <typename F> OptimizationProblem &setObjective(F Function) {
    Objective = detail::differentiable(std::move(Function));
    LeastSquares = false;
    return *this;
  }
  /// F(x) = 1/2 |r(x)|^2 for residuals r (their count from r(x0)): the
  /// least-squares class. Replaces any objective set before.
  template <typename F> OptimizationProblem &setResiduals(F Function) {
    Objective = detail::differentiable(std::move(Function));
    LeastSquares = true;
    return *this;
  }

  /// Lower <= x <= Upper, each of size N; +-kInfinity where unbounded.
  OptimizationProblem &setBounds(const Eigen::VectorXd &Lower,
                                 const Eigen::VectorXd &Upper);
  /// Lower <= A x <= Upper, row by row (A has N columns; Lower == Upper for
  /// an equality, +-kInfinity for a one-sided row).
  OptimizationProblem &addLinearConstraints(const Eigen::MatrixXd &A,
                                            const Eigen::VectorXd &Lower,
                                            const Eigen::VectorXd &Upper);
  /// A x = B.
  OptimizationProblem &addLinearEquality(const Eigen::MatrixXd &A,
                                         const Eigen::VectorXd &B) {
    return addLinearConstraints(A, B, B);
  }

  /// Lower <= c(x) <= Upper (c returns a vector of Lower's size, or a
  /// scalar when that size is 1).
  template <typename F>
  OptimizationProblem &addConstraints(F Function, const Eigen::VectorXd &Lower,
                                      const Eigen::VectorXd &Upper) {
    checkRanges("addConstraints", Lower, Upper);
    detail::NonlinearConstraint C;
    C.C = detail::differentiable(std::move(Function));
    C.Lower = Lower;
    C.Upper = Upper;
    Nonlinear.push_back(std::move(C));
    return *this;
  }
  /// c(x) = 0, every component (a scalar or a vector).
  template <typename F> OptimizationProblem &addEqualityConstraint(F Function) {
    return addForm(std::move(Function), detail::NonlinearConstraint::Equality);
  }
  /// c(x) >= 0, every component (the thesis's I_i(x) >= 0, §4.1.3).
  template <typename F>
  OptimizationProblem &addInequalityConstraint(F Function) {
    return addForm(std::move(Function),
                   detail::NonlinearConstraint::Inequality);
  }

  bool hasObjective() const { return bool(Objective.Evaluate); }
  /// The objective is a sum of squares (setResiduals).
  bool isLeastSquares() const { return LeastSquares; }
  ConstraintKind constraintKind() const;
  /// E.g. "least squares with bounds", "scalar objective, nonlinear
  /// constraints".
  std::string describe() const;
  /// How the problem's functions are differentiated: FiniteDifference when
  /// any of them is a function of doubles only.
  Differentiation derivatives() const;

  const Eigen::VectorXd &lowerBounds() const { return Lower; }
  const Eigen::VectorXd &upperBounds() const { return Upper; }
  const Eigen::MatrixXd &linearMatrix() const { return A; }
  const Eigen::VectorXd &linearLower() const { return ALower; }
  const Eigen::VectorXd &linearUpper() const { return AUpper; }
  const detail::DifferentiableFunction &objective() const { return Objective; }
  const std::vector<detail::NonlinearConstraint> &nonlinear() const {
    return Nonlinear;
  }

private:
  template <typename F>
  OptimizationProblem &addForm(F Function,
                               detail::NonlinearConstraint::Form Kind) {
    detail::NonlinearConstraint C;
    C.C = detail::differentiable(std::move(Function));
    C.Kind = Kind;
    Nonlinear.push_back(std::move(C));
    return *this;
  }
  void checkRanges(const char *Where, const Eigen::VectorXd &Lower,
                   const Eigen::VectorXd &Upper) const;

  int N;
  detail::DifferentiableFunction Objective;
  bool LeastSquares = false;
  Eigen::VectorXd Lower, Upper;
  Eigen::MatrixXd A;
  Eigen::VectorXd ALower, AUpper;
  std::vector<detail::NonlinearConstraint> Nonlinear;
};

/// The method Automatic picks for P (see the header comment).
OptimizationMethod automaticMethod(const OptimizationProblem &P);

/// Minimises P from X (moved onto the bounds if outside them). On success X
/// holds the minimiser; on an OptimizationError X is left as it was given.
/// A method that cannot handle the problem's class, mis-sized input, or
/// functions that are not finite at the start: oce::Error.
OptimizationResult
minimize(const OptimizationProblem &P, Eigen::VectorXd &X,
         OptimizationMethod Method = OptimizationMethod::Automatic,
         const OptimizationOptions &Options = OptimizationOptions());

} // namespace oce

#endif // OCE_GENERIC_OPTIMIZE_H
