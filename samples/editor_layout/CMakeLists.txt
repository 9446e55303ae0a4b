oce_add_executable(editor_layout editor_layout.oce)
target_link_libraries(editor_layout PRIVATE OCE::stdlib)

# Every text centred in its rectangle and every rectangle on the line, in
# screen coordinates, against the closed form; concurrent and sequential
# solves identical.
add_test(NAME sample.editor_layout
  COMMAND ${CMAKE_COMMAND}
          -DPROGRAM=$<TARGET_FILE:editor_layout>
          -DFILECHECK=${OCE_FILECHECK}
          -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/RunAndCheck.cmake)
