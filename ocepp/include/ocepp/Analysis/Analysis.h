//===- Analysis.h - Stage 3: analyses over Clang's AST ----------*- C++ -*-===//
//
// An analysis sees the whole translation unit after Sema (the dimension check
// of issue 3 is the first). It reports through the context, which maps Clang
// locations back to the .oce.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_ANALYSIS_ANALYSIS_H
#define OCEPP_ANALYSIS_ANALYSIS_H

#include "ocepp/Basic/Diagnostics.h"

#include "clang/Basic/SourceLocation.h"
#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"

#include <memory>
#include <string>
#include <vector>

namespace clang {
class ASTContext;
}

namespace ocepp {

class LocationMapper;
struct PrepassResult;

class AnalysisContext {
public:
  AnalysisContext(clang::ASTContext &AST, const PrepassResult &Prepass,
                  const LocationMapper &Locations, DiagnosticSink &Diags,
                  bool ClangReportedErrors)
      : AST(AST), Prepass(Prepass), Locations(Locations), Diags(Diags),
        ClangReportedErrors(ClangReportedErrors) {}

  clang::ASTContext &ast() const { return AST; }
  const PrepassResult &prepass() const { return Prepass; }
  /// True when Clang found errors: the AST may hold invalid declarations.
  bool clangReportedErrors() const { return ClangReportedErrors; }

  /// Reports one of ocepp's diagnostics at a location in the AST.
  void report(DiagID ID, clang::SourceLocation Loc,
              llvm::ArrayRef<std::string> Args = {});

private:
  clang::ASTContext &AST;
  const PrepassResult &Prepass;
  const LocationMapper &Locations;
  DiagnosticSink &Diags;
  bool ClangReportedErrors;
};

class Analysis {
public:
  virtual ~Analysis();
  virtual llvm::StringRef name() const = 0;
  virtual void run(AnalysisContext &Ctx) = 0;
};

struct AnalysisOptions {
  bool DimensionStrict = false; ///< --dim-strict
};

/// The analyses ocepp runs, in order.
std::vector<std::unique_ptr<Analysis>>
createDefaultAnalyses(const AnalysisOptions &Opts = {});

} // namespace ocepp

#endif // OCEPP_ANALYSIS_ANALYSIS_H
