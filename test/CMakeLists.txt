# Tests: GoogleTest unit tests of the runtime and of ocepp's stages, lit tests
# of ocepp (FileCheck and -verify), third-party C++ passed through ocepp, the
# installed CMake package, the HTML viewer in Chromium, and the samples (in
# samples/).
include(GoogleTest)

add_subdirectory(unit)

# lit: the tool paths are written into lit.site.cfg.py at configure time.
set(OCEPP_PATH $<TARGET_FILE:ocepp>)
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _eigen_inc 0 OCE_EIGEN_INCLUDE)
set(OCE_RUNTIME_INCLUDE ${PROJECT_SOURCE_DIR}/runtime/include)
string(JOIN " " OCE_LIT_CXX_FLAGS ${OCE_SANITIZE_FLAGS})
set(OCE_BUILD_INCLUDES "${PROJECT_BINARY_DIR}/runtime/include -I ${PROJECT_BINARY_DIR}/stdlib/include")
configure_file(lit/lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit/lit.site.cfg.py.tmp @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lit/lit.site.cfg.py
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/lit/lit.site.cfg.py.tmp)
add_test(NAME lit.ocepp
         COMMAND ${Python3_EXECUTABLE} ${OCE_LIT} -sv ${CMAKE_CURRENT_BINARY_DIR}/lit)
# The longest test by far (sanitized, 173 s of the suite's 271 s on
# 2026-12-24): ctest starts it first, so that on a fresh tree, with no
# timings recorded yet, the other tests run beside it rather than after it.
set_tests_properties(lit.ocepp PROPERTIES LABELS "lit" COST 10000)

add_subdirectory(pictures)
add_subdirectory(passthrough)
add_subdirectory(cmake)
add_subdirectory(viewer)
# libFuzzer targets of ocepp and their short runs (label "fuzz").
if(OCE_FUZZ)
  add_subdirectory(fuzz)
endif()

# docs/failures.md lists every failure message: ocepp's diagnostic ids and the
# runtime's exception classes and message origins, extracted from the sources.
# Label "unsanitized": the test runs nothing this tree compiles, so the
# sanitized run leaves it out (docs/sanitizers.md).
add_test(NAME docs.failures
         COMMAND ${Python3_EXECUTABLE}
                 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_failures.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.failures PROPERTIES LABELS "docs;unsanitized")

# Style: every C++ source is clang-format clean (.clang-format at the root).
find_program(OCE_CLANG_FORMAT NAMES clang-format clang-format-16 clang-format-14)
if(OCE_CLANG_FORMAT)
  add_test(NAME style.clang-format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${OCE_CLANG_FORMAT}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/cmake/CheckFormat.cmake)
  set_tests_properties(style.clang-format PROPERTIES LABELS "style;unsanitized")
else()
  message(WARNING "clang-format not found: the style test is not run")
endif()
