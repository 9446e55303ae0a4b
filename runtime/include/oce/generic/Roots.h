//===- oce/generic/Roots.h - Roots of functions and systems -----*- C++ -*-===//
//
// Layer 4 (thesis §7.2.2, where NAG's C05ADF is the example interface):
//
//   RootResult r = find_root(f, a, b, tol);  // a zero of f in [a, b], on
//                                            // Boost.Math's TOMS 748
//   c05adf(a, b, eps, eta, f, x, ifail);     // the thesis's form
//   NonlinearResult s = solve_nonlinear_system(F, x);   // F(x) = 0 on KINSOL
//
// A scalar root is bracketed: f(a) and f(b) must differ in sign, and the
// answer comes with the final bracket, so |root - x*| <= Upper - Lower.
// Systems use KINSOL's Newton iteration with a line search by default (plain
// Newton, or a Picard iteration, when named), with the Jacobian from
// oce::differentiate: exact when F is written for any scalar type, central
// differences otherwise, and the result says which. A failure is an error
// that says why and what to try; the last iterate is never returned as an
// answer.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_GENERIC_ROOTS_H
#define OCE_GENERIC_ROOTS_H

#include "oce/core/Error.h"
#include "oce/structuring/AutoDiff.h"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <string>
#include <utility>

namespace oce {

/// Why a scalar root finder gave up.
enum class RootFailure {
  BadInput,      ///< no function, an empty interval, a bad tolerance
  NoSignChange,  ///< f(a) and f(b) have the same sign
  NotFinite,     ///< f returned NaN or Inf
  NoConvergence, ///< the evaluations allowed ran out
  Pole,          ///< f changes sign where |f| grows: not a root
};

/// A scalar root finder that could not answer: the interval, the values,
/// and what to try.
class RootError : public Error {
public:
  explicit RootError(const std::string &What,
                     RootFailure Why = RootFailure::BadInput,
                     double Where = std::numeric_limits<double>::quiet_NaN())
      : Error(What), Why(Why), Where(Where) {}
  RootFailure reason() const { return Why; }
  /// Where it happened (the sign change of a pole), NaN if nowhere.
  double location() const { return Where; }

private:
  RootFailure Why;
  double Where;
};

//===-- Scalar roots
//-------------------------------------------------------===//

using ScalarFunction = std::function<double(double)>;

struct RootOptions {
  /// The answer is within this of a root (the bracket is no wider).
  double AbsoluteTolerance = 0;
  /// ... or within this times |x| (default: full double precision).
  double RelativeTolerance = 4 * std::numeric_limits<double>::epsilon();
  /// Accept an x with |f(x)| <= this at once (C05ADF's eta; 0: only an
  /// exact zero).
  double FunctionTolerance = 0;
  /// Evaluations of f allowed, the two at the ends included.
  int MaxEvaluations = 200;
};

/// Why the search stopped.
enum class RootStop {
  Tolerance,         ///< the bracket is within the tolerance
  ExactZero,         ///< f(Root) == 0
  FunctionTolerance, ///< |f(Root)| <= RootOptions::FunctionTolerance
  PrecisionLimit,    ///< the bracket is a few ulps wide, still wider than
                     ///< the tolerance asked for: as close as doubles get
};

struct RootResult {
  double Root = 0;             ///< the end of the bracket where |f| is smaller
  double Value = 0;            ///< f(Root)
  double Lower = 0, Upper = 0; ///< the final bracket (holds a sign change)
  int Evaluations = 0;         ///< of f, the ends included
  RootStop Stop = RootStop::Tolerance;
};

/// A zero of f in [a, b] (either order) by Alefeld, Potra and Shi's TOMS
/// 748 (Boost.Math). f(a) and f(b) must differ in sign (or one be zero).
/// Errors (RootError, with its reason()): no sign change (naming the
/// interval and f at its ends), no convergence within MaxEvaluations, a pole
/// (|f| grows as the bracket shrinks), f not finite, bad input.
RootResult find_root(const ScalarFunction &F, double A, double B,
                     const RootOptions &Options);
/// The same, with the answer within Tol of a root (0: full precision).
RootResult find_root(const ScalarFunction &F, double A, double B,
                     double Tol = 0);

/// A zero of f near Guess: widens [Guess - Step, Guess + Step] by doubling
/// on both sides until f changes sign (at most MaxExpansions times), then
/// find_root. No sign change found is an error naming the last interval.
/// Evaluations counts the widening's too.
RootResult find_root_near(const ScalarFunction &F, double Guess, double Step,
                          const RootOptions &Options = {},
                          int MaxExpansions = 60);

/// The thesis's interface to NAG's C05ADF (§7.2.2): a zero of f in [a, b],
/// x within eps of it, or any x with |f(x)| <= eta. ifail on entry 0 is a
/// hard failure (a RootError is thrown), anything else a soft one (the code
/// is returned in ifail). Codes on exit: 0 success; 1 eps <= 0, a == b or
/// no sign change; 2 eps is below double precision (x is the best there
/// is); 3 a probable pole at x; 4 no convergence.
void c05adf(const double &a, const double &b, const double &eps,
            const double &eta, const ScalarFunction &f, double &x, int &ifail);

//===-- Nonlinear systems
//--------------------------------------------------===//

enum class NonlinearMethod {
  /// Newton's method with a line search (KINSOL's KIN_LINESEARCH): the
  /// default; converges from further away.
  LineSearch,
  /// Newton's method, full steps (KIN_NONE): quadratic near a root, may
  /// diverge from far away.
  Newton,
  /// Picard iteration (KIN_PICARD) with the Jacobian at the start held
  /// fixed: cheap iterations, linear convergence; with Anderson
  /// acceleration if NonlinearOptions::AndersonDepth > 0.
  Picard,
};

const char *methodName(NonlinearMethod M);

struct NonlinearOptions {
  NonlinearMethod Method = NonlinearMethod::LineSearch;
  /// Converged when max_i |FScale_i F_i(x)| <= this.
  double FunctionTolerance = 1e-10;
  /// Stop when a scaled step is below this (0: KINSOL's eps^(2/3)); a stop
  /// there with |F| above FunctionTolerance is an error (stalled).
  double StepTolerance = 0;
  long MaxIterations = 200;
  /// Diagonal scalings of x and F (empty: ones): each scaled component
  /// should be of order one near the solution.
  Eigen::VectorXd XScale, FScale;
  /// Picard only: how many earlier iterates Anderson acceleration uses.
  long AndersonDepth = 0;
};

struct NonlinearResult {
  NonlinearMethod Method = NonlinearMethod::LineSearch;
  Differentiation Jacobian = Differentiation::Automatic;
  long Iterations = 0;
  long FunctionEvaluations = 0; ///< by KINSOL (not those inside Jacobians)
  long JacobianEvaluations = 0;
  long Backtracks = 0;           ///< line-search step reductions
  double ResidualNorm = 0;       ///< max_i |F_i(x)| at the answer
  double ScaledResidualNorm = 0; ///< max_i |FScale_i F_i(x)|, the tested one
};

/// A system KINSOL could not solve. Says why and what to try; the last
/// iterate is kept here for diagnosis, never returned as the answer.
class NonlinearSystemError : public Error {
public:
  NonlinearSystemError(const std::string &What, Eigen::VectorXd LastIterate,
                       double ResidualNorm)
      : Error(What), Last(std::move(LastIterate)), Norm(ResidualNorm) {}
  const Eigen::VectorXd &lastIterate() const { return Last; }
  /// max_i |F_i| at the last iterate (NaN if F failed there).
  double residualNorm() const { return Norm; }

private:
  Eigen::VectorXd Last;
  double Norm;
};

namespace detail {
using SystemFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd &)>;
using SystemJacobian =
    std::function<void(const Eigen::VectorXd &, Eigen::MatrixXd &)>;
NonlinearResult solveNonlinearSystem(const SystemFunction &F,
                                     const SystemJacobian &J,
                                     Differentiation How, Eigen::VectorXd &X,
                                     const NonlinearOptions &Options);
} // namespace detail

/// Solves F(x) = 0 for n equations in n unknowns from the guess in X, which
/// holds the solution on return (and is left as it was on failure). F takes
/// an Eigen vector and returns one: written for any scalar type, its
/// Jacobian is exact (AD); for doubles only, central differences.
template <typename F>
NonlinearResult solve_nonlinear_system(const F &Function, Eigen::VectorXd &X,
                                       const NonlinearOptions &Options = {}) {
  detail::SystemFunction Value =
      [&Function](const Eigen::VectorXd &U) -> Eigen::VectorXd {
    return detail::asVector<double>(Function(U));
  };
  detail::SystemJacobian Jac = [&Function](const Eigen::VectorXd &U,
                                           Eigen::MatrixXd &J) {
    Eigen::VectorXd V;
    differentiate(Function, U, V, J);
  };
  return detail::solveNonlinearSystem(Value, Jac,
                                      isAutoDifferentiable<F>
                                          ? Differentiation::Automatic
                                          : Differentiation::FiniteDifference,
                                      X, Options);
}

} // namespace oce

#endif // OCE_GENERIC_ROOTS_H
