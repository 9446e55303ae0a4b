//===- HtmlViewer.cpp - A recorded run in one HTML page -------------------===//

#include "oce/render/HtmlViewer.h"

#include "HtmlViewerAssets.h"
#include "JsonString.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace oce {

namespace {

/// Text for an HTML element's content.
std::string htmlEscaped(const std::string &S) {
  std::string E;
  for (char C : S) {
    switch (C) {
    case '&':
      E += "&amp;";
      break;
    case '<':
      E += "&lt;";
      break;
    case '>':
      E += "&gt;";
      break;
    case '"':
      E += "&quot;";
      break;
    default:
      E += C;
    }
  }
  return E;
}

/// JSON for the content of a <script> element: '<' only appears in JSON
/// inside strings, where \u003c means the same, and without it nothing in
/// the JSON can end the element ("</script>") or open a comment ("<!--").
void writeScriptSafe(std::ostream &Out, const std::string &Json) {
  size_t From = 0;
  for (size_t At; (At = Json.find('<', From)) != std::string::npos;
       From = At + 1)
    Out.write(Json.data() + From, At - From) << "\\u003c";
  Out.write(Json.data() + From, Json.size() - From);
}

/// The string value after the key at \p KeyEnd (just past its closing
/// quote), or "" if the key's value is not a string: a key's name followed
/// by ':' is a key, not a value that happens to read "uri".
std::string stringValueAfter(const std::string &Json, size_t KeyEnd) {
  size_t I = KeyEnd;
  auto SkipSpace = [&] {
    while (I < Json.size() && std::isspace(static_cast<unsigned char>(Json[I])))
      ++I;
  };
  SkipSpace();
  if (I >= Json.size() || Json[I] != ':')
    return "";
  ++I;
  SkipSpace();
  if (I >= Json.size() || Json[I] != '"')
    return "";
  size_t End = Json.find('"', I + 1);
  return Json.substr(I + 1, End == std::string::npos ? End : End - I - 1);
}

/// The page shows the scene with nothing else than the page: a .gltf that
/// refers to a .bin or an image file would not load from it.
void checkSelfContained(const std::string &GltfJson) {
  size_t First = GltfJson.find_first_not_of(" \t\r\n");
  if (First == std::string::npos || GltfJson[First] != '{')
    throw Error("writeHtmlViewer: the scene is not a glTF JSON document "
                "(a .gltf, not a .glb)");
  const std::string Key = "\"uri\"";
  for (size_t At = GltfJson.find(Key); At != std::string::npos;
       At = GltfJson.find(Key, At + Key.size())) {
    std::string Uri = stringValueAfter(GltfJson, At + Key.size());
    if (!Uri.empty() && Uri.rfind("data:", 0) != 0)
      throw Error("writeHtmlViewer: the scene refers to the file '" + Uri +
                  "'; embed its buffers and images as data: URIs");
  }
}

void checkPlotColumns(const TimeSeries *Series, const ViewerOptions &Options) {
  for (const std::string &Name : Options.PlotColumns) {
    bool Known = Series &&
                 std::any_of(Series->columns().begin(), Series->columns().end(),
                             [&](const auto &C) { return C.Name == Name; });
    if (!Known)
      throw Error("writeHtmlViewer: no column '" + Name + "' to plot in " +
                  (Series ? "the series" : "a run without a series"));
  }
}

std::string optionsJson(const ViewerOptions &Options) {
  std::string J = "{\"plotColumns\": [";
  for (size_t I = 0; I < Options.PlotColumns.size(); ++I)
    J += (I ? ", " : "") + jsonString(Options.PlotColumns[I]);
  return J + "]}";
}

/// Writes what the template's marker @Name@ stands for; false if it is not
/// a marker.
bool writeMarker(std::ostream &Out, std::string_view Name,
                 const std::string &GltfJson, const TimeSeries *Series,
                 const ViewerOptions &Options) {
  if (Name == "TITLE") {
    Out << htmlEscaped(Options.Title.empty() ? "OCE run" : Options.Title);
  } else if (Name == "GLTF") {
    writeScriptSafe(Out, GltfJson);
  } else if (Name == "SERIES") {
    if (Series) {
      std::ostringstream Lines;
      Series->writeJsonLines(Lines);
      writeScriptSafe(Out, Lines.str());
    }
  } else if (Name == "OPTIONS") {
    writeScriptSafe(Out, optionsJson(Options));
  } else if (Name == "SCRIPT") {
    // Bundled with esbuild, which writes "</script" in strings escaped;
    // EmbedViewer.cmake checks it.
    Out << viewer_assets::Script;
  } else {
    return false;
  }
  return true;
}

/// The template with every @OCE_NAME@ replaced.
void writePage(std::ostream &Out, const std::string &GltfJson,
               const TimeSeries *Series, const ViewerOptions &Options) {
  const std::string_view Page = viewer_assets::PageTemplate;
  const std::string_view Prefix = "@OCE_";
  size_t From = 0;
  for (size_t At; (At = Page.find(Prefix, From)) != std::string_view::npos;) {
    Out << Page.substr(From, At - From);
    size_t NameStart = At + Prefix.size();
    size_t End = Page.find('@', NameStart);
    if (End != std::string_view::npos &&
        writeMarker(Out, Page.substr(NameStart, End - NameStart), GltfJson,
                    Series, Options)) {
      From = End + 1;
    } else {
      Out << Prefix;
      From = NameStart;
    }
  }
  Out << Page.substr(From);
}

} // namespace

void writeHtmlViewer(std::ostream &Out, const std::string &GltfJson,
                     const TimeSeries *Series, const ViewerOptions &Options) {
  checkSelfContained(GltfJson);
  checkPlotColumns(Series, Options);
  writePage(Out, GltfJson, Series, Options);
}

void writeHtmlViewer(const std::string &Path, const std::string &GltfJson,
                     const TimeSeries *Series, const ViewerOptions &Options) {
  // Checked first: no file is left behind for a scene that cannot be shown.
  checkSelfContained(GltfJson);
  checkPlotColumns(Series, Options);
  std::ofstream Out(Path, std::ios::binary);
  if (!Out)
    throw Error("writeHtmlViewer: cannot write '" + Path + "'");
  writePage(Out, GltfJson, Series, Options);
  Out.flush();
  if (!Out)
    throw Error("writeHtmlViewer: writing '" + Path + "' failed");
}

} // namespace oce
