find_package(benchmark REQUIRED)

add_executable(pci_bench pci_bench.cpp)
target_link_libraries(pci_bench PRIVATE sumonav::nav benchmark::benchmark benchmark::benchmark_main)
sumonav_warnings(pci_bench)
