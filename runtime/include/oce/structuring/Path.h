//===- oce/structuring/Path.h - Paths and their Frenet frames ---*- C++ -*-===//
//
// Layer 5 (thesis §7.2.3 "Paths", appendix C.2): a path r(t) on [t0, t1]
// gives its position and derivatives, and from them the Frenet-Serret
// apparatus (tangent, normal, binormal, curvature) and its length. A path of
// any kind has the same interface:
//
//   LinPath lpath(points, times);     // piecewise linear
//   BezPath bpath(points, times);     // piecewise cubic through the points
//   auto s = bpath.ReParmArcLength(); // the same curve by arc length
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_PATH_H
#define OCE_STRUCTURING_PATH_H

#include "oce/core/Object.h"
#include "oce/structuring/Vector3.h"

#include <memory>
#include <vector>

namespace oce {

class ArcLengthPath;

class GenericPath : public OCE_Object {
public:
  GenericPath(double T0, double T1);

  double startTime() const { return T0; }
  double endTime() const { return T1; }

  virtual Vector3 position(double T) const = 0;
  /// The k-th derivative d^k r / dt^k, k = 1, 2 or 3.
  virtual Vector3 derivative(double T, int K) const = 0;
  virtual std::unique_ptr<GenericPath> clone() const = 0;

  /// The unit tangent r' / |r'|.
  Vector3 tangent(double T) const;
  /// The principal normal: the unit vector towards the centre of curvature
  /// (zero where the path is straight).
  Vector3 normal(double T) const;
  /// tangent x normal (zero where the path is straight).
  Vector3 binormal(double T) const;
  /// |r' x r''| / |r'|^3.
  double curvature(double T) const;
  /// The length from t0 to T (by integrating |r'|; exact for LinPath).
  virtual double length(double T) const;
  double length() const { return length(T1); }

  /// The same curve parametrized by its arc length s in [0, length()].
  ArcLengthPath ReParmArcLength() const;

  /// Draws the whole path as a thin tube (render/Canvas.h).
  void render(double T) override;
  /// The path as \p N + 1 points evenly spaced in its parameter.
  std::vector<Vector3> sample(int N) const;

  void save(StateArchive &) const override {} // a path has no state
  void restore(StateArchive &) override {}

protected:
  void checkTime(double T) const;
  /// The integral of |r'| over [A, B] (A <= B inside the path): for paths
  /// whose length() adds up smooth pieces.
  double integratedLength(double A, double B) const;
  double T0, T1;
};

/// Straight segments between points reached at the given times.
class LinPath : public GenericPath {
public:
  LinPath(std::vector<Vector3> Points, std::vector<double> Times);
  /// Points at times 0, 1, 2, ...
  explicit LinPath(std::vector<Vector3> Points);
  Vector3 position(double T) const override;
  Vector3 derivative(double T, int K) const override;
  double length(double T) const override;
  using GenericPath::length;
  std::unique_ptr<GenericPath> clone() const override {
    return std::make_unique<LinPath>(*this);
  }
  std::string typeName() const override { return "LinPath"; }

private:
  size_t segment(double T) const;
  std::vector<Vector3> Points;
  std::vector<double> Times;
};

/// A C2 piecewise cubic through the points at the given times (an
/// interpolating cubic B-spline, Eigen's SplineFitting), the thesis's
/// BezPath. With fewer than four points the degree drops to fit them.
class BezPath : public GenericPath {
public:
  BezPath(std::vector<Vector3> Points, std::vector<double> Times);
  explicit BezPath(std::vector<Vector3> Points);
  ~BezPath() override;
  BezPath(const BezPath &);
  Vector3 position(double T) const override;
  Vector3 derivative(double T, int K) const override;
  std::unique_ptr<GenericPath> clone() const override {
    return std::make_unique<BezPath>(*this);
  }
  std::string typeName() const override { return "BezPath"; }

private:
  struct Spline;
  std::unique_ptr<Spline> S;
};

/// A path by arc length: position(s) is the base path's point at distance
/// s along it, and |d position / ds| = 1.
class ArcLengthPath : public GenericPath {
public:
  explicit ArcLengthPath(const GenericPath &Base);
  Vector3 position(double S) const override;
  Vector3 derivative(double S, int K) const override;
  double length(double S) const override;
  using GenericPath::length;
  std::unique_ptr<GenericPath> clone() const override {
    return std::make_unique<ArcLengthPath>(*this);
  }
  std::string typeName() const override { return "ArcLengthPath"; }
  /// The base path's parameter at arc length S.
  double baseTime(double S) const;

private:
  std::shared_ptr<const GenericPath> Base;
  std::vector<double> TableT, TableS; ///< s(t) at knots
};

} // namespace oce

#endif // OCE_STRUCTURING_PATH_H
