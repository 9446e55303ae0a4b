# The installed package: install OCE into a scratch prefix, build a user's
# project with find_package(OCE) and oce_add_executable, run it, edit a header
# its .oce includes, and check that the rebuild picks the edit up. Once with
# each generator users have, since dependency files work differently.
foreach(generator "Ninja" "Unix Makefiles")
  string(REPLACE " " "_" tag "${generator}")
  add_test(NAME package.consumer.${tag}
    COMMAND ${CMAKE_COMMAND}
            -DOCE_BUILD_DIR=${PROJECT_BINARY_DIR}
            -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-${tag}
            -DGENERATOR=${generator}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/PackageTest.cmake)
  # Both install into their own prefix; keep them apart from each other.
  set_tests_properties(package.consumer.${tag} PROPERTIES
    RESOURCE_LOCK oce-install LABELS package TIMEOUT 600)
endforeach()
