//===- StationRoute.cpp - Annealing, then smoothing -----------------------===//

#include "oce/approaches/StationRoute.h"
#include "oce/core/Error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace oce {

double routeLength(const std::vector<Vector3> &Stations,
                   const std::vector<int> &Order, bool Closed) {
  double L = 0;
  for (size_t I = 1; I < Order.size(); ++I)
    L += (Stations[Order[I]].eigen() - Stations[Order[I - 1]].eigen()).norm();
  if (Closed && Order.size() > 1)
    L += (Stations[Order.front()].eigen() - Stations[Order.back()].eigen())
             .norm();
  return L;
}

std::vector<int> annealRoute(const std::vector<Vector3> &Stations,
                             const RouteAnnealing &How) {
  const int N = static_cast<int>(Stations.size());
  if (N < 2)
    throw Error("annealRoute: a route needs at least 2 stations, not " +
                std::to_string(N));
  std::vector<int> Start(N);
  std::iota(Start.begin(), Start.end(), 0);
  if (N <= 3)
    return Start; // every order is as short (closed) or 0 first decides
  auto Energy = [&Stations, &How](const std::vector<int> &O) {
    return routeLength(Stations, O, How.Closed);
  };
  // 2-opt: reverse the stretch between two positions; the first station
  // stays first.
  auto Reverse = [N](std::vector<int> &O, AnnealingRng &R) {
    int I = 1 + static_cast<int>(randomIndex(R, N - 1));
    int J = 1 + static_cast<int>(randomIndex(R, N - 1));
    if (I > J)
      std::swap(I, J);
    std::reverse(O.begin() + I, O.begin() + J + 1);
  };
  return anneal(Start, Energy, Reverse, AdaptiveSchedule(), How.Options).Best;
}

namespace {

/// Gauss-Legendre nodes and weights on [0, 1] (Golub-Welsch: the
/// eigenvalues of the Jacobi matrix of the Legendre polynomials).
void gaussLegendre(int N, Eigen::VectorXd &X, Eigen::VectorXd &W) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N, N);
  for (int K = 1; K < N; ++K)
    J(K, K - 1) = J(K - 1, K) = K / std::sqrt(4.0 * K * K - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> E(J);
  X = (E.eigenvalues().array() + 1.0) / 2.0;
  W = E.eigenvectors().row(0).transpose().array().square();
}

/// The cubic Hermite piece from (P0, T0) to (P1, T1) on u in [0, 1]: its
/// K-th derivative at U.
template <typename V>
V hermite(const V &P0, const V &T0, const V &P1, const V &T1, double U, int K) {
  // The basis functions' K-th derivatives at U, as doubles.
  double U2 = U * U, U3 = U2 * U, H[4];
  switch (K) {
  case 0:
    H[0] = 2 * U3 - 3 * U2 + 1, H[1] = U3 - 2 * U2 + U;
    H[2] = -2 * U3 + 3 * U2, H[3] = U3 - U2;
    break;
  case 1:
    H[0] = 6 * U2 - 6 * U, H[1] = 3 * U2 - 4 * U + 1;
    H[2] = -6 * U2 + 6 * U, H[3] = 3 * U2 - 2 * U;
    break;
  case 2:
    H[0] = 12 * U - 6, H[1] = 6 * U - 4, H[2] = -12 * U + 6, H[3] = 6 * U - 2;
    break;
  default:
    H[0] = 12, H[1] = 6, H[2] = -12, H[3] = 6;
  }
  using T = typename V::Scalar;
  return P0 * T(H[0]) + T0 * T(H[1]) + P1 * T(H[2]) + T1 * T(H[3]);
}

} // namespace

SmoothRoute::SmoothRoute(std::vector<Vector3> Stations, std::vector<int> O,
                         const SmoothRouteOptions &Opt)
    : GenericPath(0.0, 1.0), Order(std::move(O)) {
  const int N = static_cast<int>(Stations.size());
  if (static_cast<int>(Order.size()) != N || N < 2)
    throw Error("SmoothRoute: the order must name each of the " +
                std::to_string(N) + " stations once (at least 2)");
  std::vector<int> Seen(Order);
  std::sort(Seen.begin(), Seen.end());
  for (int I = 0; I < N; ++I)
    if (Seen[I] != I)
      throw Error("SmoothRoute: the order is not a permutation of the "
                  "stations");
  if (!(Opt.Bending >= 0) || !std::isfinite(Opt.Bending))
    throw Error("SmoothRoute: the bending weight must be >= 0 and finite");
  if (Opt.QuadraturePoints < 2 || Opt.QuadraturePoints > 16)
    throw Error("SmoothRoute: 2 to 16 quadrature points per piece");
  for (int I : Order)
    Knots.push_back(Stations[I]);
  if (Opt.Closed)
    Knots.push_back(Knots.front());
  const int M = static_cast<int>(Knots.size()) - 1; // pieces
  T1 = M;
  // Tangent K of the variables (closed: the last is the first's).
  const int NT = Opt.Closed ? M : M + 1;
  const bool Closed = Opt.Closed;
  Eigen::VectorXd X(3 * NT);
  for (int K = 0; K < NT; ++K) {
    Eigen::Vector3d D;
    if (Closed)
      D = 0.5 * (Knots[(K + 1) % M].eigen() - Knots[(K + M - 1) % M].eigen());
    else if (K == 0)
      D = Knots[1].eigen() - Knots[0].eigen();
    else if (K == M)
      D = Knots[M].eigen() - Knots[M - 1].eigen();
    else
      D = 0.5 * (Knots[K + 1].eigen() - Knots[K - 1].eigen());
    X.segment<3>(3 * K) = D;
  }
  Eigen::VectorXd GX, GW;
  gaussLegendre(Opt.QuadraturePoints, GX, GW);
  std::vector<Eigen::Vector3d> P;
  for (const Vector3 &K : Knots)
    P.push_back(K.eigen());
  const double Wb = Opt.Bending;
  // The length is smoothed as sqrt(|r'|^2 + eps^2) while optimising: where
  // length dominates (small w) the optimum slows to a stop at a station,
  // and |r'| has no derivative at 0. eps is 1e-3 of the mean chord.
  double Chord = 0;
  for (int K = 0; K < M; ++K)
    Chord += (P[K + 1] - P[K]).norm() / M;
  const double Eps2 = std::pow(1e-3 * std::max(Chord, 1e-12), 2);

  // J and its two parts, of any scalar type.
  auto Parts = [P, M, Closed, GX, GW](const auto &Z, auto &Len, auto &Bnd,
                                      double Eps2) {
    using T = typename std::decay_t<decltype(Z)>::Scalar;
    using std::sqrt;
    using V = Eigen::Matrix<T, 3, 1>;
    Len = T(0.0);
    Bnd = T(0.0);
    for (int K = 0; K < M; ++K) {
      V P0 = P[K].cast<T>(), P1 = P[K + 1].cast<T>();
      V T0 = Z.template segment<3>(3 * K);
      V T1 = Z.template segment<3>(3 * (Closed ? (K + 1) % M : K + 1));
      for (int Q = 0; Q < GX.size(); ++Q) {
        V D1 = hermite(P0, T0, P1, T1, GX[Q], 1);
        V D2 = hermite(P0, T0, P1, T1, GX[Q], 2);
        Len += T(GW[Q]) * sqrt(D1.squaredNorm() + T(Eps2));
        Bnd += T(GW[Q]) * D2.squaredNorm();
      }
    }
  };
  auto Objective = [Parts, Wb, Eps2](const auto &Z) {
    using T = typename std::decay_t<decltype(Z)>::Scalar;
    T Len, Bnd;
    Parts(Z, Len, Bnd, Eps2);
    return T(Len + T(Wb) * Bnd);
  };
  auto Exact = [&Parts, Wb](const Eigen::VectorXd &Z, double &L, double &B) {
    Parts(Z, L, B, 0.0);
    return L + Wb * B;
  };
  J0 = Exact(X, Length, Bend);
  OptimizationProblem Problem(3 * NT);
  Problem.setObjective(Objective);
  Result = minimize(Problem, X, OptimizationMethod::Automatic, Opt.Solver);
  J = Exact(X, Length, Bend);
  for (int K = 0; K < NT; ++K)
    Tangents.push_back(Vector3(Eigen::Vector3d(X.segment<3>(3 * K))));
  if (Closed)
    Tangents.push_back(Tangents.front());
}

Vector3 SmoothRoute::position(double T) const { return derivative(T, 0); }

Vector3 SmoothRoute::derivative(double T, int K) const {
  checkTime(T);
  const int M = static_cast<int>(Knots.size()) - 1;
  int Piece = std::min(static_cast<int>(std::floor(T)), M - 1);
  double U = T - Piece;
  return Vector3(hermite(Knots[Piece].eigen(), Tangents[Piece].eigen(),
                         Knots[Piece + 1].eigen(), Tangents[Piece + 1].eigen(),
                         U, K));
}

} // namespace oce
