//===- ocepp.cpp - The OCE compiler's entry point -------------------------===//

#include "ocepp/Driver/Driver.h"

#include "llvm/Support/InitLLVM.h"

int main(int argc, const char **argv) {
  llvm::InitLLVM X(argc, argv); // stack traces on crashes, UTF-8 argv
  return ocepp::runDriver(
      argv[0], llvm::ArrayRef<const char *>(argv + 1, argc - 1), llvm::errs());
}
