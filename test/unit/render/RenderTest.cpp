//===- RenderTest.cpp - Canvas, render lists and hierarchies, camera ------===//

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/FlexibleBody.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/render/Camera.h"
#include "oce/render/Recorder.h"
#include "oce/render/RenderList.h"
#include "oce/structuring/Frame.h"
#include "oce/structuring/Path.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace oce;
using Eigen::Vector3d;

// Draws one unit sphere at its origin: the smallest renderable object.
struct Marker : OCE_Object {
  void render(double) override {
    if (Canvas *C = Canvas::current())
      C->sphere({this, 0}, "marker", Vector3d::Zero(), 1.0, surfaces::red());
  }
  void save(StateArchive &) const override {}
  void restore(StateArchive &) override {}
};

// Leaves a transform pushed: a render bug the recorder must name.
struct Unbalanced : OCE_Object {
  void render(double) override {
    Canvas::current()->pushTransform(Eigen::Isometry3d::Identity());
  }
  void save(StateArchive &) const override {}
  void restore(StateArchive &) override {}
};

Eigen::Isometry3d moved(const Vector3d &By) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = By;
  return X;
}

TEST(Render, NothingIsDrawnWithoutACanvas) {
  Marker M;
  ID_Sphere Ball(1.0, 0.5, Vector3(0, 0, 0));
  EXPECT_EQ(Canvas::current(), nullptr);
  M.render(0.0);
  Ball.render(0.0); // no canvas: no effect, no crash
}

TEST(Render, HierarchiesComposeTheirTransforms) {
  Marker M;
  RenderHierarchy Inner(moved({0, 2, 0}));
  Inner.add(M);
  Eigen::Isometry3d Turn = Eigen::Isometry3d::Identity();
  Turn.linear() =
      Eigen::AngleAxisd(std::acos(-1.0) / 2, Vector3d::UnitZ()).matrix();
  Turn.translation() = Vector3d(1, 0, 0);
  RenderHierarchy Outer(Turn);
  Outer.add(Inner).add(M);
  Recorder R(Outer);
  R.record(0.0);
  const auto &Shapes = R.recording().Frames[0].Shapes;
  ASSERT_EQ(Shapes.size(), 2u);
  // Inner: (0, 2, 0) turned a quarter about z is (-2, 0, 0), then + (1, 0, 0).
  EXPECT_LT((Shapes[0].Pose.translation() - Vector3d(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((Shapes[1].Pose.translation() - Vector3d(1, 0, 0)).norm(), 1e-12);
}

TEST(Render, HierarchyFollowsAMovingFrame) {
  Frame Moving(nullptr, [](double T) {
    FrameMotion M;
    M.Origin = Vector3(T, 0, 0);
    return M;
  });
  Marker M;
  RenderHierarchy H(Moving);
  H.add(M);
  Recorder R(H);
  R.record(0.0);
  R.record(2.5);
  EXPECT_NEAR(R.recording().Frames[1].Shapes[0].Pose.translation().x(), 2.5,
              1e-12);
}

TEST(Render, ListsChangeDuringARun) {
  Marker A, B;
  RenderList L;
  L.add(A);
  Recorder R(L);
  R.record(0.0);
  L.add(B);
  R.record(1.0);
  EXPECT_TRUE(L.remove(A));
  EXPECT_FALSE(L.remove(A));
  R.record(2.0);
  const Recording &Run = R.recording();
  EXPECT_EQ(Run.Frames[0].Shapes.size(), 1u);
  EXPECT_EQ(Run.Frames[1].Shapes.size(), 2u);
  ASSERT_EQ(Run.Frames[2].Shapes.size(), 1u);
  EXPECT_EQ(Run.Frames[2].Shapes[0].Key.Owner, &B);
}

TEST(Render, RecorderNamesUnbalancedPushesAndTimeGoingBack) {
  Unbalanced U;
  Recorder R(U);
  try {
    R.record(0.0);
    FAIL() << "no error";
  } catch (const Error &E) {
    EXPECT_NE(std::string(E.what()).find("not popped"), std::string::npos);
  }
  Marker M;
  Recorder Ok(M);
  Ok.record(1.0);
  EXPECT_THROW(Ok.record(0.5), Error);
  Canvas C;
  EXPECT_THROW(C.popTransform(), Error);
}

TEST(Render, CameraFollowsBodiesAndPaths) {
  ID_Sphere Ball(1.0, 0.1, Vector3(1, 2, 3));
  LinPath Rail({Vector3(0, -5, 1), Vector3(10, -5, 1)}, {0.0, 10.0});
  Camera Cam;
  Cam.lookAt(Ball).moveAlong(Rail);
  CameraView V = Cam.viewAt(4.0);
  EXPECT_LT((V.LookAt - Vector3d(1, 2, 3)).norm(), 1e-12);
  EXPECT_LT((V.Position - Vector3d(4, -5, 1)).norm(), 1e-12);
  // Past the path's end the camera waits at the end.
  EXPECT_LT((Cam.viewAt(20.0).Position - Vector3d(10, -5, 1)).norm(), 1e-12);
  Ball.set_cm(Vector3(-1, 0, 0));
  Cam.keepOffset(Vector3d(0, 0, 5));
  EXPECT_LT((Cam.viewAt(0.0).Position - Vector3d(-1, 0, 5)).norm(), 1e-12);
  EXPECT_THROW(Cam.setFieldOfView(0.0), Error);
  EXPECT_THROW(Cam.setUp(Vector3d::Zero()), Error);
  Camera Blind(Vector3d(1, 1, 1), Vector3d(1, 1, 1));
  EXPECT_THROW(Blind.viewAt(0.0), Error);
}

TEST(Render, ProjectionPutsTheLookAtPointInTheMiddle) {
  CameraView V;
  V.Position = Vector3d(0, -10, 0);
  V.LookAt = Vector3d(0, 0, 0);
  Eigen::Vector2d Mid = V.project(V.LookAt, 640, 480);
  EXPECT_NEAR(Mid.x(), 320, 1e-9);
  EXPECT_NEAR(Mid.y(), 240, 1e-9);
  // Looking along +y with z up: +x is to the right, +z is up (smaller row).
  EXPECT_GT(V.project(Vector3d(1, 0, 0), 640, 480).x(), 320);
  EXPECT_LT(V.project(Vector3d(0, 0, 1), 640, 480).y(), 240);
}

TEST(Render, FramingViewHoldsEverything) {
  Marker A, B;
  RenderHierarchy Far(moved({30, -4, 7}));
  Far.add(B);
  RenderList L;
  L.add(A).add(Far);
  Recorder R(L);
  R.record(0.0);
  const Recording &Run = R.recording();
  EXPECT_FALSE(Run.Frames[0].CameraGiven);
  const Eigen::AlignedBox3d Box = Run.bounds();
  for (int C = 0; C < 8; ++C) {
    Eigen::Vector2d P = Run.Frames[0].View.project(
        Box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(C)), 640, 480);
    EXPECT_GE(P.x(), 0);
    EXPECT_LE(P.x(), 640);
    EXPECT_GE(P.y(), 0);
    EXPECT_LE(P.y(), 480);
  }
}

TEST(Render, BodiesDrawTheirShapesWhereTheyAre) {
  ID_Sphere Ball(1.0, 0.25, Vector3(1, 0, 0));
  ID_Box Brick(2.0, Vector3(0.5, 0.1, 0.2), Vector3(0, 1, 0),
               Rotation::fromAxisAngle(Vector3(0, 0, 1), 0.3));
  ID_Cylinder Rod(1.0, 0.05, Vector3(0, 0, 0), Vector3(0, 0, 2));
  ID_Point Tip(Vector3(0, 0, 1), Rod);
  Point_force Push(Tip, Vector3(10, 0, 0));
  Rod.add_force(Push);
  RenderList L;
  L.add(Ball).add(Brick).add(Rod);
  Recorder R(L);
  R.canvas().setForceScale(0.01);
  R.record(0.0);
  const auto &S = R.recording().Frames[0].Shapes;
  ASSERT_EQ(S.size(), 4u);
  EXPECT_EQ(S[0].Kind, ShapeKind::Sphere);
  EXPECT_DOUBLE_EQ(S[0].Size.x(), 0.25);
  EXPECT_EQ(S[1].Kind, ShapeKind::Box);
  EXPECT_LT((S[1].Pose.linear() -
             Rotation::fromAxisAngle(Vector3(0, 0, 1), 0.3).matrix())
                .norm(),
            1e-12);
  EXPECT_LT((S[1].Size - Vector3d(0.5, 0.1, 0.2)).norm(), 1e-12);
  EXPECT_EQ(S[2].Kind, ShapeKind::Cylinder);
  EXPECT_NEAR(S[2].Size.z(), 2.0, 1e-12);
  EXPECT_LT((S[2].Pose.translation() - Vector3d(0, 0, 1)).norm(), 1e-12);
  // The force's arrow: from the point, 10 N x 0.01 m/N long.
  EXPECT_EQ(S[3].Kind, ShapeKind::Arrow);
  EXPECT_LT((S[3].Points[0] - Vector3d(0, 0, 2)).norm(), 1e-12);
  EXPECT_LT((S[3].Points[1] - Vector3d(0.1, 0, 2)).norm(), 1e-12);
}

TEST(Render, LatticeSurfaceIsClosedAndFacesOut) {
  ID_FBody Cube(1.0, Vector3(0, 0, 0), Vector3(1, 2, 3), 3, 4, 5);
  Recorder R(Cube);
  R.record(0.0);
  const Shape &M = R.recording().Frames[0].Shapes.at(0);
  ASSERT_EQ(M.Kind, ShapeKind::Mesh);
  // Two triangles per outer cell: 2 (2*3 + 2*4 + 3*4) cells.
  EXPECT_EQ(M.Triangles.size(), 2u * 2 * (2 * 3 + 2 * 4 + 3 * 4));
  // The divergence theorem: outward triangles enclose the box's volume.
  double Volume = 0;
  for (const Eigen::Vector3i &T : M.Triangles)
    Volume += M.Points[T[0]].dot(M.Points[T[1]].cross(M.Points[T[2]])) / 6;
  EXPECT_NEAR(Volume, 6.0, 1e-9);
}

TEST(Render, EngineDrawsBodiesNailsAndPaths) {
  ID_Sphere Ball(1.0, 0.1, Vector3(0, 0, 0));
  ID_Point Centre(Vector3(0, 0, 0), Ball);
  ID_Nail Nail(Vector3(0, 0, 1));
  ID_Sphere Other(1.0, 0.1, Vector3(2, 0, 0));
  ID_Point OtherCentre(Vector3(0, 0, 0), Other);
  LinPath Line({Vector3(2, 0, 0), Vector3(3, 0, 0)}, {0.0, 1.0});
  InverseDynamics System;
  System.add_body(Ball);
  System.add_body(Other);
  System.PointToNail(Nail, Centre);
  System.PointToPath(OtherCentre, Line);
  Recorder R(System);
  R.record(0.0);
  const auto &S = R.recording().Frames[0].Shapes;
  ASSERT_EQ(S.size(), 5u); // 2 balls, the nail and its line, the path
  EXPECT_LT((S[2].Pose.translation() - Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_EQ(S[4].Kind, ShapeKind::Polyline);
  EXPECT_LT((S[4].Points.back() - Vector3d(3, 0, 0)).norm(), 1e-12);
}

TEST(Render, FramesDrawTheirAxes) {
  Frame F(nullptr, Vector3(1, 0, 0),
          Rotation::fromAxisAngle(Vector3(0, 0, 1), std::acos(-1.0) / 2));
  F.setAxisLength(2.0);
  Recorder R(F);
  R.record(0.0);
  const auto &S = R.recording().Frames[0].Shapes;
  ASSERT_EQ(S.size(), 3u);
  // The frame's x axis points along the world's y.
  EXPECT_LT((S[0].Points[1] - Vector3d(1, 2, 0)).norm(), 1e-12);
}

} // namespace
