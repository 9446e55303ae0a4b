//===- Body.cpp - Points on bodies and the forces added to them -----------===//

#include "oce/mathspec/Body.h"

namespace oce {

ID_Point::ID_Point(const Vector3 &Local, ID_Body &Body)
    : Local(Local), Body(&Body) {
  Body.bind(*this);
}

Vector3 ID_Point::world() const { return Body->pointPosition(*this); }
Vector3 ID_Point::velocity() const { return Body->pointVelocity(*this); }

void ID_Body::add_force(const Point_force &F) {
  if (&F.point().body() != this)
    throw Error(describe() + ": add_force with a Point_force on another body");
  PointForces.push_back(&F);
}

} // namespace oce
