//===- SvgPathTest.cpp - Paths from SVG path data -------------------------===//

#include "oce/structuring/SvgPath.h"
#include "oce/core/Error.h"

#include "VectorTesting.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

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

TEST(SvgPath, BadDataIsAnErrorWithItsOffset) {
  try {
    oce::parseSvgPathData("M0 0 A 5 5 0 0 1 10 10");
    FAIL();
  } catch (const oce::Error &E) {
    EXPECT_NE(std::string(E.what()).find("arcs ('A') are not read yet"),
              std::string::npos)
        << E.what();
  }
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
