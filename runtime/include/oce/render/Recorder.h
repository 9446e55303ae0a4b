//===- oce/render/Recorder.h - A run recorded frame by frame ----*- C++ -*-===//
//
// Thesis §7.2.6: "At each frame time, all the objects in the render list are
// rendered"; animations are recorded frame by frame. A Recorder renders a
// scene (any object: a render list, an InverseDynamics system) and its camera
// at each frame's time onto its canvas and keeps what was drawn. The
// off-line back ends (POV-Ray, glTF, the HTML viewer) read the Recording.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_RECORDER_H
#define OCE_RENDER_RECORDER_H

#include "oce/core/Object.h"
#include "oce/render/Canvas.h"

#include <vector>

namespace oce {

class Camera;

struct RecordedFrame {
  double Time = 0.0;
  CameraView View;
  bool CameraGiven = false; ///< false: the recording framed the view itself
  std::vector<Shape> Shapes;
};

struct Recording {
  std::vector<RecordedFrame> Frames;

  bool empty() const { return Frames.empty(); }
  double startTime() const { return Frames.empty() ? 0 : Frames.front().Time; }
  double endTime() const { return Frames.empty() ? 0 : Frames.back().Time; }
  /// Everything drawn in any frame.
  Eigen::AlignedBox3d bounds() const;
  /// A view from the front, right and above that holds bounds() whole.
  CameraView framingView(double FieldOfView = 40.0) const;
};

class Recorder {
public:
  /// Records \p Scene as seen by \p View (nullptr: the recording frames
  /// itself, see Recording::framingView). Both must outlive the recorder.
  explicit Recorder(OCE_Object &Scene, Camera *View = nullptr);

  /// Renders the scene and the camera at time \p T as the next frame.
  /// Times must not go back.
  void record(double T);

  /// The frames so far; frames without a camera view get the framing view
  /// of the whole recording.
  const Recording &recording();
  std::size_t frameCount() const { return Run.Frames.size(); }

  /// The canvas frames are drawn on: its settings (force scale) apply.
  Canvas &canvas() { return Board; }

private:
  OCE_Object *Scene;
  Camera *View;
  Canvas Board;
  Recording Run;
};

} // namespace oce

#endif // OCE_RENDER_RECORDER_H
