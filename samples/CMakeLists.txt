# The thesis's examples as real programs, each built through ocepp with
# oce_add_executable and run as a test that checks its numbers.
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
