//===- SourceFile.h - A loaded .oce file and its line table -----*- C++ -*-===//
//
// The original text of the input, kept unchanged for the whole run: the
// pre-pass lowers a copy, and every diagnostic is mapped back to a line and
// column of this text and shows this text's line under it.
//
//===----------------------------------------------------------------------===//
#ifndef OCEPP_BASIC_SOURCEFILE_H
#define OCEPP_BASIC_SOURCEFILE_H

#include "llvm/ADT/StringRef.h"

#include <string>
#include <vector>

namespace ocepp {

class SourceFile {
public:
  /// \p Name is how diagnostics and #line directives name the file (the path
  /// as the user gave it); \p Text is its contents.
  SourceFile(std::string Name, std::string Text);

  const std::string &name() const { return Name; }
  llvm::StringRef text() const { return Text; }
  unsigned size() const { return static_cast<unsigned>(Text.size()); }

  /// 1-based line and byte column of \p Offset (an offset equal to size() is
  /// the end of the last line). Columns of the first line do not count a
  /// UTF-8 byte-order mark.
  unsigned lineOf(unsigned Offset) const;
  unsigned columnOf(unsigned Offset) const;
  bool hasByteOrderMark() const;
  /// The text of 1-based line \p Line, without its line terminator (and
  /// without a byte-order mark).
  llvm::StringRef lineText(unsigned Line) const;
  /// The offset where 1-based line \p Line starts.
  unsigned lineStart(unsigned Line) const { return LineStarts[Line - 1]; }
  unsigned lineCount() const {
    return static_cast<unsigned>(LineStarts.size());
  }

private:
  std::string Name;
  std::string Text;
  std::vector<unsigned> LineStarts;
};

/// Splits \p Text into line-start offsets (after each '\n').
std::vector<unsigned> computeLineStarts(llvm::StringRef Text);

/// \p Text with each CR that no LF follows (an old Mac line end) replaced by
/// LF. Clang ends a line at such a CR; ocepp's stages count LFs, so the file
/// is read this way for both to agree on every line and column.
std::string normalizeLoneCarriageReturns(std::string Text);

} // namespace ocepp

#endif // OCEPP_BASIC_SOURCEFILE_H
