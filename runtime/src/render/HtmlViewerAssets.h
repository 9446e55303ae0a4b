//===- HtmlViewerAssets.h - The HTML viewer's page and script ---*- C++ -*-===//
//
// Defined in a source generated at build time (cmake/EmbedViewer.cmake) from
// viewer/: the page template with its @OCE_NAME@ markers, and the viewer's
// script bundled with three.js by esbuild.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_HTMLVIEWERASSETS_H
#define OCE_RENDER_HTMLVIEWERASSETS_H

#include <string_view>

namespace oce::viewer_assets {

/// viewer/src/viewer.html.
extern const std::string_view PageTemplate;
/// viewer/src/main.js and what it imports, one minified script.
extern const std::string_view Script;

} // namespace oce::viewer_assets

#endif // OCE_RENDER_HTMLVIEWERASSETS_H
