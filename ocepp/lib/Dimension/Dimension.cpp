//===- Dimension.cpp - Physical dimensions as powers of base ones ---------===//

#include "ocepp/Dimension/Dimension.h"

#include <cstdlib>
#include <numeric>

namespace ocepp {

namespace {
// Powers written in a declaration stay small; this bound keeps every
// product and sum of them exact.
constexpr long MaxWrittenPower = 99;

/// \p C as a message shows it: itself if it is printable ASCII.
std::string describeLetter(char C) {
  unsigned char U = static_cast<unsigned char>(C);
  if (U >= 0x80)
    return "non-ASCII character";
  if (U < 0x20 || U == 0x7F) {
    const char *Hex = "0123456789ABCDEF";
    return std::string("control character 0x") + Hex[U >> 4] + Hex[U & 15];
  }
  return std::string(1, C);
}

bool isBlank(char C) { return C == ' ' || C == '\t' || C == '\r' || C == '\n'; }
bool isDigit(char C) { return C >= '0' && C <= '9'; }
} // namespace

Rational::Rational(long N, long D) {
  if (D < 0) {
    N = -N;
    D = -D;
  }
  long G = std::gcd(std::labs(N), D);
  if (G > 1) {
    N /= G;
    D /= G;
  }
  Num = N;
  Den = D == 0 ? 1 : D;
}

Rational Rational::operator+(Rational O) const {
  return Rational(Num * O.Den + O.Num * Den, Den * O.Den);
}

Rational Rational::operator*(Rational O) const {
  return Rational(Num * O.Num, Den * O.Den);
}

Dimension Dimension::fromPowers(const std::array<long, NumBase> &P) {
  Dimension D;
  for (unsigned I = 0; I < NumBase; ++I)
    D.Powers[I] = Rational(P[I]);
  return D;
}

bool Dimension::isDimensionless() const {
  if (OutOfRange)
    return false;
  for (Rational P : Powers)
    if (!P.isZero())
      return false;
  return true;
}

bool Dimension::isIntegral() const {
  for (Rational P : Powers)
    if (!P.isInteger())
      return false;
  return true;
}

namespace {
bool inRange(Rational P) {
  return P.Num >= -Dimension::MaxPowerTerm &&
         P.Num <= Dimension::MaxPowerTerm && P.Den <= Dimension::MaxPowerTerm;
}
} // namespace

Dimension Dimension::outOfRange() {
  Dimension D;
  D.OutOfRange = true;
  return D;
}

// Each operation checks its operands' powers and its results' against
// MaxPowerTerm: with operands in range, the sums and products of Rational
// are exact, and a result out of range says so instead of overflowing.
Dimension Dimension::operator*(const Dimension &O) const {
  if (OutOfRange || O.OutOfRange)
    return outOfRange();
  Dimension D;
  for (unsigned I = 0; I < NumBase; ++I) {
    if (!inRange(Powers[I]) || !inRange(O.Powers[I]))
      return outOfRange();
    D.Powers[I] = Powers[I] + O.Powers[I];
    if (!inRange(D.Powers[I]))
      return outOfRange();
  }
  return D;
}

Dimension Dimension::operator/(const Dimension &O) const {
  if (O.OutOfRange)
    return outOfRange();
  Dimension Inverse;
  for (unsigned I = 0; I < NumBase; ++I) {
    if (!inRange(O.Powers[I]))
      return outOfRange();
    Inverse.Powers[I] = -O.Powers[I];
  }
  return *this * Inverse;
}

Dimension Dimension::pow(Rational P) const {
  if (OutOfRange || !inRange(P))
    return outOfRange();
  Dimension D;
  for (unsigned I = 0; I < NumBase; ++I) {
    if (!inRange(Powers[I]))
      return outOfRange();
    D.Powers[I] = Powers[I] * P;
    if (!inRange(D.Powers[I]))
      return outOfRange();
  }
  return D;
}

std::string Dimension::str() const {
  if (OutOfRange)
    return "out of range";
  std::string S;
  for (unsigned I = 0; I < NumBase; ++I) {
    Rational P = Powers[I];
    if (P.isZero())
      continue;
    S += Letters[I];
    if (P == Rational(1))
      continue;
    S += std::to_string(P.Num);
    if (!P.isInteger())
      S += "/" + std::to_string(P.Den);
  }
  return S.empty() ? "1" : S;
}

std::array<long, Dimension::NumBase> Dimension::integerPowers() const {
  std::array<long, NumBase> P{};
  for (unsigned I = 0; I < NumBase; ++I)
    P[I] = Powers[I].Num;
  return P;
}

int baseDimensionIndex(char C) {
  for (unsigned I = 0; I < Dimension::NumBase; ++I)
    if (Dimension::Letters[I] == C)
      return static_cast<int>(I);
  return -1;
}

DimensionParse parseDimension(llvm::StringRef Text) {
  DimensionParse R;
  auto Fail = [&](size_t At, std::string Why) {
    R.ErrorOffset = static_cast<unsigned>(At);
    R.Error = std::move(Why);
    return R;
  };
  size_t I = 0, E = Text.size();
  auto SkipBlanks = [&] {
    while (I < E && isBlank(Text[I]))
      ++I;
  };
  SkipBlanks();
  if (I == E)
    return Fail(I, "expected a dimension (letters with powers, such as "
                   "MLT-2, or 1 for dimensionless)");
  if (Text[I] == '1') {
    ++I;
    SkipBlanks();
    if (I != E)
      return Fail(I, "'1' (dimensionless) stands alone");
    R.Value = Dimension();
    return R;
  }
  std::array<long, Dimension::NumBase> Powers{};
  std::array<bool, Dimension::NumBase> Seen{};
  while (I < E) {
    char C = Text[I];
    int Base = baseDimensionIndex(C);
    if (Base < 0) {
      if (isDigit(C) || C == '-' || C == '+')
        return Fail(I, "a power must follow a dimension letter");
      std::string Shown = describeLetter(C);
      return Fail(I, "unknown dimension letter '" + Shown +
                         "'; the letters are M (mass), L (length), T "
                         "(time), I (current), K (temperature), N "
                         "(amount), J (luminous intensity)");
    }
    if (Seen[Base])
      return Fail(I, std::string("dimension letter '") + C +
                         "' appears twice; write one power per letter");
    Seen[Base] = true;
    size_t LetterAt = I++;
    long Power = 1;
    if (I < E && (Text[I] == '-' || isDigit(Text[I]))) {
      size_t PowerAt = I;
      bool Negative = Text[I] == '-';
      if (Negative)
        ++I;
      if (I == E || !isDigit(Text[I]))
        return Fail(PowerAt, "expected digits after '-' in a power");
      size_t DigitsAt = I;
      while (I < E && isDigit(Text[I]))
        ++I;
      llvm::StringRef Digits = Text.slice(DigitsAt, I);
      unsigned long long Value = 0;
      if (Digits.size() > 6 || Digits.getAsInteger(10, Value) ||
          Value > static_cast<unsigned long long>(MaxWrittenPower))
        return Fail(PowerAt, "power " + Text.slice(PowerAt, I).str() +
                                 " is out of range (at most " +
                                 std::to_string(MaxWrittenPower) +
                                 " in magnitude)");
      if (Value == 0)
        return Fail(PowerAt, std::string("power 0 of '") + Text[LetterAt] +
                                 "'; leave the letter out");
      Power = Negative ? -static_cast<long>(Value) : static_cast<long>(Value);
    } else if (I < E && Text[I] == '+') {
      return Fail(I, "write a positive power without '+'");
    }
    Powers[Base] = Power;
    SkipBlanks();
  }
  R.Value = Dimension::fromPowers(Powers);
  return R;
}

} // namespace ocepp
