# cmake -DCLANG_FORMAT=<exe> -DSOURCE_DIR=<repo> -P CheckFormat.cmake
# Fails when a C++ source of the project is not clang-format clean.
file(GLOB_RECURSE sources
  ${SOURCE_DIR}/ocepp/*.cpp ${SOURCE_DIR}/ocepp/*.h
  ${SOURCE_DIR}/runtime/*.cpp ${SOURCE_DIR}/runtime/*.h
  ${SOURCE_DIR}/test/unit/*.cpp ${SOURCE_DIR}/test/unit/*.h
  ${SOURCE_DIR}/test/viewer/*.cpp ${SOURCE_DIR}/test/pictures/*.cpp
  ${SOURCE_DIR}/test/fuzz/*.cpp ${SOURCE_DIR}/test/fuzz/*.h
  ${SOURCE_DIR}/bench/*.cpp)
set(bad "")
foreach(f IN LISTS sources)
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${f}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
    string(APPEND bad "\n  ${rel}")
  endif()
endforeach()
list(LENGTH sources count)
if(bad)
  message(FATAL_ERROR "not clang-format clean (run clang-format -i):${bad}")
endif()
message(STATUS "${count} sources are clang-format clean")
