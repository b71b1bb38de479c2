# The study library without the binary: SUMO embedded in the test process on the test grid.
find_package(SQLite3 REQUIRED)
sumonav_test(study_tests SOURCES study_test.cpp seed_tree_test.cpp method_table_test.cpp update_counts_test.cpp
  ablation_study_test.cpp streaming_study_test.cpp
  DEPS sumonav::study SQLite::SQLite3)
target_compile_definitions(study_tests PRIVATE SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data"
  SUMONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The streaming units' batching is tested directly (a private header of the study library).
target_include_directories(study_tests PRIVATE "${PROJECT_SOURCE_DIR}/study/src")
