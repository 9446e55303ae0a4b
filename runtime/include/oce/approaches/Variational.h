//===- oce/approaches/Variational.h - Calculus of variations ----*- C++ -*-===//
//
// Layer 2 (thesis appendix A.5): the curve y(x) on [x0, x1] with fixed ends
// that makes
//
//   J[y] = integral of F(x, y, y') dx
//
// stationary (a minimum), optionally under integral constraints
// integral of G_k(x, y, y') dx = c_k (the isoperimetric problems: a chain's
// length). Instead of solving the Euler-Lagrange equation (A.14) the curve
// is discretised directly: y is a polyline through nodes x0 = X_0 < ... <
// X_N = x1, J is the sum over its segments of F integrated by Gauss-Legendre
// quadrature (y linear, y' the segment's slope), and the N - 1 inner values
// are the unknowns of oce::minimize (dense BFGS without constraints, L-BFGS
// beyond 1000 segments, SLSQP with constraints; gradients exact by AD). The
// discrete curve converges to the Euler-Lagrange solution as the segments
// shrink (second order for a smooth problem; grade the nodes where the solution
// is singular, as at the brachistochrone's vertical start).
//
//   oce::VariationalProblem P(0.0, 1.0, 1.0, 0.0, 100);   // y(0)=1, y(1)=0
//   P.setIntegrand([](double x, const auto &y, const auto &yp) {
//     using std::sqrt;
//     return sqrt(1.0 + yp * yp);                          // the length
//   });
//   oce::VariationalResult r = P.minimize();
//   oce::LinPath curve = r.path();                         // a layer-5 path
//
//===----------------------------------------------------------------------===//
#ifndef OCE_APPROACHES_VARIATIONAL_H
#define OCE_APPROACHES_VARIATIONAL_H

#include "oce/core/Error.h"
#include "oce/generic/Optimize.h"
#include "oce/structuring/AutoDiff.h"
#include "oce/structuring/Path.h"

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace oce {

struct VariationalResult {
  std::vector<double> X, Y; ///< the nodes and the curve's values there
  double Functional = 0.0;  ///< J of the discrete curve
  /// Each integral constraint's value on the discrete curve.
  std::vector<double> Constraints;
  OptimizationResult Optimizer; ///< what minimize() reported
  /// The curve as a path through (x, y, 0), with x as its parameter; or
  /// through Place(x, y) (a brachistochrone's depth and run placed in a
  /// vertical plane, say).
  LinPath
  path(const std::function<Vector3(double X, double Y)> &Place = {}) const;
  /// The discrete curve at any x in [x0, x1] (linear between nodes).
  double operator()(double At) const;
};

class VariationalProblem {
public:
  /// y(X0) = Y0, y(X1) = Y1, N equal segments (N >= 2).
  VariationalProblem(double X0, double Y0, double X1, double Y1, int N);
  /// On the given increasing nodes (at least three), y at the first and
  /// last fixed to Y0 and Y1.
  VariationalProblem(std::vector<double> Nodes, double Y0, double Y1);

  /// Nodes X0 + (X1 - X0) (i / N)^Power, i = 0..N: finer towards X0 for
  /// Power > 1 (for a singularity at X1, mirror the problem).
  static std::vector<double> gradedNodes(double X0, double X1, int N,
                                         double Power);

  /// F(x, y, y') to make stationary: x a double, y and y' of some scalar
  /// type T (write `const auto &`), returning a T.
  template <typename F> VariationalProblem &setIntegrand(F Function);
  /// The constraint integral of G(x, y, y') dx = Value (G written like F).
  template <typename G>
  VariationalProblem &addIntegralConstraint(G Function, double Value);
  /// The start for the inner values: y0(x) at the nodes (default the
  /// straight line between the ends).
  VariationalProblem &setInitialCurve(const std::function<double(double)> &Y0);
  /// Gauss-Legendre points per segment, 1 to 5 (default 2: exact for F
  /// cubic in x along a segment).
  VariationalProblem &setQuadraturePoints(int Points);

  const std::vector<double> &nodes() const { return Nodes; }
  int segments() const { return static_cast<int>(Nodes.size()) - 1; }

  /// J (or a constraint's integral, K >= 0) of the curve through Y (all
  /// N + 1 values, ends included).
  double functional(const std::vector<double> &Y) const;
  double constraintIntegral(int K, const std::vector<double> &Y) const;

  /// Minimises J over the discrete curve; OptimizationError (from
  /// oce::minimize) when the method does not converge. Method and Options
  /// as oce::minimize's; the defaults ask for more iterations and a tighter
  /// stop than minimize's own, as a fine discretisation needs.
  VariationalResult
  minimize(OptimizationMethod Method = OptimizationMethod::Automatic,
           OptimizationOptions Options = defaultOptions()) const;
  static OptimizationOptions defaultOptions();

private:
  /// F (or G) in the two scalar types minimize() evaluates it in.
  struct Integrand {
    std::function<double(double, const double &, const double &)> OfDouble;
    std::function<Jet(double, const Jet &, const Jet &)> OfJet;
  };
  template <typename F> static Integrand integrand(F Function) {
    static_assert(
        std::is_invocable_v<const F &, double, const Jet &, const Jet &>,
        "VariationalProblem: write F(x, y, y') for any scalar type of y and "
        "y' (a generic lambda taking 'double x, const auto &y, const auto "
        "&yp')");
    auto Shared = std::make_shared<F>(std::move(Function));
    Integrand I;
    I.OfDouble = [Shared](double X, const double &Y, const double &YP) {
      return double((*Shared)(X, Y, YP));
    };
    I.OfJet = [Shared](double X, const Jet &Y, const Jet &YP) {
      return Jet((*Shared)(X, Y, YP));
    };
    return I;
  }
  /// The integral over the polyline whose inner values are Inner.
  template <typename T>
  T integrate(const Integrand &F, const VectorX<T> &Inner) const;
  Eigen::VectorXd inner(const std::vector<double> &Y, const char *Caller) const;
  void checkReady(const char *Caller) const;

  std::vector<double> Nodes;
  double Y0, Y1;
  std::vector<double> Start; ///< inner values
  /// Gauss-Legendre on [-1, 1].
  std::vector<double> Abscissae, Weights;
  bool HasObjective = false;
  Integrand Objective;
  std::vector<std::pair<Integrand, double>> Constraints;
};

template <typename T>
T VariationalProblem::integrate(const Integrand &F,
                                const VectorX<T> &Inner) const {
  const int N = segments();
  T Sum(0.0);
  for (int I = 0; I < N; ++I) {
    const T A = I == 0 ? T(Y0) : Inner[I - 1];
    const T B = I == N - 1 ? T(Y1) : Inner[I];
    const double H = Nodes[I + 1] - Nodes[I];
    const T Slope = (B - A) / H;
    for (std::size_t K = 0; K < Abscissae.size(); ++K) {
      const double S = 0.5 * (Abscissae[K] + 1.0); // in [0, 1]
      const T Y = A + (B - A) * S;
      const double X = Nodes[I] + S * H;
      if constexpr (std::is_same_v<T, double>)
        Sum += (0.5 * H * Weights[K]) * F.OfDouble(X, Y, Slope);
      else
        Sum += (0.5 * H * Weights[K]) * F.OfJet(X, Y, Slope);
    }
  }
  return Sum;
}

template <typename F>
VariationalProblem &VariationalProblem::setIntegrand(F Function) {
  Objective = integrand(std::move(Function));
  HasObjective = true;
  return *this;
}

template <typename G>
VariationalProblem &VariationalProblem::addIntegralConstraint(G Function,
                                                              double Value) {
  if (!std::isfinite(Value))
    throw Error("VariationalProblem::addIntegralConstraint: the value is not "
                "finite");
  Constraints.emplace_back(integrand(std::move(Function)), Value);
  return *this;
}

} // namespace oce

#endif // OCE_APPROACHES_VARIATIONAL_H
