# cmake -DOCE_BUILD_DIR=... -DCONSUMER_SOURCE=... -DWORK_DIR=... -DGENERATOR=...
#       [-DCONSUMER_C_COMPILER=... -DCONSUMER_CXX_COMPILER=... -DCONSUMER_FLAGS=...]
#       -P PackageTest.cmake
# The CONSUMER_* variables (a sanitized OCE) build the user's project with
# OCE's compilers, and CONSUMER_FLAGS on every compile and link.
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  set(last_output "${out}${err}" PARENT_SCOPE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}${err}")
  endif()
endfunction()

function(expect_output program expected)
  execute_process(COMMAND ${program} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "${expected}")
    message(FATAL_ERROR "${program} printed '${out}' (exit ${rc}), "
                        "expected '${expected}'")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(src ${WORK_DIR}/src)
set(build ${WORK_DIR}/build)
file(COPY ${CONSUMER_SOURCE}/ DESTINATION ${src})

run(${CMAKE_COMMAND} --install ${OCE_BUILD_DIR} --prefix ${prefix})
set(consumer_args "")
if(CONSUMER_CXX_COMPILER)
  list(APPEND consumer_args -DCMAKE_C_COMPILER=${CONSUMER_C_COMPILER}
                            -DCMAKE_CXX_COMPILER=${CONSUMER_CXX_COMPILER})
endif()
if(CONSUMER_FLAGS)
  foreach(v C_FLAGS CXX_FLAGS EXE_LINKER_FLAGS SHARED_LINKER_FLAGS)
    list(APPEND consumer_args "-DCMAKE_${v}=${CONSUMER_FLAGS}")
  endforeach()
endif()
run(${CMAKE_COMMAND} -S ${src} -B ${build} -G "${GENERATOR}"
    -DCMAKE_PREFIX_PATH=${prefix} ${consumer_args})
run(${CMAKE_COMMAND} --build ${build})
if(NOT last_output MATCHES "ocepp .*main\\.oce")
  message(FATAL_ERROR "the build did not run ocepp:\n${last_output}")
endif()
expect_output(${build}/consumer
              "g = 9.81 m/s^2, oce 0.1.0, viewer embedded\n")

# Nothing changed: nothing is rebuilt.
run(${CMAKE_COMMAND} --build ${build})
if(last_output MATCHES "ocepp .*main\\.oce")
  message(FATAL_ERROR "ocepp ran again with nothing changed:\n${last_output}")
endif()

# Edit the header the .oce includes: ocepp and the compiler run again.
file(WRITE ${src}/include/planet.h
     "#pragma once\ninline constexpr double SurfaceGravity = 1.62;\n")
run(${CMAKE_COMMAND} --build ${build})
if(NOT last_output MATCHES "ocepp .*main\\.oce")
  message(FATAL_ERROR "editing an included header did not rerun ocepp:\n"
                      "${last_output}")
endif()
expect_output(${build}/consumer
              "g = 1.62 m/s^2, oce 0.1.0, viewer embedded\n")

# A C++ error in the .oce is reported at the .oce's line.
file(APPEND ${src}/main.oce "int broken = undeclared;\n")
execute_process(COMMAND ${CMAKE_COMMAND} --build ${build}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "main\\.oce:20:14: error: use of undeclared identifier 'undeclared'")
  message(FATAL_ERROR "expected ocepp's error at main.oce:20:14:\n${out}${err}")
endif()
message(STATUS "package test with ${GENERATOR}: ok")
