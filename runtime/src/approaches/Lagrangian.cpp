//===- Lagrangian.cpp - Lagrange's equations, derived and integrated ------===//
//
// The equations of motion at (q, q'): M q'' = dL/dq - C q' + Q with M and
// C q' from mixed second derivatives of L in z = (q, q') (one hyper-dual
// evaluation each) and dL/dq from one gradient on Jets.
//
//===----------------------------------------------------------------------===//

#include "oce/approaches/Lagrangian.h"

#include "oce/core/FrameTimes.h"
#include "oce/core/StateArchive.h"
#include "oce/generic/LinearSystem.h"

#include <cmath>
#include <sstream>

namespace oce {

namespace {

std::string str(const Eigen::VectorXd &V) {
  std::ostringstream S;
  S.precision(6);
  S << "(";
  for (Eigen::Index I = 0; I < V.size(); ++I)
    S << (I ? ", " : "") << V[I];
  S << ")";
  return S.str();
}

} // namespace

Lagrangian::~Lagrangian() = default;

Eigen::VectorXd Lagrangian::stack(const Eigen::VectorXd &Qs,
                                  const Eigen::VectorXd &QDots,
                                  const char *Caller) const {
  if (Qs.size() != N || QDots.size() != N)
    throw Error(std::string("Lagrangian::") + Caller + ": q and q' need " +
                std::to_string(N) + " numbers each, not " +
                std::to_string(Qs.size()) + " and " +
                std::to_string(QDots.size()));
  if (!Qs.allFinite() || !QDots.allFinite())
    throw Error(std::string("Lagrangian::") + Caller +
                ": q or q' holds NaN or Inf: q = " + str(Qs) +
                ", q' = " + str(QDots));
  Eigen::VectorXd Z(2 * N);
  Z << Qs, QDots;
  return Z;
}

double Lagrangian::value(const Eigen::VectorXd &Qs,
                         const Eigen::VectorXd &QDots) const {
  return Value(stack(Qs, QDots, "value"));
}

Eigen::VectorXd Lagrangian::momenta(const Eigen::VectorXd &Qs,
                                    const Eigen::VectorXd &QDots) const {
  Eigen::VectorXd G;
  Gradient(stack(Qs, QDots, "momenta"), G);
  return G.tail(N);
}

Eigen::MatrixXd Lagrangian::massMatrix(const Eigen::VectorXd &Qs,
                                       const Eigen::VectorXd &QDots) const {
  const Eigen::VectorXd Z = stack(Qs, QDots, "massMatrix");
  Eigen::MatrixXd M(N, N);
  for (int I = 0; I < N; ++I)
    for (int J = I; J < N; ++J) {
      M(I, J) = Second(Z, Eigen::VectorXd::Unit(2 * N, N + I),
                       Eigen::VectorXd::Unit(2 * N, N + J));
      M(J, I) = M(I, J);
    }
  return M;
}

double Lagrangian::energy(const Eigen::VectorXd &Qs,
                          const Eigen::VectorXd &QDots) const {
  Eigen::VectorXd G;
  const double L = Gradient(stack(Qs, QDots, "energy"), G);
  return QDots.dot(G.tail(N)) - L;
}

Eigen::VectorXd Lagrangian::accelerations(double T, const Eigen::VectorXd &Qs,
                                          const Eigen::VectorXd &QDots) const {
  const Eigen::VectorXd Z = stack(Qs, QDots, "accelerations");
  Eigen::VectorXd G;
  Gradient(Z, G);
  Eigen::MatrixXd M = massMatrix(Qs, QDots);
  // C q' row by row: d/dq (dL/dq'_j) along q', the e1 direction (q', 0).
  Eigen::VectorXd Along = Eigen::VectorXd::Zero(2 * N);
  Along.head(N) = QDots;
  Eigen::VectorXd B = G.head(N);
  for (int J = 0; J < N; ++J)
    B[J] -= Second(Z, Along, Eigen::VectorXd::Unit(2 * N, N + J));
  if (Forces) {
    Eigen::VectorXd F = Eigen::VectorXd::Zero(N);
    Forces(T, Qs, QDots, F);
    if (F.size() != N || !F.allFinite())
      throw Error(
          "Lagrangian: the generalized forces at t = " + std::to_string(T) +
          " are " + str(F) + ", not " + std::to_string(N) + " finite numbers");
    B += F;
  }
  if (!B.allFinite() || !M.allFinite())
    throw Error("Lagrangian: dL/dq or d^2L/dq'^2 is not finite at t = " +
                std::to_string(T) + ", q = " + str(Qs) +
                ", q' = " + str(QDots));
  Eigen::VectorXd A(N);
  try {
    solve_linear_system(M, A, B);
  } catch (const SingularSystemError &E) {
    throw SingularSystemError(
        "Lagrangian: the mass matrix d^2L/dq'^2 is singular at t = " +
            std::to_string(T) + ", q = " + str(Qs) + ", q' = " + str(QDots) +
            " (L does not determine every q''; is every coordinate's "
            "velocity in the kinetic energy?): " +
            E.what(),
        E.conditionEstimate());
  }
  return A;
}

void Lagrangian::evaluate(double T, const Eigen::VectorXd &Y,
                          Eigen::VectorXd &DY) const {
  const Eigen::VectorXd Qs = Y.head(N), QDots = Y.tail(N);
  DY.resize(2 * N);
  DY.head(N) = QDots;
  DY.tail(N) = accelerations(T, Qs, QDots);
}

OdeFunction Lagrangian::odeFunction() const {
  return [this](double T, const Eigen::VectorXd &Y, Eigen::VectorXd &DY) {
    evaluate(T, Y, DY);
  };
}

void Lagrangian::setState(const Eigen::VectorXd &Qs,
                          const Eigen::VectorXd &QDots, double T) {
  const Eigen::VectorXd V =
      QDots.size() == 0 ? Eigen::VectorXd(Eigen::VectorXd::Zero(N)) : QDots;
  stack(Qs, V, "setState");
  if (!std::isfinite(T))
    throw Error("Lagrangian::setState: the time is not finite");
  Q = Qs;
  QDot = V;
  Now = T;
  Ode.reset(); // the next solve starts afresh from here
}

void Lagrangian::setIntegrator(OdeMethod M, double Tol) {
  if (!(Tol > 0))
    throw Error("Lagrangian::setIntegrator: the tolerance must be positive");
  Method = M;
  Tolerance = Tol;
  Ode.reset();
}

void Lagrangian::solve(double T1) {
  if (!std::isfinite(T1) || T1 < Now)
    throw Error("Lagrangian::solve: t1 = " + std::to_string(T1) +
                " is before the current time " + std::to_string(Now));
  if (T1 == Now)
    return;
  Eigen::VectorXd Y(2 * N);
  Y << Q, QDot;
  if (!Ode)
    Ode = std::make_unique<GenericOde>(Method, 2 * N, Now, odeFunction(),
                                       Tolerance);
  Ode->solveTo(T1, Y);
  Q = Y.head(N);
  QDot = Y.tail(N);
  Now = T1;
}

void Lagrangian::simulate(double T0, double T1, double Dt,
                          FrameFunction Frame) {
  if (!std::isfinite(T0) || !std::isfinite(T1) || T1 < T0 || !(Dt > 0))
    throw Error("Lagrangian::simulate needs t0 <= t1 and a positive frame "
                "step");
  if (T0 != Now) {
    Now = T0;
    Ode.reset();
  }
  const FrameTimes Frames(T0, T1, Dt);
  for (long K = 0; K <= Frames.last(); ++K) {
    solve(Frames[K]);
    if (Frame)
      Frame(Now);
    else
      render(Now);
  }
}

OdeStatistics Lagrangian::statistics() const {
  return Ode ? Ode->statistics() : OdeStatistics();
}

void Lagrangian::save(StateArchive &Out) const {
  Out.write(Now);
  Out.write(std::vector<double>(Q.data(), Q.data() + N));
  Out.write(std::vector<double>(QDot.data(), QDot.data() + N));
}

void Lagrangian::restore(StateArchive &In) {
  const double T = In.readReal();
  auto Read = [&](const char *What) {
    std::vector<double> V = In.readReals();
    if (V.size() != static_cast<size_t>(N))
      throw StateError("Lagrangian::restore: expected " + std::to_string(N) +
                       " numbers for " + What + ", got " +
                       std::to_string(V.size()));
    return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(V.data(), N));
  };
  Eigen::VectorXd X = Read("q"), V = Read("q'");
  setState(X, V, T);
}

} // namespace oce
