//===- oce/structuring/CedPath.h - A path read from a curve file -*- C++
//-*-===//
//
// Layer 5 (thesis §7.2.3): `CedPath cpath("initpath.ced")` reads a curve
// drawn in a curve editor, the starting guess of the §8.2 program. The file
// is text: one point per line, `x y z` (reached at times 0, 1, 2, ...) or
// `t x y z`; blank lines and `#` comments are skipped. The path is the C2
// cubic through the points (a BezPath); errors name the file and line.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_CEDPATH_H
#define OCE_STRUCTURING_CEDPATH_H

#include "oce/structuring/Path.h"

#include <string>
#include <vector>

namespace oce {

/// The points and times of a curve file.
struct CurveFile {
  std::vector<Vector3> Points;
  std::vector<double> Times;
};

/// Reads \p FileName (see above); throws oce::Error with file:line and what
/// is wrong.
CurveFile readCurveFile(const std::string &FileName);

class CedPath : public BezPath {
public:
  explicit CedPath(const std::string &FileName);
  /// The points as read.
  const std::vector<Vector3> &points() const { return Points; }
  std::unique_ptr<GenericPath> clone() const override {
    return std::make_unique<CedPath>(*this);
  }
  std::string typeName() const override { return "CedPath"; }

private:
  explicit CedPath(CurveFile F);
  std::vector<Vector3> Points;
};

} // namespace oce

#endif // OCE_STRUCTURING_CEDPATH_H
