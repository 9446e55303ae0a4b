//===- LocationMapper.h - Clang locations to .oce locations -----*- C++ -*-===//
//
// Clang parses the lowered text under the .oce's name. A location in it is
// mapped through the pre-pass's source map to the original line and column,
// and shown with the original line; locations in headers are used as Clang
// presumes them. Macro locations are reported at the file location Clang
// would point at (the expansion site, or the spelled macro argument).
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_FRONTEND_LOCATIONMAPPER_H
#define OCEPP_FRONTEND_LOCATIONMAPPER_H

#include "ocepp/Basic/Diagnostics.h"

#include "clang/Basic/SourceLocation.h"

namespace clang {
class SourceManager;
}

namespace ocepp {

class SourceFile;
class SourceMap;

class LocationMapper {
public:
  LocationMapper(const SourceFile &Original, const SourceMap &Map)
      : Original(Original), Map(Map) {}

  /// Sets D.Loc, D.SourceLine and D.IncludeStack for \p Loc.
  void fill(Diagnostic &D, clang::SourceLocation Loc,
            const clang::SourceManager &SM) const;
  /// The .oce location of \p Loc, or the header location Clang presumes.
  Location locate(clang::SourceLocation Loc,
                  const clang::SourceManager &SM) const;

private:
  bool isMainFile(clang::FileID FID, const clang::SourceManager &SM) const;
  const SourceFile &Original;
  const SourceMap &Map;
};

} // namespace ocepp

#endif // OCEPP_FRONTEND_LOCATIONMAPPER_H
