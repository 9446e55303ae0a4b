//===- Prepass.cpp - Stage 1: the dialect pre-pass ------------------------===//

#include "ocepp/Prepass/Prepass.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/ConstraintLowering.h"
#include "ocepp/Prepass/DimensionLowering.h"
#include "ocepp/Prepass/EventGraphLowering.h"
#include "ocepp/Prepass/MacroExtensionCheck.h"
#include "ocepp/Prepass/Scanner.h"

namespace ocepp {

Lowering::~Lowering() = default;

void ByteOrderMarkLowering::lower(const SourceFile &File, llvm::ArrayRef<Token>,
                                  Rewriter &Edits, DiagnosticSink &) {
  if (File.hasByteOrderMark())
    Edits.remove(0, 3);
}

std::vector<std::unique_ptr<Lowering>> createDefaultLowerings() {
  std::vector<std::unique_ptr<Lowering>> L;
  L.push_back(std::make_unique<ByteOrderMarkLowering>());
  L.push_back(std::make_unique<DimensionLowering>());
  L.push_back(std::make_unique<EventGraphLowering>());
  L.push_back(std::make_unique<ConstraintLowering>());
  L.push_back(std::make_unique<MacroExtensionCheck>());
  return L;
}

PrepassResult runPrepass(const SourceFile &File, DiagnosticSink &Diags,
                         llvm::ArrayRef<std::unique_ptr<Lowering>> Lowerings) {
  PrepassResult R;
  unsigned ErrorsBefore = Diags.errorCount();
  // Tokens of text that is not UTF-8 mean nothing; stop here.
  if (!validateUtf8(File, Diags))
    return R;
  R.Tokens = scanTokens(File, Diags);
  Rewriter Edits(File.text());
  for (const auto &L : Lowerings)
    L->lower(File, R.Tokens, Edits, Diags);
  for (const auto &L : Lowerings)
    L->finish(R);
  R.Lowered = Edits.apply();
  R.Success = Diags.errorCount() == ErrorsBefore;
  return R;
}

} // namespace ocepp
