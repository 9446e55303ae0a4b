//===- WriteViewerSample.cpp - A small recorded run for the viewer's test -===//
//
// Writes, with tinygltf, an animated glTF scene whose buffers are embedded
// as data: URIs, and the run's TimeSeries, into one HTML viewer:
//
//   - a red box moving along +x, x(t) = -1 + t^2/2 m for t in [0, 2] s
//     (node translation, LINEAR);
//   - a green quad below it whose morph target raises its upper edge, its
//     weight 0 before t = 1 s and 1 from then on (STEP);
//   - a perspective camera at z = 5 looking down -z at both.
//
// The series has x [m] and v = t [m/s]. viewer_browser.mjs checks what the
// page shows against these.
//
// usage: oce_viewer_sample <out.html>
//
//===----------------------------------------------------------------------===//

#include "oce/render/HtmlViewer.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <sstream>

namespace {

constexpr double Duration = 2.0;
double boxX(double T) { return -1 + T * T / 2; }

/// Appends typed data to the model's one buffer, each piece in a view of its
/// own, and describes it with accessors.
class BufferBuilder {
public:
  explicit BufferBuilder(tinygltf::Model &M) : M(M) {
    M.buffers.emplace_back();
  }

  template <typename T> int view(const std::vector<T> &Data, int Target = 0) {
    std::vector<unsigned char> &Bytes = M.buffers[0].data;
    while (Bytes.size() % 4 != 0)
      Bytes.push_back(0);
    tinygltf::BufferView V;
    V.buffer = 0;
    V.byteOffset = Bytes.size();
    V.byteLength = Data.size() * sizeof(T);
    V.target = Target;
    const auto *Raw = reinterpret_cast<const unsigned char *>(Data.data());
    Bytes.insert(Bytes.end(), Raw, Raw + V.byteLength);
    M.bufferViews.push_back(V);
    return static_cast<int>(M.bufferViews.size() - 1);
  }

  /// Floats of \p Width components each (1 scalar, 3 vec3), with their
  /// bounds (glTF requires them on positions and animation inputs).
  int floats(const std::vector<float> &Data, int Width, int Target = 0) {
    tinygltf::Accessor A;
    A.bufferView = view(Data, Target);
    A.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    A.count = Data.size() / Width;
    A.type = Width == 1 ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC3;
    A.minValues.assign(Width, 1e30);
    A.maxValues.assign(Width, -1e30);
    for (size_t I = 0; I < Data.size(); ++I) {
      A.minValues[I % Width] =
          std::min<double>(A.minValues[I % Width], Data[I]);
      A.maxValues[I % Width] =
          std::max<double>(A.maxValues[I % Width], Data[I]);
    }
    M.accessors.push_back(A);
    return static_cast<int>(M.accessors.size() - 1);
  }

  int indices(const std::vector<std::uint16_t> &Data) {
    tinygltf::Accessor A;
    A.bufferView = view(Data, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    A.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    A.count = Data.size();
    A.type = TINYGLTF_TYPE_SCALAR;
    M.accessors.push_back(A);
    return static_cast<int>(M.accessors.size() - 1);
  }

private:
  tinygltf::Model &M;
};

int addMaterial(tinygltf::Model &M, std::vector<double> Colour) {
  tinygltf::Material Mat;
  Mat.pbrMetallicRoughness.baseColorFactor = std::move(Colour);
  Mat.pbrMetallicRoughness.metallicFactor = 0;
  Mat.pbrMetallicRoughness.roughnessFactor = 0.8;
  Mat.doubleSided = true;
  M.materials.push_back(Mat);
  return static_cast<int>(M.materials.size() - 1);
}

int addNode(tinygltf::Model &M, tinygltf::Node N) {
  M.nodes.push_back(std::move(N));
  M.scenes[0].nodes.push_back(static_cast<int>(M.nodes.size() - 1));
  return static_cast<int>(M.nodes.size() - 1);
}

/// A box of half side 0.25: 6 faces of 4 vertices with their normals.
int addBoxMesh(tinygltf::Model &M, BufferBuilder &B) {
  std::vector<float> Positions, Normals;
  std::vector<std::uint16_t> Indices;
  for (int Axis = 0; Axis < 3; ++Axis)
    for (int Sign = -1; Sign <= 1; Sign += 2) {
      int U = (Axis + 1) % 3, V = (Axis + 2) % 3;
      auto Base = static_cast<std::uint16_t>(Positions.size() / 3);
      const float Corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto &C : Corners) {
        float P[3], N[3] = {0, 0, 0};
        P[Axis] = 0.25f * Sign;
        P[U] = 0.25f * C[0];
        P[V] = 0.25f * C[1] * Sign; // counter-clockwise seen from outside
        N[Axis] = static_cast<float>(Sign);
        Positions.insert(Positions.end(), P, P + 3);
        Normals.insert(Normals.end(), N, N + 3);
      }
      for (int I : {0, 1, 2, 0, 2, 3})
        Indices.push_back(static_cast<std::uint16_t>(Base + I));
    }
  tinygltf::Primitive P;
  P.attributes["POSITION"] =
      B.floats(Positions, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
  P.attributes["NORMAL"] = B.floats(Normals, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
  P.indices = B.indices(Indices);
  P.material = addMaterial(M, {1, 0, 0, 1});
  P.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh Mesh;
  Mesh.name = "box";
  Mesh.primitives.push_back(P);
  M.meshes.push_back(Mesh);
  return static_cast<int>(M.meshes.size() - 1);
}

/// A quad from (-0.3, -0.9) to (0.3, -0.5) in the plane z = 0 whose one
/// morph target raises its upper edge by 0.4.
int addFlagMesh(tinygltf::Model &M, BufferBuilder &B) {
  std::vector<float> Positions = {-0.3f, -0.9f, 0, 0.3f,  -0.9f, 0,
                                  0.3f,  -0.5f, 0, -0.3f, -0.5f, 0};
  std::vector<float> Normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::vector<float> Raise = {0, 0, 0, 0, 0, 0, 0, 0.4f, 0, 0, 0.4f, 0};
  tinygltf::Primitive P;
  P.attributes["POSITION"] =
      B.floats(Positions, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
  P.attributes["NORMAL"] = B.floats(Normals, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
  P.indices = B.indices({0, 1, 2, 0, 2, 3});
  P.targets.push_back(
      {{"POSITION", B.floats(Raise, 3, TINYGLTF_TARGET_ARRAY_BUFFER)}});
  P.material = addMaterial(M, {0, 0.8, 0, 1});
  P.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh Mesh;
  Mesh.name = "flag";
  Mesh.primitives.push_back(P);
  Mesh.weights = {0};
  M.meshes.push_back(Mesh);
  return static_cast<int>(M.meshes.size() - 1);
}

void addChannel(tinygltf::Animation &A, int Node, const std::string &Path,
                int Input, int Output, const std::string &Interpolation) {
  tinygltf::AnimationSampler S;
  S.input = Input;
  S.output = Output;
  S.interpolation = Interpolation;
  A.samplers.push_back(S);
  tinygltf::AnimationChannel C;
  C.sampler = static_cast<int>(A.samplers.size() - 1);
  C.target_node = Node;
  C.target_path = Path;
  A.channels.push_back(C);
}

std::string sceneGltf() {
  tinygltf::Model M;
  M.asset.version = "2.0";
  M.asset.generator = "OCE viewer test";
  M.scenes.emplace_back();
  M.defaultScene = 0;
  BufferBuilder B(M);

  tinygltf::Node Box;
  Box.name = "box";
  Box.mesh = addBoxMesh(M, B);
  Box.translation = {boxX(0), 0, 0};
  int BoxNode = addNode(M, Box);

  tinygltf::Node Flag;
  Flag.name = "flag";
  Flag.mesh = addFlagMesh(M, B);
  int FlagNode = addNode(M, Flag);

  tinygltf::Camera Camera;
  Camera.type = "perspective";
  Camera.perspective.yfov = 0.8;
  Camera.perspective.aspectRatio = 1.5;
  Camera.perspective.znear = 0.1;
  Camera.perspective.zfar = 100;
  M.cameras.push_back(Camera);
  tinygltf::Node Eye;
  Eye.name = "camera";
  Eye.camera = 0;
  Eye.translation = {0, 0, 5};
  addNode(M, Eye);

  std::vector<float> Times, Translations;
  for (int I = 0; I <= 20; ++I) {
    double T = Duration * I / 20;
    Times.push_back(static_cast<float>(T));
    Translations.insert(Translations.end(),
                        {static_cast<float>(boxX(T)), 0.f, 0.f});
  }
  tinygltf::Animation A;
  A.name = "run";
  addChannel(A, BoxNode, "translation", B.floats(Times, 1),
             B.floats(Translations, 3), "LINEAR");
  addChannel(A, FlagNode, "weights", B.floats({0, 1}, 1), B.floats({0, 1}, 1),
             "STEP");
  M.animations.push_back(A);
  M.buffers[0].name = "run";

  std::ostringstream Json;
  tinygltf::TinyGLTF Writer;
  if (!Writer.WriteGltfSceneToStream(&M, Json, false, false))
    throw oce::Error("tinygltf could not write the scene");
  return Json.str();
}

} // namespace

int main(int Argc, char **Argv) {
  if (Argc != 2) {
    std::cerr << "usage: " << Argv[0] << " <out.html>\n";
    return 2;
  }
  try {
    double T = 0;
    oce::TimeSeries Series;
    Series.add("x", "m", [&] { return boxX(T); });
    Series.add("v", "m/s", [&] { return T; });
    for (int I = 0; I <= 100; ++I) {
      T = Duration * I / 100;
      Series.record(T);
    }
    oce::ViewerOptions Options;
    Options.Title = "Viewer test: a box moving along x";
    Options.PlotColumns = {"x"};
    oce::writeHtmlViewer(Argv[1], sceneGltf(), &Series, Options);
  } catch (const std::exception &E) {
    std::cerr << Argv[0] << ": " << E.what() << "\n";
    return 1;
  }
  return 0;
}
