# The hostile-input suite and the fault injection (issue 20): every input kind and command
# with its exit code, its message and no leftover; kills, a full disk, SIGTERM and concurrent
# launches of a study. Each case runs sumonav as a user would.
set(_hostile_defs
  SUMONAV_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sim/data"
  SUMONAV_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")

sumonav_test(hostile_tests SOURCES hostile_inputs_test.cpp hostile_logs_test.cpp DEPS sumonav::core)
add_dependencies(hostile_tests sumonav)
target_compile_definitions(hostile_tests PRIVATE ${_hostile_defs})

# Kills, a full disk, SIGTERM and concurrent launches of one small study (about a minute).
sumonav_test(fault_injection_tests SOURCES fault_injection_test.cpp DEPS sumonav::core)
add_dependencies(fault_injection_tests sumonav)
target_compile_definitions(fault_injection_tests PRIVATE ${_hostile_defs})
