//===- PovRayTest.cpp - Frames traced by POV-Ray, checked by projection ---===//
//
// A scene written for POV-Ray and traced by it: the objects must appear
// where the camera model (CameraView::project) says, with their colours, so
// the handedness and the field of view of the POV-Ray camera are right.
//
//===----------------------------------------------------------------------===//

#include "oce/render/PovRay.h"
#include "PpmImage.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/render/Camera.h"
#include "oce/render/RenderList.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using namespace oce;
using Eigen::Vector3d;
using oce::testing::PpmImage;

// Traces \p Pov to a PPM of W x H and reads it back.
PpmImage trace(const std::string &Pov, int W, int H) {
  std::string Ppm = Pov + ".ppm";
  std::string Command = std::string(OCE_POVRAY) + " +I" + Pov + " +O" + Ppm +
                        " +FP +W" + std::to_string(W) + " +H" +
                        std::to_string(H) + " -D +A0.1 -GA +WT1 2>/dev/null";
  EXPECT_EQ(std::system(Command.c_str()), 0) << Command;
  return PpmImage::read(Ppm);
}

TEST(PovRay, ObjectsAppearWhereTheCameraSeesThem) {
  std::filesystem::path Dir =
      std::filesystem::temp_directory_path() / "oce-povray-test";
  std::filesystem::create_directories(Dir);
  ID_Sphere Ball(1.0, 0.3, Vector3(1.0, 0.0, 0.5));
  Ball.setSurface(surfaces::red());
  ID_Box Brick(1.0, Vector3(0.5, 0.5, 0.5), Vector3(-1.0, 0.5, 0.3));
  Brick.setSurface(surfaces::blue());
  RenderList All;
  All.add(Ball).add(Brick);
  Camera Cam(Vector3d(0.5, -6, 2.5), Vector3d(0, 0, 0.4), 35);
  Recorder R(All, &Cam);
  R.record(0.0);
  Ball.set_cm(Vector3(0.2, 0.0, 1.2));
  R.record(1.0);
  PovOptions O;
  O.Width = 160;
  O.Height = 120;
  std::vector<std::string> Files =
      writePovFrames(Dir.string(), "scene", R.recording(), O);
  ASSERT_EQ(Files.size(), 2u);
  for (int F = 0; F < 2; ++F) {
    PpmImage I = trace(Files[F], O.Width, O.Height);
    ASSERT_FALSE(I.empty()) << Files[F];
    const RecordedFrame &Frame = R.recording().Frames[F];
    Eigen::Vector2d P =
        Frame.View.project(Frame.Shapes[0].Pose.translation(), 160, 120);
    EXPECT_TRUE(I.reddish(int(P.x()), int(P.y())))
        << "frame " << F << ": no ball at pixel " << P.transpose();
    Eigen::Vector2d Q =
        Frame.View.project(Frame.Shapes[1].Pose.translation(), 160, 120);
    Eigen::Vector3d C = I.at(int(Q.x()), int(Q.y()));
    EXPECT_GT(C[2], 1.5 * C[0])
        << "frame " << F << ": no box at " << Q.transpose();
    // A corner is background or floor, not the ball.
    EXPECT_FALSE(I.reddish(2, 2));
    // The ball covers about the area the camera model predicts.
    int Red = 0;
    for (int Y = 0; Y < I.Height; ++Y)
      for (int X = 0; X < I.Width; ++X)
        Red += I.reddish(X, Y);
    double Distance =
        (Frame.View.Position - Frame.Shapes[0].Pose.translation()).norm();
    double PixelsPerMetre = 120 / (2 * std::tan(35 * M_PI / 360) * Distance);
    double Expected = M_PI * std::pow(0.3 * PixelsPerMetre, 2);
    EXPECT_NEAR(Red, Expected, 0.35 * Expected) << "frame " << F;
  }
  std::filesystem::remove_all(Dir);
}

TEST(PovRay, WritesOneSceneFilePerFrameAndNamesBadDirectories) {
  ID_Sphere Ball(1.0, 0.3, Vector3(0, 0, 0));
  Recorder R(Ball);
  R.record(0.0);
  std::ostringstream Out;
  writePovFrame(Out, R.recording().Frames[0], R.recording());
  EXPECT_NE(Out.str().find("#version 3.7;"), std::string::npos);
  EXPECT_NE(Out.str().find("sphere {"), std::string::npos);
  try {
    writePovFrames("/nonexistent-dir", "x", R.recording());
    FAIL() << "no error";
  } catch (const Error &E) {
    EXPECT_NE(std::string(E.what()).find("/nonexistent-dir/x_0000.pov"),
              std::string::npos);
  }
}

} // namespace
