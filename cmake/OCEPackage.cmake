# Installs OCE as a CMake package: find_package(OCE) in a user's project.
include(CMakePackageConfigHelpers)

set(OCE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/OCE)
install(EXPORT OCETargets NAMESPACE OCE:: DESTINATION ${OCE_CMAKE_INSTALL_DIR})
configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/OCEConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/OCEConfig.cmake
  INSTALL_DESTINATION ${OCE_CMAKE_INSTALL_DIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/OCEConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/OCEConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/OCEConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/OCEFunctions.cmake
  DESTINATION ${OCE_CMAKE_INSTALL_DIR})
