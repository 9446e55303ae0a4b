//===- Analysis.cpp - Stage 3: analyses over Clang's AST ------------------===//

#include "ocepp/Analysis/Analysis.h"
#include "ocepp/Analysis/DimensionCheck.h"
#include "ocepp/Frontend/LocationMapper.h"

#include "clang/AST/ASTContext.h"

namespace ocepp {

Analysis::~Analysis() = default;

void AnalysisContext::report(DiagID ID, clang::SourceLocation Loc,
                             llvm::ArrayRef<std::string> Args) {
  Diagnostic D;
  D.Severity = DiagnosticSink::levelOf(ID);
  D.Message = DiagnosticSink::format(ID, Args);
  D.Code = DiagnosticSink::nameOf(ID);
  Locations.fill(D, Loc, AST.getSourceManager());
  Diags.report(std::move(D));
}

std::vector<std::unique_ptr<Analysis>>
createDefaultAnalyses(const AnalysisOptions &Opts) {
  std::vector<std::unique_ptr<Analysis>> A;
  A.push_back(std::make_unique<DimensionCheck>(Opts.DimensionStrict));
  return A;
}

} // namespace ocepp
