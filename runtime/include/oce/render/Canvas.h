//===- oce/render/Canvas.h - Where render(t) draws --------------*- C++ -*-===//
//
// Thesis §7.2.6: every object's render(t) draws with the render subsystem's
// primitives, inside a push/pop hierarchy of transforms [Foley and van Dam
// 82]. OCE_Object::render(double t) keeps the thesis's signature, so it draws
// on the *current* canvas: whoever records a frame (a Recorder) makes its
// canvas current for the call. With no canvas current, drawing does nothing:
// a simulation that calls render(t) every frame costs nothing when nobody
// records it.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_CANVAS_H
#define OCE_RENDER_CANVAS_H

#include "oce/render/Shape.h"

#include <vector>

namespace oce {

/// Where the picture is seen from (thesis: "the point at which the camera is
/// looking, the position of the camera and the field of view").
struct CameraView {
  Eigen::Vector3d Position{4.0, -6.0, 3.0};
  Eigen::Vector3d LookAt{0.0, 0.0, 0.0};
  Eigen::Vector3d Up{0.0, 0.0, 1.0};
  double FieldOfView = 40.0; ///< vertical, in degrees

  /// World to camera: x right, y up, looking down -z (OpenGL's convention).
  Eigen::Isometry3d viewMatrix() const;
  /// Where \p P appears in a Width x Height image: pixel column and row from
  /// the top left (what the back ends' pictures must agree with).
  Eigen::Vector2d project(const Eigen::Vector3d &P, int Width,
                          int Height) const;
};

class Canvas {
public:
  Canvas();

  /// The canvas render(t) draws on now, or nullptr.
  static Canvas *current();

  // The push/pop hierarchy: shapes drawn between push and its pop are
  // placed by the product of the pushed transforms.
  void pushTransform(const Eigen::Isometry3d &T);
  void popTransform();
  const Eigen::Isometry3d &transform() const { return Stack.back(); }
  int depth() const { return static_cast<int>(Stack.size()) - 1; }

  // Primitives, in the coordinates of the current transform. \p Key (the
  // drawing object and a part number) names the shape from frame to frame;
  // \p Label names it for people.
  void sphere(ShapeKey Key, const std::string &Label,
              const Eigen::Vector3d &Centre, double Radius, const Surface &S);
  void box(ShapeKey Key, const std::string &Label,
           const Eigen::Isometry3d &Pose, const Eigen::Vector3d &Size,
           const Surface &S);
  void cylinder(ShapeKey Key, const std::string &Label,
                const Eigen::Vector3d &End1, const Eigen::Vector3d &End2,
                double Radius, const Surface &S);
  /// A plank (a box) whose top face's centre line runs from \p From to
  /// \p To, facing \p Normal: \p Thickness below it, \p Depth across.
  /// Inclines, table tops, floors.
  void slab(ShapeKey Key, const std::string &Label, const Eigen::Vector3d &From,
            const Eigen::Vector3d &To, const Eigen::Vector3d &Normal,
            double Thickness, double Depth, const Surface &S);
  void arrow(ShapeKey Key, const std::string &Label,
             const Eigen::Vector3d &From, const Eigen::Vector3d &To,
             double Radius, const Surface &S);
  void polyline(ShapeKey Key, const std::string &Label,
                std::vector<Eigen::Vector3d> Points, double Radius,
                const Surface &S);
  void mesh(ShapeKey Key, const std::string &Label,
            std::vector<Eigen::Vector3d> Vertices,
            std::vector<Eigen::Vector3i> Triangles, const Surface &S);

  /// The camera's view for this frame (the last one set wins).
  void setCamera(const CameraView &View) {
    Camera = View;
    CameraSet = true;
  }
  bool hasCamera() const { return CameraSet; }
  const CameraView &camera() const { return Camera; }

  /// How long a force's arrow is: metres per newton.
  double forceScale() const { return ForceScale; }
  void setForceScale(double MetresPerNewton) { ForceScale = MetresPerNewton; }

  const std::vector<Shape> &shapes() const { return Shapes; }
  /// Hands over what was drawn and starts an empty frame.
  std::vector<Shape> takeShapes();

private:
  friend class CanvasScope;
  Shape &add(ShapeKind K, ShapeKey Key, const std::string &Label,
             const Surface &S);

  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>>
      Stack;
  std::vector<Shape> Shapes;
  CameraView Camera;
  bool CameraSet = false;
  double ForceScale = 0.05;
};

/// Makes a canvas current for its lifetime (and restores the one before):
/// one frame's drawing.
class CanvasScope {
public:
  explicit CanvasScope(Canvas &C);
  ~CanvasScope();
  CanvasScope(const CanvasScope &) = delete;
  CanvasScope &operator=(const CanvasScope &) = delete;

private:
  Canvas *Previous;
};

/// Balances a pushTransform on the current canvas (if any) by scope.
class TransformScope {
public:
  explicit TransformScope(const Eigen::Isometry3d &T);
  ~TransformScope();
  TransformScope(const TransformScope &) = delete;
  TransformScope &operator=(const TransformScope &) = delete;

private:
  Canvas *C;
};

} // namespace oce

#endif // OCE_RENDER_CANVAS_H
