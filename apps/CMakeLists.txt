add_executable(sumonav src/main.cpp src/cli_support.cpp src/cmd_pci.cpp src/cmd_demo.cpp src/cmd_map.cpp
  src/cmd_traffic.cpp src/cmd_sensors.cpp src/traffic_input.cpp
  src/truth_csv.cpp src/cmd_replay.cpp
  src/cmd_validate.cpp src/cmd_run.cpp src/run_progress.cpp src/scenario_environment.cpp
  src/cmd_canyon.cpp)
target_link_libraries(sumonav PRIVATE sumonav::core sumonav::nav sumonav::maps sumonav::sim sumonav::scenarios sumonav::results
  cxxopts::cxxopts nlohmann_json::nlohmann_json)
sumonav_warnings(sumonav)
