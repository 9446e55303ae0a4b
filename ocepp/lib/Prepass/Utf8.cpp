//===- Utf8.cpp - The encoding check of stage 1 ---------------------------===//

#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Prepass.h"

#include "llvm/Support/ConvertUTF.h"
#include "llvm/Support/Format.h"

namespace ocepp {

namespace {
// Past this many, the rest of the file is probably not text at all.
constexpr unsigned MaxEncodingErrors = 20;
} // namespace

bool validateUtf8(const SourceFile &File, DiagnosticSink &Diags) {
  llvm::StringRef T = File.text();
  const auto *Begin = reinterpret_cast<const llvm::UTF8 *>(T.data());
  const auto *End = Begin + T.size();
  const llvm::UTF8 *Cur = Begin;
  unsigned Reported = 0;
  while (!llvm::isLegalUTF8String(&Cur, End)) {
    auto Offset = static_cast<unsigned>(Cur - Begin);
    if (Reported == MaxEncodingErrors) {
      Diags.report(DiagID::err_too_many_errors, &File, Offset);
      return false;
    }
    std::string Hex;
    llvm::raw_string_ostream(Hex) << llvm::format_hex_no_prefix(*Cur, 2, true);
    Diags.report(DiagID::err_invalid_utf8, &File, Offset, {Hex});
    ++Reported;
    // One report per line: go on at the next line.
    size_t NextLine = T.find('\n', Offset);
    if (NextLine == llvm::StringRef::npos)
      break;
    Cur = Begin + NextLine + 1;
  }
  return Reported == 0;
}

} // namespace ocepp
