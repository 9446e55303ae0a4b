//===- FrameCheck.cpp - A sample's rendered frame shows its objects -------===//
//
// oce_frame_check RUN.gltf FRAME.pov INDEX NODE COLOUR [NODE COLOUR ...]
//
// Reads the sample's recorded run (its glTF: where each object was at each
// frame and where the camera was), traces frame INDEX's POV-Ray scene, and
// checks that each NODE's centre shows in the picture, in its COLOUR
// (red, green, blue, orange), at the pixel the camera projects it to. Also
// checks the picture is not empty (not all background). Exit 0 if so.
//
//===----------------------------------------------------------------------===//

#include "../unit/render/GltfReading.h"
#include "../unit/render/PpmImage.h"
#include "oce/render/Canvas.h"

#include <tiny_gltf.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace {

int nodeNamed(const tinygltf::Model &M, const std::string &Name) {
  for (std::size_t I = 0; I < M.nodes.size(); ++I)
    if (M.nodes[I].name == Name)
      return static_cast<int>(I);
  return -1;
}

// The value of a node's track at frame \p F (Width floats).
std::vector<double> track(const tinygltf::Model &M, int Node,
                          const std::string &Path, int F, int Width) {
  for (const tinygltf::AnimationChannel &C : M.animations.at(0).channels)
    if (C.target_node == Node && C.target_path == Path) {
      std::vector<float> V = oce::testing::gltfFloats(
          M, M.animations[0].samplers.at(C.sampler).output);
      return std::vector<double>(V.begin() + F * Width,
                                 V.begin() + (F + 1) * Width);
    }
  return {};
}

bool looksLike(const std::string &Colour, const Eigen::Vector3d &P) {
  double R = P[0], G = P[1], B = P[2];
  if (Colour == "red")
    return R > 0.2 && R > 2 * G && R > 2 * B;
  if (Colour == "orange")
    return R > 0.3 && G > 0.6 * B && R > 1.3 * G && R > 2 * B;
  if (Colour == "green")
    return G > 0.2 && G > 1.5 * R && G > 1.5 * B;
  if (Colour == "blue")
    return B > 0.2 && B > 1.5 * R && B > 1.3 * G;
  return false;
}

} // namespace

int main(int argc, char **argv) {
  if (argc < 6 || (argc - 4) % 2) {
    std::cerr << "usage: oce_frame_check RUN.gltf FRAME.pov INDEX NODE COLOUR "
                 "[NODE COLOUR ...]\n";
    return 2;
  }
  tinygltf::TinyGLTF Loader;
  tinygltf::Model M;
  std::string Err, Warn;
  if (!Loader.LoadASCIIFromFile(&M, &Err, &Warn, argv[1])) {
    std::cerr << argv[1] << ": " << Err << "\n";
    return 1;
  }
  const int F = std::atoi(argv[3]);
  const int W = 320, H = 240;
  std::string Ppm = std::string(argv[2]) + ".check.ppm";
  std::string Command = std::string(OCE_POVRAY) + " +I" + argv[2] + " +O" +
                        Ppm + " +FP +W" + std::to_string(W) + " +H" +
                        std::to_string(H) + " -D +A0.1 -GA 2>/dev/null";
  if (std::system(Command.c_str()) != 0) {
    std::cerr << "POV-Ray failed: " << Command << "\n";
    return 1;
  }
  oce::testing::PpmImage I = oce::testing::PpmImage::read(Ppm);
  std::remove(Ppm.c_str());
  if (I.empty()) {
    std::cerr << "no picture from " << argv[2] << "\n";
    return 1;
  }

  // The camera at frame F, as recorded (glTF: looks down its -z, y up).
  int Cam = nodeNamed(M, "camera");
  std::vector<double> CT = track(M, Cam, "translation", F, 3),
                      CR = track(M, Cam, "rotation", F, 4);
  if (Cam < 0 || CT.empty() || CR.empty()) {
    std::cerr << "no animated camera in " << argv[1] << "\n";
    return 1;
  }
  Eigen::Quaterniond Q(CR[3], CR[0], CR[1], CR[2]);
  oce::CameraView View;
  View.Position = Eigen::Vector3d(CT[0], CT[1], CT[2]);
  View.LookAt = View.Position - Q.toRotationMatrix().col(2);
  View.Up = Q.toRotationMatrix().col(1);
  View.FieldOfView = M.cameras.at(M.nodes[Cam].camera).perspective.yfov * 180 /
                     std::acos(-1.0);

  // Not empty: a good share of the pixels are not the background's colour.
  Eigen::Vector3d Background = I.at(0, 0);
  int Drawn = 0;
  for (int Y = 0; Y < H; ++Y)
    for (int X = 0; X < W; ++X)
      Drawn += (I.at(X, Y) - Background).cwiseAbs().maxCoeff() > 0.05;
  bool Ok = Drawn > W * H / 50;
  std::printf("%s frame %d: %d of %d pixels drawn\n", argv[2], F, Drawn, W * H);

  for (int A = 4; A < argc; A += 2) {
    int Node = nodeNamed(M, argv[A]);
    std::vector<double> T = track(M, Node, "translation", F, 3);
    if (Node < 0 || T.empty()) {
      std::printf("FAIL: no moving node '%s' in %s\n", argv[A], argv[1]);
      Ok = false;
      continue;
    }
    Eigen::Vector2d P = View.project(Eigen::Vector3d(T[0], T[1], T[2]), W, H);
    int X = int(P.x()), Y = int(P.y());
    bool Inside = X >= 0 && Y >= 0 && X < W && Y < H;
    bool Seen = Inside && looksLike(argv[A + 1], I.at(X, Y));
    Eigen::Vector3d C = Inside ? I.at(X, Y) : Eigen::Vector3d::Zero();
    std::printf("%s: '%s' at (%.3f, %.3f, %.3f) m -> pixel (%d, %d), colour "
                "(%.2f, %.2f, %.2f): %s %s\n",
                Seen ? "PASS" : "FAIL", argv[A], T[0], T[1], T[2], X, Y, C[0],
                C[1], C[2], argv[A + 1], Seen ? "seen" : "NOT seen");
    Ok &= Seen;
  }
  return Ok ? 0 : 1;
}
