//===- oce/render/Gltf.h - A recorded run as animated glTF 2.0 --*- C++ -*-===//
//
// The interchange form of a run: one glTF 2.0 scene (written by tinygltf)
// that Blender, three.js and the HTML viewer open. Each shape drawn under
// one key becomes a node: rigid primitives are one unit mesh moved by
// translation/rotation/scale tracks; shapes whose points change (a flexible
// lattice's surface) are one mesh with a morph target per frame, switched
// by STEP weight tracks. The recorded camera is an animated camera node.
// OCE's world is z-up and glTF's y-up: everything hangs under one root node
// that turns z into y.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_GLTF_H
#define OCE_RENDER_GLTF_H

#include "oce/render/Recorder.h"

#include <string>

namespace oce {

struct GltfOptions {
  /// Segments around spheres, cylinders and path tubes.
  int Segments = 24;
  /// glTF's camera aspect ratio (0: let the viewer use its window's).
  double AspectRatio = 0.0;
};

/// The run as a .gltf JSON document with its buffer embedded (a data: URI).
/// Throws oce::Error if the recording is empty or a shape changes its
/// number of points or triangles between frames.
std::string gltfDocument(const Recording &Run, const GltfOptions &O = {});

/// Writes gltfDocument() to \p Path; throws oce::Error naming the path.
void writeGltf(const std::string &Path, const Recording &Run,
               const GltfOptions &O = {});
/// Writes a document gltfDocument() made to \p Path (for callers that also
/// use the document otherwise); throws oce::Error naming the path.
void writeGltfDocument(const std::string &Path, const std::string &Document);

} // namespace oce

#endif // OCE_RENDER_GLTF_H
