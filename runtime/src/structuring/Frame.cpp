//===- Frame.cpp - Hierarchical moving frames -----------------------------===//

#include "oce/structuring/Frame.h"
#include "oce/core/Error.h"
#include "oce/render/Canvas.h"

namespace oce {

namespace {

/// Child motion (in parent P's axes) composed with P's world motion.
FrameMotion compose(const FrameMotion &P, const FrameMotion &C) {
  FrameMotion W;
  Vector3 R = P.Orientation * C.Origin; // child's origin, world axes
  Vector3 V = P.Orientation * C.Velocity;
  Vector3 A = P.Orientation * C.Acceleration;
  const Vector3 &Wp = P.AngularVelocity, &Ap = P.AngularAcceleration;
  W.Origin = P.Origin + R;
  W.Velocity = P.Velocity + (Wp ^ R) + V;
  W.Acceleration =
      P.Acceleration + (Ap ^ R) + (Wp ^ (Wp ^ R)) + 2.0 * (Wp ^ V) + A;
  W.Orientation = P.Orientation * C.Orientation;
  Vector3 Wc = P.Orientation * C.AngularVelocity;
  W.AngularVelocity = Wp + Wc;
  W.AngularAcceleration =
      Ap + (P.Orientation * C.AngularAcceleration) + (Wp ^ Wc);
  return W;
}

} // namespace

Frame::Frame(const Frame *Parent, Vector3 Origin, Rotation Orientation)
    : Parent(Parent) {
  Fixed.Origin = Origin;
  Fixed.Orientation = Orientation;
}

Frame::Frame(const Frame *Parent, MotionFunction Motion)
    : Parent(Parent), Motion(std::move(Motion)) {
  if (!this->Motion)
    throw Error("Frame: no motion function");
}

FrameMotion Frame::localMotion(double T) const {
  return Motion ? Motion(T) : Fixed;
}

FrameMotion Frame::worldMotion(double T) const {
  FrameMotion Local = localMotion(T);
  return Parent ? compose(Parent->worldMotion(T), Local) : Local;
}

PointState Frame::toWorld(const PointState &P, double T) const {
  FrameMotion Point;
  Point.Origin = P.Position;
  Point.Velocity = P.Velocity;
  Point.Acceleration = P.Acceleration;
  FrameMotion W = compose(worldMotion(T), Point);
  return {W.Origin, W.Velocity, W.Acceleration};
}

PointState Frame::fromWorld(const PointState &P, double T) const {
  // Invert toWorld: r = R^T (x - o), and the same terms solved for r', r''.
  FrameMotion F = worldMotion(T);
  Rotation Back = F.Orientation.inverse();
  Vector3 D = P.Position - F.Origin; // world axes
  const Vector3 &W = F.AngularVelocity, &Al = F.AngularAcceleration;
  Vector3 RVel = P.Velocity - F.Velocity - (W ^ D); // R r'
  Vector3 RAcc = P.Acceleration - F.Acceleration - (Al ^ D) - (W ^ (W ^ D)) -
                 2.0 * (W ^ RVel); // R r''
  return {Back * D, Back * RVel, Back * RAcc};
}

PointState Frame::to(const Frame &Other, const PointState &P, double T) const {
  return Other.fromWorld(toWorld(P, T), T);
}

void Frame::reparent(const Frame *NewParent, double T) {
  for (const Frame *F = NewParent; F; F = F->Parent)
    if (F == this)
      throw Error("Frame::reparent: the new parent is this frame or one of "
                  "its descendants (a cycle)");
  FrameMotion World = worldMotion(T);
  FrameMotion Local;
  if (NewParent) {
    FrameMotion P = NewParent->worldMotion(T);
    Rotation Back = P.Orientation.inverse();
    Local.Origin = Back * (World.Origin - P.Origin);
    Local.Orientation = Back * World.Orientation;
  } else {
    Local.Origin = World.Origin;
    Local.Orientation = World.Orientation;
  }
  Parent = NewParent;
  Motion = nullptr;
  Fixed = Local;
}

void Frame::save(StateArchive &Out) const {
  const Eigen::Quaterniond &Q = Fixed.Orientation.quaternion();
  Out.write(std::vector<double>{Fixed.Origin.x(), Fixed.Origin.y(),
                                Fixed.Origin.z(), Q.w(), Q.x(), Q.y(), Q.z()});
}

void Frame::restore(StateArchive &In) {
  std::vector<double> V = In.readReals();
  if (V.size() != 7)
    throw StateError("Frame::restore: expected 7 numbers");
  Fixed.Origin = Vector3(V[0], V[1], V[2]);
  Fixed.Orientation = Rotation::fromQuaternion(V[3], V[4], V[5], V[6]);
}

} // namespace oce

namespace oce {

void Frame::render(double T) {
  Canvas *C = Canvas::current();
  if (!C)
    return;
  FrameMotion M = worldMotion(T);
  const Surface Axes[3] = {surfaces::red(), surfaces::green(),
                           surfaces::blue()};
  const char *Names[3] = {" x", " y", " z"};
  for (int K = 0; K < 3; ++K) {
    Eigen::Vector3d Dir = M.Orientation.matrix().col(K);
    C->arrow({this, K}, describe() + Names[K], M.Origin.eigen(),
             M.Origin.eigen() + AxisLength * Dir, AxisLength * 0.04, Axes[K]);
  }
}

} // namespace oce
