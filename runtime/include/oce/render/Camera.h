//===- oce/render/Camera.h - A camera the simulation can drive --*- C++ -*-===//
//
// Thesis §7.2.6: "Various parameters of the camera such as the point at which
// the camera is looking, the position of the camera and the field of view are
// accessible to other parts of the simulator ... the camera look-at point may
// be constrained to be always on a particular object ... the camera position
// may be constrained to follow user specified trajectories." Each of the
// three is a value or a function of time; rendering the camera puts its view
// into the frame.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_CAMERA_H
#define OCE_RENDER_CAMERA_H

#include "oce/core/Object.h"
#include "oce/render/Canvas.h"

#include <functional>

namespace oce {

class GenericPath;
class GenericRigidBody;
class ID_Point;
class ID_Body;

class Camera : public OCE_Object {
public:
  using PointFunction = std::function<Eigen::Vector3d(double T)>;

  Camera();
  Camera(const Eigen::Vector3d &Position, const Eigen::Vector3d &LookAt,
         double FieldOfView = 40.0);

  // Fixed values.
  Camera &setPosition(const Eigen::Vector3d &P);
  Camera &setLookAt(const Eigen::Vector3d &P);
  Camera &setUp(const Eigen::Vector3d &U);
  Camera &setFieldOfView(double Degrees);

  // Driven by the simulation: evaluated at every frame's time.
  Camera &setPosition(PointFunction P) {
    Position = std::move(P);
    return *this;
  }
  Camera &setLookAt(PointFunction P) {
    LookAt = std::move(P);
    return *this;
  }
  /// Looks at \p Body's centre of mass, wherever it goes.
  Camera &lookAt(const GenericRigidBody &Body);
  /// Looks at a point on a body (of a rigid or a flexible body).
  Camera &lookAt(const ID_Point &P);
  /// Moves along \p Path, at path time t clamped to the path's interval
  /// (the path must outlive the camera).
  Camera &moveAlong(const GenericPath &Path);
  /// Keeps \p Offset away from where it looks: a chase camera.
  Camera &keepOffset(const Eigen::Vector3d &Offset);

  /// The view at time \p T.
  CameraView viewAt(double T) const;

  void render(double T) override;
  std::string typeName() const override { return "Camera"; }
  void save(StateArchive &) const override {} // no state of its own
  void restore(StateArchive &) override {}

private:
  PointFunction Position, LookAt;
  Eigen::Vector3d Up{0.0, 0.0, 1.0};
  double FieldOfView = 40.0;
};

} // namespace oce

#endif // OCE_RENDER_CAMERA_H
