# Suites of the maps module: the canyon generator's geometry, statistics and files against
# analytic values, and `sumonav map generate` end to end (netconvert and sumo on the output).
sumonav_test(maps_tests
  SOURCES canyon_generator_test.cpp net_location_test.cpp
  DEPS sumonav::maps)

sumonav_test(maps_cli_tests SOURCES map_generate_cli_test.cpp DEPS sumonav::core)
add_dependencies(maps_cli_tests sumonav)
