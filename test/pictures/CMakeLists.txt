# Rendered frames of samples, checked: traced by POV-Ray, each listed object
# must show in its colour at the pixel where the recorded run puts it.
add_executable(oce_frame_check FrameCheck.cpp)
target_link_libraries(oce_frame_check PRIVATE OCE::runtime TinyGLTF::TinyGLTF)
target_compile_definitions(oce_frame_check PRIVATE OCE_POVRAY="${OCE_POVRAY}")

function(oce_check_frames name frames)
  add_test(NAME pictures.${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${name}> -DNAME=${name}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}
            -DCHECK=$<TARGET_FILE:oce_frame_check> "-DFRAMES=${frames}"
            "-DNODES=${ARGN}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckFrames.cmake)
  set_tests_properties(pictures.${name} PROPERTIES LABELS "pictures")
endfunction()

oce_check_frames(rigid_assembly "0;60;120" "ID_Box 'box'=blue"
                 "ID_Cylinder 'cylinder'=orange" "ID_Sphere 'sphere'=red")
oce_check_frames(pendulum_flexible "0;50;99" "ID_Cylinder 'cylinder'=orange")

# The pictures target's whole pipeline (run, trace, video, still) on the
# flagship sample, at a small size.
find_program(OCE_FFMPEG ffmpeg REQUIRED)
find_program(OCE_FFPROBE ffprobe REQUIRED)
add_test(NAME pictures.pipeline
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:ball_off_table>
          -DNAME=ball_off_table -DOUT=${CMAKE_CURRENT_BINARY_DIR}/pipeline
          -DPOVRAY=${OCE_POVRAY} -DFFMPEG=${OCE_FFMPEG} -DFFPROBE=${OCE_FFPROBE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckPipeline.cmake)
set_tests_properties(pictures.pipeline PROPERTIES LABELS "pictures")

# Blender opens a recorded run (the rigid assembly's glTF) and animates each
# body where the file puts it (blender_check.py).
find_program(OCE_BLENDER blender REQUIRED)
set(_blender_run ${CMAKE_CURRENT_BINARY_DIR}/blender/rigid_assembly)
add_test(NAME pictures.blender
  COMMAND sh -c "rm -rf '${_blender_run}' && \"$0\" --pictures='${_blender_run}' > /dev/null && \"$1\" -b --python '${CMAKE_CURRENT_SOURCE_DIR}/blender_check.py' -- '${_blender_run}/rigid_assembly.gltf'"
          $<TARGET_FILE:rigid_assembly> ${OCE_BLENDER})
set_tests_properties(pictures.blender PROPERTIES LABELS "pictures"
  TIMEOUT 300)
