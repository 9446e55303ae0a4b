# One short fuzz run (the ctest tests of label "fuzz"): FUZZER over a fresh
# copy of the seed corpus CORPUS in WORK, with dictionary DICT: RUNS inputs
# from seed SEED (reproducible), or for SECONDS seconds when SEED is 0. Fails on any crash, leak, timeout, out-of-memory or
# undefined behaviour, or a broken property of the target; the input that
# did it is left in WORK (crash-*, leak-*, timeout-*, oom-*).

foreach(var FUZZER CORPUS DICT WORK SECONDS SEED RUNS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "RunFuzzer.cmake: ${var} is not set")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
file(GLOB seeds ${CORPUS}/*)
if(NOT seeds)
  message(FATAL_ERROR "RunFuzzer.cmake: no seeds in ${CORPUS}")
endif()
file(COPY ${seeds} DESTINATION ${WORK}/corpus)

# Undefined behaviour stops the run even in a build whose sanitizers
# recover (OCE_SANITIZE).
set(ENV{UBSAN_OPTIONS} "halt_on_error=1:print_stacktrace=1")
if(SEED EQUAL 0)
  set(budget -max_total_time=${SECONDS})
else()
  set(budget -seed=${SEED} -runs=${RUNS})
endif()
execute_process(
  COMMAND ${FUZZER} ${budget} -timeout=25 -rss_limit_mb=2560
          -max_len=4096 -dict=${DICT} -print_final_stats=1
          -artifact_prefix=${WORK}/ ${WORK}/corpus
  WORKING_DIRECTORY ${WORK}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  file(GLOB found ${WORK}/crash-* ${WORK}/leak-* ${WORK}/timeout-*
       ${WORK}/oom-* ${WORK}/slow-unit-*)
  message(FATAL_ERROR "${FUZZER} failed (${status}); the input: ${found}. "
                      "docs/fuzzing.md says how to make it a regression test.")
endif()
