//===- Verifier.cpp - -verify: expected diagnostics in comments -----------===//

#include "ocepp/Verify/Verifier.h"
#include "ocepp/Basic/SourceFile.h"

#include "llvm/ADT/StringSwitch.h"

#include <cctype>
#include <optional>

namespace ocepp {

namespace {

// Fatal errors are errors for -verify, as in Clang.
Level normalized(Level L) { return L == Level::Fatal ? Level::Error : L; }

class DirectiveParser {
public:
  DirectiveParser(const SourceFile &File, DiagnosticSink &Diags,
                  VerifyDirectives &Out)
      : File(File), Diags(Diags), Out(Out) {}

  void parseComment(const Token &Tok) {
    llvm::StringRef Text = Tok.spelling(File.text());
    size_t Pos = 0;
    while ((Pos = Text.find("expected-", Pos)) != llvm::StringRef::npos) {
      unsigned Offset = Tok.Begin + static_cast<unsigned>(Pos);
      llvm::StringRef Rest = Text.substr(Pos + 9);
      Pos += 9;
      llvm::StringRef Word = Rest.take_while([](char C) {
        return std::isalpha(static_cast<unsigned char>(C)) || C == '-';
      });
      if (Word == "no-diagnostics") {
        Out.NoDiagnostics = true;
        continue;
      }
      std::optional<Level> L = llvm::StringSwitch<std::optional<Level>>(Word)
                                   .Case("error", Level::Error)
                                   .Case("warning", Level::Warning)
                                   .Case("note", Level::Note)
                                   .Case("remark", Level::Remark)
                                   .Default(std::nullopt);
      if (!L)
        continue; // not a directive ("expected-foo" in prose)
      Rest = Rest.drop_front(Word.size());
      size_t Used = parseDirective(*L, Rest, Offset);
      Pos += Word.size() + Used;
    }
  }

private:
  void malformed(unsigned Offset, const std::string &Why) {
    Diags.report(DiagID::err_verify_bad_directive, &File, Offset, {Why});
    Out.Malformed = true;
  }

  /// Parses "[@loc] [count] {{text}}" after the level word; returns how much
  /// of \p Rest it used.
  size_t parseDirective(Level L, llvm::StringRef Rest, unsigned Offset) {
    llvm::StringRef Start = Rest;
    ExpectedDiagnostic E;
    E.Severity = L;
    E.File = File.name();
    E.DirectiveOffset = Offset;
    unsigned Line = File.lineOf(Offset);
    E.Line = Line;
    if (Rest.consume_front("@")) {
      llvm::StringRef Loc = Rest.take_until(
          [](char C) { return C == ' ' || C == '\t' || C == '{'; });
      Rest = Rest.drop_front(Loc.size());
      if (!parseLocation(Loc, Line, E)) {
        malformed(Offset, "bad location '@" + Loc.str() +
                              "' (use @+N, @-N, @N or @file:N)");
        return Start.size() - Rest.size();
      }
    }
    Rest = Rest.ltrim(" \t");
    llvm::StringRef Digits =
        Rest.take_while([](char C) { return C >= '0' && C <= '9'; });
    if (!Digits.empty()) {
      Digits.getAsInteger(10, E.Count);
      Rest = Rest.drop_front(Digits.size()).ltrim(" \t");
    }
    if (!Rest.consume_front("{{")) {
      malformed(Offset, "expected '{{' after the directive");
      return Start.size() - Rest.size();
    }
    size_t Close = Rest.find("}}");
    if (Close == llvm::StringRef::npos) {
      malformed(Offset, "no closing '}}'");
      return Start.size();
    }
    E.Text = Rest.take_front(Close).str();
    Rest = Rest.drop_front(Close + 2);
    if (E.Count == 0) {
      malformed(Offset, "a count must be at least 1");
      return Start.size() - Rest.size();
    }
    Out.Expected.push_back(std::move(E));
    return Start.size() - Rest.size();
  }

  bool parseLocation(llvm::StringRef Loc, unsigned Line,
                     ExpectedDiagnostic &E) {
    unsigned N = 0;
    if (Loc.consume_front("+")) {
      if (Loc.getAsInteger(10, N))
        return false;
      E.Line = Line + N;
      return true;
    }
    if (Loc.consume_front("-")) {
      if (Loc.getAsInteger(10, N) || N >= Line)
        return false;
      E.Line = Line - N;
      return true;
    }
    size_t Colon = Loc.rfind(':');
    if (Colon != llvm::StringRef::npos) {
      if (Colon == 0 || Loc.substr(Colon + 1).getAsInteger(10, N) || N == 0)
        return false;
      E.File = Loc.take_front(Colon).str();
      E.FileIsSuffix = true;
      E.Line = N;
      return true;
    }
    if (Loc.getAsInteger(10, N) || N == 0)
      return false;
    E.Line = N;
    return true;
  }

  const SourceFile &File;
  DiagnosticSink &Diags;
  VerifyDirectives &Out;
};

bool fileMatches(const ExpectedDiagnostic &E, const std::string &File) {
  if (!E.FileIsSuffix)
    return File == E.File;
  llvm::StringRef F(File);
  return F == E.File || F.endswith("/" + E.File);
}

std::string describe(const Location &L, const std::string &Text) {
  std::string S = "\n  ";
  if (L.isValid())
    S += "File " + L.File + " Line " + std::to_string(L.Line) + ": ";
  else
    S += "(no location): ";
  return S + Text;
}

} // namespace

VerifyDirectives parseVerifyDirectives(const SourceFile &File,
                                       llvm::ArrayRef<Token> Tokens,
                                       DiagnosticSink &Diags) {
  VerifyDirectives Out;
  DirectiveParser P(File, Diags, Out);
  for (const Token &T : Tokens)
    if (T.isComment())
      P.parseComment(T);
  if (Out.NoDiagnostics && !Out.Expected.empty())
    Diags.report(DiagID::err_verify_no_diagnostics_with_directives, nullptr, 0);
  return Out;
}

bool verifyDiagnostics(const VerifyDirectives &Directives,
                       llvm::ArrayRef<Diagnostic> Seen,
                       DiagnosticSink &Report) {
  if (Directives.Expected.empty() && !Directives.NoDiagnostics &&
      !Directives.Malformed) {
    Report.report(DiagID::err_verify_no_directives, nullptr, 0);
    return false;
  }
  std::vector<bool> Used(Seen.size(), false);
  // Per level, in Clang's order: what was expected but not seen.
  std::string Missing[6], Unexpected[6];
  for (const ExpectedDiagnostic &E : Directives.Expected) {
    unsigned Found = 0;
    for (size_t I = 0; I < Seen.size() && Found < E.Count; ++I) {
      const Diagnostic &D = Seen[I];
      if (Used[I] || normalized(D.Severity) != E.Severity ||
          D.Loc.Line != E.Line || !fileMatches(E, D.Loc.File) ||
          D.Message.find(E.Text) == std::string::npos)
        continue;
      Used[I] = true;
      ++Found;
    }
    for (; Found < E.Count; ++Found)
      Missing[static_cast<int>(E.Severity)] +=
          describe({E.File, E.Line, 0}, E.Text);
  }
  for (size_t I = 0; I < Seen.size(); ++I)
    if (!Used[I])
      Unexpected[static_cast<int>(normalized(Seen[I].Severity))] +=
          describe(Seen[I].Loc, Seen[I].Message);

  bool Ok = true;
  for (Level L : {Level::Error, Level::Warning, Level::Remark, Level::Note}) {
    int I = static_cast<int>(L);
    if (!Missing[I].empty()) {
      Report.report(DiagID::err_verify_missing, nullptr, 0,
                    {levelName(L), Missing[I]});
      Ok = false;
    }
    if (!Unexpected[I].empty()) {
      Report.report(DiagID::err_verify_unexpected, nullptr, 0,
                    {levelName(L), Unexpected[I]});
      Ok = false;
    }
  }
  return Ok && !Directives.Malformed;
}

} // namespace ocepp
