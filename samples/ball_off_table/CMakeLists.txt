oce_add_executable(ball_off_table ball_off_table.oce)
target_link_libraries(ball_off_table PRIVATE OCE::stdlib)

# Its event times and landing point against the closed-form answers.
add_test(NAME sample.ball_off_table
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:ball_off_table>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
