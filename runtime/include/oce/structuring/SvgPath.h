//===- oce/structuring/SvgPath.h - Paths from SVG path data -----*- C++ -*-===//
//
// Curves drawn in any vector editor (Inkscape, Illustrator, a browser) are
// SVG path data: "M 0 0 C 10 0 20 10 20 20 L 40 20 Z". BezierSplinePath is
// the piecewise cubic Bezier curve such data describe (lines and quadratic
// segments raised to cubics exactly, elliptical arcs approximated by cubics
// of at most 90 degrees each), segment i on t in [i, i+1], in the plane
// z = 0 with SVG's own x and y.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_SVGPATH_H
#define OCE_STRUCTURING_SVGPATH_H

#include "oce/structuring/Path.h"

#include <array>
#include <string>
#include <vector>

namespace oce {

/// Piecewise cubic Bezier curve from its control points: segment i has
/// points P[3i], P[3i+1], P[3i+2], P[3i+3] and covers t in [i, i+1].
class BezierSplinePath : public GenericPath {
public:
  explicit BezierSplinePath(std::vector<Vector3> ControlPoints);
  Vector3 position(double T) const override;
  Vector3 derivative(double T, int K) const override;
  /// Adds up the segments (|r'| may jump at their joints).
  double length(double T) const override;
  using GenericPath::length;
  std::unique_ptr<GenericPath> clone() const override {
    return std::make_unique<BezierSplinePath>(*this);
  }
  std::string typeName() const override { return "BezierSplinePath"; }
  size_t segments() const { return (P.size() - 1) / 3; }

private:
  std::vector<Vector3> P;
};

/// Parses SVG path data (the 'd' attribute): M, L, H, V, C, S, Q, T, A, Z
/// and their relative forms. Only the first subpath is taken. An elliptical
/// arc (A rx ry x-axis-rotation large-arc-flag sweep-flag x y) follows the
/// SVG 1.1 implementation notes (F.6.5, F.6.6: radii too small are scaled
/// up, a zero radius draws a line) and becomes ceil(|sweep| / 90 degrees)
/// cubics with controls at 4/3 tan(h/4) of the radius along the tangents:
/// off the ellipse by at most 2.7e-4 of its larger radius. Errors name the
/// offending character's offset.
BezierSplinePath parseSvgPathData(const std::string &Data);

/// Reads a file holding either path data or an SVG document, whose first
/// <path d="..."> is taken.
BezierSplinePath readSvgPath(const std::string &FileName);

} // namespace oce

#endif // OCE_STRUCTURING_SVGPATH_H
