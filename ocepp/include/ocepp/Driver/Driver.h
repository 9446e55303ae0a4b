//===- Driver.h - ocepp from command line to exit status --------*- C++ -*-===//
#ifndef OCEPP_DRIVER_DRIVER_H
#define OCEPP_DRIVER_DRIVER_H

#include "llvm/ADT/ArrayRef.h"
#include "llvm/Support/raw_ostream.h"

namespace ocepp {

/// Runs ocepp on \p Args (without the program name): the pre-pass, Clang's
/// parse, the analyses, and the emission, or -verify. Diagnostics go to
/// \p Err, and C++ to stdout for "-o -". Returns the exit status (0 or 1).
/// \p Argv0 is the program's own path (for Clang's driver).
int runDriver(const char *Argv0, llvm::ArrayRef<const char *> Args,
              llvm::raw_ostream &Err);

} // namespace ocepp

#endif // OCEPP_DRIVER_DRIVER_H
