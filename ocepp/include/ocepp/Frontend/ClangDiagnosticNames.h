//===- ClangDiagnosticNames.h - Clang's names for its diagnostics -*- C++ -*-=//
//
// Clang's diagnostics are known by their enumerator names
// (err_undeclared_var_use); a structured report uses them as stable ids for
// the diagnostics that no warning flag names.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_FRONTEND_CLANGDIAGNOSTICNAMES_H
#define OCEPP_FRONTEND_CLANGDIAGNOSTICNAMES_H

namespace ocepp {

/// The name of Clang's diagnostic \p ID ("err_undeclared_var_use"), or null
/// for an ID that is not one of Clang's built-in diagnostics.
const char *clangDiagnosticName(unsigned ID);

} // namespace ocepp

#endif // OCEPP_FRONTEND_CLANGDIAGNOSTICNAMES_H
