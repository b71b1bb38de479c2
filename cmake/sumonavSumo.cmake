# SUMO::libsumocpp and SUMO::libtracicpp, the libraries the SUMO adapter of sim/ links, for this
# build (sim/CMakeLists.txt) and for the installed package (sumonavConfig.cmake, which ships
# this file). SUMO ships no CMake config (Debian's sumo package: libsumocpp.so, libtracicpp.so,
# headers in /usr/include/libsumo), so the libraries are searched on the consumer's machine
# and the exported sumonav::sim names these targets instead of this machine's paths.
# Leaves a target undefined when its library is not found; the caller reports it.
function(_sumonav_import_sumo_library target library)
  if(TARGET ${target})
    return()
  endif()
  find_library(SUMONAV_LIB${library} ${library})
  if(SUMONAV_LIB${library})
    add_library(${target} UNKNOWN IMPORTED)
    set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${SUMONAV_LIB${library}}")
  endif()
endfunction()
_sumonav_import_sumo_library(SUMO::libsumocpp sumocpp)
_sumonav_import_sumo_library(SUMO::libtracicpp tracicpp)
