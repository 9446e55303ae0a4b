oce_add_executable(brachistochrone brachistochrone.oce)
target_link_libraries(brachistochrone PRIVATE OCE::stdlib)

# The brachistochrone and the catenary against the cycloid and the cosh,
# with the measured order of the discretisation.
oce_sample_test(brachistochrone PICTURES)
