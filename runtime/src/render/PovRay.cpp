//===- PovRay.cpp - Off-line frames for the POV-Ray tracer ----------------===//
#include "oce/render/PovRay.h"

#include "oce/core/Error.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <locale>
#include <sstream>

namespace oce {

namespace {
const double Pi = std::acos(-1.0);

struct Vec {
  const Eigen::Vector3d &V;
};
std::ostream &operator<<(std::ostream &Out, Vec P) {
  return Out << '<' << P.V.x() << ", " << P.V.y() << ", " << P.V.z() << '>';
}

void texture(std::ostream &Out, const Surface &S) {
  Out << "  texture { pigment { color rgbt <" << S.Color[0] << ", "
      << S.Color[1] << ", " << S.Color[2] << ", " << 1.0f - S.Opacity
      << "> } finish { ambient 0.12 diffuse 0.75 specular " << 0.6 * S.Shininess
      << " roughness 0.02 } }\n";
}

void cylinder(std::ostream &Out, const Eigen::Vector3d &A,
              const Eigen::Vector3d &B, double R) {
  if ((B - A).norm() < 1e-9 || !(R > 0))
    return; // POV-Ray refuses degenerate cylinders
  Out << "  cylinder { " << Vec{A} << ", " << Vec{B} << ", " << R << " }\n";
}

void shape(std::ostream &Out, const Shape &S) {
  Out << "// " << shapeKindName(S.Kind) << ": " << S.Label << "\n";
  const Eigen::Vector3d O = S.Pose.translation();
  const Eigen::Matrix3d R = S.Pose.linear();
  switch (S.Kind) {
  case ShapeKind::Sphere:
    if (!(S.Size.x() > 0))
      return;
    Out << "sphere { " << Vec{O} << ", " << S.Size.x() << "\n";
    break;
  case ShapeKind::Box: {
    Eigen::Vector3d H = S.Size / 2, L = -H;
    Out << "box { " << Vec{L} << ", " << Vec{H} << "\n  matrix <";
    // POV-Ray's rows are the images of x, y, z and the translation.
    for (int Row = 0; Row < 3; ++Row)
      Out << R(0, Row) << ", " << R(1, Row) << ", " << R(2, Row) << ", ";
    Out << O.x() << ", " << O.y() << ", " << O.z() << ">\n";
    break;
  }
  case ShapeKind::Cylinder: {
    Eigen::Vector3d Half = R.col(2) * S.Size.z() / 2;
    if (S.Size.z() < 1e-9 || !(S.Size.x() > 0))
      return;
    Out << "cylinder { " << Vec{Eigen::Vector3d(O - Half)} << ", "
        << Vec{Eigen::Vector3d(O + Half)} << ", " << S.Size.x() << "\n";
    break;
  }
  case ShapeKind::Arrow: {
    Eigen::Vector3d A = S.Points[0], Axis = S.Points[1] - S.Points[0];
    if (Axis.norm() < 1e-9)
      return;
    Eigen::Vector3d Neck = A + 0.75 * Axis;
    Out << "union {\n";
    cylinder(Out, A, Neck, S.Width);
    Out << "  cone { " << Vec{Neck} << ", " << 2.5 * S.Width << ", "
        << Vec{S.Points[1]} << ", 0 }\n";
    break;
  }
  case ShapeKind::Polyline:
    if (S.Points.size() < 2)
      return;
    Out << "union {\n";
    for (std::size_t I = 0; I + 1 < S.Points.size(); ++I)
      cylinder(Out, S.Points[I], S.Points[I + 1], S.Width);
    for (const Eigen::Vector3d &P : S.Points)
      Out << "  sphere { " << Vec{P} << ", " << S.Width << " }\n";
    break;
  case ShapeKind::Mesh:
    if (S.Triangles.empty())
      return;
    Out << "mesh2 {\n  vertex_vectors { " << S.Points.size();
    for (const Eigen::Vector3d &P : S.Points)
      Out << ",\n    " << Vec{P};
    Out << " }\n  face_indices { " << S.Triangles.size();
    for (const Eigen::Vector3i &T : S.Triangles)
      Out << ",\n    <" << T[0] << ", " << T[1] << ", " << T[2] << '>';
    Out << " }\n";
    break;
  }
  texture(Out, S.Look);
  Out << "}\n";
}
} // namespace

namespace {
// One frame's scene; \p B is the whole recording's extent (the floor's).
void writeScene(std::ostream &Out, const RecordedFrame &Frame,
                const Eigen::AlignedBox3d &B, const PovOptions &O) {
  std::ostringstream S;
  S.imbue(std::locale::classic());
  S.precision(9);
  const CameraView &V = Frame.View;
  double Aspect = double(O.Width) / O.Height;
  // POV-Ray's angle is the horizontal field of view.
  double Horizontal =
      2 * std::atan(std::tan(V.FieldOfView * Pi / 360) * Aspect) * 180 / Pi;
  S << "// OCE frame at t = " << Frame.Time << " s\n"
    << "#version 3.7;\n"
    << "global_settings { assumed_gamma 1.0 ambient_light rgb <1, 1, 1> }\n"
    << "background { color rgb <" << O.Background[0] << ", " << O.Background[1]
    << ", " << O.Background[2] << "> }\n"
    << "camera {\n  perspective\n  location " << Vec{V.Position} << "\n  sky "
    << Vec{V.Up} << "\n  up " << Vec{V.Up} << "\n  right <" << -Aspect
    << ", 0, 0>\n  angle " << Horizontal << "\n  look_at " << Vec{V.LookAt}
    << "\n}\n";
  // A key light above and behind the camera's right shoulder, a fill light
  // at the camera without shadows.
  Eigen::Vector3d Back = V.Position - V.LookAt;
  Eigen::Vector3d Right = V.Up.cross(Back).normalized();
  if (!Right.allFinite())
    Right = Back.unitOrthogonal();
  Eigen::Vector3d Key =
      V.LookAt + 1.5 * Back + Back.norm() * (0.8 * Right + 1.2 * V.Up);
  S << "light_source { " << Vec{Key} << " color rgb <0.85, 0.85, 0.85> }\n"
    << "light_source { " << Vec{V.Position}
    << " color rgb <0.35, 0.35, 0.35> shadowless }\n";
  if (O.Floor && !B.isEmpty()) {
    double Size = std::max(B.diagonal().norm() / 8, 1e-3);
    S << "plane { " << Vec{V.Up} << ", " << B.min().dot(V.Up) - 1e-3
      << "\n  texture { pigment { checker color rgb <0.85, 0.85, 0.85> "
         "color rgb <0.7, 0.7, 0.72> scale "
      << Size << " } finish { ambient 0.1 diffuse 0.8 } }\n}\n";
  }
  for (const Shape &Sh : Frame.Shapes)
    shape(S, Sh);
  Out << S.str();
}
} // namespace

void writePovFrame(std::ostream &Out, const RecordedFrame &Frame,
                   const Recording &Run, const PovOptions &O) {
  writeScene(Out, Frame, Run.bounds(), O);
}

std::vector<std::string> writePovFrames(const std::string &Directory,
                                        const std::string &Stem,
                                        const Recording &Run,
                                        const PovOptions &O) {
  const Eigen::AlignedBox3d Bounds = Run.bounds(); // once, not per frame
  std::vector<std::string> Files;
  for (std::size_t F = 0; F < Run.Frames.size(); ++F) {
    char Number[32];
    std::snprintf(Number, sizeof Number, "_%04zu.pov", F);
    std::string Path = Directory + "/" + Stem + Number;
    std::ofstream Out(Path);
    if (!Out)
      throw Error("POV-Ray: cannot write '" + Path +
                  "': " + std::strerror(errno));
    writeScene(Out, Run.Frames[F], Bounds, O);
    if (!Out.flush())
      throw Error("POV-Ray: cannot write '" + Path +
                  "': " + std::strerror(errno));
    Files.push_back(Path);
  }
  return Files;
}

} // namespace oce
