//===- JsonString.cpp - A string as a JSON string literal -----------------===//
#include "JsonString.h"

#include <cstdio>

namespace oce {

std::string jsonString(const std::string &S) {
  std::string J = "\"";
  for (char C : S) {
    unsigned char U = static_cast<unsigned char>(C);
    if (C == '"' || C == '\\') {
      J += '\\';
      J += C;
    } else if (U < 0x20) {
      char Buffer[8];
      std::snprintf(Buffer, sizeof Buffer, "\\u%04x", U);
      J += Buffer;
    } else {
      J += C;
    }
  }
  return J + "\"";
}

} // namespace oce
