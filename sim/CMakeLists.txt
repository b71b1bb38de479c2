# The SUMO adapter links libsumo and libtraci (Debian's sumo package: libsumocpp.so,
# libtracicpp.so, headers in /usr/include/libsumo) through the imported targets of
# cmake/sumonavSumo.cmake, which the installed package config defines the same way.
include(sumonavSumo)
if(NOT TARGET SUMO::libsumocpp OR NOT TARGET SUMO::libtracicpp)
  message(FATAL_ERROR "sim: libsumocpp and libtracicpp not found (install Debian's sumo package)")
endif()

find_package(Threads REQUIRED)

sumonav_module(sim
  SOURCES src/sumo_simulation.cpp src/sumo_traci_simulation.cpp src/external_tool.cpp src/study_route.cpp src/uniform_bspline.cpp src/truth_builder.cpp src/truth_kinematics.cpp src/streaming_truth.cpp src/traffic_recording.cpp src/route_validation.cpp src/track_collector.cpp src/vehicle_sensors.cpp src/outage_placement.cpp src/nav_session.cpp src/nav_notices.cpp src/filter_tuning.cpp src/filter_fields.cpp src/vehicle_nav.cpp src/vehicle_pipeline.cpp src/streaming_drive.cpp src/drive_pool.cpp
  DEPS sumonav::core sumonav::maps sumonav::sensors sumonav::nav sumonav::results
  PRIVATE_DEPS Threads::Threads GeographicLib::GeographicLib SUMO::libsumocpp SUMO::libtracicpp)
