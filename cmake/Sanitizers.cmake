# OCE_SANITIZE: build everything with AddressSanitizer (which includes
# LeakSanitizer) and UndefinedBehaviorSanitizer, so that the whole test suite
# also runs sanitized (the `sanitize` preset; docs/sanitizers.md).
#
# The flags go on every target this tree compiles and links -- the runtime,
# ocepp, the stdlib, the samples, the tests and benchmarks, and the C++ that
# ocepp generates for them -- because they are directory-wide options set here,
# before any add_subdirectory. Builds that run in their own CMake project at
# test time (the installed-package test) get them through OCE_SANITIZE_FLAGS;
# see test/CMakeLists.txt.
#
# -fno-sanitize-recover=all: the first finding aborts the test, so none goes
# unnoticed in a passing run. -fno-sanitize=object-size: UBSan's check of
# accesses against __builtin_object_size finds nothing ASan's redzones
# around every heap, stack and global object do not (it sees whole objects
# too), and it was the costliest check to compile: clang -O1 CPU per file
# 49 -> 36 s (LinearSystem.cpp), 30 -> 21 s (InverseDynamics.cpp),
# 25 -> 21 s (GeneralizedFrameTest.cpp). ocepp is compiled with -fno-rtti
# (as LLVM is); Clang drops the vptr check, which needs RTTI, for those files
# on its own.

include_guard(GLOBAL)

option(OCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(OCE_SANITIZE_FLAGS "")
if(OCE_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OCE_SANITIZE needs Clang (the `sanitize` preset uses clang-16 "
                        "and clang++-16); this build uses ${CMAKE_CXX_COMPILER_ID}.")
  endif()
  set(OCE_SANITIZE_FLAGS
      -fsanitize=address,undefined -fno-sanitize=object-size -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${OCE_SANITIZE_FLAGS})
  add_link_options(${OCE_SANITIZE_FLAGS})
  message(STATUS "OCE: ASan+UBSan on (${OCE_SANITIZE_FLAGS})")
endif()
