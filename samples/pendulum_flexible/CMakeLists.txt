oce_add_executable(pendulum_flexible pendulum_flexible.oce)
target_link_libraries(pendulum_flexible PRIVATE OCE::stdlib)

# The cylinder's period alone against the elliptic-integral formula, and its
# swing with the cube against the linearised rigid double pendulum.
add_test(NAME sample.pendulum_flexible
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:pendulum_flexible>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
