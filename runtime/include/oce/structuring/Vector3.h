//===- oce/structuring/Vector3.h - A 3-vector on Eigen ----------*- C++ -*-===//
//
// Layer 5 (thesis §7.2.2, "Data Structuring"): the 3-vector of positions,
// velocities and forces, stored as an Eigen::Vector3d, with the thesis's
// operators: + and -, multiplication and division by a scalar, dot
// product, '^' for the cross product, magnitude and unit vector. The
// stdlib's dimensioned vectors (Force3, Velocity3, ...) derive from it, and
// ocepp checks their dimensions through these operators. Vector3 is the
// thesis's special case of Vector (Vector.h) "for efficiency": fixed size,
// no heap; a Vector converts to and from it (a size other than 3 is an
// oce::Error), and Vector.h adds dual_matrix() and the outer product '|'.
// The rest of the family (Matrix, SparseMatrix, BandMatrix,
// TriangularMatrix) is in Matrix.h and the headers next to it.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_VECTOR3_H
#define OCE_STRUCTURING_VECTOR3_H

#include "oce/core/Error.h"
#include "oce/structuring/ExpressionCheck.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace oce {

class Vector3 {
public:
  Vector3() : V(Eigen::Vector3d::Zero()) {}
  Vector3(double X, double Y, double Z) : V(X, Y, Z) {}
  /// From any Eigen expression of three doubles (no copy of a temporary).
  /// An expression of run-time size (a Vector, a column of a Matrix) must
  /// hold three; anything else is an oce::Error.
  template <typename Derived>
  Vector3(const Eigen::MatrixBase<Derived> &E) : V(checked(E)) {}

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
  template <typename Derived>
  static const Derived &checked(const Eigen::MatrixBase<Derived> &E) {
    if constexpr (Derived::SizeAtCompileTime == Eigen::Dynamic) {
      detail::checkExpression(E, "oce::Vector3");
      if (E.size() != 3 || (E.rows() != 1 && E.cols() != 1))
        throw Error("oce::Vector3: needs a vector of 3 components, not " +
                    std::to_string(E.rows()) + "x" + std::to_string(E.cols()));
    }
    return E.derived();
  }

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
