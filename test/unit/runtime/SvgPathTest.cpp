//===- SvgPathTest.cpp - Paths from SVG path data -------------------------===//

#include "oce/structuring/SvgPath.h"
#include "oce/core/Error.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

using oce::Vector3;

using oce::testing::distance;

TEST(SvgPath, LinesAreExactAndTheirLengthsToo) {
  oce::BezierSplinePath P = oce::parseSvgPathData("M0,0 L3,4 h3 v-4");
  EXPECT_EQ(P.segments(), 3u);
  EXPECT_LT(distance(P.position(0.5), Vector3(1.5, 2, 0)), 1e-15);
  EXPECT_LT(distance(P.position(2.0), Vector3(6, 4, 0)), 1e-15);
  EXPECT_LT(distance(P.position(3.0), Vector3(6, 0, 0)), 1e-15);
  // Integrated (to 1e-10 per step), not summed: equal to 1e-8 relative.
  EXPECT_NEAR(P.length(), 5 + 3 + 4, 1e-8 * 12);
  EXPECT_NEAR(P.curvature(0.5), 0.0, 1e-15);
}

TEST(SvgPath, RelativeCommandsAndImplicitRepeats) {
  // After m, further pairs are relative lines; 1e1 and -.5 are numbers.
  oce::BezierSplinePath P = oce::parseSvgPathData("m1 1 2 0 0 2 l-.5 0 1e1,0");
  EXPECT_LT(distance(P.position(1.0), Vector3(3, 1, 0)), 1e-15);
  EXPECT_LT(distance(P.position(2.0), Vector3(3, 3, 0)), 1e-15);
  EXPECT_LT(distance(P.position(4.0), Vector3(12.5, 3, 0)), 1e-15);
}

TEST(SvgPath, CurvesQuadraticsAndReflections) {
  // A quadratic from (0,0) to (2,0) with control (1,1) passes (1, 0.5).
  oce::BezierSplinePath Q = oce::parseSvgPathData("M0 0 Q1 1 2 0");
  EXPECT_LT(distance(Q.position(0.5), Vector3(1, 0.5, 0)), 1e-15);
  // T reflects the control: the next hump goes down, through (3, -0.5).
  oce::BezierSplinePath T = oce::parseSvgPathData("M0 0 Q1 1 2 0 T4 0");
  EXPECT_LT(distance(T.position(1.5), Vector3(3, -0.5, 0)), 1e-15);
  // S reflects the second control of the previous cubic: smooth joints.
  oce::BezierSplinePath S = oce::parseSvgPathData("M0 0 C0 1 1 2 2 2 S4 3 4 4");
  EXPECT_LT(distance(S.tangent(1.0 - 1e-12), S.tangent(1.0)), 1e-9);
  // The standard 4-segment Bezier circle (k = 0.5523): radius 1 to 3e-4,
  // curvature close to 1.
  oce::BezierSplinePath C = oce::parseSvgPathData(
      "M1 0 C1 .5523 .5523 1 0 1 C-.5523 1 -1 .5523 -1 0 "
      "C-1 -.5523 -.5523 -1 0 -1 C.5523 -1 1 -.5523 1 0 Z");
  EXPECT_EQ(C.segments(), 4u);
  for (double T : {0.25, 0.5, 1.3, 3.9}) {
    EXPECT_NEAR(magnitude(C.position(T)), 1.0, 3e-4);
    EXPECT_NEAR(C.curvature(T), 1.0, 2e-2);
  }
  EXPECT_NEAR(C.length(), 2 * 3.14159265358979, 2e-3);
}

TEST(SvgPath, SmoothCurvesReflectOnlyTheirOwnKind) {
  // SVG 1.1, 8.3.6 and 8.3.7: S reflects the control of a previous C or S,
  // T that of a previous Q or T; after any other command the reflected
  // control is the current point. S after Q: first control (2, 0), so at
  // u = 1/2 the cubic (2,0) (2,0) (3,1) (4,0) is at (2.625, 0.375).
  oce::BezierSplinePath SQ = oce::parseSvgPathData("M0 0 Q1 1 2 0 S3 1 4 0");
  EXPECT_LT(distance(SQ.position(1.5), Vector3(2.625, 0.375, 0)), 1e-15);
  // T after C: control (2, 0); the quadratic (2,0) (2,0) (4,0) lies on the
  // x axis and is at (2.5, 0) for u = 1/2.
  oce::BezierSplinePath TC = oce::parseSvgPathData("M0 0 C0 1 1 1 2 0 T4 0");
  EXPECT_LT(distance(TC.position(1.5), Vector3(2.5, 0, 0)), 1e-15);
}

TEST(SvgPath, CloseGoesBackToTheStart) {
  oce::BezierSplinePath P = oce::parseSvgPathData("M0 0 L1 0 L1 1 Z M5 5");
  EXPECT_EQ(P.segments(), 3u);
  EXPECT_LT(distance(P.position(3.0), Vector3(0, 0, 0)), 1e-15);
}

TEST(SvgPath, ReadsAnSvgDocument) {
  const char *Name = "svgpath_test_drawing.svg";
  {
    std::ofstream Out(Name);
    Out << "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\">"
           "\n  <path id=\"route\" style=\"fill:none\"\n        d=\"M 0,0 C "
           "10,0 "
           "20,10 20,20\" />\n</svg>\n";
  }
  oce::BezierSplinePath P = oce::readSvgPath(Name);
  std::remove(Name);
  EXPECT_LT(distance(P.position(1.0), Vector3(20, 20, 0)), 1e-15);
  EXPECT_LT(distance(P.tangent(0.0), Vector3(1, 0, 0)), 1e-15);
  EXPECT_THROW(oce::readSvgPath("no-such-file.svg"), oce::Error);
}

constexpr double Pi = 3.14159265358979323846;

/// The largest | |q - C| / R - 1 | over the path, densely sampled, with q the
/// path's point taken back to the unit circle of the ellipse (centre C,
/// radii Rx, Ry, x axis turned by Phi) it approximates.
double largestRadialError(const oce::BezierSplinePath &P, Vector3 C, double Rx,
                          double Ry, double Phi = 0) {
  double Worst = 0;
  const int Samples = 4000;
  for (int I = 0; I <= Samples; ++I) {
    Vector3 D = P.position(P.endTime() * I / Samples) - C;
    double U = (std::cos(Phi) * D.x() + std::sin(Phi) * D.y()) / Rx;
    double V = (-std::sin(Phi) * D.x() + std::cos(Phi) * D.y()) / Ry;
    Worst = std::max(Worst, std::abs(std::hypot(U, V) - 1));
  }
  return Worst;
}

TEST(SvgPath, QuarterCircleIsOneCubicWithinTheStandardError) {
  // A quarter circle of radius 3 about (1, 2): one cubic, ends exact, the
  // middle on the circle (where k = 4/3 tan(h/4) comes from), and between
  // them at most 2.7e-4 R off: the standard approximation's figure.
  oce::BezierSplinePath Q = oce::parseSvgPathData("M4 2 A3 3 0 0 1 1 5");
  ASSERT_EQ(Q.segments(), 1u);
  EXPECT_LT(distance(Q.position(0), Vector3(4, 2, 0)), 1e-15);
  EXPECT_LT(distance(Q.position(1), Vector3(1, 5, 0)), 1e-15);
  Vector3 Mid(1 + 3 * std::sqrt(0.5), 2 + 3 * std::sqrt(0.5), 0);
  EXPECT_LT(distance(Q.position(0.5), Mid), 1e-14);
  double E = largestRadialError(Q, Vector3(1, 2, 0), 3, 3);
  EXPECT_GT(E, 2.7e-4);
  EXPECT_LT(E, 2.75e-4);
  // Leaves along the tangent: at (4, 2), going +y (sweep 1: increasing
  // angle in SVG's axes).
  EXPECT_LT(distance(Q.tangent(0), Vector3(0, 1, 0)), 1e-15);
}

TEST(SvgPath, SemicircleLiesOnItsCircleAndIsPiRLong) {
  // Sweep 1 from (0,0) to (10,0): increasing angle, through (5, -5).
  oce::BezierSplinePath P = oce::parseSvgPathData("M0 0 A5 5 0 0 1 10 0");
  ASSERT_EQ(P.segments(), 2u);
  EXPECT_LT(distance(P.position(1), Vector3(5, -5, 0)), 1e-14);
  EXPECT_LT(distance(P.position(2), Vector3(10, 0, 0)), 1e-15);
  EXPECT_LT(largestRadialError(P, Vector3(5, 0, 0), 5, 5), 2.75e-4);
  // The two cubics are 1.40e-4 relative longer than the half circle (they
  // lie outside it, by 1.4e-4 R on average).
  EXPECT_NEAR(P.length() / (5 * Pi) - 1, 1.403e-4, 0.005e-4);
  // Tangent continuity at the joint. The curvature is the figure that
  // suffers most: from 0.9786 / R at the ends of a 90-degree cubic to
  // 1.0080 / R between them.
  EXPECT_LT(distance(P.tangent(1 - 1e-12), P.tangent(1)), 1e-9);
  double KMin = 1, KMax = 0;
  for (int I = 0; I <= 200; ++I) {
    double K = 5 * P.curvature(2.0 * I / 200);
    KMin = std::min(KMin, K);
    KMax = std::max(KMax, K);
  }
  EXPECT_NEAR(KMin, 0.97855, 1e-5);
  EXPECT_NEAR(KMax, 1.00800, 1e-5);
}

TEST(SvgPath, ArcFlagsPickOneOfTheFourArcs) {
  // From (0,0) to (10,0) with radius sqrt(50): centres (5, 5) and (5, -5);
  // a small arc of 90 degrees or a large one of 270. The middle of each
  // (t at half its cubics) lies on the circle exactly.
  const double R = std::sqrt(50.0);
  struct Case {
    const char *Flags;
    size_t Segments;
    Vector3 Centre, Middle;
  } Cases[] = {
      {"0 1", 1, Vector3(5, 5, 0), Vector3(5, 5 - R, 0)},
      {"1 1", 3, Vector3(5, -5, 0), Vector3(5, -5 - R, 0)},
      {"0 0", 1, Vector3(5, -5, 0), Vector3(5, -5 + R, 0)},
      {"1 0", 3, Vector3(5, 5, 0), Vector3(5, 5 + R, 0)},
  };
  for (const Case &C : Cases) {
    oce::BezierSplinePath P = oce::parseSvgPathData(
        std::string("M0 0 A7.0710678118654755 7.0710678118654755 0 ") +
        C.Flags + " 10 0");
    EXPECT_EQ(P.segments(), C.Segments) << C.Flags;
    EXPECT_LT(distance(P.position(P.endTime() / 2), C.Middle), 1e-13)
        << C.Flags;
    EXPECT_LT(largestRadialError(P, C.Centre, R, R), 2.75e-4) << C.Flags;
  }
}

TEST(SvgPath, RotatedEllipticalArc) {
  // The ellipse about (2, 1) with radii 4 and 2, its x axis at 30 degrees:
  // from its point at parameter 0 to the one at 120 degrees (sweep 1, small).
  const double Phi = Pi / 6;
  auto On = [&](double Theta) {
    double Ex = 4 * std::cos(Theta), Ey = 2 * std::sin(Theta);
    return Vector3(2 + std::cos(Phi) * Ex - std::sin(Phi) * Ey,
                   1 + std::sin(Phi) * Ex + std::cos(Phi) * Ey, 0);
  };
  Vector3 A = On(0), B = On(2 * Pi / 3);
  char D[200];
  std::snprintf(D, sizeof D, "M%.17g %.17g A4 2 30 0 1 %.17g %.17g", A.x(),
                A.y(), B.x(), B.y());
  oce::BezierSplinePath P = oce::parseSvgPathData(D);
  ASSERT_EQ(P.segments(), 2u);
  EXPECT_LT(distance(P.position(1), On(Pi / 3)), 1e-13); // the joint
  EXPECT_LT(distance(P.position(0.5), On(Pi / 6)), 1e-13);
  EXPECT_LT(largestRadialError(P, Vector3(2, 1, 0), 4, 2, Phi), 2.75e-4);
  // The other way round (sweep 0) is the rest of the ellipse: 240 degrees.
  std::snprintf(D, sizeof D, "M%.17g %.17g A4 2 30 1 0 %.17g %.17g", A.x(),
                A.y(), B.x(), B.y());
  oce::BezierSplinePath Rest = oce::parseSvgPathData(D);
  EXPECT_EQ(Rest.segments(), 3u);
  EXPECT_LT(distance(Rest.position(1.5), On(-2 * Pi / 3)), 1e-13);
}

TEST(SvgPath, ArcRadiiTooSmallAreScaledUp) {
  // F.6.6: radius 1 cannot reach from (0,0) to (10,0); scaled to 5, it is
  // the half circle through (5, -5).
  oce::BezierSplinePath C = oce::parseSvgPathData("M0 0 A1 1 0 0 1 10 0");
  EXPECT_LT(distance(C.position(1), Vector3(5, -5, 0)), 1e-14);
  // Radii 2 and 1 keep their ratio: 5 and 2.5, the half ellipse through
  // (5, -2.5). Negative radii count as their absolute value.
  oce::BezierSplinePath E = oce::parseSvgPathData("M0 0 A-2 1 0 0 1 10 0");
  EXPECT_LT(distance(E.position(1), Vector3(5, -2.5, 0)), 1e-14);
  EXPECT_LT(largestRadialError(E, Vector3(5, 0, 0), 5, 2.5), 2.75e-4);
}

TEST(SvgPath, ArcsWithZeroRadiusOrNoLengthAreLinesOrNothing) {
  oce::BezierSplinePath L = oce::parseSvgPathData("M0 0 A0 5 0 0 1 10 0");
  ASSERT_EQ(L.segments(), 1u);
  EXPECT_LT(distance(L.position(0.5), Vector3(5, 0, 0)), 1e-15);
  EXPECT_NEAR(L.curvature(0.3), 0.0, 1e-15);
  // F.6.2: an arc ending where it starts is omitted.
  oce::BezierSplinePath N = oce::parseSvgPathData("M0 0 L1 0 A5 5 0 0 1 1 0");
  EXPECT_EQ(N.segments(), 1u);
}

TEST(SvgPath, RelativeArcsRepeatsAndCompactFlags) {
  oce::BezierSplinePath R = oce::parseSvgPathData("M10 10 a5 5 0 0 1 10 0");
  EXPECT_LT(distance(R.position(1), Vector3(15, 5, 0)), 1e-14);
  EXPECT_LT(distance(R.position(2), Vector3(20, 10, 0)), 1e-15);
  // Implicit repeat: a second arc, from (10, 0) on to (20, 0).
  oce::BezierSplinePath Two =
      oce::parseSvgPathData("M0 0 A5 5 0 0 1 10 0 5 5 0 0 1 20 0");
  ASSERT_EQ(Two.segments(), 4u);
  EXPECT_LT(distance(Two.position(3), Vector3(15, -5, 0)), 1e-14);
  // Flags need no separators: "00" is large 0, sweep 0, and "001 1" is
  // the flags and then x = 1. From (0,0) to (1,1) with radius 1, sweep 0,
  // small: the quarter about (1, 0), through (1 - sqrt(1/2), sqrt(1/2)).
  Vector3 Mid(1 - std::sqrt(0.5), std::sqrt(0.5), 0);
  for (const char *D :
       {"M0 0 a1,1 0 00 1,1", "M0 0 a1 1 0 001 1", "M0,0a1,1,0,0,0,1,1"}) {
    oce::BezierSplinePath P = oce::parseSvgPathData(D);
    ASSERT_EQ(P.segments(), 1u) << D;
    EXPECT_LT(distance(P.position(0.5), Mid), 1e-15) << D;
    EXPECT_LT(distance(P.position(1), Vector3(1, 1, 0)), 1e-15) << D;
  }
  // A smooth curve after an arc reflects nothing: S starts along the
  // current point's own control, the current point.
  oce::BezierSplinePath S = oce::parseSvgPathData("M0 0 A5 5 0 0 1 10 0 S20 0 "
                                                  "20 0");
  EXPECT_LT(distance(S.position(2.5), Vector3(15, 0, 0)), 1e-14);
}

TEST(SvgPath, MalformedArcsSayWhatAndWhere) {
  auto Message = [](const char *D) {
    try {
      oce::parseSvgPathData(D);
    } catch (const oce::Error &E) {
      return std::string(E.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(Message("M0 0 A5 5 0 2 1 10 0"),
            "SVG path data: the arc's large-arc flag must be 0 or 1, not '2' "
            "(at offset 12)");
  EXPECT_EQ(Message("M0 0 A5 5 0 0 -1 10 0"),
            "SVG path data: the arc's sweep flag must be 0 or 1, not '-' (at "
            "offset 14)");
  EXPECT_EQ(Message("M0 0 A5 5 0 0 1 10"),
            "SVG path data: expected a number (the arc's end y) (at offset "
            "18)");
  EXPECT_EQ(Message("M0 0 A5 5 0"),
            "SVG path data: expected the arc's large-arc flag (0 or 1) (at "
            "offset 11)");
  EXPECT_EQ(Message("M0 0 A5,x"),
            "SVG path data: expected a number (the arc's ry) (at offset 8)");
  EXPECT_EQ(Message("M0 0 a"),
            "SVG path data: expected a number (the arc's rx) (at offset 6)");
}

TEST(SvgPath, BadDataIsAnErrorWithItsOffset) {
  try {
    oce::parseSvgPathData("M0 0 L1 x");
    FAIL();
  } catch (const oce::Error &E) {
    EXPECT_NE(std::string(E.what()).find("expected a number (at offset 8)"),
              std::string::npos)
        << E.what();
  }
  EXPECT_THROW(oce::parseSvgPathData("0 0 L 1 1"), oce::Error);
  EXPECT_THROW(oce::parseSvgPathData("M0 0"), oce::Error);
  EXPECT_THROW(oce::parseSvgPathData("M0 0 L1 1 M2 2 L3 3"), oce::Error);
  EXPECT_THROW(oce::parseSvgPathData("M0 0 K1 1"), oce::Error);
}

} // namespace
