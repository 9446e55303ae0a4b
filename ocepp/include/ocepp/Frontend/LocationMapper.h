//===- LocationMapper.h - Clang locations to .oce locations -----*- C++ -*-===//
//
// Clang parses the lowered text under the .oce's name. A location in it is
// mapped through the pre-pass's source map to the original line and column,
// and shown with the original line; locations in headers are used as Clang
// presumes them (and a header that ocepp generated from a .oce shows the
// .oce's line). Macro locations are reported at the file location Clang
// would point at (the expansion site, or the spelled macro argument).
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_FRONTEND_LOCATIONMAPPER_H
#define OCEPP_FRONTEND_LOCATIONMAPPER_H

#include "ocepp/Basic/Diagnostics.h"

#include "ocepp/Basic/SourceFile.h"

#include "clang/Basic/SourceLocation.h"

#include <map>
#include <memory>

namespace clang {
class SourceManager;
}

namespace ocepp {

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
  /// For a header that #line names after another file (ocepp's own output
  /// of a .oce): shows that file's line, with the column mapped onto it.
  void showWrittenLine(Diagnostic &D) const;
  const SourceFile *writtenFile(const std::string &Name) const;

  const SourceFile &Original;
  const SourceMap &Map;
  mutable std::map<std::string, std::unique_ptr<SourceFile>> WrittenFiles;
};

} // namespace ocepp

#endif // OCEPP_FRONTEND_LOCATIONMAPPER_H
