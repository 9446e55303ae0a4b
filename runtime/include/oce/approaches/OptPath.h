//===- oce/approaches/OptPath.h - A path optimised around obstacles -*- C++
//-*-===//
//
// Layer 2, constrained optimisation (thesis §5.1.2, figs. 5.3 and 8.4): the
// shortest path from A to B that keeps clear of obstacles and, optionally,
// bends no more sharply than a curvature bound, found from a starting path
// (a curve from a file, CedPath, in the thesis's §8.2 program):
//
//   CedPath path1("initpath.ced");
//   OptPath path2(path1, obstacle1, obstacle2, obstacle3);
//   system.PointToPath(p, path2);   // the next subsystem moves along it
//
// The path is N points between A and B (the starting path's ends, kept).
// It minimises the sum of its squared segment lengths, whose minimum over N
// segments is the shortest path with the points evenly spaced (Cauchy-
// Schwarz: sum s_i^2 >= (sum s_i)^2 / N, equal for equal s_i), a smooth
// objective. The obstacles are kept clear at every point and every segment's
// midpoint; the curvature bound holds at every point (the curvature of the
// circle through it and its neighbours). NLopt's SLSQP solves it through
// oce::minimize, with derivatives by AD; a failure is an OptimizationError,
// never a path. The result is the C2 cubic through the points, reached at
// evenly spaced times over the starting path's time span.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_APPROACHES_OPTPATH_H
#define OCE_APPROACHES_OPTPATH_H

#include "oce/generic/Optimize.h"
#include "oce/structuring/Path.h"

#include <Eigen/Core>

#include <type_traits>
#include <vector>

namespace oce {

/// Something a path keeps clear of: a sphere, or an infinite cylinder
/// around an axis (a post, or a circle in a plane problem).
class Obstacle {
public:
  /// A sphere.
  Obstacle(const Vector3 &Centre, double Radius);
  static Obstacle sphere(const Vector3 &Centre, double Radius) {
    return Obstacle(Centre, Radius);
  }
  static Obstacle cylinder(const Vector3 &Point, const Vector3 &Axis,
                           double Radius);

  const Vector3 &centre() const { return Centre; }
  double radius() const { return Radius; }
  bool isCylinder() const { return Cylinder; }
  /// Distance from the surface (negative inside).
  double distance(const Vector3 &X) const;

  /// |x - c|^2 - (r + margin)^2 with c the centre or the nearest point of
  /// the axis: >= 0 when x is clear (any scalar type, for AD).
  template <typename T>
  T clearance(const Eigen::Matrix<T, 3, 1> &X, double Margin) const {
    Eigen::Matrix<T, 3, 1> D = X - Centre.eigen().template cast<T>();
    if (Cylinder)
      D -= Axis.eigen().template cast<T>() *
           D.dot(Axis.eigen().template cast<T>());
    const double R = Radius + Margin;
    return D.squaredNorm() - T(R * R);
  }

private:
  Vector3 Centre, Axis;
  double Radius;
  bool Cylinder = false;
};

struct OptPathOptions {
  int Points = 40;                 ///< between the two ends
  double MaxCurvature = kInfinity; ///< [1/length]; kInfinity: none
  double Clearance = 0.0;          ///< kept beyond each obstacle's surface
  OptimizationOptions Solver;
};

class OptPath : public GenericPath {
public:
  OptPath(const GenericPath &Initial, std::vector<Obstacle> Obstacles,
          const OptPathOptions &Options = {});
  /// The thesis's form: OptPath path2(path1, obstacle1, obstacle2, ...).
  template <typename... More,
            typename = std::enable_if_t<
                (std::is_convertible_v<const More &, Obstacle> && ...)>>
  OptPath(const GenericPath &Initial, const Obstacle &First,
          const More &...Rest)
      : OptPath(Initial, std::vector<Obstacle>{First, Rest...}) {}
  OptPath(const OptPath &Other);
  ~OptPath() override;

  Vector3 position(double T) const override;
  Vector3 derivative(double T, int K) const override;
  std::unique_ptr<GenericPath> clone() const override {
    return std::make_unique<OptPath>(*this);
  }
  std::string typeName() const override { return "OptPath"; }

  /// The optimised points, ends included.
  const std::vector<Vector3> &points() const { return Points; }
  /// The length of the polygon through them.
  double polygonLength() const;
  /// The largest curvature of the circle through a point and its
  /// neighbours.
  double largestCurvature() const;
  /// The smallest distance of a point or a segment's midpoint from an
  /// obstacle's surface.
  double smallestClearance() const;
  const std::vector<Obstacle> &obstacles() const { return Obstacles; }
  const OptimizationResult &result() const { return Result; }

private:
  std::vector<Obstacle> Obstacles;
  std::vector<Vector3> Points;
  OptimizationResult Result;
  std::unique_ptr<BezPath> Curve;
};

} // namespace oce

#endif // OCE_APPROACHES_OPTPATH_H
