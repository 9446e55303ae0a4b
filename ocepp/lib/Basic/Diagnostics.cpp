//===- Diagnostics.cpp - Diagnostics in Clang's form ----------------------===//

#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"

#include "llvm/Support/ConvertUTF.h"
#include "llvm/Support/FormatVariadic.h"

namespace ocepp {

namespace {
struct DiagInfo {
  Level Severity;
  const char *Text;
  const char *Name;
};

const DiagInfo DiagTable[] = {
#define DIAG(ID, LEVEL, TEXT) {Level::LEVEL, TEXT, #ID},
#include "ocepp/Basic/DiagnosticKinds.def"
};

// Shows a source line as Clang does: tabs expanded to 8-column stops, and
// bytes that are not printable text (control bytes, invalid UTF-8) as <XX>.
// Sets CaretColumn to the 0-based display column of byte column Column.
std::string displayLine(llvm::StringRef Line, unsigned Column,
                        unsigned &CaretColumn) {
  std::string Out;
  unsigned Width = 0;
  CaretColumn = 0;
  bool CaretSet = false;
  for (unsigned I = 0; I < Line.size();) {
    if (!CaretSet && I + 1 >= Column) {
      CaretColumn = Width;
      CaretSet = true;
    }
    unsigned char C = static_cast<unsigned char>(Line[I]);
    if (C == '\t') {
      unsigned Spaces = 8 - Width % 8;
      Out.append(Spaces, ' ');
      Width += Spaces;
      ++I;
      continue;
    }
    unsigned Length = 1;
    if (C >= 0x80) {
      Length = llvm::getNumBytesForUTF8(C);
      const auto *P = reinterpret_cast<const llvm::UTF8 *>(Line.data() + I);
      if (I + Length > Line.size() || !llvm::isLegalUTF8Sequence(P, P + Length))
        Length = 0;
    } else if (C < 0x20 || C == 0x7F) {
      Length = 0;
    }
    if (Length == 0) {
      Out += llvm::formatv("<{0:X-2}>", static_cast<unsigned>(C)).str();
      Width += 4;
      ++I;
      continue;
    }
    Out.append(Line.data() + I, Length);
    ++Width; // one column per character (no wide glyphs)
    I += Length;
  }
  if (!CaretSet)
    CaretColumn = Width + (Column - 1 - static_cast<unsigned>(Line.size()));
  return Out;
}
} // namespace

const char *levelName(Level L) {
  switch (L) {
  case Level::Ignored:
    return "ignored";
  case Level::Note:
    return "note";
  case Level::Remark:
    return "remark";
  case Level::Warning:
    return "warning";
  case Level::Error:
    return "error";
  case Level::Fatal:
    return "fatal error";
  }
  return "error";
}

std::string DiagnosticSink::format(DiagID ID,
                                   llvm::ArrayRef<std::string> Args) {
  llvm::StringRef Text = DiagTable[static_cast<unsigned>(ID)].Text;
  std::string Out;
  for (size_t I = 0; I < Text.size(); ++I) {
    if (Text[I] == '%' && I + 1 < Text.size() && Text[I + 1] >= '0' &&
        Text[I + 1] <= '9') {
      unsigned N = static_cast<unsigned>(Text[I + 1] - '0');
      if (N < Args.size())
        Out += Args[N];
      ++I;
      continue;
    }
    Out.push_back(Text[I]);
  }
  return Out;
}

Level DiagnosticSink::levelOf(DiagID ID) {
  return DiagTable[static_cast<unsigned>(ID)].Severity;
}

const char *DiagnosticSink::nameOf(DiagID ID) {
  return DiagTable[static_cast<unsigned>(ID)].Name;
}

Diagnostic makeDiagnostic(Level L, const SourceFile &File, unsigned Offset,
                          std::string Message) {
  Diagnostic D;
  D.Severity = L;
  D.Message = std::move(Message);
  D.Loc.File = File.name();
  D.Loc.Line = File.lineOf(Offset);
  D.Loc.Column = File.columnOf(Offset);
  D.SourceLine = File.lineText(D.Loc.Line).str();
  return D;
}

void DiagnosticSink::report(Diagnostic D) {
  if (D.Severity == Level::Ignored)
    return;
  if (D.Severity >= Level::Error)
    ++Errors;
  else if (D.Severity == Level::Warning)
    ++Warnings;
  if (!Buffering)
    print(D);
  All.push_back(std::move(D));
}

void DiagnosticSink::report(DiagID ID, const SourceFile *File, unsigned Offset,
                            llvm::ArrayRef<std::string> Args) {
  Diagnostic D;
  if (File) {
    D = makeDiagnostic(levelOf(ID), *File, Offset, format(ID, Args));
  } else {
    D.Severity = levelOf(ID);
    D.Message = format(ID, Args);
  }
  D.Code = nameOf(ID);
  report(std::move(D));
}

void DiagnosticSink::print(const Diagnostic &D) {
  if (D.Severity != Level::Note && D.IncludeStack != LastIncludeStack) {
    for (auto It = D.IncludeStack.rbegin(); It != D.IncludeStack.rend(); ++It)
      OS << "In file included from " << It->File << ':' << It->Line << ":\n";
    LastIncludeStack = D.IncludeStack;
  }
  if (D.Loc.isValid()) {
    OS << D.Loc.File << ':' << D.Loc.Line << ':';
    if (D.Loc.Column)
      OS << D.Loc.Column << ':';
    OS << ' ';
  } else {
    OS << "ocepp: ";
  }
  OS << levelName(D.Severity) << ": " << D.Message;
  if (!D.Flag.empty())
    OS << " [" << D.Flag << ']';
  OS << '\n';
  if (D.Loc.isValid() && D.Loc.Column && !D.SourceLine.empty()) {
    unsigned Caret;
    OS << displayLine(D.SourceLine, D.Loc.Column, Caret) << '\n';
    OS << std::string(Caret, ' ') << "^\n";
  }
  OS.flush();
}

void DiagnosticSink::printSummary() const {
  if (!Errors && !Warnings)
    return;
  if (Warnings)
    OS << Warnings << (Warnings == 1 ? " warning" : " warnings");
  if (Warnings && Errors)
    OS << " and ";
  if (Errors)
    OS << Errors << (Errors == 1 ? " error" : " errors");
  OS << " generated.\n";
  OS.flush();
}

} // namespace ocepp
