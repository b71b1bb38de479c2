find_package(benchmark REQUIRED)

add_executable(pci_bench pci_bench.cpp)
target_link_libraries(pci_bench PRIVATE sumonav::nav benchmark::benchmark benchmark::benchmark_main)
sumonav_warnings(pci_bench)

# Not a timing benchmark: the reproducible study behind docs/pci.md's acceptance figures.
add_executable(pci_acceptance_study pci_acceptance_study.cpp)
target_link_libraries(pci_acceptance_study PRIVATE sumonav::nav)
sumonav_warnings(pci_acceptance_study)

add_executable(kalman_bench kalman_bench.cpp)
target_link_libraries(kalman_bench PRIVATE sumonav::nav benchmark::benchmark benchmark::benchmark_main)
sumonav_warnings(kalman_bench)

add_executable(truth_bench truth_bench.cpp)
target_link_libraries(truth_bench PRIVATE sumonav::sim benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(truth_bench PRIVATE
  SUMONAV_GRID_SUMOCFG="${PROJECT_SOURCE_DIR}/tests/sim/data/grid/grid.sumocfg")
sumonav_warnings(truth_bench)

# Not a Google Benchmark: libsumo is one simulation per process, so the modes run in sequence.
add_executable(sumo_adapter_bench sumo_adapter_bench.cpp)
target_link_libraries(sumo_adapter_bench PRIVATE sumonav::sim)
target_compile_definitions(sumo_adapter_bench PRIVATE
  SUMONAV_KINGSTON_SUMOCFG="${PROJECT_SOURCE_DIR}/maps/kingston/kingston.sumocfg")
sumonav_warnings(sumo_adapter_bench)

add_executable(imu_odometer_bench imu_odometer_bench.cpp)
target_link_libraries(imu_odometer_bench PRIVATE sumonav::sensors benchmark::benchmark benchmark::benchmark_main)
sumonav_warnings(imu_odometer_bench)

add_executable(building_map_bench building_map_bench.cpp)
target_link_libraries(building_map_bench PRIVATE sumonav::maps benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(building_map_bench PRIVATE SUMONAV_KINGSTON_DIR="${PROJECT_SOURCE_DIR}/maps/kingston")
sumonav_warnings(building_map_bench)

add_executable(gnss_receiver_bench gnss_receiver_bench.cpp)
target_link_libraries(gnss_receiver_bench PRIVATE sumonav::sensors benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(gnss_receiver_bench PRIVATE SUMONAV_KINGSTON_DIR="${PROJECT_SOURCE_DIR}/maps/kingston")
sumonav_warnings(gnss_receiver_bench)

add_executable(riss_bench riss_bench.cpp)
target_link_libraries(riss_bench PRIVATE sumonav::nav benchmark::benchmark benchmark::benchmark_main)
sumonav_warnings(riss_bench)

add_executable(lc2d_bench lc2d_bench.cpp)
target_link_libraries(lc2d_bench PRIVATE sumonav::nav benchmark::benchmark benchmark::benchmark_main)
sumonav_warnings(lc2d_bench)

add_executable(tc3d_bench tc3d_bench.cpp)
target_link_libraries(tc3d_bench PRIVATE sumonav::nav sumonav::test_support benchmark::benchmark benchmark::benchmark_main)
sumonav_warnings(tc3d_bench)

add_executable(traffic_replay_bench traffic_replay_bench.cpp)
target_link_libraries(traffic_replay_bench PRIVATE sumonav::sim benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(traffic_replay_bench PRIVATE
  SUMONAV_KINGSTON_SUMOCFG="${PROJECT_SOURCE_DIR}/maps/kingston/kingston.sumocfg")
sumonav_warnings(traffic_replay_bench)
