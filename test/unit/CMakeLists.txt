# Unit tests of the runtime: built with the runtime's flags (exceptions, RTTI).
add_executable(oce_runtime_tests
  runtime/ObjectTest.cpp
  runtime/StateArchiveTest.cpp
  runtime/LapackTest.cpp
  runtime/LibrariesTest.cpp
  runtime/LinearSystemTest.cpp
  runtime/MatrixTest.cpp
  runtime/RotationTest.cpp
  runtime/SpringLanesTest.cpp
  runtime/OdeTest.cpp
  runtime/FailureModesTest.cpp
  runtime/NVectorKernelsTest.cpp
  runtime/DaeTest.cpp
  runtime/OptimizeTest.cpp
  runtime/RootsTest.cpp
  runtime/FrameTest.cpp
  runtime/OptPathTest.cpp
  runtime/StationRouteTest.cpp
  runtime/TimeSeriesTest.cpp
  runtime/HtmlViewerTest.cpp
  runtime/ProgressBarTest.cpp
  render/GltfTest.cpp
  render/PovRayTest.cpp
  render/RenderTest.cpp
  runtime/PathTest.cpp
  runtime/SvgPathTest.cpp
  runtime/AutoDiffTest.cpp
  runtime/AnnealingTest.cpp
  runtime/ConditionTest.cpp
  runtime/EventArmingTest.cpp
  runtime/EventGraphTest.cpp
  runtime/GeneralizedFrameTest.cpp
  runtime/InverseDynamicsTest.cpp
  runtime/InverseKinematicsTest.cpp
  runtime/LagrangianTest.cpp
  runtime/Robot3Test.cpp
  runtime/VariationalTest.cpp
  runtime/SubsystemsTest.cpp
  runtime/PartitioningTest.cpp)
target_link_libraries(oce_runtime_tests PRIVATE OCE::runtime GTest::gtest_main
                                               TinyGLTF::TinyGLTF)
# The POV-Ray back end's test traces its frames with Debian's povray.
find_program(OCE_POVRAY povray REQUIRED)
target_compile_definitions(oce_runtime_tests PRIVATE
  OCE_POVRAY="${OCE_POVRAY}")
# NVectorKernelsTest checks a header private to the runtime's sources.
target_include_directories(oce_runtime_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/runtime/src/generic)
# The headers nearly every test includes, parsed once for the 38 sources
# (CPU summed over them: g++ 169 s -> 133 s, clang with ASan+UBSan 239 s ->
# 189 s, each with the header's own compile).
target_precompile_headers(oce_runtime_tests PRIVATE
  <gtest/gtest.h> <Eigen/Dense> <cmath> <functional> <memory> <string> <vector>)
gtest_discover_tests(oce_runtime_tests TEST_PREFIX "runtime.")

# Expressions that must not allocate, counted by Eigen's EIGEN_RUNTIME_NO_MALLOC
# instrument: a program of its own, so that no other translation unit brings
# Eigen's unchecked inline allocator (see the file's header).
add_executable(oce_nomalloc_tests runtime/MatrixNoMallocTest.cpp)
target_link_libraries(oce_nomalloc_tests PRIVATE OCE::runtime GTest::gtest_main)
gtest_discover_tests(oce_nomalloc_tests TEST_PREFIX "runtime.")

# Unit tests of ocepp's stages: built with LLVM's flags, like ocepp.
add_executable(ocepp_unit_tests
  ocepp/ScannerTest.cpp
  ocepp/SignificantTokensTest.cpp
  ocepp/SourceMapTest.cpp
  ocepp/EmitterTest.cpp
  ocepp/OptionsTest.cpp
  ocepp/StructuredDiagnosticsTest.cpp
  ocepp/VerifierTest.cpp
  ocepp/DimensionTest.cpp
  ocepp/ConstraintTest.cpp
  ocepp/EventGraphTest.cpp
  ocepp/ClangParserTest.cpp)
target_link_libraries(ocepp_unit_tests PRIVATE ocepp_lib GTest::gtest_main)
gtest_discover_tests(ocepp_unit_tests TEST_PREFIX "ocepp.")

# The stdlib's quantities, built through ocepp (which checks every formula).
oce_add_executable(oce_stdlib_tests stdlib/QuantitiesTest.oce stdlib/VectorsTest.oce)
target_link_libraries(oce_stdlib_tests PRIVATE OCE::stdlib GTest::gtest_main)
gtest_discover_tests(oce_stdlib_tests TEST_PREFIX "stdlib.")

# Event graphs written with the eventgraph syntax, built through ocepp, run
# against closed forms (the thesis's bouncing ball).
oce_add_executable(oce_eventgraph_tests eventgraph/BouncingBallTest.oce)
target_link_libraries(oce_eventgraph_tests PRIVATE OCE::stdlib GTest::gtest_main)
gtest_discover_tests(oce_eventgraph_tests TEST_PREFIX "eventgraph.")

# Constraint declarations and constraints blocks, built through ocepp, run
# against the critically damped law and the runtime API.
oce_add_executable(oce_constraint_tests constraints/ConstraintSyntaxTest.oce)
target_link_libraries(oce_constraint_tests PRIVATE OCE::stdlib GTest::gtest_main)
gtest_discover_tests(oce_constraint_tests TEST_PREFIX "constraints.")

# Scale (issue 9, item 5): an event graph of 10,000 units and an
# inverse-dynamics system of 100,000 constraint rows, run at full size against
# closed forms. A program of their own, so that they can be run (and timed,
# by bench/) apart from the rest.
add_executable(oce_scale_tests scale/EventGraphScaleTest.cpp
                               scale/ConstraintScaleTest.cpp)
target_link_libraries(oce_scale_tests PRIVATE OCE::runtime GTest::gtest_main)
gtest_discover_tests(oce_scale_tests TEST_PREFIX "scale.")

# The same ring in the eventgraph syntax, written at build time by
# generate_ring.py, through ocepp, built and run. ocepp lowers a graph this
# big in chunks of 100 items, one member function each, so g++'s time on it
# is linear (docs/eventgraphs.md, "Big graphs"). At -O0 it is still 8 ms of
# CPU a unit (two lambdas a unit pair): 4,000 units here (the target, ocepp
# included, 62 s of CPU), as 10,000 would add about a minute more to CI's
# build. docs/performance.md has the figures and how to measure them
# (bench/scale/run.sh BUILD ocepp); the 10,000-unit file goes through ocepp
# in test/lit/eventgraph/scale.test.
set(_ring_oce ${CMAKE_CURRENT_BINARY_DIR}/scale/EventGraphRing.oce)
add_custom_command(OUTPUT ${_ring_oce}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/scale
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scale/generate_ring.py
          4000 2 ${_ring_oce}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scale/generate_ring.py
  COMMENT "generate_ring.py: a 4,000-unit eventgraph"
  VERBATIM)
oce_add_executable(oce_scale_ocepp_tests ${_ring_oce})
# A test needs no optimisation, and g++ -O2 takes several times as long.
target_compile_options(oce_scale_ocepp_tests PRIVATE -O0)
target_include_directories(oce_scale_ocepp_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/scale)
target_link_libraries(oce_scale_ocepp_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(oce_scale_ocepp_tests TEST_PREFIX "scale.")
