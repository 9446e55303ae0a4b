//===- CedPath.cpp - A path read from a curve file ------------------------===//

#include "oce/structuring/CedPath.h"
#include "oce/core/Error.h"

#include <fstream>
#include <sstream>

namespace oce {

CurveFile readCurveFile(const std::string &FileName) {
  std::ifstream In(FileName);
  if (!In)
    throw Error("CedPath: cannot open '" + FileName + "'");
  CurveFile F;
  std::string Line;
  int Columns = 0;
  for (int No = 1; std::getline(In, Line); ++No) {
    std::string Where = FileName + ":" + std::to_string(No) + ": ";
    Line = Line.substr(0, Line.find('#'));
    std::istringstream S(Line);
    std::vector<double> V;
    double X;
    while (S >> X) // 'nan', 'inf' and out-of-range numbers fail here
      V.push_back(X);
    if (!S.eof())
      throw Error("CedPath: " + Where + "expected numbers, found '" + Line +
                  "'");
    if (V.empty())
      continue;
    if (V.size() != 3 && V.size() != 4)
      throw Error("CedPath: " + Where + "expected 'x y z' or 't x y z', " +
                  "found " + std::to_string(V.size()) + " numbers");
    if (Columns && static_cast<int>(V.size()) != Columns)
      throw Error("CedPath: " + Where + "every line has " +
                  std::to_string(Columns) + " numbers, this one " +
                  std::to_string(V.size()));
    Columns = static_cast<int>(V.size());
    double T = Columns == 4 ? V[0] : static_cast<double>(F.Points.size());
    if (!F.Times.empty() && !(T > F.Times.back()))
      throw Error("CedPath: " + Where + "times must increase (" +
                  std::to_string(T) + " after " +
                  std::to_string(F.Times.back()) + ")");
    size_t O = Columns == 4 ? 1 : 0;
    F.Points.push_back(Vector3(V[O], V[O + 1], V[O + 2]));
    F.Times.push_back(T);
  }
  if (F.Points.size() < 2)
    throw Error("CedPath: '" + FileName + "' has " +
                std::to_string(F.Points.size()) +
                " points; a path needs at least 2");
  return F;
}

CedPath::CedPath(const std::string &FileName)
    : CedPath(readCurveFile(FileName)) {}

CedPath::CedPath(CurveFile F)
    : BezPath(F.Points, F.Times), Points(std::move(F.Points)) {}

} // namespace oce
