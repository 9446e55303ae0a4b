oce_add_executable(rigid_assembly rigid_assembly.oce)
target_link_libraries(rigid_assembly PRIVATE OCE::stdlib)

# Every constraint's deviation against the critically damped law from its
# initial value and rate, the constraints met after the transient, and the
# energy and angular momentum kept once assembled.
oce_sample_test(rigid_assembly PICTURES)
