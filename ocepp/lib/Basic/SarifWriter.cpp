//===- SarifWriter.cpp - The run's diagnostics as a SARIF 2.1.0 log -------===//
//
// One run, one result per diagnostic that has a file; its notes and the
// include chain to its file are the result's related locations. Regions
// count columns in code points (SARIF has no byte columns): they are
// converted from Clang's byte columns with the diagnostic's source line.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Basic/StructuredDiagnostics.h"
#include "ocepp/Basic/Version.h"

#include "llvm/ADT/StringMap.h"
#include "llvm/Support/JSON.h"
#include "llvm/Support/Path.h"

namespace ocepp {

namespace {

constexpr const char *SchemaUri =
    "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/"
    "sarif-schema-2.1.0.json";
// Relative file names are relative to this base, which the run defines as
// the working directory (the name GitHub code scanning expects).
constexpr const char *SourceRoot = "%SRCROOT%";

const char *sarifLevel(Level L) {
  switch (L) {
  case Level::Warning:
    return "warning";
  case Level::Error:
  case Level::Fatal:
    return "error";
  case Level::Ignored:
  case Level::Note:
  case Level::Remark:
    return "note";
  }
  return "error";
}

void message(llvm::json::OStream &J, llvm::StringRef Text) {
  J.attributeObject("message", [&] { J.attribute("text", jsonText(Text)); });
}

void physicalLocation(llvm::json::OStream &J, const Location &Loc,
                      llvm::StringRef SourceLine) {
  J.attributeObject("physicalLocation", [&] {
    J.attributeObject("artifactLocation", [&] {
      J.attribute("uri", jsonText(fileUri(Loc.File)));
      if (!llvm::sys::path::is_absolute(Loc.File))
        J.attribute("uriBaseId", SourceRoot);
    });
    if (Loc.Line == 0)
      return;
    J.attributeObject("region", [&] {
      J.attribute("startLine", Loc.Line);
      if (Loc.Column)
        J.attribute("startColumn", codePointColumn(SourceLine, Loc.Column));
      if (!SourceLine.empty())
        J.attributeObject("snippet",
                          [&] { J.attribute("text", jsonText(SourceLine)); });
    });
  });
}

/// A related location: a note, or a place of the include chain.
void relatedLocation(llvm::json::OStream &J, unsigned Id, const Location &Loc,
                     llvm::StringRef SourceLine, llvm::StringRef Text) {
  J.object([&] {
    J.attribute("id", Id);
    message(J, Text);
    if (Loc.isValid())
      physicalLocation(J, Loc, SourceLine);
  });
}

void result(llvm::json::OStream &J, const DiagnosticGroup &G,
            unsigned RuleIndex) {
  const Diagnostic &D = *G.Main;
  J.object([&] {
    J.attribute("ruleId", jsonText(ruleIdOf(D)));
    J.attribute("ruleIndex", RuleIndex);
    J.attribute("level", sarifLevel(D.Severity));
    message(J, D.Message);
    J.attributeArray("locations", [&] {
      J.object([&] { physicalLocation(J, D.Loc, D.SourceLine); });
    });
    if (!G.Notes.empty() || !D.IncludeStack.empty()) {
      J.attributeArray("relatedLocations", [&] {
        unsigned Id = 0;
        for (const Diagnostic *N : G.Notes)
          relatedLocation(J, Id++, N->Loc, N->SourceLine, N->Message);
        // Innermost first: each place includes the file of the one before.
        const std::string *Included = &D.Loc.File;
        for (const Location &Inc : D.IncludeStack) {
          relatedLocation(J, Id++, Inc, "",
                          "'" + *Included + "' is included here");
          Included = &Inc.File;
        }
      });
    }
    if (!D.Flag.empty())
      J.attributeObject("properties",
                        [&] { J.attribute("flag", jsonText(D.Flag)); });
  });
}

/// A diagnostic without a file: about the run itself.
void notification(llvm::json::OStream &J, const Diagnostic &D) {
  J.object([&] {
    J.attribute("level", sarifLevel(D.Severity));
    message(J, D.Message);
    J.attributeObject("descriptor",
                      [&] { J.attribute("id", jsonText(ruleIdOf(D))); });
  });
}

/// Clang documents each warning option on one page, one anchor each.
std::string helpUri(llvm::StringRef RuleId) {
  if (!RuleId.startswith("-W"))
    return "";
  return "https://clang.llvm.org/docs/DiagnosticsReference.html#" +
         RuleId.drop_front(1).lower();
}

} // namespace

void writeSarif(llvm::raw_ostream &OS, llvm::ArrayRef<Diagnostic> Diags,
                const SarifRun &Run) {
  std::vector<DiagnosticGroup> Groups = groupNotes(Diags);
  // The rules, in order of first use; each result points at its own.
  std::vector<std::string> Rules;
  llvm::StringMap<unsigned> RuleIndex;
  std::vector<unsigned> ResultRule;
  for (const DiagnosticGroup &G : Groups) {
    if (!G.Main->Loc.isValid())
      continue;
    std::string Id = ruleIdOf(*G.Main);
    auto Inserted = RuleIndex.try_emplace(Id, Rules.size());
    if (Inserted.second)
      Rules.push_back(Id);
    ResultRule.push_back(Inserted.first->second);
  }

  llvm::json::OStream J(OS, /*IndentSize=*/2);
  J.object([&] {
    J.attribute("$schema", SchemaUri);
    J.attribute("version", "2.1.0");
    J.attributeArray("runs", [&] {
      J.object([&] {
        J.attributeObject("tool", [&] {
          J.attributeObject("driver", [&] {
            J.attribute("name", "ocepp");
            J.attribute("version", OCEPP_VERSION_STRING);
            J.attributeArray("rules", [&] {
              for (const std::string &Id : Rules)
                J.object([&] {
                  J.attribute("id", jsonText(Id));
                  std::string Help = helpUri(Id);
                  if (!Help.empty())
                    J.attribute("helpUri", Help);
                });
            });
          });
        });
        if (!Run.WorkingDirectory.empty())
          J.attributeObject("originalUriBaseIds", [&] {
            J.attributeObject(SourceRoot, [&] {
              std::string Base = fileUri(Run.WorkingDirectory);
              if (!llvm::StringRef(Base).endswith("/"))
                Base += '/';
              J.attribute("uri", jsonText(Base));
            });
          });
        J.attribute("columnKind", "unicodeCodePoints");
        J.attributeArray("results", [&] {
          unsigned Next = 0;
          for (const DiagnosticGroup &G : Groups)
            if (G.Main->Loc.isValid())
              result(J, G, ResultRule[Next++]);
        });
        J.attributeArray("invocations", [&] {
          J.object([&] {
            J.attribute("executionSuccessful", Run.ExitCode == 0);
            J.attribute("exitCode", Run.ExitCode);
            J.attributeArray("toolExecutionNotifications", [&] {
              for (const DiagnosticGroup &G : Groups) {
                if (G.Main->Loc.isValid())
                  continue;
                notification(J, *G.Main);
                for (const Diagnostic *N : G.Notes)
                  notification(J, *N);
              }
            });
          });
        });
      });
    });
  });
  OS << '\n';
}

} // namespace ocepp
