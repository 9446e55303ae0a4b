//===- MacroExtensionCheck.h - Extension syntax in macros -------*- C++ -*-===//
//
// ocepp lowers its extensions (dimension declarations, eventgraphs,
// constraint declarations and constraints blocks) in the text as written,
// before Clang's preprocessor runs: the body of a '#define' is never
// lowered, and its expansion would reach Clang as syntax it does not know
// ("unknown type name 'eventgraph'", at the macro's use). This check
// reports such a construct at the '#define' instead, with what to do, when
// the macro is used in the code (one never used, as in an '#if 0' region,
// makes nothing).
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_MACROEXTENSIONCHECK_H
#define OCEPP_PREPASS_MACROEXTENSIONCHECK_H

#include "ocepp/Prepass/Prepass.h"

namespace ocepp {

class MacroExtensionCheck : public Lowering {
public:
  llvm::StringRef name() const override { return "extension-in-macro"; }
  void lower(const SourceFile &File, llvm::ArrayRef<Token> Tokens,
             Rewriter &Edits, DiagnosticSink &Diags) override;
};

} // namespace ocepp

#endif // OCEPP_PREPASS_MACROEXTENSIONCHECK_H
