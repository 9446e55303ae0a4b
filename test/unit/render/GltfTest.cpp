//===- GltfTest.cpp - The animated glTF read back with tinygltf -----------===//

#include "oce/render/Gltf.h"
#include "GltfReading.h"
#include "oce/mathspec/FlexibleBody.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/render/Camera.h"
#include "oce/render/RenderList.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>

namespace {

using namespace oce;
using Eigen::Vector3d;

tinygltf::Model parse(const std::string &Doc) {
  tinygltf::TinyGLTF Loader;
  tinygltf::Model M;
  std::string Err, Warn;
  bool Ok = Loader.LoadASCIIFromString(&M, &Err, &Warn, Doc.data(),
                                       static_cast<unsigned>(Doc.size()), "");
  EXPECT_TRUE(Ok) << Err;
  EXPECT_EQ(Warn, "");
  return M;
}

const tinygltf::Node &named(const tinygltf::Model &M, const std::string &N) {
  for (const tinygltf::Node &Node : M.nodes)
    if (Node.name == N)
      return Node;
  ADD_FAILURE() << "no node " << N;
  return M.nodes.front();
}

// A ball moving along x and a lattice squashed over three frames.
struct Scene {
  ID_Sphere Ball{1.0, 0.2, Vector3(0, 0, 0)};
  ID_FBody Jelly{1.0, Vector3(2, 0, 0), Vector3(3, 1, 1), 2, 2, 2};
  RenderList All;
  Camera Cam{Vector3d(0, -5, 1), Vector3d(0, 0, 0)};
  Recording Run;

  Scene() {
    Ball.setName("ball");
    Jelly.setName("jelly");
    All.add(Ball).add(Jelly);
    Cam.lookAt(Ball);
    Recorder R(All, &Cam);
    for (int F = 0; F < 3; ++F) {
      Ball.set_cm(Vector3(F, 0, 0));
      std::vector<double> Y(Jelly.stateSize());
      Jelly.writeState(Y.data());
      for (int N = 0; N < Jelly.nodeCount(); ++N)
        Y[6 * N + 2] *= 1.0 - 0.25 * F; // x y z, then momentum
      Jelly.readState(Y.data());
      R.record(0.5 * F);
    }
    Run = R.recording();
  }
};

TEST(Gltf, ReadsBackAsAnAnimatedScene) {
  Scene S;
  tinygltf::Model M = parse(gltfDocument(S.Run));
  EXPECT_EQ(M.asset.version, "2.0");
  ASSERT_EQ(M.scenes.size(), 1u);
  // z up to y up: the root turns a quarter about x.
  const tinygltf::Node &Root = M.nodes.at(M.scenes[0].nodes.at(0));
  ASSERT_EQ(Root.rotation.size(), 4u);
  EXPECT_NEAR(Root.rotation[0], -std::sqrt(0.5), 1e-12);
  EXPECT_EQ(Root.children.size(), 3u); // ball, jelly, camera
  ASSERT_EQ(M.animations.size(), 1u);
  const tinygltf::Animation &A = M.animations[0];

  // The ball's translation track is where the ball was at each time.
  int Ball = -1;
  for (std::size_t I = 0; I < M.nodes.size(); ++I)
    if (M.nodes[I].name == "ID_Sphere 'ball'")
      Ball = static_cast<int>(I);
  ASSERT_GE(Ball, 0);
  bool SawTranslation = false;
  for (const tinygltf::AnimationChannel &C : A.channels) {
    if (C.target_node != Ball || C.target_path != "translation")
      continue;
    SawTranslation = true;
    const tinygltf::AnimationSampler &Smp = A.samplers.at(C.sampler);
    EXPECT_EQ(oce::testing::gltfFloats(M, Smp.input),
              (std::vector<float>{0.0f, 0.5f, 1.0f}));
    EXPECT_EQ(oce::testing::gltfFloats(M, Smp.output),
              (std::vector<float>{0, 0, 0, 1, 0, 0, 2, 0, 0}));
  }
  EXPECT_TRUE(SawTranslation);

  // The lattice: one morph target per later frame, STEP weights.
  const tinygltf::Node &Jelly = named(M, "ID_FBody 'jelly'");
  const tinygltf::Mesh &JM = M.meshes.at(Jelly.mesh);
  EXPECT_EQ(JM.primitives.at(0).targets.size(), 2u);
  bool SawWeights = false;
  for (const tinygltf::AnimationChannel &C : A.channels)
    if (C.target_path == "weights") {
      SawWeights = true;
      EXPECT_EQ(A.samplers.at(C.sampler).interpolation, "STEP");
      EXPECT_EQ(oce::testing::gltfFloats(M, A.samplers.at(C.sampler).output),
                (std::vector<float>{0, 0, 1, 0, 0, 1}));
    }
  EXPECT_TRUE(SawWeights);

  // The camera: a perspective camera node looking at the ball.
  const tinygltf::Node &Cam = named(M, "camera");
  ASSERT_GE(Cam.camera, 0);
  EXPECT_EQ(M.cameras.at(Cam.camera).type, "perspective");
  EXPECT_NEAR(M.cameras[Cam.camera].perspective.yfov, 40 * M_PI / 180, 1e-12);
}

TEST(Gltf, RefusesWhatItCannotWrite) {
  EXPECT_THROW(gltfDocument(Recording()), Error);
  Recording Changing;
  Changing.Frames.resize(2);
  for (int F = 0; F < 2; ++F) {
    Shape Line;
    Line.Kind = ShapeKind::Polyline;
    Line.Label = "growing line";
    Line.Width = 0.1;
    Line.Points.assign(2 + F, Vector3d::Zero());
    for (std::size_t P = 0; P < Line.Points.size(); ++P)
      Line.Points[P].x() = P;
    Changing.Frames[F].Time = F;
    Changing.Frames[F].Shapes.push_back(Line);
  }
  try {
    gltfDocument(Changing);
    FAIL() << "no error";
  } catch (const Error &E) {
    EXPECT_NE(std::string(E.what()).find("growing line"), std::string::npos);
  }
  Scene S;
  EXPECT_THROW(writeGltf("/nonexistent-dir/run.gltf", S.Run), Error);
}

} // namespace
