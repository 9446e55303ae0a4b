//===- Shape.cpp - Primitives' extents ------------------------------------===//
#include "oce/render/Shape.h"

namespace oce {

const char *shapeKindName(ShapeKind K) {
  switch (K) {
  case ShapeKind::Sphere:
    return "sphere";
  case ShapeKind::Box:
    return "box";
  case ShapeKind::Cylinder:
    return "cylinder";
  case ShapeKind::Arrow:
    return "arrow";
  case ShapeKind::Polyline:
    return "polyline";
  case ShapeKind::Mesh:
    return "mesh";
  }
  return "shape";
}

Eigen::AlignedBox3d Shape::bounds() const {
  Eigen::AlignedBox3d B;
  const Eigen::Vector3d O = Pose.translation();
  const Eigen::Matrix3d R = Pose.linear();
  switch (Kind) {
  case ShapeKind::Sphere:
    B.extend(O - Eigen::Vector3d::Constant(Size.x()));
    B.extend(O + Eigen::Vector3d::Constant(Size.x()));
    break;
  case ShapeKind::Box:
  case ShapeKind::Cylinder: {
    // The box's corners (a cylinder's bounding box's corners) turned into
    // the world: a box that holds the shape.
    Eigen::Vector3d Half =
        Kind == ShapeKind::Box
            ? Eigen::Vector3d(Size / 2)
            : Eigen::Vector3d(Size.x(), Size.x(), Size.z() / 2);
    for (int C = 0; C < 8; ++C) {
      Eigen::Vector3d Corner((C & 1) ? Half.x() : -Half.x(),
                             (C & 2) ? Half.y() : -Half.y(),
                             (C & 4) ? Half.z() : -Half.z());
      B.extend(O + R * Corner);
    }
    break;
  }
  case ShapeKind::Arrow:
  case ShapeKind::Polyline:
  case ShapeKind::Mesh:
    for (const Eigen::Vector3d &P : Points) {
      B.extend(P - Eigen::Vector3d::Constant(Width));
      B.extend(P + Eigen::Vector3d::Constant(Width));
    }
    break;
  }
  return B;
}

} // namespace oce
