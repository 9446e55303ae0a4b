//===- Camera.cpp - A camera the simulation can drive ---------------------===//
#include "oce/render/Camera.h"

#include "oce/core/Error.h"
#include "oce/mathspec/Body.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/structuring/Path.h"

#include <algorithm>
#include <cmath>

namespace oce {

namespace {
Camera::PointFunction fixed(const Eigen::Vector3d &P) {
  return [P](double) { return P; };
}
} // namespace

Camera::Camera() : Camera(CameraView().Position, CameraView().LookAt) {}

Camera::Camera(const Eigen::Vector3d &Position, const Eigen::Vector3d &LookAt,
               double FieldOfView)
    : OCE_Object("camera") {
  setPosition(Position);
  setLookAt(LookAt);
  setFieldOfView(FieldOfView);
}

Camera &Camera::setPosition(const Eigen::Vector3d &P) {
  return setPosition(fixed(P));
}

Camera &Camera::setLookAt(const Eigen::Vector3d &P) {
  return setLookAt(fixed(P));
}

Camera &Camera::setUp(const Eigen::Vector3d &U) {
  if (!(U.norm() > 0) || !U.allFinite())
    throw Error("Camera: the up direction must be a finite non-zero vector");
  Up = U.normalized();
  return *this;
}

Camera &Camera::setFieldOfView(double Degrees) {
  if (!(Degrees > 0 && Degrees < 180))
    throw Error("Camera: field of view " + std::to_string(Degrees) +
                " degrees is not between 0 and 180");
  FieldOfView = Degrees;
  return *this;
}

Camera &Camera::lookAt(const GenericRigidBody &Body) {
  const GenericRigidBody *B = &Body;
  return setLookAt([B](double) { return B->cm().eigen(); });
}

Camera &Camera::lookAt(const ID_Point &P) {
  const ID_Point *Pt = &P;
  return setLookAt([Pt](double) { return Pt->world().eigen(); });
}

Camera &Camera::moveAlong(const GenericPath &Path) {
  const GenericPath *Pa = &Path;
  return setPosition([Pa](double T) {
    double Tc = std::clamp(T, Pa->startTime(), Pa->endTime());
    return Pa->position(Tc).eigen();
  });
}

Camera &Camera::keepOffset(const Eigen::Vector3d &Offset) {
  PointFunction At = LookAt;
  // The return type is a Vector3d, not Eigen's deduced expression type,
  // which would refer to At(T)'s temporary after it is gone (ASan:
  // stack-use-after-scope in Render.CameraFollowsBodiesAndPaths).
  return setPosition(
      [At, Offset](double T) -> Eigen::Vector3d { return At(T) + Offset; });
}

CameraView Camera::viewAt(double T) const {
  CameraView V;
  V.Position = Position(T);
  V.LookAt = LookAt(T);
  V.Up = Up;
  V.FieldOfView = FieldOfView;
  if (!V.Position.allFinite() || !V.LookAt.allFinite())
    throw Error("Camera: position or look-at point is not finite at t = " +
                std::to_string(T));
  if ((V.Position - V.LookAt).norm() == 0)
    throw Error("Camera: looks at its own position at t = " +
                std::to_string(T));
  return V;
}

void Camera::render(double T) {
  if (Canvas *C = Canvas::current())
    C->setCamera(viewAt(T));
}

} // namespace oce
