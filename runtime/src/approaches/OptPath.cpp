//===- OptPath.cpp - A path optimised around obstacles --------------------===//

#include "oce/approaches/OptPath.h"
#include "oce/core/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace oce {

Obstacle::Obstacle(const Vector3 &Centre, double Radius)
    : Centre(Centre), Radius(Radius) {
  if (!(Radius > 0) || !std::isfinite(Radius))
    throw Error("Obstacle: the radius must be positive and finite, not " +
                std::to_string(Radius));
}

Obstacle Obstacle::cylinder(const Vector3 &Point, const Vector3 &Axis,
                            double Radius) {
  double N = Axis.eigen().norm();
  if (!(N > 0) || !std::isfinite(N))
    throw Error("Obstacle::cylinder: the axis must be a non-zero vector");
  Obstacle O(Point, Radius);
  O.Axis = Vector3(Axis.eigen() / N);
  O.Cylinder = true;
  return O;
}

double Obstacle::distance(const Vector3 &X) const {
  Eigen::Vector3d D = X.eigen() - Centre.eigen();
  if (Cylinder)
    D -= Axis.eigen() * D.dot(Axis.eigen());
  return D.norm() - Radius;
}

namespace {

/// The curvature of the circle through A, B, C (Menger): 4 area / product
/// of the sides.
double menger(const Eigen::Vector3d &A, const Eigen::Vector3d &B,
              const Eigen::Vector3d &C) {
  Eigen::Vector3d U = B - A, V = C - B;
  double Den = U.norm() * V.norm() * (U + V).norm();
  return Den > 0 ? 2.0 * U.cross(V).norm() / Den : 0.0;
}

} // namespace

OptPath::OptPath(const GenericPath &Initial, std::vector<Obstacle> Obs,
                 const OptPathOptions &O)
    : GenericPath(Initial.startTime(), Initial.endTime()),
      Obstacles(std::move(Obs)) {
  const int N = O.Points;
  if (N < 1)
    throw Error("OptPath: needs at least one point between the ends, not " +
                std::to_string(N));
  if (!(O.MaxCurvature > 0))
    throw Error("OptPath: the curvature bound must be positive");
  if (!(O.Clearance >= 0) || !std::isfinite(O.Clearance))
    throw Error("OptPath: the clearance must be >= 0 and finite");
  const Eigen::Vector3d A = Initial.position(T0).eigen(),
                        B = Initial.position(T1).eigen();
  for (const Obstacle &Ob : Obstacles)
    for (const Eigen::Vector3d &End : {A, B})
      if (Ob.clearance<double>(End, O.Clearance) < 0)
        throw Error("OptPath: an end of the path, (" + std::to_string(End.x()) +
                    ", " + std::to_string(End.y()) + ", " +
                    std::to_string(End.z()) +
                    "), is inside an obstacle (or its clearance)");

  // The start: the initial path at evenly spaced parameters.
  Eigen::VectorXd X(3 * N);
  for (int I = 0; I < N; ++I)
    X.segment<3>(3 * I) =
        Initial.position(T0 + (T1 - T0) * (I + 1) / (N + 1)).eigen();
  const double Scale = std::max((B - A).norm() / (N + 1), 1e-12);

  // The points of z with the ends, of any scalar type.
  auto Point = [A, B, N](const auto &Z, int I) {
    using T = typename std::decay_t<decltype(Z)>::Scalar;
    if (I == 0)
      return Eigen::Matrix<T, 3, 1>(A.cast<T>());
    if (I == N + 1)
      return Eigen::Matrix<T, 3, 1>(B.cast<T>());
    return Eigen::Matrix<T, 3, 1>(Z.template segment<3>(3 * (I - 1)));
  };

  OptimizationProblem P(3 * N);
  P.setObjective([Point, N, Scale](const auto &Z) {
    using T = typename std::decay_t<decltype(Z)>::Scalar;
    T Sum(0.0);
    for (int I = 0; I <= N; ++I)
      Sum += (Point(Z, I + 1) - Point(Z, I)).squaredNorm();
    return T(Sum / (Scale * Scale));
  });
  if (!Obstacles.empty()) {
    const std::vector<Obstacle> &Obs2 = Obstacles;
    double Margin = O.Clearance;
    P.addInequalityConstraint([Point, N, Scale, Obs2, Margin](const auto &Z) {
      using T = typename std::decay_t<decltype(Z)>::Scalar;
      Eigen::Matrix<T, Eigen::Dynamic, 1> C(Obs2.size() * (2 * N + 1));
      int K = 0;
      for (const Obstacle &Ob : Obs2) {
        for (int I = 1; I <= N; ++I)
          C[K++] = Ob.clearance<T>(Point(Z, I), Margin) / (Scale * Scale);
        for (int I = 0; I <= N; ++I)
          C[K++] =
              Ob.clearance<T>(Eigen::Matrix<T, 3, 1>(
                                  T(0.5) * (Point(Z, I) + Point(Z, I + 1))),
                              Margin) /
              (Scale * Scale);
      }
      return C;
    });
  }
  if (std::isfinite(O.MaxCurvature)) {
    const double K2 = O.MaxCurvature * O.MaxCurvature;
    // kappa^2 <= K^2 as 4 |u x v|^2 <= K^2 |u|^2 |v|^2 |u + v|^2, scaled.
    P.addInequalityConstraint([Point, N, Scale, K2](const auto &Z) {
      using T = typename std::decay_t<decltype(Z)>::Scalar;
      Eigen::Matrix<T, Eigen::Dynamic, 1> C(N);
      const double S4 = std::pow(Scale, 4);
      for (int I = 1; I <= N; ++I) {
        Eigen::Matrix<T, 3, 1> U = Point(Z, I) - Point(Z, I - 1),
                               V = Point(Z, I + 1) - Point(Z, I);
        C[I - 1] =
            (T(K2) * U.squaredNorm() * V.squaredNorm() * (U + V).squaredNorm() -
             T(4.0) * U.cross(V).squaredNorm()) /
            S4;
      }
      return C;
    });
  }
  Result = minimize(P, X, OptimizationMethod::Automatic, O.Solver);

  Points.push_back(Vector3(A));
  for (int I = 0; I < N; ++I)
    Points.push_back(Vector3(Eigen::Vector3d(X.segment<3>(3 * I))));
  Points.push_back(Vector3(B));
  std::vector<double> Times(Points.size());
  for (size_t I = 0; I < Times.size(); ++I)
    Times[I] = T0 + (T1 - T0) * static_cast<double>(I) / (Times.size() - 1);
  Curve = std::make_unique<BezPath>(Points, Times);
}

OptPath::OptPath(const OptPath &Other)
    : GenericPath(Other), Obstacles(Other.Obstacles), Points(Other.Points),
      Result(Other.Result), Curve(std::make_unique<BezPath>(*Other.Curve)) {}

OptPath::~OptPath() = default;

Vector3 OptPath::position(double T) const { return Curve->position(T); }
Vector3 OptPath::derivative(double T, int K) const {
  return Curve->derivative(T, K);
}

double OptPath::polygonLength() const {
  double L = 0;
  for (size_t I = 1; I < Points.size(); ++I)
    L += (Points[I].eigen() - Points[I - 1].eigen()).norm();
  return L;
}

double OptPath::largestCurvature() const {
  double K = 0;
  for (size_t I = 1; I + 1 < Points.size(); ++I)
    K = std::max(K, menger(Points[I - 1].eigen(), Points[I].eigen(),
                           Points[I + 1].eigen()));
  return K;
}

double OptPath::smallestClearance() const {
  double D = std::numeric_limits<double>::infinity();
  for (const Obstacle &Ob : Obstacles)
    for (size_t I = 0; I < Points.size(); ++I) {
      D = std::min(D, Ob.distance(Points[I]));
      if (I + 1 < Points.size())
        D = std::min(D, Ob.distance(Vector3(0.5 * (Points[I].eigen() +
                                                   Points[I + 1].eigen()))));
    }
  return D;
}

} // namespace oce
