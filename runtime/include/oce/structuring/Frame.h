//===- oce/structuring/Frame.h - Hierarchical moving frames -----*- C++ -*-===//
//
// Layer 5 (thesis §5.2.2 "local frames", appendix A.1): a coordinate frame
// placed in a parent frame (or the world) by a motion that may depend on
// time. Points, velocities and accelerations convert between any two frames
// of a hierarchy, with the transport, centripetal and Coriolis terms:
//
//   v = v_o + w x (R r) + R r'
//   a = a_o + alpha x (R r) + w x (w x (R r)) + 2 w x (R r') + R r''
//
// A frame can be re-parented at run time keeping its world pose (a robot
// picks an object off a table).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_FRAME_H
#define OCE_STRUCTURING_FRAME_H

#include "oce/core/Object.h"
#include "oce/structuring/Rotation.h"
#include "oce/structuring/Vector3.h"

#include <functional>

namespace oce {

/// Where a frame is in its parent at a time, and how it moves there. The
/// origin's velocity and acceleration and the angular velocity and
/// acceleration are given in the parent's axes.
struct FrameMotion {
  Vector3 Origin, Velocity, Acceleration;
  Rotation Orientation;
  Vector3 AngularVelocity, AngularAcceleration;
};

/// A point with its velocity and acceleration, in one frame's axes.
struct PointState {
  Vector3 Position, Velocity, Acceleration;
};

class Frame : public OCE_Object {
public:
  using MotionFunction = std::function<FrameMotion(double T)>;

  /// A frame fixed in \p Parent (nullptr: the world) at \p Origin, turned by
  /// \p Orientation.
  explicit Frame(const Frame *Parent = nullptr, Vector3 Origin = Vector3(),
                 Rotation Orientation = Rotation());
  /// A frame moving in \p Parent as \p Motion says.
  Frame(const Frame *Parent, MotionFunction Motion);

  const Frame *parent() const { return Parent; }
  /// The motion relative to the parent at time t.
  FrameMotion localMotion(double T) const;
  /// The motion relative to the world at time t.
  FrameMotion worldMotion(double T) const;

  /// A point given in this frame (with its own velocity and acceleration
  /// there), in the world's axes.
  PointState toWorld(const PointState &P, double T) const;
  /// A world point in this frame's axes.
  PointState fromWorld(const PointState &P, double T) const;
  /// A point in this frame, in \p Other's axes.
  PointState to(const Frame &Other, const PointState &P, double T) const;
  Vector3 toWorld(const Vector3 &P, double T) const {
    return toWorld(PointState{P, Vector3(), Vector3()}, T).Position;
  }

  /// Moves the frame under \p NewParent (nullptr: the world) so that at
  /// time \p T its world pose stays the same; from then on it is fixed in
  /// the new parent (it moves with it). An error if NewParent is this frame
  /// or below it.
  void reparent(const Frame *NewParent, double T);

  /// Draws the frame's axes at time \p T: x red, y green, z blue arrows of
  /// axisLength() (render/Canvas.h).
  void render(double T) override;
  double axisLength() const { return AxisLength; }
  void setAxisLength(double L) { AxisLength = L; }

  std::string typeName() const override { return "Frame"; }
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

private:
  const Frame *Parent;
  MotionFunction Motion;
  FrameMotion Fixed; ///< when Motion is empty
  double AxisLength = 0.25;
};

} // namespace oce

#endif // OCE_STRUCTURING_FRAME_H
