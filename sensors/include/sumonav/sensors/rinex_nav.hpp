#pragma once
// RINEX navigation files (2.x GPS, 3.0x mixed): the GPS broadcast ephemerides and the GPS
// Klobuchar coefficients. Records of other systems in a mixed file are skipped.

#include <array>
#include <string>
#include <vector>

#include "sumonav/sensors/gps_ephemeris.hpp"

namespace sumonav::sensors {

struct RinexNav {
  int version_major = 0;
  std::vector<GpsEphemeris> gps;
  bool has_klobuchar = false;
  std::array<double, 4> ion_alpha{};  ///< [s, s/semicircle, s/semicircle^2, s/semicircle^3]
  std::array<double, 4> ion_beta{};   ///< [s, s/semicircle, ...]
};

/// Reads a RINEX 2 or 3 navigation file. Throws DataError naming the file and line for a
/// missing file, an unknown version or a malformed record.
RinexNav read_rinex_nav(const std::string& path);

}  // namespace sumonav::sensors
