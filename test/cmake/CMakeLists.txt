# The installed package: install OCE into a scratch prefix, build a user's
# project with find_package(OCE) and oce_add_executable, run it, edit a header
# its .oce includes, and check that the rebuild picks the edit up. Once with
# each generator users have, since dependency files work differently.
# An OCE_SANITIZE build's liboce needs the sanitizer runtimes: the user's
# project is then built, as OCE was, by the same compilers with the same
# sanitizer flags (so the ocepp output it compiles is checked too).
set(_consumer_args "")
if(OCE_SANITIZE)
  string(JOIN " " _flags ${OCE_SANITIZE_FLAGS})
  set(_consumer_args -DCONSUMER_C_COMPILER=${CMAKE_C_COMPILER}
                     -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                     "-DCONSUMER_FLAGS=${_flags}")
endif()
foreach(generator "Ninja" "Unix Makefiles")
  string(REPLACE " " "_" tag "${generator}")
  add_test(NAME package.consumer.${tag}
    COMMAND ${CMAKE_COMMAND}
            -DOCE_BUILD_DIR=${PROJECT_BINARY_DIR}
            -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-${tag}
            -DGENERATOR=${generator}
            ${_consumer_args}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/PackageTest.cmake)
  # Both install into their own prefix; keep them apart from each other.
  set_tests_properties(package.consumer.${tag} PROPERTIES
    RESOURCE_LOCK oce-install LABELS package TIMEOUT 600)
endforeach()
