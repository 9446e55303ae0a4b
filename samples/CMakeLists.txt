# The thesis's examples as real programs, each built through ocepp with
# oce_add_executable and run as a test that checks its numbers.

# Pictures of a sample, by one command: `cmake --build build --target
# pictures-<sample>` (or `pictures` for every sample that has them) runs it
# with --pictures, traces its frames with POV-Ray and makes a video with
# ffmpeg, under build/pictures/<sample>/ (see docs/rendering.md).
find_program(OCE_POVRAY_PROGRAM povray REQUIRED)
find_program(OCE_FFMPEG_PROGRAM ffmpeg REQUIRED)
add_custom_target(pictures)
function(oce_sample_pictures name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "ARGS")
  add_custom_target(pictures-${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${name}> -DNAME=${name}
            -DOUT=${PROJECT_BINARY_DIR}/pictures/${name}
            "-DARGS=${arg_ARGS}"
            -DPOVRAY=${OCE_POVRAY_PROGRAM} -DFFMPEG=${OCE_FFMPEG_PROGRAM}
            -P ${PROJECT_SOURCE_DIR}/cmake/RenderPictures.cmake
    DEPENDS ${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${name}
    USES_TERMINAL
    COMMENT "Pictures of ${name}: POV-Ray frames, a video and a still")
  add_dependencies(pictures pictures-${name})
  # CI: the sample records its pictures (glTF, viewer page, POV-Ray scenes)
  # and still passes its own checks.
  set(out ${PROJECT_BINARY_DIR}/pictures-test/${name})
  add_test(NAME pictures.record.${name}
           COMMAND sh -c "rm -rf '${out}' && \"$0\" \"$@\" --pictures='${out}' && test -s '${out}/${name}.gltf' && test -s '${out}/${name}.html' && test -s '${out}/pov/${name}_0000.pov'"
                   $<TARGET_FILE:${name}> ${arg_ARGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  set_tests_properties(pictures.record.${name} PROPERTIES LABELS pictures)
endfunction()

add_subdirectory(ball_off_table)
add_subdirectory(three_inclines)
add_subdirectory(robot_workcell)
add_subdirectory(rube_goldberg)
add_subdirectory(rocket)
add_subdirectory(rigid_assembly)
add_subdirectory(flexible_cubes)
add_subdirectory(pendulum_flexible)
add_subdirectory(ik_robot3)
add_subdirectory(double_pendulum)
add_subdirectory(brachistochrone)
add_subdirectory(obstacle_course)
add_subdirectory(editor_layout)
add_subdirectory(airplane)

oce_sample_pictures(ball_off_table)
oce_sample_pictures(three_inclines)
oce_sample_pictures(robot_workcell)
oce_sample_pictures(rube_goldberg)
oce_sample_pictures(rocket)
oce_sample_pictures(ik_robot3)
oce_sample_pictures(double_pendulum)
oce_sample_pictures(brachistochrone)
oce_sample_pictures(obstacle_course)
oce_sample_pictures(editor_layout)
oce_sample_pictures(airplane)
oce_sample_pictures(rigid_assembly)
oce_sample_pictures(flexible_cubes)
oce_sample_pictures(pendulum_flexible)

# The flagship sample, for the README's first command: build and run it,
# showing its output.
add_custom_target(run-flagship
  COMMAND ball_off_table
  DEPENDS ball_off_table
  USES_TERMINAL
  COMMENT "Running the flagship sample (ball off a table, thesis fig. 6.2)")
