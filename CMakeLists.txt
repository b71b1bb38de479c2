cmake_minimum_required(VERSION 3.25)
project(sumonav VERSION 0.1.0 DESCRIPTION "Land-vehicle integrated navigation testbed" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SUMONAV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI turns this on)" OFF)
option(SUMONAV_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SUMONAV_BUILD_BENCH "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" /usr/share/cmake/geographiclib)
include(SumonavModule)

# Every dependency comes from Debian packages installed by scripts/bootstrap.sh; nothing is
# downloaded at configure time.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(cxxopts 3 REQUIRED)

# Debian's FindGeographicLib.cmake defines no target: the helper makes one (shared with the
# installed package config).
include(sumonavGeographicLib)

# Module order follows the dependency table of DESIGN.md: no target links "up".
add_subdirectory(core)
add_subdirectory(maps)
add_subdirectory(nav)
add_subdirectory(sensors)
add_subdirectory(results)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(study)
add_subdirectory(apps)

# The city-scale benchmark's map (scenarios/bench-city-grid.yaml, maps/city-grid/README.md) is
# too large to keep in git (the net alone is 4.4 MB): the build generates it into
# maps/city-grid with the sumonav just built, byte for byte the same every time (build.sh).
set(SUMONAV_CITY_GRID_FILES)
foreach(f canyon.nod.xml canyon.edg.xml canyon.net.xml buildings.poly.xml routes.rou.xml canyon.sumocfg)
  list(APPEND SUMONAV_CITY_GRID_FILES "${PROJECT_SOURCE_DIR}/maps/city-grid/${f}")
endforeach()
add_custom_command(
  OUTPUT ${SUMONAV_CITY_GRID_FILES}
  COMMAND bash "${PROJECT_SOURCE_DIR}/maps/city-grid/build.sh" "$<TARGET_FILE:sumonav>"
  DEPENDS sumonav "${PROJECT_SOURCE_DIR}/maps/city-grid/build.sh"
  COMMENT "Generating the city-scale benchmark map (maps/city-grid)"
  VERBATIM)
add_custom_target(city_grid_map ALL DEPENDS ${SUMONAV_CITY_GRID_FILES})

# cmake --install: the module libraries, their headers, the CLI and lib/cmake/sumonav
# (find_package(sumonav); docs/architecture.md "Using the libraries from your own code").
sumonav_install_package()

if(SUMONAV_BUILD_TESTS OR SUMONAV_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(SUMONAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SUMONAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
