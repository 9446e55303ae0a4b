//===- oce/render/Shape.h - What an object draws: primitives ---*- C++ -*-===//
//
// Thesis §7.2.6: "Various canonical geometrical objects are supported in the
// render subsystem ... An object can ask for a surface resource from the
// rendering system and associate it with its geometry." A Shape is one such
// primitive as drawn in one frame, already in world coordinates (the render
// hierarchy's transforms applied), so every back end (POV-Ray, glTF, the
// viewer) reads the same thing.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_SHAPE_H
#define OCE_RENDER_SHAPE_H

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace oce {

/// How a surface looks: the thesis's surface resource.
struct Surface {
  Eigen::Vector3f Color{0.8f, 0.8f, 0.8f}; ///< linear RGB in [0, 1]
  float Opacity = 1.0f;
  float Shininess = 0.3f; ///< 0: matte, 1: mirror-like highlights

  static Surface rgb(float R, float G, float B) {
    Surface S;
    S.Color = {R, G, B};
    return S;
  }
  bool operator==(const Surface &O) const {
    return Color == O.Color && Opacity == O.Opacity && Shininess == O.Shininess;
  }
};

/// A few surfaces to start from, so samples agree on what red is.
namespace surfaces {
inline Surface red() { return Surface::rgb(0.85f, 0.15f, 0.12f); }
inline Surface green() { return Surface::rgb(0.2f, 0.7f, 0.25f); }
inline Surface blue() { return Surface::rgb(0.15f, 0.35f, 0.85f); }
inline Surface yellow() { return Surface::rgb(0.95f, 0.8f, 0.15f); }
inline Surface grey() { return Surface::rgb(0.6f, 0.6f, 0.6f); }
inline Surface dark() { return Surface::rgb(0.15f, 0.15f, 0.17f); }
inline Surface orange() { return Surface::rgb(0.95f, 0.5f, 0.1f); }
} // namespace surfaces

enum class ShapeKind {
  Sphere,   ///< Pose's origin, radius Size.x()
  Box,      ///< centred on Pose, edge lengths Size
  Cylinder, ///< along Pose's z from -Size.z()/2 to +Size.z()/2, radius Size.x()
  Arrow,    ///< from Points[0] to Points[1], shaft radius Width
  Polyline, ///< through Points (world), drawn as a tube of radius Width
  Mesh      ///< triangles over Points (world)
};

const char *shapeKindName(ShapeKind K);

/// Which shape of which object: stable from frame to frame, so animation
/// back ends can follow one shape through a run.
struct ShapeKey {
  const void *Owner = nullptr;
  int Part = 0;
  bool operator<(const ShapeKey &O) const {
    return Owner != O.Owner ? Owner < O.Owner : Part < O.Part;
  }
  bool operator==(const ShapeKey &O) const {
    return Owner == O.Owner && Part == O.Part;
  }
};

struct Shape {
  ShapeKind Kind = ShapeKind::Sphere;
  ShapeKey Key;
  std::string Label; ///< for people: "ID_Sphere 'ball'"
  Surface Look;
  Eigen::Isometry3d Pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d Size = Eigen::Vector3d::Zero();
  double Width = 0.0;
  std::vector<Eigen::Vector3d> Points;
  std::vector<Eigen::Vector3i> Triangles;

  /// The shape's extent in world coordinates (a bounding box).
  Eigen::AlignedBox3d bounds() const;
};

} // namespace oce

#endif // OCE_RENDER_SHAPE_H
