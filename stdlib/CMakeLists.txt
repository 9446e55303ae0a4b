# stdlib: dimension-checked physics classes written in .oce, translated by
# ocepp during the build into headers (<oce/stdlib/...h>) that samples and
# users include by linking OCE::stdlib.
oce_add_header_library(oce_stdlib PREFIX oce/stdlib quantities.oce vectors.oce)
add_library(OCE::stdlib ALIAS oce_stdlib)
set_target_properties(oce_stdlib PROPERTIES EXPORT_NAME stdlib)

get_target_property(_stdlib_headers oce_stdlib OCE_GENERATED_HEADERS)
install(FILES ${_stdlib_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oce/stdlib)
install(TARGETS oce_stdlib EXPORT OCETargets)
