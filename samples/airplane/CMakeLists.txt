oce_add_executable(airplane airplane.oce)
target_link_libraries(airplane PRIVATE OCE::stdlib)

# D's path against the shortest way around a sphere, its clearance and
# acceleration in the plane's frame, its ground state through the moving
# frame against the circle's closed form, the antenna against its own.
add_test(NAME sample.airplane
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:airplane>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
