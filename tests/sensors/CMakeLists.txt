sumonav_test(sensors_tests SOURCES gps_ephemeris_test.cpp atmosphere_test.cpp gnss_pvt_test.cpp
  DEPS sumonav::sensors)
