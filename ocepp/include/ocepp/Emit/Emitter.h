//===- Emitter.h - Stage 4: plain C++ with #line directives -----*- C++ -*-===//
//
// The emitted C++ is the lowered text with #line directives, so that the C++
// compiler that builds it names the .oce file and line in its messages. A
// #line is written first and again after any lowered text that changed the
// number of lines.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_EMIT_EMITTER_H
#define OCEPP_EMIT_EMITTER_H

#include <string>

namespace ocepp {

class SourceFile;
struct LoweredText;

struct EmitOptions {
  bool LineDirectives = true;
};

std::string emitCpp(const SourceFile &Original, const LoweredText &Lowered,
                    const EmitOptions &Opts = {});

/// \p Name as a C string literal body for #line ("a\\b.oce").
std::string escapeForLineDirective(const std::string &Name);

} // namespace ocepp

#endif // OCEPP_EMIT_EMITTER_H
