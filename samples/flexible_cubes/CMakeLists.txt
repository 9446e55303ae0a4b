oce_add_executable(flexible_cubes flexible_cubes.oce)
target_link_libraries(flexible_cubes PRIVATE OCE::stdlib)

# Every constraint's deviation against the critically damped law, the
# constraints met after the transient, and the energy's bookkeeping: with
# damping it falls by what the dampers dissipate, without it stays.
add_test(NAME sample.flexible_cubes
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:flexible_cubes>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
