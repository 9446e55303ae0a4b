# Unit tests of the runtime: built with the runtime's flags (exceptions, RTTI).
add_executable(oce_runtime_tests
  runtime/ObjectTest.cpp
  runtime/StateArchiveTest.cpp
  runtime/LibrariesTest.cpp
  runtime/LinearSystemTest.cpp
  runtime/RotationTest.cpp
  runtime/OdeTest.cpp
  runtime/FrameTest.cpp
  runtime/PathTest.cpp
  runtime/SvgPathTest.cpp
  runtime/AutoDiffTest.cpp
  runtime/EventGraphTest.cpp
  runtime/ConditionTest.cpp)
target_link_libraries(oce_runtime_tests PRIVATE OCE::runtime GTest::gtest_main)
gtest_discover_tests(oce_runtime_tests TEST_PREFIX "runtime.")

# Unit tests of ocepp's stages: built with LLVM's flags, like ocepp.
add_executable(ocepp_unit_tests
  ocepp/ScannerTest.cpp
  ocepp/SourceMapTest.cpp
  ocepp/EmitterTest.cpp
  ocepp/OptionsTest.cpp
  ocepp/VerifierTest.cpp
  ocepp/DimensionTest.cpp
  ocepp/EventGraphTest.cpp)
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
