# The HTML viewer (docs/viewer.md): a small recorded run, written with
# tinygltf into a viewer page, played in a real headless Chromium driven by
# playwright-core (one of the viewer's npm packages). The browser tests run
# Chromium on pages the fixtures (viewer.sample, viewer.sample_page) wrote:
# label "unsanitized", nothing of this tree runs in them, so the sanitized
# run keeps the fixtures and leaves them out (docs/sanitizers.md).
find_package(TinyGLTF CONFIG REQUIRED)
add_executable(oce_viewer_sample WriteViewerSample.cpp)
target_link_libraries(oce_viewer_sample PRIVATE OCE::runtime TinyGLTF::TinyGLTF)

set(_page ${CMAKE_CURRENT_BINARY_DIR}/viewer_sample.html)
add_test(NAME viewer.sample COMMAND oce_viewer_sample ${_page})
set_tests_properties(viewer.sample PROPERTIES FIXTURES_SETUP viewer_page
                                              LABELS viewer)

find_program(OCE_CHROMIUM NAMES chromium chromium-browser REQUIRED
             DOC "Chromium, for the HTML viewer's browser test")
add_test(NAME viewer.browser
         COMMAND ${OCE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_browser.mjs
                 ${OCE_CHROMIUM} ${OCE_VIEWER_DIR} ${_page})
set_tests_properties(viewer.browser PROPERTIES
  FIXTURES_REQUIRED viewer_page LABELS "viewer;viewer.browser;unsanitized"
  TIMEOUT 120)

# A recorded sample in the viewer: the flagship sample's own page, written by
# its --pictures run, loads, plays, and its ball moves on the screen.
set(_sample_dir ${CMAKE_CURRENT_BINARY_DIR}/ball_off_table)
add_test(NAME viewer.sample_page
         COMMAND ball_off_table --pictures=${_sample_dir})
set_tests_properties(viewer.sample_page PROPERTIES
  FIXTURES_SETUP viewer_sample_page LABELS viewer)
add_test(NAME viewer.browser_sample
         COMMAND ${OCE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/sample_browser.mjs
                 ${OCE_CHROMIUM} ${OCE_VIEWER_DIR}
                 ${_sample_dir}/ball_off_table.html)
set_tests_properties(viewer.browser_sample PROPERTIES
  FIXTURES_REQUIRED viewer_sample_page
  LABELS "viewer;viewer.browser;unsanitized" TIMEOUT 120)
