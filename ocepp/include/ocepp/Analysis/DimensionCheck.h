//===- DimensionCheck.h - Stage 3: dimensional integrity --------*- C++ -*-===//
//
// Thesis §7.2.5: "dimension declarations are used to check dimensional
// integrity of the equation", at compile time, with no change to expression
// syntax. The check computes each expression's dimension from its operands,
// whatever C++ type an operator returns, and checks it wherever a value meets
// a declared type. Values with no declared dimension are unknown and pass
// (with --dim-strict, an unknown that meets a dimensioned value in a sum or
// a comparison is an error). docs/dimensions.md is the reference.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_ANALYSIS_DIMENSIONCHECK_H
#define OCEPP_ANALYSIS_DIMENSIONCHECK_H

#include "ocepp/Analysis/Analysis.h"

namespace ocepp {

class DimensionCheck : public Analysis {
public:
  explicit DimensionCheck(bool Strict) : Strict(Strict) {}
  llvm::StringRef name() const override { return "dimensions"; }
  void run(AnalysisContext &Ctx) override;

private:
  bool Strict;
};

} // namespace ocepp

#endif // OCEPP_ANALYSIS_DIMENSIONCHECK_H
