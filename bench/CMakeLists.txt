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

# Zero overhead: the same kernel on double and on dimension-checked
# quantities (the .oce goes through ocepp), same flags (-O2). The harness
# checks they agree bit for bit, then times both; the kernels' code sizes are
# printed by the bench-dimensions-size target.
if(benchmark_FOUND)
  add_library(oce_chain_double OBJECT dimensions/ChainDouble.cpp)
  oce_add_library(oce_chain_quantities STATIC dimensions/ChainQuantities.oce)
  target_link_libraries(oce_chain_quantities PUBLIC OCE::stdlib)
  target_include_directories(oce_chain_quantities PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/dimensions)
  foreach(t oce_chain_double oce_chain_quantities)
    target_compile_options(${t} PRIVATE -O2)
  endforeach()
  add_executable(oce_dimensions_bench dimensions/ChainBench.cpp
                 $<TARGET_OBJECTS:oce_chain_double>)
  target_link_libraries(oce_dimensions_bench PRIVATE oce_chain_quantities
                        benchmark::benchmark)
  add_custom_target(bench-dimensions-size
    COMMAND nm -S --size-sort -C $<TARGET_OBJECTS:oce_chain_double>
            $<TARGET_FILE:oce_chain_quantities>
    DEPENDS oce_chain_double oce_chain_quantities
    COMMAND_EXPAND_LISTS
    COMMENT "Code size of the chain kernel on double and on quantities")
endif()
if(benchmark_FOUND)
  add_custom_target(bench-dimensions-instructions
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dimensions/count-instructions.sh
            $<TARGET_FILE:oce_dimensions_bench>
    DEPENDS oce_dimensions_bench
    USES_TERMINAL
    COMMENT "Instructions of the chain kernel on double and on quantities (callgrind)")
endif()

# ocepp on a 2,000-line dimensioned program against clang++-16 -fsyntax-only
# on ocepp's output of it: what the dimension check adds to the parse.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/dimensioned_2000.oce
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dimensions/generate_program.py
          ${CMAKE_CURRENT_BINARY_DIR}/dimensioned_2000.oce --lines 2000
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dimensions/generate_program.py)
add_custom_target(bench-ocepp-dimensions
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ocepp/compare_with_clang.py
          --ocepp $<TARGET_FILE:ocepp> --clang ${OCE_CLANGXX} --clang-on-output
          --out ${CMAKE_CURRENT_BINARY_DIR}/ocepp-dimensions-vs-clang.md
          ${CMAKE_CURRENT_BINARY_DIR}/dimensioned_2000.oce
          -- -std=c++17 -I${PROJECT_BINARY_DIR}/stdlib/include
  DEPENDS ocepp oce_stdlib_headers ${CMAKE_CURRENT_BINARY_DIR}/dimensioned_2000.oce
  USES_TERMINAL
  COMMENT "ocepp on 2,000 dimensioned lines vs clang++-16 -fsyntax-only on its output")

# ocepp's time and peak memory on 1k, 10k and 100k-line dimensioned programs
# with eventgraphs and constraints, against clang++-16 -fsyntax-only on its
# output (issue 9). Prints a Markdown table.
add_custom_target(bench-ocepp-scaling
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ocepp/scaling.py
          --ocepp $<TARGET_FILE:ocepp> --clang ${OCE_CLANGXX}
          -- -std=c++17 -I${PROJECT_SOURCE_DIR}/runtime/include
          -I${PROJECT_BINARY_DIR}/runtime/include
          -I${PROJECT_BINARY_DIR}/stdlib/include -isystem ${_bench_eigen}
  DEPENDS ocepp oce_stdlib_headers
  USES_TERMINAL
  COMMENT "ocepp's time and memory on 1k, 10k and 100k lines")

# Layer 4's linear systems: dense LU against sparse LU as n grows.
if(benchmark_FOUND)
  add_executable(oce_linear_solve_bench numerics/LinearSolveBench.cpp)
  target_link_libraries(oce_linear_solve_bench PRIVATE OCE::runtime benchmark::benchmark)
endif()
# Paths: BezPath's evaluations and its arc-length re-parametrization.
if(benchmark_FOUND)
  add_executable(oce_path_bench structuring/PathBench.cpp)
  target_link_libraries(oce_path_bench PRIVATE OCE::runtime benchmark::benchmark)
endif()
# GenericOde against CVODE called directly (same problem, same settings).
if(benchmark_FOUND)
  add_executable(oce_ode_bench numerics/OdeBench.cpp)
  target_link_libraries(oce_ode_bench PRIVATE OCE::runtime benchmark::benchmark)
  # Event graphs against a hand-written CVODE root-finding loop.
  add_executable(oce_events_bench sequencing/BouncingBench.cpp)
  # Inverse dynamics: scene S1 (a chain of boxes).
  add_executable(oce_chain_bench dynamics/ChainBench.cpp)
  target_link_libraries(oce_chain_bench PRIVATE OCE::runtime)
  target_link_libraries(oce_events_bench PRIVATE OCE::runtime benchmark::benchmark)
endif()
# Inverse dynamics: scene S2 (a mass-spring cube nailed at a corner), on the
# runtime alone; figures and method in docs/dynamics.md.
add_executable(oce_cube_bench dynamics/CubeBench.cpp)
target_link_libraries(oce_cube_bench PRIVATE OCE::runtime)

# Partitioning: K independent inverse-dynamics systems, sequentially and on
# 1 and 2 threads; figures and method in docs/partitioning.md.
add_executable(oce_partitioning_bench partitioning/IndependentBench.cpp)
target_link_libraries(oce_partitioning_bench PRIVATE OCE::runtime)

# Scale (issue 9, item 5): event graphs and constraint systems by size; the
# sizes of docs/performance.md are run by scale/run.sh.
add_executable(oce_scale_bench scale/ScaleBench.cpp)
target_include_directories(oce_scale_bench PRIVATE
  ${PROJECT_SOURCE_DIR}/test/unit/scale)
target_link_libraries(oce_scale_bench PRIVATE OCE::runtime)
