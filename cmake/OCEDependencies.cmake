# Every dependency comes from Debian's packages and is found through its CMake
# config package. Nothing is downloaded at build time.

# Two LLVMs may be installed (Debian's default 14 on PATH and 16). Ask
# llvm-config-16 where LLVM 16's CMake files are so that 16 is found for sure.
find_program(OCE_LLVM_CONFIG NAMES llvm-config-16
             HINTS /usr/lib/llvm-16/bin
             DOC "llvm-config of LLVM 16")
set(_oce_llvm_hint "")
if(OCE_LLVM_CONFIG)
  execute_process(COMMAND ${OCE_LLVM_CONFIG} --cmakedir
                  OUTPUT_VARIABLE _oce_llvm_hint
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
find_package(LLVM 16 REQUIRED CONFIG HINTS ${_oce_llvm_hint} NO_DEFAULT_PATH)
find_package(Clang 16 REQUIRED CONFIG
             HINTS ${LLVM_DIR}/../clang ${_oce_llvm_hint}/../clang NO_DEFAULT_PATH)
message(STATUS "OCE: LLVM ${LLVM_PACKAGE_VERSION} in ${LLVM_INSTALL_PREFIX}")

# Clang 16's resource dir (stddef.h, intrinsics) baked into ocepp; ocepp's
# --resource-dir and OCEPP_RESOURCE_DIR override it at run time.
set(OCE_CLANG_RESOURCE_DIR
    "${LLVM_LIBRARY_DIR}/clang/${LLVM_VERSION_MAJOR}"
    CACHE PATH "Clang 16 resource directory used by ocepp by default")
if(NOT EXISTS "${OCE_CLANG_RESOURCE_DIR}/include/stddef.h")
  message(FATAL_ERROR "OCE: no Clang resource dir at ${OCE_CLANG_RESOURCE_DIR} "
                      "(install libclang-common-16-dev or set OCE_CLANG_RESOURCE_DIR)")
endif()

# lit and FileCheck ship in llvm-16-tools under LLVM 16's tree, not on PATH.
find_program(OCE_LIT NAMES lit.py lit
             HINTS ${LLVM_INSTALL_PREFIX}/build/utils/lit
             NO_DEFAULT_PATH)
find_program(OCE_FILECHECK FileCheck HINTS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
find_program(OCE_NOT not HINTS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
find_program(OCE_CLANGXX NAMES clang++-16 clang++ HINTS ${LLVM_TOOLS_BINARY_DIR}
             NO_DEFAULT_PATH)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(SUNDIALS 6.4 REQUIRED CONFIG)
find_package(Ceres 2.1 REQUIRED CONFIG)
# NLopt: the constrained NLP solvers (SLSQP, AUGLAG, COBYLA) behind
# oce::minimize for general constraints; see docs/numerics.md.
find_package(NLopt 2.7 REQUIRED CONFIG)
# Boost.Math (header-only): bracketed scalar root finding (TOMS 748).
find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS headers)
# LAPACK: banded LU (dgbtrf/dgbtrs), which Eigen does not provide.
find_package(LAPACK REQUIRED)
# tinygltf: the glTF back end of the render layer (Debian: libtinygltf-dev).
find_package(TinyGLTF 2.7 REQUIRED CONFIG)
# Threads: the partitioning layer's thread pool (std::thread).
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED CONFIG)
find_package(benchmark CONFIG)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
