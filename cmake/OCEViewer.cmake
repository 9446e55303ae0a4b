# The HTML viewer (viewer/, see docs/viewer.md): at build time esbuild bundles
# its script with three.js, and EmbedViewer.cmake writes that bundle and the
# page template into a C++ source compiled into the runtime, so that
# writeHtmlViewer needs no file at run time (nor does the installed runtime).
# Nothing is downloaded here: scripts/install-deps.sh runs `npm ci` in viewer/.

set(OCE_VIEWER_DIR ${PROJECT_SOURCE_DIR}/viewer)
set(_oce_viewer_fix "run scripts/install-deps.sh, which installs Node.js and \
the viewer's npm packages (npm ci in viewer/)")

find_program(OCE_NODE NAMES node nodejs DOC "Node.js, to bundle the viewer")
if(NOT OCE_NODE)
  message(FATAL_ERROR "OCE: Node.js (node) not found; ${_oce_viewer_fix}")
endif()
foreach(module three esbuild playwright-core)
  if(NOT EXISTS ${OCE_VIEWER_DIR}/node_modules/${module}/package.json)
    message(FATAL_ERROR "OCE: viewer/node_modules/${module} is missing; "
                        "${_oce_viewer_fix}")
  endif()
endforeach()
# npm ci records what it installed in node_modules/.package-lock.json; an
# older one means package-lock.json changed since.
file(TIMESTAMP ${OCE_VIEWER_DIR}/package-lock.json _oce_lock_time "%s" UTC)
file(TIMESTAMP ${OCE_VIEWER_DIR}/node_modules/.package-lock.json
     _oce_installed_time "%s" UTC)
if(NOT _oce_installed_time OR _oce_installed_time LESS _oce_lock_time)
  message(FATAL_ERROR "OCE: viewer/node_modules is older than "
                      "viewer/package-lock.json; ${_oce_viewer_fix}")
endif()
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY
             CMAKE_CONFIGURE_DEPENDS ${OCE_VIEWER_DIR}/package-lock.json)

# Adds the viewer's generated source to \p target.
function(oce_add_viewer_assets target)
  file(GLOB scripts CONFIGURE_DEPENDS ${OCE_VIEWER_DIR}/src/*.js)
  set(bundle ${CMAKE_CURRENT_BINARY_DIR}/viewer/viewer.bundle.js)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/viewer/HtmlViewerAssets.cpp)
  set(page ${OCE_VIEWER_DIR}/src/viewer.html)
  add_custom_command(OUTPUT ${bundle}
    COMMAND ${OCE_NODE} ${OCE_VIEWER_DIR}/bundle.mjs ${bundle}
    DEPENDS ${scripts} ${OCE_VIEWER_DIR}/bundle.mjs
            ${OCE_VIEWER_DIR}/package-lock.json
    COMMENT "Bundling the HTML viewer with esbuild"
    VERBATIM)
  add_custom_command(OUTPUT ${source}
    COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${page} -DSCRIPT=${bundle}
            -DOUTPUT=${source} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedViewer.cmake
    DEPENDS ${bundle} ${page} ${PROJECT_SOURCE_DIR}/cmake/EmbedViewer.cmake
    COMMENT "Embedding the HTML viewer in the runtime"
    VERBATIM)
  target_sources(${target} PRIVATE ${source})
  # The generated source includes the header beside HtmlViewer.cpp.
  set_source_files_properties(${source} PROPERTIES INCLUDE_DIRECTORIES
                              ${CMAKE_CURRENT_SOURCE_DIR}/src/render)
endfunction()
