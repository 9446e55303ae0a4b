//===- oce/generic/Dae.h - GenericDae: DAEs on IDA --------------*- C++ -*-===//
//
// Layer 4 (thesis §4.1.4, §7.2.2): differential-algebraic equations in
// residual form F(t, y, y') = 0, integrated by SUNDIALS' IDA (variable order
// 1-5 BDF with Newton and a dense direct solver):
//
//   GenericDae dae(n, t0, F, tol);
//   dae.solveTo(t, y, yp);     // y(t0), y'(t0) in (need not be consistent),
//                              // y(t), y'(t) out; again to any later t
//
// Consistent initial values: IDA needs F(t0, y0, y'0) = 0. Unless told the
// values given are consistent, the first solve (and every restart from new
// values) computes them with IDACalcIC: by default from the differential
// components of y (algebraic y and all of y' computed), or from y' (all of y
// computed). Which components are algebraic is declared, or else read off
// the problem: a component on whose derivative F does not depend.
//
// The Newton iteration matrix dF/dy + cj dF/dy' is exact, by forward-mode AD
// (oce::jacobian), when the residual is written for any scalar type and
// returns its value; a residual of doubles only gets IDA's difference
// quotients. Dense output, root functions (for the event engine), the
// integrator's statistics, save and restore as GenericOde.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_GENERIC_DAE_H
#define OCE_GENERIC_DAE_H

#include "oce/core/Error.h"
#include "oce/core/Object.h"
#include "oce/structuring/AutoDiff.h"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace oce {

/// F(t, y, y'): writes the residual into R (sized n).
using DaeResidual =
    std::function<void(double T, const Eigen::VectorXd &Y,
                       const Eigen::VectorXd &Yp, Eigen::VectorXd &R)>;
/// The iteration matrix dF/dy + Cj dF/dy' at (t, y, y'), written into J.
using DaeJacobianFunction =
    std::function<void(double T, double Cj, const Eigen::VectorXd &Y,
                       const Eigen::VectorXd &Yp, Eigen::MatrixXd &J)>;
/// Root functions g_i(t, y, y'), written into G (sized as declared).
using DaeRootFunction =
    std::function<void(double T, const Eigen::VectorXd &Y,
                       const Eigen::VectorXd &Yp, Eigen::VectorXd &G)>;

/// What a component of y is.
enum class DaeVariable {
  Differential, ///< its derivative appears in F
  Algebraic,    ///< only its value appears in F
};

/// How the initial values are made consistent before integrating.
enum class DaeInitialization {
  /// The default: the differential components of y are given; the algebraic
  /// components and all of y' are computed (IDACalcIC, IDA_YA_YDP_INIT).
  GivenDifferential,
  /// y' is given; all of y is computed (IDACalcIC, IDA_Y_INIT). Needs dF/dy
  /// nonsingular.
  GivenDerivatives,
  /// y and y' are consistent as given: nothing is computed.
  Consistent,
};

/// Where the iteration matrix comes from.
enum class DaeJacobian {
  Automatic,          ///< exact (AD) for a generic residual, else IDA's DQ
  DifferenceQuotient, ///< IDA's difference quotients, even when AD could run
};

const char *initializationName(DaeInitialization I);

struct DaeStatistics {
  long Steps = 0;
  long ResidualEvaluations = 0; ///< by IDA (not those inside Jacobians)
  long JacobianEvaluations = 0;
  long ErrorTestFailures = 0;
  long NonlinearConvergenceFailures = 0;
  double LastStep = 0;
  int LastOrder = 0;
  /// Where the integrator is: IDA steps past an output time and
  /// interpolates, so value() covers [IntegratorTime - LastStep,
  /// IntegratorTime].
  double IntegratorTime = 0;
};

/// An integrator failure: where, the step, what IDA said and what to try.
class DaeError : public Error {
public:
  using Error::Error;
};

namespace detail {

/// F(t, y, y') returning its residual, callable with doubles.
template <typename F, typename = void>
struct ReturnsDaeResidual : std::false_type {};
template <typename F>
struct ReturnsDaeResidual<
    F,
    std::enable_if_t<std::is_invocable_v<
        const F &, double, const Eigen::VectorXd &, const Eigen::VectorXd &>>> {
  static constexpr bool value = std::is_convertible_v<
      std::invoke_result_t<const F &, double, const Eigen::VectorXd &,
                           const Eigen::VectorXd &>,
      Eigen::VectorXd>;
};

/// ... and also with Jets, returning Jets: differentiable exactly.
template <typename F, typename = void>
struct IsGenericDaeResidual : std::false_type {};
template <typename F>
struct IsGenericDaeResidual<
    F, std::enable_if_t<std::is_invocable_v<
           const F &, double, const VectorX<Jet> &, const VectorX<Jet> &>>> {
  static constexpr bool value =
      CarriesJets<std::invoke_result_t<const F &, double, const VectorX<Jet> &,
                                       const VectorX<Jet> &>>::value;
};

} // namespace detail

class GenericDae : public OCE_Object {
public:
  /// n equations F(t, y, y') = 0 from t0, relative and absolute tolerance
  /// tol; F writes its residual (IDA's difference-quotient Jacobian).
  GenericDae(int N, double T0, DaeResidual F, double Tol);
  /// F returns its residual: R = F(t, y, yp). Written for any scalar type
  /// (y and yp Eigen vectors of T, returning a vector of T), the iteration
  /// matrix is exact by AD; written for doubles only, IDA's difference
  /// quotients.
  template <typename F,
            typename = std::enable_if_t<detail::ReturnsDaeResidual<F>::value>>
  GenericDae(int N, double T0, F Residual, double Tol)
      : GenericDae(N, T0, asResidual(Residual), Tol,
                   automaticJacobian(Residual)) {}
  ~GenericDae() override;
  GenericDae(const GenericDae &) = delete;
  GenericDae &operator=(const GenericDae &) = delete;

  /// Per-component absolute tolerances (relative tolerance RTol).
  void setTolerances(double RTol, const Eigen::VectorXd &ATol);
  /// The most steps one solve() may take before it fails with "too much
  /// work" (default 100000). Takes effect at the next (re)start.
  void setMaxSteps(long Steps);
  long maxSteps() const { return MaxSteps; }
  /// Declares each component differential or algebraic (default: read off
  /// F at the start, see variableTypes()).
  void setVariableTypes(const std::vector<DaeVariable> &Types);
  /// Declares these components algebraic and the others differential.
  void setAlgebraic(const std::vector<int> &Indices);
  /// How the initial values (and those of a restart) are made consistent.
  void setInitialization(DaeInitialization Mode);
  /// Names the source of the iteration matrix (default Automatic).
  void setJacobian(DaeJacobian Choice);
  /// Root functions to locate while solving (see solve()).
  void setRootFunction(int Count, DaeRootFunction G);

  /// Makes Y and Yp consistent at t0 (or, after a solve, at t()) as the
  /// initialization mode says, now, and writes the consistent values back;
  /// TNext (default t + 1) is where the first answer will be wanted: IDA
  /// takes its time scale from it. solve() calls this itself when needed.
  void makeConsistent(Eigen::VectorXd &Y, Eigen::VectorXd &Yp,
                      double TNext = std::numeric_limits<double>::quiet_NaN());

  /// Integrates to T and writes y(T), y'(T). On the first call Y and Yp
  /// hold the initial values; afterwards values that differ from the last
  /// answer restart the integration from them (a reset after an event),
  /// made consistent again unless the mode is Consistent. With root
  /// functions, stops early at the first root: returns true and T becomes
  /// the root.
  bool solve(double &T, Eigen::VectorXd &Y, Eigen::VectorXd &Yp);
  void solveTo(double T, Eigen::VectorXd &Y, Eigen::VectorXd &Yp) {
    double At = T;
    solve(At, Y, Yp);
  }

  /// y at T inside the last step (dense output, no new steps).
  Eigen::VectorXd value(double T) const;
  /// y' at T inside the last step.
  Eigen::VectorXd derivative(double T) const;
  /// Which root functions vanished at the last stop (+1 rising, -1 falling).
  const std::vector<int> &rootsFound() const { return Roots; }

  double t() const { return CurrentT; }
  /// y and y' at t(): the last answer (or the restored state).
  const Eigen::VectorXd &state() const { return LastY; }
  const Eigen::VectorXd &stateDerivative() const { return LastYp; }
  int size() const { return N; }
  /// The declared types, or those read off F once the start has run (empty
  /// before).
  const std::vector<DaeVariable> &variableTypes() const { return Types; }
  DaeInitialization initialization() const { return Init; }
  /// How the iteration matrix is obtained: Automatic (exact, AD) or
  /// FiniteDifference (IDA's difference quotients).
  Differentiation jacobianMethod() const;
  DaeStatistics statistics() const;

  std::string typeName() const override { return "GenericDae"; }
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

  struct Impl;

private:
  GenericDae(int N, double T0, DaeResidual F, double Tol,
             DaeJacobianFunction Jac);

  template <typename F> static DaeResidual asResidual(F Residual) {
    return [Residual](double T, const Eigen::VectorXd &Y,
                      const Eigen::VectorXd &Yp,
                      Eigen::VectorXd &R) { R = Residual(T, Y, Yp); };
  }
  /// dF/dy + cj dF/dy' as the derivative of u -> F(t, u, yp + cj (u - y))
  /// at u = y: one AD sweep over n inputs.
  template <typename F> static DaeJacobianFunction automaticJacobian(F Fn) {
    if constexpr (detail::IsGenericDaeResidual<F>::value) {
      return [Fn](double T, double Cj, const Eigen::VectorXd &Y,
                  const Eigen::VectorXd &Yp, Eigen::MatrixXd &J) {
        auto Shifted = [&](const auto &U) {
          using S = typename std::decay_t<decltype(U)>::Scalar;
          VectorX<S> Ys = U;
          VectorX<S> Yps =
              Yp.template cast<S>() + Cj * (U - Y.template cast<S>());
          return VectorX<S>(Fn(T, Ys, Yps));
        };
        Eigen::VectorXd Value;
        jacobian(Shifted, Y, Value, J);
      };
    } else {
      (void)Fn;
      return nullptr;
    }
  }

  void start(const Eigen::VectorXd &Y0, const Eigen::VectorXd &Yp0);
  void detectVariableTypes(const Eigen::VectorXd &Y, const Eigen::VectorXd &Yp);
  void calculateInitialValues(double TNext);

  int N;
  double CurrentT;
  DaeResidual F;
  DaeJacobianFunction Jac;
  double RTol;
  long MaxSteps = 100000;
  Eigen::VectorXd ATol;
  std::vector<DaeVariable> Types;
  bool TypesDeclared = false;
  DaeInitialization Init = DaeInitialization::GivenDifferential;
  DaeJacobian JacobianChoice = DaeJacobian::Automatic;
  bool Consistent = false; ///< LastY, LastYp satisfy F = 0
  int RootCount = 0;
  DaeRootFunction G;
  std::vector<int> Roots;
  Eigen::VectorXd LastY, LastYp;
  std::unique_ptr<Impl> P;
};

} // namespace oce

#endif // OCE_GENERIC_DAE_H
