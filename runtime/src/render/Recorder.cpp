//===- Recorder.cpp - A run recorded frame by frame -----------------------===//
#include "oce/render/Recorder.h"

#include "oce/core/Error.h"
#include "oce/render/Camera.h"

#include <cmath>

namespace oce {

Eigen::AlignedBox3d Recording::bounds() const {
  Eigen::AlignedBox3d B;
  for (const RecordedFrame &F : Frames)
    for (const Shape &S : F.Shapes)
      B.extend(S.bounds());
  return B;
}

CameraView Recording::framingView(double FieldOfView) const {
  CameraView V;
  V.FieldOfView = FieldOfView;
  Eigen::AlignedBox3d B = bounds();
  if (B.isEmpty())
    return V;
  Eigen::Vector3d Centre = B.center();
  double Radius = std::max(0.5 * B.diagonal().norm(), 1e-3);
  const double Pi = std::acos(-1.0);
  double Distance = 1.1 * Radius / std::sin(0.5 * FieldOfView * Pi / 180);
  Eigen::Vector3d From = Eigen::Vector3d(0.45, -1.0, 0.5).normalized();
  V.LookAt = Centre;
  V.Position = Centre + Distance * From;
  return V;
}

Recorder::Recorder(OCE_Object &Scene, Camera *View)
    : Scene(&Scene), View(View) {}

void Recorder::record(double T) {
  if (!std::isfinite(T))
    throw Error("Recorder: frame time is not finite");
  if (!Run.Frames.empty() && T < Run.Frames.back().Time)
    throw Error("Recorder: frame at t = " + std::to_string(T) +
                " comes before the last one at t = " +
                std::to_string(Run.Frames.back().Time));
  RecordedFrame F;
  F.Time = T;
  {
    CanvasScope Scope(Board);
    Scene->render(T);
    if (View)
      View->render(T);
    if (Board.depth() != 0)
      throw Error("Recorder: " + Scene->describe() + "'s render at t = " +
                  std::to_string(T) + " left " + std::to_string(Board.depth()) +
                  " transform(s) pushed and not popped");
    F.CameraGiven = Board.hasCamera();
    F.View = Board.camera();
  }
  F.Shapes = Board.takeShapes();
  Run.Frames.push_back(std::move(F));
}

const Recording &Recorder::recording() {
  CameraView Framing = Run.framingView();
  for (RecordedFrame &F : Run.Frames)
    if (!F.CameraGiven)
      F.View = Framing;
  return Run;
}

} // namespace oce
