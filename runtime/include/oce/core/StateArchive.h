//===- oce/core/StateArchive.h - Saved object state -------------*- C++ -*-===//
//
// A typed, in-memory record of object state. OCE_Object::save writes into it
// and OCE_Object::restore reads it back in the same order; event location
// (thesis §6.6) saves a state, simulates ahead, and restores it. Each value is
// stored with its kind, so a restore that reads something other than what was
// saved fails loudly instead of producing garbage.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_CORE_STATEARCHIVE_H
#define OCE_CORE_STATEARCHIVE_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace oce {

class StateArchive {
public:
  enum class Kind : std::uint8_t { Real, Integer, Bool, Text, RealArray };

  void write(double V);
  void write(std::int64_t V);
  void write(int V) { write(static_cast<std::int64_t>(V)); }
  void write(bool V);
  void write(const std::string &V);
  void write(const char *V) { write(std::string(V)); }
  void write(const double *Data, std::size_t Count);
  void write(const std::vector<double> &V) { write(V.data(), V.size()); }

  double readReal();
  std::int64_t readInteger();
  bool readBool();
  std::string readText();
  /// Reads an array written by write(const double*, size_t); its length must
  /// be \p Count.
  void readReals(double *Data, std::size_t Count);
  std::vector<double> readReals();

  /// Rewinds the read position so that the archive can be restored again.
  void rewind() { ReadPos = RealPos = IntegerPos = TextPos = 0; }
  /// True when every value written has been read.
  bool atEnd() const { return ReadPos == Kinds.size(); }
  /// The number of values written.
  std::size_t size() const { return Kinds.size(); }
  void clear();

  bool operator==(const StateArchive &O) const;
  bool operator!=(const StateArchive &O) const { return !(*this == O); }

private:
  void expect(Kind K, const char *What);

  std::vector<Kind> Kinds;
  std::vector<double> Reals;
  std::vector<std::int64_t> Integers;
  std::vector<std::string> Texts;
  std::size_t ReadPos = 0, RealPos = 0, IntegerPos = 0, TextPos = 0;
};

} // namespace oce

#endif // OCE_CORE_STATEARCHIVE_H
