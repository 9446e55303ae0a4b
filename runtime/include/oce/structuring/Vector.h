//===- oce/structuring/Vector.h - A vector of any size on Eigen -*- C++ -*-===//
//
// Layer 5 (thesis §7.2.2, "Vectors"): `Vector v(n)` with the thesis's
// operations
//
//   v3 = v1 + v2;  v3 = v1 - v2;  v3 = d1 * v1;   // Eigen's, lazy
//   d1 = dot(v1, v2);             // or v1.dot(v2): the thesis's "v1 . v2"
//   v3 = v1 ^ v2;                 // cross product (three components)
//   Matrix m1 = v1 | v2;          // outer product v1 v2^T, lazy
//   Matrix m1 = v1.dual_matrix(); // b* with b* a == b ^ a (appendix A.3)
//   v3 = v1.unit_vector();  d1 = v1.magnitude();
//
// A Vector *is* an Eigen::VectorXd, derived the way Eigen documents
// ("inheriting from Matrix"): it is built from and assigned any Eigen
// expression, so `v3 = v1 + 2 * v2` is one loop into v3 with no temporary,
// and every Eigen algorithm takes it. What it adds: `Vector v(n)` is n zeros
// (Eigen's VectorXd(n) is uninitialized); storing an expression checks its
// operand sizes (ExpressionCheck.h), so a mismatch is an oce::Error and not
// a read past the end in a release build; at() is bounds-checked; and
// the thesis's names. The cross product and the dual need three components
// (else an oce::Error with the sizes) and give fixed-size Eigen results
// (Eigen::Vector3d, Eigen::Matrix3d): no heap. Vector3 is the fixed-size
// special case; the two convert into each other.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_VECTOR_H
#define OCE_STRUCTURING_VECTOR_H

#include "oce/core/Error.h"
#include "oce/structuring/ExpressionCheck.h"
#include "oce/structuring/Vector3.h"

#include <Eigen/Core>

#include <initializer_list>
#include <string>
#include <utility>

namespace oce {

namespace detail {
[[noreturn]] void notAVector(const char *Who, Eigen::Index Rows,
                             Eigen::Index Cols);
[[noreturn]] void sizeMismatch(const char *Who, Eigen::Index Size1,
                               Eigen::Index Size2);
[[noreturn]] void notThreeComponents(const char *Who, Eigen::Index Rows,
                                     Eigen::Index Cols);
[[noreturn]] void indexOutside(const char *Who, Eigen::Index Index,
                               Eigen::Index Size);
Eigen::Index checkedSize(const char *Who, Eigen::Index Size);

template <typename Derived>
void checkVector(const Eigen::EigenBase<Derived> &E, const char *Who) {
  if (E.cols() != 1 && E.rows() != 1)
    notAVector(Who, E.rows(), E.cols());
}

template <typename Derived>
void checkThree(const Eigen::MatrixBase<Derived> &E, const char *Who) {
  if (E.size() != 3 || (E.cols() != 1 && E.rows() != 1))
    notThreeComponents(Who, E.rows(), E.cols());
}
} // namespace detail

class Vector : public Eigen::VectorXd {
public:
  using Base = Eigen::VectorXd;

  Vector() = default;
  /// n zeros: the thesis's `Vector v(n)`.
  explicit Vector(Eigen::Index N)
      : Base(Base::Zero(detail::checkedSize("oce::Vector", N))) {}
  /// The components in order: Vector{1, 2, 3}. (Like std::vector,
  /// Vector{3} is the one-component vector (3); Vector(3) is three zeros.)
  Vector(std::initializer_list<double> Values);
  /// A Vector3 as a general vector (three components).
  Vector(const Vector3 &V) : Base(V.eigen()) {}
  /// From any Eigen expression with one column (or one row), evaluated once
  /// into the new vector; its operand sizes are checked first.
  template <typename Derived>
  Vector(const Eigen::EigenBase<Derived> &E) : Base(checked(E)) {}
  /// Takes over an Eigen vector's storage (no copy).
  Vector(Base &&V) : Base(std::move(V)) {}

  Vector(const Vector &) = default;
  Vector(Vector &&) = default;
  Vector &operator=(const Vector &) = default;
  Vector &operator=(Vector &&) = default;

  /// Evaluates E into this vector (resizing it to E's size), after checking
  /// its operand sizes. Aliasing follows Eigen (use noalias() for products
  /// that do not alias).
  template <typename Derived>
  Vector &operator=(const Eigen::EigenBase<Derived> &E) {
    Base::operator=(checked(E));
    return *this;
  }
  template <typename Derived>
  Vector &operator+=(const Eigen::MatrixBase<Derived> &E) {
    sameSize(checked(E), "oce::Vector +=");
    Base::operator+=(E.derived());
    return *this;
  }
  template <typename Derived>
  Vector &operator-=(const Eigen::MatrixBase<Derived> &E) {
    sameSize(checked(E), "oce::Vector -=");
    Base::operator-=(E.derived());
    return *this;
  }

  /// Component I, bounds-checked (operator() and [] are Eigen's, unchecked).
  double at(Eigen::Index I) const {
    if (I < 0 || I >= size())
      detail::indexOutside("oce::Vector::at", I, size());
    return coeff(I);
  }
  double &at(Eigen::Index I) {
    if (I < 0 || I >= size())
      detail::indexOutside("oce::Vector::at", I, size());
    return coeffRef(I);
  }

  /// The dot product; a size mismatch is an oce::Error.
  template <typename Derived>
  double dot(const Eigen::MatrixBase<Derived> &O) const {
    detail::checkExpression(O, "oce::Vector::dot");
    detail::checkVector(O, "oce::Vector::dot");
    if (O.size() != size())
      detail::sizeMismatch("oce::Vector::dot", size(), O.size());
    return Base::dot(O.derived().reshaped());
  }
  double magnitude() const { return norm(); }
  /// v / |v|; the zero vector has no direction and stays zero (as for
  /// Vector3).
  Vector unit_vector() const {
    double N = norm();
    return N == 0.0 ? Vector(*this) : Vector(*this / N);
  }
  /// The dual b* (thesis appendix A.3): the skew-symmetric matrix with
  /// b* a == b ^ a. Needs three components.
  Eigen::Matrix3d dual_matrix() const;

private:
  template <typename Derived>
  static const Derived &checked(const Eigen::EigenBase<Derived> &E) {
    detail::checkExpression(E, "oce::Vector");
    detail::checkVector(E, "oce::Vector");
    return E.derived();
  }
  template <typename Derived>
  void sameSize(const Derived &E, const char *Who) const {
    if (E.size() != size())
      detail::sizeMismatch(Who, size(), E.size());
  }
};

/// The dot product of two vectors of the same size (oce::Error otherwise).
template <typename A, typename B>
double dot(const Eigen::MatrixBase<A> &X, const Eigen::MatrixBase<B> &Y) {
  detail::checkExpression(X, "oce::dot");
  detail::checkExpression(Y, "oce::dot");
  detail::checkVector(X, "oce::dot");
  detail::checkVector(Y, "oce::dot");
  if (X.size() != Y.size())
    detail::sizeMismatch("oce::dot", X.size(), Y.size());
  return X.derived().reshaped().dot(Y.derived().reshaped());
}

/// The cross product of two three-component vectors of any Eigen type
/// (a Vector, a column of a Matrix, ...); other sizes are an oce::Error.
template <typename A, typename B>
Eigen::Vector3d cross(const Eigen::MatrixBase<A> &X,
                      const Eigen::MatrixBase<B> &Y) {
  detail::checkExpression(X, "oce::cross (^)");
  detail::checkExpression(Y, "oce::cross (^)");
  detail::checkThree(X, "oce::cross (^)");
  detail::checkThree(Y, "oce::cross (^)");
  double X0 = X.coeff(0), X1 = X.coeff(1), X2 = X.coeff(2);
  double Y0 = Y.coeff(0), Y1 = Y.coeff(1), Y2 = Y.coeff(2);
  return Eigen::Vector3d(X1 * Y2 - X2 * Y1, X2 * Y0 - X0 * Y2,
                         X0 * Y1 - X1 * Y0);
}

/// The thesis's `v1 ^ v2`.
template <typename A, typename B>
Eigen::Vector3d operator^(const Eigen::MatrixBase<A> &X,
                          const Eigen::MatrixBase<B> &Y) {
  return cross(X, Y);
}

/// The outer product X Y^T of two column vectors, as Eigen's lazy product
/// expression: stored into a Matrix it is one pass over the result with no
/// temporary. Like any Eigen expression it refers to X and Y: evaluate it
/// before they go away.
template <typename A, typename B>
auto outer(const Eigen::MatrixBase<A> &X, const Eigen::MatrixBase<B> &Y) {
  if (X.cols() != 1 || Y.cols() != 1)
    detail::shapeMismatch("oce::outer (|)",
                          "an outer product needs two column vectors, not",
                          X.rows(), X.cols(), Y.rows(), Y.cols());
  return X.derived() * Y.derived().transpose();
}

/// The thesis's `v1 | v2`.
template <typename A, typename B>
auto operator|(const Eigen::MatrixBase<A> &X, const Eigen::MatrixBase<B> &Y) {
  return outer(X, Y);
}
/// The outer product of two Vector3: a fixed-size 3x3 expression.
inline auto operator|(const Vector3 &X, const Vector3 &Y) {
  return X.eigen() * Y.eigen().transpose();
}
inline auto outer(const Vector3 &X, const Vector3 &Y) { return X | Y; }

template <typename Derived>
double magnitude(const Eigen::MatrixBase<Derived> &X) {
  return X.norm();
}

/// X / |X| (a new vector, like Eigen's normalized()); zero stays zero.
template <typename Derived>
typename Derived::PlainObject unit_vector(const Eigen::MatrixBase<Derived> &X) {
  double N = X.norm();
  if (N == 0.0)
    return X.derived();
  return X.derived() / N;
}

/// The dual b* of a three-component vector (thesis appendix A.3):
///
///   [  0   -b3   b2 ]
///   [  b3   0   -b1 ]     b* a == b ^ a,  b*^T == -b*,  b* b == 0.
///   [ -b2   b1   0  ]
template <typename Derived>
Eigen::Matrix3d dual_matrix(const Eigen::MatrixBase<Derived> &B) {
  detail::checkExpression(B, "oce::dual_matrix");
  detail::checkThree(B, "oce::dual_matrix");
  double B0 = B.coeff(0), B1 = B.coeff(1), B2 = B.coeff(2);
  Eigen::Matrix3d D;
  D << 0.0, -B2, B1, B2, 0.0, -B0, -B1, B0, 0.0;
  return D;
}
inline Eigen::Matrix3d dual_matrix(const Vector3 &B) {
  return dual_matrix(B.eigen());
}

inline Eigen::Matrix3d Vector::dual_matrix() const {
  return oce::dual_matrix(*this);
}

} // namespace oce

#endif // OCE_STRUCTURING_VECTOR_H
