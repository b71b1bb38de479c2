#pragma once
// RINEX navigation files: RINEX 2 GPS (file type N) and RINEX 3.0x navigation (file type N,
// one system or mixed, RINEX 3.04 section 6 and tables A6-A14), read into broadcast
// ephemerides of GPS, Galileo, BeiDou, GLONASS and QZSS with every time on the GPS time scale:
// - GPS and QZSS: their own weeks and epochs are GPS time (QZSST is aligned with GPST).
// - Galileo: RINEX 3 writes GST weeks continuous with GPS weeks and GST epochs, which are
//   GPS time to the tens of nanoseconds the GAGP correction gives (not applied, as receivers
//   of broadcast orbits do not; the header's value is kept in time_corrections).
// - BeiDou: BDT week + 1356 and BDT + 14 s; system_time_offset_s = 14 (the node refers to
//   toe's BDT second of week).
// - GLONASS: epochs in UTC(SU), converted to GPS time by the header's LEAP SECONDS (BDT-UTC
//   in a file that says BDS there, plus 14 s), else by the leap seconds table of core.
// SBAS and IRNSS records are skipped and counted in skipped_records.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "sumonav/sensors/glonass_ephemeris.hpp"
#include "sumonav/sensors/kepler_ephemeris.hpp"

namespace sumonav::sensors {

/// A header `TIME SYSTEM CORR` line (RINEX 3.04 table A5): the difference of two time scales
/// as a0 + a1 (t - t_ref), e.g. GAGP = GPS - GAL, GPUT = GPS - UTC, GLUT = GLO - UTC (tau_c).
struct TimeSystemCorrection {
  std::string type;         ///< the four letters as written: GAGP, GPGA, GPUT, GAUT, BDUT, GLUT, GLGP, QZGP, ...
  double a0_s = 0.0;        ///< [s]
  double a1 = 0.0;          ///< [s/s]
  int reference_tow_s = 0;  ///< T: reference time of the polynomial, seconds into the week
  int reference_week = 0;   ///< W: its week, as the file writes it
  std::string source;       ///< S: the augmentation system or "snn" source (may be empty)
  int utc_id = 0;           ///< U: UTC identifier (0 unknown)
};

struct RinexNav {
  std::string path;  ///< the file read (empty for one built in memory)
  int version_major = 0;
  double version = 0.0;  ///< as the header writes it (2.11, 3.04, ...)
  std::vector<KeplerEphemeris> gps;
  /// Galileo I/NAV records (data sources bit 0 or 2, or clock for E5b,E1 in bit 9): the E1 OS
  /// signal the simulated receiver tracks; tgd_s = BGD(E5b,E1), the group delay I/NAV users of
  /// E1 alone apply.
  std::vector<KeplerEphemeris> galileo;
  /// Galileo F/NAV records (data sources bit 1, or bit 8): tgd_s = BGD(E5a,E1).
  std::vector<KeplerEphemeris> galileo_fnav;
  std::vector<KeplerEphemeris> beidou;  ///< D1 and D2 records; tgd_s = TGD1 (B1I); health = SatH1
  std::vector<KeplerEphemeris> qzss;    ///< prn = the RINEX Jnn number (PRN - 192)
  std::vector<GlonassEphemeris> glonass;
  std::vector<TimeSystemCorrection> time_corrections;  ///< in header order
  /// GPS - UTC [s] from the header's LEAP SECONDS; 0 when the header has none.
  int leap_seconds_s = 0;
  bool has_leap_seconds = false;
  /// Records of systems not modelled, by RINEX letter ('S' SBAS, 'I' IRNSS): skipped, counted.
  std::map<char, int> skipped_records;
  bool has_klobuchar = false;
  std::array<double, 4> ion_alpha{};  ///< [s, s/semicircle, s/semicircle^2, s/semicircle^3]
  std::array<double, 4> ion_beta{};   ///< [s, s/semicircle, ...]
};

/// What of `nav` the models leave out, one line each for the warnings the commands print
/// (library code does not print): per system letter of skipped_records, "<path>: 6 SBAS (S)
/// records skipped (not modelled)", and for galileo_fnav, "<path>: 2 Galileo F/NAV records
/// read but not used (...)": the simulated signal is E1, whose group delay is I/NAV's
/// BGD(E5b,E1). Empty when nothing is left out.
std::vector<std::string> rinex_nav_skipped_lines(const RinexNav& nav);

/// Reads a RINEX 2 or 3 navigation file (file type N). Throws DataError naming the file and
/// line for a missing file, an unknown version, another file type (an observation file, say),
/// an unknown satellite system letter, a malformed or missing field, a record cut short (by
/// the end of the file or by the next record), an implausible record, or a file without any
/// GPS, Galileo, BeiDou, GLONASS or QZSS record. A file holding other systems but no GPS is
/// read: a caller that needs GPS checks `gps.empty()` itself and names its own need (the
/// scenario loader fails with "holds no GPS satellite"; read_obs_log, given such a file, warns
/// of each GPS satellite without an ephemeris and skips it). Records flagged unhealthy are kept
/// (health fields); their users decide (read_obs_log excludes such satellites).
RinexNav read_rinex_nav(const std::string& path);

}  // namespace sumonav::sensors
