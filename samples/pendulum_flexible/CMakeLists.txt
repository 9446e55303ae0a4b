oce_add_executable(pendulum_flexible pendulum_flexible.oce)
target_link_libraries(pendulum_flexible PRIVATE OCE::stdlib)

# The cylinder's period alone against the elliptic-integral formula, and its
# swing with the cube against the linearised rigid double pendulum.
oce_sample_test(pendulum_flexible PICTURES)
