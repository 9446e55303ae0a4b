//===- SourceMap.h - From lowered text back to the .oce ---------*- C++ -*-===//
//
// The pre-pass replaces extension syntax with plain C++ and copies everything
// else verbatim. The source map records that as segments, so that an offset
// in the lowered text (where Clang reports) maps back to an offset in the
// original .oce: exactly inside copied text, and to the start of the original
// construct inside replaced text.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_PREPASS_SOURCEMAP_H
#define OCEPP_PREPASS_SOURCEMAP_H

#include "llvm/ADT/ArrayRef.h"

#include <string>
#include <vector>

namespace ocepp {

class SourceMap {
public:
  struct Segment {
    unsigned OutBegin;  ///< where the segment starts in the lowered text
    unsigned OutLength; ///< its length there
    unsigned InBegin;   ///< where the text it came from starts in the .oce
    unsigned InLength;  ///< the length of that text
    bool Verbatim;      ///< copied unchanged (then OutLength == InLength)
  };

  /// The identity map of a text of \p Size bytes.
  static SourceMap identity(unsigned Size);

  void append(const Segment &S) { Segments.push_back(S); }
  llvm::ArrayRef<Segment> segments() const { return Segments; }

  /// The .oce offset that lowered offset \p Out came from.
  unsigned toOriginal(unsigned Out) const;
  /// True when lowered offset \p Out lies in copied (not generated) text.
  bool isVerbatim(unsigned Out) const;

private:
  const Segment *find(unsigned Out) const;
  std::vector<Segment> Segments;
};

} // namespace ocepp

#endif // OCEPP_PREPASS_SOURCEMAP_H
