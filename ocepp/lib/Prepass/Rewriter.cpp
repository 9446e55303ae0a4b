//===- Rewriter.cpp - Edits on the original text --------------------------===//

#include "ocepp/Prepass/Rewriter.h"

#include <algorithm>

namespace ocepp {

bool Rewriter::replace(unsigned Begin, unsigned Length, std::string Text) {
  if (Begin > Original.size() || Length > Original.size() - Begin)
    return false;
  auto It =
      std::lower_bound(Edits.begin(), Edits.end(), Begin,
                       [](const Edit &E, unsigned B) { return E.Begin < B; });
  // The neighbours must not overlap [Begin, Begin + Length). Two insertions
  // at one offset are kept in the order they were recorded.
  if (It != Edits.begin()) {
    const Edit &Prev = *std::prev(It);
    if (Prev.Begin + Prev.Length > Begin)
      return false;
  }
  while (It != Edits.end() && It->Begin == Begin && It->Length == 0)
    ++It;
  if (It != Edits.end() && Begin + Length > It->Begin)
    return false;
  Edits.insert(It, Edit{Begin, Length, std::move(Text)});
  return true;
}

LoweredText Rewriter::apply() const {
  LoweredText R;
  unsigned In = 0;
  auto Copy = [&](unsigned Upto) {
    if (Upto > In) {
      R.Map.append({static_cast<unsigned>(R.Text.size()), Upto - In, In,
                    Upto - In, true});
      R.Text.append(Original.data() + In, Upto - In);
      In = Upto;
    }
  };
  for (const Edit &E : Edits) {
    Copy(E.Begin);
    R.Map.append({static_cast<unsigned>(R.Text.size()),
                  static_cast<unsigned>(E.Text.size()), E.Begin, E.Length,
                  false});
    R.Text += E.Text;
    In = E.Begin + E.Length;
  }
  Copy(static_cast<unsigned>(Original.size()));
  if (R.Map.segments().empty())
    R.Map = SourceMap::identity(0);
  return R;
}

} // namespace ocepp
