//===- JsonLinesWriter.cpp - The run's diagnostics as JSON lines ----------===//
//
// One object per line for each diagnostic, every key always present (null
// when unknown), so that a script reads a line and looks at what it needs:
//
//   {"file":"a.oce","line":3,"column":7,"severity":"error","message":"...",
//    "id":"clang.err_undeclared_var_use","flag":null,"includeStack":[],
//    "notes":[{"file":...,"line":...,"column":...,"message":...,"id":...}]}
//
// Columns count bytes, as in the text output.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Basic/StructuredDiagnostics.h"

#include "llvm/Support/JSON.h"

namespace ocepp {

namespace {

const char *severityName(Level L) {
  return L == Level::Fatal ? "fatal" : levelName(L);
}

void place(llvm::json::OStream &J, const Location &Loc) {
  if (!Loc.isValid()) {
    for (const char *Key : {"file", "line", "column"})
      J.attribute(Key, nullptr);
    return;
  }
  J.attribute("file", jsonText(Loc.File));
  J.attribute("line", Loc.Line ? llvm::json::Value(Loc.Line) : nullptr);
  J.attribute("column", Loc.Column ? llvm::json::Value(Loc.Column) : nullptr);
}

void fields(llvm::json::OStream &J, const Diagnostic &D) {
  place(J, D.Loc);
  J.attribute("severity", severityName(D.Severity));
  J.attribute("message", jsonText(D.Message));
  J.attribute("id", jsonText(ruleIdOf(D)));
}

} // namespace

void writeJsonLines(llvm::raw_ostream &OS, llvm::ArrayRef<Diagnostic> Diags) {
  for (const DiagnosticGroup &G : groupNotes(Diags)) {
    const Diagnostic &D = *G.Main;
    llvm::json::OStream J(OS); // no indent: one line
    J.object([&] {
      fields(J, D);
      J.attribute("flag", D.Flag.empty() ? llvm::json::Value(nullptr)
                                         : llvm::json::Value(jsonText(D.Flag)));
      J.attributeArray("includeStack", [&] {
        for (const Location &Inc : D.IncludeStack)
          J.object([&] {
            J.attribute("file", jsonText(Inc.File));
            J.attribute("line", Inc.Line);
          });
      });
      J.attributeArray("notes", [&] {
        for (const Diagnostic *N : G.Notes)
          J.object([&] { fields(J, *N); });
      });
    });
    OS << '\n';
  }
  OS.flush();
}

} // namespace ocepp
