//===- oce/approaches/ConstraintStatements.h - constraints { } --*- C++ -*-===//
//
// Layer 2: what ocepp lowers a `constraints (system) { ... }` block to
// (docs/constraints.md). Each statement is refined by its operands' types
// into the thesis's built-in constraint:
//
//   p == nail    (ID_Point, ID_Nail, either order)  -> PointToNail
//   p1 == p2     (two ID_Points)                    -> PointToPoint
//   p on path    (ID_Point, a GenericPath)          -> PointToPath
//   Rod(p1, p2, L)  (a declared constraint)         -> owned by the system
//
// and `... within tau` gives that constraint its own time constant. The
// engine keeps pointers to the points, nails and paths: they must be named
// objects that outlive the system, never temporaries; the checks below say
// so at compile time.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_APPROACHES_CONSTRAINTSTATEMENTS_H
#define OCE_APPROACHES_CONSTRAINTSTATEMENTS_H

#include "oce/approaches/InverseDynamics.h"
#include "oce/mathspec/DeviationValue.h"
#include "oce/mathspec/UserConstraint.h"

#include <memory>
#include <type_traits>
#include <utility>

namespace oce {

namespace detail {
template <typename> constexpr bool AlwaysFalse = false;
template <typename X, typename Base>
constexpr bool Is = std::is_base_of_v<Base, std::decay_t<X>>;
} // namespace detail

/// The system a block's statements go to.
inline InverseDynamics &constraint_system(InverseDynamics &S) { return S; }

/// `a == b`: a point held at a nail, or two points joined.
template <typename A, typename B>
ID_Constraint &constrain_equal(InverseDynamics &S, A &&First, B &&Second) {
  constexpr bool PointA = detail::Is<A, ID_Point>,
                 PointB = detail::Is<B, ID_Point>;
  constexpr bool NailA = detail::Is<A, ID_Nail>, NailB = detail::Is<B, ID_Nail>;
  constexpr bool Fits = (PointA && (PointB || NailB)) || (NailA && PointB);
  constexpr bool Named =
      std::is_lvalue_reference_v<A> && std::is_lvalue_reference_v<B>;
  static_assert(Fits, "'a == b' in a constraints block holds a point "
                      "(ID_Point) at a nail (ID_Nail), or joins two points");
  static_assert(!Fits || Named,
                "'a == b' in a constraints block needs named points and "
                "nails: the system keeps them, so a temporary would dangle");
  // Past a failed assertion, nothing more to say.
  if constexpr (!Fits || !Named)
    throw Error("constrain_equal: operands that do not fit");
  else if constexpr (PointA && NailB)
    return S.PointToNail(Second, First);
  else if constexpr (NailA && PointB)
    return S.PointToNail(First, Second);
  else
    return S.PointToPoint(First, Second);
}

/// `p on path`: a point that follows a path in time.
template <typename P, typename Path>
ID_Constraint &constrain_on(InverseDynamics &S, P &&Point, Path &&Along) {
  constexpr bool Fits =
      detail::Is<P, ID_Point> && detail::Is<Path, GenericPath>;
  constexpr bool Named =
      std::is_lvalue_reference_v<P> && std::is_lvalue_reference_v<Path>;
  static_assert(Fits, "'p on path' in a constraints block puts a point "
                      "(ID_Point) on a path (a GenericPath: BezPath, LinPath, "
                      "...)");
  static_assert(!Fits || Named,
                "'p on path' in a constraints block needs a named point and "
                "path: the system keeps them, so a temporary would dangle");
  if constexpr (!Fits || !Named)
    throw Error("constrain_on: operands that do not fit");
  else
    return S.PointToPath(Point, Along);
}

/// `Name(args...)`: a declared constraint, made and owned by the system.
template <typename C, typename... Args>
ID_Constraint &constrain_with(InverseDynamics &S, Args &&...A) {
  constexpr bool Fits = std::is_base_of_v<ID_Constraint, C>;
  static_assert(Fits, "a statement 'Name(...)' in a constraints block makes "
                      "a constraint: declare Name with 'constraint Name(...) "
                      "{ deviation: ...; }' or derive it from "
                      "oce::ID_Constraint");
  if constexpr (!Fits)
    throw Error("constrain_with: not a constraint");
  else
    return S.add_constraint(std::make_unique<C>(std::forward<Args>(A)...));
}

/// `... within tau`.
inline void constrain_within(ID_Constraint &C, TimeConstant Tau) {
  C.setTau(Tau.seconds());
}

} // namespace oce

#endif // OCE_APPROACHES_CONSTRAINTSTATEMENTS_H
