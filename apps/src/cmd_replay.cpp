// sumonav replay: the navigation filters on recorded drive logs (our own `sumonav sensors`
// output or a user's drive in the same formats), with GNSS outages introduced in
// post-processing as the seed's experiments did, scored against a truth file when given.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_support.hpp"
#include "commands.hpp"
#include "replay_gnss_inputs.hpp"
#include "replay_time_origin.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/nav/method_registry.hpp"
#include "sumonav/results/nav_csv.hpp"
#include "sumonav/results/run_summary.hpp"
#include "sumonav/scenarios/nav_section.hpp"
#include "sumonav/sensors/gnss_config.hpp"
#include "sumonav/sensors/gnss_fix.hpp"
#include "sumonav/sensors/imu_config.hpp"
#include "sumonav/sensors/imu_frame.hpp"
#include "sumonav/sensors/nmea_reader.hpp"
#include "sumonav/sensors/odometer_config.hpp"
#include "sumonav/sensors/rinex_nav.hpp"
#include "sumonav/sensors/sensor_log_reader.hpp"
#include "sumonav/sim/filter_tuning.hpp"
#include "sumonav/sim/nav_session.hpp"

namespace sumonav::cli {
namespace {

struct OutageSpec {
  double start_s = 0.0;
  double duration_s = 0.0;
  int visible = 0;
  std::string text;  ///< as given, for messages ("--outage <text>")
};

OutageSpec parse_outage(const std::string& text) {
  const std::string where = "--outage " + text;
  std::vector<double> parts;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t colon = std::min(text.find(':', at), text.size());
    const std::string piece = text.substr(at, colon - at);
    const std::optional<double> v = parse_finite_number(piece);
    if (!v) throw ConfigError(where, "expected START:DURATION[:VISIBLE] in seconds, got '" + piece + "'");
    parts.push_back(*v);
    at = colon + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) throw ConfigError(where, "expected START:DURATION[:VISIBLE]");
  if (parts[0] < 0.0) throw ConfigError(where, "START must be >= 0 s");
  if (!(parts[1] > 0.0)) throw ConfigError(where, "DURATION must be > 0 s");
  // Checked before the conversion: a double out of int's range does not convert.
  if (parts.size() == 3 && (parts[2] < 0.0 || parts[2] != std::floor(parts[2]) || parts[2] > 99.0)) {
    throw ConfigError(where, "VISIBLE must be a whole number of satellites in 0..99");
  }
  return OutageSpec{parts[0], parts[1], parts.size() == 3 ? static_cast<int>(parts[2]) : 0, text};
}

// The truth at t_s, linear between the log's samples (nullopt outside it).
std::optional<TruthSample> truth_at(const sensors::TruthLog& truth, double t_s, std::size_t& cursor) {
  const std::vector<TruthSample>& v = truth.samples;
  if (v.empty() || t_s < v.front().t_s || t_s > v.back().t_s) return std::nullopt;
  while (cursor + 1 < v.size() && v[cursor + 1].t_s < t_s) ++cursor;
  if (cursor + 1 >= v.size()) return v.back();
  const TruthSample& p = v[cursor];
  const TruthSample& q = v[cursor + 1];
  const double f = (t_s - p.t_s) / (q.t_s - p.t_s);
  if (f == 0.0) return p;
  TruthSample t = p;
  t.t_s = t_s;
  t.position = ecef_to_geodetic((1.0 - f) * geodetic_to_ecef(p.position) + f * geodetic_to_ecef(q.position));
  t.v_enu = (1.0 - f) * p.v_enu + f * q.v_enu;
  return t;
}

std::string joined_ids(const std::vector<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out;
}

nav::Scheme scheme_of(const std::string& scheme) { return scheme == "tc3d" ? nav::Scheme::tc3d : nav::Scheme::lc2d; }

// What the command line asks for.
struct ReplayOptions {
  std::string imu_path;
  std::string odo_path;
  std::string out;
  std::string scheme;
  std::vector<std::string> methods;  ///< --method as given (empty: the config file's, else kf, kf-pci)
  std::optional<double> rate_hz;     ///< --rate as given (unset: the config file's, else 10 Hz)
  std::string config_path;           ///< --config (empty: none)
  std::vector<OutageSpec> outages;
  std::string imu_preset = "adi-mems";  ///< the filters' tuning follows this IMU (sim/filter_tuning.hpp)
  std::vector<GnssSystem> systems;      ///< --systems (empty: every system with observations and records)
};

// The logs, read and checked.
struct ReplayInputs {
  sensors::ImuLog imu;
  sensors::OdoLog odo;
  std::optional<sensors::FixLog> fixes;
  std::optional<sensors::ObsLog> obs;
  std::optional<sensors::TruthLog> truth;
  std::string gnss_path;
  std::vector<GnssSystem> systems;  ///< of the observations read (--gnss-obs)
};

void add_replay_options(cxxopts::Options& o) {
  // clang-format off
  o.add_options()
    ("imu", "IMU log (t_s, w_*_radps, f_*_mps2)", cxxopts::value<std::string>())
    ("odo", "odometer log (t_s, speed_mps)", cxxopts::value<std::string>())
    ("imu-columns", "the IMU log's column map KEY=COLUMN,... (keys t, gx, gy, gz, ax, ay, az, temp; docs/formats.md)",
     cxxopts::value<std::string>())
    ("imu-units", "the IMU log's units: time=s|ms|us|ns, gyro=rad/s|deg/s, accel=m/s2|g", cxxopts::value<std::string>())
    ("imu-frame", "the IMU's x, y, z axes in the vehicle as three letters of r/l, f/b, u/d (rfu: sumonav's; frd)",
     cxxopts::value<std::string>())
    ("imu-rotation", "C_b_s: 9 numbers row-major rotating the IMU's axes into x right, y forward, z up",
     cxxopts::value<std::string>())
    ("odo-columns", "the odometer log's column map (keys t, speed)", cxxopts::value<std::string>())
    ("odo-units", "the odometer log's units: time=s|ms|us|ns, speed=m/s|km/h|mph|kn", cxxopts::value<std::string>())
    ("gnss-fix", "GNSS fixes (gnss_fix_<id>.csv, a column-mapped CSV, or NMEA 0183 with --t0); LC only",
     cxxopts::value<std::string>())
    ("fix-columns", "the fix CSV's column map (keys t, lat, lon, h, ve, vn, vu or speed, bearing; valid, sats, pdop, "
     "hdop, sigma_e, sigma_n, sigma_u, sigma_v)", cxxopts::value<std::string>())
    ("fix-units", "the fix CSV's units: time=s|ms|us|ns, speed=m/s|km/h|mph|kn", cxxopts::value<std::string>())
    ("t0", "UTC time at t_s = 0 (ISO 8601, e.g. 2023-03-14T12:00:00Z): places NMEA and RINEX logs on the logs' t_s", cxxopts::value<std::string>())
    ("gnss-obs", "GNSS observations (gnss_obs_<id>.csv, or a RINEX 3 observation file with --nav and --t0)",
     cxxopts::value<std::string>())
    ("nav", "RINEX navigation file for --gnss-obs (satellite orbits and clocks); required for RINEX observations",
     cxxopts::value<std::string>())
    ("systems", "GNSS systems of --gnss-obs used, comma-separated (gps, galileo, beidou, glonass, qzss; default: every "
     "system with observations and, with --nav, navigation records)", cxxopts::value<std::string>())
    ("gnss-latency", "the GNSS time tags are late by S [s] against the IMU clock (measured at t - S)",
     cxxopts::value<std::string>()->default_value("0"))
    ("lever-arm", "IMU to GNSS antenna x,y,z [m] in the body frame (x right, y forward, z up)",
     cxxopts::value<std::string>()->default_value("0,0,0"))
    ("truth", "truth trajectory (truth_<id>.csv) to score against", cxxopts::value<std::string>())
    ("scheme", "lc2d or tc3d (a --config file's nav.schemes is not used)", cxxopts::value<std::string>())
    ("method", "navigation methods, comma-separated ids (" + joined_ids(nav::MethodRegistry::ids()) +
     "; default: the config file's nav.methods, else kf,kf-pci; oracles need --truth)", cxxopts::value<std::string>())
    ("outage", "START:DURATION[:VISIBLE] [s]: keep only VISIBLE satellites (default 0); repeatable",
     cxxopts::value<std::vector<std::string>>())
    ("rate", "output rate [Hz] (default: the config file's nav.output_rate_hz, else 10)", cxxopts::value<std::string>())
    ("config", "navigation settings: a scenario file (only its nav section is read) or a YAML file with a nav: "
     "section; its keys override the tuning --imu-preset derives, --method and --rate override it",
     cxxopts::value<std::string>())
    ("imu-preset", "IMU preset the filters are tuned for (" + joined_ids(sensors::imu_preset_names()) + ")",
     cxxopts::value<std::string>()->default_value("adi-mems"))
    ("out", "output folder (must not exist, or be empty)", cxxopts::value<std::string>())
    ("h,help", "show this help");
  // clang-format on
}

void check_outages(const std::vector<OutageSpec>& outages, bool fix_log, const std::string& cmd) {
  std::vector<OutageSpec> sorted = outages;
  std::sort(sorted.begin(), sorted.end(),
            [](const OutageSpec& x, const OutageSpec& y) { return x.start_s < y.start_s; });
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].start_s < sorted[i - 1].start_s + sorted[i - 1].duration_s) {
      throw ConfigError("--outage", "windows overlap: the one at " + format_number(sorted[i].start_s) +
                                        " s starts before the one at " + format_number(sorted[i - 1].start_s) +
                                        " s ends");
    }
  }
  if (!fix_log) return;
  for (const OutageSpec& w : outages) {
    if (w.visible >= 4) {
      throw UsageError(cmd, "an outage keeping " + std::to_string(w.visible) +
                                " satellites does nothing to a fix log (--gnss-fix has no satellites): "
                                "use VISIBLE < 4, or --gnss-obs");
    }
  }
}

// Every method must exist for the scheme, and a method that reads the truth (an oracle) needs it.
void check_methods(const std::vector<std::string>& methods, const std::string& scheme, const std::string& where,
                   bool have_truth, const std::string& cmd) {
  for (const std::string& m : methods) {
    const nav::MethodRow* row = nav::MethodRegistry::find(scheme_of(scheme), m);
    if (row == nullptr) {
      throw UsageError(cmd, where + ": no method '" + m + "' for " + scheme +
                                " (methods: " + joined_ids(nav::MethodRegistry::ids()) + ")");
    }
    if (row->oracle && !have_truth) {
      throw UsageError(cmd, where + ": '" + m + "' is an oracle, it reads the truth: give --truth (truth_<id>.csv)");
    }
  }
}

ReplayOptions replay_options(const cxxopts::ParseResult& a, const std::string& cmd) {
  ReplayOptions r;
  r.imu_path = required(a, "imu", cmd);
  r.odo_path = required(a, "odo", cmd);
  r.out = required(a, "out", cmd);
  r.scheme = required(a, "scheme", cmd);
  if (r.scheme != "lc2d" && r.scheme != "tc3d")
    throw UsageError(cmd, "--scheme must be lc2d or tc3d, got '" + r.scheme + "'");
  if (a.count("method")) {
    r.methods = parse_name_list(a["method"].as<std::string>(), "method", cmd);
    check_methods(r.methods, r.scheme, "--method", a.count("truth") > 0, cmd);
  }
  if (a.count("rate")) r.rate_hz = double_in_range(a, "rate", 0.1, 1000.0);
  if (a.count("config")) r.config_path = a["config"].as<std::string>();
  if (a.count("gnss-fix") == a.count("gnss-obs")) throw UsageError(cmd, "give one of --gnss-fix and --gnss-obs");
  if (r.scheme == "tc3d" && !a.count("gnss-obs")) throw UsageError(cmd, "--scheme tc3d needs --gnss-obs");
  if (a.count("systems")) {
    if (!a.count("gnss-obs")) throw UsageError(cmd, "--systems selects observations: it needs --gnss-obs");
    r.systems = parse_replay_systems(a["systems"].as<std::string>(), cmd);
  }
  r.imu_preset = a["imu-preset"].as<std::string>();
  const std::vector<std::string> presets = sensors::imu_preset_names();
  if (std::find(presets.begin(), presets.end(), r.imu_preset) == presets.end()) {
    throw UsageError(cmd, "--imu-preset: no preset '" + r.imu_preset + "' (presets: " + joined_ids(presets) + ")");
  }
  if (a.count("outage")) {
    for (const std::string& s : a["outage"].as<std::vector<std::string>>()) r.outages.push_back(parse_outage(s));
  }
  check_outages(r.outages, a.count("gnss-fix") > 0, cmd);
  check_writable_folder(r.out, "--out");
  return r;
}

// A log's column map and units from --<log>-columns and --<log>-units (absent: the native ones).
template <typename Format>
Format log_format(const cxxopts::ParseResult& a, const std::string& log, const std::vector<sensors::ColumnKey>& keys,
                  const std::vector<std::string>& quantities) {
  Format f;
  const std::string columns = log + "-columns";
  const std::string units = log + "-units";
  if (a.count(columns)) f.columns = sensors::parse_column_map(a[columns].as<std::string>(), "--" + columns, keys);
  if (a.count(units)) f.units = sensors::parse_log_units(a[units].as<std::string>(), "--" + units, quantities);
  return f;
}

sensors::ImuLogFormat imu_format(const cxxopts::ParseResult& a, const std::string& cmd) {
  sensors::ImuLogFormat f =
      log_format<sensors::ImuLogFormat>(a, "imu", sensors::imu_column_keys(), {"time", "gyro", "accel"});
  if (a.count("imu-frame") && a.count("imu-rotation")) throw UsageError(cmd, "give --imu-frame or --imu-rotation");
  if (a.count("imu-frame")) f.c_b_s = sensors::imu_frame_rotation(a["imu-frame"].as<std::string>(), "--imu-frame");
  if (a.count("imu-rotation")) {
    f.c_b_s = sensors::imu_rotation_matrix(a["imu-rotation"].as<std::string>(), "--imu-rotation");
  }
  return f;
}

sensors::FixLog read_fixes(const std::string& path, const cxxopts::ParseResult& a, const std::optional<GpsTime>& t0,
                           const std::string& cmd) {
  const sensors::FixLogFormat format =
      log_format<sensors::FixLogFormat>(a, "fix", sensors::fix_column_keys(), {"time", "speed"});
  if (!sensors::is_nmea_log(path)) return sensors::read_fix_log(path, format);
  if (a.count("fix-columns") || a.count("fix-units")) {
    throw UsageError(cmd, "--fix-columns and --fix-units are for CSV fix logs; " + path + " is NMEA");
  }
  if (!t0) {
    throw UsageError(cmd, path + " is NMEA (UTC times of day): give --t0, the UTC time at t_s = 0 of the other logs");
  }
  return sensors::read_nmea_fix_log(path, *t0);
}

ReplayInputs read_inputs(const ReplayOptions& r, const cxxopts::ParseResult& a, const std::string& cmd) {
  ReplayInputs in;
  const std::optional<GpsTime> t0 = replay_time_origin(a);
  in.imu = sensors::read_imu_log(r.imu_path, imu_format(a, cmd));
  in.odo = sensors::read_odo_log(
      r.odo_path, log_format<sensors::OdoLogFormat>(a, "odo", sensors::odo_column_keys(), {"time", "speed"}));
  std::optional<sensors::RinexNav> nav_file;
  if (a.count("nav")) {
    nav_file = sensors::read_rinex_nav(a["nav"].as<std::string>());
    print_warnings(sensors::rinex_nav_skipped_lines(*nav_file));
  }
  if (a.count("gnss-fix")) {
    in.gnss_path = a["gnss-fix"].as<std::string>();
    in.fixes = read_fixes(in.gnss_path, a, t0, cmd);
  }
  if (a.count("gnss-obs")) {
    in.gnss_path = a["gnss-obs"].as<std::string>();
    in.obs = read_replay_obs(in.gnss_path, nav_file ? &*nav_file : nullptr, t0, r.systems, cmd);
    check_replay_systems(r.systems, nav_file ? &*nav_file : nullptr, *in.obs, in.gnss_path);
    in.systems = systems_observed(*in.obs);
  }
  apply_gnss_latency(double_in_range(a, "gnss-latency", -1.0, 1.0), in.fixes ? &*in.fixes : nullptr,
                     in.obs ? &*in.obs : nullptr);
  if (a.count("truth")) in.truth = sensors::read_truth_log(a["truth"].as<std::string>());
  print_warnings(in.imu.warnings);
  print_warnings(in.odo.warnings);
  if (in.fixes) print_warnings(in.fixes->warnings);
  if (in.obs) print_warnings(in.obs->warnings);
  return in;
}

// The time span [first, last] of a log [s].
struct Span {
  double first = 0.0;
  double last = 0.0;
  std::string path;
};

// Seconds for a message: 9 significant digits (a log's 139.79999999999998 reads 139.8).
std::string seconds(double t_s) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.9g", t_s);
  return buf.data();
}

std::string span_text(const Span& s) { return seconds(s.first) + " .. " + seconds(s.last) + " s"; }

// The logs' spans, the IMU's first; each must overlap the IMU log (one time base).
std::vector<Span> log_spans(const ReplayOptions& r, const ReplayInputs& in, const cxxopts::ParseResult& a) {
  std::vector<Span> spans = {{in.imu.samples.front().t_s, in.imu.samples.back().t_s, r.imu_path},
                             {in.odo.samples.front().t_s, in.odo.samples.back().t_s, r.odo_path}};
  if (in.obs && !in.obs->epochs.empty()) {
    spans.push_back({in.obs->epochs.front().t_s, in.obs->epochs.back().t_s, in.gnss_path});
  }
  if (in.fixes) spans.push_back({in.fixes->fixes.front().t_s, in.fixes->fixes.back().t_s, in.gnss_path});
  if (in.truth) {
    spans.push_back({in.truth->samples.front().t_s, in.truth->samples.back().t_s, a["truth"].as<std::string>()});
  }
  for (std::size_t i = 1; i < spans.size(); ++i) {
    if (spans[i].last < spans[0].first || spans[i].first > spans[0].last) {
      throw DataError(spans[i].path, "covers t_s = " + span_text(spans[i]) + ", the IMU log (" + spans[0].path + ") " +
                                         span_text(spans[0]) +
                                         ": they do not overlap (all logs share one time base t_s, docs/formats.md)");
    }
  }
  return spans;
}

// Every outage inside the span all logs cover (else it would score nothing, or a part), and
// removing something (a VISIBLE at least every epoch's satellite count keeps them all).
void check_outage_spans(const ReplayOptions& r, const ReplayInputs& in, const cxxopts::ParseResult& a) {
  const std::vector<Span> spans = log_spans(r, in, a);
  Span covered = spans[0];
  std::string names;
  for (const Span& s : spans) {
    covered.first = std::max(covered.first, s.first);
    covered.last = std::min(covered.last, s.last);
    names += (names.empty() ? "" : ", ") + s.path + " " + span_text(s);
  }
  for (const OutageSpec& w : r.outages) {
    const std::string where = "--outage " + w.text;
    const double end = w.start_s + w.duration_s;
    if (w.start_s < covered.first || end > covered.last) {
      const bool outside = end <= covered.first || w.start_s >= covered.last;
      throw ConfigError(where, "the window " + seconds(w.start_s) + " .. " + seconds(end) + " s is " +
                                   (outside ? "outside" : "only partly inside") + " the span every log covers, " +
                                   (covered.first < covered.last ? span_text(covered) : std::string("none")) + " (" +
                                   names + "): an outage must lie inside it to take effect and be scored");
    }
    if (!in.obs) continue;
    std::size_t most = 0;
    for (const GnssEpoch& e : in.obs->epochs) {
      if (e.t_s >= w.start_s && e.t_s < end) most = std::max(most, e.observations.size());
    }
    if (static_cast<std::size_t>(w.visible) >= most) {
      throw ConfigError(where, "keeps " + std::to_string(w.visible) + " satellites, but no epoch of " + in.gnss_path +
                                   " in " + seconds(w.start_s) + " .. " + seconds(end) + " s has more than " +
                                   std::to_string(most) + ": the outage removes nothing");
    }
  }
}

// An outage that begins before the filters start is before their initialisation: nothing of it
// can be scored (the filters start at the first fix outside every outage, at speed).
void check_outages_after_start(const ReplayOptions& r, double start_s, double start_speed_mps) {
  for (const OutageSpec& w : r.outages) {
    if (w.start_s >= start_s) continue;
    throw ConfigError(
        "--outage " + w.text,
        "begins at " + seconds(w.start_s) + " s, before the filters start (at " + seconds(start_s) +
            " s, the first valid fix outside every outage with the vehicle at >= " + format_number(start_speed_mps) +
            " m/s): nothing before their start can be scored; an outage must begin after a fix they start from");
  }
}

// The session's settings: the tuning `sumonav run` derives for a scenario with this preset and
// the default odometer at the log's own rate (its sample interval sets the speed-noise PSD and
// the TC pitch window), the PCI's sample interval from the GNSS log, then the --config file's
// nav section over them, then --method and --rate over it.
sim::NavSessionConfig session_config(const ReplayOptions& r, const ReplayInputs& in, const cxxopts::ParseResult& a,
                                     const std::string& cmd) {
  sim::NavSessionConfig config;
  config.imu_step_s = in.imu.step_s;
  config.max_pdop = sensors::GnssConfig{}.max_pdop;
  const sensors::ImuConfig imu = sensors::imu_preset(r.imu_preset);
  sensors::OdometerConfig odometer;
  if (in.odo.step_s > 0.0) odometer.rate_hz = 1.0 / in.odo.step_s;
  config.filters.lc2d_filter = sim::lc2d_tuning(imu, odometer);
  config.filters.tc3d.filter = sim::tc3d_tuning(imu, odometer);
  const double gnss_step_s = in.obs ? in.obs->step_s : in.fixes->step_s;
  if (gnss_step_s > 0.0) config.filters.lc2d_pci.sample_interval_s = gnss_step_s;
  if (!r.config_path.empty()) {
    scenarios::NavSectionContext context;
    context.imu_rate_hz = in.imu.step_s > 0.0 ? 1.0 / in.imu.step_s : 1000.0;
    for (const OutageSpec& w : r.outages) context.longest_outage_s = std::max(context.longest_outage_s, w.duration_s);
    scenarios::load_nav_file(r.config_path, context, config);
  }
  config.filters.lc2d_filter.lever_arm_b_m = parse_lever_arm(a["lever-arm"].as<std::string>());
  config.filters.tc3d.filter.lever_arm_b_m = config.filters.lc2d_filter.lever_arm_b_m;
  config.schemes = {scheme_of(r.scheme)};
  if (!r.methods.empty()) {
    config.methods = r.methods;
  } else if (!r.config_path.empty()) {
    check_methods(config.methods, r.scheme, r.config_path + ": nav.methods", a.count("truth") > 0, cmd);
  }
  if (r.rate_hz) config.output_rate_hz = *r.rate_hz;
  return config;
}

// The logs fed in time order, as the sensor pipeline feeds a run.
void feed(sim::NavSession& session, const ReplayInputs& in, const ReplayOptions& r, double start_speed_mps) {
  std::size_t odo_next = 0;
  std::size_t gnss_next = 0;
  std::size_t truth_cursor = 0;
  bool start_checked = false;
  const std::size_t gnss_count = in.obs ? in.obs->epochs.size() : in.fixes->fixes.size();
  const auto gnss_time = [&](std::size_t i) { return in.obs ? in.obs->epochs[i].t_s : in.fixes->fixes[i].t_s; };
  const auto give_gnss_until = [&](double t_s) {
    for (; gnss_next < gnss_count && gnss_time(gnss_next) <= t_s + 1e-6; ++gnss_next) {
      if (in.obs) {
        session.on_gnss(in.obs->epochs[gnss_next]);
      } else {
        GnssEpoch e;
        e.t_s = in.fixes->fixes[gnss_next].t_s;
        e.fix = in.fixes->fixes[gnss_next].fix;
        session.on_gnss(e, false);
      }
    }
  };
  for (const ImuSample& m : in.imu.samples) {
    while (odo_next < in.odo.samples.size() && in.odo.samples[odo_next].t_s <= m.t_s + 1e-9) {
      session.on_odometer(in.odo.samples[odo_next++]);
    }
    give_gnss_until(m.t_s);
    const std::optional<TruthSample> t = in.truth ? truth_at(*in.truth, m.t_s, truth_cursor) : std::nullopt;
    session.on_imu(m, t ? &*t : nullptr);
    if (!start_checked && session.started()) {
      check_outages_after_start(r, session.start_s(), start_speed_mps);
      start_checked = true;
    }
  }
  // The epochs after the last IMU sample: the session counts them as not used.
  give_gnss_until(std::numeric_limits<double>::infinity());
  if (!session.started()) {
    throw DataError(in.gnss_path, "no valid fix with the vehicle moving (>= " + format_number(start_speed_mps) +
                                      " m/s) outside the outages: nothing to start from");
  }
}

// The per-outage table on the console.
void print_outages(const std::vector<results::OutageResult>& scored, const std::vector<std::string>& methods) {
  std::printf("%-3s %8s %6s %4s", "id", "start_s", "dur_s", "vis");
  for (const std::string& m : methods) std::printf("  %-7s rms/max/end [m]     ", m.c_str());
  std::printf("\n");
  for (const results::OutageResult& x : scored) {
    std::printf("%-3d %8.1f %6.1f %4d", x.id, x.start_s, x.duration_s, x.visible_sats);
    for (const results::MethodOutageMetrics& sc : x.methods) {
      std::printf("  %7.2f / %7.2f / %7.2f", sc.rms_2d_m, sc.max_2d_m, sc.end_2d_m);
    }
    std::printf("\n");
  }
}

// RMS error while GNSS is available, per method: (sum of squares, samples).
using AidedErrors = std::map<std::string, std::pair<double, long long>, std::less<>>;

// Each outage entry's method without statistics says why, beside its nulls.
void add_unscored_reasons(nlohmann::json& outages, const sim::NavSession& session,
                          const std::vector<std::string>& methods) {
  for (nlohmann::json& o : outages) {
    const std::string why = session.unscored_reason(o["id"].get<std::size_t>() - 1);
    if (why.empty()) continue;
    for (const std::string& m : methods) {
      if (o.contains(m) && o[m]["rms_2d_m"].is_null()) o[m]["reason"] = why;
    }
  }
}

// What the session found that the numbers do not say, each kind once (repeats counted), and
// what replay itself knows.
void print_notices(const sim::NavSession& session, const ReplayOptions& r, const std::vector<std::string>& methods) {
  for (const std::string& line : sim::notice_lines(session.notices())) std::cerr << "warning: " << line << "\n";
  const bool tc_oracle = r.scheme == "tc3d" && std::any_of(methods.begin(), methods.end(), [](const std::string& m) {
                           const nav::MethodRow* row = nav::MethodRegistry::find(nav::Scheme::tc3d, m);
                           return row != nullptr && row->oracle;
                         });
  if (tc_oracle) {
    std::cerr << "warning: the tc3d oracle corrects pseudoranges by their labelled true errors (true_error_m), "
                 "which replay does not read from an observation log: here it equals kf\n";
  }
}

// summary.json (with --truth: the run layout of results::summarize, one vehicle; always the
// filters' `tuning`) and, with --truth, outages.csv in the run's layout.
nlohmann::json replay_summary(const ReplayOptions& r, const ReplayInputs& in, const sim::NavSession& session,
                              const std::vector<std::string>& methods, const AidedErrors& aided,
                              const sim::NavSessionConfig& config, const StagedDirectory& dir) {
  const nav::MethodSettings& tuning = config.filters;
  results::RunResults run;
  run.scenario = "replay";
  run.scenario_file = r.imu_path;
  run.schemes = {r.scheme};
  run.methods = methods;
  results::VehicleResult v;
  v.vehicle = std::filesystem::path(r.imu_path).stem().string();
  v.start_s = in.imu.samples.front().t_s;
  v.end_s = in.imu.samples.back().t_s;
  v.nav_start_s = session.start_s();
  v.gnss_epochs = session.gnss_epochs();
  v.fixes = session.fixes();
  v.gnss_epochs_in_imu_gaps = session.epochs_skipped_in_imu_gaps();
  run.vehicles.push_back(v);
  nlohmann::json summary = {
      {"scheme", r.scheme}, {"methods", methods}, {"start_s", session.start_s()}, {"imu", r.imu_path}};
  if (in.truth) {
    run.outages = session.outage_results();
    for (results::OutageResult& x : run.outages) x.vehicle = v.vehicle;
    run.pci_settings = sim::pci_settings_text(config);
    print_outages(run.outages, methods);
    summary = results::summarize(run);
    add_unscored_reasons(summary["schemes"][r.scheme]["outages"], session, methods);
    summary["imu"] = r.imu_path;
    summary["start_s"] = session.start_s();
    for (const std::string& m : methods) {
      const auto it = aided.find(m);
      summary["gnss_available_rms_2d_m"][m] =
          it != aided.end() && it->second.second > 0
              ? nlohmann::json(std::sqrt(it->second.first / static_cast<double>(it->second.second)))
              : nlohmann::json(nullptr);
    }
    write_file_atomically(dir.file("outages.csv"), results::outages_csv(run));
  }
  // Only with more than one system, so that a GPS-only replay's summary stays as it was.
  if (in.obs && in.systems.size() > 1) {
    nlohmann::json systems = nlohmann::json::array();
    for (const GnssSystem s : in.systems) systems.push_back(system_name(s));
    summary["gnss_systems"] = systems;
  }
  summary["gnss_epochs_skipped_in_imu_gaps"] = session.epochs_skipped_in_imu_gaps();
  summary["gnss_epochs_before_imu"] = session.epochs_before_imu();
  summary["gnss_epochs_after_imu"] = session.epochs_after_imu();
  summary["tuning"] = {{"imu_preset", r.imu_preset},
                       {"config", r.config_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.config_path)},
                       {"output_rate_hz", config.output_rate_hz},
                       {"odometer_rate_hz", 1.0 / tuning.lc2d_filter.odo_period_s},
                       {"tc3d_pitch_window", tuning.tc3d.filter.pitch_window}};
  return summary;
}

}  // namespace

int run_replay(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav replay",
                     "Run the navigation filters on drive logs (the formats `sumonav sensors` writes, "
                     "docs/formats.md), with GNSS outages introduced in post-processing; with --truth, "
                     "score every outage.");
  add_replay_options(o);
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav replay";
  const ReplayOptions r = replay_options(a, cmd);
  const ReplayInputs in = read_inputs(r, a, cmd);
  check_outage_spans(r, in, a);

  const sim::NavSessionConfig config = session_config(r, in, a, cmd);
  std::vector<sensors::Outage> nav_outages;
  for (const OutageSpec& w : r.outages) nav_outages.push_back({w.start_s, w.duration_s, {w.visible}});
  sim::NavSession session(config, nav_outages, r.imu_path);
  const std::vector<std::string> methods = sim::method_ids(
      config, r.methods.empty() && !r.config_path.empty() ? r.config_path + ": nav.methods" : "--method");

  StagedDirectory dir(r.out, "--out");
  results::NavCsvWriter files(dir.staging_path(), "");
  // Error while GNSS is available, per method (outside every outage).
  AidedErrors aided;
  session.set_row_sink([&](const sim::NavRow& row) {
    if (!std::isnan(row.err_2d_m) && row.outage == 0) {
      auto& [sum2, n] = aided[std::string(row.method)];
      sum2 += row.err_2d_m * row.err_2d_m;
      ++n;
    }
    files.write(row);
  });
  feed(session, in, r, config.start_speed_mps);
  files.close();

  const nlohmann::json summary = replay_summary(r, in, session, methods, aided, config, dir);
  print_notices(session, r, methods);
  write_file_atomically(dir.file("summary.json"), summary.dump(2) + "\n");
  dir.commit();
  std::cout << "navigation solutions (" << r.scheme << ", " << joined_ids(methods) << ") in " << dir.final_path()
            << "\n";
  return 0;
}

}  // namespace sumonav::cli
