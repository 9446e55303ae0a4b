# cmake -DPROGRAM=<exe> [-DARGS=<arguments>] [-DPICTURES=<dir>]
#       -DFILECHECK=<FileCheck> -DCHECKS=<file> -P RunAndCheck.cmake
# Runs PROGRAM (with ARGS), shows its output, and checks it with FileCheck
# against CHECKS. With PICTURES, the same run also records its pictures
# (--pictures=<dir>, emptied first), and its glTF, viewer page and first
# POV-Ray scene must be written there.
get_filename_component(name ${PROGRAM} NAME)
set(record)
if(PICTURES)
  file(REMOVE_RECURSE ${PICTURES})
  set(record --pictures=${PICTURES})
endif()
execute_process(COMMAND ${PROGRAM} ${ARGS} ${record} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} exited with ${rc}")
endif()
set(log ${CMAKE_CURRENT_BINARY_DIR}/${name}.out)
file(WRITE ${log} "${out}")
execute_process(COMMAND ${FILECHECK} ${CHECKS} --input-file=${log} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the output of ${name} does not match ${CHECKS}")
endif()
if(PICTURES)
  foreach(file ${name}.gltf ${name}.html pov/${name}_0000.pov)
    if(NOT EXISTS ${PICTURES}/${file})
      message(FATAL_ERROR "${name} --pictures wrote no ${PICTURES}/${file}")
    endif()
    file(SIZE ${PICTURES}/${file} size)
    if(size EQUAL 0)
      message(FATAL_ERROR "${name} --pictures wrote an empty ${PICTURES}/${file}")
    endif()
  endforeach()
endif()
