# IMU, odometer and GNSS synthesis. The GNSS part starts with broadcast ephemerides (RINEX
# navigation files, IS-GPS-200 orbit and clock); the rest arrives with the sensor issue.
sumonav_module(sensors
  SOURCES src/gps_ephemeris.cpp src/rinex_nav.cpp src/atmosphere.cpp src/gnss_pvt.cpp
  DEPS sumonav::core sumonav::maps)
