//===- Rewriter.h - Edits on the original text ------------------*- C++ -*-===//
//
// Lowerings of extension syntax record their edits here against offsets of
// the original .oce; apply() produces the lowered text and its source map.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_REWRITER_H
#define OCEPP_PREPASS_REWRITER_H

#include "ocepp/Prepass/SourceMap.h"

#include "llvm/ADT/StringRef.h"

#include <string>
#include <vector>

namespace ocepp {

struct LoweredText {
  std::string Text;
  SourceMap Map;
};

class Rewriter {
public:
  explicit Rewriter(llvm::StringRef Original) : Original(Original) {}

  /// Replaces [Begin, Begin + Length) of the original with \p Text. Edits
  /// must not overlap; they may be recorded in any order. Returns false (and
  /// records nothing) for an edit that overlaps another or leaves the text.
  bool replace(unsigned Begin, unsigned Length, std::string Text);
  bool insert(unsigned Offset, std::string Text) {
    return replace(Offset, 0, std::move(Text));
  }
  bool remove(unsigned Begin, unsigned Length) {
    return replace(Begin, Length, "");
  }

  bool empty() const { return Edits.empty(); }
  LoweredText apply() const;

private:
  struct Edit {
    unsigned Begin, Length;
    std::string Text;
  };
  llvm::StringRef Original;
  std::vector<Edit> Edits; // sorted by Begin
};

} // namespace ocepp

#endif // OCEPP_PREPASS_REWRITER_H
