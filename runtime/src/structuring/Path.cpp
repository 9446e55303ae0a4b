//===- Path.cpp - Paths and their Frenet frames ---------------------------===//

#include "oce/structuring/Path.h"
#include "oce/core/Error.h"
#include "oce/generic/Ode.h"
#include "oce/render/Canvas.h"

#include <unsupported/Eigen/Splines>

#include <algorithm>
#include <cmath>
#include <variant>

namespace oce {

namespace {

constexpr double LengthTolerance = 1e-10;

void checkKnots(const std::vector<Vector3> &Points,
                const std::vector<double> &Times, const char *Kind) {
  if (Points.size() < 2)
    throw Error(std::string(Kind) + ": a path needs at least 2 points, not " +
                std::to_string(Points.size()));
  if (Times.size() != Points.size())
    throw Error(std::string(Kind) + ": " + std::to_string(Points.size()) +
                " points but " + std::to_string(Times.size()) + " times");
  for (size_t I = 1; I < Times.size(); ++I)
    if (!(Times[I] > Times[I - 1]))
      throw Error(std::string(Kind) + ": the times must increase (time " +
                  std::to_string(I) + " is " + std::to_string(Times[I]) +
                  " after " + std::to_string(Times[I - 1]) + ")");
}

std::vector<double> counting(size_t N) {
  std::vector<double> T(N);
  for (size_t I = 0; I < N; ++I)
    T[I] = static_cast<double>(I);
  return T;
}

/// An integrator of s' = |r'(t)| on P from A (towards B), by the
/// fifth-order Runge-Kutta of layer 4.
GenericOde lengthIntegrator(const GenericPath &P, double A, double B) {
  return GenericOde(
      OdeMethod::RungeKutta5, 1, A,
      [&P, A, B](double T, const Eigen::VectorXd &, Eigen::VectorXd &D) {
        // The integrator may look a little past B (it steps over and
        // interpolates back): stay on the path.
        D(0) = magnitude(P.derivative(std::clamp(T, A, B), 1));
      },
      LengthTolerance);
}

/// The length of P from A to B.
double integrateLength(const GenericPath &P, double A, double B) {
  if (B <= A)
    return 0.0;
  GenericOde Ode = lengthIntegrator(P, A, B);
  Eigen::VectorXd S = Eigen::VectorXd::Zero(1);
  Ode.solveTo(B, S);
  return S(0);
}

} // namespace

GenericPath::GenericPath(double T0, double T1) : T0(T0), T1(T1) {
  if (!(T1 > T0))
    throw Error("GenericPath: the end time must follow the start time");
}

void GenericPath::checkTime(double T) const {
  // A little outside is fine (round-off at the ends); far outside is a bug.
  double Slack = 1e-9 * (T1 - T0);
  if (!(T >= T0 - Slack && T <= T1 + Slack))
    throw Error(typeName() + ": t = " + std::to_string(T) +
                " is outside the path's [" + std::to_string(T0) + ", " +
                std::to_string(T1) + "]");
}

Vector3 GenericPath::tangent(double T) const {
  return unit_vector(derivative(T, 1));
}

Vector3 GenericPath::normal(double T) const {
  return unit_vector(binormal(T) ^ tangent(T));
}

Vector3 GenericPath::binormal(double T) const {
  Vector3 B = derivative(T, 1) ^ derivative(T, 2);
  // Straight (r' parallel to r''): no osculating plane.
  if (magnitude(B) <= 1e-12 * magnitude(derivative(T, 1)) *
                          std::max(1.0, magnitude(derivative(T, 2))))
    return Vector3();
  return unit_vector(B);
}

double GenericPath::curvature(double T) const {
  Vector3 D1 = derivative(T, 1);
  double Speed = magnitude(D1);
  if (Speed == 0)
    throw Error(typeName() + ": the path stops at t = " + std::to_string(T) +
                " (r' = 0): no curvature there");
  return magnitude(D1 ^ derivative(T, 2)) / (Speed * Speed * Speed);
}

double GenericPath::integratedLength(double A, double B) const {
  return integrateLength(*this, A, B);
}

double GenericPath::length(double T) const {
  checkTime(T);
  return integrateLength(*this, T0, std::min(T, T1));
}

ArcLengthPath GenericPath::ReParmArcLength() const {
  return ArcLengthPath(*this);
}

//===----------------------------------------------------------------------===//
// LinPath
//===----------------------------------------------------------------------===//

LinPath::LinPath(std::vector<Vector3> P, std::vector<double> T)
    : GenericPath(T.size() >= 2 ? T.front() : 0.0,
                  T.size() >= 2 ? T.back() : 1.0),
      Points(std::move(P)), Times(std::move(T)) {
  checkKnots(Points, Times, "LinPath");
}

LinPath::LinPath(std::vector<Vector3> P) : LinPath(P, counting(P.size())) {}

size_t LinPath::segment(double T) const {
  checkTime(T);
  auto It = std::upper_bound(Times.begin(), Times.end(), T);
  size_t I =
      It == Times.begin() ? 0 : static_cast<size_t>(It - Times.begin()) - 1;
  return std::min(I, Times.size() - 2);
}

Vector3 LinPath::position(double T) const {
  size_t I = segment(T);
  double U = (T - Times[I]) / (Times[I + 1] - Times[I]);
  return Points[I] + U * (Points[I + 1] - Points[I]);
}

Vector3 LinPath::derivative(double T, int K) const {
  size_t I = segment(T);
  if (K == 1)
    return (Points[I + 1] - Points[I]) / (Times[I + 1] - Times[I]);
  return Vector3();
}

double LinPath::length(double T) const {
  size_t Seg = segment(T);
  double L = 0;
  for (size_t I = 0; I < Seg; ++I)
    L += magnitude(Points[I + 1] - Points[I]);
  return L + magnitude(position(T) - Points[Seg]);
}

//===----------------------------------------------------------------------===//
// BezPath
//===----------------------------------------------------------------------===//

// A cubic (four knots or more) has its degree in its type, so evaluating it
// allocates nothing: with the degree a run-time value, every position or
// derivative built its basis in heap arrays, which was a third of a run that
// asks at every step (the airplane sample's arc length, 31% in malloc/free).
// Fewer knots give a lower degree, kept run-time.
struct BezPath::Spline {
  std::variant<Eigen::Spline<double, 3, 3>, Eigen::Spline3d> Curve;
  double Scale; ///< du/dt
};

BezPath::BezPath(std::vector<Vector3> Points, std::vector<double> Times)
    : GenericPath(Times.size() >= 2 ? Times.front() : 0.0,
                  Times.size() >= 2 ? Times.back() : 1.0) {
  checkKnots(Points, Times, "BezPath");
  const auto N = static_cast<Eigen::Index>(Points.size());
  Eigen::Matrix3Xd P(3, N);
  Eigen::RowVectorXd U(N);
  for (Eigen::Index I = 0; I < N; ++I) {
    P.col(I) = Points[static_cast<size_t>(I)].eigen();
    U(I) = (Times[static_cast<size_t>(I)] - T0) / (T1 - T0);
  }
  auto Curve = [&]() -> decltype(Spline::Curve) {
    if (N >= 4)
      return Eigen::SplineFitting<Eigen::Spline<double, 3, 3>>::Interpolate(
          P, 3, U);
    return Eigen::SplineFitting<Eigen::Spline3d>::Interpolate(P, N - 1, U);
  };
  S = std::make_unique<Spline>(Spline{Curve(), 1.0 / (T1 - T0)});
}

BezPath::BezPath(std::vector<Vector3> Points)
    : BezPath(Points, counting(Points.size())) {}

BezPath::~BezPath() = default;

BezPath::BezPath(const BezPath &O)
    : GenericPath(O), S(std::make_unique<Spline>(*O.S)) {}

Vector3 BezPath::position(double T) const {
  checkTime(T);
  double U = std::clamp((T - T0) * S->Scale, 0.0, 1.0);
  return std::visit(
      [U](const auto &C) { return Vector3(Eigen::Vector3d(C(U))); }, S->Curve);
}

Vector3 BezPath::derivative(double T, int K) const {
  checkTime(T);
  if (K < 1 || K > 3)
    throw Error("BezPath: derivatives of order 1 to 3, not " +
                std::to_string(K));
  double U = std::clamp((T - T0) * S->Scale, 0.0, 1.0);
  // At most third derivatives: a result of fixed largest size. Eigen gives
  // none beyond the degree (a line through two points): those are zero.
  Eigen::Vector3d D = std::visit(
      [U, K](const auto &C) -> Eigen::Vector3d {
        const auto All = C.template derivatives<3>(U, K);
        return K < All.cols() ? Eigen::Vector3d(All.col(K))
                              : Eigen::Vector3d::Zero();
      },
      S->Curve);
  return Vector3(Eigen::Vector3d(D * std::pow(S->Scale, K)));
}

//===----------------------------------------------------------------------===//
// ArcLengthPath
//===----------------------------------------------------------------------===//

ArcLengthPath::ArcLengthPath(const GenericPath &B)
    : GenericPath(0.0, 1.0), Base(B.clone()) {
  // s(t) at knots, in one integration: the starting points of the
  // inversion in baseTime().
  constexpr int Knots = 128;
  double A = Base->startTime(), E = Base->endTime();
  GenericOde Ode = lengthIntegrator(*Base, A, E);
  Eigen::VectorXd S = Eigen::VectorXd::Zero(1);
  TableT.push_back(A);
  TableS.push_back(0.0);
  for (int K = 1; K <= Knots; ++K) {
    double T = K == Knots ? E : A + (E - A) * K / Knots;
    Ode.solveTo(T, S);
    TableT.push_back(T);
    TableS.push_back(S(0));
  }
  T1 = TableS.back();
  if (!(T1 > 0))
    throw Error("ReParmArcLength: the path has no length");
}

double ArcLengthPath::baseTime(double S) const {
  checkTime(S);
  S = std::clamp(S, 0.0, T1);
  size_t K = static_cast<size_t>(
      std::upper_bound(TableS.begin(), TableS.end(), S) - TableS.begin());
  K = std::clamp<size_t>(K, 1, TableS.size() - 1) - 1;
  double Ta = TableT[K], Tb = TableT[K + 1];
  double Sa = TableS[K], Sb = TableS[K + 1];
  // Newton on s(t) - S = 0 inside the knot interval, bisection-safe.
  double T = Sb > Sa ? Ta + (Tb - Ta) * (S - Sa) / (Sb - Sa) : Ta;
  double Lo = Ta, Hi = Tb;
  for (int I = 0; I < 50; ++I) {
    double F = Sa + integrateLength(*Base, Ta, T) - S;
    if (std::abs(F) <= 1e-12 * std::max(1.0, T1))
      break;
    (F > 0 ? Hi : Lo) = T;
    double Speed = magnitude(Base->derivative(T, 1));
    double Next = Speed > 0 ? T - F / Speed : 0.5 * (Lo + Hi);
    T = (Next > Lo && Next < Hi) ? Next : 0.5 * (Lo + Hi);
  }
  return T;
}

Vector3 ArcLengthPath::position(double S) const {
  return Base->position(baseTime(S));
}

Vector3 ArcLengthPath::derivative(double S, int K) const {
  double T = baseTime(S);
  Vector3 D1 = Base->derivative(T, 1);
  double V = magnitude(D1);
  if (V == 0)
    throw Error("ReParmArcLength: the base path stops at t = " +
                std::to_string(T));
  if (K == 1)
    return D1 / V;
  Vector3 D2 = Base->derivative(T, 2);
  if (K == 2) // (r'' v - r' v') / v^3 with v' = r'.r'' / v
    return (D2 * V - D1 * (dot(D1, D2) / V)) / (V * V * V);
  // Third derivative: central differences of the second, exact to O(h^2).
  double H = 1e-4 * T1;
  double A = std::max(0.0, S - H), B = std::min(T1, S + H);
  return (derivative(B, 2) - derivative(A, 2)) / (B - A);
}

double ArcLengthPath::length(double S) const {
  checkTime(S);
  return std::clamp(S, 0.0, T1);
}

} // namespace oce

namespace oce {

std::vector<Vector3> GenericPath::sample(int N) const {
  if (N < 1)
    throw Error("path: sample(" + std::to_string(N) +
                ") needs at least one interval");
  std::vector<Vector3> Out;
  Out.reserve(N + 1);
  for (int I = 0; I <= N; ++I)
    Out.push_back(position(I == N ? T1 : T0 + (T1 - T0) * I / N));
  return Out;
}

void GenericPath::render(double) {
  Canvas *C = Canvas::current();
  if (!C)
    return;
  std::vector<Eigen::Vector3d> Points;
  for (const Vector3 &P : sample(200))
    Points.push_back(P.eigen());
  C->polyline({this, 0}, describe(), std::move(Points), 0.005,
              surfaces::blue());
}

} // namespace oce
