# Road networks and buildings: the procedural urban-canyon generator (grid, buildings, demand,
# SUMO XML text) and the reader of a SUMO net's geo-reference. Writes text only; running
# netconvert belongs to apps/.
sumonav_module(maps
  SOURCES
    src/canyon_config.cpp src/canyon_generator.cpp src/canyon_demand.cpp src/canyon_xml.cpp
    src/net_location.cpp
  DEPS sumonav::core)
