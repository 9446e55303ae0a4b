//===- Canvas.cpp - The push/pop hierarchy and the current canvas ---------===//
#include "oce/render/Canvas.h"

#include "oce/core/Error.h"

#include <cmath>

namespace oce {

namespace {
// One per thread: a partitioned simulation may record its subsystems on
// threads of their own.
thread_local Canvas *CurrentCanvas = nullptr;
} // namespace

Eigen::Isometry3d CameraView::viewMatrix() const {
  Eigen::Vector3d Back = (Position - LookAt).normalized();
  Eigen::Vector3d Right = Up.cross(Back);
  if (Right.norm() < 1e-12) // looking along Up: any right will do
    Right = Back.unitOrthogonal();
  Right.normalize();
  Eigen::Vector3d TrueUp = Back.cross(Right);
  Eigen::Matrix3d CameraToWorld;
  CameraToWorld << Right, TrueUp, Back;
  Eigen::Isometry3d V = Eigen::Isometry3d::Identity();
  V.linear() = CameraToWorld.transpose();
  V.translation() = -(CameraToWorld.transpose() * Position);
  return V;
}

Eigen::Vector2d CameraView::project(const Eigen::Vector3d &P, int Width,
                                    int Height) const {
  Eigen::Vector3d C = viewMatrix() * P;
  double Half = std::tan(FieldOfView * std::acos(-1.0) / 360);
  double Aspect = double(Width) / Height;
  double X = C.x() / -C.z() / (Half * Aspect), Y = C.y() / -C.z() / Half;
  return {(X + 1) / 2 * Width, (1 - Y) / 2 * Height};
}

Canvas::Canvas() { Stack.push_back(Eigen::Isometry3d::Identity()); }

Canvas *Canvas::current() { return CurrentCanvas; }

void Canvas::pushTransform(const Eigen::Isometry3d &T) {
  Eigen::Isometry3d Top = Stack.back() * T;
  Stack.push_back(Top);
}

void Canvas::popTransform() {
  if (Stack.size() == 1)
    throw Error("render: popTransform() without a matching pushTransform()");
  Stack.pop_back();
}

Shape &Canvas::add(ShapeKind K, ShapeKey Key, const std::string &Label,
                   const Surface &S) {
  Shapes.emplace_back();
  Shape &Sh = Shapes.back();
  Sh.Kind = K;
  Sh.Key = Key;
  Sh.Label = Label;
  Sh.Look = S;
  return Sh;
}

void Canvas::sphere(ShapeKey Key, const std::string &Label,
                    const Eigen::Vector3d &Centre, double Radius,
                    const Surface &S) {
  Shape &Sh = add(ShapeKind::Sphere, Key, Label, S);
  Sh.Pose = transform() * Eigen::Translation3d(Centre);
  Sh.Pose.linear().setIdentity(); // a sphere has no orientation to show
  Sh.Size = Eigen::Vector3d::Constant(Radius);
}

void Canvas::box(ShapeKey Key, const std::string &Label,
                 const Eigen::Isometry3d &Pose, const Eigen::Vector3d &Size,
                 const Surface &S) {
  Shape &Sh = add(ShapeKind::Box, Key, Label, S);
  Sh.Pose = transform() * Pose;
  Sh.Size = Size;
}

void Canvas::cylinder(ShapeKey Key, const std::string &Label,
                      const Eigen::Vector3d &End1, const Eigen::Vector3d &End2,
                      double Radius, const Surface &S) {
  Shape &Sh = add(ShapeKind::Cylinder, Key, Label, S);
  Eigen::Vector3d Axis = End2 - End1;
  double Length = Axis.norm();
  Eigen::Isometry3d Local = Eigen::Isometry3d::Identity();
  Local.translation() = (End1 + End2) / 2;
  if (Length > 0)
    Local.linear() = Eigen::Quaterniond::FromTwoVectors(
                         Eigen::Vector3d::UnitZ(), Axis / Length)
                         .toRotationMatrix();
  Sh.Pose = transform() * Local;
  Sh.Size = Eigen::Vector3d(Radius, Radius, Length);
}

void Canvas::slab(ShapeKey Key, const std::string &Label,
                  const Eigen::Vector3d &From, const Eigen::Vector3d &To,
                  const Eigen::Vector3d &Normal, double Thickness, double Depth,
                  const Surface &S) {
  Eigen::Vector3d Along = To - From;
  double Length = Along.norm();
  if (!(Length > 0))
    throw Error("render: slab '" + Label + "' has no length");
  Along /= Length;
  // The normal made square to the slab's line.
  Eigen::Vector3d Up = Normal - Normal.dot(Along) * Along;
  if (!(Up.norm() > 0))
    throw Error("render: slab '" + Label + "' faces along its own line");
  Up.normalize();
  Eigen::Isometry3d Pose = Eigen::Isometry3d::Identity();
  Pose.linear() << Along, Up.cross(Along), Up;
  Pose.translation() = (From + To) / 2 - Up * Thickness / 2;
  box(Key, Label, Pose, Eigen::Vector3d(Length, Depth, Thickness), S);
}

void Canvas::arrow(ShapeKey Key, const std::string &Label,
                   const Eigen::Vector3d &From, const Eigen::Vector3d &To,
                   double Radius, const Surface &S) {
  Shape &Sh = add(ShapeKind::Arrow, Key, Label, S);
  Sh.Points = {transform() * From, transform() * To};
  Sh.Width = Radius;
}

void Canvas::polyline(ShapeKey Key, const std::string &Label,
                      std::vector<Eigen::Vector3d> Points, double Radius,
                      const Surface &S) {
  Shape &Sh = add(ShapeKind::Polyline, Key, Label, S);
  for (Eigen::Vector3d &P : Points)
    P = transform() * P;
  Sh.Points = std::move(Points);
  Sh.Width = Radius;
}

void Canvas::mesh(ShapeKey Key, const std::string &Label,
                  std::vector<Eigen::Vector3d> Vertices,
                  std::vector<Eigen::Vector3i> Triangles, const Surface &S) {
  for (const Eigen::Vector3i &T : Triangles)
    for (int I = 0; I < 3; ++I)
      if (T[I] < 0 || T[I] >= static_cast<int>(Vertices.size()))
        throw Error("render: mesh '" + Label + "' has a triangle with vertex " +
                    std::to_string(T[I]) + " of " +
                    std::to_string(Vertices.size()));
  Shape &Sh = add(ShapeKind::Mesh, Key, Label, S);
  for (Eigen::Vector3d &P : Vertices)
    P = transform() * P;
  Sh.Points = std::move(Vertices);
  Sh.Triangles = std::move(Triangles);
}

std::vector<Shape> Canvas::takeShapes() {
  std::vector<Shape> Out = std::move(Shapes);
  Shapes.clear();
  CameraSet = false;
  return Out;
}

CanvasScope::CanvasScope(Canvas &C) : Previous(CurrentCanvas) {
  CurrentCanvas = &C;
}
CanvasScope::~CanvasScope() { CurrentCanvas = Previous; }

TransformScope::TransformScope(const Eigen::Isometry3d &T)
    : C(Canvas::current()) {
  if (C)
    C->pushTransform(T);
}
TransformScope::~TransformScope() {
  if (C)
    C->popTransform();
}

} // namespace oce
