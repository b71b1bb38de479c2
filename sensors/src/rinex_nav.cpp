#include "sumonav/sensors/rinex_nav.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::sensors {
namespace {

constexpr double kKm = 1000.0;  // RINEX GLONASS states are in km, km/s, km/s^2

bool blank(const std::string& line, std::size_t start, std::size_t width) {
  if (start >= line.size()) return true;
  return line.find_first_not_of(' ', start) >= std::min(line.size(), start + width);
}

// A Fortran-style number ("0.1234D+05", blanks for zero) from a fixed-width field.
double field(const std::string& line, std::size_t start, std::size_t width, const std::string& where) {
  if (start >= line.size()) return 0.0;
  std::string s = line.substr(start, width);
  std::replace(s.begin(), s.end(), 'D', 'E');
  std::replace(s.begin(), s.end(), 'd', 'e');
  const auto first = s.find_first_not_of(' ');
  if (first == std::string::npos) return 0.0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str() + first, &end);
  while (end != nullptr && *end == ' ') ++end;
  if (end == s.c_str() + first || (end != nullptr && *end != '\0') || !std::isfinite(v)) {
    throw DataError(where, "'" + s + "' is not a number");
  }
  return v;
}

// A field the orbit or clock needs: blank or absent is an error naming it.
double required(const std::string& line, std::size_t start, std::size_t width, const std::string& where,
                const char* name) {
  if (blank(line, start, width)) {
    throw DataError(where, std::string("missing ") + name + " (columns " + std::to_string(start + 1) + "-" +
                               std::to_string(start + width) + " are blank)");
  }
  return field(line, start, width, where);
}

// An integer-valued field written as a float (RINEX's "FLOAT -> INTEGER" fields).
int whole(double v, const std::string& where, const char* name) {
  if (std::abs(v - std::round(v)) > 1e-6 || std::abs(v) > 1e9) {
    throw DataError(where, std::string(name) + " " + std::to_string(v) + " is not a whole number");
  }
  return static_cast<int>(std::lround(v));
}

// The lines of one navigation record, with where each field comes from.
class Record {
 public:
  Record(const std::vector<std::string>& lines, std::size_t first, bool v3, const std::string& path)
      : lines_(lines), first_(first), v3_(v3), path_(path) {}

  std::string where(std::size_t row) const { return path_ + ":" + std::to_string(first_ + row + 1); }

  // The epoch (toc, or GLONASS tb) as written, in the record's own time scale.
  UtcTime epoch() const {
    const std::string& l = lines_[first_];
    const std::string w = where(0);
    UtcTime t;
    t.year = whole(required(l, v3_ ? 3 : 2, v3_ ? 5 : 3, w, "epoch year"), w, "epoch year");
    if (!v3_) t.year += t.year < 80 ? 2000 : 1900;
    const std::size_t o = v3_ ? 8 : 5;
    t.month = whole(required(l, o, 3, w, "epoch month"), w, "epoch month");
    t.day = whole(required(l, o + 3, 3, w, "epoch day"), w, "epoch day");
    t.hour = whole(required(l, o + 6, 3, w, "epoch hour"), w, "epoch hour");
    t.minute = whole(required(l, o + 9, 3, w, "epoch minute"), w, "epoch minute");
    t.second = required(l, o + 12, v3_ ? 3 : 5, w, "epoch second");
    if (t.year < 1980 || t.month < 1 || t.month > 12 || t.day < 1 || t.day > 31 || t.hour > 23 || t.hour < 0 ||
        t.minute < 0 || t.minute > 59 || t.second < 0.0 || t.second >= 61.0) {
      throw DataError(w, "epoch '" + l.substr(0, v3_ ? 23 : 22) + "' is not a calendar date and time");
    }
    return t;
  }

  // The three numbers after the epoch on the first line (k = 0, 1, 2).
  double clock(std::size_t k, const char* name) const {
    return required(lines_[first_], (v3_ ? 23 : 22) + 19 * k, 19, where(0), name);
  }

  // BROADCAST ORBIT - row (1-based as RINEX counts them), column 0..3.
  double orbit(std::size_t row, std::size_t col, const char* name) const {
    return required(lines_[first_ + row], (v3_ ? 4 : 3) + 19 * col, 19, where(row), name);
  }
  double optional_orbit(std::size_t row, std::size_t col) const {
    return field(lines_[first_ + row], (v3_ ? 4 : 3) + 19 * col, 19, where(row));
  }

 private:
  const std::vector<std::string>& lines_;
  std::size_t first_;
  bool v3_;
  const std::string& path_;
};

// Rows 1-4 of a Keplerian record (the same in the GPS, Galileo, BeiDou and QZSS layouts) and
// the first line's clock polynomial.
void read_kepler_orbit(const Record& r, KeplerEphemeris& e) {
  e.af0_s = r.clock(0, "clock bias af0");
  e.af1 = r.clock(1, "clock drift af1");
  e.af2_per_s = r.clock(2, "clock drift rate af2");
  e.iode = r.orbit(1, 0, "IODE/IODnav/AODE");
  e.crs_m = r.orbit(1, 1, "Crs");
  e.delta_n_radps = r.orbit(1, 2, "Delta n");
  e.m0_rad = r.orbit(1, 3, "M0");
  e.cuc_rad = r.orbit(2, 0, "Cuc");
  e.e = r.orbit(2, 1, "e");
  e.cus_rad = r.orbit(2, 2, "Cus");
  e.sqrt_a = r.orbit(2, 3, "sqrt(A)");
  e.cic_rad = r.orbit(3, 1, "Cic");
  e.omega0_rad = r.orbit(3, 2, "OMEGA0");
  e.cis_rad = r.orbit(3, 3, "Cis");
  e.i0_rad = r.orbit(4, 0, "i0");
  e.crc_m = r.orbit(4, 1, "Crc");
  e.omega_rad = r.orbit(4, 2, "omega");
  e.omega_dot_radps = r.orbit(4, 3, "OMEGA DOT");
  e.idot_radps = r.orbit(5, 0, "IDOT");
}

void check_kepler(const KeplerEphemeris& e, char letter, int max_prn, const std::string& where) {
  if (e.prn < 1 || e.prn > max_prn || !(e.sqrt_a > 1000.0) || !(e.e >= 0.0 && e.e < 1.0)) {
    const std::array<char, 4> id = rinex_satellite_id(e.system, e.prn);
    throw DataError(where, std::string("implausible ") + letter + " ephemeris (" + std::string(id.data()) +
                               ", sqrt(A) " + std::to_string(e.sqrt_a) + ", e " + std::to_string(e.e) + ")");
  }
}

// GPS (RINEX 2 and 3) and QZSS (RINEX 3.04 table A8 / A12: the same layout).
KeplerEphemeris read_gps_like(const Record& r, GnssSystem system, int prn) {
  KeplerEphemeris e;
  e.system = system;
  e.prn = prn;
  e.toc = gps_from_calendar(r.epoch());
  read_kepler_orbit(r, e);
  const double toe_s = r.orbit(3, 0, "Toe");
  e.toe = GpsTime{whole(r.orbit(5, 2, "GPS week"), r.where(5), "GPS week"), toe_s};
  e.health = r.orbit(6, 1, "SV health");
  e.tgd_s = r.orbit(6, 2, "TGD");
  return e;
}

// Galileo (table A8): GST weeks continuous with GPS weeks; the data sources word tells I/NAV
// from F/NAV, and with it which group delay the E1 single-frequency user applies.
KeplerEphemeris read_galileo(const Record& r, int prn, bool& fnav) {
  KeplerEphemeris e;
  e.system = GnssSystem::galileo;
  e.prn = prn;
  e.toc = gps_from_calendar(r.epoch());
  read_kepler_orbit(r, e);
  const double toe_s = r.orbit(3, 0, "Toe");
  const int sources = whole(r.orbit(5, 1, "data sources"), r.where(5), "data sources");
  const bool inav = (sources & 0b101) != 0 || (sources & (1 << 9)) != 0;
  fnav = (sources & 0b010) != 0 || (sources & (1 << 8)) != 0;
  if (inav == fnav) {
    throw DataError(r.where(5), "data sources " + std::to_string(sources) +
                                    (inav ? " claim both I/NAV and F/NAV" : " name neither I/NAV nor F/NAV") +
                                    " (bits 0 and 2 I/NAV, bit 1 F/NAV)");
  }
  e.toe = GpsTime{whole(r.orbit(5, 2, "GAL week"), r.where(5), "GAL week"), toe_s};
  e.health = r.orbit(6, 1, "SV health");
  e.tgd_s = fnav ? r.orbit(6, 2, "BGD E5a/E1") : r.orbit(6, 3, "BGD E5b/E1");
  return e;
}

// BeiDou D1/D2 (table A14): BDT weeks and epochs, moved to the GPS scale.
KeplerEphemeris read_beidou(const Record& r, int prn) {
  KeplerEphemeris e;
  e.system = GnssSystem::beidou;
  e.prn = prn;
  e.system_time_offset_s = kGpsMinusBdt_s;
  e.toc = gps_from_calendar(r.epoch()).plus(kGpsMinusBdt_s);
  read_kepler_orbit(r, e);
  const double toe_bdt_s = r.orbit(3, 0, "Toe");
  const int bdt_week = whole(r.orbit(5, 2, "BDT week"), r.where(5), "BDT week");
  e.toe = GpsTime{bdt_week + kBdtWeekOffset, toe_bdt_s}.plus(kGpsMinusBdt_s);
  e.health = r.orbit(6, 1, "SatH1");
  e.tgd_s = r.orbit(6, 2, "TGD1 B1/B3");
  return e;
}

// GLONASS (table A10): the epoch tb in UTC(SU) (to which GLONASS time is tied, +3 h and tau_c
// aside), states in km.
GlonassEphemeris read_glonass(const Record& r, int slot, const RinexNav& nav) {
  GlonassEphemeris g;
  g.slot = slot;
  const UtcTime tb_utc = r.epoch();
  const int leap = nav.has_leap_seconds ? nav.leap_seconds_s : gps_minus_utc_s(tb_utc);
  g.toe = gps_from_calendar(tb_utc).plus(leap);
  g.clock_bias_s = r.clock(0, "-TauN");
  g.relative_frequency_bias = r.clock(1, "+GammaN");
  for (std::size_t k = 0; k < 3; ++k) {
    g.r_m(static_cast<Eigen::Index>(k)) = kKm * r.orbit(1 + k, 0, "satellite position");
    g.v_mps(static_cast<Eigen::Index>(k)) = kKm * r.orbit(1 + k, 1, "satellite velocity");
    g.a_lunisolar_mps2(static_cast<Eigen::Index>(k)) = kKm * r.orbit(1 + k, 2, "lunisolar acceleration");
  }
  g.health = r.orbit(1, 3, "health");
  g.frequency_channel = whole(r.orbit(2, 3, "frequency number"), r.where(2), "frequency number");
  g.age_days = r.orbit(3, 3, "age of operational information");
  const double radius_m = g.r_m.norm();
  if (g.frequency_channel < -7 || g.frequency_channel > 13 || !(radius_m > 2.0e7 && radius_m < 3.2e7)) {
    throw DataError(r.where(0), "implausible GLONASS record (R" + std::to_string(slot) + ", frequency number " +
                                    std::to_string(g.frequency_channel) + ", |r| " + std::to_string(radius_m / kKm) +
                                    " km)");
  }
  return g;
}

void read_header_line(const std::string& l, const std::string& label, const std::string& w, RinexNav& nav,
                      char& file_type) {
  if (label.rfind("RINEX VERSION / TYPE", 0) == 0) {
    nav.version = field(l, 0, 9, w);
    nav.version_major = static_cast<int>(nav.version);
    file_type = l.size() > 20 ? l[20] : ' ';
  } else if (label.rfind("ION ALPHA", 0) == 0 || label.rfind("ION BETA", 0) == 0) {
    std::array<double, 4>& target = label.rfind("ION ALPHA", 0) == 0 ? nav.ion_alpha : nav.ion_beta;
    for (std::size_t k = 0; k < 4; ++k) target[k] = field(l, 2 + 12 * k, 12, w);
    nav.has_klobuchar = true;
  } else if (label.rfind("IONOSPHERIC CORR", 0) == 0 && (l.rfind("GPSA", 0) == 0 || l.rfind("GPSB", 0) == 0)) {
    std::array<double, 4>& target = l.rfind("GPSA", 0) == 0 ? nav.ion_alpha : nav.ion_beta;
    for (std::size_t k = 0; k < 4; ++k) target[k] = field(l, 5 + 12 * k, 12, w);
    nav.has_klobuchar = true;
  } else if (label.rfind("TIME SYSTEM CORR", 0) == 0) {
    // A4,1X,D17.10,D16.9,1X,I6,1X,I4,1X,A5,1X,I2
    TimeSystemCorrection c;
    c.type = l.substr(0, 4);
    c.a0_s = required(l, 5, 17, w, "a0");
    c.a1 = required(l, 22, 16, w, "a1");
    c.reference_tow_s = whole(required(l, 38, 7, w, "reference time T"), w, "reference time T");
    c.reference_week = whole(required(l, 45, 5, w, "reference week W"), w, "reference week W");
    const std::string source = l.size() > 51 ? l.substr(51, 5) : "";
    c.source = source.substr(0, source.find_last_not_of(' ') + 1);
    c.utc_id = static_cast<int>(field(l, 57, 2, w));
    nav.time_corrections.push_back(c);
  } else if (label.rfind("LEAP SECONDS", 0) == 0) {
    // I6 current leap seconds, ..., A3 time system (blank or GPS: GPS - UTC; BDS: BDT - UTC).
    nav.leap_seconds_s = whole(required(l, 0, 6, w, "leap seconds"), w, "leap seconds");
    if (l.size() > 24 && l.substr(24, 3) == "BDS") nav.leap_seconds_s += static_cast<int>(kGpsMinusBdt_s);
    nav.has_leap_seconds = true;
  }
}

// Lines of a RINEX 3 record of system letter s (GLONASS gained a fifth line in 3.05).
std::size_t record_lines(char s, double version) {
  if (s == 'R') return version >= 3.045 ? 5 : 4;
  return s == 'S' ? 4 : 8;
}

}  // namespace

std::vector<std::string> rinex_nav_skipped_lines(const RinexNav& nav) {
  const auto counted = [](std::size_t n, const std::string& what) {
    return std::to_string(n) + " " + what + (n == 1 ? " record" : " records");
  };
  std::vector<std::string> out;
  for (const auto& [letter, count] : nav.skipped_records) {
    const std::string name = letter == 'S' ? "SBAS" : letter == 'I' ? "IRNSS/NavIC" : "system";
    out.push_back(nav.path + ": " +
                  counted(static_cast<std::size_t>(count), name + " (" + std::string(1, letter) + ")") +
                  " skipped (not modelled)");
  }
  if (!nav.galileo_fnav.empty()) {
    out.push_back(nav.path + ": " + counted(nav.galileo_fnav.size(), "Galileo F/NAV") +
                  " read but not used (the simulated signal is E1, whose group delay is I/NAV's BGD(E5b,E1))");
  }
  return out;
}

RinexNav read_rinex_nav(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path, "cannot open navigation file (does it exist and is it readable?)");
  RinexNav nav;
  nav.path = path;
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  std::size_t i = 0;
  char file_type = ' ';
  std::size_t type_line = 0;
  const auto where = [&](std::size_t k) { return path + ":" + std::to_string(k + 1); };
  // Header.
  for (; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const std::string label = l.size() > 60 ? l.substr(60) : "";
    if (label.rfind("RINEX VERSION / TYPE", 0) == 0) type_line = i;
    if (label.rfind("END OF HEADER", 0) == 0) {
      ++i;
      break;
    }
    read_header_line(l, label, where(i), nav, file_type);
  }
  if (nav.version_major != 2 && nav.version_major != 3) {
    throw DataError(path, "not a RINEX 2 or 3 navigation file (version " + std::to_string(nav.version_major) + ")");
  }
  // The file type (column 21 of RINEX VERSION / TYPE): N for GPS (RINEX 2) or GNSS (RINEX 3)
  // navigation; RINEX 2's G (GLONASS) and H (SBAS) navigation files are not read.
  if (file_type != 'N') {
    const std::string what = file_type == 'O'   ? "an observation file"
                             : file_type == 'M' ? "a meteorological file"
                             : file_type == 'G'
                                 ? "a GLONASS navigation file (RINEX 2 type G; GLONASS is read from RINEX 3 files)"
                             : file_type == 'H' ? "an SBAS navigation file (no GPS ephemerides)"
                                                : "of file type '" + std::string(1, file_type) + "'";
    throw DataError(where(type_line),
                    "RINEX VERSION / TYPE says this is " + what + ", not a GPS or mixed navigation file (type N)");
  }
  const bool v3 = nav.version_major == 3;
  const std::size_t indent = v3 ? 4 : 3;  // of continuation lines
  while (i < lines.size()) {
    const std::string& first = lines[i];
    if (first.find_first_not_of(' ') == std::string::npos) {
      ++i;
      continue;
    }
    const char letter = v3 ? first[0] : 'G';
    const std::optional<GnssSystem> system = system_from_rinex_letter(letter);
    if (!system && letter != 'S' && letter != 'I') {
      throw DataError(where(i), "unknown satellite system letter '" + std::string(1, letter) +
                                    "' at the start of a record (RINEX 3: G, R, E, C, J, S, I)");
    }
    const std::size_t count = v3 ? record_lines(letter, nav.version) : 8;
    for (std::size_t k = 1; k < count; ++k) {
      if (i + k >= lines.size()) {
        throw DataError(where(i), "navigation record cut short: the file ends after " + std::to_string(k) + " of its " +
                                      std::to_string(count) + " lines");
      }
      if (lines[i + k].compare(0, indent, std::string(indent, ' ')) != 0) {
        throw DataError(where(i + k), "navigation record of line " + std::to_string(i + 1) + " cut short: line " +
                                          std::to_string(k + 1) + " of its " + std::to_string(count) +
                                          " lines starts a new record");
      }
    }
    const Record r(lines, i, v3, path);
    const std::string w = where(i);
    if (!system) {
      ++nav.skipped_records[letter];
      i += count;
      continue;
    }
    const int prn = whole(required(first, v3 ? 1 : 0, 2, w, "satellite number"), w, "satellite number");
    switch (*system) {
      case GnssSystem::gps: {
        const KeplerEphemeris e = read_gps_like(r, GnssSystem::gps, prn);
        if (e.prn < 1 || e.prn > 63 || !(e.sqrt_a > 1000.0) || !(e.e >= 0.0 && e.e < 1.0)) {
          throw DataError(w, "implausible GPS ephemeris (PRN " + std::to_string(e.prn) + ")");
        }
        nav.gps.push_back(e);
        break;
      }
      case GnssSystem::qzss: {
        const KeplerEphemeris e = read_gps_like(r, GnssSystem::qzss, prn);
        check_kepler(e, 'J', 10, w);
        nav.qzss.push_back(e);
        break;
      }
      case GnssSystem::galileo: {
        bool fnav = false;
        const KeplerEphemeris e = read_galileo(r, prn, fnav);
        check_kepler(e, 'E', 36, w);
        (fnav ? nav.galileo_fnav : nav.galileo).push_back(e);
        break;
      }
      case GnssSystem::beidou: {
        const KeplerEphemeris e = read_beidou(r, prn);
        check_kepler(e, 'C', 63, w);
        nav.beidou.push_back(e);
        break;
      }
      case GnssSystem::glonass:
        if (prn < 1 || prn > 27) throw DataError(w, "GLONASS slot R" + std::to_string(prn) + " is outside 1..27");
        nav.glonass.push_back(read_glonass(r, prn, nav));
        break;
    }
    i += count;
  }
  if (nav.gps.empty() && nav.galileo.empty() && nav.galileo_fnav.empty() && nav.beidou.empty() && nav.qzss.empty() &&
      nav.glonass.empty()) {
    std::string skipped;
    for (const auto& [letter, n] : nav.skipped_records) {
      skipped += (skipped.empty() ? " (skipped: " : ", ") + std::to_string(n) + " " + std::string(1, letter);
    }
    throw DataError(path, "holds no GPS, Galileo, BeiDou, GLONASS or QZSS navigation record" +
                              (skipped.empty() ? std::string() : skipped + ")"));
  }
  return nav;
}

}  // namespace sumonav::sensors
