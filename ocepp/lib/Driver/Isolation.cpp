//===- Isolation.cpp - Keeping a crash in Clang from crashing ocepp -------===//

#include "ocepp/Driver/Isolation.h"

#include "llvm/Config/llvm-config.h"
#include "llvm/Support/thread.h"

#include <cerrno>
#include <cstring>
#include <optional>

#ifdef LLVM_ON_UNIX
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace ocepp {

int runOnLargeStack(llvm::function_ref<int()> Work, unsigned StackBytes) {
  int Status = 1;
  llvm::thread T(std::optional<unsigned>(StackBytes), [&] { Status = Work(); });
  T.join();
  return Status;
}

int runIsolated(llvm::function_ref<int()> Work, llvm::raw_ostream &Err) {
#ifdef LLVM_ON_UNIX
  // Nothing buffered may be written twice, once by each process.
  Err.flush();
  llvm::outs().flush();
  pid_t Child = fork();
  if (Child < 0)
    return Work(); // no process to spare: run unguarded
  if (Child == 0)
    return Work(); // the child's status becomes ocepp's exit status
  int Status = 0;
  while (waitpid(Child, &Status, 0) < 0) {
    if (errno != EINTR) {
      Err << "ocepp: error: lost track of the compiling process: "
          << std::strerror(errno) << "\n";
      return 1;
    }
  }
  if (WIFEXITED(Status))
    return WEXITSTATUS(Status);
  int Signal = WIFSIGNALED(Status) ? WTERMSIG(Status) : 0;
  Err << "ocepp: error: the compilation stopped on signal " << Signal << " ("
      << strsignal(Signal)
      << "); no output was written. Clang's parser recurses once per level "
         "of nesting, and a construct nested hundreds of thousands deep "
         "(template arguments, unary operators) exhausts its stack: nest it "
         "less\n";
  return 1;
#else
  return Work();
#endif
}

} // namespace ocepp
