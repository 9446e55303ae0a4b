# ocepp: the OCE compiler, a Clang 16 LibTooling source-to-source translator.
# One library per stage folder (lib/<Stage>), one small driver (tools/ocepp).

configure_file(include/ocepp/Basic/Version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/ocepp/Basic/Version.h @ONLY)

add_library(ocepp_lib STATIC
  lib/Basic/Diagnostics.cpp
  lib/Basic/JsonLinesWriter.cpp
  lib/Basic/SarifWriter.cpp
  lib/Basic/SourceFile.cpp
  lib/Basic/StructuredDiagnostics.cpp
  lib/Dimension/Dimension.cpp
  lib/Prepass/ConstraintLowering.cpp
  lib/Prepass/DimensionLowering.cpp
  lib/Prepass/EventGraphCheck.cpp
  lib/Prepass/EventGraphLowering.cpp
  lib/Prepass/MacroExtensionCheck.cpp
  lib/Prepass/Prepass.cpp
  lib/Prepass/Rewriter.cpp
  lib/Prepass/Scanner.cpp
  lib/Prepass/Scopes.cpp
  lib/Prepass/SignificantTokens.cpp
  lib/Prepass/SourceMap.cpp
  lib/Prepass/Utf8.cpp
  lib/Frontend/ClangDiagnosticNames.cpp
  lib/Frontend/ClangParser.cpp
  lib/Frontend/LocationMapper.cpp
  lib/Analysis/Analysis.cpp
  lib/Analysis/DimensionCheck.cpp
  lib/Emit/DotEmitter.cpp
  lib/Emit/Emitter.cpp
  lib/Verify/Verifier.cpp
  lib/Driver/DiagnosticOutput.cpp
  lib/Driver/Driver.cpp
  lib/Driver/Isolation.cpp
  lib/Driver/Options.cpp
)
target_include_directories(ocepp_lib PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/include)
# LLVM's flags (-fno-exceptions, -fno-rtti, its defines) apply to ocepp only,
# never to the runtime or the tests of the runtime.
target_include_directories(ocepp_lib SYSTEM PUBLIC
  ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
separate_arguments(OCE_LLVM_DEFINITIONS NATIVE_COMMAND "${LLVM_DEFINITIONS}")
target_compile_definitions(ocepp_lib PUBLIC ${OCE_LLVM_DEFINITIONS})
if(NOT LLVM_ENABLE_RTTI)
  target_compile_options(ocepp_lib PUBLIC -fno-rtti)
endif()
if(NOT LLVM_ENABLE_EH)
  target_compile_options(ocepp_lib PUBLIC -fno-exceptions)
endif()
target_compile_options(ocepp_lib PRIVATE -Wall -Wextra -Wno-unused-parameter)
# The shared libraries Debian ships: one clang-cpp, one LLVM.
target_link_libraries(ocepp_lib PUBLIC clang-cpp LLVM)
# Coverage and sanitizers for the fuzz targets (OCE_FUZZ, cmake/Fuzzing.cmake).
oce_fuzz_instrument(ocepp_lib)

add_executable(ocepp tools/ocepp/ocepp.cpp)
target_link_libraries(ocepp PRIVATE ocepp_lib)
install(TARGETS ocepp EXPORT OCETargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
