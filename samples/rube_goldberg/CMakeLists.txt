oce_add_executable(rube_goldberg rube_goldberg.oce)
target_link_libraries(rube_goldberg PRIVATE OCE::stdlib)

# The machine with the piston on and off: both unit sequences and every
# event time against the closed form.
add_test(NAME sample.rube_goldberg
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:rube_goldberg>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
