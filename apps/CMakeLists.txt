add_executable(sumonav src/main.cpp src/cli_support.cpp src/cmd_pci.cpp src/cmd_demo.cpp)
target_link_libraries(sumonav PRIVATE sumonav::core sumonav::nav cxxopts::cxxopts)
sumonav_warnings(sumonav)
