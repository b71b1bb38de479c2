#pragma once
// Reader of RINEX 3.0x observation files (IGS/RTCM RINEX 3.04, sections 5.1 and 5.3, tables
// A1-A3), as receivers' tools write them (RTKLIB convbin, u-blox tools, `sumonav sensors`), so
// that real drives replay tightly coupled. docs/formats.md, "RINEX observation files".
//
// Read: RINEX VERSION / TYPE (type 'O', version 3.xx; 2.xx refused, naming a converter),
// SYS / # / OBS TYPES, TIME OF FIRST OBS and its time system (GPS; blank in a GPS-only file),
// INTERVAL, APPROX POSITION XYZ, GLONASS SLOT / FRQ #, END OF HEADER; other header lines are
// skipped. Epoch records
// ('>' lines): flag 0 (OK) and 1 (power failure since the previous epoch) carry observations;
// flags 2-5 (events) are followed by that many special records (header lines), skipped; flag 6
// (cycle slips) lists satellites in observation-record layout, skipped.
//
// Observations: 16 columns per type (F14.3, LLI digit, signal-strength digit; blank: none).
// The signal of each system the simulated receiver tracks (rinex_obs_writer.hpp), by the
// first code the record has a value of:
//   G, J  C1C, else C1W, else C1P (the L1 P(Y) code of geodetic receivers; within decimetres
//         of C1C); Doppler and C/N0 of the same attributes (D1C, S1C, ...)
//   E     C1C, else C1X, else C1B (E1 pilot, pilot and data, data)
//   C     C2I, else C1I (B1I as RINEX 3.02 coded it)
//   R     C1C, else C1P
// The Doppler becomes a pseudorange rate = -lambda D with the signal's wavelength (GLONASS:
// of the slot's channel, from the navigation record, else from GLONASS SLOT / FRQ #, as
// RTKLIB orders them; where both give one and they disagree, one warning per slot names both;
// RINEX: positive Doppler for an approaching satellite); C/N0 in dB-Hz. A satellite without a
// pseudorange is skipped (counted).

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "sumonav/core/gps_time.hpp"
#include "sumonav/sensors/rinex_nav.hpp"
#include "sumonav/sensors/sensor_log_reader.hpp"

namespace sumonav::sensors {

/// What the header says.
struct RinexObsHeaderInfo {
  double version = 0.0;
  char system = ' ';                                   ///< of RINEX VERSION / TYPE: G, R, E, C, J, S or M (mixed)
  std::map<char, std::vector<std::string>> obs_types;  ///< per system, in record order
  GpsTime time_of_first_obs;
  std::string time_system;  ///< of TIME OF FIRST OBS ("GPS", or "" when blank)
  double interval_s = 0.0;  ///< 0: no INTERVAL line
  Eigen::Vector3d approx_position_ecef_m = Eigen::Vector3d::Zero();
  std::map<int, int> glonass_channels;  ///< GLONASS SLOT / FRQ #: slot -> FDMA channel k
  std::size_t lines = 0;                ///< header lines, END OF HEADER included
};

/// One satellite's L1 observations at one epoch (NaN: not in the record).
struct RinexSatObs {
  char system = 'G';
  int prn = 0;
  double pseudorange_m = 0.0;  ///< NaN when absent
  double doppler_hz = 0.0;     ///< NaN when absent
  double cn0_dbhz = 0.0;       ///< NaN when absent
  int lli = 0;                 ///< loss-of-lock indicator of the pseudorange (0 when blank)
};

struct RinexObsEpoch {
  GpsTime t_gps;
  int flag = 0;                         ///< 0 or 1
  std::size_t line = 0;                 ///< 1-based line of the '>' record
  std::vector<RinexSatObs> satellites;  ///< every system's, in file order
};

/// A whole file.
struct RinexObsFile {
  std::string path;
  RinexObsHeaderInfo header;
  std::vector<RinexObsEpoch> epochs;   ///< flag 0 and 1 only
  std::size_t event_records = 0;       ///< epochs with flags 2-5
  std::size_t cycle_slip_records = 0;  ///< epochs with flag 6
};

/// True when the first line of `path` is a RINEX observation header (column 21 'O', label
/// RINEX VERSION / TYPE); false for anything else, a file that cannot be opened included
/// (whichever reader the caller then uses says why).
bool is_rinex_obs(const std::string& path);

/// Parses a RINEX 3.0x observation file. DataError naming the file and line for an unreadable
/// file, a version other than 3.xx, another file type, a missing SYS / # / OBS TYPES or END OF
/// HEADER, a time system other than GPS, a truncated epoch, a satellite count that the records
/// do not match, a bad number, LLI or signal-strength digit, or epochs not in time order.
RinexObsFile parse_rinex_obs(const std::string& path);

/// The ObsLog read_obs_log gives for the same observations: the satellites with a pseudorange
/// of every system `nav` has records of (GPS, Galileo, BeiDou, GLONASS, QZSS) and
/// options.systems reads (the others counted in rows_skipped, without a warning), their states
/// from `nav` (as read_obs_log with a navigation file), t_s = epoch GPS time - `gps_at_t0` (the
/// GPS time of t_s = 0, shared with the other logs). rows_skipped counts the observations of
/// other systems (one warning with the count per system letter) and those without a
/// pseudorange. Every epoch must lie within kMaxAbsTime_s of gps_at_t0 and gaps follow
/// read_obs_log's rule (DataError naming the line).
ObsLog read_rinex_obs_log(const std::string& path, const RinexNav& nav, const GpsTime& gps_at_t0,
                          const LogReadOptions& options = {});

}  // namespace sumonav::sensors
