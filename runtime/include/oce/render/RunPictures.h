//===- oce/render/RunPictures.h - A program's pictures, on request -*- C++ -*-//
//
// What a sample (or any OCE program) adds to be seen: given
// `--pictures=DIR` on its command line it records its scene at up to
// FramesPerSecond frames per simulated second and, at finish(), writes
//   DIR/NAME.gltf            the animated glTF 2.0 scene
//   DIR/NAME.html            the HTML viewer playing it (and plotting the
//                            series, if the program gave columns)
//   DIR/NAME.csv             the series, if any
//   DIR/pov/NAME_NNNN.pov    a POV-Ray scene per frame
// which cmake/RenderPictures.cmake traces to PNG frames, a video and a
// still. Without the option it does nothing and costs nothing.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_RUNPICTURES_H
#define OCE_RENDER_RUNPICTURES_H

#include "oce/render/Recorder.h"
#include "oce/render/TimeSeries.h"

#include <memory>
#include <string>

namespace oce {

class RunPictures {
public:
  /// Looks for --pictures=DIR and --frame-rate=N in argv.
  RunPictures(std::string Name, int argc, char **argv);

  bool enabled() const { return !Directory.empty(); }
  const std::string &directory() const { return Directory; }

  /// What to record (both must outlive this object); \p View nullptr
  /// frames the whole run.
  void watch(OCE_Object &Scene, Camera *View = nullptr);
  /// Values recorded at the same frames, plotted by the viewer: add columns
  /// (TimeSeries::add) before the first frame.
  TimeSeries &series() { return Series; }
  /// The canvas's settings (force arrows' scale), when enabled.
  Canvas *canvas() { return Rec ? &Rec->canvas() : nullptr; }

  /// Called at every frame of the simulation: records the frames due.
  void frame(double T);
  /// Records \p T whatever the frame rate (a run's last frame).
  void frameNow(double T);
  /// Writes the files; returns how many frames were recorded.
  std::size_t finish();

  double frameRate() const { return FramesPerSecond; }

private:
  std::string Name, Directory;
  double FramesPerSecond = 25.0;
  double Next = -1e300, Last = 0;
  std::unique_ptr<Recorder> Rec;
  TimeSeries Series;
};

} // namespace oce

#endif // OCE_RENDER_RUNPICTURES_H
