//===- PrepassHarness.h - Running stage 1 on a string in a test -*- C++ -*-===//
#ifndef OCEPP_TEST_PREPASSHARNESS_H
#define OCEPP_TEST_PREPASSHARNESS_H

#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Prepass.h"

#include "llvm/Support/raw_ostream.h"

#include <cctype>
#include <string>
#include <utility>
#include <vector>

namespace ocepp::testing {

/// What stage 1 made of a text, and what it said.
struct Read {
  PrepassResult Result;
  unsigned Errors = 0, Warnings = 0;
  std::string Messages;
};

inline Read prepass(const std::string &Text) {
  Read R;
  SourceFile File("test.oce", Text);
  llvm::raw_string_ostream OS(R.Messages);
  DiagnosticSink Diags(OS);
  R.Result = runPrepass(File, Diags, createDefaultLowerings());
  R.Errors = Diags.errorCount();
  R.Warnings = Diags.warningCount();
  return R;
}

/// The words and single punctuation characters of \p Text (offset, length).
inline std::vector<std::pair<size_t, size_t>> words(const std::string &Text) {
  std::vector<std::pair<size_t, size_t>> Words;
  auto Ident = [](char C) {
    return std::isalnum(static_cast<unsigned char>(C)) || C == '_';
  };
  for (size_t I = 0; I < Text.size();) {
    if (std::isspace(static_cast<unsigned char>(Text[I]))) {
      ++I;
      continue;
    }
    size_t J = I + 1;
    if (Ident(Text[I]))
      while (J < Text.size() && Ident(Text[J]))
        ++J;
    Words.push_back({I, J - I});
    I = J;
  }
  return Words;
}

} // namespace ocepp::testing

#endif // OCEPP_TEST_PREPASSHARNESS_H
