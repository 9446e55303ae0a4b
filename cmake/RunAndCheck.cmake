# cmake -DPROGRAM=<exe> [-DARGS=<arguments>] -DFILECHECK=<FileCheck>
#       -DCHECKS=<file> -P RunAndCheck.cmake
# Runs PROGRAM (with ARGS), shows its output, and checks it with FileCheck against CHECKS.
execute_process(COMMAND ${PROGRAM} ${ARGS} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} exited with ${rc}")
endif()
get_filename_component(name ${PROGRAM} NAME)
set(log ${CMAKE_CURRENT_BINARY_DIR}/${name}.out)
file(WRITE ${log} "${out}")
execute_process(COMMAND ${FILECHECK} ${CHECKS} --input-file=${log} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the output of ${name} does not match ${CHECKS}")
endif()
