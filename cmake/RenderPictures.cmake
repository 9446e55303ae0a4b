# cmake -DPROGRAM=<exe> -DNAME=<name> -DOUT=<dir> -DPOVRAY=<povray>
#       -DFFMPEG=<ffmpeg> [-DARGS=<arguments>] [-DSIZE=480x360]
#       -P RenderPictures.cmake
# A program's pictures, by one command: runs PROGRAM --pictures=OUT (it writes
# OUT/NAME.gltf and a POV-Ray scene per frame under OUT/pov), traces every
# frame with POV-Ray to OUT/frames/NAME_NNNN.png, joins them with ffmpeg into
# OUT/NAME.mp4 at the recording's 25 frames per second, and copies a still
# (the frame two thirds of the way through) to OUT/NAME.png.
if(NOT SIZE)
  set(SIZE 480x360)
endif()
string(REPLACE "x" ";" size_list ${SIZE})
list(GET size_list 0 width)
list(GET size_list 1 height)

file(REMOVE_RECURSE ${OUT}/pov ${OUT}/frames)
execute_process(COMMAND ${PROGRAM} ${ARGS} --pictures=${OUT}
                OUTPUT_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME} --pictures=${OUT} exited with ${rc}")
endif()

file(GLOB scenes ${OUT}/pov/${NAME}_*.pov)
list(LENGTH scenes count)
if(count EQUAL 0)
  message(FATAL_ERROR "${NAME} wrote no POV-Ray scenes under ${OUT}/pov")
endif()
file(MAKE_DIRECTORY ${OUT}/frames)
foreach(scene IN LISTS scenes)
  get_filename_component(stem ${scene} NAME_WE)
  execute_process(
    COMMAND ${POVRAY} +I${scene} +O${OUT}/frames/${stem}.png +FN
            +W${width} +H${height} +A0.3 -D -GA
    RESULT_VARIABLE rc ERROR_VARIABLE log)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "POV-Ray failed on ${scene}:\n${log}")
  endif()
endforeach()
message(STATUS "${NAME}: ${count} frames traced to ${OUT}/frames")

execute_process(
  COMMAND ${FFMPEG} -y -loglevel error -framerate 25
          -i ${OUT}/frames/${NAME}_%04d.png -c:v libx264 -pix_fmt yuv420p
          -movflags +faststart ${OUT}/${NAME}.mp4
  RESULT_VARIABLE rc ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ffmpeg could not make ${OUT}/${NAME}.mp4:\n${log}")
endif()

math(EXPR still "(${count} * 2) / 3")
list(SORT scenes)
list(GET scenes ${still} still_scene)
get_filename_component(still_stem ${still_scene} NAME_WE)
file(COPY_FILE ${OUT}/frames/${still_stem}.png ${OUT}/${NAME}.png)
message(STATUS "${NAME}: video ${OUT}/${NAME}.mp4, still ${OUT}/${NAME}.png")
