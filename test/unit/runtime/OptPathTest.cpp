//===- OptPathTest.cpp - Paths optimised around obstacles, curve files ----===//
//
// The reference: the shortest path from A to B around a disc is a tangent,
// an arc of the circle and a tangent. From (-d, 0) to (d, 0) around the
// unit circle at the origin: 2 sqrt(d^2 - 1) + (pi - 2 acos(1 / d)).

#include "oce/approaches/OptPath.h"
#include "oce/structuring/CedPath.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

using oce::Obstacle, oce::OptPath, oce::OptPathOptions, oce::Vector3;

/// A post of radius 1 through the origin, along z: the disc in the plane.
Obstacle post() {
  return Obstacle::cylinder(Vector3(0, 0, 0), Vector3(0, 0, 1), 1.0);
}

/// From (-2, 0, 0) to (2, 0, 0) over the top: a first guess that clears it.
oce::LinPath overTheTop() {
  return oce::LinPath({Vector3(-2, 0, 0), Vector3(0, 1.6, 0), Vector3(2, 0, 0)},
                      {0.0, 1.0, 2.0});
}

double aroundTheDisc(double D) {
  return 2 * std::sqrt(D * D - 1) + (M_PI - 2 * std::acos(1 / D));
}

TEST(OptPath, ShortestPathAroundADiscConvergesToTheClosedForm) {
  const double Exact = aroundTheDisc(2.0); // 4.5113...
  double Previous = 1.0;
  for (int N : {20, 40}) {
    OptPathOptions O;
    O.Points = N;
    OptPath P(overTheTop(), {post()}, O);
    double Error = std::fabs(P.polygonLength() - Exact) / Exact;
    EXPECT_LT(Error, Previous) << N << " points";
    Previous = Error;
    EXPECT_GE(P.smallestClearance(), -1e-7) << N << " points";
    // Evenly spaced: every segment within 1 % of the mean.
    double Mean = P.polygonLength() / (N + 1);
    for (size_t I = 1; I < P.points().size(); ++I)
      EXPECT_NEAR(magnitude(P.points()[I] - P.points()[I - 1]), Mean,
                  0.01 * Mean);
    std::printf("OptPath around the disc, %d points: length %.6f, exact "
                "%.6f, relative error %.2e\n",
                N, P.polygonLength(), Exact, Error);
  }
  EXPECT_LT(Previous, 5e-4); // second order: 8.8e-4, 2.4e-4 (80: 6.0e-5)
}

TEST(OptPath, KeepsTheEndsAndTheTimeSpan) {
  OptPath P(overTheTop(), post());
  EXPECT_EQ(P.startTime(), 0.0);
  EXPECT_EQ(P.endTime(), 2.0);
  EXPECT_LT(magnitude(P.position(0.0) - Vector3(-2, 0, 0)), 1e-12);
  EXPECT_LT(magnitude(P.position(2.0) - Vector3(2, 0, 0)), 1e-12);
  EXPECT_GT(P.position(1.0).y(), 0.99); // over the top, as started
}

TEST(OptPath, CurvatureBoundIsHonouredAndCostsLength) {
  OptPathOptions Free, Bounded;
  Free.Points = Bounded.Points = 40;
  Bounded.MaxCurvature = 0.6; // gentler than the circle's 1
  OptPath F(overTheTop(), {post()}, Free);
  OptPath B(overTheTop(), {post()}, Bounded);
  EXPECT_GT(F.largestCurvature(), 0.9);
  EXPECT_LE(B.largestCurvature(), 0.6 * (1 + 1e-6));
  EXPECT_GT(B.polygonLength(), F.polygonLength() + 1e-3);
  EXPECT_GE(B.smallestClearance(), -1e-7);
}

TEST(OptPath, ThreeSpheresInSpaceWithClearance) {
  // The thesis's form: path2(path1, obstacle1, obstacle2, obstacle3).
  oce::LinPath Start({Vector3(0, 0, 0), Vector3(2, 1.5, 0.5), Vector3(4, 0, 0)},
                     {0.0, 1.0, 2.0});
  Obstacle O1(Vector3(1, 0.2, 0), 0.4), O2(Vector3(2, -0.1, 0.1), 0.5),
      O3(Vector3(3, 0.3, -0.1), 0.4);
  OptPath P(Start, O1, O2, O3);
  EXPECT_GE(P.smallestClearance(), -1e-7);
  EXPECT_LT(P.polygonLength(), Start.length());
  EXPECT_GT(P.polygonLength(), 4.0);      // longer than the straight line
  for (double T = 0; T <= 2.0; T += 0.01) // the cubic through the points too
    for (const Obstacle &O : P.obstacles())
      EXPECT_GE(O.distance(P.position(T)), -1e-3) << "t = " << T;
}

TEST(OptPath, AnEndInsideAnObstacleIsAnError) {
  oce::LinPath Start({Vector3(0, 0, 0), Vector3(4, 0, 0)});
  try {
    OptPath P(Start, Obstacle(Vector3(0, 0, 0), 0.5));
    FAIL() << "no error";
  } catch (const oce::Error &E) {
    EXPECT_NE(std::string(E.what()).find("inside an obstacle"),
              std::string::npos)
        << E.what();
  }
  EXPECT_THROW(Obstacle(Vector3(), -1.0), oce::Error);
  EXPECT_THROW(Obstacle::cylinder(Vector3(), Vector3(), 1.0), oce::Error);
}

std::string writeFile(const std::string &Name, const std::string &Text) {
  std::string Path = ::testing::TempDir() + Name;
  std::ofstream(Path) << Text;
  return Path;
}

TEST(CedPath, ReadsPointsWithOrWithoutTimes) {
  oce::CedPath A(writeFile("a.ced", "# a curve\n0 0 0\n1 2 0  # second\n\n"
                                    "3 2 1\n"));
  ASSERT_EQ(A.points().size(), 3u);
  EXPECT_EQ(A.startTime(), 0.0);
  EXPECT_EQ(A.endTime(), 2.0);
  EXPECT_LT(magnitude(A.position(1.0) - Vector3(1, 2, 0)), 1e-12);
  oce::CedPath B(writeFile("b.ced", "0.5 0 0 0\n1.5 1 0 0\n4 2 0 0\n"));
  EXPECT_EQ(B.startTime(), 0.5);
  EXPECT_EQ(B.endTime(), 4.0);
  EXPECT_LT(magnitude(B.position(1.5) - Vector3(1, 0, 0)), 1e-12);
}

TEST(CedPath, BadFilesSayWhereAndWhat) {
  struct Case {
    const char *Text, *Expected;
  } Cases[] = {
      {"0 0 0\n1 1\n", "bad.ced:2: expected 'x y z' or 't x y z', found 2"},
      {"0 0 0\n1 1 x\n", "bad.ced:2: expected numbers"},
      {"0 0 0 0\n1 1 1\n", "bad.ced:2: every line has 4 numbers, this one 3"},
      {"1 0 0 0\n1 1 1 1\n", "bad.ced:2: times must increase"},
      {"0 0 0\n", "has 1 points; a path needs at least 2"},
      {"0 0 0\n1e999 1 1\n", "bad.ced:2: expected numbers"}, // overflow
  };
  for (const Case &C : Cases) {
    std::string File = writeFile("bad.ced", C.Text);
    try {
      oce::CedPath P(File);
      ADD_FAILURE() << "no error for: " << C.Text;
    } catch (const oce::Error &E) {
      EXPECT_NE(std::string(E.what()).find(C.Expected), std::string::npos)
          << E.what();
    }
  }
  EXPECT_THROW(oce::CedPath("no/such/file.ced"), oce::Error);
}

} // namespace
