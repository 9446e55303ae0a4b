//===- ConstraintRender.cpp - What constraints hold on to, drawn ----------===//
//
// A nail is a small dark ball with a thin line to the point it holds (the
// line shows the deviation while the constraint pulls the point in); a path
// constraint draws its path.
//
//===----------------------------------------------------------------------===//
#include "oce/mathspec/Constraint.h"
#include "oce/render/Canvas.h"
#include "oce/structuring/Path.h"

namespace oce {

void PointToNail::render(double) const {
  Canvas *C = Canvas::current();
  if (!C)
    return;
  Eigen::Vector3d At = Nail->position().eigen();
  C->sphere({this, 0}, "nail '" + name() + "'", At, 0.02, surfaces::dark());
  C->cylinder({this, 1}, "nail '" + name() + "' deviation", At,
              points()[0]->world().eigen(), 0.004, surfaces::dark());
}

void PointToPath::render(double) const {
  Canvas *C = Canvas::current();
  if (!C)
    return;
  std::vector<Eigen::Vector3d> Points;
  for (const Vector3 &P : Path->sample(200))
    Points.push_back(P.eigen());
  C->polyline({this, 0}, "path of '" + name() + "'", std::move(Points), 0.005,
              surfaces::blue());
}

} // namespace oce
