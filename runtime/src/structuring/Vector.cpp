//===- Vector.cpp - Vector and the shape checks of expressions ------------===//
//
// The error paths of the header templates live here, out of line: the
// checks inline to a comparison and a call, and the messages are built only
// when something is wrong.
//
//===----------------------------------------------------------------------===//

#include "oce/structuring/Vector.h"

#include "core/Describe.h"

#include "oce/core/Error.h"
#include "oce/structuring/ExpressionCheck.h"

#include <string>

namespace oce {

namespace {
using detail::shape;
} // namespace

namespace detail {

void shapeMismatch(const char *Who, const char *What, Eigen::Index Rows1,
                   Eigen::Index Cols1, Eigen::Index Rows2, Eigen::Index Cols2) {
  throw Error(std::string(Who) + ": " + What + " of a " + shape(Rows1, Cols1) +
              " and a " + shape(Rows2, Cols2) + " operand");
}

void blockOutside(const char *Who, Eigen::Index StartRow, Eigen::Index StartCol,
                  Eigen::Index Rows, Eigen::Index Cols, Eigen::Index MatrixRows,
                  Eigen::Index MatrixCols) {
  throw Error(std::string(Who) + ": a " + shape(Rows, Cols) +
              " block (row, column, segment) at (" + std::to_string(StartRow) +
              ", " + std::to_string(StartCol) + ") is outside a " +
              shape(MatrixRows, MatrixCols) + " matrix");
}

void notAVector(const char *Who, Eigen::Index Rows, Eigen::Index Cols) {
  throw Error(std::string(Who) + ": needs a vector (one column or one row), " +
              "not a " + shape(Rows, Cols) + " matrix");
}

void sizeMismatch(const char *Who, Eigen::Index Size1, Eigen::Index Size2) {
  throw Error(std::string(Who) + ": the vectors have " + std::to_string(Size1) +
              " and " + std::to_string(Size2) + " components");
}

void notThreeComponents(const char *Who, Eigen::Index Rows, Eigen::Index Cols) {
  throw Error(std::string(Who) +
              ": needs vectors of 3 components, one operand is " +
              shape(Rows, Cols));
}

void indexOutside(const char *Who, Eigen::Index Index, Eigen::Index Size) {
  throw Error(std::string(Who) + ": index " + std::to_string(Index) +
              " is outside a vector of " + std::to_string(Size) +
              " components");
}

Eigen::Index checkedSize(const char *Who, Eigen::Index Size) {
  if (Size < 0)
    throw Error(std::string(Who) + ": negative size " + std::to_string(Size));
  return Size;
}

} // namespace detail

Vector::Vector(std::initializer_list<double> Values)
    : Base(static_cast<Eigen::Index>(Values.size())) {
  Eigen::Index I = 0;
  for (double V : Values)
    coeffRef(I++) = V;
}

} // namespace oce
