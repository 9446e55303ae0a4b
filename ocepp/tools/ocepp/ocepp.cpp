//===- ocepp.cpp - The OCE compiler's entry point -------------------------===//

#include "ocepp/Driver/Driver.h"
#include "ocepp/Driver/Isolation.h"

#include "llvm/Support/InitLLVM.h"

int main(int argc, const char **argv) {
  llvm::InitLLVM X(argc, argv); // stack traces on crashes, UTF-8 argv
  llvm::ArrayRef<const char *> Args(argv + 1, argc - 1);
  return ocepp::runIsolated(
      [&] {
        return ocepp::runOnLargeStack(
            [&] { return ocepp::runDriver(argv[0], Args, llvm::errs()); });
      },
      llvm::errs());
}
