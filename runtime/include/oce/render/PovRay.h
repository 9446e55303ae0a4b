//===- oce/render/PovRay.h - Off-line frames for the POV-Ray tracer -*- C++
//-*-//
//
// Thesis §7.2.6: "The off-line renderer outputs data to a file for off-line,
// and possibly, high quality renderers such as ray tracers." Each recorded
// frame becomes one POV-Ray 3.7 scene (Debian's povray renders it to PNG;
// cmake/RenderPictures.cmake turns the PNGs into a video with ffmpeg).
// OCE's world is right-handed and z-up; the camera's negative right vector
// makes POV-Ray's left-handed system agree.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_POVRAY_H
#define OCE_RENDER_POVRAY_H

#include "oce/render/Recorder.h"

#include <ostream>
#include <string>
#include <vector>

namespace oce {

struct PovOptions {
  int Width = 640, Height = 480; ///< the image the scene is framed for
  Eigen::Vector3f Background{0.92f, 0.94f, 0.97f};
  /// A checkered floor under everything drawn (at the recording's lowest
  /// point), for depth and shadows.
  bool Floor = true;
};

/// One frame as a POV-Ray scene. \p Run gives the floor's height.
void writePovFrame(std::ostream &Out, const RecordedFrame &Frame,
                   const Recording &Run, const PovOptions &O = {});

/// Every frame into \p Directory as Stem_0000.pov, Stem_0001.pov, ...;
/// returns the paths. Throws oce::Error naming a file it cannot write.
std::vector<std::string> writePovFrames(const std::string &Directory,
                                        const std::string &Stem,
                                        const Recording &Run,
                                        const PovOptions &O = {});

} // namespace oce

#endif // OCE_RENDER_POVRAY_H
