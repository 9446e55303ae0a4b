//===- ConstraintLowering.h - 'constraint' and 'constraints' ----*- C++ -*-===//
//
// Thesis §4.1.3 and appendix C.1 (Barzel & Barr): a constraint is a
// deviation function that the inverse-dynamics engine drives to zero. Two
// constructs, docs/constraints.md the reference:
//
//   constraint Rod(ID_Point &a, ID_Point &b, Length L) {
//     deviation: norm(a.world() - b.world()) - L;   // of the points and t
//     tau: 0.05;                                   // optional, a Time
//   }
//
// becomes a class deriving from ::oce::UserConstraint whose member template
// `deviation` is the expression, over the points' world positions and the
// time of any scalar type (the engine differentiates it by AD); and, in a
// function body,
//
//   constraints (system) {
//     corner == nail;            // PointToNail
//     p1 == p2 within 0.1;       // PointToPoint, its own time constant
//     ball on path;              // PointToPath
//     Rod(p1, p2, 0.5);          // a declared constraint
//   }
//
// becomes calls that C++ overload resolution refines by the operands' types
// (oce/approaches/ConstraintStatements.h), with an error naming the forms
// when the types fit none. The deviation and `tau:`/`within` expressions
// stay verbatim, so the dimension check (stage 3) sees them at their own
// line and column.
//
// The words are contextual: `constraint` starts the construct only at the
// start of a declaration, followed by a name and '(' ... ')' '{' and a body
// that starts with `deviation:` or `tau:` (or is empty); `constraints` only
// at the start of a statement, followed by '(' ... ')' '{'. Neither in a
// file that declares the word itself.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_CONSTRAINTLOWERING_H
#define OCEPP_PREPASS_CONSTRAINTLOWERING_H

#include "ocepp/Prepass/Prepass.h"

namespace ocepp {

/// The header the lowered code needs; inserted first in a file that uses
/// either construct.
constexpr const char *ConstraintHeader =
    "oce/approaches/ConstraintStatements.h";

class ConstraintLowering : public Lowering {
public:
  llvm::StringRef name() const override { return "constraint"; }
  void lower(const SourceFile &File, llvm::ArrayRef<Token> Tokens,
             Rewriter &Edits, DiagnosticSink &Diags) override;
};

} // namespace ocepp

#endif // OCEPP_PREPASS_CONSTRAINTLOWERING_H
