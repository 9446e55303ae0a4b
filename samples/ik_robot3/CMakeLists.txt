oce_add_executable(ik_robot3 ik_robot3.oce)
target_link_libraries(ik_robot3 PRIVATE OCE::stdlib)

# Every branch of four targets and a followed path by forward kinematics,
# the numeric IK against the closed form, an unreachable target refused.
add_test(NAME sample.ik_robot3
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:ik_robot3>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
