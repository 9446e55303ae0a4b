# The OCE runtime: one library, public headers under include/oce/, folders named
# after the thesis's refinement layers (see README.md).

configure_file(src/Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/oce/Version.h
               @ONLY)

add_library(oce_runtime
  src/approaches/InverseDynamics.cpp
  src/approaches/InverseKinematics.cpp
  src/approaches/Lagrangian.cpp
  src/approaches/OptPath.cpp
  src/approaches/Robot3.cpp
  src/approaches/StationRoute.cpp
  src/approaches/Variational.cpp
  src/core/Object.cpp
  src/core/StateArchive.cpp
  src/generic/Dae.cpp
  src/generic/LinearSystem.cpp
  src/generic/NVectorKernels.cpp
  src/generic/Ode.cpp
  src/generic/Optimize.cpp
  src/generic/Roots.cpp
  src/mathspec/Body.cpp
  src/mathspec/BodyRender.cpp
  src/mathspec/Constraint.cpp
  src/mathspec/ConstraintRender.cpp
  src/mathspec/FlexibleBody.cpp
  src/mathspec/RigidBody.cpp
  src/mathspec/SpringLanes.cpp
  src/numerical/Lapack.cpp
  src/numerical/Libraries.cpp
  src/partitioning/IndependentSubsystems.cpp
  src/partitioning/SequencedSubsystems.cpp
  src/partitioning/ThreadPool.cpp
  src/render/Camera.cpp
  src/render/Canvas.cpp
  src/render/Gltf.cpp
  src/render/HtmlViewer.cpp
  src/render/JsonString.cpp
  src/render/PovRay.cpp
  src/render/ProgressBar.cpp
  src/render/Recorder.cpp
  src/render/RenderList.cpp
  src/render/RunPictures.cpp
  src/render/Shape.cpp
  src/render/Tessellation.cpp
  src/render/TimeSeries.cpp
  src/sequencing/Behavior.cpp
  src/sequencing/EventGraph.cpp
  src/sequencing/Subsystems.cpp
  src/structuring/BandMatrix.cpp
  src/structuring/CedPath.cpp
  src/structuring/Frame.cpp
  src/structuring/GeneralizedFrame.cpp
  src/structuring/Matrix.cpp
  src/structuring/Path.cpp
  src/structuring/Rotation.cpp
  src/structuring/SparseMatrix.cpp
  src/structuring/SvgPath.cpp
  src/structuring/TriangularMatrix.cpp
  src/structuring/Vector.cpp
)
add_library(OCE::runtime ALIAS oce_runtime)
set_target_properties(oce_runtime PROPERTIES EXPORT_NAME runtime
                                             OUTPUT_NAME oce)
target_compile_features(oce_runtime PUBLIC cxx_std_17)
target_include_directories(oce_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Headers private to the sources ("core/Describe.h").
target_include_directories(oce_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(oce_runtime PUBLIC
  Eigen3::Eigen
  Ceres::ceres
  SUNDIALS::generic_shared SUNDIALS::cvode_shared SUNDIALS::arkode_shared
  SUNDIALS::kinsol_shared SUNDIALS::ida_shared
  SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
  SUNDIALS::sunlinsolspgmr_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunnonlinsolfixedpoint_shared
  NLopt::nlopt Boost::headers LAPACK::LAPACK Threads::Threads)
# tinygltf writes the glTF back end's files; no public header names it.
target_link_libraries(oce_runtime PRIVATE TinyGLTF::TinyGLTF)
target_compile_options(oce_runtime PRIVATE -Wall -Wextra)
# writeHtmlViewer's page and script, bundled from viewer/ (cmake/OCEViewer.cmake).
oce_add_viewer_assets(oce_runtime)

install(TARGETS oce_runtime EXPORT OCETargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/oce ${CMAKE_CURRENT_BINARY_DIR}/include/oce
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")

# The springs' force loop is written to be vectorised: that needs -O3's
# cost model, sqrt without errno (its argument is a squared length) and
# leave to compute a value that a select then drops (the square root and
# division for coincident ends, whose force is zero).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/mathspec/SpringLanes.cpp
    PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
endif()
# The sources are compiled in four batches of up to 14 (CMake's unity build):
# each batch parses Eigen's, Ceres' and SUNDIALS' headers and instantiates
# their templates once, not once per file. Measured, CPU summed over the
# library: g++ -O2 -g1 209 s -> 140 s; clang -O1 with ASan+UBSan 267 s ->
# 199 s. The sources' file-local names must then differ (shared ones live in
# src/core/Describe.h). OCE_UNITY_BUILD=OFF compiles each source on its own,
# which checks that each includes what it uses.
option(OCE_UNITY_BUILD "Compile the runtime's sources in batches (unity build)" ON)
set_target_properties(oce_runtime PROPERTIES UNITY_BUILD ${OCE_UNITY_BUILD}
                                             UNITY_BUILD_BATCH_SIZE 14)
