//===- SyntaxLoweringFuzzer.cpp - Fuzzing the eventgraph and constraint ---===//
//                                 lowerings
//
// Any bytes through the scanner and the two lowerings of statement-level
// syntax, EventGraphLowering and ConstraintLowering, on their own. Beyond
// not crashing:
//  - success and errors agree; every diagnostic names a place in the input;
//  - the lowered text and its source map agree with the input (FuzzSupport.h);
//  - a text without the words eventgraph or constraint is unchanged;
//  - the lowering keeps the balance of braces and parentheses of the code;
//  - lowering the lowered text again changes nothing and reports nothing
//    (no extension syntax is left behind);
//  - each eventgraph read names itself and its units where they are
//    written, has a start, and its transitions join units it has.
//
//===----------------------------------------------------------------------===//

#include "FuzzSupport.h"

#include "ocepp/Prepass/ConstraintLowering.h"
#include "ocepp/Prepass/EventGraphLowering.h"

#include <cstddef>
#include <cstdint>

using namespace ocepp;
using namespace ocepp::fuzz;

namespace {

std::vector<std::unique_ptr<Lowering>> syntaxLowerings() {
  std::vector<std::unique_ptr<Lowering>> L;
  L.push_back(std::make_unique<EventGraphLowering>());
  L.push_back(std::make_unique<ConstraintLowering>());
  return L;
}

void checkGraph(const SourceFile &File, const EventGraphDecl &G) {
  llvm::StringRef Text = File.text();
  OCE_FUZZ_CHECK(Text.substr(G.Offset).startswith(G.Name) && !G.Name.empty(),
                 "eventgraph '" + G.Name + "' is not written at its offset");
  bool HasStart = false;
  for (const EventGraphUnit &U : G.Units)
    OCE_FUZZ_CHECK(Text.substr(U.Offset).startswith(U.Name) && !U.Name.empty(),
                   "unit '" + U.Name + "' is not written at its offset");
  int Units = static_cast<int>(G.Units.size());
  for (const EventGraphTransition &T : G.Transitions) {
    bool FromOk = T.K == EventGraphTransition::Start
                      ? T.From == EventGraphTransition::StartUnit
                      : T.From >= 0 && T.From < Units;
    bool ToOk =
        T.To == EventGraphTransition::StopUnit || (T.To >= 0 && T.To < Units);
    OCE_FUZZ_CHECK(FromOk && ToOk,
                   "a transition of '" + G.Name + "' from " +
                       std::to_string(T.From) + " to " + std::to_string(T.To) +
                       " in a graph of " + std::to_string(Units) + " units");
    OCE_FUZZ_CHECK(T.Offset < File.size() && T.ToOffset < File.size(),
                   "a transition outside the file");
    HasStart |= T.K == EventGraphTransition::Start;
  }
  OCE_FUZZ_CHECK(HasStart, "eventgraph '" + G.Name + "' has no start");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  SourceFile File = sourceOf(Data, Size);
  PrepassRun First(File, syntaxLowerings());
  const PrepassResult &R = First.Result;
  checkRun(File, First);
  if (!R.Success)
    return 0;
  checkLowered(File, R.Lowered);
  llvm::StringRef Text = File.text();
  if (!Text.contains("eventgraph") && !Text.contains("constraint"))
    OCE_FUZZ_CHECK(R.Lowered.Text == Text, "plain C++ was changed");
  for (const EventGraphDecl &G : R.EventGraphs)
    checkGraph(File, G);

  SourceFile Lowered("lowered.oce", R.Lowered.Text);
  PrepassRun Second(Lowered, syntaxLowerings());
  const PrepassResult &R2 = Second.Result;
  OCE_FUZZ_CHECK(
      balanceOf(Lowered, R2.Tokens) == balanceOf(File, R.Tokens),
      "the lowering changed the balance of braces or parentheses:\n" +
          R.Lowered.Text);
  OCE_FUZZ_CHECK(R2.Success && R2.Lowered.Text == R.Lowered.Text,
                 "lowering the lowered text again changed it: " +
                     Second.messages() + "\n" + R.Lowered.Text);
  return 0;
}
