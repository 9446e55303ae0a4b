//===- oce/core/Dimension.h - A class's physical dimension ------*- C++ -*-===//
//
// ocepp lowers a class's 'dimension: MLT-2;' declaration (thesis §7.2.5) to
// a public member alias
//
//   using oce_dimension = ::oce::Dimension<1, 1, -2, 0, 0, 0, 0>;
//
// with the powers of M (mass), L (length), T (time), I (current),
// K (temperature), N (amount) and J (luminous intensity). It costs nothing at
// run time; this header lets templates read it.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_CORE_DIMENSION_H
#define OCE_CORE_DIMENSION_H

#include <type_traits>

namespace oce {

template <int M, int L, int T, int I, int K, int N, int J> struct Dimension {
  static constexpr int mass = M, length = L, time = T, current = I,
                       temperature = K, amount = N, luminosity = J;
  static constexpr bool dimensionless =
      M == 0 && L == 0 && T == 0 && I == 0 && K == 0 && N == 0 && J == 0;
};

/// True for classes that declare (or inherit) a dimension.
template <typename T, typename = void>
struct has_dimension : std::false_type {};
template <typename T>
struct has_dimension<T, std::void_t<typename T::oce_dimension>>
    : std::true_type {};
template <typename T>
inline constexpr bool has_dimension_v = has_dimension<T>::value;

/// The declared dimension of T (T must have one).
template <typename T> using dimension_of = typename T::oce_dimension;

/// True when A and B have the same dimension.
template <typename A, typename B>
inline constexpr bool same_dimension_v =
    std::is_same_v<dimension_of<A>, dimension_of<B>>;

} // namespace oce

#endif // OCE_CORE_DIMENSION_H
