sumonav_test(sim_tests
  SOURCES sumo_simulation_test.cpp truth_builder_test.cpp
    traffic_recording_test.cpp kingston_drive_test.cpp track_collector_test.cpp outage_placement_test.cpp
    filter_tuning_test.cpp composite_nees_lc_test.cpp composite_nees_tc_test.cpp truth_isolation_test.cpp
    sumo_fcd_test.cpp sumo_traci_test.cpp outage_systems_test.cpp
    drive_pool_test.cpp
  DEPS sumonav::sim)
target_compile_definitions(sim_tests PRIVATE
  SUMONAV_SIM_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SUMONAV_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")

sumonav_test(streaming_truth_tests
  SOURCES streaming_truth_test.cpp
  DEPS sumonav::sim)
target_compile_definitions(streaming_truth_tests PRIVATE
  SUMONAV_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
