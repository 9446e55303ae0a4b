//===- HtmlViewerTest.cpp - A recorded run in one HTML page ---------------===//
//
// What writeHtmlViewer writes, as text; test/viewer/ plays a page in
// Chromium.
//
//===----------------------------------------------------------------------===//

#include "oce/render/HtmlViewer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace {

using oce::TimeSeries;
using oce::ViewerOptions;

/// A minimal glTF whose one buffer is a data: URI and whose node's name
/// would end a <script> element if written as it is.
const std::string Gltf =
    R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],)"
    R"( "nodes": [{"name": "a</script><b>"}],)"
    R"( "buffers": [{"byteLength": 4, "uri": "data:application/)"
    R"(octet-stream;base64,AAAAAA=="}]})";

/// x = 2t [m] and v [m/s] at t = 0, 0.5, 1 (its columns are read only here).
TimeSeries series() {
  double T = 0;
  TimeSeries S;
  S.add("x", "m", [&] { return 2 * T; }).add("v", "m/s", [] { return 2.0; });
  for (T = 0; T <= 1; T += 0.5)
    S.record(T);
  return S;
}

std::string page(const std::string &Scene, const TimeSeries *S,
                 const ViewerOptions &Options = {}) {
  std::ostringstream Out;
  oce::writeHtmlViewer(Out, Scene, S, Options);
  return Out.str();
}

size_t count(const std::string &S, const std::string &What) {
  size_t N = 0;
  for (size_t At = S.find(What); At != std::string::npos;
       At = S.find(What, At + 1))
    ++N;
  return N;
}

/// The text of the <script> element with id \p Id.
std::string scriptText(const std::string &Page, const std::string &Id) {
  size_t Open = Page.find("id=\"" + Id + "\">");
  EXPECT_NE(Open, std::string::npos) << Id;
  if (Open == std::string::npos)
    return "";
  size_t Start = Page.find('>', Open) + 1;
  return Page.substr(Start, Page.find("</script>", Start) - Start);
}

TEST(HtmlViewer, HoldsTheSceneTheSeriesAndTheScript) {
  TimeSeries S = series();
  ViewerOptions Options;
  Options.Title = "Run <1> & co";
  Options.PlotColumns = {"v"};
  std::string Html = page(Gltf, &S, Options);

  EXPECT_EQ(Html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(Html.find("<title>Run &lt;1&gt; &amp; co</title>"),
            std::string::npos);
  // The scene, with '<' written as \u003c (the same JSON string).
  std::string Escaped = std::regex_replace(Gltf, std::regex("<"), "\\u003c");
  EXPECT_EQ(scriptText(Html, "oce-gltf"), Escaped);
  // The series as TimeSeries writes its JSON lines.
  std::ostringstream Lines;
  S.writeJsonLines(Lines);
  EXPECT_EQ(scriptText(Html, "oce-series"), Lines.str());
  EXPECT_EQ(scriptText(Html, "oce-options"), R"({"plotColumns": ["v"]})");
  // The viewer's script with three.js (and its licence) in it, and no
  // marker left.
  EXPECT_NE(Html.find("Three.js Authors"), std::string::npos);
  EXPECT_NE(Html.find("oceViewer"), std::string::npos);
  EXPECT_EQ(Html.find("@OCE_"), std::string::npos);
  // Four script elements, each ended once: nothing embedded ends one.
  EXPECT_EQ(count(Html, "<script"), 4u);
  EXPECT_EQ(count(Html, "</script>"), 4u);
}

TEST(HtmlViewer, RefersToNoOtherFile) {
  TimeSeries S = series();
  std::string Html = page(Gltf, &S);
  // No element loads anything: no src or href attribute, no <link>.
  EXPECT_EQ(std::regex_search(Html, std::regex(R"((src|href)\s*=\s*["'])")),
            false);
  EXPECT_EQ(Html.find("<link"), std::string::npos);
  // The only URL is the XHTML namespace three.js creates elements in.
  std::regex Url(R"(https?://[^"'\s)]*)");
  for (auto It = std::sregex_iterator(Html.begin(), Html.end(), Url);
       It != std::sregex_iterator(); ++It)
    EXPECT_EQ(It->str(), "http://www.w3.org/1999/xhtml");
}

TEST(HtmlViewer, ARunWithoutASeries) {
  std::string Html = page(Gltf, nullptr);
  EXPECT_EQ(scriptText(Html, "oce-series"), "");
  EXPECT_NE(Html.find("<title>OCE run</title>"), std::string::npos);
}

TEST(HtmlViewer, RejectsWhatThePageCouldNotShow) {
  TimeSeries S = series();
  ViewerOptions Unknown;
  Unknown.PlotColumns = {"x", "speed"};
  EXPECT_THROW(page(Gltf, &S, Unknown), oce::Error);
  EXPECT_THROW(page(Gltf, nullptr, Unknown), oce::Error);
  // A .gltf whose buffer is another file.
  std::string External = std::regex_replace(Gltf, std::regex("data:[^\"]*"),
                                            std::string("run.bin"));
  try {
    page(External, &S);
    ADD_FAILURE() << "no error for a buffer in another file";
  } catch (const oce::Error &E) {
    EXPECT_NE(std::string(E.what()).find("'run.bin'"), std::string::npos)
        << E.what();
  }
  // A .glb (binary glTF) is not a JSON document.
  EXPECT_THROW(page(std::string("glTF\x02\0\0\0", 8), &S), oce::Error);
}

TEST(HtmlViewer, WritesOneFile) {
  TimeSeries S = series();
  std::string Path = ::testing::TempDir() + "viewer.html";
  oce::writeHtmlViewer(Path, Gltf, &S);
  std::ifstream In(Path, std::ios::binary);
  std::stringstream Text;
  Text << In.rdbuf();
  EXPECT_EQ(Text.str(), page(Gltf, &S));
}

TEST(HtmlViewer, ABadPathIsNamed) {
  TimeSeries S = series();
  std::string Path = ::testing::TempDir() + "no-such-dir/viewer.html";
  try {
    oce::writeHtmlViewer(Path, Gltf, &S);
    ADD_FAILURE() << "no error for " << Path;
  } catch (const oce::Error &E) {
    EXPECT_NE(std::string(E.what()).find("'" + Path + "'"), std::string::npos)
        << E.what();
  }
}

} // namespace
