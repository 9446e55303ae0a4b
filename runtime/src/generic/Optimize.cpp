//===- Optimize.cpp - minimize over Ceres and NLopt -----------------------===//
//
// The problem is lowered once (Lowered): an objective with its gradient and
// every general constraint stacked as Lower <= c(x) <= Upper, linear rows
// first. Ceres methods see the objective (or the residuals) only; NLopt
// methods see the objective and the stacked rows, rewritten in NLopt's form
// g(x) <= 0 and h(x) = 0. Whatever a library reports, the answer is checked
// here: finite, feasible to ConstraintTolerance and first-order optimal to
// StationarityTolerance; otherwise OptimizationError.
//
//===----------------------------------------------------------------------===//

#include "oce/generic/Optimize.h"

#include <ceres/ceres.h>
#include <nlopt.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>

namespace oce {

using Eigen::MatrixXd;
using Eigen::VectorXd;

const char *methodName(OptimizationMethod M) {
  switch (M) {
  case OptimizationMethod::Automatic:
    return "Automatic";
  case OptimizationMethod::LevenbergMarquardt:
    return "LevenbergMarquardt";
  case OptimizationMethod::Dogleg:
    return "Dogleg";
  case OptimizationMethod::LBFGS:
    return "LBFGS";
  case OptimizationMethod::BFGS:
    return "BFGS";
  case OptimizationMethod::NonlinearCG:
    return "NonlinearCG";
  case OptimizationMethod::SLSQP:
    return "SLSQP";
  case OptimizationMethod::AugmentedLagrangian:
    return "AugmentedLagrangian";
  case OptimizationMethod::COBYLA:
    return "COBYLA";
  }
  return "unknown";
}

const char *kindName(ConstraintKind K) {
  switch (K) {
  case ConstraintKind::None:
    return "no constraints";
  case ConstraintKind::Bounds:
    return "bounds";
  case ConstraintKind::Linear:
    return "linear constraints";
  case ConstraintKind::Nonlinear:
    return "nonlinear constraints";
  }
  return "unknown";
}

namespace {

std::string str(double V) {
  std::ostringstream S;
  S.precision(10);
  S << V;
  return S.str();
}

std::string str(Eigen::Index V) { return std::to_string(V); }

} // namespace

//===- The problem --------------------------------------------------------===//

OptimizationProblem::OptimizationProblem(int N) : N(N) {
  if (N < 1)
    throw Error("OptimizationProblem: needs at least one variable, not " +
                std::to_string(N));
  Lower = VectorXd::Constant(N, -kInfinity);
  Upper = VectorXd::Constant(N, kInfinity);
  A.resize(0, N);
}

void OptimizationProblem::checkRanges(const char *Where, const VectorXd &Lower,
                                      const VectorXd &Upper) const {
  if (Lower.size() != Upper.size())
    throw Error(std::string("OptimizationProblem::") + Where + ": " +
                str(Lower.size()) + " lower bounds but " + str(Upper.size()) +
                " upper bounds");
  for (Eigen::Index I = 0; I < Lower.size(); ++I) {
    if (std::isnan(Lower[I]) || std::isnan(Upper[I]))
      throw Error(std::string("OptimizationProblem::") + Where + ": bound " +
                  str(I) + " is NaN");
    if (Lower[I] > Upper[I])
      throw Error(std::string("OptimizationProblem::") + Where +
                  ": no point satisfies row " + str(I) + ", its lower bound " +
                  str(Lower[I]) + " is above its upper bound " + str(Upper[I]));
    if (Lower[I] == kInfinity || Upper[I] == -kInfinity)
      throw Error(std::string("OptimizationProblem::") + Where + ": row " +
                  str(I) + " asks for an infinite value");
  }
}

OptimizationProblem &OptimizationProblem::setBounds(const VectorXd &Lo,
                                                    const VectorXd &Hi) {
  if (Lo.size() != N || Hi.size() != N)
    throw Error("OptimizationProblem::setBounds: the problem has " +
                std::to_string(N) + " variables, the bounds have " +
                str(Lo.size()) + " (lower) and " + str(Hi.size()) + " (upper)");
  checkRanges("setBounds", Lo, Hi);
  Lower = Lo;
  Upper = Hi;
  return *this;
}

OptimizationProblem &
OptimizationProblem::addLinearConstraints(const MatrixXd &M, const VectorXd &Lo,
                                          const VectorXd &Hi) {
  if (M.cols() != N)
    throw Error("OptimizationProblem::addLinearConstraints: A is " +
                str(M.rows()) + "x" + str(M.cols()) + " but the problem has " +
                std::to_string(N) + " variables");
  if (Lo.size() != M.rows() || Hi.size() != M.rows())
    throw Error("OptimizationProblem::addLinearConstraints: A has " +
                str(M.rows()) + " rows, the bounds " + str(Lo.size()) +
                " (lower) and " + str(Hi.size()) + " (upper)");
  if (!M.allFinite())
    throw Error("OptimizationProblem::addLinearConstraints: A holds NaN or "
                "Inf");
  checkRanges("addLinearConstraints", Lo, Hi);
  const Eigen::Index Old = A.rows();
  A.conservativeResize(Old + M.rows(), N);
  A.bottomRows(M.rows()) = M;
  ALower.conservativeResize(Old + M.rows());
  ALower.tail(M.rows()) = Lo;
  AUpper.conservativeResize(Old + M.rows());
  AUpper.tail(M.rows()) = Hi;
  return *this;
}

ConstraintKind OptimizationProblem::constraintKind() const {
  if (!Nonlinear.empty())
    return ConstraintKind::Nonlinear;
  if (A.rows() > 0)
    return ConstraintKind::Linear;
  if (Lower.array().isFinite().any() || Upper.array().isFinite().any())
    return ConstraintKind::Bounds;
  return ConstraintKind::None;
}

std::string OptimizationProblem::describe() const {
  std::string S = LeastSquares ? "least squares" : "scalar objective";
  ConstraintKind K = constraintKind();
  if (K == ConstraintKind::None)
    return S + ", unconstrained";
  return S + " with " + kindName(K);
}

Differentiation OptimizationProblem::derivatives() const {
  bool Finite = Objective.Evaluate &&
                Objective.Derivatives == Differentiation::FiniteDifference;
  for (const detail::NonlinearConstraint &C : Nonlinear)
    Finite = Finite || C.C.Derivatives == Differentiation::FiniteDifference;
  return Finite ? Differentiation::FiniteDifference
                : Differentiation::Automatic;
}

OptimizationMethod automaticMethod(const OptimizationProblem &P) {
  ConstraintKind K = P.constraintKind();
  if (P.isLeastSquares() &&
      (K == ConstraintKind::None || K == ConstraintKind::Bounds))
    return OptimizationMethod::LevenbergMarquardt;
  if (!P.isLeastSquares() && K == ConstraintKind::None)
    return OptimizationMethod::LBFGS;
  return OptimizationMethod::SLSQP;
}

//===- The lowered problem ------------------------------------------------===//

namespace {

bool isCeres(OptimizationMethod M) {
  return M == OptimizationMethod::LevenbergMarquardt ||
         M == OptimizationMethod::Dogleg || M == OptimizationMethod::LBFGS ||
         M == OptimizationMethod::BFGS || M == OptimizationMethod::NonlinearCG;
}

/// The problem as the methods see it, with counters and the first exception
/// a user function threw inside a library (rethrown once the library
/// returns).
class Lowered {
public:
  Lowered(const OptimizationProblem &P, const VectorXd &X0);

  const OptimizationProblem &P;
  const int N;
  Eigen::Index ResidualCount = 0; ///< least squares only
  VectorXd CLower, CUpper;        ///< of the stacked constraint rows
  long FunctionEvaluations = 0, GradientEvaluations = 0;
  std::exception_ptr Failure;
  /// |grad F|, largest component, at the start: the scale of stationarity.
  double StartGradient = 0.0;

  Eigen::Index rows() const { return CLower.size(); }

  /// r(x) and, if J, its Jacobian (least squares); counted.
  void residuals(const VectorXd &X, VectorXd &R, MatrixXd *J) {
    P.objective().Evaluate(X, R, J);
    ++FunctionEvaluations;
    if (J)
      ++GradientEvaluations;
    if (R.size() != ResidualCount)
      throw Error("minimize: the residual function returned " + str(R.size()) +
                  " values, at the start " + str(ResidualCount));
  }

  /// F(x) and, if Grad, its gradient; counted.
  double objective(const VectorXd &X, VectorXd *Grad) {
    VectorXd V;
    MatrixXd J;
    P.objective().Evaluate(X, V, Grad ? &J : nullptr);
    ++FunctionEvaluations;
    if (Grad)
      ++GradientEvaluations;
    if (P.isLeastSquares()) {
      if (V.size() != ResidualCount)
        throw Error("minimize: the residual function returned " +
                    str(V.size()) + " values, at the start " +
                    str(ResidualCount));
      if (Grad)
        *Grad = J.transpose() * V;
      return 0.5 * V.squaredNorm();
    }
    if (V.size() != 1)
      throw Error("minimize: the objective returned " + str(V.size()) +
                  " values, not one (for residuals use setResiduals)");
    if (Grad)
      *Grad = J.row(0).transpose();
    return V[0];
  }

  /// F(x) without counting (for the checks of an answer).
  double objectiveValue(const VectorXd &X) {
    long F = FunctionEvaluations, G = GradientEvaluations;
    double V = objective(X, nullptr);
    FunctionEvaluations = F;
    GradientEvaluations = G;
    return V;
  }

  /// The stacked constraint rows at X, and their Jacobian if J; the last
  /// point is cached (NLopt asks for inequalities and equalities apart).
  void constraints(const VectorXd &X, VectorXd &C, MatrixXd *J);

  /// The largest violation of a bound or a constraint row at X.
  double violation(const VectorXd &X);

  /// The first-order (KKT) residual at X: what of grad F the gradients of
  /// the constraints active within Active (relative) do not explain by
  /// multipliers of the right sign, relative to the larger |grad F| at X
  /// and at the start.
  double stationarity(const VectorXd &X, double ActiveTolerance);

private:
  VectorXd CachedX, CachedC;
  MatrixXd CachedJ;
  bool CachedHasJ = false;
};

Lowered::Lowered(const OptimizationProblem &P, const VectorXd &X0)
    : P(P), N(P.size()) {
  VectorXd V;
  P.objective().Evaluate(X0, V, nullptr);
  if (P.isLeastSquares()) {
    ResidualCount = V.size();
    if (ResidualCount == 0)
      throw Error("minimize: the residual function returned no values");
  } else if (V.size() != 1) {
    throw Error("minimize: the objective returned " + str(V.size()) +
                " values, not one (for residuals use setResiduals)");
  }
  if (!V.allFinite())
    throw Error(std::string("minimize: the ") +
                (P.isLeastSquares() ? "residuals are" : "objective is") +
                " not finite at the start");

  const Eigen::Index L = P.linearMatrix().rows();
  std::vector<std::pair<VectorXd, VectorXd>> Ranges;
  Eigen::Index Rows = L;
  for (std::size_t I = 0; I < P.nonlinear().size(); ++I) {
    const detail::NonlinearConstraint &C = P.nonlinear()[I];
    C.C.Evaluate(X0, V, nullptr);
    if (!V.allFinite())
      throw Error("minimize: nonlinear constraint " + std::to_string(I) +
                  " is not finite at the start");
    switch (C.Kind) {
    case detail::NonlinearConstraint::Ranged:
      if (V.size() != C.Lower.size())
        throw Error("minimize: nonlinear constraint " + std::to_string(I) +
                    " returns " + str(V.size()) + " values but has " +
                    str(C.Lower.size()) + " bounds");
      Ranges.emplace_back(C.Lower, C.Upper);
      break;
    case detail::NonlinearConstraint::Equality:
      Ranges.emplace_back(VectorXd::Zero(V.size()), VectorXd::Zero(V.size()));
      break;
    case detail::NonlinearConstraint::Inequality:
      Ranges.emplace_back(VectorXd::Zero(V.size()),
                          VectorXd::Constant(V.size(), kInfinity));
      break;
    }
    Rows += V.size();
  }
  CLower.resize(Rows);
  CUpper.resize(Rows);
  CLower.head(L) = P.linearLower();
  CUpper.head(L) = P.linearUpper();
  Eigen::Index At = L;
  for (const auto &[Lo, Hi] : Ranges) {
    CLower.segment(At, Lo.size()) = Lo;
    CUpper.segment(At, Hi.size()) = Hi;
    At += Lo.size();
  }
}

void Lowered::constraints(const VectorXd &X, VectorXd &C, MatrixXd *J) {
  if (CachedX.size() == X.size() && CachedX == X && (CachedHasJ || !J)) {
    C = CachedC;
    if (J)
      *J = CachedJ;
    return;
  }
  const Eigen::Index L = P.linearMatrix().rows();
  C.resize(rows());
  C.head(L) = P.linearMatrix() * X;
  if (J) {
    J->resize(rows(), N);
    J->topRows(L) = P.linearMatrix();
  }
  Eigen::Index At = L;
  VectorXd V;
  MatrixXd JC;
  for (std::size_t I = 0; I < P.nonlinear().size(); ++I) {
    P.nonlinear()[I].C.Evaluate(X, V, J ? &JC : nullptr);
    if (At + V.size() > rows())
      throw Error("minimize: nonlinear constraint " + std::to_string(I) +
                  " returned more values than at the start");
    C.segment(At, V.size()) = V;
    if (J)
      J->middleRows(At, V.size()) = JC;
    At += V.size();
  }
  if (At != rows())
    throw Error("minimize: the nonlinear constraints returned " + str(At - L) +
                " values, at the start " + str(rows() - L));
  CachedX = X;
  CachedC = C;
  CachedHasJ = J != nullptr;
  if (J)
    CachedJ = *J;
}

double Lowered::violation(const VectorXd &X) {
  double V = 0.0;
  for (int I = 0; I < N; ++I)
    V = std::max({V, P.lowerBounds()[I] - X[I], X[I] - P.upperBounds()[I]});
  if (rows() > 0) {
    VectorXd C;
    constraints(X, C, nullptr);
    for (Eigen::Index I = 0; I < rows(); ++I)
      V = std::max({V, CLower[I] - C[I], C[I] - CUpper[I]});
  }
  return std::isnan(V) ? kInfinity : V;
}

double Lowered::stationarity(const VectorXd &X, double Active) {
  VectorXd G;
  {
    long F = FunctionEvaluations, GE = GradientEvaluations;
    objective(X, &G);
    FunctionEvaluations = F;
    GradientEvaluations = GE;
  }
  // Columns: gradients of the active constraints; Sign +1 for a lower bound
  // (multiplier >= 0), -1 for an upper one (<= 0), 0 for an equality.
  std::vector<VectorXd> Columns;
  std::vector<int> Sign;
  auto add = [&](const VectorXd &Gradient, double Value, double Lo, double Hi) {
    if (Lo == Hi) {
      Columns.push_back(Gradient);
      Sign.push_back(0);
    } else if (std::isfinite(Lo) &&
               std::abs(Value - Lo) <= Active * std::max(1.0, std::abs(Lo))) {
      Columns.push_back(Gradient);
      Sign.push_back(1);
    } else if (std::isfinite(Hi) &&
               std::abs(Value - Hi) <= Active * std::max(1.0, std::abs(Hi))) {
      Columns.push_back(Gradient);
      Sign.push_back(-1);
    }
  };
  for (int I = 0; I < N; ++I)
    add(VectorXd::Unit(N, I), X[I], P.lowerBounds()[I], P.upperBounds()[I]);
  if (rows() > 0) {
    VectorXd C;
    MatrixXd J;
    constraints(X, C, &J);
    for (Eigen::Index I = 0; I < rows(); ++I)
      add(J.row(I).transpose(), C[I], CLower[I], CUpper[I]);
  }
  const double Scale = std::max(G.lpNorm<Eigen::Infinity>(), StartGradient);
  if (!(Scale > 0))
    return std::isnan(Scale) ? kInfinity : 0.0; // grad F = 0 at X
  if (Columns.empty())
    return G.lpNorm<Eigen::Infinity>() / Scale;
  MatrixXd M(N, static_cast<Eigen::Index>(Columns.size()));
  for (std::size_t K = 0; K < Columns.size(); ++K)
    M.col(static_cast<Eigen::Index>(K)) = Columns[K];
  VectorXd Lambda = M.completeOrthogonalDecomposition().solve(G);
  // A multiplier of the wrong sign counts with the part of grad F it
  // explains: a minimum there would move off the constraint.
  double Residual = (G - M * Lambda).lpNorm<Eigen::Infinity>();
  for (std::size_t K = 0; K < Sign.size(); ++K) {
    const double L = Lambda[static_cast<Eigen::Index>(K)];
    if (Sign[K] * L < 0)
      Residual = std::max(Residual,
                          std::abs(L) * Columns[K].lpNorm<Eigen::Infinity>());
  }
  return Residual / Scale;
}

/// What a run of a library produced, before the checks.
struct Outcome {
  bool Converged = false;
  bool LimitReached = false; ///< MaxIterations or MaxEvaluations
  bool RoundoffStop = false; ///< NLopt: Converged means "if it checks out"
  std::string Status;        ///< the library's reason, in words
  int Iterations = -1;
};

[[noreturn]] void notConverged(Lowered &L, OptimizationMethod M,
                               const VectorXd &Last, const std::string &Why,
                               const std::string &Advice) {
  double F = std::numeric_limits<double>::quiet_NaN();
  double V = std::numeric_limits<double>::quiet_NaN();
  if (Last.allFinite()) {
    try {
      F = L.objectiveValue(Last);
      V = L.violation(Last);
    } catch (const std::exception &) {
      // The message below still says what happened.
    }
  }
  std::string S = std::string("minimize (") + methodName(M) + ", " +
                  L.P.describe() + "): " + Why + "; last iterate: objective " +
                  str(F);
  if (L.P.constraintKind() != ConstraintKind::None)
    S += ", constraint violation " + str(V);
  if (!Advice.empty())
    S += "; " + Advice;
  throw OptimizationError(S, M, Last, F, V);
}

//===- Ceres --------------------------------------------------------------===//

/// Aborts a Ceres solve once a user function has thrown.
class AbortOnFailure : public ceres::IterationCallback {
public:
  explicit AbortOnFailure(const Lowered &L) : L(L) {}
  ceres::CallbackReturnType
  operator()(const ceres::IterationSummary &) override {
    return L.Failure ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

private:
  const Lowered &L;
};

class ResidualCost : public ceres::CostFunction {
public:
  explicit ResidualCost(Lowered &L) : L(L) {
    set_num_residuals(static_cast<int>(L.ResidualCount));
    mutable_parameter_block_sizes()->push_back(L.N);
  }
  bool Evaluate(double const *const *Parameters, double *Residuals,
                double **Jacobians) const override {
    if (L.Failure)
      return false;
    try {
      VectorXd X = Eigen::Map<const VectorXd>(Parameters[0], L.N), R;
      MatrixXd J;
      bool WantJ = Jacobians && Jacobians[0];
      L.residuals(X, R, WantJ ? &J : nullptr);
      Eigen::Map<VectorXd>(Residuals, R.size()) = R;
      if (WantJ)
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                 Eigen::RowMajor>>(Jacobians[0], R.size(),
                                                   L.N) = J;
      return R.allFinite() && (!WantJ || J.allFinite());
    } catch (...) {
      L.Failure = std::current_exception();
      return false;
    }
  }

private:
  Lowered &L;
};

class ObjectiveFunction : public ceres::FirstOrderFunction {
public:
  explicit ObjectiveFunction(Lowered &L) : L(L) {}
  bool Evaluate(const double *Parameters, double *Cost,
                double *Gradient) const override {
    if (L.Failure)
      return false;
    try {
      VectorXd X = Eigen::Map<const VectorXd>(Parameters, L.N), G;
      *Cost = L.objective(X, Gradient ? &G : nullptr);
      if (Gradient)
        Eigen::Map<VectorXd>(Gradient, L.N) = G;
      return std::isfinite(*Cost) && (!Gradient || G.allFinite());
    } catch (...) {
      L.Failure = std::current_exception();
      return false;
    }
  }
  int NumParameters() const override { return L.N; }

private:
  Lowered &L;
};

/// Ceres's message without its closing full stop.
std::string ceresMessage(std::string M) {
  while (!M.empty() && (M.back() == '.' || M.back() == ' '))
    M.pop_back();
  return M;
}

std::string ceresReason(ceres::TerminationType T, const std::string &Message,
                        const OptimizationOptions &O, int Iterations) {
  if (T == ceres::NO_CONVERGENCE)
    return "did not converge in " + std::to_string(Iterations) +
           " iterations (MaxIterations " + std::to_string(O.MaxIterations) +
           "): " + Message;
  return "failed: " + Message;
}

/// One Ceres trust-region solve of the least-squares problem in the
/// variables not in Fixed (those held where they are).
Outcome solveTrustRegion(Lowered &L, VectorXd &X, OptimizationMethod M,
                         const OptimizationOptions &O,
                         const std::vector<int> &Fixed) {
  ceres::Problem::Options PO;
  ceres::Problem Problem(PO);
  Problem.AddResidualBlock(new ResidualCost(L), nullptr, X.data());
  for (int I = 0; I < L.N; ++I) {
    if (std::isfinite(L.P.lowerBounds()[I]))
      Problem.SetParameterLowerBound(X.data(), I, L.P.lowerBounds()[I]);
    if (std::isfinite(L.P.upperBounds()[I]))
      Problem.SetParameterUpperBound(X.data(), I, L.P.upperBounds()[I]);
  }
  if (!Fixed.empty())
    Problem.SetManifold(X.data(), new ceres::SubsetManifold(L.N, Fixed));
  ceres::Solver::Options SO;
  SO.minimizer_type = ceres::TRUST_REGION;
  SO.trust_region_strategy_type = M == OptimizationMethod::Dogleg
                                      ? ceres::DOGLEG
                                      : ceres::LEVENBERG_MARQUARDT;
  SO.linear_solver_type = ceres::DENSE_QR;
  SO.max_num_iterations = O.MaxIterations;
  SO.function_tolerance = O.FunctionTolerance;
  SO.parameter_tolerance = O.ParameterTolerance;
  SO.gradient_tolerance = O.GradientTolerance;
  SO.logging_type = ceres::SILENT;
  SO.minimizer_progress_to_stdout = false;
  SO.num_threads = 1;
  AbortOnFailure Abort(L);
  SO.callbacks.push_back(&Abort);
  ceres::Solver::Summary S;
  ceres::Solve(SO, &Problem, &S);
  if (L.Failure)
    std::rethrow_exception(L.Failure);
  Outcome R;
  R.Iterations = S.num_successful_steps + S.num_unsuccessful_steps;
  R.Converged = S.termination_type == ceres::CONVERGENCE;
  R.LimitReached = S.termination_type == ceres::NO_CONVERGENCE;
  const std::string Message = ceresMessage(S.message);
  R.Status = R.Converged
                 ? "converged: " + Message
                 : ceresReason(S.termination_type, Message, O, R.Iterations);
  return R;
}

/// Ceres's bounds project each step onto the box, which can stall next to
/// an active bound: it then reports convergence short of the optimum. So
/// the variables that end on a bound with the gradient pushing outwards are
/// held there and the rest solved again, until that set settles (an
/// active-set refinement); minimize() then checks the first-order
/// conditions.
Outcome runTrustRegion(Lowered &L, VectorXd &X, OptimizationMethod M,
                       const OptimizationOptions &O) {
  std::vector<int> Fixed;
  Outcome Total;
  Total.Iterations = 0;
  const bool Bounded = L.P.constraintKind() == ConstraintKind::Bounds;
  for (int Round = 0; Round <= L.N; ++Round) {
    Outcome R;
    if (static_cast<int>(Fixed.size()) < L.N) {
      R = solveTrustRegion(L, X, M, O, Fixed);
    } else {
      R.Converged = true;
      R.Iterations = 0;
      R.Status = "converged: every variable on a bound";
    }
    Total.Iterations += R.Iterations;
    Total.Converged = R.Converged;
    Total.LimitReached = R.LimitReached;
    Total.Status = R.Status;
    if (!R.Converged || !Bounded)
      break;
    VectorXd G;
    L.objective(X, &G);
    std::vector<int> Active;
    for (int I = 0; I < L.N; ++I)
      if ((X[I] <= L.P.lowerBounds()[I] && G[I] > 0) ||
          (X[I] >= L.P.upperBounds()[I] && G[I] < 0))
        Active.push_back(I);
    if (Active == Fixed)
      break;
    Fixed = Active;
  }
  if (!Fixed.empty())
    Total.Status += " (with " + std::to_string(Fixed.size()) +
                    " variable(s) held on their bounds)";
  return Total;
}

Outcome runLineSearch(Lowered &L, VectorXd &X, OptimizationMethod M,
                      const OptimizationOptions &O) {
  ceres::GradientProblem Problem(new ObjectiveFunction(L));
  ceres::GradientProblemSolver::Options SO;
  SO.line_search_type = ceres::WOLFE;
  switch (M) {
  case OptimizationMethod::BFGS:
    SO.line_search_direction_type = ceres::BFGS;
    break;
  case OptimizationMethod::NonlinearCG:
    SO.line_search_direction_type = ceres::NONLINEAR_CONJUGATE_GRADIENT;
    SO.nonlinear_conjugate_gradient_type = ceres::POLAK_RIBIERE;
    break;
  default:
    SO.line_search_direction_type = ceres::LBFGS;
    break;
  }
  // Oren's scaling of the initial inverse Hessian (gamma = s'y / y'y, as
  // in Nocedal and Wright) instead of Ceres's identity: on the chained
  // Rosenbrock function in 10 variables L-BFGS takes 76 iterations with it
  // and 1015 without.
  SO.use_approximate_eigenvalue_bfgs_scaling = true;
  SO.max_num_iterations = O.MaxIterations;
  SO.function_tolerance = O.FunctionTolerance;
  SO.parameter_tolerance = O.ParameterTolerance;
  SO.gradient_tolerance = O.GradientTolerance;
  SO.logging_type = ceres::SILENT;
  SO.minimizer_progress_to_stdout = false;
  AbortOnFailure Abort(L);
  SO.callbacks.push_back(&Abort);
  ceres::GradientProblemSolver::Summary S;
  ceres::Solve(SO, Problem, X.data(), &S);
  if (L.Failure)
    std::rethrow_exception(L.Failure);
  Outcome R;
  R.Iterations =
      S.iterations.empty() ? 0 : static_cast<int>(S.iterations.size()) - 1;
  R.Converged = S.termination_type == ceres::CONVERGENCE;
  R.LimitReached = S.termination_type == ceres::NO_CONVERGENCE;
  const std::string Message = ceresMessage(S.message);
  R.Status = R.Converged
                 ? "converged: " + Message
                 : ceresReason(S.termination_type, Message, O, R.Iterations);
  return R;
}

//===- NLopt --------------------------------------------------------------===//

/// NLopt's form of the stacked rows: Sign (c_row - Bound) <= 0 for
/// inequalities, c_row - Bound = 0 for equalities.
struct NloptRow {
  Eigen::Index Row;
  double Sign;
  double Bound;
};

struct NloptRun {
  Lowered &L;
  nlopt_opt Opt = nullptr;
  std::vector<NloptRow> Inequalities, Equalities;

  explicit NloptRun(Lowered &L) : L(L) {}
  NloptRun(const NloptRun &) = delete;
  NloptRun &operator=(const NloptRun &) = delete;

  void fail() {
    if (!L.Failure)
      L.Failure = std::current_exception();
    nlopt_force_stop(Opt);
  }
};

double nloptObjective(unsigned N, const double *X, double *Gradient,
                      void *Data) {
  auto *Run = static_cast<NloptRun *>(Data);
  try {
    VectorXd XV = Eigen::Map<const VectorXd>(X, N), G;
    double F = Run->L.objective(XV, Gradient ? &G : nullptr);
    if (Gradient)
      Eigen::Map<VectorXd>(Gradient, N) = G;
    return F;
  } catch (...) {
    Run->fail();
    return HUGE_VAL;
  }
}

template <bool Equality>
void nloptConstraints(unsigned M, double *Result, unsigned N, const double *X,
                      double *Gradient, void *Data) {
  auto *Run = static_cast<NloptRun *>(Data);
  const std::vector<NloptRow> &Rows =
      Equality ? Run->Equalities : Run->Inequalities;
  try {
    VectorXd XV = Eigen::Map<const VectorXd>(X, N), C;
    MatrixXd J;
    Run->L.constraints(XV, C, Gradient ? &J : nullptr);
    for (unsigned K = 0; K < M; ++K) {
      const NloptRow &R = Rows[K];
      Result[K] = R.Sign * (C[R.Row] - R.Bound);
      if (Gradient)
        for (unsigned I = 0; I < N; ++I)
          Gradient[K * N + I] = R.Sign * J(R.Row, I);
    }
  } catch (...) {
    Run->fail();
    for (unsigned K = 0; K < M; ++K)
      Result[K] = HUGE_VAL;
  }
}

/// Owns an nlopt_opt.
struct NloptHandle {
  nlopt_opt Opt;
  explicit NloptHandle(nlopt_opt Opt) : Opt(Opt) {
    if (!Opt)
      throw Error("minimize: NLopt could not create its optimiser");
  }
  ~NloptHandle() { nlopt_destroy(Opt); }
  NloptHandle(const NloptHandle &) = delete;
  NloptHandle &operator=(const NloptHandle &) = delete;
};

void setStopping(nlopt_opt Opt, const OptimizationOptions &O) {
  nlopt_set_ftol_rel(Opt, O.FunctionTolerance);
  nlopt_set_xtol_rel(Opt, O.ParameterTolerance);
  nlopt_set_maxeval(Opt, O.MaxEvaluations);
}

Outcome runNlopt(Lowered &L, VectorXd &X, OptimizationMethod M,
                 const OptimizationOptions &O) {
  nlopt_algorithm Algorithm = NLOPT_LD_SLSQP;
  if (M == OptimizationMethod::AugmentedLagrangian)
    Algorithm = NLOPT_AUGLAG;
  else if (M == OptimizationMethod::COBYLA)
    Algorithm = NLOPT_LN_COBYLA;
  const unsigned N = static_cast<unsigned>(L.N);
  NloptHandle H(nlopt_create(Algorithm, N));
  NloptRun Run(L);
  Run.Opt = H.Opt;

  std::vector<double> Lo(L.P.lowerBounds().data(),
                         L.P.lowerBounds().data() + L.N);
  std::vector<double> Hi(L.P.upperBounds().data(),
                         L.P.upperBounds().data() + L.N);
  nlopt_set_lower_bounds(H.Opt, Lo.data());
  nlopt_set_upper_bounds(H.Opt, Hi.data());
  nlopt_set_min_objective(H.Opt, nloptObjective, &Run);
  for (Eigen::Index I = 0; I < L.rows(); ++I) {
    if (L.CLower[I] == L.CUpper[I]) {
      Run.Equalities.push_back({I, 1.0, L.CLower[I]});
      continue;
    }
    if (std::isfinite(L.CLower[I]))
      Run.Inequalities.push_back({I, -1.0, L.CLower[I]});
    if (std::isfinite(L.CUpper[I]))
      Run.Inequalities.push_back({I, 1.0, L.CUpper[I]});
  }
  if (!Run.Inequalities.empty()) {
    std::vector<double> Tol(Run.Inequalities.size(), O.ConstraintTolerance);
    nlopt_add_inequality_mconstraint(
        H.Opt, static_cast<unsigned>(Run.Inequalities.size()),
        nloptConstraints<false>, &Run, Tol.data());
  }
  if (!Run.Equalities.empty()) {
    if (Run.Equalities.size() > N && M == OptimizationMethod::SLSQP)
      throw Error("minimize (SLSQP): " + std::to_string(Run.Equalities.size()) +
                  " equality constraints on " + std::to_string(N) +
                  " variables; SLSQP needs at most as many equalities as "
                  "variables");
    std::vector<double> Tol(Run.Equalities.size(), O.ConstraintTolerance);
    nlopt_add_equality_mconstraint(H.Opt,
                                   static_cast<unsigned>(Run.Equalities.size()),
                                   nloptConstraints<true>, &Run, Tol.data());
  }
  setStopping(H.Opt, O);
  std::unique_ptr<NloptHandle> Local;
  if (M == OptimizationMethod::AugmentedLagrangian) {
    Local = std::make_unique<NloptHandle>(nlopt_create(NLOPT_LD_LBFGS, N));
    setStopping(Local->Opt, O);
    nlopt_set_local_optimizer(H.Opt, Local->Opt);
  }

  double F = 0.0;
  nlopt_result Result = nlopt_optimize(H.Opt, X.data(), &F);
  if (L.Failure)
    std::rethrow_exception(L.Failure);
  const char *Message = nlopt_get_errmsg(H.Opt);
  std::string Detail = Message ? std::string(" (NLopt: ") + Message + ")" : "";
  Outcome R;
  switch (Result) {
  case NLOPT_SUCCESS:
  case NLOPT_STOPVAL_REACHED:
    R.Converged = true;
    R.Status = "converged (NLOPT_SUCCESS)";
    break;
  case NLOPT_FTOL_REACHED:
    R.Converged = true;
    R.Status = "converged: the objective changed by less than "
               "FunctionTolerance " +
               str(O.FunctionTolerance) + " (NLOPT_FTOL_REACHED)";
    break;
  case NLOPT_XTOL_REACHED:
    R.Converged = true;
    R.Status = "converged: x changed by less than ParameterTolerance " +
               str(O.ParameterTolerance) + " (NLOPT_XTOL_REACHED)";
    break;
  case NLOPT_ROUNDOFF_LIMITED:
    // An answer only if minimize()'s checks (feasible, first order) pass.
    R.Converged = true;
    R.RoundoffStop = true;
    R.Status = "stopped because roundoff limited its progress "
               "(NLOPT_ROUNDOFF_LIMITED)";
    break;
  case NLOPT_MAXEVAL_REACHED:
    R.LimitReached = true;
    R.Status = "did not converge in " + std::to_string(O.MaxEvaluations) +
               " evaluations (MaxEvaluations)";
    break;
  case NLOPT_MAXTIME_REACHED:
    R.Status = "ran out of time (NLOPT_MAXTIME_REACHED)";
    break;
  case NLOPT_INVALID_ARGS:
    throw Error(std::string("minimize (") + methodName(M) +
                "): NLopt rejected the problem" + Detail);
  case NLOPT_OUT_OF_MEMORY:
    throw Error(std::string("minimize (") + methodName(M) +
                "): NLopt ran out of memory");
  default:
    R.Status = std::string("failed (NLOPT_") + nlopt_result_to_string(Result) +
               ")" + Detail +
               (M == OptimizationMethod::SLSQP
                    ? "; for SLSQP this includes linearised constraints "
                      "that cannot all be satisfied"
                    : "");
    break;
  }
  return R;
}

void checkMethod(const OptimizationProblem &P, OptimizationMethod M) {
  ConstraintKind K = P.constraintKind();
  std::string Class = " (this problem: " + P.describe() + ")";
  switch (M) {
  case OptimizationMethod::LevenbergMarquardt:
  case OptimizationMethod::Dogleg:
    if (!P.isLeastSquares())
      throw Error(std::string("minimize: ") + methodName(M) +
                  " needs a least-squares objective (setResiduals)" + Class);
    if (K == ConstraintKind::Linear || K == ConstraintKind::Nonlinear)
      throw Error(std::string("minimize: ") + methodName(M) +
                  " handles bounds but no general constraints" + Class +
                  "; use SLSQP");
    break;
  case OptimizationMethod::LBFGS:
  case OptimizationMethod::BFGS:
  case OptimizationMethod::NonlinearCG:
    if (K != ConstraintKind::None)
      throw Error(std::string("minimize: ") + methodName(M) +
                  " handles no bounds or constraints" + Class +
                  "; use SLSQP or AugmentedLagrangian");
    break;
  default:
    break;
  }
}

} // namespace

OptimizationResult minimize(const OptimizationProblem &P, VectorXd &X,
                            OptimizationMethod Method,
                            const OptimizationOptions &O) {
  if (!P.hasObjective())
    throw Error("minimize: the problem has no objective (setObjective or "
                "setResiduals)");
  if (X.size() != P.size())
    throw Error("minimize: the problem has " + std::to_string(P.size()) +
                " variables, the start x has " + str(X.size()));
  if (!X.allFinite())
    throw Error("minimize: the start x holds NaN or Inf");
  if (O.MaxIterations < 1 || O.MaxEvaluations < 1 ||
      !(O.FunctionTolerance >= 0) || !(O.ParameterTolerance >= 0) ||
      !(O.GradientTolerance >= 0) || !(O.ConstraintTolerance > 0) ||
      !(O.StationarityTolerance >= 0))
    throw Error("minimize: the options need positive limits, non-negative "
                "tolerances and a positive ConstraintTolerance");
  OptimizationMethod M =
      Method == OptimizationMethod::Automatic ? automaticMethod(P) : Method;
  checkMethod(P, M);

  VectorXd Y =
      X.cwiseMax(P.lowerBounds()).cwiseMin(P.upperBounds()); // onto bounds
  Lowered L(P, Y);
  {
    VectorXd G0;
    L.objective(Y, &G0);
    L.FunctionEvaluations = L.GradientEvaluations = 0;
    L.StartGradient = G0.lpNorm<Eigen::Infinity>();
  }
  Outcome Out;
  if (M == OptimizationMethod::LevenbergMarquardt ||
      M == OptimizationMethod::Dogleg)
    Out = runTrustRegion(L, Y, M, O);
  else if (isCeres(M))
    Out = runLineSearch(L, Y, M, O);
  else
    Out = runNlopt(L, Y, M, O);

  if (!Out.Converged)
    notConverged(L, M, Y, Out.Status,
                 !Out.LimitReached ? "start nearer, loosen the tolerances, or "
                                     "name another method"
                 : isCeres(M) ? "raise OptimizationOptions::MaxIterations, "
                                "start nearer, or name another method"
                              : "raise OptimizationOptions::MaxEvaluations, "
                                "start nearer, or name another method");
  if (!Y.allFinite())
    notConverged(L, M, Y, Out.Status + ", but x is not finite", "");
  const double F = L.objectiveValue(Y);
  if (!std::isfinite(F))
    notConverged(L, M, Y, Out.Status + ", but the objective is not finite", "");
  const double V = L.violation(Y);
  if (!(V <= O.ConstraintTolerance))
    notConverged(L, M, Y,
                 "no feasible point found: the constraints are violated by " +
                     str(V) + " > ConstraintTolerance " +
                     str(O.ConstraintTolerance) + " (" + Out.Status + ")",
                 "the constraints may be inconsistent; check them, or start "
                 "from a feasible point");
  const double K = L.stationarity(Y, std::sqrt(O.ConstraintTolerance));
  if (!(K <= O.StationarityTolerance))
    notConverged(L, M, Y,
                 "stopped short of a first-order optimum: stationarity " +
                     str(K) + " > StationarityTolerance " +
                     str(O.StationarityTolerance) + " (" + Out.Status + ")",
                 "tighten FunctionTolerance or ParameterTolerance so that "
                 "it does not stop early, start nearer, or name another "
                 "method (a badly scaled problem may need a looser "
                 "StationarityTolerance)");
  if (Out.RoundoffStop)
    Out.Status += "; accepted: feasible and first-order optimal to " + str(K);

  OptimizationResult R;
  R.X = Y;
  R.Objective = F;
  R.Method = M;
  R.Derivatives = P.derivatives();
  R.Iterations = Out.Iterations;
  R.FunctionEvaluations = L.FunctionEvaluations;
  R.GradientEvaluations = L.GradientEvaluations;
  R.ConstraintViolation = V;
  R.Stationarity = K;
  R.Status = Out.Status;
  X = Y;
  return R;
}

} // namespace oce
