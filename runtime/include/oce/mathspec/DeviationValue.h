//===- oce/mathspec/DeviationValue.h - Values inside a deviation -*- C++
//-*-===//
//
// Layer 3: what a `constraint` declaration's deviation expression computes
// with (docs/constraints.md). Its points are PointPosition values (world
// positions, dimension L) and its time a ConstraintTime (dimension T), over
// any scalar type: double, or the Jets and hyper-dual numbers the engine
// differentiates with. The arithmetic returns the undimensioned
// DeviationScalar and DeviationVector, and ocepp computes each result's
// dimension from the operands, as for the stdlib's quantities; the free
// functions carry the names ocepp's dimension rules know (norm, dot, cross,
// sqrt, ...).
//
// A quantity (a class with a double `value`, like the stdlib's Length) and
// a constant Vector3 (or Length3) mix with these values as constants.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_MATHSPEC_DEVIATIONVALUE_H
#define OCE_MATHSPEC_DEVIATIONVALUE_H

#include "oce/core/Dimension.h"
#include "oce/structuring/Vector3.h"

#include <Eigen/Core>

#include <cmath>
#include <type_traits>

namespace oce {

namespace detail {
/// A quantity: a class with a double member `value` (the stdlib's Scalar
/// and every quantity derived from it).
template <typename Q, typename = void> struct IsQuantity : std::false_type {};
template <typename Q>
struct IsQuantity<Q,
                  std::enable_if_t<std::is_class_v<Q> &&
                                   std::is_same_v<decltype(Q::value), double>>>
    : std::true_type {};
} // namespace detail

template <typename Q>
constexpr bool isQuantity = detail::IsQuantity<std::decay_t<Q>>::value;

/// One value of a deviation.
template <typename T> class DeviationScalar {
public:
  using Scalar = T;
  DeviationScalar(const T &V) : V(V) {}
  const T &value() const { return V; }

private:
  T V;
};

/// A 3-vector of a deviation.
template <typename T> class DeviationVector {
public:
  using Scalar = T;
  using Vector = Eigen::Matrix<T, 3, 1>;
  explicit DeviationVector(const Vector &V) : V(V) {}
  const Vector &value() const { return V; }
  DeviationScalar<T> x() const { return V[0]; }
  DeviationScalar<T> y() const { return V[1]; }
  DeviationScalar<T> z() const { return V[2]; }
  DeviationScalar<T> operator[](int I) const { return V[I]; }

private:
  Vector V;
};

/// A point's world position (dimension L).
template <typename T> class PointPosition : public DeviationVector<T> {
public:
  using oce_dimension = Dimension<0, 1, 0, 0, 0, 0, 0>;
  using DeviationVector<T>::DeviationVector;
  /// As the thesis's ID_Point says it: `p.world()`.
  const PointPosition &world() const { return *this; }
};

/// The simulation's time (dimension T).
template <typename T> class ConstraintTime : public DeviationScalar<T> {
public:
  using oce_dimension = Dimension<0, 0, 1, 0, 0, 0, 0>;
  using DeviationScalar<T>::DeviationScalar;
};

/// A constraint's time constant (dimension T), from seconds or a quantity.
class TimeConstant {
public:
  using oce_dimension = Dimension<0, 0, 1, 0, 0, 0, 0>;
  TimeConstant(double Seconds) : S(Seconds) {}
  template <typename Q, typename = std::enable_if_t<isQuantity<Q>>>
  TimeConstant(const Q &Time) : S(Time.value) {}
  double seconds() const { return S; }

private:
  double S;
};

namespace detail {
template <typename T, typename Q> T constant(const Q &C) {
  if constexpr (isQuantity<Q>)
    return T(C.value);
  else
    return T(static_cast<double>(C));
}
template <typename Q>
constexpr bool isConstant = isQuantity<Q> || std::is_arithmetic_v<Q>;
template <typename T> Eigen::Matrix<T, 3, 1> constant(const Vector3 &C) {
  return C.eigen().template cast<T>();
}
} // namespace detail

// Scalars with scalars and constants.
#define OCE_DEVIATION_SCALAR_OP(OP)                                            \
  template <typename T>                                                        \
  DeviationScalar<T> operator OP(const DeviationScalar<T> &A,                  \
                                 const DeviationScalar<T> &B) {                \
    return T(A.value() OP B.value());                                          \
  }                                                                            \
  template <typename T, typename Q,                                            \
            typename = std::enable_if_t<detail::isConstant<Q>>>                \
  DeviationScalar<T> operator OP(const DeviationScalar<T> &A, const Q &B) {    \
    return T(A.value() OP detail::constant<T>(B));                             \
  }                                                                            \
  template <typename T, typename Q,                                            \
            typename = std::enable_if_t<detail::isConstant<Q>>>                \
  DeviationScalar<T> operator OP(const Q &A, const DeviationScalar<T> &B) {    \
    return T(detail::constant<T>(A) OP B.value());                             \
  }
OCE_DEVIATION_SCALAR_OP(+)
OCE_DEVIATION_SCALAR_OP(-)
OCE_DEVIATION_SCALAR_OP(*)
OCE_DEVIATION_SCALAR_OP(/)
#undef OCE_DEVIATION_SCALAR_OP

template <typename T>
DeviationScalar<T> operator-(const DeviationScalar<T> &A) {
  return T(-A.value());
}

// Vectors with vectors, constant vectors, scalars and constants.
#define OCE_DEVIATION_VECTOR_SUM(OP)                                           \
  template <typename T>                                                        \
  DeviationVector<T> operator OP(const DeviationVector<T> &A,                  \
                                 const DeviationVector<T> &B) {                \
    return DeviationVector<T>(A.value() OP B.value());                         \
  }                                                                            \
  template <typename T>                                                        \
  DeviationVector<T> operator OP(const DeviationVector<T> &A,                  \
                                 const Vector3 &B) {                           \
    return DeviationVector<T>(A.value() OP detail::constant<T>(B));            \
  }                                                                            \
  template <typename T>                                                        \
  DeviationVector<T> operator OP(const Vector3 &A,                             \
                                 const DeviationVector<T> &B) {                \
    return DeviationVector<T>(detail::constant<T>(A) OP B.value());            \
  }
OCE_DEVIATION_VECTOR_SUM(+)
OCE_DEVIATION_VECTOR_SUM(-)
#undef OCE_DEVIATION_VECTOR_SUM

template <typename T>
DeviationVector<T> operator-(const DeviationVector<T> &A) {
  return DeviationVector<T>(-A.value());
}
template <typename T>
DeviationVector<T> operator*(const DeviationScalar<T> &S,
                             const DeviationVector<T> &V) {
  return DeviationVector<T>(S.value() * V.value());
}
template <typename T>
DeviationVector<T> operator*(const DeviationVector<T> &V,
                             const DeviationScalar<T> &S) {
  return DeviationVector<T>(V.value() * S.value());
}
template <typename T>
DeviationVector<T> operator/(const DeviationVector<T> &V,
                             const DeviationScalar<T> &S) {
  return DeviationVector<T>(V.value() / S.value());
}
template <typename T, typename Q,
          typename = std::enable_if_t<detail::isConstant<Q>>>
DeviationVector<T> operator*(const Q &S, const DeviationVector<T> &V) {
  return DeviationVector<T>(detail::constant<T>(S) * V.value());
}
template <typename T, typename Q,
          typename = std::enable_if_t<detail::isConstant<Q>>>
DeviationVector<T> operator*(const DeviationVector<T> &V, const Q &S) {
  return DeviationVector<T>(V.value() * detail::constant<T>(S));
}
template <typename T, typename Q,
          typename = std::enable_if_t<detail::isConstant<Q>>>
DeviationVector<T> operator/(const DeviationVector<T> &V, const Q &S) {
  return DeviationVector<T>(V.value() / detail::constant<T>(S));
}
/// A scalar of the deviation times a constant direction.
template <typename T>
DeviationVector<T> operator*(const DeviationScalar<T> &S, const Vector3 &V) {
  return DeviationVector<T>(S.value() * detail::constant<T>(V));
}

// The vector functions, by the names ocepp's dimension rules know.
template <typename T>
DeviationScalar<T> dot(const DeviationVector<T> &A,
                       const DeviationVector<T> &B) {
  return T(A.value().dot(B.value()));
}
template <typename T>
DeviationScalar<T> dot(const DeviationVector<T> &A, const Vector3 &B) {
  return T(A.value().dot(detail::constant<T>(B)));
}
template <typename T>
DeviationScalar<T> dot(const Vector3 &A, const DeviationVector<T> &B) {
  return T(detail::constant<T>(A).dot(B.value()));
}
template <typename T>
DeviationVector<T> cross(const DeviationVector<T> &A,
                         const DeviationVector<T> &B) {
  return DeviationVector<T>(A.value().cross(B.value()));
}
template <typename T>
DeviationVector<T> cross(const DeviationVector<T> &A, const Vector3 &B) {
  return DeviationVector<T>(A.value().cross(detail::constant<T>(B)));
}
template <typename T> DeviationScalar<T> norm(const DeviationVector<T> &A) {
  return T(A.value().norm());
}
template <typename T>
DeviationScalar<T> magnitude(const DeviationVector<T> &A) {
  return T(A.value().norm());
}
template <typename T>
DeviationVector<T> unit_vector(const DeviationVector<T> &A) {
  return DeviationVector<T>(A.value() / A.value().norm());
}

// Scalar functions (found for Jets and Eigen's AutoDiffScalar by ADL).
#define OCE_DEVIATION_FUNCTION(NAME)                                           \
  template <typename T> DeviationScalar<T> NAME(const DeviationScalar<T> &A) { \
    using std::NAME;                                                           \
    return T(NAME(A.value()));                                                 \
  }
OCE_DEVIATION_FUNCTION(sqrt)
OCE_DEVIATION_FUNCTION(abs)
OCE_DEVIATION_FUNCTION(exp)
OCE_DEVIATION_FUNCTION(log)
OCE_DEVIATION_FUNCTION(sin)
OCE_DEVIATION_FUNCTION(cos)
OCE_DEVIATION_FUNCTION(tan)
OCE_DEVIATION_FUNCTION(asin)
OCE_DEVIATION_FUNCTION(acos)
OCE_DEVIATION_FUNCTION(atan)
#undef OCE_DEVIATION_FUNCTION

template <typename T>
DeviationScalar<T> atan2(const DeviationScalar<T> &Y,
                         const DeviationScalar<T> &X) {
  using std::atan2;
  return T(atan2(Y.value(), X.value()));
}
/// A power: an integer one by multiplication (any sign of the base), any
/// other as exp(p log a) (a positive base); exact derivatives either way.
template <typename T>
DeviationScalar<T> pow(const DeviationScalar<T> &A, double P) {
  using std::exp;
  using std::log;
  if (P == std::floor(P) && std::fabs(P) <= 64) {
    T R(1.0), B = A.value();
    for (int I = 0, N = static_cast<int>(std::fabs(P)); I < N; ++I)
      R = T(R * B);
    return P < 0 ? T(T(1.0) / R) : R;
  }
  return T(exp(T(P * log(A.value()))));
}

} // namespace oce

#endif // OCE_MATHSPEC_DEVIATIONVALUE_H
