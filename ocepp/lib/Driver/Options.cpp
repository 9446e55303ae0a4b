//===- Options.cpp - ocepp's command line ---------------------------------===//

#include "ocepp/Driver/Options.h"
#include "ocepp/Basic/Diagnostics.h"

#include "llvm/ADT/StringRef.h"

namespace ocepp {

namespace {

enum class OptID {
#define OPTION(ID, SPELLING, ALIAS, KIND, METAVAR, HELP) ID,
#include "ocepp/Driver/Options.def"
};

enum class Kind { Flag, Separate, Joined, JoinedOrSeparate };

struct OptInfo {
  OptID ID;
  const char *Spelling;
  const char *Alias;
  Kind K;
  const char *MetaVar;
  const char *Help;
};

const OptInfo OptTable[] = {
#define OPTION(ID, SPELLING, ALIAS, KIND, METAVAR, HELP)                       \
  {OptID::ID, SPELLING, ALIAS, Kind::KIND, METAVAR, HELP},
#include "ocepp/Driver/Options.def"
};

/// Sets \p Opts from one option. For a value it does not take: what it
/// takes ("cpp or dot"), else "".
std::string apply(OptID ID, llvm::StringRef Value, Options &Opts) {
  switch (ID) {
  case OptID::Output:
    Opts.Output = Value.str();
    break;
  case OptID::Include:
    Opts.Includes.push_back(Value.str());
    break;
  case OptID::Define:
    Opts.Macros.push_back(Value.str());
    break;
  case OptID::Undefine:
    Opts.Macros.push_back("-U" + Value.str());
    break;
  case OptID::Std:
    Opts.Standard = Value.str();
    break;
  case OptID::Verify:
    Opts.Verify = true;
    break;
  case OptID::DimStrict:
    Opts.DimStrict = true;
    break;
  case OptID::DepFile:
    Opts.DepFile = Value.str();
    break;
  case OptID::ResourceDir:
    Opts.ResourceDir = Value.str();
    break;
  case OptID::Emit:
    if (Value == "cpp")
      Opts.Emit = Options::EmitKind::Cpp;
    else if (Value == "dot")
      Opts.Emit = Options::EmitKind::Dot;
    else
      return "cpp or dot";
    break;
  case OptID::DiagnosticsFormat:
    if (Value == "text")
      Opts.Diagnostics = Options::DiagnosticFormat::Text;
    else if (Value == "sarif")
      Opts.Diagnostics = Options::DiagnosticFormat::Sarif;
    else if (Value == "json")
      Opts.Diagnostics = Options::DiagnosticFormat::Json;
    else
      return "text, sarif or json";
    break;
  case OptID::DiagnosticsFile:
    Opts.DiagnosticsFile = Value.str();
    break;
  case OptID::PrepassOnly:
    Opts.PrepassOnly = true;
    break;
  case OptID::NoLineDirectives:
    Opts.LineDirectives = false;
    break;
  case OptID::Help:
    Opts.Help = true;
    break;
  case OptID::Version:
    Opts.Version = true;
    break;
  }
  return "";
}

/// Matches \p Arg against \p O: how many of the following arguments the
/// option consumes (0 or 1), or -1 for no match. Sets \p Value.
int match(const OptInfo &O, llvm::StringRef Arg, llvm::StringRef &Value) {
  for (llvm::StringRef S : {O.Spelling, O.Alias}) {
    if (S.empty())
      continue;
    switch (O.K) {
    case Kind::Flag:
      if (Arg == S)
        return 0;
      break;
    case Kind::Separate:
      if (Arg == S)
        return 1;
      break;
    case Kind::Joined:
      if (Arg.startswith(S)) {
        Value = Arg.drop_front(S.size());
        return 0;
      }
      break;
    case Kind::JoinedOrSeparate:
      if (Arg == S)
        return 1;
      if (Arg.startswith(S)) {
        Value = Arg.drop_front(S.size());
        return 0;
      }
      break;
    }
  }
  return -1;
}

} // namespace

bool parseOptions(llvm::ArrayRef<const char *> Args, Options &Opts,
                  DiagnosticSink &Diags) {
  bool Ok = true;
  for (size_t I = 0; I < Args.size(); ++I) {
    llvm::StringRef Arg = Args[I];
    if (Arg == "--") {
      Opts.ClangArgs.assign(Args.begin() + I + 1, Args.end());
      break;
    }
    if (Arg == "-" || !Arg.startswith("-")) {
      Opts.Inputs.push_back(Arg.str());
      continue;
    }
    bool Matched = false;
    for (const OptInfo &O : OptTable) {
      llvm::StringRef Value;
      int Takes = match(O, Arg, Value);
      if (Takes < 0)
        continue;
      Matched = true;
      if (Takes == 1) {
        if (I + 1 == Args.size()) {
          Diags.report(DiagID::err_missing_argument_value, nullptr, 0,
                       {Arg.str(), O.MetaVar});
          Ok = false;
          break;
        }
        Value = Args[++I];
      }
      if (O.K != Kind::Flag && Value.empty()) {
        Diags.report(DiagID::err_missing_argument_value, nullptr, 0,
                     {Arg.str(), O.MetaVar});
        Ok = false;
        break;
      }
      std::string Expected = apply(O.ID, Value, Opts);
      if (!Expected.empty()) {
        Diags.report(DiagID::err_bad_argument_value, nullptr, 0,
                     {Value.str(), O.Spelling, Expected});
        Ok = false;
      }
      break;
    }
    if (!Matched) {
      Diags.report(DiagID::err_unknown_argument, nullptr, 0, {Arg.str()});
      Ok = false;
    }
  }
  if (!Opts.DiagnosticsFile.empty() &&
      Opts.Diagnostics == Options::DiagnosticFormat::Text) {
    Diags.report(DiagID::err_diagnostics_file_needs_format, nullptr, 0);
    Ok = false;
  }
  if (Opts.DiagnosticsFile == "-" && Opts.Output == "-") {
    Diags.report(DiagID::err_both_to_stdout, nullptr, 0);
    Ok = false;
  }
  return Ok;
}

void printHelp(llvm::raw_ostream &OS) {
  OS << "OVERVIEW: ocepp, the OCE compiler: translates a .oce file (C++ with "
        "OCE's extensions)\n          into plain C++ with #line directives "
        "back to the .oce\n\n"
        "USAGE: ocepp [options] <file.oce> [-o <file.cpp>] [-- <clang "
        "arguments>]\n\nOPTIONS:\n";
  for (const OptInfo &O : OptTable) {
    std::string Left = std::string("  ") + O.Spelling;
    if (*O.MetaVar)
      Left += (O.K == Kind::Joined ? "" : " ") + std::string(O.MetaVar);
    if (*O.Alias)
      Left += std::string(", ") + O.Alias;
    OS << Left;
    if (Left.size() < 28)
      OS.indent(28 - Left.size());
    else
      OS << "\n" << std::string(28, ' ');
    OS << O.Help << '\n';
  }
  OS << "  --" << std::string(24, ' ')
     << "Pass every following argument to Clang unchanged\n"
     << "\nExit status: 0 on success, 1 on any error.\n";
}

} // namespace ocepp
