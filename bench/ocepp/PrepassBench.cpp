//===- PrepassBench.cpp - Throughput of ocepp's stage 1 -------------------===//
//
// The pre-pass (UTF-8 check, scanner, lowerings, source map) on synthetic
// C++ of growing size: its time must grow linearly with the input.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Prepass.h"

#include <benchmark/benchmark.h>

namespace {

std::string syntheticSource(int64_t Lines) {
  static const char *Block[] = {
      "// A comment with a { brace and a \"quote\n",
      "struct S%d { int a = 1'000; const char *s = \"}{\"; };\n",
      "static const char *R%d = R\"x(raw ) text)x\";\n",
      "int f%d(int x) { return x > 0 ? f%d(x - 1) + 'c' : 0; }\n",
      "#define M%d(a) ((a) * 2)\n",
  };
  std::string S;
  char Line[160];
  for (int64_t I = 0; I < Lines; ++I) {
    int N = static_cast<int>(I);
    snprintf(Line, sizeof(Line), Block[I % 5], N, N);
    S += Line;
  }
  return S;
}

void BM_Prepass(benchmark::State &State) {
  ocepp::SourceFile File("bench.oce", syntheticSource(State.range(0)));
  auto Lowerings = ocepp::createDefaultLowerings();
  std::string Sink;
  llvm::raw_string_ostream OS(Sink);
  for (auto _ : State) {
    ocepp::DiagnosticSink Diags(OS);
    ocepp::PrepassResult R = ocepp::runPrepass(File, Diags, Lowerings);
    benchmark::DoNotOptimize(R.Tokens.data());
    if (!R.Success)
      State.SkipWithError("the pre-pass reported an error");
  }
  State.SetBytesProcessed(State.iterations() * File.size());
  State.SetComplexityN(State.range(0));
}
BENCHMARK(BM_Prepass)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

} // namespace

BENCHMARK_MAIN();
