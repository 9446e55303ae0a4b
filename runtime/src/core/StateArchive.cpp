//===- StateArchive.cpp - Saved object state ------------------------------===//

#include "oce/core/StateArchive.h"
#include "oce/core/Error.h"

namespace oce {

namespace {
const char *kindName(StateArchive::Kind K) {
  switch (K) {
  case StateArchive::Kind::Real:
    return "a real";
  case StateArchive::Kind::Integer:
    return "an integer";
  case StateArchive::Kind::Bool:
    return "a bool";
  case StateArchive::Kind::Text:
    return "a text";
  case StateArchive::Kind::RealArray:
    return "an array of reals";
  }
  return "an unknown value";
}
} // namespace

void StateArchive::write(double V) {
  Kinds.push_back(Kind::Real);
  Reals.push_back(V);
}

void StateArchive::write(std::int64_t V) {
  Kinds.push_back(Kind::Integer);
  Integers.push_back(V);
}

void StateArchive::write(bool V) {
  Kinds.push_back(Kind::Bool);
  Integers.push_back(V ? 1 : 0);
}

void StateArchive::write(const std::string &V) {
  Kinds.push_back(Kind::Text);
  Texts.push_back(V);
}

void StateArchive::write(const double *Data, std::size_t Count) {
  Kinds.push_back(Kind::RealArray);
  Integers.push_back(static_cast<std::int64_t>(Count));
  Reals.insert(Reals.end(), Data, Data + Count);
}

void StateArchive::expect(Kind K, const char *What) {
  if (ReadPos >= Kinds.size())
    throw StateError("state archive: reading " + std::string(What) +
                     " at position " + std::to_string(ReadPos) +
                     " past the end (" + std::to_string(Kinds.size()) +
                     " values were saved)");
  if (Kinds[ReadPos] != K)
    throw StateError("state archive: reading " + std::string(What) +
                     " at position " + std::to_string(ReadPos) + " but " +
                     kindName(Kinds[ReadPos]) + " was saved there");
  ++ReadPos;
}

double StateArchive::readReal() {
  expect(Kind::Real, kindName(Kind::Real));
  return Reals[RealPos++];
}

std::int64_t StateArchive::readInteger() {
  expect(Kind::Integer, kindName(Kind::Integer));
  return Integers[IntegerPos++];
}

bool StateArchive::readBool() {
  expect(Kind::Bool, kindName(Kind::Bool));
  return Integers[IntegerPos++] != 0;
}

std::string StateArchive::readText() {
  expect(Kind::Text, kindName(Kind::Text));
  return Texts[TextPos++];
}

void StateArchive::readReals(double *Data, std::size_t Count) {
  std::size_t Saved = ReadPos;
  expect(Kind::RealArray, kindName(Kind::RealArray));
  auto Length = static_cast<std::size_t>(Integers[IntegerPos]);
  if (Length != Count) {
    ReadPos = Saved;
    throw StateError("state archive: reading an array of " +
                     std::to_string(Count) + " reals at position " +
                     std::to_string(Saved) + " but " + std::to_string(Length) +
                     " were saved there");
  }
  ++IntegerPos;
  for (std::size_t I = 0; I < Count; ++I)
    Data[I] = Reals[RealPos + I];
  RealPos += Count;
}

std::vector<double> StateArchive::readReals() {
  if (ReadPos < Kinds.size() && Kinds[ReadPos] == Kind::RealArray) {
    std::vector<double> V(static_cast<std::size_t>(Integers[IntegerPos]));
    readReals(V.data(), V.size());
    return V;
  }
  expect(Kind::RealArray, kindName(Kind::RealArray)); // throws
  return {};
}

void StateArchive::clear() { *this = StateArchive(); }

bool StateArchive::operator==(const StateArchive &O) const {
  return Kinds == O.Kinds && Reals == O.Reals && Integers == O.Integers &&
         Texts == O.Texts;
}

} // namespace oce
