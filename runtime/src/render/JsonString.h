//===- JsonString.h - A string as a JSON string literal -------------------===//
//
// The render layer's writers (time series as JSON lines, the viewer page)
// put names from users' programs into JSON: quotes, backslashes and control
// characters escaped; other bytes as they are (the names are UTF-8).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_JSONSTRING_H
#define OCE_RENDER_JSONSTRING_H

#include <string>

namespace oce {
std::string jsonString(const std::string &S);
} // namespace oce

#endif // OCE_RENDER_JSONSTRING_H
