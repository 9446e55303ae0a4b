# Runs a program built from its sources (NATIVE) and from ocepp's output
# (LOWERED); fails unless both exit with EXPECT_RESULT (default 0) and print
# the same on stdout and on stderr, once GoogleTest's timings are removed.
#
#   cmake -DNATIVE=<exe> -DLOWERED=<exe> [-DARGS="<arg> ..."]
#         [-DEXPECT_RESULT=<code>] [-DNAME=<name of the diff files>]
#         -P CompareRuns.cmake
cmake_minimum_required(VERSION 3.25)

foreach(var NATIVE LOWERED)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "CompareRuns.cmake: pass -D${var}=<executable>")
  endif()
endforeach()
if(NOT DEFINED EXPECT_RESULT)
  set(EXPECT_RESULT 0)
endif()
# Space-separated: a ';' would split the -D argument of ctest's command.
separate_arguments(args UNIX_COMMAND "${ARGS}")
if(NOT NAME)
  get_filename_component(NAME "${LOWERED}" NAME_WE)
endif()

# Sets <prefix>_rc, <prefix>_out and <prefix>_err in the caller.
function(run prefix exe)
  execute_process(COMMAND ${exe} ${args}
                  RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  foreach(stream out err)
    # The only output that may differ between two runs: how long the tests
    # took, "(0 ms)", "(12 ms total)".
    string(REGEX REPLACE "\\([0-9]+ ms\\)" "(N ms)" ${stream} "${${stream}}")
    string(REGEX REPLACE "\\([0-9]+ ms total\\)" "(N ms total)"
           ${stream} "${${stream}}")
    set(${prefix}_${stream} "${${stream}}" PARENT_SCOPE)
  endforeach()
  set(${prefix}_rc "${rc}" PARENT_SCOPE)
endfunction()

run(native "${NATIVE}")
run(lowered "${LOWERED}")

set(failed FALSE)
if(NOT native_rc STREQUAL lowered_rc)
  message(SEND_ERROR "exit codes differ: native ${native_rc}, ocepp ${lowered_rc}")
  set(failed TRUE)
elseif(NOT native_rc STREQUAL EXPECT_RESULT)
  # Same behaviour, but not the one GoogleTest's samples have: the comparison
  # would prove little.
  message(SEND_ERROR "both exited with ${native_rc}, expected ${EXPECT_RESULT}")
  set(failed TRUE)
endif()

find_program(DIFF_PROGRAM diff)
foreach(stream out err)
  string(COMPARE EQUAL "${native_${stream}}" "${lowered_${stream}}" same)
  if(same)
    continue()
  endif()
  set(failed TRUE)
  # Show a diff of the two (timing-free) outputs, kept next to the test.
  set(a "${CMAKE_CURRENT_BINARY_DIR}/${NAME}.native.std${stream}")
  set(b "${CMAKE_CURRENT_BINARY_DIR}/${NAME}.ocepp.std${stream}")
  file(WRITE "${a}" "${native_${stream}}")
  file(WRITE "${b}" "${lowered_${stream}}")
  if(DIFF_PROGRAM)
    execute_process(COMMAND ${DIFF_PROGRAM} -u "${a}" "${b}" OUTPUT_VARIABLE d)
  else()
    set(d "native:\n${native_${stream}}\nocepp:\n${lowered_${stream}}")
  endif()
  # NOTICE prints the diff as it is; SEND_ERROR would reflow it.
  message(NOTICE "std${stream} differs (native vs ocepp):\n${d}")
endforeach()

if(failed)
  message(FATAL_ERROR "native ${NATIVE} vs ocepp ${LOWERED}: see above")
endif()
message(STATUS "same output and exit code (${native_rc}):\n${native_out}")
