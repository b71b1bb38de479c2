# Test support shared by the suites and the benchmarks: the analytic trajectories (riss_), the
# LC/TC drive and sensor helpers (lc_, tc_), the PCI reference systems (pci_) and the Kalman
# filter fixtures (kalman_test_common.hpp) in nav/, the CLI runner (run_command.hpp) and RINEX
# navigation records written by tests (rinex_nav_text.hpp; its users link sumonav::sensors).
# Header-only; built when the tests or the benchmarks are.
add_library(sumonav_test_support INTERFACE)
target_include_directories(sumonav_test_support INTERFACE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/nav")
target_link_libraries(sumonav_test_support INTERFACE sumonav::nav)
add_library(sumonav::test_support ALIAS sumonav_test_support)
