//===- Describe.h - Values in the words of the runtime's messages ---------===//
//
// Private to the runtime's sources: how an error message writes a matrix's
// shape or a point, the same in every file that says one.
//
//===----------------------------------------------------------------------===//

#ifndef OCE_SRC_CORE_DESCRIBE_H
#define OCE_SRC_CORE_DESCRIBE_H

#include "oce/structuring/Vector3.h"

#include <Eigen/Core>

#include <sstream>
#include <string>

namespace oce::detail {

/// "3x4".
inline std::string shape(Eigen::Index Rows, Eigen::Index Cols) {
  return std::to_string(Rows) + "x" + std::to_string(Cols);
}

/// "(1, 2.5, -3)": six significant digits.
inline std::string str(const Vector3 &V) {
  std::ostringstream S;
  S.precision(6);
  S << "(" << V.x() << ", " << V.y() << ", " << V.z() << ")";
  return S.str();
}

} // namespace oce::detail

#endif // OCE_SRC_CORE_DESCRIBE_H
