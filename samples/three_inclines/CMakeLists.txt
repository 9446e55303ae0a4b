oce_add_executable(three_inclines three_inclines.oce)
target_link_libraries(three_inclines PRIVATE OCE::stdlib)

# Every event time and state against the closed form (quadratics).
oce_sample_test(three_inclines PICTURES)
