//===- LocationMapper.cpp - Clang locations to .oce locations -------------===//

#include "ocepp/Frontend/LocationMapper.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/SourceMap.h"

#include "clang/Basic/SourceManager.h"
#include "llvm/Support/MemoryBuffer.h"

namespace ocepp {

bool LocationMapper::isMainFile(clang::FileID FID,
                                const clang::SourceManager &SM) const {
  if (FID.isInvalid())
    return false;
  if (FID == SM.getMainFileID())
    return true;
  // The .oce file included again (an include cycle) is read from the same
  // lowered buffer, so its offsets go through the source map too.
  const clang::FileEntry *Main = SM.getFileEntryForID(SM.getMainFileID());
  return Main && SM.getFileEntryForID(FID) == Main;
}

Location LocationMapper::locate(clang::SourceLocation Loc,
                                const clang::SourceManager &SM) const {
  Location L;
  if (Loc.isInvalid())
    return L;
  clang::SourceLocation FileLoc = SM.getFileLoc(Loc);
  clang::FileID FID = SM.getFileID(FileLoc);
  if (isMainFile(FID, SM)) {
    unsigned Offset = Map.toOriginal(SM.getFileOffset(FileLoc));
    L.File = Original.name();
    L.Line = Original.lineOf(Offset);
    L.Column = Original.columnOf(Offset);
    return L;
  }
  clang::PresumedLoc P = SM.getPresumedLoc(FileLoc);
  if (P.isInvalid())
    return L;
  L.File = P.getFilename();
  L.Line = P.getLine();
  L.Column = P.getColumn();
  return L;
}

const SourceFile *LocationMapper::writtenFile(const std::string &Name) const {
  auto It = WrittenFiles.find(Name);
  if (It != WrittenFiles.end())
    return It->second.get();
  std::unique_ptr<SourceFile> &F = WrittenFiles[Name];
  auto Buffer = llvm::MemoryBuffer::getFile(Name, /*IsText=*/false,
                                            /*RequiresNullTerminator=*/false);
  if (Buffer)
    F = std::make_unique<SourceFile>(Name, (*Buffer)->getBuffer().str());
  return F.get();
}

void LocationMapper::showWrittenLine(Diagnostic &D) const {
  const SourceFile *F = writtenFile(D.Loc.File);
  if (!F || D.Loc.Line > F->lineCount())
    return;
  llvm::StringRef Written = F->lineText(D.Loc.Line);
  llvm::StringRef Generated = D.SourceLine;
  // A generated line is the written one with (usually) one construct
  // lowered: the same prefix and suffix around a changed middle. A column in
  // the prefix or the suffix maps exactly; one in the middle maps to the
  // start of the written construct.
  size_t Prefix = 0;
  while (Prefix < Written.size() && Prefix < Generated.size() &&
         Written[Prefix] == Generated[Prefix])
    ++Prefix;
  size_t Suffix = 0;
  while (Suffix < Written.size() - Prefix &&
         Suffix < Generated.size() - Prefix &&
         Written[Written.size() - 1 - Suffix] ==
             Generated[Generated.size() - 1 - Suffix])
    ++Suffix;
  size_t Col = D.Loc.Column - 1;
  if (Col >= Prefix) {
    if (Col >= Generated.size() - Suffix && Col <= Generated.size())
      Col = Col - Generated.size() + Written.size();
    else
      Col = Prefix;
  }
  D.SourceLine = Written.str();
  D.Loc.Column = static_cast<unsigned>(Col) + 1;
}

void LocationMapper::fill(Diagnostic &D, clang::SourceLocation Loc,
                          const clang::SourceManager &SM) const {
  D.Loc = locate(Loc, SM);
  if (!D.Loc.isValid())
    return;
  clang::SourceLocation FileLoc = SM.getFileLoc(Loc);
  clang::FileID FID = SM.getFileID(FileLoc);
  if (isMainFile(FID, SM)) {
    D.SourceLine = Original.lineText(D.Loc.Line).str();
  } else {
    bool Invalid = false;
    llvm::StringRef Buffer = SM.getBufferData(FID, &Invalid);
    if (!Invalid) {
      unsigned Offset = SM.getFileOffset(FileLoc);
      size_t Start = Buffer.rfind('\n', Offset == 0 ? 0 : Offset - 1);
      Start = (Start == llvm::StringRef::npos || Offset == 0) ? 0 : Start + 1;
      llvm::StringRef Line =
          Buffer.substr(Start).take_until([](char C) { return C == '\n'; });
      D.SourceLine = Line.rtrim('\r').str();
      // The caret goes under the spelled column even if #line renamed it.
      D.Loc.Column = Offset - static_cast<unsigned>(Start) + 1;
      const clang::FileEntry *Entry = SM.getFileEntryForID(FID);
      if (Entry && Entry->getName() != D.Loc.File)
        showWrittenLine(D);
    }
  }
  D.IncludeStack.clear();
  for (clang::SourceLocation Inc = SM.getIncludeLoc(FID); Inc.isValid();
       Inc = SM.getIncludeLoc(SM.getFileID(Inc))) {
    Location IL = locate(Inc, SM);
    if (!IL.isValid())
      break;
    IL.Column = 0;
    D.IncludeStack.push_back(IL);
  }
}

} // namespace ocepp
