oce_add_executable(rocket rocket.oce)
target_link_libraries(rocket PRIVATE OCE::stdlib)

# Its output against SUNDIALS' shipped output of cvRocket_dns, and the
# events at tight tolerances against the exact solution.
oce_sample_test(rocket PICTURES)
