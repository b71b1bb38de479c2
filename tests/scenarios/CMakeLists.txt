sumonav_test(scenario_tests SOURCES scenario_loader_test.cpp gnss_systems_yaml_test.cpp buildings_key_test.cpp traffic_cli_test.cpp shipped_scenarios_test.cpp sensors_cli_test.cpp replay_cli_test.cpp replay_config_cli_test.cpp study_sections_test.cpp zone_rules_yaml_test.cpp strict_yaml_test.cpp DEPS sumonav::scenarios)
add_dependencies(scenario_tests sumonav)
target_compile_definitions(scenario_tests PRIVATE
  SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data"
  SUMONAV_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# sumonav run end to end (SUMO on the test grid; about a minute), and its GNSS availability
# per system with two systems.
sumonav_test(run_tests SOURCES run_cli_test.cpp run_availability_cli_test.cpp DEPS sumonav::core nlohmann_json::nlohmann_json)
add_dependencies(run_tests sumonav)
target_compile_definitions(run_tests PRIVATE SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data")

# sumonav canyon end to end (the test grid, and Kingston's downtown loop among its buildings).
sumonav_test(canyon_cli_tests SOURCES canyon_cli_test.cpp building_report_cli_test.cpp DEPS sumonav::core nlohmann_json::nlohmann_json)
add_dependencies(canyon_cli_tests sumonav)
target_compile_definitions(canyon_cli_tests PRIVATE
  SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data"
  SUMONAV_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# sumonav validate end to end: every file a run reads, its counts, and each bad file exiting 2;
# `sumonav canyon` on a network netconvert builds from OSM (car roads only by default).
sumonav_test(validate_cli_tests SOURCES validate_cli_test.cpp canyon_roads_cli_test.cpp
  DEPS sumonav::core nlohmann_json::nlohmann_json)
add_dependencies(validate_cli_tests sumonav)
target_compile_definitions(validate_cli_tests PRIVATE
  SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data"
  SUMONAV_MAPS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/maps/data")

# Monte Carlo studies end to end: runs, threads, resume after SIGKILL and SIGINT, an aborting
# SUMO worker, shards and merge, two MPI ranks on loopback.
find_package(SQLite3 REQUIRED)
sumonav_test(monte_carlo_tests SOURCES monte_carlo_cli_test.cpp DEPS sumonav::core nlohmann_json::nlohmann_json SQLite::SQLite3)
add_dependencies(monte_carlo_tests sumonav)
target_compile_definitions(monte_carlo_tests PRIVATE SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data")

# sumonav regress end to end: the shipped CI scenario against baselines/ci-regress.json (the CI
# gate), a perturbed baseline, --update, and bad input.
sumonav_test(regress_cli_tests SOURCES regress_cli_test.cpp DEPS sumonav::core nlohmann_json::nlohmann_json)
add_dependencies(regress_cli_tests sumonav)
target_compile_definitions(regress_cli_tests PRIVATE SUMONAV_REPO_DIR="${PROJECT_SOURCE_DIR}")

# The paper scenarios as 3-run Monte Carlo studies: the filters' acceptance figures.
sumonav_test(paper_acceptance_tests SOURCES paper_acceptance_test.cpp DEPS sumonav::core nlohmann_json::nlohmann_json)
add_dependencies(paper_acceptance_tests sumonav)
target_compile_definitions(paper_acceptance_tests PRIVATE SUMONAV_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# sumonav replay on a drive in other layouts (column maps, units, IMU axes, NMEA) against the
# native files.
sumonav_test(replay_adapters_tests SOURCES replay_adapters_cli_test.cpp DEPS sumonav::core nlohmann_json::nlohmann_json)
add_dependencies(replay_adapters_tests sumonav)
target_compile_definitions(replay_adapters_tests PRIVATE SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data")

# sumonav replay on RINEX 3 observation files, with a lever arm and a GNSS latency: the round
# trip of `sumonav sensors`' own files, and logs re-expressed from truth.
sumonav_test(replay_rinex_cli_tests SOURCES replay_rinex_cli_test.cpp DEPS sumonav::sensors nlohmann_json::nlohmann_json)
add_dependencies(replay_rinex_cli_tests sumonav)
target_compile_definitions(replay_rinex_cli_tests PRIVATE SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data")

# What the commands make of navigation files and observation systems: the warnings of records
# left out (validate, replay --nav) and replay --systems on a GPS+Galileo drive of the test grid.
sumonav_test(nav_inputs_cli_tests SOURCES nav_inputs_cli_test.cpp DEPS sumonav::sensors nlohmann_json::nlohmann_json)
add_dependencies(nav_inputs_cli_tests sumonav)
target_compile_definitions(nav_inputs_cli_tests PRIVATE SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data")

# sumonav canyon --over-day end to end (the test grid against an independent satellite count,
# Kingston's downtown against a plain run) and sumonav route on the test grid, driven by SUMO.
sumonav_test(canyon_over_day_cli_tests SOURCES canyon_over_day_cli_test.cpp
  DEPS sumonav::sensors nlohmann_json::nlohmann_json GeographicLib::GeographicLib)
add_dependencies(canyon_over_day_cli_tests sumonav)
target_compile_definitions(canyon_over_day_cli_tests PRIVATE
  SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data"
  SUMONAV_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
sumonav_test(route_cli_tests SOURCES route_cli_test.cpp DEPS sumonav::maps)
add_dependencies(route_cli_tests sumonav)
target_compile_definitions(route_cli_tests PRIVATE SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data")

# docs/byod.md's walk-through: a drive in a logger's layout (IMU frd in deg/s, g and ns, CAN
# speed, NMEA, RINEX 3.04) replayed loosely and tightly coupled, against the native files.
add_test(NAME byod_example
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/byod_example.sh" "${CMAKE_CURRENT_BINARY_DIR}/byod_example")
set_tests_properties(byod_example PROPERTIES TIMEOUT 300 ENVIRONMENT "SUMONAV=$<TARGET_FILE:sumonav>")

# The multi-GNSS study's smallest form (scripts/multignss_study.sh, docs/gnss.md): its table's
# structure, and downtown availability rising with the systems tracked.
add_test(NAME multignss_study
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/multignss_study_test.sh" "${CMAKE_CURRENT_BINARY_DIR}/multignss_study")
set_tests_properties(multignss_study PROPERTIES TIMEOUT 1200 ENVIRONMENT "SUMONAV=$<TARGET_FILE:sumonav>")
