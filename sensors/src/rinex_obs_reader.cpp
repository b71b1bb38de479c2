#include "sumonav/sensors/rinex_obs_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "obs_from_nav.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/sensors/rinex_obs_writer.hpp"

namespace sumonav::sensors {
namespace {

// The file's lines with their 1-based numbers, read one at a time.
class Lines {
 public:
  explicit Lines(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw DataError(path, "cannot open file (does it exist and is it readable?)");
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++number_;
    return true;
  }
  std::size_t number() const noexcept { return number_; }
  std::string where() const { return path_ + " line " + std::to_string(number_); }
  std::string where(std::size_t line) const { return path_ + " line " + std::to_string(line); }

 private:
  std::string path_;
  std::ifstream in_;
  std::size_t number_ = 0;
};

// Columns [first, first + width) of a line, 1-based as RINEX's tables count them; a short line
// reads as blank-padded.
std::string columns(const std::string& line, std::size_t first, std::size_t width) {
  if (line.size() < first) return std::string(width, ' ');
  std::string s = line.substr(first - 1, width);
  s.resize(width, ' ');
  return s;
}

std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(' ');
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(' ') - a + 1);
}

// A number in its columns: nullopt when blank; DataError when not a number.
std::optional<double> number_in(const std::string& line, std::size_t first, std::size_t width, const std::string& where,
                                const char* what) {
  const std::string text = trimmed(columns(line, first, width));
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw DataError(where, "columns " + std::to_string(first) + "-" + std::to_string(first + width - 1) + " (" + what +
                               "): '" + text + "' is not a number");
  }
  return v;
}

double required_number(const std::string& line, std::size_t first, std::size_t width, const std::string& where,
                       const char* what) {
  const std::optional<double> v = number_in(line, first, width, where, what);
  if (!v) {
    throw DataError(where, "columns " + std::to_string(first) + "-" + std::to_string(first + width - 1) + " (" + what +
                               ") are blank");
  }
  return *v;
}

int whole_number(const std::string& line, std::size_t first, std::size_t width, const std::string& where,
                 const char* what, int lo, int hi) {
  const double v = required_number(line, first, width, where, what);
  if (!(v >= lo && v <= hi && v == std::floor(v))) {
    throw DataError(where, std::string(what) + " " + format_number(v) + " is not a whole number in " +
                               std::to_string(lo) + " .. " + std::to_string(hi));
  }
  return static_cast<int>(v);
}

std::string label_of(const std::string& line) { return trimmed(columns(line, 61, 20)); }

// SYS / # / OBS TYPES: a system's first line, then continuation lines of 13 types each.
void obs_types_line(const std::string& line, Lines& lines, RinexObsHeaderInfo& h, char& current,
                    std::size_t& expected) {
  const char sys = line.empty() ? ' ' : line[0];
  if (sys != ' ') {
    current = sys;
    expected = static_cast<std::size_t>(whole_number(line, 4, 3, lines.where(), "number of observation types", 1, 999));
    h.obs_types[current].clear();
  } else if (current == ' ') {
    throw DataError(lines.where(), "SYS / # / OBS TYPES continuation line without a system line before it");
  }
  std::vector<std::string>& types = h.obs_types[current];
  for (std::size_t k = 0; k < 13 && types.size() < expected; ++k) {
    const std::string type = trimmed(columns(line, 8 + 4 * k, 3));
    if (type.empty()) break;
    types.push_back(type);
  }
}

// GLONASS SLOT / FRQ #: I3 (count, first line only), then up to 8 of (1X,A1,I2,1X,I2) from
// column 5.
void glonass_slots_line(const std::string& line, const std::string& where, RinexObsHeaderInfo& h) {
  for (std::size_t k = 0; k < 8; ++k) {
    const std::size_t first = 5 + 7 * k;
    const std::string id = columns(line, first, 3);
    if (trimmed(id).empty()) break;
    if (id[0] != 'R') throw DataError(where, "GLONASS SLOT / FRQ #: '" + id + "' is not a GLONASS satellite (Rnn)");
    const int slot = whole_number(line, first + 1, 2, where, "GLONASS slot", 1, 99);
    h.glonass_channels[slot] = whole_number(line, first + 4, 2, where, "GLONASS frequency channel", -7, 13);
  }
}

GpsTime calendar_time(const std::string& line, std::size_t first, const std::string& where) {
  // Epoch fields: year I4 (or I6 in the header), then month, day, hour, minute, second.
  UtcTime c;
  const bool header = first == 1;
  const std::size_t w = header ? 6 : 3;
  const std::size_t year_width = header ? 6 : 4;
  std::size_t at = first;
  c.year = whole_number(line, at, year_width, where, "year", 1980, 2999);
  at += year_width;
  c.month = whole_number(line, at, w, where, "month", 1, 12);
  at += w;
  c.day = whole_number(line, at, w, where, "day", 1, 31);
  at += w;
  c.hour = whole_number(line, at, w, where, "hour", 0, 23);
  at += w;
  c.minute = whole_number(line, at, w, where, "minute", 0, 59);
  at += w;
  c.second = required_number(line, at, header ? 13 : 11, where, "second");
  if (!(c.second >= 0.0 && c.second < 61.0)) {
    throw DataError(where, "second " + format_number(c.second) + " is outside 0 .. 61");
  }
  return gps_from_calendar(c);
}

RinexObsHeaderInfo read_header(Lines& lines, const std::string& path) {
  RinexObsHeaderInfo h;
  std::string line;
  if (!lines.next(line)) throw DataError(path, "is empty: not a RINEX observation file");
  if (label_of(line) != "RINEX VERSION / TYPE") {
    throw DataError(lines.where(), "not a RINEX file: the first line has no RINEX VERSION / TYPE label");
  }
  h.version = required_number(line, 1, 9, lines.where(), "format version");
  if (columns(line, 21, 1) != "O") {
    throw DataError(lines.where(), "file type '" + columns(line, 21, 1) + "', not 'O': not an observation file");
  }
  if (h.version < 3.0) {
    throw DataError(lines.where(), "RINEX " + format_number(h.version) +
                                       " observation file: only RINEX 3.0x is read; convert it to 3.04, e.g. with "
                                       "RTKLIB's convbin -r rinex -v 3.04 -o OUT.obs FILE");
  }
  if (h.version >= 4.0) {
    throw DataError(lines.where(), "RINEX " + format_number(h.version) + " observation file: only RINEX 3.0x is read");
  }
  h.system = columns(line, 41, 1)[0];
  if (h.system == ' ') h.system = 'G';  // RINEX 3: blank means GPS
  char current = ' ';
  std::size_t expected = 0;
  bool first_obs = false;
  while (lines.next(line)) {
    const std::string label = label_of(line);
    if (label == "END OF HEADER") {
      h.lines = lines.number();
      if (h.obs_types.empty()) throw DataError(path, "the header has no SYS / # / OBS TYPES line");
      for (const auto& [sys, types] : h.obs_types) {
        if (types.empty()) throw DataError(path, std::string("SYS / # / OBS TYPES of ") + sys + " lists no type");
      }
      if (!first_obs) throw DataError(path, "the header has no TIME OF FIRST OBS line");
      return h;
    }
    if (label == "SYS / # / OBS TYPES") {
      obs_types_line(line, lines, h, current, expected);
    } else if (label == "TIME OF FIRST OBS") {
      h.time_of_first_obs = calendar_time(line, 1, lines.where());
      h.time_system = trimmed(columns(line, 49, 3));
      first_obs = true;
    } else if (label == "INTERVAL") {
      h.interval_s = required_number(line, 1, 10, lines.where(), "interval");
    } else if (label == "GLONASS SLOT / FRQ #") {
      glonass_slots_line(line, lines.where(), h);
    } else if (label == "APPROX POSITION XYZ") {
      for (int k = 0; k < 3; ++k) {
        h.approx_position_ecef_m[k] =
            required_number(line, 1 + 14 * static_cast<std::size_t>(k), 14, lines.where(), "approximate position");
      }
    }
  }
  throw DataError(path, "ends before END OF HEADER");
}

// The index of the first of `names` among a system's types, or -1.
int type_index(const std::vector<std::string>& types, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    const auto it = std::find(types.begin(), types.end(), n);
    if (it != types.end()) return static_cast<int>(it - types.begin());
  }
  return -1;
}

// The LLI or signal-strength digit in column `col`: blank reads 0.
int indicator(const std::string& line, std::size_t col, const std::string& where, const char* what) {
  const char c = columns(line, col, 1)[0];
  if (c == ' ') return 0;
  if (c < '0' || c > '9') {
    throw DataError(where,
                    std::string("column ") + std::to_string(col) + " (" + what + "): '" + c + "' is not a digit");
  }
  return c - '0';
}

// One observation record (satellite id, then 16 columns per type).
RinexSatObs satellite_record(const std::string& line, const RinexObsHeaderInfo& h, const std::string& where) {
  RinexSatObs s;
  const std::string id = columns(line, 1, 3);
  s.system = id[0];
  std::string digits = id.substr(1);
  std::replace(digits.begin(), digits.end(), ' ', '0');
  if (!std::isupper(static_cast<unsigned char>(s.system)) || !std::isdigit(static_cast<unsigned char>(digits[0])) ||
      !std::isdigit(static_cast<unsigned char>(digits[1]))) {
    throw DataError(where, "'" + id + "' is not a satellite (a system letter and two digits, e.g. G05)");
  }
  s.prn = std::stoi(digits);
  const auto types = h.obs_types.find(s.system);
  if (types == h.obs_types.end()) {
    throw DataError(where, "satellite " + id + ": the header lists no observation types for system " + s.system);
  }
  const std::vector<std::string>& t = types->second;
  if (line.size() > 3 + 16 * t.size() && !trimmed(line.substr(3 + 16 * t.size())).empty()) {
    throw DataError(where, "satellite " + id + ": the record is longer than its " + std::to_string(t.size()) +
                               " observation types of 16 columns");
  }
  for (std::size_t k = 0; k < t.size(); ++k) {
    const std::size_t first = 4 + 16 * k;
    const std::string what = t[k] + " of " + id;
    number_in(line, first, 14, where, what.c_str());
    indicator(line, first + 14, where, "loss of lock indicator");
    indicator(line, first + 15, where, "signal strength");
  }
  // The first of `names` this record has a value of (a receiver may track C1W, not C1C).
  const auto value = [&](std::initializer_list<const char*> names, int* lli) {
    for (const char* n : names) {
      const int k = type_index(t, {n});
      if (k < 0) continue;
      const std::size_t first = 4 + 16 * static_cast<std::size_t>(k);
      const std::optional<double> v = number_in(line, first, 14, where, n);
      if (!v) continue;
      if (lli != nullptr) *lli = indicator(line, first + 14, where, "loss of lock indicator");
      return *v;
    }
    return std::nan("");
  };
  switch (s.system) {
    case 'E':
      s.pseudorange_m = value({"C1C", "C1X", "C1B"}, &s.lli);
      s.doppler_hz = value({"D1C", "D1X", "D1B"}, nullptr);
      s.cn0_dbhz = value({"S1C", "S1X", "S1B"}, nullptr);
      break;
    case 'C':
      s.pseudorange_m = value({"C2I", "C1I"}, &s.lli);
      s.doppler_hz = value({"D2I", "D1I"}, nullptr);
      s.cn0_dbhz = value({"S2I", "S1I"}, nullptr);
      break;
    case 'R':
      s.pseudorange_m = value({"C1C", "C1P"}, &s.lli);
      s.doppler_hz = value({"D1C", "D1P"}, nullptr);
      s.cn0_dbhz = value({"S1C", "S1P"}, nullptr);
      break;
    default:
      s.pseudorange_m = value({"C1C", "C1W", "C1P"}, &s.lli);
      s.doppler_hz = value({"D1C", "D1W", "D1P"}, nullptr);
      s.cn0_dbhz = value({"S1C", "S1W", "S1P"}, nullptr);
      break;
  }
  return s;
}

// `count` records after an epoch line; DataError when the file ends or an epoch line comes first.
std::vector<std::string> records_after(Lines& lines, std::size_t count, std::size_t epoch_line, const char* what) {
  std::vector<std::string> out;
  std::string line;
  while (out.size() < count) {
    if (!lines.next(line) || (!line.empty() && line[0] == '>')) {
      throw DataError(lines.where(epoch_line), "truncated epoch: it announces " + std::to_string(count) + " " + what +
                                                   ", " + std::to_string(out.size()) + " follow" +
                                                   (line.empty() || line[0] != '>' ? " before the end of the file"
                                                                                   : " before the next epoch record"));
    }
    out.push_back(line);
  }
  return out;
}

// One warning per GLONASS slot whose channels disagree, by slot.
using ChannelWarnings = std::map<int, std::string>;

std::string signed_channel(int k) { return (k > 0 ? "+" : "") + std::to_string(k); }

// The FDMA channel of GLONASS `slot` at t: the navigation record's (nearest in time), else the
// header's GLONASS SLOT / FRQ #, else 0 (the satellite then has no ephemeris and is skipped).
// The record wins, as in RTKLIB (sat2freq: the ephemeris' frq before the header's glo_fcn):
// it comes with the orbit that is used, and a header line is typed by whoever made the file.
// Where both exist and disagree, one warning per slot names both channels and both files.
int glonass_channel(const RinexObsHeaderInfo& h, const detail::ObsFromNav& from_nav, int slot, const GpsTime& t,
                    const std::string& obs_path, const std::string& nav_path, ChannelWarnings& warnings) {
  const std::optional<int> record = from_nav.glonass_channel(slot, t);
  const auto header = h.glonass_channels.find(slot);
  if (!record) return header != h.glonass_channels.end() ? header->second : 0;
  if (header != h.glonass_channels.end() && header->second != *record && !warnings.count(slot)) {
    warnings[slot] = obs_path + ": GLONASS " + rinex_satellite_id(GnssSystem::glonass, slot).data() + " has channel " +
                     signed_channel(header->second) + " in its GLONASS SLOT / FRQ # header line but " +
                     signed_channel(*record) + " in the navigation record of " + nav_path +
                     ": the navigation record's channel is used (as RTKLIB does)";
  }
  return *record;
}

}  // namespace

bool is_rinex_obs(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return label_of(line) == "RINEX VERSION / TYPE" && columns(line, 21, 1) == "O";
}

RinexObsFile parse_rinex_obs(const std::string& path) {
  Lines lines(path);
  RinexObsFile f;
  f.path = path;
  f.header = read_header(lines, path);
  std::string line;
  while (lines.next(line)) {
    if (trimmed(line).empty()) continue;
    const std::size_t at = lines.number();
    const std::string where = lines.where();
    if (line[0] != '>') {
      throw DataError(where, "expected an epoch record ('>' in column 1), got '" + line.substr(0, 20) +
                                 "': the epoch before has more satellite records than its count says");
    }
    const int flag = whole_number(line, 32, 1, where, "epoch flag", 0, 6);
    const auto count = static_cast<std::size_t>(whole_number(line, 33, 3, where, "number of satellites", 0, 999));
    if (flag >= 2 && flag <= 5) {
      records_after(lines, count, at, "special records");
      ++f.event_records;
      continue;
    }
    RinexObsEpoch e;
    e.t_gps = calendar_time(line, 3, where);
    e.flag = flag;
    e.line = at;
    const std::vector<std::string> records = records_after(lines, count, at, "satellite records");
    if (flag == 6) {
      ++f.cycle_slip_records;
      continue;
    }
    if (!f.epochs.empty() && !(e.t_gps.minus(f.epochs.back().t_gps) > 0.0)) {
      throw DataError(where, "epoch " + format_number(e.t_gps.tow_s) + " s of GPS week " +
                                 std::to_string(e.t_gps.week) + " does not follow the previous epoch (" +
                                 lines.where(f.epochs.back().line) + ")");
    }
    for (std::size_t k = 0; k < records.size(); ++k) {
      e.satellites.push_back(satellite_record(records[k], f.header, lines.where(at + 1 + k)));
    }
    f.epochs.push_back(std::move(e));
  }
  return f;
}

ObsLog read_rinex_obs_log(const std::string& path, const RinexNav& nav, const GpsTime& gps_at_t0,
                          const LogReadOptions& options) {
  const RinexObsFile file = parse_rinex_obs(path);
  const RinexObsHeaderInfo& h = file.header;
  if (h.time_system != "GPS" && !(h.time_system.empty() && h.system == 'G')) {
    throw DataError(path, "TIME OF FIRST OBS is in the time system '" + h.time_system +
                              "': only GPS time is read (a mixed file must name it)");
  }
  ObsLog log;
  log.gps_start = gps_at_t0;
  LogWarnings warnings(path, "line");
  detail::ObsFromNav from_nav(nav, path);
  std::map<char, long long> other_systems;
  ChannelWarnings channel_warnings;
  for (const RinexObsEpoch& re : file.epochs) {
    GnssEpoch epoch;
    epoch.t_s = re.t_gps.minus(gps_at_t0);
    if (!(std::abs(epoch.t_s) <= log_bounds::kMaxAbsTime_s)) {
      throw DataError(path + " line " + std::to_string(re.line), "the epoch is " + format_number(epoch.t_s) +
                                                                     " s from the GPS time of t_s = 0 (--t0): beyond " +
                                                                     format_number(log_bounds::kMaxAbsTime_s) + " s");
    }
    for (std::size_t k = 0; k < re.satellites.size(); ++k) {
      const RinexSatObs& s = re.satellites[k];
      const std::string where = path + " line " + std::to_string(re.line + 1 + k);
      const std::optional<GnssSystem> system = system_from_rinex_letter(s.system);
      if (system && !options.reads(*system)) {
        ++log.rows_skipped;
        continue;
      }
      if (!system || !from_nav.has_records(*system)) {
        ++other_systems[s.system];
        ++log.rows_skipped;
        continue;
      }
      if (std::isnan(s.pseudorange_m)) {
        ++log.rows_skipped;
        continue;
      }
      const std::string sat = std::string(1, s.system) + std::to_string(s.prn);
      if (*system == GnssSystem::gps && (s.prn < 1 || s.prn > 63)) {
        throw DataError(where, sat + " is not a GPS PRN (1 .. 63)");
      }
      if (s.prn < 1) throw DataError(where, sat + " is not a satellite number (1 .. 99)");
      if (!(s.pseudorange_m >= log_bounds::kMinPseudorange_m && s.pseudorange_m <= log_bounds::kMaxPseudorange_m)) {
        throw DataError(where, "pseudorange " + format_number(s.pseudorange_m) + " m of " + sat +
                                   " is beyond the plausible 1e7 .. 5e7 m");
      }
      GnssSatObservation o;
      o.system = *system;
      o.prn = s.prn;
      if (*system == GnssSystem::glonass) {
        o.frequency_channel = glonass_channel(h, from_nav, s.prn, re.t_gps, path, nav.path, channel_warnings);
      }
      o.pseudorange_m = s.pseudorange_m;
      const bool has_rate = !std::isnan(s.doppler_hz);
      o.pseudorange_rate_mps =
          has_rate ? pseudorange_rate_from_doppler_mps(o.system, o.frequency_channel, s.doppler_hz) : 0.0;
      o.sigma_m = std::nan("");
      o.sigma_rate_mps = has_rate ? std::nan("") : detail::kNoRateSigma_mps;
      o.cn0_dbhz = std::isnan(s.cn0_dbhz) ? 0.0 : s.cn0_dbhz;
      o.path = SignalPath::los;
      if (!from_nav.satellite(o, re.t_gps, epoch.t_s, re.line + 1 + k, warnings)) continue;
      epoch.observations.push_back(o);
    }
    from_nav.complete_epoch(epoch, re.t_gps, re.line, warnings);
    detail::default_sigmas(epoch);
    log.epochs.push_back(std::move(epoch));
  }
  if (log.epochs.size() >= 2) {
    std::vector<double> steps;
    for (std::size_t i = 1; i < log.epochs.size(); ++i) steps.push_back(log.epochs[i].t_s - log.epochs[i - 1].t_s);
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    log.step_s = sorted[sorted.size() / 2];
    // As read_obs_log: epochs may be up to 30 s apart (or the caller's larger limit).
    const double max_gap_s = std::max(options.max_gap_s, 30.0);
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (steps[i] <= 1.5 * log.step_s) continue;
      const std::string where = path + " line " + std::to_string(file.epochs[i + 1].line);
      if (steps[i] > max_gap_s) {
        throw DataError(where, "gap of " + format_number(steps[i]) +
                                   " s after the previous epoch exceeds the tolerated " + format_number(max_gap_s) +
                                   " s");
      }
      warnings.add({"gap longer than 1.5 epoch intervals", "gaps longer than 1.5 epoch intervals", "s"},
                   log.epochs[i + 1].t_s, file.epochs[i + 1].line, steps[i]);
    }
  }
  log.warnings = warnings.lines();
  for (const auto& [slot, line] : channel_warnings) log.warnings.push_back(line);
  from_nav.finish(log.warnings);
  if (!other_systems.empty()) {
    std::string counts;
    for (const auto& [sys, n] : other_systems)
      counts += (counts.empty() ? "" : ", ") + std::string(1, sys) + ": " + std::to_string(n);
    log.warnings.push_back(path + ": observations of systems without navigation records skipped (" + counts + ")");
  }
  return log;
}

}  // namespace sumonav::sensors
