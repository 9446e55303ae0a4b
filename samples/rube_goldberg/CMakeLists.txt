oce_add_executable(rube_goldberg rube_goldberg.oce)
target_link_libraries(rube_goldberg PRIVATE OCE::stdlib)

# The machine with the piston on and off: both unit sequences and every
# event time against the closed form.
oce_sample_test(rube_goldberg PICTURES)
