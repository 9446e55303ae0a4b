oce_add_executable(ik_robot3 ik_robot3.oce)
target_link_libraries(ik_robot3 PRIVATE OCE::stdlib)

# Every branch of four targets and a followed path by forward kinematics,
# the numeric IK against the closed form, an unreachable target refused.
oce_sample_test(ik_robot3 PICTURES)
