oce_add_executable(editor_layout editor_layout.oce)
target_link_libraries(editor_layout PRIVATE OCE::stdlib)

# Every text centred in its rectangle and every rectangle on the line, in
# screen coordinates, against the closed form; concurrent and sequential
# solves identical.
oce_sample_test(editor_layout PICTURES)
