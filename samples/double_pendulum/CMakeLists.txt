oce_add_executable(double_pendulum double_pendulum.oce)
target_link_libraries(double_pendulum PRIVATE OCE::stdlib)

# The normal modes' periods against the linearised closed form, the energy
# of a chaotic swing, and the kinetic energy through a generalized frame.
add_test(NAME sample.double_pendulum
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:double_pendulum>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
