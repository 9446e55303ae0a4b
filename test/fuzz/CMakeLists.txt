# libFuzzer targets of ocepp's stages (OCE_FUZZ, cmake/Fuzzing.cmake). Each
# target has a seed corpus (corpus/<target>, from the lit tests), the
# dialect's words as a dictionary (ocepp.dict), and the inputs that once
# broke it (regressions/<target>). docs/fuzzing.md says how to run them.

# Seconds each short run (ctest label "fuzz") fuzzes for.
set(OCE_FUZZ_SECONDS 30 CACHE STRING
    "How long each fuzz target runs in the ctest fuzz tests (seconds)")
# With a seed (the default) each short run is reproducible: that seed and a
# fixed number of inputs, about OCE_FUZZ_SECONDS' worth on a 2-core machine
# (the rates below, per second, measured on the sanitized build), so that
# CI's result depends on the code only. 0: a random seed, for the time.
set(OCE_FUZZ_SEED 1 CACHE STRING
    "The seed of the ctest fuzz runs (0: random, run for OCE_FUZZ_SECONDS)")

set(_oce_fuzz_targets
  prepass PrepassFuzzer.cpp 1000
  dimension_spec DimensionSpecFuzzer.cpp 13000
  syntax_lowering SyntaxLoweringFuzzer.cpp 1300
  ocepp OceppFuzzer.cpp 80)

while(_oce_fuzz_targets)
  list(POP_FRONT _oce_fuzz_targets name source rate)
  math(EXPR runs "${OCE_FUZZ_SECONDS} * ${rate}")
  set(target fuzz_${name})
  oce_add_fuzz_target(${target} ${source})
  target_link_libraries(${target} PRIVATE ocepp_lib)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  list(APPEND _oce_fuzz_all ${target})

  # A short run over a copy of the corpus in the build tree: the source tree
  # is never written, and what the run finds stays in fuzz/<name>/.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND}
                   -DFUZZER=$<TARGET_FILE:${target}>
                   -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/ocepp.dict
                   -DWORK=${work}
                   -DSECONDS=${OCE_FUZZ_SECONDS}
                   -DSEED=${OCE_FUZZ_SEED} -DRUNS=${runs}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake)
  # A fixed number of inputs: the run's result does not depend on the load,
  # so it runs beside other tests (the timeout allows for three times slower).
  math(EXPR _timeout "${OCE_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz"
                       TIMEOUT ${_timeout})

  # The inputs that once crashed the target or broke one of its properties,
  # each run once.
  file(GLOB _regressions CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(_regressions)
    add_test(NAME fuzz.${name}.regressions
             COMMAND ${CMAKE_COMMAND} -E env
                     UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
                     $<TARGET_FILE:${target}> -runs=1 ${_regressions})
    set_tests_properties(fuzz.${name}.regressions PROPERTIES
                         LABELS "fuzz" TIMEOUT 120)
  endif()
endwhile()

# Building only the fuzz targets: cmake --build build-fuzz --target fuzz
add_custom_target(fuzz DEPENDS ${_oce_fuzz_all})
