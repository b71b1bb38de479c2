# Helpers shared by every target of the project.

# sumonav_warnings(<target>): the project's warning set on one target, as errors when
# SUMONAV_WARNINGS_AS_ERRORS is on. Floating-point contraction is off everywhere so that the
# same seed gives bit-identical numbers on every architecture (FMA contraction would not).
function(sumonav_warnings target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
    -Wformat=2 -Wimplicit-fallthrough -ffp-contract=off)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string concatenation at
  # -O3 (GCC bug 105329); the warning stays on for other compilers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(SUMONAV_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# sumonav_module(<name> [SOURCES ...] [DEPS ...] [PRIVATE_DEPS ...]): the library target of
# one top-level module, aliased sumonav::<name>. A module whose code has not landed yet is an
# INTERFACE target carrying only its allowed dependencies, so the arrows of DESIGN.md are
# fixed from the start.
function(sumonav_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target sumonav_${name})
  if(M_SOURCES)
    add_library(${target} STATIC ${M_SOURCES})
    target_include_directories(${target} PUBLIC
      "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
    target_link_libraries(${target} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
    set_target_properties(${target} PROPERTIES OUTPUT_NAME sumonav_${name})
    sumonav_warnings(${target})
  else()
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE ${M_DEPS})
  endif()
  add_library(sumonav::${name} ALIAS ${target})
endfunction()
