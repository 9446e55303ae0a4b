# Pass-through: plain C++ in a .oce file keeps its meaning. The test is run on
# real C++ that nobody here wrote: GoogleTest's own sources and its samples,
# as Debian ships them (package googletest, which libgtest-dev depends on).
#
# Everything is built twice from the same sources with the same flags:
#   native - the sources as they are;
#   ocepp  - every source (samples and GoogleTest itself) lowered by ocepp.
#
# passthrough.<sample>[.<mode>]   runs both builds of a sample (with the mode's
#                                 arguments) and compares their output, minus
#                                 timings, and exit codes;
# passthrough.verbatim.<target>.<file>
#                                 checks that ocepp's output for a source is
#                                 the source, verbatim, after its two header
#                                 lines (comment and #line 1).

set(OCE_GOOGLETEST_SRC /usr/src/googletest CACHE PATH
    "GoogleTest's source tree (Debian package googletest), for the pass-through tests")
set(_pt_gtest ${OCE_GOOGLETEST_SRC}/googletest)
if(NOT EXISTS ${_pt_gtest}/src/gtest-all.cc OR
   NOT EXISTS ${_pt_gtest}/samples/sample1_unittest.cc)
  message(FATAL_ERROR
    "OCE: no GoogleTest sources at OCE_GOOGLETEST_SRC='${OCE_GOOGLETEST_SRC}' "
    "(the pass-through tests build them); install the googletest package "
    "(apt-get install googletest; libgtest-dev depends on it), point "
    "OCE_GOOGLETEST_SRC at a GoogleTest checkout, or pass -DOCE_BUILD_TESTS=OFF")
endif()

set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

set(_pt_compare ${CMAKE_CURRENT_SOURCE_DIR}/CompareRuns.cmake)
set(_pt_verbatim ${CMAKE_CURRENT_SOURCE_DIR}/CheckVerbatim.cmake)

# Adds <sources> to <target>: as they are for "native", through ocepp for
# "ocepp", with a verbatim test for each lowered file.
function(_pt_add_sources target flavour)
  foreach(src IN LISTS ARGN)
    if(flavour STREQUAL "native")
      target_sources(${target} PRIVATE ${src})
      continue()
    endif()
    oce_lower_source(lowered ${target} ${src})
    target_sources(${target} PRIVATE ${lowered})
    get_filename_component(name ${src} NAME)
    string(REGEX REPLACE "^oce_pt_(.*)_ocepp$" "\\1" short ${target})
    add_test(NAME passthrough.verbatim.${short}.${name}
             COMMAND ${CMAKE_COMMAND} -DINPUT=${src} -DOUTPUT=${lowered}
                     -P ${_pt_verbatim})
  endforeach()
endfunction()

# GoogleTest, built as its own CMake build does (gtest and gtest_main, both
# with GTEST_HAS_PTHREAD=1) but from the same sources for both flavours: the
# system's libgtest.a may come from a different build of them. Not from
# gtest-all.cc, which is only #includes of the real sources: ocepp rewrites
# its input file, not what that includes, so it gets the real sources.
file(STRINGS ${_pt_gtest}/src/gtest-all.cc _pt_gtest_srcs
     REGEX "^#include \"src/[^\"]+\\.cc\"")
list(TRANSFORM _pt_gtest_srcs REPLACE "^#include \"(src/[^\"]+)\"" "${_pt_gtest}/\\1")
if(NOT _pt_gtest_srcs)
  message(FATAL_ERROR "OCE: no #include \"src/*.cc\" in ${_pt_gtest}/src/gtest-all.cc")
endif()
foreach(flavour native ocepp)
  add_library(oce_pt_gtest_${flavour} STATIC)
  target_include_directories(oce_pt_gtest_${flavour}
    PUBLIC ${_pt_gtest}/include
    PRIVATE ${_pt_gtest})
  target_compile_definitions(oce_pt_gtest_${flavour} PUBLIC GTEST_HAS_PTHREAD=1)
  target_link_libraries(oce_pt_gtest_${flavour} PUBLIC Threads::Threads)
  _pt_add_sources(oce_pt_gtest_${flavour} ${flavour} ${_pt_gtest_srcs})

  add_library(oce_pt_gtest_main_${flavour} STATIC)
  target_link_libraries(oce_pt_gtest_main_${flavour} PUBLIC oce_pt_gtest_${flavour})
  _pt_add_sources(oce_pt_gtest_main_${flavour} ${flavour} ${_pt_gtest}/src/gtest_main.cc)
endforeach()

# passthrough.<name>: runs the native and the ocepp build of <sample> with
# ARGS and compares them (CompareRuns.cmake); both must exit with
# EXPECT_RESULT (default 0).
function(_pt_add_comparison name sample)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "EXPECT_RESULT" "ARGS")
  if(NOT DEFINED ARG_EXPECT_RESULT)
    set(ARG_EXPECT_RESULT 0)
  endif()
  list(JOIN ARG_ARGS " " args)
  add_test(NAME passthrough.${name}
           COMMAND ${CMAKE_COMMAND}
                   -DNATIVE=$<TARGET_FILE:oce_pt_${sample}_native>
                   -DLOWERED=$<TARGET_FILE:oce_pt_${sample}_ocepp>
                   "-DARGS=${args}" -DEXPECT_RESULT=${ARG_EXPECT_RESULT}
                   -DNAME=passthrough.${name} -P ${_pt_compare})
  set_tests_properties(passthrough.${name} PROPERTIES TIMEOUT 120)
endfunction()

# The samples as GoogleTest's CMakeLists.txt builds them: <test> <gtest
# library> [<other sources>].
set(_pt_samples
  "sample1_unittest gtest_main sample1.cc"
  "sample2_unittest gtest_main sample2.cc"
  "sample3_unittest gtest_main"
  "sample4_unittest gtest_main sample4.cc"
  "sample5_unittest gtest_main sample1.cc"
  "sample6_unittest gtest_main"
  "sample7_unittest gtest_main"
  "sample8_unittest gtest_main"
  "sample9_unittest gtest"
  "sample10_unittest gtest")
foreach(spec IN LISTS _pt_samples)
  separate_arguments(spec UNIX_COMMAND "${spec}")
  list(POP_FRONT spec sample lib)
  set(srcs ${sample}.cc ${spec})
  list(TRANSFORM srcs PREPEND ${_pt_gtest}/samples/)
  foreach(flavour native ocepp)
    set(exe oce_pt_${sample}_${flavour})
    add_executable(${exe})
    # The lowered sources live in the build tree: their quoted includes
    # ("sample1.h") are found through this directory, as ocepp found them.
    target_include_directories(${exe} PRIVATE ${_pt_gtest}/samples)
    target_link_libraries(${exe} PRIVATE oce_pt_${lib}_${flavour})
    _pt_add_sources(${exe} ${flavour} ${srcs})
  endforeach()
  _pt_add_comparison(${sample} ${sample})
  # A second order of the tests, which runs more of GoogleTest.
  _pt_add_comparison(${sample}.shuffled ${sample}
                     ARGS --gtest_shuffle --gtest_random_seed=7)
endforeach()

# The samples' own other modes: a custom printer, and a test that fails.
_pt_add_comparison(sample9_unittest.terse_output sample9_unittest
                   ARGS --terse_output)
_pt_add_comparison(sample10_unittest.check_for_leaks sample10_unittest
                   ARGS --check_for_leaks EXPECT_RESULT 1)

# sample10 leaks a Water on purpose (its LeaksWater test shows off its own
# leak checker), so LeakSanitizer stops both builds alike; leave the leak to
# the sample's checker there (docs/sanitizers.md).
if(OCE_SANITIZE)
  set_tests_properties(passthrough.sample10_unittest
    passthrough.sample10_unittest.shuffled
    passthrough.sample10_unittest.check_for_leaks PROPERTIES
    ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()

get_property(_pt_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_pt_tests} PROPERTIES LABELS "passthrough")
