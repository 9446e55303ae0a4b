//===- Gltf.cpp - A recorded run as animated glTF 2.0 (tinygltf) ----------===//
#include "oce/render/Gltf.h"

#include "Tessellation.h"
#include "oce/core/Error.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace oce {

namespace {

using tessellation::TriangleMesh;

// Appends accessors to one buffer and names everything it makes.
class ModelBuilder {
public:
  ModelBuilder() {
    M.asset.version = "2.0";
    M.asset.generator = "OCE";
    M.buffers.emplace_back();
  }

  int floats(const std::vector<float> &V, int Type, bool Vertices) {
    int Width = tinygltf::GetNumComponentsInType(Type);
    tinygltf::Accessor A;
    A.bufferView = view(V.data(), V.size() * sizeof(float),
                        Vertices ? TINYGLTF_TARGET_ARRAY_BUFFER : 0);
    A.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    A.type = Type;
    A.count = V.size() / Width;
    // min and max: required for positions and animation times, and cheap.
    A.minValues.assign(Width, INFINITY);
    A.maxValues.assign(Width, -INFINITY);
    for (std::size_t I = 0; I < V.size(); ++I) {
      A.minValues[I % Width] = std::min<double>(A.minValues[I % Width], V[I]);
      A.maxValues[I % Width] = std::max<double>(A.maxValues[I % Width], V[I]);
    }
    M.accessors.push_back(A);
    return static_cast<int>(M.accessors.size()) - 1;
  }

  int indices(const std::vector<std::uint32_t> &V) {
    tinygltf::Accessor A;
    A.bufferView = view(V.data(), V.size() * sizeof(std::uint32_t),
                        TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    A.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    A.type = TINYGLTF_TYPE_SCALAR;
    A.count = V.size();
    M.accessors.push_back(A);
    return static_cast<int>(M.accessors.size()) - 1;
  }

  int material(const Surface &S) {
    for (std::size_t I = 0; I < Looks.size(); ++I)
      if (Looks[I] == S)
        return static_cast<int>(I);
    tinygltf::Material Mat;
    Mat.name = "surface " + std::to_string(Looks.size());
    Mat.pbrMetallicRoughness.baseColorFactor = {S.Color[0], S.Color[1],
                                                S.Color[2], S.Opacity};
    Mat.pbrMetallicRoughness.metallicFactor = 0.0;
    Mat.pbrMetallicRoughness.roughnessFactor = 1.0 - 0.6 * S.Shininess;
    Mat.doubleSided = true; // lattices may turn inside out
    if (S.Opacity < 1)
      Mat.alphaMode = "BLEND";
    M.materials.push_back(Mat);
    Looks.push_back(S);
    return static_cast<int>(M.materials.size()) - 1;
  }

  /// A mesh of one triangle primitive.
  int mesh(const std::string &Name, const TriangleMesh &T, int Material) {
    tinygltf::Primitive P;
    P.attributes["POSITION"] = floats(T.Positions, TINYGLTF_TYPE_VEC3, true);
    if (!T.Normals.empty())
      P.attributes["NORMAL"] = floats(T.Normals, TINYGLTF_TYPE_VEC3, true);
    P.indices = indices(T.Indices);
    P.material = Material;
    P.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh Me;
    Me.name = Name;
    Me.primitives.push_back(P);
    M.meshes.push_back(Me);
    return static_cast<int>(M.meshes.size()) - 1;
  }

  tinygltf::Model M;

private:
  int view(const void *Data, std::size_t Bytes, int Target) {
    std::vector<unsigned char> &B = M.buffers[0].data;
    while (B.size() % 4)
      B.push_back(0);
    tinygltf::BufferView V;
    V.buffer = 0;
    V.byteOffset = B.size();
    V.byteLength = Bytes;
    V.target = Target;
    const unsigned char *P = static_cast<const unsigned char *>(Data);
    B.insert(B.end(), P, P + Bytes);
    M.bufferViews.push_back(V);
    return static_cast<int>(M.bufferViews.size()) - 1;
  }

  std::vector<Surface> Looks;
};

// One shape followed through the run: where it is in each frame (nullptr
// where it was not drawn).
struct Track {
  std::vector<const Shape *> InFrame;
  const Shape *first() const {
    for (const Shape *S : InFrame)
      if (S)
        return S;
    return nullptr;
  }
};

bool movesItsPoints(const Shape &S) {
  return S.Kind == ShapeKind::Polyline || S.Kind == ShapeKind::Mesh;
}

// The node transform of a rigid primitive: its unit mesh scaled, turned
// and moved.
void unitTransform(const Shape &S, Eigen::Vector3d &T, Eigen::Quaterniond &R,
                   Eigen::Vector3d &Scale) {
  switch (S.Kind) {
  case ShapeKind::Arrow: {
    Eigen::Vector3d Axis = S.Points[1] - S.Points[0];
    double L = Axis.norm();
    T = S.Points[0];
    R = L > 0 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                                   Axis / L)
              : Eigen::Quaterniond::Identity();
    Scale = Eigen::Vector3d(S.Width, S.Width, L);
    return;
  }
  case ShapeKind::Sphere:
  case ShapeKind::Box:
  case ShapeKind::Cylinder:
    T = S.Pose.translation();
    R = Eigen::Quaterniond(S.Pose.linear());
    Scale = S.Size;
    return;
  case ShapeKind::Polyline:
  case ShapeKind::Mesh:
    T.setZero();
    R.setIdentity();
    Scale.setOnes();
    return;
  }
}

TriangleMesh trianglesOf(const Shape &S, int Segments) {
  if (S.Kind == ShapeKind::Polyline)
    return tessellation::tube(S.Points, S.Width, std::max(Segments / 3, 6));
  TriangleMesh T;
  for (const Eigen::Vector3d &P : S.Points)
    for (int K = 0; K < 3; ++K)
      T.Positions.push_back(static_cast<float>(P[K]));
  for (const Eigen::Vector3i &Tri : S.Triangles)
    for (int K = 0; K < 3; ++K)
      T.Indices.push_back(static_cast<std::uint32_t>(Tri[K]));
  return T;
}

void addChannel(tinygltf::Animation &A, int Node, const std::string &Path,
                int Input, int Output, const char *Interpolation) {
  tinygltf::AnimationSampler S;
  S.input = Input;
  S.output = Output;
  S.interpolation = Interpolation;
  A.samplers.push_back(S);
  tinygltf::AnimationChannel C;
  C.sampler = static_cast<int>(A.samplers.size()) - 1;
  C.target_node = Node;
  C.target_path = Path;
  A.channels.push_back(C);
}

class SceneWriter {
public:
  SceneWriter(const Recording &Run, const GltfOptions &O) : Run(Run), O(O) {}

  std::string write() {
    if (Run.empty())
      throw Error("glTF: the recording has no frames");
    collectTracks();
    tinygltf::Node Root;
    Root.name = "OCE world (z up)";
    // z up to glTF's y up: a quarter turn about x.
    Root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
    std::vector<float> Times;
    for (const RecordedFrame &F : Run.Frames)
      Times.push_back(static_cast<float>(F.Time - Run.startTime()));
    TimeAccessor = B.floats(Times, TINYGLTF_TYPE_SCALAR, false);
    Clip.name = "run";
    for (auto &[Key, T] : Tracks)
      Root.children.push_back(shapeNode(T));
    Root.children.push_back(cameraNode());
    B.M.nodes.push_back(Root);
    tinygltf::Scene S;
    S.name = "OCE run";
    S.nodes.push_back(static_cast<int>(B.M.nodes.size()) - 1);
    B.M.scenes.push_back(S);
    B.M.defaultScene = 0;
    if (Run.Frames.size() > 1)
      B.M.animations.push_back(Clip);
    tinygltf::TinyGLTF Writer;
    std::ostringstream Out;
    if (!Writer.WriteGltfSceneToStream(&B.M, Out, false, false))
      throw Error("glTF: tinygltf could not write the scene");
    return Out.str();
  }

private:
  void collectTracks() {
    for (std::size_t F = 0; F < Run.Frames.size(); ++F)
      for (const Shape &S : Run.Frames[F].Shapes) {
        Track &T = Tracks[S.Key];
        if (T.InFrame.empty())
          T.InFrame.assign(Run.Frames.size(), nullptr);
        T.InFrame[F] = &S;
      }
  }

  int addNode(tinygltf::Node N) {
    B.M.nodes.push_back(std::move(N));
    return static_cast<int>(B.M.nodes.size()) - 1;
  }

  int unitMesh(ShapeKind K, const Surface &S) {
    auto Key = std::make_pair(static_cast<int>(K), B.material(S));
    auto It = UnitMeshes.find(Key);
    if (It != UnitMeshes.end())
      return It->second;
    TriangleMesh T;
    switch (K) {
    case ShapeKind::Sphere:
      T = tessellation::unitSphere(O.Segments);
      break;
    case ShapeKind::Box:
      T = tessellation::unitBox();
      break;
    case ShapeKind::Cylinder:
      T = tessellation::unitCylinder(O.Segments);
      break;
    default:
      T = tessellation::unitArrow(O.Segments);
      break;
    }
    int Mesh = B.mesh(std::string("unit ") + shapeKindName(K), T, Key.second);
    UnitMeshes[Key] = Mesh;
    return Mesh;
  }

  int shapeNode(const Track &T) {
    const Shape &First = *T.first();
    tinygltf::Node N;
    N.name = First.Label.empty() ? shapeKindName(First.Kind) : First.Label;
    bool Absent = false;
    for (const Shape *S : T.InFrame)
      Absent |= S == nullptr;
    std::vector<float> Tr, Ro, Sc;
    Eigen::Quaterniond Last = Eigen::Quaterniond::Identity();
    const Shape *Seen = &First;
    for (const Shape *S : T.InFrame) {
      Eigen::Vector3d Pos, Scale;
      Eigen::Quaterniond Rot;
      unitTransform(S ? *S : *Seen, Pos, Rot, Scale);
      if (S)
        Seen = S;
      else
        Scale.setZero(); // not drawn in this frame: hidden
      if (Rot.coeffs().dot(Last.coeffs()) < 0) // the short way round
        Rot.coeffs() *= -1.0;
      Last = Rot;
      for (int K = 0; K < 3; ++K) {
        Tr.push_back(static_cast<float>(Pos[K]));
        Sc.push_back(static_cast<float>(Scale[K]));
      }
      for (int K = 0; K < 4; ++K) // x y z w, as glTF wants
        Ro.push_back(static_cast<float>(Rot.coeffs()[K]));
    }
    int Node;
    if (movesItsPoints(First)) {
      std::vector<float> Weights;
      N.mesh = pointsMesh(T, First, Weights);
      Node = addNode(N);
      if (!Weights.empty())
        addChannel(Clip, Node, "weights", TimeAccessor,
                   B.floats(Weights, TINYGLTF_TYPE_SCALAR, false), "STEP");
    } else {
      N.mesh = unitMesh(First.Kind, First.Look);
      N.translation = {Tr[0], Tr[1], Tr[2]};
      N.rotation = {Ro[0], Ro[1], Ro[2], Ro[3]};
      N.scale = {Sc[0], Sc[1], Sc[2]};
      Node = addNode(N);
      if (Run.Frames.size() > 1) {
        addChannel(Clip, Node, "translation", TimeAccessor,
                   B.floats(Tr, TINYGLTF_TYPE_VEC3, false), "LINEAR");
        addChannel(Clip, Node, "rotation", TimeAccessor,
                   B.floats(Ro, TINYGLTF_TYPE_VEC4, false), "LINEAR");
      }
    }
    if (Run.Frames.size() > 1 && (Absent || !movesItsPoints(First)))
      addChannel(Clip, Node, "scale", TimeAccessor,
                 B.floats(Sc, TINYGLTF_TYPE_VEC3, false),
                 movesItsPoints(First) ? "STEP" : "LINEAR");
    return Node;
  }

  // A mesh whose points move: the first frame's points, and a morph
  // target per later frame that differs, switched on by the STEP weights
  // it leaves in \p W (empty if nothing moves).
  int pointsMesh(const Track &T, const Shape &First, std::vector<float> &W) {
    TriangleMesh Base = trianglesOf(First, O.Segments);
    std::vector<TriangleMesh> Later(T.InFrame.size());
    std::vector<int> Target(T.InFrame.size(), -1);
    int Targets = 0;
    for (std::size_t F = 0; F < T.InFrame.size(); ++F) {
      const Shape *S = T.InFrame[F];
      if (!S || S == &First)
        continue;
      if (S->Points.size() != First.Points.size() ||
          S->Triangles.size() != First.Triangles.size())
        throw Error("glTF: " + First.Label +
                    " changes its number of points "
                    "or triangles at t = " +
                    std::to_string(Run.Frames[F].Time) +
                    "; a glTF mesh keeps its shape's topology");
      Later[F] = trianglesOf(*S, O.Segments);
      if (Later[F].Positions != Base.Positions)
        Target[F] = Targets++;
    }
    int Mesh = B.mesh(First.Label, Base, B.material(First.Look));
    if (Targets == 0)
      return Mesh;
    for (std::size_t F = 0; F < T.InFrame.size(); ++F) {
      if (Target[F] < 0)
        continue;
      std::vector<float> Delta(Base.Positions.size());
      for (std::size_t I = 0; I < Delta.size(); ++I)
        Delta[I] = Later[F].Positions[I] - Base.Positions[I];
      int A = B.floats(Delta, TINYGLTF_TYPE_VEC3, true);
      B.M.meshes[Mesh].primitives[0].targets.push_back({{"POSITION", A}});
    }
    B.M.meshes[Mesh].weights.assign(Targets, 0.0);
    // Frames where the shape was not drawn keep the last drawn target.
    W.assign(T.InFrame.size() * Targets, 0.0f);
    int On = -1;
    for (std::size_t F = 0; F < T.InFrame.size(); ++F) {
      if (T.InFrame[F])
        On = Target[F];
      if (On >= 0)
        W[F * Targets + On] = 1.0f;
    }
    return Mesh;
  }

  int cameraNode() {
    const CameraView &V0 = Run.Frames.front().View;
    tinygltf::Camera C;
    C.name = "camera";
    C.type = "perspective";
    const double Pi = std::acos(-1.0);
    C.perspective.yfov = V0.FieldOfView * Pi / 180;
    C.perspective.znear = 0.01;
    C.perspective.zfar = 1000.0;
    C.perspective.aspectRatio = O.AspectRatio;
    B.M.cameras.push_back(C);
    std::vector<float> Tr, Ro;
    Eigen::Quaterniond Last = Eigen::Quaterniond::Identity();
    for (const RecordedFrame &F : Run.Frames) {
      Eigen::Isometry3d CameraToWorld = F.View.viewMatrix().inverse();
      Eigen::Quaterniond Q(CameraToWorld.linear());
      if (Q.coeffs().dot(Last.coeffs()) < 0)
        Q.coeffs() *= -1.0;
      Last = Q;
      for (int K = 0; K < 3; ++K)
        Tr.push_back(static_cast<float>(CameraToWorld.translation()[K]));
      for (int K = 0; K < 4; ++K)
        Ro.push_back(static_cast<float>(Q.coeffs()[K]));
    }
    tinygltf::Node N;
    N.name = "camera";
    N.camera = static_cast<int>(B.M.cameras.size()) - 1;
    N.translation = {Tr[0], Tr[1], Tr[2]};
    N.rotation = {Ro[0], Ro[1], Ro[2], Ro[3]};
    int Node = addNode(N);
    if (Run.Frames.size() > 1) {
      addChannel(Clip, Node, "translation", TimeAccessor,
                 B.floats(Tr, TINYGLTF_TYPE_VEC3, false), "LINEAR");
      addChannel(Clip, Node, "rotation", TimeAccessor,
                 B.floats(Ro, TINYGLTF_TYPE_VEC4, false), "LINEAR");
    }
    return Node;
  }

  const Recording &Run;
  GltfOptions O;
  ModelBuilder B;
  std::map<ShapeKey, Track> Tracks;
  std::map<std::pair<int, int>, int> UnitMeshes;
  tinygltf::Animation Clip;
  int TimeAccessor = -1;
};

} // namespace

std::string gltfDocument(const Recording &Run, const GltfOptions &O) {
  return SceneWriter(Run, O).write();
}

void writeGltf(const std::string &Path, const Recording &Run,
               const GltfOptions &O) {
  writeGltfDocument(Path, gltfDocument(Run, O));
}

void writeGltfDocument(const std::string &Path, const std::string &Doc) {
  std::ofstream Out(Path, std::ios::binary);
  if (!Out || !(Out << Doc) || !(Out.flush()))
    throw Error("glTF: cannot write '" + Path + "': " + std::strerror(errno));
}

} // namespace oce
