//===- Variational.cpp - A discretised curve minimising a functional ------===//

#include "oce/approaches/Variational.h"

#include <boost/math/quadrature/gauss.hpp>

#include <algorithm>
#include <cmath>

namespace oce {

namespace {

/// Boost's Gauss-Legendre rule of P points, unfolded: Boost stores the
/// non-negative abscissae only.
template <unsigned P>
void gaussRule(std::vector<double> &Abscissae, std::vector<double> &Weights) {
  using Rule = boost::math::quadrature::gauss<double, P>;
  Abscissae.clear();
  Weights.clear();
  for (std::size_t I = 0; I < Rule::abscissa().size(); ++I) {
    const double A = Rule::abscissa()[I], W = Rule::weights()[I];
    Abscissae.push_back(A);
    Weights.push_back(W);
    if (A != 0.0) {
      Abscissae.push_back(-A);
      Weights.push_back(W);
    }
  }
}

} // namespace

VariationalProblem::VariationalProblem(double X0, double Y0, double X1,
                                       double Y1, int N)
    : VariationalProblem(gradedNodes(X0, X1, N, 1.0), Y0, Y1) {}

VariationalProblem::VariationalProblem(std::vector<double> Given, double Y0,
                                       double Y1)
    : Nodes(std::move(Given)), Y0(Y0), Y1(Y1) {
  if (Nodes.size() < 3)
    throw Error("VariationalProblem: at least two segments (three nodes), "
                "not " +
                std::to_string(Nodes.size()) + " nodes");
  for (std::size_t I = 0; I < Nodes.size(); ++I) {
    if (!std::isfinite(Nodes[I]))
      throw Error("VariationalProblem: node " + std::to_string(I) +
                  " is not finite");
    if (I > 0 && !(Nodes[I] > Nodes[I - 1]))
      throw Error("VariationalProblem: the nodes must increase; node " +
                  std::to_string(I) + " (" + std::to_string(Nodes[I]) +
                  ") is not after node " + std::to_string(I - 1) + " (" +
                  std::to_string(Nodes[I - 1]) + ")");
  }
  if (!std::isfinite(Y0) || !std::isfinite(Y1))
    throw Error("VariationalProblem: the end values must be finite");
  setInitialCurve({});
  setQuadraturePoints(2);
}

std::vector<double> VariationalProblem::gradedNodes(double X0, double X1, int N,
                                                    double Power) {
  if (N < 2)
    throw Error("VariationalProblem: at least two segments, not " +
                std::to_string(N));
  if (!std::isfinite(X0) || !std::isfinite(X1) || !(X1 > X0))
    throw Error("VariationalProblem: the interval [" + std::to_string(X0) +
                ", " + std::to_string(X1) + "] must be finite and x1 > x0");
  if (!(Power >= 1.0) || !std::isfinite(Power))
    throw Error("VariationalProblem::gradedNodes: the power must be >= 1");
  std::vector<double> X(N + 1);
  for (int I = 0; I <= N; ++I)
    X[I] = X0 + (X1 - X0) * std::pow(double(I) / N, Power);
  X[N] = X1;
  return X;
}

VariationalProblem &
VariationalProblem::setInitialCurve(const std::function<double(double)> &F) {
  const int N = segments();
  Start.assign(N - 1, 0.0);
  const double X0 = Nodes.front(), X1 = Nodes.back();
  for (int I = 1; I < N; ++I) {
    const double X = Nodes[I];
    Start[I - 1] = F ? F(X) : Y0 + (Y1 - Y0) * (X - X0) / (X1 - X0);
    if (!std::isfinite(Start[I - 1]))
      throw Error("VariationalProblem::setInitialCurve: the start is not "
                  "finite at x = " +
                  std::to_string(X));
  }
  return *this;
}

VariationalProblem &VariationalProblem::setQuadraturePoints(int Points) {
  switch (Points) {
  case 1:
    gaussRule<1>(Abscissae, Weights);
    break;
  case 2:
    gaussRule<2>(Abscissae, Weights);
    break;
  case 3:
    gaussRule<3>(Abscissae, Weights);
    break;
  case 4:
    gaussRule<4>(Abscissae, Weights);
    break;
  case 5:
    gaussRule<5>(Abscissae, Weights);
    break;
  default:
    throw Error("VariationalProblem::setQuadraturePoints: 1 to 5 points per "
                "segment, not " +
                std::to_string(Points));
  }
  return *this;
}

Eigen::VectorXd VariationalProblem::inner(const std::vector<double> &Y,
                                          const char *Caller) const {
  if (Y.size() != Nodes.size())
    throw Error(std::string("VariationalProblem::") + Caller + ": " +
                std::to_string(Nodes.size()) +
                " values needed (one per node), not " +
                std::to_string(Y.size()));
  return Eigen::Map<const Eigen::VectorXd>(Y.data() + 1, segments() - 1);
}

void VariationalProblem::checkReady(const char *Caller) const {
  if (!HasObjective)
    throw Error(std::string("VariationalProblem::") + Caller +
                ": no integrand F(x, y, y') was set");
}

double VariationalProblem::functional(const std::vector<double> &Y) const {
  checkReady("functional");
  return integrate<double>(Objective, inner(Y, "functional"));
}

double
VariationalProblem::constraintIntegral(int K,
                                       const std::vector<double> &Y) const {
  if (K < 0 || K >= static_cast<int>(Constraints.size()))
    throw Error("VariationalProblem::constraintIntegral: no constraint " +
                std::to_string(K) + " (there are " +
                std::to_string(Constraints.size()) + ")");
  return integrate<double>(Constraints[K].first,
                           inner(Y, "constraintIntegral"));
}

OptimizationOptions VariationalProblem::defaultOptions() {
  OptimizationOptions O;
  O.MaxIterations = 50000;
  O.MaxEvaluations = 200000;
  // Stop on the step alone: a small relative change of J comes long
  // before the curve has converged when J is dominated by a large constant.
  O.FunctionTolerance = 0.0;
  O.ParameterTolerance = 1e-12;
  O.GradientTolerance = 1e-12;
  // SLSQP's quasi-Newton model of a fine discretisation (condition ~ N^2)
  // leaves a first-order residual near 1e-3 of |grad J| where the curve
  // has long converged (the catenary at N = 40 and 80: docs/methods.md).
  O.StationarityTolerance = 1e-2;
  return O;
}

VariationalResult
VariationalProblem::minimize(OptimizationMethod Method,
                             OptimizationOptions Options) const {
  checkReady("minimize");
  // The functions hold a copy of the problem: minimize() may outlive
  // nothing, but the result's path and values must not depend on *this.
  auto Self = std::make_shared<const VariationalProblem>(*this);
  OptimizationProblem P(segments() - 1);
  P.setObjective([Self](const auto &X) {
    using T = typename std::decay_t<decltype(X)>::Scalar;
    return Self->integrate<T>(Self->Objective, X);
  });
  for (std::size_t K = 0; K < Constraints.size(); ++K)
    P.addEqualityConstraint([Self, K](const auto &X) {
      using T = typename std::decay_t<decltype(X)>::Scalar;
      return Self->integrate<T>(Self->Constraints[K].first, X) -
             Self->Constraints[K].second;
    });
  Eigen::VectorXd X = Eigen::Map<const Eigen::VectorXd>(
      Start.data(), static_cast<Eigen::Index>(Start.size()));
  // Unconstrained, dense BFGS: the discrete functional's Hessian has a
  // condition number ~ N^2, which costs L-BFGS ~20x the iterations (17000
  // against 1000 on the brachistochrone at N = 100); BFGS's n x n matrix is
  // cheap below ~1000 unknowns.
  if (Method == OptimizationMethod::Automatic && Constraints.empty())
    Method = segments() <= 1000 ? OptimizationMethod::BFGS
                                : OptimizationMethod::LBFGS;
  VariationalResult R;
  R.Optimizer = oce::minimize(P, X, Method, Options);
  R.X = Nodes;
  R.Y.resize(Nodes.size());
  R.Y.front() = Y0;
  R.Y.back() = Y1;
  for (Eigen::Index I = 0; I < X.size(); ++I)
    R.Y[I + 1] = X[I];
  R.Functional = functional(R.Y);
  for (std::size_t K = 0; K < Constraints.size(); ++K)
    R.Constraints.push_back(constraintIntegral(static_cast<int>(K), R.Y));
  return R;
}

LinPath VariationalResult::path(
    const std::function<Vector3(double, double)> &Place) const {
  std::vector<Vector3> Points;
  for (std::size_t I = 0; I < X.size(); ++I)
    Points.push_back(Place ? Place(X[I], Y[I]) : Vector3(X[I], Y[I], 0.0));
  return LinPath(Points, X);
}

double VariationalResult::operator()(double At) const {
  if (X.empty() || !(At >= X.front()) || !(At <= X.back()))
    throw Error("VariationalResult: x = " + std::to_string(At) +
                " is outside the curve's interval");
  const auto It = std::upper_bound(X.begin(), X.end(), At);
  const std::size_t I = std::min<std::size_t>(
      std::max<std::ptrdiff_t>(It - X.begin(), 1) - 1, X.size() - 2);
  const double S = (At - X[I]) / (X[I + 1] - X[I]);
  return Y[I] + S * (Y[I + 1] - Y[I]);
}

} // namespace oce
