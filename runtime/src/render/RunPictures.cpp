//===- RunPictures.cpp - A program's pictures, on request -----------------===//
#include "oce/render/RunPictures.h"

#include "oce/core/Error.h"
#include "oce/render/Gltf.h"
#include "oce/render/HtmlViewer.h"
#include "oce/render/PovRay.h"

#include <filesystem>
#include <iostream>

namespace oce {

RunPictures::RunPictures(std::string Name, int argc, char **argv)
    : Name(std::move(Name)) {
  for (int I = 1; I < argc; ++I) {
    std::string A = argv[I];
    if (A.rfind("--pictures=", 0) == 0) {
      Directory = A.substr(11);
      if (Directory.empty())
        throw Error("--pictures= needs a directory");
    } else if (A.rfind("--frame-rate=", 0) == 0) {
      try {
        FramesPerSecond = std::stod(A.substr(13));
      } catch (const std::exception &) {
        FramesPerSecond = 0;
      }
      if (!(FramesPerSecond > 0 && FramesPerSecond <= 1000))
        throw Error("--frame-rate: '" + A.substr(13) +
                    "' is not a rate between 0 and 1000 frames per second");
    }
  }
}

void RunPictures::watch(OCE_Object &Scene, Camera *View) {
  if (enabled())
    Rec = std::make_unique<Recorder>(Scene, View);
}

void RunPictures::frame(double T) {
  if (!Rec || T < Next - 1e-9 / FramesPerSecond)
    return;
  frameNow(T);
}

void RunPictures::frameNow(double T) {
  if (!Rec)
    return;
  if (Rec->frameCount() && T <= Last)
    return; // already recorded
  Rec->record(T);
  if (!Series.columns().empty())
    Series.record(T);
  Last = T;
  Next = T + 1.0 / FramesPerSecond;
}

std::size_t RunPictures::finish() {
  if (!Rec)
    return 0;
  if (Rec->frameCount() == 0)
    throw Error("--pictures: " + Name + " recorded no frames");
  namespace fs = std::filesystem;
  std::error_code Ec;
  fs::create_directories(fs::path(Directory) / "pov", Ec);
  if (Ec)
    throw Error("--pictures: cannot create '" + Directory +
                "/pov': " + Ec.message());
  const Recording &Run = Rec->recording();
  const std::string Stem = Directory + "/" + Name;
  const std::string Scene = gltfDocument(Run);
  writeGltfDocument(Stem + ".gltf", Scene);
  const bool Plots = !Series.columns().empty();
  ViewerOptions Viewer;
  Viewer.Title = Name;
  writeHtmlViewer(Stem + ".html", Scene, Plots ? &Series : nullptr, Viewer);
  if (Plots)
    Series.writeCsv(Stem + ".csv");
  writePovFrames(Directory + "/pov", Name, Run);
  std::cerr << Name << ": " << Run.Frames.size() << " frames written to "
            << Directory << "\n";
  return Run.Frames.size();
}

} // namespace oce
