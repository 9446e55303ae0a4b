oce_add_executable(rocket rocket.oce)
target_link_libraries(rocket PRIVATE OCE::stdlib)

# Its output against SUNDIALS' shipped output of cvRocket_dns, and the
# events at tight tolerances against the exact solution.
add_test(NAME sample.rocket
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:rocket>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
