//===- Dimension.h - Physical dimensions as powers of base ones -*- C++ -*-===//
//
// A dimension is a product of powers of the seven SI base dimensions (thesis
// §7.2.5, extended from M, L, T):
//
//   M mass, L length, T time, I electric current, K temperature,
//   N amount of substance, J luminous intensity.
//
// Powers are exact rationals, so sqrt(Area) is Length and sqrt(Length) is
// L1/2 until it is squared again. Their numerators and denominators stay
// within MaxPowerTerm: a product, quotient or power whose result would not
// (pow(pow(l, 999999), 999999), sqrt nested 31 deep) is out of range, a
// state of its own that the dimension check reports, instead of overflowing.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_DIMENSION_DIMENSION_H
#define OCEPP_DIMENSION_DIMENSION_H

#include "llvm/ADT/StringRef.h"

#include <array>
#include <optional>
#include <string>

namespace ocepp {

/// An exact rational power, always in lowest terms with a positive
/// denominator.
struct Rational {
  long Num = 0;
  long Den = 1;

  Rational() = default;
  Rational(long N, long D = 1);
  bool isZero() const { return Num == 0; }
  bool isInteger() const { return Den == 1; }
  Rational operator+(Rational O) const;
  Rational operator-() const { return Rational(-Num, Den); }
  Rational operator*(Rational O) const;
  bool operator==(Rational O) const { return Num == O.Num && Den == O.Den; }
  bool operator!=(Rational O) const { return !(*this == O); }
};

class Dimension {
public:
  static constexpr unsigned NumBase = 7;
  /// The largest numerator and denominator of a power (2^30, so that every
  /// sum and product of two of them is exact in a long).
  static constexpr long MaxPowerTerm = 1L << 30;
  /// "MLTIKNJ": the letter of each base dimension, in order.
  static constexpr const char *Letters = "MLTIKNJ";

  Dimension() = default;
  /// From integer powers in the order of Letters.
  static Dimension fromPowers(const std::array<long, NumBase> &Powers);

  Rational power(unsigned Base) const { return Powers[Base]; }
  void setPower(unsigned Base, Rational P) { Powers[Base] = P; }
  bool isDimensionless() const;
  bool isIntegral() const; ///< every power an integer
  /// A result with a power beyond MaxPowerTerm (its powers are then zero);
  /// anything computed from it is out of range too.
  bool isOutOfRange() const { return OutOfRange; }

  Dimension operator*(const Dimension &O) const;
  Dimension operator/(const Dimension &O) const;
  Dimension pow(Rational P) const;
  bool operator==(const Dimension &O) const {
    return Powers == O.Powers && OutOfRange == O.OutOfRange;
  }
  bool operator!=(const Dimension &O) const { return !(*this == O); }

  /// The declaration's notation: "MLT-2", "L1/2", "1" when dimensionless
  /// ("out of range" when out of range).
  std::string str() const;
  /// Integer powers (only when isIntegral()).
  std::array<long, NumBase> integerPowers() const;

private:
  static Dimension outOfRange();
  std::array<Rational, NumBase> Powers{};
  bool OutOfRange = false;
};

/// The index of base dimension letter \p C in Dimension::Letters, or -1.
int baseDimensionIndex(char C);

/// The result of parsing the text of a declaration after "dimension:".
struct DimensionParse {
  std::optional<Dimension> Value;
  unsigned ErrorOffset = 0; ///< offset in the text of the offending character
  std::string Error;        ///< why it is malformed
};

/// Parses "MLT-2", "M L2 T-2", "M-1L-3T2", "1" (the text between ':' and
/// ';', surrounding blanks allowed).
DimensionParse parseDimension(llvm::StringRef Text);

} // namespace ocepp

#endif // OCEPP_DIMENSION_DIMENSION_H
