//===- oce/generic/Ode.h - GenericOde: ODEs on SUNDIALS ---------*- C++ -*-===//
//
// Layer 4 (thesis §7.2.2, "Interface to Ordinary Differential Equations"):
//
//   GenericOde ode(n, x0, f, tol);   // y' = f(x, y), Adams by default
//   ode.solve(x, y);                 // y at x0 in, y at x out; again to any
//                                    // later x
//
// Methods: Adams (the thesis's default; CVODE's Adams-Moulton with a
// fixed-point iteration), BDF (Gear's method: CVODE's BDF with Newton and a
// dense direct solver, for stiff problems), BDFKrylov (the same BDF whose
// Newton systems are solved matrix-free by GMRES, for large stiff systems
// where an n x n matrix is too big or too slow to factor), a fifth-order
// Runge-Kutta (ARKODE's explicit Dormand-Prince 5(4)), and Euler only when
// named.
// Automatic starts with Adams and switches to BDF when the fixed-point
// iteration shows stiffness (convergence failures forcing steps down, as
// LSODA detects it). Dense output between steps (value(x) inside the last
// step), root finding on the integrator's own interpolant (for the event
// engine), and the integrator's statistics.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_GENERIC_ODE_H
#define OCE_GENERIC_ODE_H

#include "oce/core/Error.h"
#include "oce/core/Object.h"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace oce {

enum class OdeMethod {
  Automatic,   ///< Adams, switching to BDF when the problem shows stiffness
  Adams,       ///< variable order 1-12 Adams-Moulton (non-stiff; default)
  BDF,         ///< variable order 1-5 backward differences (Gear; stiff)
  RungeKutta5, ///< explicit Dormand-Prince 5(4) with error control
  Euler,       ///< forward Euler (ARKODE table), fixed steps: only if named
  /// BDF as above, but each Newton system (I - gamma J) d = r is solved by
  /// CVODE's scaled GMRES (SPGMR, no preconditioner), with J v approximated
  /// by a difference quotient of f: no Jacobian matrix is formed or
  /// factored, each Krylov iteration costs one evaluation of f. For large
  /// stiff systems (thousands of unknowns), where dense BDF spends its time
  /// building and factoring an n x n Jacobian. Without a preconditioner
  /// GMRES may stop short of its tolerance (LinearConvergenceFailures);
  /// CVODE goes on with the reduced residual and its error test.
  BDFKrylov,
};

const char *methodName(OdeMethod M);

/// y' = f(x, y): writes f into dydx (sized n).
using OdeFunction = std::function<void(double X, const Eigen::VectorXd &Y,
                                       Eigen::VectorXd &DyDx)>;
/// Root functions g_i(x, y), written into G (sized as declared).
using OdeRootFunction =
    std::function<void(double X, const Eigen::VectorXd &Y, Eigen::VectorXd &G)>;

/// A preconditioner for BDFKrylov's Newton systems (I - gamma J) z = r,
/// J = df/dy: GMRES then solves the left-preconditioned system and needs
/// far fewer iterations when P ~ I - gamma J. CVODE calls Setup when it
/// updates its linear-solver data (at the start, when gamma has changed
/// much, every 20 steps, after a convergence failure): JacobianOk false
/// asks for J re-evaluated at (x, y); true allows the last one to be kept
/// with the new gamma. Setup returns whether it re-evaluated J. Solve
/// writes z ~ P^-1 r at the Newton iterate (x, y), for the gamma of the
/// last Setup (CVODE passes the current one, which may differ slightly). An
/// exception thrown from either comes out of solve() as it was thrown.
struct OdePreconditioner {
  std::function<bool(double X, const Eigen::Ref<const Eigen::VectorXd> &Y,
                     bool JacobianOk, double Gamma)>
      Setup;
  std::function<void(double X, const Eigen::Ref<const Eigen::VectorXd> &Y,
                     const Eigen::Ref<const Eigen::VectorXd> &R,
                     Eigen::Ref<Eigen::VectorXd> Z, double Gamma)>
      Solve;
};

struct OdeStatistics {
  long Steps = 0;
  long RhsEvaluations = 0;      ///< every f, difference quotients included
  long JacobianEvaluations = 0; ///< BDF only
  long LinearIterations = 0;    ///< BDFKrylov: GMRES iterations
  long LinearConvergenceFailures = 0; ///< BDFKrylov: GMRES did not converge
  /// BDFKrylov with a preconditioner: Setup calls that asked for J
  /// re-evaluated (CVODE's count; those allowed to keep it are not
  /// counted), and Solve calls.
  long PreconditionerEvaluations = 0;
  long PreconditionerSolves = 0;
  long ErrorTestFailures = 0;
  double LastStep = 0;
};

/// An integrator failure: the method, where (x and the step size it was
/// trying), what SUNDIALS reported, and what to try.
class OdeError : public Error {
public:
  using Error::Error;
};

class GenericOde : public OCE_Object {
public:
  /// The thesis's constructor: n equations from x0, relative and absolute
  /// tolerance tol, Adams.
  GenericOde(int N, double X0, OdeFunction F, double Tol);
  GenericOde(OdeMethod Method, int N, double X0, OdeFunction F, double Tol);
  ~GenericOde() override;
  GenericOde(const GenericOde &) = delete;
  GenericOde &operator=(const GenericOde &) = delete;

  /// Per-component absolute tolerances (relative tolerance RTol).
  void setTolerances(double RTol, const Eigen::VectorXd &ATol);
  /// The fixed step of Euler (default (x - x0) / 1000 of the first solve).
  void setEulerStep(double H) { EulerStep = H; }
  /// The highest order Adams or BDF may use (0: CVODE's, 12 and 5). BDF of
  /// order 3 to 5 is not A-stable: on undamped oscillations faster than
  /// the step (a mass-spring lattice) it can add energy, while order 1 and
  /// 2 only take it away; 2 is the choice there. Takes effect at the next
  /// (re)start.
  void setMaxOrder(int Order);
  /// The most steps one solve(), or step() called again and again towards
  /// the same XMax, may take before it fails with "too much work" (default
  /// 100000; Euler's fixed steps are never limited by solve()). Takes
  /// effect at the next (re)start.
  void setMaxSteps(long Steps);
  long maxSteps() const { return MaxSteps; }
  /// BDFKrylov: the largest Krylov subspace GMRES builds per Newton system
  /// (0: SUNDIALS' default, 5). Takes effect at the next (re)start.
  void setKrylovDimension(int MaxL);
  /// BDFKrylov: GMRES stops once the residual is below Factor times the
  /// Newton iteration's own tolerance (CVODE's eplifac; 0: its default,
  /// 0.05). A looser factor saves Krylov iterations (each an evaluation of
  /// f) where Newton converges anyway. Takes effect at the next (re)start.
  void setLinearToleranceFactor(double Factor);
  /// BDFKrylov: precondition GMRES with P (both functions set), or, with
  /// an empty P, not at all (the default). Takes effect at the next
  /// (re)start.
  void setPreconditioner(OdePreconditioner P);
  /// Root functions to locate while solving (see solve()).
  void setRootFunction(int Count, OdeRootFunction G);

  /// Integrates to X and writes y(X) into Y. On the first call Y holds
  /// y(x0); afterwards, a Y that differs from the last answer restarts the
  /// integration from it (a reset after an event). With root functions,
  /// stops early at the first root: returns true and X becomes the root.
  bool solve(double &X, Eigen::VectorXd &Y);
  /// For the thesis's form ode.solve(x, y) with x by value.
  void solveTo(double X, Eigen::VectorXd &Y) {
    double At = X;
    solve(At, Y);
  }

  /// One step of the integrator towards XMax, never past it; returns the x
  /// reached and writes y there into Y. Y as in solve() (a changed Y
  /// restarts). The last step, [lastStepStart(), x()], is then covered by
  /// value(). For the event engine, which looks for events in every step.
  double step(double XMax, Eigen::VectorXd &Y);
  /// Where the last step began.
  double lastStepStart() const { return PrevX; }
  /// Starts afresh at X from Y (a new behavior's local time 0, or a state
  /// changed by an event): the method's history is dropped, its statistics
  /// kept.
  void restart(double X, const Eigen::VectorXd &Y);

  /// y at X inside the last step (dense output, no new steps).
  Eigen::VectorXd value(double X) const;
  /// Which root functions vanished at the last stop (+1 rising, -1 falling).
  const std::vector<int> &rootsFound() const { return Roots; }

  OdeMethod method() const { return Method; }
  /// The method integrating now (Automatic: Adams, or BDF once switched).
  OdeMethod activeMethod() const { return Active; }
  /// Where Automatic switched to BDF (NaN if it has not).
  double switchedAt() const { return SwitchX; }
  double x() const { return CurrentX; }
  /// y at x(): the last answer (or the restored state).
  const Eigen::VectorXd &state() const { return LastY; }
  int size() const { return N; }
  OdeStatistics statistics() const;

  std::string typeName() const override { return "GenericOde"; }
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

  struct Impl;

private:
  void start(const Eigen::VectorXd &Y0);
  /// Checks Y and (re)starts the integrator from it when needed.
  void prepare(double X, const Eigen::VectorXd &Y, const char *Caller);
  /// Turns a failed flag into an OdeError with the method, x and step.
  [[noreturn]] void fail(int Flag, double Reached, double X) const;
  /// Automatic: steps one at a time, watching Adams for stiffness (only
  /// one successful step if OneStep).
  int stepAutomatically(double X, double &Reached, bool OneStep = false);
  void switchToBdf(double At);

  OdeMethod Method;
  OdeMethod Active;
  double SwitchX;
  OdeStatistics Earlier;                 ///< of integrators before a switch
  long WindowSteps = 0, WindowFails = 0; ///< Automatic's stiffness window
  bool PendingSwitch = false;
  int N;
  double CurrentX, PrevX;
  OdeFunction F;
  double RTol;
  Eigen::VectorXd ATol;
  double EulerStep = 0;
  int KrylovDimension = 0;
  double LinearToleranceFactor = 0;
  OdePreconditioner Preconditioner;
  int MaxOrder = 0;
  long MaxSteps = 100000;
  /// step(): the XMax of the last calls and how many steps towards it.
  double StepsTarget = 0;
  long StepsTowards = 0;
  int RootCount = 0;
  OdeRootFunction G;
  std::vector<int> Roots;
  Eigen::VectorXd LastY;
  std::unique_ptr<Impl> P;
};

} // namespace oce

#endif // OCE_GENERIC_ODE_H
