//===- PrepassFuzzer.cpp - Fuzzing stage 1, the dialect pre-pass ----------===//
//
// Any bytes through every lowering, as ocepp runs them. Beyond not crashing:
//  - a pre-pass that failed reported an error, and one that succeeded none;
//  - every diagnostic names a line and column of the input;
//  - the tokens are in order and inside the input;
//  - the lowered text and its source map agree with the input, and the
//    user's text stays on its line in the emitted C++ (FuzzSupport.h);
//  - a text without extension words (nor a byte-order mark) is unchanged;
//  - the pre-pass is deterministic.
//
//===----------------------------------------------------------------------===//

#include "FuzzSupport.h"

#include <cstddef>
#include <cstdint>

using namespace ocepp;
using namespace ocepp::fuzz;

namespace {

bool mentionsExtensions(llvm::StringRef Text) {
  return Text.contains("dimension") || Text.contains("eventgraph") ||
         Text.contains("constraint") || Text.startswith("\xEF\xBB\xBF");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  SourceFile File = sourceOf(Data, Size);
  PrepassRun First(File, createDefaultLowerings());
  const PrepassResult &R = First.Result;
  checkRun(File, First);
  checkTokens(File, R.Tokens);
  if (!R.Success)
    return 0;
  checkLowered(File, R.Lowered);
  if (!mentionsExtensions(File.text()))
    OCE_FUZZ_CHECK(R.Lowered.Text == File.text(),
                   "plain C++ was changed by the pre-pass");

  PrepassRun Second(File, createDefaultLowerings());
  OCE_FUZZ_CHECK(Second.Result.Lowered.Text == R.Lowered.Text &&
                     Second.messages() == First.messages(),
                 "two runs of the pre-pass differ");
  return 0;
}
