//===- oce/mathspec/UserConstraint.h - A declared constraint -----*- C++
//-*-===//
//
// Layer 3: the base of the classes ocepp writes for `constraint`
// declarations (docs/constraints.md). The declaration
//
//   constraint Rod(ID_Point &a, ID_Point &b, Length L) {
//     deviation: norm(a.world() - b.world()) - L;
//   }
//
// becomes `class Rod : public UserConstraint<Rod, 2>` with a member template
// `deviation(a, b, t)` over PointPosition and ConstraintTime values of any
// scalar type; this base evaluates it on Jets (the Jacobian) and hyper-dual
// numbers (the curvature term), as DeviationConstraint does for a lambda.
// Its rows come from the deviation's type: 1 for a scalar, 3 for a vector.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_MATHSPEC_USERCONSTRAINT_H
#define OCE_MATHSPEC_USERCONSTRAINT_H

#include "oce/mathspec/Constraint.h"
#include "oce/mathspec/DeviationValue.h"

#include <array>
#include <type_traits>
#include <utility>

namespace oce {

namespace detail {
template <typename R> struct DeviationRows {
  static_assert(sizeof(R) == 0,
                "a constraint's deviation is a scalar or a 3-vector computed "
                "from its points' positions and the time");
};
template <typename T> struct DeviationRows<DeviationScalar<T>> {
  static constexpr int value = 1;
};
template <typename T> struct DeviationRows<ConstraintTime<T>> {
  static constexpr int value = 1;
};
template <typename T> struct DeviationRows<DeviationVector<T>> {
  static constexpr int value = 3;
};
template <typename T> struct DeviationRows<PointPosition<T>> {
  static constexpr int value = 3;
};
} // namespace detail

template <typename Derived, int K> class UserConstraint : public ID_Constraint {
public:
  void evaluate(double T, const Eigen::VectorXd &Pos,
                const Eigen::VectorXd &Vel,
                ConstraintTerms &Out) const override {
    auto Deviation = [this](const auto &Z) { return this->values(Z); };
    evaluateDeviation(Deviation, *this, T, Pos, Vel, Out);
  }

protected:
  UserConstraint(std::string Name, std::array<ID_Point *, K> Points)
      : ID_Constraint(std::move(Name),
                      std::vector<ID_Point *>(Points.begin(), Points.end()),
                      rowsOf(std::make_index_sequence<K>{})) {}

private:
  template <typename Z> auto values(const Z &Zv) const {
    using S = typename Z::Scalar;
    auto R = call<S>(Zv, std::make_index_sequence<K>{});
    using R_t = std::decay_t<decltype(R)>;
    VectorX<S> Out(detail::DeviationRows<R_t>::value);
    if constexpr (detail::DeviationRows<R_t>::value == 1)
      Out[0] = R.value();
    else
      Out = R.value();
    return Out;
  }

  template <typename S, typename Z, size_t... I>
  auto call(const Z &Zv, std::index_sequence<I...>) const {
    using Vector = Eigen::Matrix<S, 3, 1>;
    return static_cast<const Derived &>(*this).deviation(
        PointPosition<S>(Vector(Zv.template segment<3>(3 * I)))...,
        ConstraintTime<S>(Zv[3 * K]));
  }

  template <size_t> using PositionOf = PointPosition<double>;
  template <size_t... I> static int rowsOf(std::index_sequence<I...>) {
    using R = decltype(std::declval<const Derived &>().deviation(
        std::declval<PositionOf<I>>()...,
        std::declval<ConstraintTime<double>>()));
    return detail::DeviationRows<std::decay_t<R>>::value;
  }
};

} // namespace oce

#endif // OCE_MATHSPEC_USERCONSTRAINT_H
