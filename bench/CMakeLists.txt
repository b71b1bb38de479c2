find_package(benchmark REQUIRED)

add_executable(pci_bench pci_bench.cpp)
target_link_libraries(pci_bench PRIVATE sumonav::nav benchmark::benchmark benchmark::benchmark_main)
sumonav_warnings(pci_bench)

# Not a timing benchmark: the reproducible study behind docs/pci.md's acceptance figures.
add_executable(pci_acceptance_study pci_acceptance_study.cpp)
target_link_libraries(pci_acceptance_study PRIVATE sumonav::nav)
sumonav_warnings(pci_acceptance_study)
