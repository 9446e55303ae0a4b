//===- oce/structuring/AutoDiff.h - Derivatives of user functions -*- C++
//-*-===//
//
// Layer 5 (thesis §7.2.2, "Symbolic Manipulation and Data Structuring"): the
// layer that generates what a numerical method needs but the user should not
// have to write, first of all derivatives. A user gives a function once,
// written for any scalar type:
//
//   auto F = [](const auto &X) {           // X: Eigen vector of some T
//     using T = typename std::decay_t<decltype(X)>::Scalar;
//     Eigen::Matrix<T, Eigen::Dynamic, 1> R(2);
//     R << 10.0 * (X[1] - X[0] * X[0]), 1.0 - X[0];
//     return R;
//   };
//   oce::jacobian(F, X, Value, J);          // exact, by forward-mode AD
//
// and every layer above (optimisation, roots, generalized frames, the
// inverse-dynamics engine) gets exact Jacobians and gradients from it. The
// dual numbers are Ceres's `ceres::Jet`; the input is seeded in chunks of
// kJetStride columns, as Ceres's own DynamicAutoDiffCostFunction does, so any
// size works with fixed-size Jets and no allocation per operation.
//
// Second derivatives along a curve (the acceleration terms of generalized
// frames, the curvature terms of constraints) come from curveDerivatives(),
// one evaluation on hyper-dual numbers (Eigen's AutoDiffScalar nested);
// so do mixed second derivatives u^T H w (secondDerivative()) and Hessians
// (hessian()), for the mass matrices of Lagrangian physics.
//
// A function written only for double (a std::function, a lambda taking
// Eigen::VectorXd) cannot be differentiated that way; differentiate() then
// falls back to central differences with Eigen's NumericalDiff and says so
// in its result.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_AUTODIFF_H
#define OCE_STRUCTURING_AUTODIFF_H

#include "oce/core/Error.h"

#include <ceres/jet.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>

namespace oce {

/// Columns of a Jacobian computed per evaluation of the function.
constexpr int kJetStride = 8;
using Jet = ceres::Jet<double, kJetStride>;
template <typename T> using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;

namespace detail {

/// A scalar function's result as a 1-vector, a vector function's as itself.
template <typename T, typename R> VectorX<T> asVector(R &&Result) {
  if constexpr (std::is_convertible_v<std::decay_t<R>, T>) {
    VectorX<T> V(1);
    V[0] = std::forward<R>(Result);
    return V;
  } else {
    return VectorX<T>(std::forward<R>(Result));
  }
}

} // namespace detail

namespace detail {

/// A result of Jets: a Jet, or an Eigen object whose scalar is Jet.
template <typename R, typename = void> struct CarriesJets {
  static constexpr bool value = std::is_same_v<std::decay_t<R>, Jet>;
};
template <typename R>
struct CarriesJets<R, std::void_t<typename std::decay_t<R>::Scalar>> {
  // (Jet itself names its Scalar double.)
  static constexpr bool value =
      std::is_same_v<std::decay_t<R>, Jet> ||
      std::is_same_v<typename std::decay_t<R>::Scalar, Jet>;
};

template <typename F, typename = void>
struct IsAutoDifferentiable : std::false_type {};
template <typename F>
struct IsAutoDifferentiable<
    F, std::enable_if_t<std::is_invocable_v<const F &, const VectorX<Jet> &>>> {
  static constexpr bool value =
      CarriesJets<std::invoke_result_t<const F &, const VectorX<Jet> &>>::value;
};

} // namespace detail

/// True when F can be called with a vector of Jets and returns Jets (and so
/// can be differentiated exactly). A function of Eigen::VectorXd is callable
/// with Jets through Eigen's converting constructor but returns doubles: not
/// differentiable. A generic lambda whose body only works for double is a
/// hard error here, as in any template: write it for any scalar type.
template <typename F>
constexpr bool isAutoDifferentiable = detail::IsAutoDifferentiable<F>::value;

/// F's value at X and its Jacobian (m x n), by forward-mode AD. F takes an
/// Eigen vector of a scalar type T and returns an Eigen vector of T, or a T
/// (then the Jacobian is the 1 x n gradient row).
template <typename F>
void jacobian(const F &Function, const Eigen::VectorXd &X,
              Eigen::VectorXd &Value, Eigen::MatrixXd &J) {
  static_assert(isAutoDifferentiable<F>,
                "oce::jacobian needs a function written for any scalar type "
                "(e.g. a generic lambda taking 'const auto &'); use "
                "oce::differentiate for a function of doubles only");
  const Eigen::Index N = X.size();
  VectorX<Jet> XJ(N);
  for (Eigen::Index I = 0; I < N; ++I)
    XJ[I] = Jet(X[I]);
  // n == 0 still evaluates once, for the value.
  for (Eigen::Index Start = 0; Start < std::max<Eigen::Index>(N, 1);
       Start += kJetStride) {
    const Eigen::Index Width = std::min<Eigen::Index>(kJetStride, N - Start);
    for (Eigen::Index C = 0; C < Width; ++C)
      XJ[Start + C].v[C] = 1.0;
    VectorX<Jet> R = detail::asVector<Jet>(Function(std::as_const(XJ)));
    if (Start == 0) {
      Value.resize(R.size());
      J.resize(R.size(), N);
      for (Eigen::Index I = 0; I < R.size(); ++I)
        Value[I] = R[I].a;
    } else if (R.size() != Value.size()) {
      throw Error("oce::jacobian: the function returned " +
                  std::to_string(R.size()) + " values, earlier " +
                  std::to_string(Value.size()));
    }
    for (Eigen::Index I = 0; I < R.size(); ++I)
      J.row(I).segment(Start, Width) = R[I].v.head(Width).transpose();
    for (Eigen::Index C = 0; C < Width; ++C)
      XJ[Start + C].v[C] = 0.0;
  }
}

/// The gradient of a scalar function F at X (by AD); returns F(X).
template <typename F>
double gradient(const F &Function, const Eigen::VectorXd &X,
                Eigen::VectorXd &Grad) {
  Eigen::VectorXd Value;
  Eigen::MatrixXd J;
  jacobian(Function, X, Value, J);
  if (Value.size() != 1)
    throw Error("oce::gradient: the function returned " +
                std::to_string(Value.size()) + " values, not one");
  Grad = J.row(0).transpose();
  return Value[0];
}

/// How a derivative was obtained.
enum class Differentiation {
  Automatic,        ///< exact, forward-mode AD
  FiniteDifference, ///< central differences (function of doubles only)
};

namespace detail {

/// Eigen's NumericalDiff wants a functor with these typedefs.
template <typename F> struct NumericalDiffAdaptor {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum {
    InputsAtCompileTime = Eigen::Dynamic,
    ValuesAtCompileTime = Eigen::Dynamic
  };
  const F *Function = nullptr;
  Eigen::Index N = 0, M = 0;
  NumericalDiffAdaptor() = default;
  NumericalDiffAdaptor(const F *Function, Eigen::Index N, Eigen::Index M)
      : Function(Function), N(N), M(M) {}
  Eigen::Index inputs() const { return N; }
  Eigen::Index values() const { return M; }
  int operator()(const Eigen::VectorXd &X, Eigen::VectorXd &Out) const {
    Out = asVector<double>((*Function)(X));
    return 0;
  }
};

} // namespace detail

/// F's value and Jacobian at X: exact when F is written for any scalar type,
/// otherwise by central differences (Eigen's NumericalDiff).
template <typename F>
Differentiation differentiate(const F &Function, const Eigen::VectorXd &X,
                              Eigen::VectorXd &Value, Eigen::MatrixXd &J) {
  if constexpr (isAutoDifferentiable<F>) {
    jacobian(Function, X, Value, J);
    return Differentiation::Automatic;
  } else {
    Value = detail::asVector<double>(Function(X));
    using Adaptor = detail::NumericalDiffAdaptor<F>;
    Eigen::NumericalDiff<Adaptor, Eigen::Central> Diff(
        Adaptor(&Function, X.size(), Value.size()));
    J.resize(Value.size(), X.size());
    Diff.df(X, J);
    return Differentiation::FiniteDifference;
  }
}

/// A hyper-dual number: value, two first-order parts and their product's
/// part, as a dual number whose parts are dual numbers.
using HyperDual = Eigen::AutoDiffScalar<
    Eigen::Matrix<Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>, 1, 1>>;

/// F's value and its first two derivatives along the curve
/// q(s) = Q + s V + s^2 / 2 A at s = 0: Value = F(Q), First = J V and
/// Second = J A + V^T (d^2F/dq^2) V, exactly (one evaluation of F on
/// hyper-dual numbers). F is written for any scalar type.
template <typename F>
void curveDerivatives(const F &Function, const Eigen::VectorXd &Q,
                      const Eigen::VectorXd &V, const Eigen::VectorXd &A,
                      Eigen::VectorXd &Value, Eigen::VectorXd &First,
                      Eigen::VectorXd &Second) {
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  using D1 = Eigen::Matrix<double, 1, 1>;
  if (V.size() != Q.size() || A.size() != Q.size())
    throw Error("oce::curveDerivatives: q, its velocity and its acceleration "
                "must have the same size (" +
                std::to_string(Q.size()) + ", " + std::to_string(V.size()) +
                ", " + std::to_string(A.size()) + ")");
  VectorX<HyperDual> X(Q.size());
  for (Eigen::Index I = 0; I < Q.size(); ++I) {
    // q + e1 v + e2 (v + e1 a): the e1 e2 part of F is F' a + F'' v v.
    Eigen::Matrix<Inner, 1, 1> Outer;
    Outer(0) = Inner(V[I], D1(A[I]));
    X[I] = HyperDual(Inner(Q[I], D1(V[I])), Outer);
  }
  VectorX<HyperDual> R =
      detail::asVector<HyperDual>(Function(std::as_const(X)));
  Value.resize(R.size());
  First.resize(R.size());
  Second.resize(R.size());
  for (Eigen::Index I = 0; I < R.size(); ++I) {
    Value[I] = R[I].value().value();
    First[I] = R[I].value().derivatives()[0];
    Second[I] = R[I].derivatives()[0].derivatives()[0];
  }
}

/// u^T (d^2F/dx^2) w for a scalar F at X, exactly: one evaluation on
/// hyper-dual numbers seeded x + e1 u + e2 w (the e1 e2 part of F). F is
/// written for any scalar type.
template <typename F>
double secondDerivative(const F &Function, const Eigen::VectorXd &X,
                        const Eigen::VectorXd &U, const Eigen::VectorXd &W) {
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  using D1 = Eigen::Matrix<double, 1, 1>;
  if (U.size() != X.size() || W.size() != X.size())
    throw Error("oce::secondDerivative: x and the two directions must have "
                "the same size (" +
                std::to_string(X.size()) + ", " + std::to_string(U.size()) +
                ", " + std::to_string(W.size()) + ")");
  VectorX<HyperDual> Z(X.size());
  for (Eigen::Index I = 0; I < X.size(); ++I) {
    Eigen::Matrix<Inner, 1, 1> Outer;
    Outer(0) = Inner(W[I], D1(0.0));
    Z[I] = HyperDual(Inner(X[I], D1(U[I])), Outer);
  }
  VectorX<HyperDual> R =
      detail::asVector<HyperDual>(Function(std::as_const(Z)));
  if (R.size() != 1)
    throw Error("oce::secondDerivative: the function returned " +
                std::to_string(R.size()) + " values, not one");
  return R[0].derivatives()[0].derivatives()[0];
}

/// The Hessian of a scalar F at X (n x n, symmetric), exactly: n (n + 1) / 2
/// hyper-dual evaluations, one per entry on and above the diagonal.
template <typename F>
void hessian(const F &Function, const Eigen::VectorXd &X, Eigen::MatrixXd &H) {
  const Eigen::Index N = X.size();
  H.resize(N, N);
  for (Eigen::Index I = 0; I < N; ++I)
    for (Eigen::Index J = I; J < N; ++J) {
      H(I, J) = secondDerivative(Function, X, Eigen::VectorXd::Unit(N, I),
                                 Eigen::VectorXd::Unit(N, J));
      H(J, I) = H(I, J);
    }
}

} // namespace oce

#endif // OCE_STRUCTURING_AUTODIFF_H
