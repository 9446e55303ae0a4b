//===- SourceMap.cpp - From lowered text back to the .oce -----------------===//

#include "ocepp/Prepass/SourceMap.h"

#include <algorithm>

namespace ocepp {

SourceMap SourceMap::identity(unsigned Size) {
  SourceMap M;
  M.append({0, Size, 0, Size, true});
  return M;
}

const SourceMap::Segment *SourceMap::find(unsigned Out) const {
  if (Segments.empty())
    return nullptr;
  // The last segment starting at or before Out; among empty segments at the
  // same offset (pure deletions) prefer the one with text.
  auto It = std::upper_bound(
      Segments.begin(), Segments.end(), Out,
      [](unsigned O, const Segment &S) { return O < S.OutBegin; });
  if (It == Segments.begin())
    return &Segments.front();
  --It;
  while (It != Segments.begin() && It->OutLength == 0 &&
         std::prev(It)->OutBegin == It->OutBegin)
    --It;
  return &*It;
}

unsigned SourceMap::toOriginal(unsigned Out) const {
  const Segment *S = find(Out);
  if (!S)
    return Out;
  unsigned Delta = Out - S->OutBegin;
  if (S->Verbatim || Delta >= S->OutLength)
    return S->InBegin + std::min(Delta, S->InLength);
  return S->InBegin;
}

bool SourceMap::isVerbatim(unsigned Out) const {
  const Segment *S = find(Out);
  return !S || S->Verbatim;
}

} // namespace ocepp
