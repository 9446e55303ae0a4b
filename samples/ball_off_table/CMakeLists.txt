oce_add_executable(ball_off_table ball_off_table.oce)
target_link_libraries(ball_off_table PRIVATE OCE::stdlib)

# Its event times and landing point against the closed-form answers.
oce_sample_test(ball_off_table RECORD_APART)
