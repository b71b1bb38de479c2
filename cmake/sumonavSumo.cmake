# SUMO::libsumocpp and SUMO::libtracicpp, the libraries the SUMO adapter of sim/ links, for this
# build (sim/CMakeLists.txt) and for the installed package (sumonavConfig.cmake, which ships
# this file). SUMO ships no CMake config (Debian's sumo package: libsumocpp.so, libtracicpp.so,
# headers in /usr/include/libsumo), so the libraries are searched on the consumer's machine
# and the exported sumonav::sim names these targets instead of this machine's paths.
# Leaves a target undefined when its library is not found; the caller reports it.
if(NOT TARGET SUMO::libsumocpp)
  find_library(SUMONAV_LIBSUMO sumocpp)
  if(SUMONAV_LIBSUMO)
    add_library(SUMO::libsumocpp UNKNOWN IMPORTED)
    set_target_properties(SUMO::libsumocpp PROPERTIES IMPORTED_LOCATION "${SUMONAV_LIBSUMO}")
  endif()
endif()
if(NOT TARGET SUMO::libtracicpp)
  find_library(SUMONAV_LIBTRACI tracicpp)
  if(SUMONAV_LIBTRACI)
    add_library(SUMO::libtracicpp UNKNOWN IMPORTED)
    set_target_properties(SUMO::libtracicpp PROPERTIES IMPORTED_LOCATION "${SUMONAV_LIBTRACI}")
  endif()
endif()
