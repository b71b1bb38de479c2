# A program of its own using the installed sumonav libraries (README.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<sumonav's install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(lc_from_log LANGUAGES CXX)

find_package(sumonav 0.1 REQUIRED)

add_executable(lc_from_log main.cpp)
target_compile_features(lc_from_log PRIVATE cxx_std_20)
# The log readers live in sensors, the filter in nav; core and the rest come with them.
target_link_libraries(lc_from_log PRIVATE sumonav::sensors sumonav::nav)
