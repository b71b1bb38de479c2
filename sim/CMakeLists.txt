# The SUMO adapter links libsumo and libtraci (Debian's sumo package: libsumocpp.so,
# libtracicpp.so, headers in /usr/include/libsumo).
find_library(SUMONAV_LIBSUMO sumocpp REQUIRED)
find_library(SUMONAV_LIBTRACI tracicpp REQUIRED)

find_package(Threads REQUIRED)

sumonav_module(sim
  SOURCES src/sumo_simulation.cpp src/sumo_traci_simulation.cpp src/uniform_bspline.cpp src/truth_builder.cpp src/traffic_recording.cpp src/route_validation.cpp src/track_collector.cpp src/vehicle_sensors.cpp src/outage_placement.cpp src/nav_session.cpp src/vehicle_pipeline.cpp src/drive_pool.cpp
  DEPS sumonav::core sumonav::maps sumonav::sensors sumonav::nav sumonav::results
  PRIVATE_DEPS Threads::Threads GeographicLib::GeographicLib ${SUMONAV_LIBSUMO} ${SUMONAV_LIBTRACI})
