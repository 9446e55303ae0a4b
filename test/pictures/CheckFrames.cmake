# cmake -DPROGRAM=<sample> -DNAME=<name> -DOUT=<dir> -DCHECK=<oce_frame_check>
#       "-DFRAMES=<i>;<j>" "-DNODES=<node>=<colour>;..." -P CheckFrames.cmake
# Records the sample's run with --pictures=OUT, then checks each listed
# frame's POV-Ray picture shows each node in its colour where the run says.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${PROGRAM} --pictures=${OUT} OUTPUT_QUIET
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME} --pictures=${OUT} exited with ${rc}")
endif()
set(pairs)
foreach(node IN LISTS NODES)
  string(FIND "${node}" "=" eq REVERSE)
  string(SUBSTRING "${node}" 0 ${eq} name)
  math(EXPR after "${eq} + 1")
  string(SUBSTRING "${node}" ${after} -1 colour)
  list(APPEND pairs "${name}" "${colour}")
endforeach()
foreach(frame IN LISTS FRAMES)
  string(LENGTH "000${frame}" len)
  math(EXPR start "${len} - 4")
  string(SUBSTRING "000${frame}" ${start} 4 number)
  execute_process(COMMAND ${CHECK} ${OUT}/${NAME}.gltf
                          ${OUT}/pov/${NAME}_${number}.pov ${frame} ${pairs}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "frame ${frame} of ${NAME} does not show its objects")
  endif()
endforeach()
