//===- Isolation.h - Keeping a crash in Clang from crashing ocepp -*- C++ -*-=//
//
// Clang's parser recurses once per level of some constructs that no
// bracket-depth limit covers (template arguments, unary operators, chained
// assignments and conditionals), so a deeply nested input exhausts the
// stack. ocepp runs its work on a thread with a large stack, so any program
// a person writes fits, and in a child process, so that an input beyond
// even that ends in an error and exit status 1 rather than a crash.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_DRIVER_ISOLATION_H
#define OCEPP_DRIVER_ISOLATION_H

#include "llvm/ADT/STLFunctionalExtras.h"
#include "llvm/Support/raw_ostream.h"

namespace ocepp {

/// The stack the work runs on: 128 times Clang's own 8 MiB. Only the pages
/// a deep parse touches are ever allocated.
constexpr unsigned WorkStackBytes = 1u << 30;

/// Runs \p Work on a thread whose stack is \p StackBytes; returns its status.
int runOnLargeStack(llvm::function_ref<int()> Work,
                    unsigned StackBytes = WorkStackBytes);

/// Runs \p Work in a child process and returns its exit status. If the child
/// dies of a signal, says so on \p Err and returns 1; its output file, which
/// is only ever renamed into place at the end, is not there. Where processes
/// cannot be forked, runs \p Work directly.
int runIsolated(llvm::function_ref<int()> Work, llvm::raw_ostream &Err);

} // namespace ocepp

#endif // OCEPP_DRIVER_ISOLATION_H
