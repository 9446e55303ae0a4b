//===- oce/structuring/Vector3.h - A 3-vector on Eigen ----------*- C++ -*-===//
//
// Layer 5 (thesis §7.2.2, "Data Structuring"): the 3-vector of positions,
// velocities and forces, stored as an Eigen::Vector3d, with the thesis's
// operators: + and -, multiplication and division by a scalar, dot
// product, '^' for the cross product, magnitude and unit vector. The
// stdlib's dimensioned vectors (Force3, Velocity3, ...) derive from it, and
// ocepp checks their dimensions through these operators. The rest of the
// matrix family comes with the numerics issue.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_VECTOR3_H
#define OCE_STRUCTURING_VECTOR3_H

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace oce {

class Vector3 {
public:
  Vector3() : V(Eigen::Vector3d::Zero()) {}
  Vector3(double X, double Y, double Z) : V(X, Y, Z) {}
  /// From any Eigen expression of three doubles (no copy of a temporary).
  template <typename Derived>
  Vector3(const Eigen::MatrixBase<Derived> &E) : V(E) {}

  double x() const { return V.x(); }
  double y() const { return V.y(); }
  double z() const { return V.z(); }
  double operator[](int I) const { return V[I]; }
  double &operator[](int I) { return V[I]; }

  /// The Eigen vector itself, for everything Eigen does.
  const Eigen::Vector3d &eigen() const { return V; }
  Eigen::Vector3d &eigen() { return V; }

  Vector3 &operator+=(const Vector3 &O) {
    V += O.V;
    return *this;
  }
  Vector3 &operator-=(const Vector3 &O) {
    V -= O.V;
    return *this;
  }
  Vector3 &operator*=(double S) {
    V *= S;
    return *this;
  }
  Vector3 &operator/=(double S) {
    V /= S;
    return *this;
  }

  friend Vector3 operator+(const Vector3 &A, const Vector3 &B) {
    return Vector3(A.V + B.V);
  }
  friend Vector3 operator-(const Vector3 &A, const Vector3 &B) {
    return Vector3(A.V - B.V);
  }
  friend Vector3 operator-(const Vector3 &A) { return Vector3(-A.V); }
  friend Vector3 operator*(double S, const Vector3 &A) {
    return Vector3(S * A.V);
  }
  friend Vector3 operator*(const Vector3 &A, double S) {
    return Vector3(A.V * S);
  }
  friend Vector3 operator/(const Vector3 &A, double S) {
    return Vector3(A.V / S);
  }
  /// The cross product (thesis notation).
  friend Vector3 operator^(const Vector3 &A, const Vector3 &B) {
    return Vector3(A.V.cross(B.V));
  }
  friend bool operator==(const Vector3 &A, const Vector3 &B) {
    return A.V == B.V;
  }
  friend bool operator!=(const Vector3 &A, const Vector3 &B) {
    return A.V != B.V;
  }

private:
  Eigen::Vector3d V;
};

inline double dot(const Vector3 &A, const Vector3 &B) {
  return A.eigen().dot(B.eigen());
}
inline Vector3 cross(const Vector3 &A, const Vector3 &B) { return A ^ B; }
inline double magnitude(const Vector3 &A) { return A.eigen().norm(); }
/// A / |A|; the zero vector has no direction and stays zero.
inline Vector3 unit_vector(const Vector3 &A) {
  double N = A.eigen().norm();
  return N == 0.0 ? Vector3() : Vector3(A.eigen() / N);
}

} // namespace oce

#endif // OCE_STRUCTURING_VECTOR3_H
