//===- OptionsTest.cpp - ocepp's command line -----------------------------===//

#include "ocepp/Driver/Options.h"
#include "ocepp/Basic/Diagnostics.h"

#include <gtest/gtest.h>

using namespace ocepp;

namespace {

struct Parsed {
  Options Opts;
  bool Ok;
  std::string Errors;
};

Parsed parse(std::vector<const char *> Args) {
  Parsed P;
  llvm::raw_string_ostream OS(P.Errors);
  DiagnosticSink Diags(OS);
  P.Ok = parseOptions(Args, P.Opts, Diags);
  OS.flush();
  return P;
}

TEST(Options, JoinedAndSeparateForms) {
  Parsed P = parse({"in.oce", "-o", "out.cpp", "-Ia", "-I", "b", "-DX=1", "-D",
                    "Y", "-UZ", "-std=c++20", "-verify", "--depfile=out.d",
                    "--resource-dir=/r"});
  ASSERT_TRUE(P.Ok) << P.Errors;
  EXPECT_EQ(P.Opts.Inputs, std::vector<std::string>{"in.oce"});
  EXPECT_EQ(P.Opts.Output, "out.cpp");
  EXPECT_EQ(P.Opts.Includes, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(P.Opts.Macros, (std::vector<std::string>{"X=1", "Y", "-UZ"}));
  EXPECT_EQ(P.Opts.Standard, "c++20");
  EXPECT_TRUE(P.Opts.Verify);
  EXPECT_EQ(P.Opts.DepFile, "out.d");
  EXPECT_EQ(P.Opts.ResourceDir, "/r");
}

TEST(Options, EverythingAfterDoubleDashGoesToClang) {
  Parsed P = parse({"in.oce", "--", "-Wall", "-o", "x", "--help"});
  ASSERT_TRUE(P.Ok);
  EXPECT_EQ(P.Opts.ClangArgs,
            (std::vector<std::string>{"-Wall", "-o", "x", "--help"}));
  EXPECT_FALSE(P.Opts.Help);
  EXPECT_TRUE(P.Opts.Output.empty());
}

TEST(Options, OutputDashIsStdout) {
  Parsed P = parse({"in.oce", "-o", "-"});
  ASSERT_TRUE(P.Ok);
  EXPECT_EQ(P.Opts.Output, "-");
}

TEST(Options, EmitIsCppOrDot) {
  EXPECT_EQ(parse({"in.oce"}).Opts.Emit, Options::EmitKind::Cpp);
  EXPECT_EQ(parse({"in.oce", "--emit=dot"}).Opts.Emit, Options::EmitKind::Dot);
  EXPECT_EQ(parse({"--emit=dot", "--emit=cpp"}).Opts.Emit,
            Options::EmitKind::Cpp);
  Parsed P = parse({"in.oce", "--emit=png", "--emit=svg"});
  EXPECT_FALSE(P.Ok);
  EXPECT_NE(P.Errors.find("invalid value 'png' for '--emit=': expected cpp "
                          "or dot"),
            std::string::npos)
      << P.Errors;
  EXPECT_NE(P.Errors.find("'svg'"), std::string::npos) << P.Errors;
}

TEST(Options, DiagnosticsFormatIsTextSarifOrJson) {
  using Format = Options::DiagnosticFormat;
  EXPECT_EQ(parse({"in.oce"}).Opts.Diagnostics, Format::Text);
  EXPECT_EQ(parse({"--diagnostics-format=sarif"}).Opts.Diagnostics,
            Format::Sarif);
  EXPECT_EQ(parse({"--diagnostics-format=json"}).Opts.Diagnostics,
            Format::Json);
  EXPECT_EQ(parse({"--diagnostics-format=json", "--diagnostics-format=text"})
                .Opts.Diagnostics,
            Format::Text);
  Parsed P = parse({"in.oce", "--diagnostics-format=xml"});
  EXPECT_FALSE(P.Ok);
  EXPECT_NE(P.Errors.find("invalid value 'xml' for '--diagnostics-format=': "
                          "expected text, sarif or json"),
            std::string::npos)
      << P.Errors;
}

TEST(Options, DiagnosticsFileNeedsAStructuredFormat) {
  Parsed P = parse(
      {"in.oce", "--diagnostics-format=sarif", "--diagnostics-file=out.sarif"});
  ASSERT_TRUE(P.Ok) << P.Errors;
  EXPECT_EQ(P.Opts.DiagnosticsFile, "out.sarif");
  P = parse({"in.oce", "--diagnostics-file=out.sarif"});
  EXPECT_FALSE(P.Ok);
  EXPECT_NE(P.Errors.find("give --diagnostics-format=sarif or json"),
            std::string::npos)
      << P.Errors;
  P = parse({"in.oce", "-o", "-", "--diagnostics-format=json",
             "--diagnostics-file=-"});
  EXPECT_FALSE(P.Ok);
  EXPECT_NE(P.Errors.find("cannot both go to standard output"),
            std::string::npos)
      << P.Errors;
}

TEST(Options, EveryBadArgumentIsReported) {
  Parsed P = parse({"-frobnicate", "in.oce", "--nope", "-o"});
  EXPECT_FALSE(P.Ok);
  EXPECT_NE(P.Errors.find("unknown argument '-frobnicate'"), std::string::npos);
  EXPECT_NE(P.Errors.find("unknown argument '--nope'"), std::string::npos);
  EXPECT_NE(P.Errors.find("argument '-o' needs a value (<file>)"),
            std::string::npos)
      << P.Errors;
}

TEST(Options, EmptyJoinedValueIsAnError) {
  Parsed P = parse({"in.oce", "-std="});
  EXPECT_FALSE(P.Ok);
  EXPECT_NE(P.Errors.find("'-std=' needs a value"), std::string::npos);
}

TEST(Options, HelpAndVersion) {
  EXPECT_TRUE(parse({"--help"}).Opts.Help);
  EXPECT_TRUE(parse({"-h"}).Opts.Help);
  EXPECT_TRUE(parse({"--version"}).Opts.Version);
  std::string Help;
  llvm::raw_string_ostream OS(Help);
  printHelp(OS);
  OS.flush();
  for (const char *Opt : {"-o <file>", "-I <dir>", "-D <macro>",
                          "-std=", "-verify", "--depfile=", "--resource-dir=",
                          "--diagnostics-format=", "--diagnostics-file=", "--"})
    EXPECT_NE(Help.find(Opt), std::string::npos) << Opt;
}

} // namespace
