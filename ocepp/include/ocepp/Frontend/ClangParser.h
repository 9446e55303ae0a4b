//===- ClangParser.h - Stage 2: Clang parses the lowered text ---*- C++ -*-===//
//
// Stage 2 runs Clang 16 (LibTooling) over the lowered text as a virtual file
// named as the .oce, so that quoted includes resolve next to the .oce and
// Clang's messages name it. Clang's diagnostics go through the location
// mapper into the run's sink. When the AST is complete, stage 3 (the
// analyses) runs over it.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_FRONTEND_CLANGPARSER_H
#define OCEPP_FRONTEND_CLANGPARSER_H

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/IntrusiveRefCntPtr.h"
#include "llvm/Support/VirtualFileSystem.h"

#include <memory>
#include <string>
#include <vector>

namespace ocepp {

class Analysis;
class DiagnosticSink;
class SourceFile;
struct PrepassResult;

/// Whether this ocepp is built with AddressSanitizer (OCE_SANITIZE).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OCEPP_HAS_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) && !defined(OCEPP_HAS_ASAN)
#define OCEPP_HAS_ASAN 1
#endif
#ifdef OCEPP_HAS_ASAN
inline constexpr bool BuiltWithAddressSanitizer = true;
#else
inline constexpr bool BuiltWithAddressSanitizer = false;
#endif

struct ParseOptions {
  std::string Standard = "c++17";    ///< for -std=
  std::vector<std::string> Includes; ///< -I directories
  std::vector<std::string>
      Macros; ///< -D NAME[=VALUE] and -U NAME (as "-UNAME")
  std::vector<std::string> ClangArgs; ///< after '--', passed unchanged
  std::string ResourceDir;            ///< Clang's resource dir
  std::string DriverPath = "ocepp";   ///< argv[0] for Clang's driver
  std::string DepFile;                ///< make-style dependency file, or ""
  std::string DepTarget;              ///< its target (the output file)
  /// Where headers are read from; the real file system when null.
  llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> FileSystem;
  /// Free the AST when done. ocepp parses once and exits, so it lets Clang
  /// skip that, as the clang binary does; a program that parses again and
  /// again in one process (the end-to-end fuzz target) must free. Built with
  /// ASan, ocepp frees too: LeakSanitizer then sees everything ocepp
  /// allocated freed (nothing hides behind the AST Clang left alive) and
  /// need not scan the AST's half gigabyte of live heap at exit (the rocket
  /// sample: 11 to 16 s sanitized before, 10.5 s now).
  bool FreeMemory = BuiltWithAddressSanitizer;
};

/// The arguments ocepp gives Clang's driver for \p MainFile.
std::vector<std::string> clangCommandLine(const ParseOptions &Opts,
                                          const std::string &MainFile);

/// Parses \p Prepass's lowered text and runs \p Analyses on the AST. Returns
/// false if Clang could not run at all (its reason is reported).
bool parseAndAnalyze(const SourceFile &Original, const PrepassResult &Prepass,
                     const ParseOptions &Opts,
                     llvm::ArrayRef<std::unique_ptr<Analysis>> Analyses,
                     DiagnosticSink &Diags);

} // namespace ocepp

#endif // OCEPP_FRONTEND_CLANGPARSER_H
