//===- StructuredDiagnostics.cpp - What SARIF and JSON lines share --------===//

#include "ocepp/Basic/StructuredDiagnostics.h"

#include "llvm/ADT/StringExtras.h"
#include "llvm/Support/ConvertUTF.h"
#include "llvm/Support/JSON.h"
#include "llvm/Support/Path.h"

namespace ocepp {

std::vector<DiagnosticGroup> groupNotes(llvm::ArrayRef<Diagnostic> Diags) {
  std::vector<DiagnosticGroup> Groups;
  for (const Diagnostic &D : Diags) {
    if (D.Severity == Level::Note && !Groups.empty()) {
      Groups.back().Notes.push_back(&D);
      continue;
    }
    Groups.emplace_back();
    Groups.back().Main = &D;
  }
  return Groups;
}

std::string ruleIdOf(const Diagnostic &D) {
  if (!D.Flag.empty()) {
    // "-Wx", or "-Werror,-Wx" when promoted: the option is the last part.
    llvm::StringRef Flag = D.Flag;
    return Flag.substr(Flag.rfind(',') + 1).str();
  }
  if (!D.Code.empty())
    return D.Code;
  return "clang";
}

std::string jsonText(llvm::StringRef S) {
  if (llvm::json::isUTF8(S))
    return S.str();
  return llvm::json::fixUTF8(S);
}

unsigned codePointColumn(llvm::StringRef Line, unsigned ByteColumn) {
  if (ByteColumn == 0)
    return 0;
  unsigned Bytes = ByteColumn - 1;
  unsigned CodePoints = 0;
  unsigned I = 0;
  while (I < Bytes && I < Line.size()) {
    unsigned Length = llvm::getNumBytesForUTF8(Line[I]);
    const auto *P = reinterpret_cast<const llvm::UTF8 *>(Line.data() + I);
    if (Length == 0 || I + Length > Line.size() ||
        !llvm::isLegalUTF8Sequence(P, P + Length))
      Length = 1;
    I += Length;
    ++CodePoints;
  }
  // Past the end of the line (the end of a line without its newline).
  if (Bytes > I)
    CodePoints += Bytes - I;
  return CodePoints + 1;
}

std::string fileUri(llvm::StringRef Path) {
  llvm::SmallString<256> Slashed(Path);
  llvm::sys::path::native(Slashed, llvm::sys::path::Style::posix);
  const bool Absolute = llvm::sys::path::is_absolute(Path);
  std::string Uri = Absolute ? "file://" : "";
  if (Absolute && !Slashed.startswith("/"))
    Uri += '/'; // C:/dir -> file:///C:/dir
  for (size_t I = 0; I < Slashed.size(); ++I) {
    unsigned char C = static_cast<unsigned char>(Slashed[I]);
    // ':' only in a drive letter: in a relative reference it would read as
    // a scheme.
    bool Drive = Absolute && C == ':' && I == 1;
    if (llvm::isAlnum(C) || C == '-' || C == '.' || C == '_' || C == '~' ||
        C == '/' || Drive)
      Uri += static_cast<char>(C);
    else
      Uri += "%" + llvm::utohexstr(C, /*LowerCase=*/false, /*Width=*/2);
  }
  return Uri;
}

} // namespace ocepp
