//===- PathTest.cpp - Paths: lengths, Frenet frames, arc length -----------===//

#include "oce/structuring/Path.h"
#include "oce/core/Error.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/Splines>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using oce::BezPath;
using oce::LinPath;
using oce::Vector3;
constexpr double Pi = 3.14159265358979323846;

using oce::testing::distance;

TEST(LinPath, StraightSegmentsExactly) {
  LinPath P({Vector3(0, 0, 0), Vector3(3, 4, 0), Vector3(3, 4, 12)},
            {0.0, 1.0, 3.0});
  EXPECT_LT(distance(P.position(0.5), Vector3(1.5, 2, 0)), 1e-15);
  EXPECT_LT(distance(P.position(2.0), Vector3(3, 4, 6)), 1e-15);
  EXPECT_DOUBLE_EQ(P.length(), 17.0);
  EXPECT_DOUBLE_EQ(P.length(2.0), 11.0);
  EXPECT_LT(distance(P.tangent(0.5), Vector3(0.6, 0.8, 0)), 1e-15);
  EXPECT_LT(distance(P.derivative(2.0, 1), Vector3(0, 0, 6)), 1e-15);
  EXPECT_EQ(P.curvature(0.5), 0.0);
  EXPECT_EQ(P.binormal(0.5), Vector3());
}

/// Points on a circle of radius R in the xy plane, at times = angles.
BezPath circleArc(double R, double Angle, int N) {
  std::vector<Vector3> Points;
  std::vector<double> Times;
  for (int I = 0; I < N; ++I) {
    double A = Angle * I / (N - 1);
    Points.push_back(Vector3(R * std::cos(A), R * std::sin(A), 0));
    Times.push_back(A);
  }
  return BezPath(Points, Times);
}

TEST(BezPath, CircleArcHasCurvatureOneOverR) {
  const double R = 2.0;
  // A cubic through 81 points of the arc: curvature within 1e-4 of 1/R.
  BezPath P = circleArc(R, Pi, 81);
  // Through the points at their times.
  EXPECT_LT(distance(P.position(Pi / 2), Vector3(0, R, 0)), 1e-12);
  for (double T : {0.8, Pi / 2, 2.3}) {
    EXPECT_NEAR(P.curvature(T), 1.0 / R, 1e-4) << "t = " << T;
    // The normal points at the centre, the binormal along +z.
    Vector3 ToCentre = unit_vector(Vector3() - P.position(T));
    EXPECT_LT(distance(P.normal(T), ToCentre), 1e-4);
    EXPECT_LT(distance(P.binormal(T), Vector3(0, 0, 1)), 1e-6);
    EXPECT_NEAR(dot(P.tangent(T), P.normal(T)), 0.0, 1e-12);
    EXPECT_NEAR(magnitude(P.tangent(T)), 1.0, 1e-14);
  }
  EXPECT_NEAR(P.length(), Pi * R, 1e-5);
  EXPECT_NEAR(P.length(Pi / 2), Pi * R / 2, 1e-5);
}

TEST(BezPath, ReParmArcLengthHasUnitSpeed) {
  // Uneven times: the original speed varies along the path.
  BezPath P({Vector3(0, 0, 0), Vector3(1, 2, 0), Vector3(3, 3, 1),
             Vector3(6, 1, 2), Vector3(7, -2, 2)},
            {0.0, 0.5, 2.0, 2.5, 4.0});
  oce::ArcLengthPath S = P.ReParmArcLength();
  EXPECT_DOUBLE_EQ(S.startTime(), 0.0);
  EXPECT_NEAR(S.endTime(), P.length(), 1e-9);
  for (double F : {0.1, 0.37, 0.5, 0.92}) {
    double Sv = F * S.endTime();
    EXPECT_NEAR(magnitude(S.derivative(Sv, 1)), 1.0, 1e-9);
    // The point at arc length s is where the base path has length s.
    double T = S.baseTime(Sv);
    // Two integrations of |r'| to 1e-10 each: equal to 1e-8 relative.
    EXPECT_NEAR(P.length(T), Sv, 1e-8 * S.endTime());
    EXPECT_LT(distance(S.position(Sv), P.position(T)), 1e-12);
    // Curvature does not depend on the parametrization.
    EXPECT_NEAR(S.curvature(Sv), P.curvature(T), 1e-6 * (1 + P.curvature(T)));
  }
  EXPECT_LT(distance(S.position(0), P.position(0)), 1e-12);
  EXPECT_LT(distance(S.position(S.endTime()), P.position(4.0)), 1e-9);
}

/// Eigen's interpolating spline of degree min(3, N - 1) through \p Points
/// at \p Times, its degree a run-time value, as BezPath once built it.
Eigen::Spline3d referenceSpline(const std::vector<Vector3> &Points,
                                const std::vector<double> &Times) {
  std::vector<double> Coordinates, Us;
  for (size_t I = 0; I < Points.size(); ++I) {
    for (int C = 0; C < 3; ++C)
      Coordinates.push_back(Points[I].eigen()(C));
    Us.push_back((Times[I] - Times.front()) / (Times.back() - Times.front()));
  }
  const auto N = static_cast<Eigen::Index>(Us.size());
  return Eigen::SplineFitting<Eigen::Spline3d>::Interpolate(
      Eigen::Map<const Eigen::Matrix3Xd>(Coordinates.data(), 3, N),
      std::min<Eigen::Index>(3, N - 1),
      Eigen::Map<const Eigen::RowVectorXd>(Us.data(), N));
}

TEST(BezPath, EveryDegreeIsEigensInterpolatingSpline) {
  // Cubics (4 points or more) have their degree in their type; fewer points
  // give degree 1 or 2. Each is the same curve as Eigen's spline of
  // run-time degree, position and derivatives 1 to 3 (zero beyond the
  // degree, where Eigen returns none).
  const std::vector<Vector3> All = {Vector3(0, 0, 0),  Vector3(1, 2, 0),
                                    Vector3(3, 3, 1),  Vector3(6, 1, 2),
                                    Vector3(7, -2, 2), Vector3(9, 0, -1)};
  const std::vector<double> AllTimes = {0.0, 0.5, 2.0, 2.5, 4.0, 4.5};
  for (size_t N = 2; N <= All.size(); ++N) {
    std::vector<Vector3> Points(All.begin(), All.begin() + N);
    std::vector<double> Times(AllTimes.begin(), AllTimes.begin() + N);
    BezPath P(Points, Times);
    Eigen::Spline3d Ref = referenceSpline(Points, Times);
    const double T0 = Times.front(), Span = Times.back() - T0;
    for (int I = 0; I <= 40; ++I) {
      const double T = T0 + Span * I / 40.0, U = (T - T0) / Span;
      const Eigen::Array3Xd D = Ref.derivatives(U, 3);
      EXPECT_LT((P.position(T).eigen() - D.col(0).matrix()).norm(), 1e-12)
          << N << " points, t = " << T;
      for (int K = 1; K <= 3; ++K) {
        const Eigen::Vector3d Expected =
            K < D.cols() ? Eigen::Vector3d(D.col(K) / std::pow(Span, K))
                         : Eigen::Vector3d::Zero();
        EXPECT_LT((P.derivative(T, K).eigen() - Expected).norm(),
                  1e-12 * (1 + Expected.norm()))
            << N << " points, order " << K << ", t = " << T;
      }
    }
  }
}

TEST(Paths, BadInputIsAnError) {
  EXPECT_THROW(LinPath({Vector3()}), oce::Error);
  EXPECT_THROW(LinPath({Vector3(), Vector3(1, 0, 0)}, {0.0, 0.0}), oce::Error);
  EXPECT_THROW(BezPath({Vector3(), Vector3(1, 0, 0)}, {0.0}), oce::Error);
  LinPath P({Vector3(), Vector3(1, 0, 0)});
  EXPECT_THROW(P.position(2.0), oce::Error);
  LinPath Still({Vector3(), Vector3()});
  EXPECT_THROW(Still.curvature(0.5), oce::Error);
  EXPECT_THROW(Still.ReParmArcLength(), oce::Error);
}

} // namespace
