oce_add_executable(double_pendulum double_pendulum.oce)
target_link_libraries(double_pendulum PRIVATE OCE::stdlib)

# The normal modes' periods against the linearised closed form, the energy
# of a chaotic swing, and the kinetic energy through a generalized frame.
oce_sample_test(double_pendulum PICTURES)
