//===- DimensionLowering.h - 'dimension: MLT-2;' to C++ ---------*- C++ -*-===//
//
// Thesis §7.2.5: a class declares its physical dimension in its body,
//
//   class Force : public Vector3 { dimension: MLT-2; ... };
//
// The declaration becomes a public member type alias, which costs nothing
// (sizeof, layout and ABI are unchanged), is inherited by derived classes,
// and shows the dimension in generated headers and to templates:
//
//   public: using oce_dimension = ::oce::Dimension<1, 1, -2, 0, 0, 0, 0>;
//
// (the access of the section is restored after it). A file with a
// declaration gets a forward declaration of ::oce::Dimension first, so it
// needs no header. Look-alikes stay plain C++: a bit-field
// 'unsigned dimension : 4;', a member named dimension, a label 'dimension:'
// in a function body.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_DIMENSIONLOWERING_H
#define OCEPP_PREPASS_DIMENSIONLOWERING_H

#include "ocepp/Prepass/Prepass.h"

namespace ocepp {

/// The member ocepp declares for a dimension, and the template it names.
constexpr const char *DimensionAliasName = "oce_dimension";
constexpr const char *DimensionTemplateName = "Dimension";

class DimensionLowering : public Lowering {
public:
  llvm::StringRef name() const override { return "dimension"; }
  void lower(const SourceFile &File, llvm::ArrayRef<Token> Tokens,
             Rewriter &Edits, DiagnosticSink &Diags) override;
};

} // namespace ocepp

#endif // OCEPP_PREPASS_DIMENSIONLOWERING_H
