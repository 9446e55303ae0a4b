oce_add_executable(rigid_assembly rigid_assembly.oce)
target_link_libraries(rigid_assembly PRIVATE OCE::stdlib)

# Every constraint's deviation against the critically damped law from its
# initial value and rate, the constraints met after the transient, and the
# energy and angular momentum kept once assembled.
add_test(NAME sample.rigid_assembly
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:rigid_assembly>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
