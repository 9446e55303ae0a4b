# Benchmarks: measured on purpose, never as timed unit tests. Figures and how
# to reproduce them are in docs/performance.md.

if(benchmark_FOUND)
  add_executable(ocepp_prepass_bench ocepp/PrepassBench.cpp)
  target_link_libraries(ocepp_prepass_bench PRIVATE ocepp_lib benchmark::benchmark)
endif()

# ocepp against clang++-16 -fsyntax-only on the same file (a small harness
# that alternates the two and compares median CPU times).
get_target_property(_bench_eigen Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _bench_eigen 0 _bench_eigen)
add_custom_target(bench-ocepp
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ocepp/compare_with_clang.py
          --ocepp $<TARGET_FILE:ocepp> --clang ${OCE_CLANGXX}
          --out ${CMAKE_CURRENT_BINARY_DIR}/ocepp-vs-clang.md
          ${CMAKE_CURRENT_SOURCE_DIR}/ocepp/eigen_vector_cmath.oce
          -- -std=c++17 -I${_bench_eigen}
  DEPENDS ocepp
  USES_TERMINAL
  COMMENT "ocepp vs clang++-16 -fsyntax-only (results in ${CMAKE_CURRENT_BINARY_DIR}/ocepp-vs-clang.md)")
