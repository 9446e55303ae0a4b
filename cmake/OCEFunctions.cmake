# OCE's CMake functions: build .oce sources through ocepp, then the C++
# compiler, and link the OCE runtime.
#
#   oce_add_executable(<name> <source>... [OCEPP_ARGS <arg>...])
#   oce_add_library(<name> [STATIC|SHARED] <source>... [OCEPP_ARGS <arg>...])
#   oce_target_sources(<target> <source>... [OCEPP_ARGS <arg>...])
#   oce_lower_source(<out-var> <target> <source> [OCEPP_ARGS <arg>...])
#   oce_add_header_library(<name> PREFIX <dir> <source.oce>...
#                          [OCEPP_ARGS <arg>...])
#
# A .oce source is translated by ocepp into <build>/oce_generated/<target>/
# <hash>/<source>.cpp, which is compiled as the target's C++. ocepp sees the
# target's include directories, definitions and C++ standard, including those
# of what it links (OCE::runtime, Eigen, ...), so it finds the headers and
# macros the compiler will. Compile options are not passed: they are the C++
# compiler's (g++'s warnings would be unknown to Clang); pass what Clang must
# see with OCEPP_ARGS -- <clang args>. ocepp writes a dependency file, so
# editing any header the .oce includes runs ocepp again. Other sources are
# added unchanged.
#
# OCE_OCEPP_TARGET names the ocepp executable target: ocepp in OCE's own
# tree, OCE::ocepp from an installed package.

include_guard(GLOBAL)

if(NOT OCE_OCEPP_TARGET)
  set(OCE_OCEPP_TARGET ocepp)
endif()

function(oce_lower_source out_var target source)
  cmake_parse_arguments(PARSE_ARGV 3 ARG "" "" "OCEPP_ARGS")
  get_filename_component(abs "${source}" ABSOLUTE)
  get_filename_component(name "${source}" NAME)
  string(MD5 tag "${abs}")
  string(SUBSTRING "${tag}" 0 8 tag)
  set(outdir "${CMAKE_CURRENT_BINARY_DIR}/oce_generated/${target}/${tag}")
  set(out "${outdir}/${name}.cpp")
  # Make does not create an output's folder; ocepp writes its files there.
  file(MAKE_DIRECTORY "${outdir}")

  # Once each: every imported target that ocepp's users link brings its own
  # copy of /usr/include, fifteen of them for a sample.
  set(incs "$<REMOVE_DUPLICATES:$<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>>")
  set(defs "$<TARGET_PROPERTY:${target},COMPILE_DEFINITIONS>")
  set(std "$<TARGET_PROPERTY:${target},CXX_STANDARD>")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${OCE_OCEPP_TARGET} "${abs}" -o "${out}" "--depfile=${out}.d"
            "-std=c++$<IF:$<BOOL:${std}>,${std},17>"
            "$<$<BOOL:${incs}>:-I$<JOIN:${incs},;-I>>"
            "$<$<BOOL:${defs}>:-D$<JOIN:${defs},;-D>>"
            ${ARG_OCEPP_ARGS}
    DEPENDS "${abs}" ${OCE_OCEPP_TARGET}
    DEPFILE "${out}.d"
    COMMENT "ocepp ${source}"
    COMMAND_EXPAND_LISTS
    VERBATIM)
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(oce_target_sources target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "OCEPP_ARGS")
  foreach(source IN LISTS ARG_UNPARSED_ARGUMENTS)
    if(source MATCHES "\\.oce$")
      oce_lower_source(generated ${target} "${source}" OCEPP_ARGS ${ARG_OCEPP_ARGS})
      target_sources(${target} PRIVATE "${generated}")
      # Quoted includes of the .oce resolve next to it, as they did for ocepp.
      get_filename_component(abs "${source}" ABSOLUTE)
      get_filename_component(dir "${abs}" DIRECTORY)
      target_include_directories(${target} PRIVATE "${dir}")
    else()
      target_sources(${target} PRIVATE "${source}")
    endif()
  endforeach()
endfunction()

function(oce_add_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "OCEPP_ARGS")
  add_executable(${name})
  oce_target_sources(${name} ${ARG_UNPARSED_ARGUMENTS} OCEPP_ARGS ${ARG_OCEPP_ARGS})
  target_link_libraries(${name} PRIVATE OCE::runtime)
endfunction()

function(oce_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "STATIC;SHARED" "" "OCEPP_ARGS")
  set(kind "")
  if(ARG_STATIC)
    set(kind STATIC)
  elseif(ARG_SHARED)
    set(kind SHARED)
  endif()
  add_library(${name} ${kind})
  oce_target_sources(${name} ${ARG_UNPARSED_ARGUMENTS} OCEPP_ARGS ${ARG_OCEPP_ARGS})
  target_link_libraries(${name} PUBLIC OCE::runtime)
endfunction()

# A header-only library written in .oce: each <source>.oce is translated by
# ocepp into <build>/include/<PREFIX>/<source>.h (its #line directives lead
# the C++ compiler back to the .oce), and <name> is an INTERFACE library
# whose users include <PREFIX/source.h>. Linking it also links OCE::runtime.
function(oce_add_header_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "PREFIX" "OCEPP_ARGS")
  set(include_dir "${CMAKE_CURRENT_BINARY_DIR}/include")
  add_library(${name} INTERFACE)
  target_include_directories(${name} INTERFACE
    "$<BUILD_INTERFACE:${include_dir}>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_link_libraries(${name} INTERFACE OCE::runtime)
  # ocepp sees what the library's users will: its own headers (so one may
  # include another, generated before it) and those of what it links.
  set(incs "$<REMOVE_DUPLICATES:$<TARGET_PROPERTY:${name},INTERFACE_INCLUDE_DIRECTORIES>>")
  set(headers "")
  foreach(source IN LISTS ARG_UNPARSED_ARGUMENTS)
    get_filename_component(abs "${source}" ABSOLUTE)
    get_filename_component(stem "${source}" NAME_WE)
    set(out "${include_dir}/${ARG_PREFIX}/${stem}.h")
    get_filename_component(outdir "${out}" DIRECTORY)
    file(MAKE_DIRECTORY "${outdir}")
    add_custom_command(
      OUTPUT "${out}"
      COMMAND ${OCE_OCEPP_TARGET} "${abs}" -o "${out}" "--depfile=${out}.d"
              "$<$<BOOL:${incs}>:-I$<JOIN:${incs},;-I>>"
              ${ARG_OCEPP_ARGS}
      DEPENDS "${abs}" ${OCE_OCEPP_TARGET} ${headers}
      DEPFILE "${out}.d"
      COMMENT "ocepp ${source} -> ${ARG_PREFIX}/${stem}.h"
      COMMAND_EXPAND_LISTS
      VERBATIM)
    list(APPEND headers "${out}")
  endforeach()
  add_custom_target(${name}_headers DEPENDS ${headers})
  add_dependencies(${name} ${name}_headers)
  set_property(TARGET ${name} PROPERTY OCE_GENERATED_HEADERS "${headers}")
endfunction()
