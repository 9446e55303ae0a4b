oce_add_executable(three_inclines three_inclines.oce)
target_link_libraries(three_inclines PRIVATE OCE::stdlib)

# Every event time and state against the closed form (quadratics).
add_test(NAME sample.three_inclines
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:three_inclines>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
