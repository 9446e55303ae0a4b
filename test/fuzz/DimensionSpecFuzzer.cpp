//===- DimensionSpecFuzzer.cpp - Fuzzing the 'dimension:' spec parser -----===//
//
// Any text as what follows "dimension:" (parseDimension), then as a
// declaration in a class (the dimension lowering). Beyond not crashing:
//  - a spec either parses to a dimension or says why not, at an offset
//    inside it;
//  - a dimension that parsed prints (str()) a spec that parses back to the
//    same dimension and prints the same again;
//  - its arithmetic is exact: d * d / d == d, (d^1/2)^2 == d, d / d is
//    dimensionless;
//  - in "struct S { dimension: <spec>; };", the pre-pass accepts exactly the
//    specs the parser does (for a spec of one line without ';', '{', '}' or
//    comment starts, so that the text is that one declaration) and lowers
//    it to the alias of the same powers.
//
//===----------------------------------------------------------------------===//

#include "FuzzSupport.h"

#include "ocepp/Dimension/Dimension.h"

#include <cstddef>
#include <cstdint>

using namespace ocepp;
using namespace ocepp::fuzz;

namespace {

/// "::oce::Dimension<1, 1, -2, 0, 0, 0, 0>" for integral \p D.
std::string aliasOf(const Dimension &D) {
  std::string S = "::oce::Dimension<";
  auto P = D.integerPowers();
  for (unsigned I = 0; I < Dimension::NumBase; ++I)
    S += (I ? ", " : "") + std::to_string(P[I]);
  return S + ">";
}

/// True when \p Spec, put between "dimension:" and ";", cannot change what
/// the rest of the declaration means (nor make "dimension::" a scope).
bool standsAlone(llvm::StringRef Spec) {
  for (char C : Spec)
    if (C == ';' || C == ':' || C == '{' || C == '}' || C == '\n' ||
        C == '\r' || C == '\\' || C == '"' || C == '\'' || C == '#' ||
        C == '\0')
      return false;
  return !Spec.contains("//") && !Spec.contains("/*") && !Spec.contains("*/") &&
         !Spec.contains("??");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  llvm::StringRef Spec(reinterpret_cast<const char *>(Data), Size);
  DimensionParse P = parseDimension(Spec);
  if (!P.Value) {
    OCE_FUZZ_CHECK(!P.Error.empty(), "no dimension and no reason");
    OCE_FUZZ_CHECK(P.ErrorOffset <= Spec.size(),
                   "error offset " + std::to_string(P.ErrorOffset) +
                       " past the spec's end");
  } else {
    const Dimension &D = *P.Value;
    OCE_FUZZ_CHECK(P.Error.empty(), "a dimension and an error: " + P.Error);
    OCE_FUZZ_CHECK(D.isIntegral(), "a written spec has a fractional power");
    std::string Printed = D.str();
    DimensionParse Back = parseDimension(Printed);
    OCE_FUZZ_CHECK(Back.Value && *Back.Value == D,
                   "'" + Printed + "' does not parse back: " + Back.Error);
    OCE_FUZZ_CHECK(Back.Value->str() == Printed,
                   "'" + Printed + "' prints as '" + Back.Value->str() + "'");
    OCE_FUZZ_CHECK(D * D / D == D, "d * d / d is not d for " + Printed);
    OCE_FUZZ_CHECK(D.pow(Rational(1, 2)).pow(Rational(2)) == D,
                   "(d^1/2)^2 is not d for " + Printed);
    OCE_FUZZ_CHECK((D / D).isDimensionless(), "d / d has a dimension");
    OCE_FUZZ_CHECK(D.isDimensionless() == (Printed == "1"),
                   "'" + Printed + "' and isDimensionless() disagree");
  }

  if (!standsAlone(Spec))
    return 0;
  std::string Text = "struct S { dimension:" + Spec.str() + "; };\n";
  SourceFile File("spec.oce", Text);
  std::string Encoding;
  llvm::raw_string_ostream EncodingOS(Encoding);
  DiagnosticSink EncodingDiags(EncodingOS);
  if (!validateUtf8(File, EncodingDiags))
    return 0; // stage 1 reports the encoding instead
  PrepassRun Run(File, createDefaultLowerings());
  const PrepassResult &R = Run.Result;
  OCE_FUZZ_CHECK(R.Success == P.Value.has_value(),
                 "the pre-pass and parseDimension disagree about '" +
                     Spec.str() + "': " + Run.messages());
  checkLocations(File, Run.Diags);
  if (R.Success) {
    checkLowered(File, R.Lowered);
    OCE_FUZZ_CHECK(llvm::StringRef(R.Lowered.Text).contains(aliasOf(*P.Value)),
                   "'" + Spec.str() + "' is not lowered to " +
                       aliasOf(*P.Value) + ":\n" + R.Lowered.Text);
  }
  return 0;
}
