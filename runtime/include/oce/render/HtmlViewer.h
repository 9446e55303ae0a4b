//===- oce/render/HtmlViewer.h - A recorded run in an HTML page -*- C++ -*-===//
//
// Seeing results interactively (thesis §7.2.6): one self-contained HTML file
// that plays a run's animated glTF scene with play/pause, a scrub slider and
// a loop, views it through the file's camera or a free orbit camera, and
// plots chosen columns of the run's TimeSeries with a cursor at the current
// time:
//
//   oce::ViewerOptions options;
//   options.Title = "Bouncing ball";
//   options.PlotColumns = {"height"};
//   oce::writeHtmlViewer("run.html", gltfJson, &series, options);
//
// The page needs no network and no other file: three.js and the viewer's
// script (viewer/ at the repository's root, bundled when the runtime is
// built) are in it, as are the scene and the series. See docs/viewer.md.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_HTMLVIEWER_H
#define OCE_RENDER_HTMLVIEWER_H

#include "oce/render/TimeSeries.h"

#include <ostream>
#include <string>
#include <vector>

namespace oce {

struct ViewerOptions {
  /// The page's title and heading.
  std::string Title;
  /// The columns plotted at first (the others can be chosen on the page);
  /// empty: the first column.
  std::vector<std::string> PlotColumns;
};

/// Writes one self-contained HTML file (no network, no other files) that
/// plays the animated glTF 2.0 scene \p GltfJson — a .gltf JSON document
/// whose buffers and images are embedded as data: URIs — and plots the
/// columns of \p Series (may be null: no plot) over time. An Error if the
/// scene is not a JSON document, refers to another file, or a plotted
/// column is not one of the series'.
void writeHtmlViewer(std::ostream &Out, const std::string &GltfJson,
                     const TimeSeries *Series,
                     const ViewerOptions &Options = {});
/// To the file \p Path; an Error names it if it cannot be written.
void writeHtmlViewer(const std::string &Path, const std::string &GltfJson,
                     const TimeSeries *Series,
                     const ViewerOptions &Options = {});

} // namespace oce

#endif // OCE_RENDER_HTMLVIEWER_H
