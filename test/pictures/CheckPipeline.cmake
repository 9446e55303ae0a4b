# cmake -DPROGRAM=<sample> -DNAME=<name> -DOUT=<dir> -DPOVRAY=<povray>
#       -DFFMPEG=<ffmpeg> -DFFPROBE=<ffprobe> -P CheckPipeline.cmake
# The pictures target's pipeline end to end on one sample, small: the run's
# frames traced, the video holding one frame per POV-Ray scene, the still.
set(SIZE 160x120)
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RenderPictures.cmake)
foreach(file ${NAME}.gltf ${NAME}.html ${NAME}.mp4 ${NAME}.png)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "the pictures of ${NAME} have no ${file}")
  endif()
endforeach()
execute_process(
  COMMAND ${FFPROBE} -v error -count_frames -select_streams v:0
          -show_entries stream=nb_read_frames,width,height -of csv=p=0
          ${OUT}/${NAME}.mp4
  OUTPUT_VARIABLE probe OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
file(GLOB scenes ${OUT}/pov/${NAME}_*.pov)
list(LENGTH scenes count)
if(NOT rc EQUAL 0 OR NOT probe STREQUAL "160,120,${count}")
  message(FATAL_ERROR "${NAME}.mp4 is '${probe}' (width,height,frames); "
                      "expected 160,120,${count}")
endif()
message(STATUS "${NAME}.mp4: ${probe} (width, height, frames)")
