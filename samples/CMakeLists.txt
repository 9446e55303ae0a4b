# The thesis's examples as real programs, each built through ocepp with
# oce_add_executable and run as a test that checks its numbers.

# sample.<name>: runs the sample (with ARGS) and checks its output against its
# expected.txt with FileCheck (cmake/RunAndCheck.cmake). With PICTURES the
# same run records its pictures under build/pictures-test/<name> (glTF,
# viewer page, POV-Ray scenes), which must be written, and the sample's checks
# must still pass: one run of the sample for both, which matters most in the
# sanitized build. A sample whose output changes when it records (the
# flagship prints its table only when it does not) says RECORD_APART: the
# recording is then a test of its own, pictures.record.<name>. Either way the
# sample gets its pictures-<name> target (below).
function(oce_sample_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "PICTURES;RECORD_APART" "" "ARGS")
  set(pictures ${PROJECT_BINARY_DIR}/pictures-test/${name})
  set(run ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${name}> "-DARGS=${arg_ARGS}")
  set(script -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
  set(check -DFILECHECK=${OCE_FILECHECK}
            -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt)
  if(arg_PICTURES)
    add_test(NAME sample.${name}
             COMMAND ${run} ${check} -DPICTURES=${pictures} ${script})
    set_tests_properties(sample.${name} PROPERTIES LABELS "sample;pictures")
  else()
    add_test(NAME sample.${name} COMMAND ${run} ${check} ${script})
    set_tests_properties(sample.${name} PROPERTIES LABELS sample)
  endif()
  if(arg_RECORD_APART)
    add_test(NAME pictures.record.${name}
             COMMAND ${run} -DPICTURES=${pictures} ${script})
    set_tests_properties(pictures.record.${name} PROPERTIES LABELS pictures)
  endif()
  if(arg_PICTURES OR arg_RECORD_APART)
    oce_sample_pictures(${name} ARGS ${arg_ARGS})
  endif()
endfunction()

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
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "Pictures of ${name}: POV-Ray frames, a video and a still")
  add_dependencies(pictures pictures-${name})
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

# The flagship sample, for the README's first command: build and run it,
# showing its output.
add_custom_target(run-flagship
  COMMAND ball_off_table
  DEPENDS ball_off_table
  USES_TERMINAL
  COMMENT "Running the flagship sample (ball off a table, thesis fig. 6.2)")
