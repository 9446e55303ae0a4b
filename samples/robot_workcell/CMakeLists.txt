oce_add_executable(robot_workcell robot_workcell.oce)
target_link_libraries(robot_workcell PRIVATE OCE::stdlib)

# The cell's schedule against the durations and speeds, the robot's loop
# count and where the pieces are on the outgoing belt at the end.
oce_sample_test(robot_workcell PICTURES)
