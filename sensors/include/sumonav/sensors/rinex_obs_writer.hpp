#pragma once
// Streaming RINEX 3.04 observation file writer (IGS/RTCM RINEX 3.04): a header, then one
// epoch record per write_epoch with C1C (L1 C/A pseudorange), D1C (L1 Doppler) and S1C (L1
// carrier-to-noise density) per satellite, for GPS and optionally Galileo (E1: C1C/D1C/S1C
// are the E1 C-channel codes). Epoch times are receiver time in the GPS time scale.
// Nothing is buffered beyond one epoch; the stream is the caller's.
//
// Doppler sign (RINEX 3.04 section 5.3): positive for an approaching satellite, so
// d1c_hz = -(pseudorange rate [m/s]) / lambda_L1 with lambda_L1 = c / 1575.42 MHz.

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <vector>

#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/types.hpp"

namespace sumonav::sensors {

inline constexpr double kGpsL1Frequency_hz = 1575.42e6;

/// Header contents. Text fields are written as given (each within its RINEX width, checked);
/// `date` is the file-creation date text of PGM / RUN BY / DATE ("yyyymmdd hhmmss UTC"),
/// left to the caller so that the same inputs give identical files.
struct RinexObsHeader {
  std::string program = "sumonav";                  ///< A20
  std::string run_by;                               ///< A20
  std::string date;                                 ///< A20
  std::string marker_name = "SUMONAV";              ///< A60
  std::string marker_type = "NON_GEODETIC";         ///< A20
  std::string observer = "sumonav";                 ///< A20
  std::string agency;                               ///< A40
  std::string receiver_number = "0";                ///< A20
  std::string receiver_type = "SUMONAV SIMULATED";  ///< A20
  std::string receiver_version = "1";               ///< A20
  std::string antenna_number = "0";                 ///< A20
  std::string antenna_type = "UNKNOWN";             ///< A20
  Eigen::Vector3d approx_position_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d antenna_delta_hen_m = Eigen::Vector3d::Zero();  ///< height, east, north [m]
  double interval_s = 1.0;                                        ///< nominal epoch spacing [s], > 0
  GpsTime time_of_first_obs;                                      ///< GPS time scale
  bool galileo = false;                                           ///< list E observation types as well as G
  int leap_seconds = -1;                                          ///< GPS - UTC [s]; < 0: LEAP SECONDS omitted
};

/// One satellite's observations at one epoch.
struct RinexObservation {
  GnssSystem system = GnssSystem::gps;
  int prn = 0;            ///< 1..99
  double c1c_m = 0.0;     ///< pseudorange [m]
  double d1c_hz = 0.0;    ///< Doppler [Hz], positive for an approaching satellite
  double s1c_dbhz = 0.0;  ///< C/N0 [dB-Hz]
};

class RinexObsWriter {
 public:
  /// Writes the header at once. Throws ConfigError naming the header field for a text too wide
  /// for its column, a non-positive interval or a non-finite position.
  RinexObsWriter(std::ostream& out, const RinexObsHeader& header);

  /// Writes one epoch record, satellites sorted by system then PRN. Throws DataError for a
  /// Galileo satellite when the header has none, a PRN outside 1..99, a satellite listed twice,
  /// or a value that is not finite or does not fit F14.3.
  void write_epoch(const GpsTime& t_rx, const std::vector<RinexObservation>& observations);

 private:
  std::ostream& out_;
  bool galileo_;
};

}  // namespace sumonav::sensors
