oce_add_executable(airplane airplane.oce)
target_link_libraries(airplane PRIVATE OCE::stdlib)

# D's path against the shortest way around a sphere, its clearance and
# acceleration in the plane's frame, its ground state through the moving
# frame against the circle's closed form, the antenna against its own.
oce_sample_test(airplane PICTURES)
