//===- ClangParser.cpp - Stage 2: Clang parses the lowered text -----------===//

#include "ocepp/Frontend/ClangParser.h"
#include "ocepp/Analysis/Analysis.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Frontend/ClangDiagnosticNames.h"
#include "ocepp/Frontend/LocationMapper.h"
#include "ocepp/Prepass/Prepass.h"

#include "clang/AST/ASTConsumer.h"
#include "clang/AST/ASTContext.h"
#include "clang/Basic/Diagnostic.h"
#include "clang/Basic/DiagnosticIDs.h"
#include "clang/Basic/FileManager.h"
#include "clang/Frontend/CompilerInstance.h"
#include "clang/Frontend/FrontendAction.h"
#include "clang/Tooling/Tooling.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/VirtualFileSystem.h"

namespace ocepp {

namespace {

Level toLevel(clang::DiagnosticsEngine::Level L) {
  switch (L) {
  case clang::DiagnosticsEngine::Ignored:
    return Level::Ignored;
  case clang::DiagnosticsEngine::Note:
    return Level::Note;
  case clang::DiagnosticsEngine::Remark:
    return Level::Remark;
  case clang::DiagnosticsEngine::Warning:
    return Level::Warning;
  case clang::DiagnosticsEngine::Error:
    return Level::Error;
  case clang::DiagnosticsEngine::Fatal:
    return Level::Fatal;
  }
  return Level::Error;
}

/// Clang's diagnostics, mapped to the .oce, into the run's sink.
class MappingConsumer : public clang::DiagnosticConsumer {
public:
  MappingConsumer(const LocationMapper &Mapper, DiagnosticSink &Diags)
      : Mapper(Mapper), Diags(Diags) {}

  void HandleDiagnostic(clang::DiagnosticsEngine::Level L,
                        const clang::Diagnostic &Info) override {
    clang::DiagnosticConsumer::HandleDiagnostic(L, Info);
    Diagnostic D;
    D.Severity = toLevel(L);
    llvm::SmallString<256> Message;
    Info.FormatDiagnostic(Message);
    D.Message = Message.str().str();
    if (const char *Name = clangDiagnosticName(Info.getID()))
      D.Code = std::string("clang.") + Name;
    llvm::StringRef Flag =
        clang::DiagnosticIDs::getWarningOptionForDiag(Info.getID());
    if (!Flag.empty()) {
      bool Promoted =
          L >= clang::DiagnosticsEngine::Error &&
          clang::DiagnosticIDs::isBuiltinWarningOrExtension(Info.getID());
      D.Flag = (Promoted ? "-Werror,-W" : "-W") + Flag.str();
    }
    if (Info.getLocation().isValid() && Info.hasSourceManager())
      Mapper.fill(D, Info.getLocation(), Info.getSourceManager());
    Diags.report(std::move(D));
  }

private:
  const LocationMapper &Mapper;
  DiagnosticSink &Diags;
};

/// Stage 3: runs the analyses once the translation unit is complete.
class AnalysisConsumer : public clang::ASTConsumer {
public:
  AnalysisConsumer(clang::CompilerInstance &CI, const PrepassResult &Prepass,
                   const LocationMapper &Mapper,
                   llvm::ArrayRef<std::unique_ptr<Analysis>> Analyses,
                   DiagnosticSink &Diags)
      : CI(CI), Prepass(Prepass), Mapper(Mapper), Analyses(Analyses),
        Diags(Diags) {}

  void HandleTranslationUnit(clang::ASTContext &AST) override {
    AnalysisContext Ctx(AST, Prepass, Mapper, Diags,
                        CI.getDiagnostics().hasErrorOccurred());
    for (const auto &A : Analyses)
      A->run(Ctx);
  }

private:
  clang::CompilerInstance &CI;
  const PrepassResult &Prepass;
  const LocationMapper &Mapper;
  llvm::ArrayRef<std::unique_ptr<Analysis>> Analyses;
  DiagnosticSink &Diags;
};

class AnalysisAction : public clang::ASTFrontendAction {
public:
  AnalysisAction(const PrepassResult &Prepass, const LocationMapper &Mapper,
                 llvm::ArrayRef<std::unique_ptr<Analysis>> Analyses,
                 DiagnosticSink &Diags)
      : Prepass(Prepass), Mapper(Mapper), Analyses(Analyses), Diags(Diags) {}

protected:
  std::unique_ptr<clang::ASTConsumer>
  CreateASTConsumer(clang::CompilerInstance &CI, llvm::StringRef) override {
    return std::make_unique<AnalysisConsumer>(CI, Prepass, Mapper, Analyses,
                                              Diags);
  }

private:
  const PrepassResult &Prepass;
  const LocationMapper &Mapper;
  llvm::ArrayRef<std::unique_ptr<Analysis>> Analyses;
  DiagnosticSink &Diags;
};

/// Runs the analysis action like tooling's FrontendActionFactory does, but
/// lets Clang skip freeing the AST at the end, as the clang binary does
/// (-disable-free, which tooling turns off): ocepp parses once and exits.
/// Unless \p FreeMemory (ParseOptions::FreeMemory).
class OneShotToolAction : public clang::tooling::ToolAction {
public:
  OneShotToolAction(const PrepassResult &Prepass, const LocationMapper &Mapper,
                    llvm::ArrayRef<std::unique_ptr<Analysis>> Analyses,
                    DiagnosticSink &Diags, bool FreeMemory)
      : Prepass(Prepass), Mapper(Mapper), Analyses(Analyses), Diags(Diags),
        FreeMemory(FreeMemory) {}

  bool runInvocation(std::shared_ptr<clang::CompilerInvocation> Invocation,
                     clang::FileManager *Files,
                     std::shared_ptr<clang::PCHContainerOperations> PCH,
                     clang::DiagnosticConsumer *Consumer) override {
    Invocation->getFrontendOpts().DisableFree = !FreeMemory;
    clang::CompilerInstance Compiler(std::move(PCH));
    Compiler.setInvocation(std::move(Invocation));
    Compiler.setFileManager(Files);
    AnalysisAction Action(Prepass, Mapper, Analyses, Diags);
    Compiler.createDiagnostics(Consumer, /*ShouldOwnClient=*/false);
    if (!Compiler.hasDiagnostics())
      return false;
    Compiler.createSourceManager(*Files);
    return Compiler.ExecuteAction(Action);
  }

private:
  const PrepassResult &Prepass;
  const LocationMapper &Mapper;
  llvm::ArrayRef<std::unique_ptr<Analysis>> Analyses;
  DiagnosticSink &Diags;
  bool FreeMemory;
};

std::string absolutePath(const std::string &Path) {
  llvm::SmallString<256> Abs(Path);
  llvm::sys::fs::make_absolute(Abs);
  llvm::sys::path::remove_dots(Abs, /*remove_dot_dot=*/true);
  return Abs.str().str();
}

} // namespace

std::vector<std::string> clangCommandLine(const ParseOptions &Opts,
                                          const std::string &MainFile) {
  // The driver is named after ocepp itself: it looks for the GCC
  // installation (libstdc++) next to its own directory and in the system's,
  // so the header paths it finds are real ones (a bare name would give
  // "/../lib/gcc/...", which build tools mis-canonicalize on merged-/usr
  // systems). No error limit: every error is reported. No carets: ocepp
  // prints the diagnostics and their count itself. An unterminated "..." or
  // '...' in live code is an error, not Clang's warning.
  std::vector<std::string> Args = {Opts.DriverPath,
                                   "--driver-mode=g++",
                                   "-fsyntax-only",
                                   "-fno-color-diagnostics",
                                   "-fno-caret-diagnostics",
                                   "-ferror-limit=0",
                                   "-Werror=invalid-pp-token",
                                   "-std=" + Opts.Standard,
                                   "-resource-dir",
                                   Opts.ResourceDir};
  for (const std::string &M : Opts.Macros)
    Args.push_back(llvm::StringRef(M).startswith("-U") ? M : "-D" + M);
  for (const std::string &I : Opts.Includes)
    Args.push_back("-I" + I);
  if (!Opts.DepFile.empty()) {
    Args.insert(Args.end(), {"-MD", "-MF", Opts.DepFile, "-MT",
                             Opts.DepTarget.empty() ? "-" : Opts.DepTarget});
  }
  Args.insert(Args.end(), Opts.ClangArgs.begin(), Opts.ClangArgs.end());
  // A .oce file is not a C++ suffix Clang knows.
  Args.insert(Args.end(), {"-x", "c++", MainFile});
  return Args;
}

bool parseAndAnalyze(const SourceFile &Original, const PrepassResult &Prepass,
                     const ParseOptions &Opts,
                     llvm::ArrayRef<std::unique_ptr<Analysis>> Analyses,
                     DiagnosticSink &Diags) {
  // The lowered text is a virtual file at the .oce's own path, over the real
  // file system (for headers) or the one the caller gave.
  std::string MainPath = absolutePath(Original.name());
  llvm::IntrusiveRefCntPtr<llvm::vfs::OverlayFileSystem> Overlay(
      new llvm::vfs::OverlayFileSystem(
          Opts.FileSystem ? Opts.FileSystem : llvm::vfs::getRealFileSystem()));
  llvm::IntrusiveRefCntPtr<llvm::vfs::InMemoryFileSystem> Memory(
      new llvm::vfs::InMemoryFileSystem);
  Overlay->pushOverlay(Memory);
  Memory->addFile(
      MainPath, 0,
      llvm::MemoryBuffer::getMemBufferCopy(Prepass.Lowered.Text, MainPath));
  llvm::IntrusiveRefCntPtr<clang::FileManager> Files(
      new clang::FileManager(clang::FileSystemOptions(), Overlay));

  LocationMapper Mapper(Original, Prepass.Lowered.Map);
  MappingConsumer Consumer(Mapper, Diags);
  OneShotToolAction Action(Prepass, Mapper, Analyses, Diags, Opts.FreeMemory);
  clang::tooling::ToolInvocation Invocation(
      clangCommandLine(Opts, MainPath), &Action, Files.get(),
      std::make_shared<clang::PCHContainerOperations>());
  Invocation.setDiagnosticConsumer(&Consumer);
  bool Ran = Invocation.run();
  return Ran || Consumer.getNumErrors() != 0;
}

} // namespace ocepp
