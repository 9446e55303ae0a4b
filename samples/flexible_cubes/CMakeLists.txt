oce_add_executable(flexible_cubes flexible_cubes.oce)
target_link_libraries(flexible_cubes PRIVATE OCE::stdlib)

# Every constraint's deviation against the critically damped law, the
# constraints met after the transient, and the energy's bookkeeping: with
# damping it falls by what the dampers dissipate, without it stays.
oce_sample_test(flexible_cubes PICTURES)
