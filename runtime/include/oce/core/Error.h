//===- oce/core/Error.h - Errors the runtime reports ------------*- C++ -*-===//
//
// Every failure the runtime detects is thrown as an oce::Error (or a class
// derived from it) whose message says what went wrong and where.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_CORE_ERROR_H
#define OCE_CORE_ERROR_H

#include <stdexcept>
#include <string>

namespace oce {

/// The base of every exception the OCE runtime throws.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string &What) : std::runtime_error(What) {}
};

/// A save/restore mismatch: restoring from an archive that does not hold
/// what the object expects at that position.
class StateError : public Error {
public:
  using Error::Error;
};

/// A linear system (or an inverse) that has no answer in double precision:
/// singular, or so ill-conditioned that the answer would be noise. Thrown
/// by layer 4's solve_linear_system and by layer 5's inverses, so it lives
/// below both.
class SingularSystemError : public Error {
public:
  SingularSystemError(const std::string &What, double Condition)
      : Error(What), Condition(Condition) {}
  /// An estimate of the 1-norm condition number (infinite if exactly
  /// singular, NaN where the method gives none).
  double conditionEstimate() const { return Condition; }

private:
  double Condition;
};

} // namespace oce

#endif // OCE_CORE_ERROR_H
