oce_add_executable(obstacle_course obstacle_course.oce)
target_link_libraries(obstacle_course PRIVATE OCE::stdlib)

# The optimised path against its starting curve, the straight line and the
# obstacles; the ball's motion on it against the critically damped law.
add_test(NAME sample.obstacle_course
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:obstacle_course>
          -DARGS=${CMAKE_CURRENT_SOURCE_DIR}/initpath.ced
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
