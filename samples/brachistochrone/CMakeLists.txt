oce_add_executable(brachistochrone brachistochrone.oce)
target_link_libraries(brachistochrone PRIVATE OCE::stdlib)

# The brachistochrone and the catenary against the cycloid and the cosh,
# with the measured order of the discretisation.
add_test(NAME sample.brachistochrone
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:brachistochrone>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
