#include "sumonav/sensors/rinex_obs_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "gps_calendar.hpp"
#include "printf_format.hpp"
#include "rinex_text.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::sensors {
namespace {

using detail::header_line;

std::string fit(const std::string& text, std::size_t width, const char* field) {
  return detail::fit_columns(text, width, "RinexObsHeader", field);
}

using detail::printf_format;

// Calendar fields of t (GPS scale), seconds rounded to RINEX's 0.1 us first so that the
// rounding never yields "60.0000000".
UtcTime rinex_calendar(const GpsTime& t) {
  return detail::calendar_from_gps(GpsTime{t.week, std::round(t.tow_s * 1e7) / 1e7});
}

char system_letter(GnssSystem s) { return s == GnssSystem::galileo ? 'E' : 'G'; }

}  // namespace

RinexObsWriter::RinexObsWriter(std::ostream& out, const RinexObsHeader& h) : out_(out), galileo_(h.galileo) {
  if (!(h.interval_s > 0.0) || !std::isfinite(h.interval_s)) {
    throw ConfigError("RinexObsHeader.interval_s",
                      "must be a positive number of seconds, got " + std::to_string(h.interval_s));
  }
  if (!h.approx_position_ecef_m.allFinite() || !h.antenna_delta_hen_m.allFinite()) {
    throw ConfigError("RinexObsHeader.approx_position_ecef_m", "position and antenna offsets must be finite");
  }
  std::string s;
  s += header_line(printf_format("%9.2f", 3.04) + std::string(11, ' ') + fit("OBSERVATION DATA", 20, "type") +
                       (galileo_ ? "M: MIXED" : "G: GPS"),
                   "RINEX VERSION / TYPE");
  s += header_line(fit(h.program, 20, "program") + fit(h.run_by, 20, "run_by") + fit(h.date, 20, "date"),
                   "PGM / RUN BY / DATE");
  s += header_line(fit(h.marker_name, 60, "marker_name"), "MARKER NAME");
  s += header_line(fit(h.marker_type, 20, "marker_type"), "MARKER TYPE");
  s += header_line(fit(h.observer, 20, "observer") + fit(h.agency, 40, "agency"), "OBSERVER / AGENCY");
  s += header_line(fit(h.receiver_number, 20, "receiver_number") + fit(h.receiver_type, 20, "receiver_type") +
                       fit(h.receiver_version, 20, "receiver_version"),
                   "REC # / TYPE / VERS");
  s += header_line(fit(h.antenna_number, 20, "antenna_number") + fit(h.antenna_type, 20, "antenna_type"),
                   "ANT # / TYPE");
  const Eigen::Vector3d& r = h.approx_position_ecef_m;
  s += header_line(printf_format("%14.4f%14.4f%14.4f", r.x(), r.y(), r.z()), "APPROX POSITION XYZ");
  const Eigen::Vector3d& d = h.antenna_delta_hen_m;
  s += header_line(printf_format("%14.4f%14.4f%14.4f", d.x(), d.y(), d.z()), "ANTENNA: DELTA H/E/N");
  s += header_line("G    3 C1C D1C S1C", "SYS / # / OBS TYPES");
  if (galileo_) s += header_line("E    3 C1C D1C S1C", "SYS / # / OBS TYPES");
  s += header_line("DBHZ", "SIGNAL STRENGTH UNIT");
  s += header_line(printf_format("%10.3f", h.interval_s), "INTERVAL");
  const UtcTime c = rinex_calendar(h.time_of_first_obs);
  s += header_line(printf_format("%6d%6d%6d%6d%6d%13.7f     GPS", c.year, c.month, c.day, c.hour, c.minute, c.second),
                   "TIME OF FIRST OBS");
  // Required since 3.01; no carrier phases are listed, so no shifts apply (blank code).
  s += header_line("G", "SYS / PHASE SHIFT");
  if (galileo_) s += header_line("E", "SYS / PHASE SHIFT");
  if (h.leap_seconds >= 0) s += header_line(printf_format("%6d", h.leap_seconds), "LEAP SECONDS");
  s += header_line("", "END OF HEADER");
  out_ << s;
}

void RinexObsWriter::write_epoch(const GpsTime& t_rx, const std::vector<RinexObservation>& observations) {
  std::vector<RinexObservation> sats = observations;
  std::sort(sats.begin(), sats.end(), [](const RinexObservation& a, const RinexObservation& b) {
    return a.system != b.system ? a.system < b.system : a.prn < b.prn;
  });
  const UtcTime c = rinex_calendar(t_rx);
  const std::string where =
      printf_format("RINEX epoch %04d-%02d-%02d %02d:%02d:%010.7f", c.year, c.month, c.day, c.hour, c.minute, c.second);
  if (sats.size() > 999) throw DataError(where, std::to_string(sats.size()) + " satellites do not fit the I3 count");
  std::string s = printf_format("> %4d %02d %02d %02d %02d%11.7f  0%3d", c.year, c.month, c.day, c.hour, c.minute,
                                c.second, static_cast<int>(sats.size())) +
                  "\n";
  for (std::size_t k = 0; k < sats.size(); ++k) {
    const RinexObservation& o = sats[k];
    const std::string sat = std::string(1, system_letter(o.system)) + printf_format("%02d", o.prn);
    if (o.system == GnssSystem::galileo && !galileo_) {
      throw DataError(where, "Galileo satellite " + sat + " but the header lists GPS only (RinexObsHeader.galileo)");
    }
    if (o.prn < 1 || o.prn > 99) throw DataError(where, "PRN " + std::to_string(o.prn) + " outside 1..99");
    if (k > 0 && sats[k - 1].system == o.system && sats[k - 1].prn == o.prn) {
      throw DataError(where, "satellite " + sat + " listed twice");
    }
    s += sat;
    for (const double v : {o.c1c_m, o.d1c_hz, o.s1c_dbhz}) {
      // F14.3 holds |v| < 1e10 (9 digits, the point and 3 decimals); LLI and SSI left blank.
      if (!std::isfinite(v) || std::abs(v) >= 1e9) {
        throw DataError(where, "satellite " + sat + ": value " + std::to_string(v) + " does not fit F14.3");
      }
      s += printf_format("%14.3f", v) + "  ";
    }
    // Trailing blanks of a record are not needed.
    while (!s.empty() && s.back() == ' ') s.pop_back();
    s += "\n";
  }
  out_ << s;
}

}  // namespace sumonav::sensors
