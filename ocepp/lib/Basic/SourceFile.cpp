//===- SourceFile.cpp - A loaded .oce file and its line table -------------===//

#include "ocepp/Basic/SourceFile.h"

#include <algorithm>

namespace ocepp {

std::vector<unsigned> computeLineStarts(llvm::StringRef Text) {
  std::vector<unsigned> Starts{0};
  for (size_t I = 0, E = Text.size(); I != E; ++I)
    if (Text[I] == '\n' && I + 1 != E)
      Starts.push_back(static_cast<unsigned>(I + 1));
  return Starts;
}

std::string normalizeLoneCarriageReturns(std::string Text) {
  for (size_t I = 0, E = Text.size(); I != E; ++I)
    if (Text[I] == '\r' && (I + 1 == E || Text[I + 1] != '\n'))
      Text[I] = '\n';
  return Text;
}

SourceFile::SourceFile(std::string Name, std::string Text)
    : Name(std::move(Name)), Text(std::move(Text)),
      LineStarts(computeLineStarts(this->Text)) {}

unsigned SourceFile::lineOf(unsigned Offset) const {
  auto It = std::upper_bound(LineStarts.begin(), LineStarts.end(), Offset);
  return static_cast<unsigned>(It - LineStarts.begin());
}

unsigned SourceFile::columnOf(unsigned Offset) const {
  unsigned Start = LineStarts[lineOf(Offset) - 1];
  // A byte-order mark is not part of the first line anyone sees.
  if (Start == 0 && hasByteOrderMark() && Offset >= 3)
    Start = 3;
  return Offset - Start + 1;
}

bool SourceFile::hasByteOrderMark() const {
  return llvm::StringRef(Text).startswith("\xEF\xBB\xBF");
}

llvm::StringRef SourceFile::lineText(unsigned Line) const {
  if (Line == 0 || Line > LineStarts.size())
    return {};
  unsigned Start = LineStarts[Line - 1];
  if (Start == 0 && hasByteOrderMark())
    Start = 3;
  llvm::StringRef Rest = llvm::StringRef(Text).substr(Start);
  llvm::StringRef L = Rest.take_until([](char C) { return C == '\n'; });
  return L.rtrim('\r');
}

} // namespace ocepp
