//===- SvgPath.cpp - Paths from SVG path data -----------------------------===//

#include "oce/structuring/SvgPath.h"
#include "oce/core/Error.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace oce {

BezierSplinePath::BezierSplinePath(std::vector<Vector3> ControlPoints)
    : GenericPath(0.0, ControlPoints.size() >= 4
                           ? static_cast<double>((ControlPoints.size() - 1) / 3)
                           : 1.0),
      P(std::move(ControlPoints)) {
  if (P.size() < 4 || (P.size() - 1) % 3 != 0)
    throw Error("BezierSplinePath: 3n + 1 control points (n >= 1), not " +
                std::to_string(P.size()));
}

Vector3 BezierSplinePath::position(double T) const {
  checkTime(T);
  size_t I = std::min(static_cast<size_t>(std::max(0.0, T)), segments() - 1);
  double U = T - static_cast<double>(I), V = 1 - U;
  const Vector3 *Q = &P[3 * I];
  return (V * V * V) * Q[0] + (3 * V * V * U) * Q[1] + (3 * V * U * U) * Q[2] +
         (U * U * U) * Q[3];
}

Vector3 BezierSplinePath::derivative(double T, int K) const {
  checkTime(T);
  size_t I = std::min(static_cast<size_t>(std::max(0.0, T)), segments() - 1);
  double U = T - static_cast<double>(I), V = 1 - U;
  const Vector3 *Q = &P[3 * I];
  switch (K) {
  case 1:
    return (3 * V * V) * (Q[1] - Q[0]) + (6 * V * U) * (Q[2] - Q[1]) +
           (3 * U * U) * (Q[3] - Q[2]);
  case 2:
    return (6 * V) * (Q[2] - 2.0 * Q[1] + Q[0]) +
           (6 * U) * (Q[3] - 2.0 * Q[2] + Q[1]);
  case 3:
    return 6.0 * (Q[3] - 3.0 * Q[2] + 3.0 * Q[1] - Q[0]);
  default:
    throw Error("BezierSplinePath: derivatives of order 1 to 3, not " +
                std::to_string(K));
  }
}

double BezierSplinePath::length(double T) const {
  checkTime(T);
  T = std::min(std::max(T, 0.0), T1);
  double L = 0;
  for (size_t I = 0; static_cast<double>(I) < T; ++I)
    L += integratedLength(static_cast<double>(I),
                          std::min(T, static_cast<double>(I + 1)));
  return L;
}

namespace {

class SvgParser {
public:
  explicit SvgParser(const std::string &D) : D(D) {}

  std::vector<Vector3> run() {
    char Command = 0;
    skipSeparators();
    while (Pos < D.size()) {
      char C = D[Pos];
      if (std::isalpha(static_cast<unsigned char>(C))) {
        Command = C;
        ++Pos;
        if (C == 'Z' || C == 'z') {
          lineTo(Start);
          if (!Points.empty())
            break; // the first subpath only
        }
      } else if (!Command) {
        fail("path data must start with a command (M)");
      } else if (Command == 'M' || Command == 'm') {
        Command = Command == 'M' ? 'L' : 'l'; // pairs after M are lines
        continue;
      }
      if (Command == 'Z' || Command == 'z') {
        skipSeparators();
        continue;
      }
      segment(Command);
      skipSeparators();
    }
    if (Points.size() < 4)
      fail("path data with no segment");
    return Points;
  }

private:
  [[noreturn]] void fail(const std::string &Why) const {
    throw Error("SVG path data: " + Why + " (at offset " + std::to_string(Pos) +
                ")");
  }

  void skipSeparators() {
    while (Pos < D.size() &&
           (std::isspace(static_cast<unsigned char>(D[Pos])) || D[Pos] == ','))
      ++Pos;
  }

  /// \p What names the number in messages ("the arc's rx").
  double number(const char *What = nullptr) {
    skipSeparators();
    const std::string Expected =
        What ? std::string("expected a number (") + What + ")"
             : std::string("expected a number");
    if (Pos >= D.size())
      fail(Expected);
    const char *Begin = D.c_str() + Pos;
    char *End = nullptr;
    double V = std::strtod(Begin, &End);
    if (End == Begin || !std::isfinite(V))
      fail(Expected);
    Pos += static_cast<size_t>(End - Begin);
    return V;
  }

  /// An arc's flag: the single character 0 or 1, which needs no separator
  /// after it ("a1,1 0 00 1,1" is rx ry rotation large sweep x y).
  bool flag(const char *What) {
    skipSeparators();
    if (Pos >= D.size())
      fail(std::string("expected the ") + What + " (0 or 1)");
    char C = D[Pos];
    if (C != '0' && C != '1')
      fail(std::string("the ") + What + " must be 0 or 1, not '" + C + "'");
    ++Pos;
    return C == '1';
  }

  Vector3 point(bool Relative) {
    double X = number(), Y = number();
    return Relative ? Vector3(Cur.x() + X, Cur.y() + Y, 0) : Vector3(X, Y, 0);
  }

  void cubicTo(const Vector3 &C1, const Vector3 &C2, const Vector3 &End) {
    if (Points.empty())
      Points.push_back(Cur);
    Points.push_back(C1);
    Points.push_back(C2);
    Points.push_back(End);
    LastCubic = C2;
    Cur = End;
  }
  void lineTo(const Vector3 &End) {
    if (End == Cur)
      return;
    cubicTo(Cur + (End - Cur) / 3.0, Cur + 2.0 * (End - Cur) / 3.0, End);
    LastCubic = Cur;
    LastQuad = Cur;
  }
  void quadTo(const Vector3 &Q, const Vector3 &End) {
    // A quadratic is the cubic with controls 2/3 of the way to its control.
    Vector3 From = Cur;
    cubicTo(From + 2.0 * (Q - From) / 3.0, End + 2.0 * (Q - End) / 3.0, End);
    LastCubic = Cur; // an S after a quadratic reflects nothing
    LastQuad = Q;
  }

  /// An elliptical arc from Cur to End as cubics of at most 90 degrees each
  /// (SVG 1.1 implementation notes F.6.5 and F.6.6).
  void arcTo(double Rx, double Ry, double PhiDegrees, bool Large, bool Sweep,
             const Vector3 &End) {
    if (End == Cur) // F.6.2: an arc to its own start is omitted
      return;
    Rx = std::abs(Rx);
    Ry = std::abs(Ry);
    if (Rx == 0 || Ry == 0) { // F.6.2: a zero radius is a straight line
      lineTo(End);
      return;
    }
    const double Phi = PhiDegrees * M_PI / 180.0;
    const double CosPhi = std::cos(Phi), SinPhi = std::sin(Phi);
    // F.6.5 step 1: the midpoint difference in the ellipse's axes.
    const double Dx = (Cur.x() - End.x()) / 2, Dy = (Cur.y() - End.y()) / 2;
    const double X1 = CosPhi * Dx + SinPhi * Dy;
    const double Y1 = -SinPhi * Dx + CosPhi * Dy;
    // F.6.6: radii too small to reach the end are scaled up until they do.
    const double Lambda = (X1 * X1) / (Rx * Rx) + (Y1 * Y1) / (Ry * Ry);
    if (Lambda > 1) {
      Rx *= std::sqrt(Lambda);
      Ry *= std::sqrt(Lambda);
    }
    // F.6.5 step 2: the centre in the ellipse's axes; the flags pick the
    // side. (With scaled radii the root is 0 up to rounding.)
    const double Rx2 = Rx * Rx, Ry2 = Ry * Ry;
    const double Den = Rx2 * Y1 * Y1 + Ry2 * X1 * X1;
    double Root = std::sqrt(
        std::max(0.0, (Rx2 * Ry2 - Rx2 * Y1 * Y1 - Ry2 * X1 * X1) / Den));
    if (Large == Sweep)
      Root = -Root;
    const double Cx1 = Root * Rx * Y1 / Ry, Cy1 = -Root * Ry * X1 / Rx;
    // Step 3: the centre in user space.
    const double Cx = CosPhi * Cx1 - SinPhi * Cy1 + (Cur.x() + End.x()) / 2;
    const double Cy = SinPhi * Cx1 + CosPhi * Cy1 + (Cur.y() + End.y()) / 2;
    // Step 4: the start angle and the swept angle, on the unit circle the
    // ellipse is the image of.
    const double Ux = (X1 - Cx1) / Rx, Uy = (Y1 - Cy1) / Ry;
    const double Vx = (-X1 - Cx1) / Rx, Vy = (-Y1 - Cy1) / Ry;
    const double Theta1 = std::atan2(Uy, Ux);
    double Delta = std::atan2(Ux * Vy - Uy * Vx, Ux * Vx + Uy * Vy);
    if (!Sweep && Delta > 0)
      Delta -= 2 * M_PI;
    else if (Sweep && Delta < 0)
      Delta += 2 * M_PI;
    // Cubics of at most 90 degrees: the unit circle's arc of angle h has
    // controls at distance k = 4/3 tan(h/4) along the end tangents; the
    // ellipse is its affine image, and so are the controls.
    const int N = std::max(
        1, static_cast<int>(std::ceil(std::abs(Delta) / (M_PI / 2) - 1e-12)));
    const double H = Delta / N, K = 4.0 / 3.0 * std::tan(H / 4);
    auto Map = [&](double UnitX, double UnitY) {
      double Ex = Rx * UnitX, Ey = Ry * UnitY;
      return Vector3(Cx + CosPhi * Ex - SinPhi * Ey,
                     Cy + SinPhi * Ex + CosPhi * Ey, 0);
    };
    for (int I = 0; I < N; ++I) {
      const double A = Theta1 + I * H, B = A + H;
      const double Ca = std::cos(A), Sa = std::sin(A);
      const double Cb = std::cos(B), Sb = std::sin(B);
      cubicTo(Map(Ca - K * Sa, Sa + K * Ca), Map(Cb + K * Sb, Sb - K * Cb),
              I + 1 == N ? End : Map(Cb, Sb));
    }
    LastCubic = LastQuad = Cur; // an arc is neither C/S nor Q/T
  }

  void segment(char C) {
    bool Rel = std::islower(static_cast<unsigned char>(C));
    switch (std::toupper(static_cast<unsigned char>(C))) {
    case 'M': // only as the first command of the subpath
      if (!Points.empty())
        fail("a second subpath ('M' after segments) is not read");
      Cur = Start = point(Rel);
      LastCubic = LastQuad = Cur;
      break;
    case 'L':
      lineTo(point(Rel));
      break;
    case 'H': {
      double X = number();
      lineTo(Vector3(Rel ? Cur.x() + X : X, Cur.y(), 0));
      break;
    }
    case 'V': {
      double Y = number();
      lineTo(Vector3(Cur.x(), Rel ? Cur.y() + Y : Y, 0));
      break;
    }
    case 'C': {
      Vector3 C1 = point(Rel), C2 = point(Rel), End = point(Rel);
      cubicTo(C1, C2, End);
      LastQuad = Cur;
      break;
    }
    case 'S': {
      Vector3 C1 = 2.0 * Cur - LastCubic; // the reflection of the last control
      Vector3 C2 = point(Rel), End = point(Rel);
      cubicTo(C1, C2, End);
      LastQuad = Cur;
      break;
    }
    case 'Q': {
      Vector3 Q = point(Rel), End = point(Rel);
      quadTo(Q, End);
      break;
    }
    case 'T': {
      Vector3 Q = 2.0 * Cur - LastQuad;
      quadTo(Q, point(Rel));
      break;
    }
    case 'A': {
      double Rx = number("the arc's rx"), Ry = number("the arc's ry");
      double Rotation = number("the arc's x-axis rotation");
      bool Large = flag("arc's large-arc flag");
      bool Sweep = flag("arc's sweep flag");
      double X = number("the arc's end x"), Y = number("the arc's end y");
      arcTo(Rx, Ry, Rotation, Large, Sweep,
            Rel ? Vector3(Cur.x() + X, Cur.y() + Y, 0) : Vector3(X, Y, 0));
      break;
    }
    default:
      fail(std::string("unknown command '") + C + "'");
    }
  }

  const std::string &D;
  size_t Pos = 0;
  std::vector<Vector3> Points;
  Vector3 Cur, Start, LastCubic, LastQuad;
};

} // namespace

BezierSplinePath parseSvgPathData(const std::string &Data) {
  return BezierSplinePath(SvgParser(Data).run());
}

BezierSplinePath readSvgPath(const std::string &FileName) {
  std::ifstream In(FileName);
  if (!In)
    throw Error("readSvgPath: cannot open '" + FileName + "'");
  std::stringstream S;
  S << In.rdbuf();
  std::string Text = S.str();
  if (Text.find('<') != std::string::npos) {
    std::smatch M;
    static const std::regex PathD(R"(<path\b[^>]*\sd\s*=\s*["']([^"']*)["'])");
    if (!std::regex_search(Text, M, PathD))
      throw Error("readSvgPath: no <path d=\"...\"> in '" + FileName + "'");
    Text = M[1].str();
  }
  return parseSvgPathData(Text);
}

} // namespace oce
