# Helpers shared by every target of the project.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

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
# fixed from the start. Every module is installed with its include/ tree and exported as
# sumonav::<name> (sumonav_install_package), so a new module needs no install rule of its own.
function(sumonav_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target sumonav_${name})
  if(M_SOURCES)
    add_library(${target} STATIC ${M_SOURCES})
    set(scope PUBLIC)
    target_link_libraries(${target} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
    set_target_properties(${target} PROPERTIES OUTPUT_NAME sumonav_${name})
    sumonav_warnings(${target})
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
    target_link_libraries(${target} INTERFACE ${M_DEPS})
  endif()
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/include")
    target_include_directories(${target} ${scope}
      "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
      "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
    install(DIRECTORY include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT sumonavTargets ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  add_library(sumonav::${name} ALIAS ${target})
endfunction()

# sumonav_install_package(): lib/cmake/sumonav with the exported module targets, the package
# config and its version file, and the helpers the config shares with this build to define
# the imported targets of dependencies that ship no CMake config of their own. Called once,
# after every module; the export set is complete at generate time whatever the call order.
function(sumonav_install_package)
  set(dir "${CMAKE_INSTALL_LIBDIR}/cmake/sumonav")
  install(EXPORT sumonavTargets NAMESPACE sumonav:: DESTINATION "${dir}" FILE sumonavTargets.cmake)
  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/sumonavConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/sumonavConfig.cmake" INSTALL_DESTINATION "${dir}")
  # 0.x: a minor release may change the API, so only the same minor version is compatible.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/sumonavConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES
    "${PROJECT_BINARY_DIR}/sumonavConfig.cmake" "${PROJECT_BINARY_DIR}/sumonavConfigVersion.cmake"
    "${PROJECT_SOURCE_DIR}/cmake/sumonavGeographicLib.cmake" "${PROJECT_SOURCE_DIR}/cmake/sumonavSumo.cmake"
    DESTINATION "${dir}")
endfunction()
