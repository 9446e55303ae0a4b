oce_add_executable(obstacle_course obstacle_course.oce)
target_link_libraries(obstacle_course PRIVATE OCE::stdlib)

# The optimised path against its starting curve, the straight line and the
# obstacles; the ball's motion on it against the critically damped law.
oce_sample_test(obstacle_course PICTURES
                ARGS ${CMAKE_CURRENT_SOURCE_DIR}/initpath.ced)
