# OCE_FUZZ: libFuzzer targets of ocepp's stages (test/fuzz, docs/fuzzing.md).
#
# libFuzzer is part of Clang (Debian: libclang-rt-16-dev), so the option needs
# clang++ as the C++ compiler. When it is ON:
#   - the code under test (ocepp_lib) is compiled with
#     -fsanitize=fuzzer-no-link, the coverage libFuzzer steers by;
#   - each fuzz target is compiled and linked with -fsanitize=fuzzer;
#   - both get AddressSanitizer and UndefinedBehaviorSanitizer, from
#     OCE_SANITIZE when that is ON (cmake/Sanitizers.cmake applies them to the
#     whole build), or added here to these targets only, so that OCE_FUZZ
#     works alone.
# Undefined behaviour stops the run (-fno-sanitize-recover), so that the
# fuzzer reports it as a crash.

option(OCE_FUZZ "Build the libFuzzer targets of ocepp (needs Clang)" OFF)

if(OCE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR
      "OCE_FUZZ needs Clang's libFuzzer, but the C++ compiler is "
      "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a fresh "
      "build directory with -DCMAKE_CXX_COMPILER=clang++-16 "
      "-DCMAKE_C_COMPILER=clang-16 -DOCE_FUZZ=ON (docs/fuzzing.md).")
  endif()
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
  check_cxx_source_compiles([[
    #include <cstddef>
    #include <cstdint>
    extern "C" int LLVMFuzzerTestOneInput(const uint8_t *, size_t) {
      return 0;
    }]] OCE_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT OCE_HAVE_LIBFUZZER)
    message(FATAL_ERROR
      "OCE_FUZZ: ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer; "
      "install Clang's runtimes (Debian: libclang-rt-16-dev).")
  endif()
endif()

# The sanitizers the fuzz targets and their library need beyond what
# OCE_SANITIZE already applies to the whole build (read when the targets are
# made, so that the order of the includes does not matter).
macro(_oce_fuzz_sanitizers out)
  if(OCE_SANITIZE)
    set(${out} "")
  else()
    set(${out} address,undefined)
  endif()
endmacro()

# Instruments library \p target, code under test, for the fuzz targets:
# coverage for libFuzzer, and the sanitizers for it and whatever links it.
function(oce_fuzz_instrument target)
  if(NOT OCE_FUZZ)
    return()
  endif()
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  _oce_fuzz_sanitizers(sanitizers)
  if(sanitizers)
    target_compile_options(${target} PRIVATE
      -fsanitize=${sanitizers} -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  endif()
  # The sanitizer runtimes define the coverage callbacks, so whatever links
  # the library (ocepp, its unit tests) links them too, whether or not
  # OCE_SANITIZE already does.
  target_link_options(${target} INTERFACE -fsanitize=address,undefined)
endfunction()

# A fuzz target: an executable of \p sources whose LLVMFuzzerTestOneInput
# libFuzzer's main drives.
function(oce_add_fuzz_target target)
  add_executable(${target} ${ARGN})
  set(flags -fsanitize=fuzzer)
  _oce_fuzz_sanitizers(sanitizers)
  if(sanitizers)
    string(APPEND flags ",${sanitizers}")
  endif()
  target_compile_options(${target} PRIVATE ${flags}
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE ${flags})
endfunction()
