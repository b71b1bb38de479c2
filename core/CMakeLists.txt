sumonav_module(core
  SOURCES
    src/rng.cpp src/earth.cpp src/geodesy.cpp src/gps_time.cpp src/chi_square.cpp
    src/csv.cpp src/file_io.cpp
  DEPS Eigen3::Eigen
  PRIVATE_DEPS GeographicLib::GeographicLib)
