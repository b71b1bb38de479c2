# GeographicLib::GeographicLib, for this build (root CMakeLists.txt) and for the installed
# package (sumonavConfig.cmake, which ships this file), so both define it the same way.
# GeographicLib's own CMake config defines the target. Debian ships only FindGeographicLib.cmake
# (in /usr/share/cmake/geographiclib), which sets GeographicLib_LIBRARIES and
# GeographicLib_INCLUDE_DIRS but no target; a user's project rarely has that folder on its
# module path, so without those variables the library and its headers are searched here.
# Leaves the target undefined when GeographicLib is not found; the caller reports it.
if(NOT TARGET GeographicLib::GeographicLib AND NOT GeographicLib_LIBRARIES)
  find_package(GeographicLib QUIET)
endif()
if(NOT TARGET GeographicLib::GeographicLib)
  if(GeographicLib_LIBRARIES AND GeographicLib_INCLUDE_DIRS)
    set(SUMONAV_GEOGRAPHICLIB_LIBRARY "${GeographicLib_LIBRARIES}")
    set(SUMONAV_GEOGRAPHICLIB_INCLUDE_DIR "${GeographicLib_INCLUDE_DIRS}")
  else()
    find_library(SUMONAV_GEOGRAPHICLIB_LIBRARY GeographicLib)
    find_path(SUMONAV_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Config.h)
  endif()
  if(SUMONAV_GEOGRAPHICLIB_LIBRARY AND SUMONAV_GEOGRAPHICLIB_INCLUDE_DIR)
    add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
    set_target_properties(GeographicLib::GeographicLib PROPERTIES
      IMPORTED_LOCATION "${SUMONAV_GEOGRAPHICLIB_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${SUMONAV_GEOGRAPHICLIB_INCLUDE_DIR}")
  endif()
endif()
