//===- StructuredDiagnosticsTest.cpp - Diagnostics as SARIF and JSON ------===//

#include "ocepp/Basic/StructuredDiagnostics.h"

#include "llvm/Support/JSON.h"

#include <gtest/gtest.h>

using namespace ocepp;

namespace {

Diagnostic diag(Level L, std::string File, unsigned Line, unsigned Column,
                std::string Message, std::string Code = "") {
  Diagnostic D;
  D.Severity = L;
  D.Loc.File = std::move(File);
  D.Loc.Line = Line;
  D.Loc.Column = Column;
  D.Message = std::move(Message);
  D.Code = std::move(Code);
  return D;
}

llvm::json::Value parseJson(const std::string &Text) {
  llvm::Expected<llvm::json::Value> V = llvm::json::parse(Text);
  if (!V) {
    ADD_FAILURE() << llvm::toString(V.takeError()) << "\n" << Text;
    return nullptr;
  }
  return std::move(*V);
}

std::string sarifOf(llvm::ArrayRef<Diagnostic> Diags, int ExitCode = 1) {
  std::string Text;
  llvm::raw_string_ostream OS(Text);
  SarifRun Run;
  Run.ExitCode = ExitCode;
  Run.WorkingDirectory = "/src/project";
  writeSarif(OS, Diags, Run);
  return OS.str();
}

TEST(StructuredDiagnostics, NotesJoinTheDiagnosticBefore) {
  std::vector<Diagnostic> Diags = {
      diag(Level::Note, "a.oce", 1, 1, "orphan"),
      diag(Level::Error, "a.oce", 2, 1, "first"),
      diag(Level::Note, "a.oce", 3, 1, "n1"),
      diag(Level::Note, "a.oce", 4, 1, "n2"),
      diag(Level::Warning, "a.oce", 5, 1, "second")};
  std::vector<DiagnosticGroup> Groups = groupNotes(Diags);
  ASSERT_EQ(Groups.size(), 3u);
  EXPECT_EQ(Groups[0].Main->Message, "orphan");
  EXPECT_TRUE(Groups[0].Notes.empty());
  EXPECT_EQ(Groups[1].Main->Message, "first");
  ASSERT_EQ(Groups[1].Notes.size(), 2u);
  EXPECT_EQ(Groups[1].Notes[1]->Message, "n2");
  EXPECT_TRUE(Groups[2].Notes.empty());
}

TEST(StructuredDiagnostics, RuleIdIsTheOptionElseTheCode) {
  Diagnostic D = diag(Level::Error, "a.oce", 1, 1, "m", "clang.warn_x");
  D.Flag = "-Werror,-Wunused-variable";
  EXPECT_EQ(ruleIdOf(D), "-Wunused-variable");
  D.Flag = "-Wshadow";
  EXPECT_EQ(ruleIdOf(D), "-Wshadow");
  D.Flag.clear();
  EXPECT_EQ(ruleIdOf(D), "clang.warn_x");
  D.Code.clear();
  EXPECT_EQ(ruleIdOf(D), "clang");
}

TEST(StructuredDiagnostics, ColumnsInCodePoints) {
  EXPECT_EQ(codePointColumn("int x;", 5), 5u);
  // "é" is two bytes, "€" three: byte column 8 is the 'x' after both.
  EXPECT_EQ(codePointColumn("\xC3\xA9\xE2\x82\xAC = x;", 9), 6u);
  // An invalid byte is one code point, like the U+FFFD that replaces it.
  EXPECT_EQ(codePointColumn("caf\xE9 x", 6), 6u);
  EXPECT_EQ(codePointColumn("ab", 4), 4u); // past the end
  EXPECT_EQ(codePointColumn("ab", 0), 0u);
  EXPECT_EQ(codePointColumn("", 1), 1u);
}

TEST(StructuredDiagnostics, FileUris) {
  EXPECT_EQ(fileUri("dir/a.oce"), "dir/a.oce");
  EXPECT_EQ(fileUri("my dir/a#1.oce"), "my%20dir/a%231.oce");
  EXPECT_EQ(fileUri("c:a.oce"), "c%3Aa.oce"); // not a scheme
  EXPECT_EQ(fileUri("/usr/include/x.h"), "file:///usr/include/x.h");
  EXPECT_EQ(fileUri("/\xC3\xA9.oce"), "file:///%C3%A9.oce");
}

TEST(StructuredDiagnostics, InvalidUtf8BecomesReplacementCharacters) {
  EXPECT_EQ(jsonText("plain \"quoted\" \\"), "plain \"quoted\" \\");
  EXPECT_EQ(jsonText("caf\xE9"), "caf\xEF\xBF\xBD");
  EXPECT_TRUE(llvm::json::isUTF8(jsonText("\xFF\xFE\x80")));
}

TEST(StructuredDiagnostics, SarifHasTheRequiredFields) {
  Diagnostic Error = diag(Level::Error, "dir/a.oce", 3, 9,
                          "cannot add 'L' and \"T\" \\ caf\xE9", "err_dim");
  Error.SourceLine = "int y = \xE9x;";
  Diagnostic Note = diag(Level::Note, "dir/a.oce", 1, 3, "declared here");
  Diagnostic Warning = diag(Level::Warning, "/usr/include/h.h", 7, 2, "unused",
                            "clang.warn_unused_variable");
  Warning.Flag = "-Wunused-variable";
  Warning.IncludeStack = {{"dir/a.oce", 1, 0}};
  Diagnostic Promoted = Warning;
  Promoted.Severity = Level::Error;
  Promoted.Flag = "-Werror,-Wunused-variable";
  Diagnostic NoFile;
  NoFile.Message = "unknown argument '-x'";
  NoFile.Code = "err_unknown_argument";

  llvm::json::Value Log =
      parseJson(sarifOf({Error, Note, Warning, Promoted, NoFile}));
  const llvm::json::Object *Root = Log.getAsObject();
  ASSERT_TRUE(Root);
  EXPECT_EQ(Root->getString("version"), llvm::StringRef("2.1.0"));
  EXPECT_TRUE(Root->getString("$schema"));
  const llvm::json::Object *Run = (*Root->getArray("runs"))[0].getAsObject();
  EXPECT_EQ(Run->getString("columnKind"), llvm::StringRef("unicodeCodePoints"));
  EXPECT_EQ(*Run->getObject("originalUriBaseIds")
                 ->getObject("%SRCROOT%")
                 ->getString("uri"),
            "file:///src/project/");
  const llvm::json::Object *Driver =
      Run->getObject("tool")->getObject("driver");
  EXPECT_EQ(Driver->getString("name"), llvm::StringRef("ocepp"));
  EXPECT_TRUE(Driver->getString("version"));
  const llvm::json::Array *Rules = Driver->getArray("rules");
  ASSERT_EQ(Rules->size(), 2u); // the warning's rule once, for both
  EXPECT_EQ(*(*Rules)[1].getAsObject()->getString("helpUri"),
            "https://clang.llvm.org/docs/"
            "DiagnosticsReference.html#wunused-variable");

  const llvm::json::Array *Results = Run->getArray("results");
  ASSERT_EQ(Results->size(), 3u);
  const llvm::json::Object *First = (*Results)[0].getAsObject();
  EXPECT_EQ(First->getString("ruleId"), llvm::StringRef("err_dim"));
  EXPECT_EQ(First->getInteger("ruleIndex"), 0);
  EXPECT_EQ(First->getString("level"), llvm::StringRef("error"));
  EXPECT_EQ(*First->getObject("message")->getString("text"),
            "cannot add 'L' and \"T\" \\ caf\xEF\xBF\xBD");
  const llvm::json::Object *Physical =
      (*First->getArray("locations"))[0].getAsObject()->getObject(
          "physicalLocation");
  const llvm::json::Object *Artifact = Physical->getObject("artifactLocation");
  EXPECT_EQ(Artifact->getString("uri"), llvm::StringRef("dir/a.oce"));
  EXPECT_EQ(Artifact->getString("uriBaseId"), llvm::StringRef("%SRCROOT%"));
  const llvm::json::Object *Region = Physical->getObject("region");
  EXPECT_EQ(Region->getInteger("startLine"), 3);
  EXPECT_EQ(Region->getInteger("startColumn"), 9); // "\xE9" is one
  const llvm::json::Array *Related = First->getArray("relatedLocations");
  ASSERT_EQ(Related->size(), 1u);
  EXPECT_EQ(
      *(*Related)[0].getAsObject()->getObject("message")->getString("text"),
      "declared here");

  const llvm::json::Object *Second = (*Results)[1].getAsObject();
  EXPECT_EQ(Second->getString("ruleId"), llvm::StringRef("-Wunused-variable"));
  EXPECT_EQ(Second->getString("level"), llvm::StringRef("warning"));
  const llvm::json::Object *SecondArtifact =
      (*Second->getArray("locations"))[0]
          .getAsObject()
          ->getObject("physicalLocation")
          ->getObject("artifactLocation");
  EXPECT_EQ(SecondArtifact->getString("uri"),
            llvm::StringRef("file:///usr/include/h.h"));
  EXPECT_FALSE(SecondArtifact->get("uriBaseId"));
  const llvm::json::Object *Include =
      (*Second->getArray("relatedLocations"))[0].getAsObject();
  EXPECT_EQ(*Include->getObject("message")->getString("text"),
            "'/usr/include/h.h' is included here");
  const llvm::json::Object *Third = (*Results)[2].getAsObject();
  EXPECT_EQ(Third->getString("level"), llvm::StringRef("error"));
  EXPECT_EQ(Third->getInteger("ruleIndex"), 1);
  EXPECT_EQ(*Third->getObject("properties")->getString("flag"),
            "-Werror,-Wunused-variable");

  const llvm::json::Object *Invocation =
      (*Run->getArray("invocations"))[0].getAsObject();
  EXPECT_EQ(Invocation->getBoolean("executionSuccessful"), false);
  EXPECT_EQ(Invocation->getInteger("exitCode"), 1);
  const llvm::json::Array *Notifications =
      Invocation->getArray("toolExecutionNotifications");
  ASSERT_EQ(Notifications->size(), 1u);
  EXPECT_EQ(*(*Notifications)[0]
                 .getAsObject()
                 ->getObject("descriptor")
                 ->getString("id"),
            "err_unknown_argument");
}

TEST(StructuredDiagnostics, CleanSarifRun) {
  llvm::json::Value Log = parseJson(sarifOf({}, /*ExitCode=*/0));
  const llvm::json::Object *Run =
      (*Log.getAsObject()->getArray("runs"))[0].getAsObject();
  EXPECT_TRUE(Run->getArray("results")->empty());
  EXPECT_TRUE(
      Run->getObject("tool")->getObject("driver")->getArray("rules")->empty());
  const llvm::json::Object *Invocation =
      (*Run->getArray("invocations"))[0].getAsObject();
  EXPECT_EQ(Invocation->getBoolean("executionSuccessful"), true);
  EXPECT_EQ(Invocation->getInteger("exitCode"), 0);
}

TEST(StructuredDiagnostics, JsonLinesOnePerDiagnostic) {
  Diagnostic Fatal = diag(Level::Fatal, "a.oce", 2, 10, "'x.h' file not found",
                          "clang.err_pp_file_not_found");
  Fatal.IncludeStack = {{"b.oce", 4, 0}};
  Diagnostic Note = diag(Level::Note, "a.oce", 1, 1, "see \"here\"", "note_x");
  Diagnostic NoFile;
  NoFile.Message = "no input file";
  NoFile.Code = "err_no_input";
  std::string Text;
  llvm::raw_string_ostream OS(Text);
  writeJsonLines(OS, {Fatal, Note, NoFile});
  llvm::SmallVector<llvm::StringRef> Lines;
  llvm::StringRef(OS.str()).rtrim('\n').split(Lines, '\n');
  ASSERT_EQ(Lines.size(), 2u) << Text;

  llvm::json::Value First = parseJson(Lines[0].str());
  const llvm::json::Object *O = First.getAsObject();
  EXPECT_EQ(O->getString("file"), llvm::StringRef("a.oce"));
  EXPECT_EQ(O->getInteger("line"), 2);
  EXPECT_EQ(O->getInteger("column"), 10);
  EXPECT_EQ(O->getString("severity"), llvm::StringRef("fatal"));
  EXPECT_EQ(O->getString("id"), llvm::StringRef("clang.err_pp_file_not_found"));
  EXPECT_EQ(O->get("flag")->kind(), llvm::json::Value::Null);
  const llvm::json::Array *Stack = O->getArray("includeStack");
  ASSERT_EQ(Stack->size(), 1u);
  EXPECT_EQ((*Stack)[0].getAsObject()->getInteger("line"), 4);
  const llvm::json::Array *Notes = O->getArray("notes");
  ASSERT_EQ(Notes->size(), 1u);
  EXPECT_EQ(*(*Notes)[0].getAsObject()->getString("message"), "see \"here\"");
  EXPECT_EQ(*(*Notes)[0].getAsObject()->getString("severity"), "note");

  llvm::json::Value Second = parseJson(Lines[1].str());
  EXPECT_EQ(Second.getAsObject()->get("file")->kind(), llvm::json::Value::Null);
  EXPECT_EQ(Second.getAsObject()->get("line")->kind(), llvm::json::Value::Null);
}

} // namespace
