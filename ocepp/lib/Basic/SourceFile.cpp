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

SourceFile::SourceFile(std::string Name, std::string Text)
    : Name(std::move(Name)), Text(std::move(Text)),
      LineStarts(computeLineStarts(this->Text)) {}

unsigned SourceFile::lineOf(unsigned Offset) const {
  auto It = std::upper_bound(LineStarts.begin(), LineStarts.end(), Offset);
  return static_cast<unsigned>(It - LineStarts.begin());
}

unsigned SourceFile::columnOf(unsigned Offset) const {
  return Offset - LineStarts[lineOf(Offset) - 1] + 1;
}

llvm::StringRef SourceFile::lineText(unsigned Line) const {
  if (Line == 0 || Line > LineStarts.size())
    return {};
  llvm::StringRef Rest = llvm::StringRef(Text).substr(LineStarts[Line - 1]);
  llvm::StringRef L = Rest.take_until([](char C) { return C == '\n'; });
  return L.rtrim('\r');
}

} // namespace ocepp
