oce_add_executable(robot_workcell robot_workcell.oce)
target_link_libraries(robot_workcell PRIVATE OCE::stdlib)

# The cell's schedule against the durations and speeds, the robot's loop
# count and where the pieces are on the outgoing belt at the end.
add_test(NAME sample.robot_workcell
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:robot_workcell>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
