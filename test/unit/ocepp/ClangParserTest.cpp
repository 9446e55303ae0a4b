//===- ClangParserTest.cpp - Stage 2 on a file system of the caller's -----===//
//
// parseAndAnalyze reads headers from ParseOptions::FileSystem when one is
// given (the end-to-end fuzz target parses in process on an in-memory one),
// and frees each AST with ParseOptions::FreeMemory.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Frontend/ClangParser.h"
#include "ocepp/Analysis/Analysis.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Basic/Version.h"
#include "ocepp/Prepass/Prepass.h"

#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/VirtualFileSystem.h"
#include "llvm/Support/raw_ostream.h"

#include <gtest/gtest.h>

using namespace ocepp;

namespace {

struct Parsed {
  bool Ran = false;
  unsigned Errors = 0;
  std::string Messages;
};

Parsed parse(const std::string &Text,
             llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> FS) {
  Parsed P;
  SourceFile File("/memory/main.oce", Text);
  llvm::raw_string_ostream OS(P.Messages);
  DiagnosticSink Diags(OS);
  PrepassResult Prepass = runPrepass(File, Diags, createDefaultLowerings());
  EXPECT_TRUE(Prepass.Success) << OS.str();
  ParseOptions Opts;
  Opts.ResourceDir = OCEPP_DEFAULT_RESOURCE_DIR;
  Opts.Includes = {"/memory/include"};
  Opts.FileSystem = FS;
  Opts.FreeMemory = true;
  P.Ran = parseAndAnalyze(File, Prepass, Opts, createDefaultAnalyses(), Diags);
  P.Errors = Diags.errorCount();
  OS.flush();
  return P;
}

llvm::IntrusiveRefCntPtr<llvm::vfs::InMemoryFileSystem> memoryWithHeader() {
  llvm::IntrusiveRefCntPtr<llvm::vfs::InMemoryFileSystem> FS(
      new llvm::vfs::InMemoryFileSystem);
  FS->addFile(
      "/memory/include/only_in_memory.h", 0,
      llvm::MemoryBuffer::getMemBuffer("struct InMemory { int x; };\n"));
  return FS;
}

TEST(ClangParser, ReadsHeadersFromTheGivenFileSystem) {
  Parsed P =
      parse("#include <only_in_memory.h>\nInMemory m;\n", memoryWithHeader());
  EXPECT_TRUE(P.Ran);
  EXPECT_EQ(P.Errors, 0u) << P.Messages;
}

TEST(ClangParser, AHeaderMissingFromTheGivenFileSystemIsNotFound) {
  Parsed P = parse("#include <stdio.h>\n", memoryWithHeader());
  EXPECT_TRUE(P.Ran);
  EXPECT_EQ(P.Errors, 1u);
  EXPECT_NE(P.Messages.find("'stdio.h' file not found"), std::string::npos)
      << P.Messages;
}

TEST(ClangParser, ParsesAgainAndAgainInOneProcess) {
  // Each run starts afresh: nothing of the previous one (its errors, its
  // declarations) is seen by the next.
  for (int I = 0; I < 3; ++I) {
    Parsed Bad = parse("int f() { return g; }\n", memoryWithHeader());
    EXPECT_EQ(Bad.Errors, 1u) << Bad.Messages;
    Parsed P = parse("struct Length { dimension: L; double v; };\n"
                     "Length twice(Length l) { return {2 * l.v}; }\n",
                     memoryWithHeader());
    EXPECT_TRUE(P.Ran);
    EXPECT_EQ(P.Errors, 0u) << P.Messages;
  }
}

} // namespace
