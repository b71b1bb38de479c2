// sumonav sensors: the IMU, odometer and GNSS receiver of every equipped vehicle of a
// scenario, as CSV files with their true errors, RINEX 3.04 observation and navigation files
// and NMEA 0183 (docs/formats.md "Sensor files").

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <utility>

#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sensors/nmea_writer.hpp"
#include "sumonav/sensors/rinex_nav_writer.hpp"
#include "sumonav/sensors/rinex_obs_writer.hpp"
#include "sumonav/sensors/sensor_csv.hpp"
#include "sumonav/sim/vehicle_sensors.hpp"
#include "source_options.hpp"
#include "sumonav/study/scenario_world.hpp"
#include "sumonav/study/traffic_input.hpp"
#include "truth_csv.hpp"

namespace sumonav::cli {
namespace {

std::ofstream open_output(const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot create '" + path + "'");
  return out;
}

void close_output(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw Error("cannot write '" + path + "' (disk full?)");
}

bool receives(const sensors::GnssConfig& receiver, GnssSystem system) {
  return std::find(receiver.systems.begin(), receiver.systems.end(), system) != receiver.systems.end();
}

// The records of `all` whose reference time lies within `margin_s` of the scenario's span,
// sorted by time then satellite.
template <class Record, class Slot>
std::vector<Record> records_for_span(const std::vector<Record>& all, const GpsTime& start, double duration_s,
                                     double margin_s, Slot slot) {
  std::vector<Record> out;
  for (const Record& e : all) {
    const double from_start = e.toe.minus(start);
    if (from_start > -margin_s && from_start < duration_s + margin_s) out.push_back(e);
  }
  std::stable_sort(out.begin(), out.end(), [&slot](const Record& a, const Record& b) {
    return a.toe.minus(b.toe) < 0.0 || (a.toe.minus(b.toe) == 0.0 && slot(a) < slot(b));
  });
  return out;
}

// The ephemerides a receiver of `receiver`'s systems can use during the scenario: the
// Keplerian ones with toe within 4 h of its span, GLONASS within 30 min (the readers' limits).
sensors::RinexNav nav_for_span(const sensors::GnssConstellation& c, const sensors::GnssConfig& receiver,
                               const GpsTime& start, double duration_s) {
  sensors::RinexNav nav;
  nav.version_major = 3;
  nav.has_klobuchar = true;
  nav.ion_alpha = c.ion_alpha;
  nav.ion_beta = c.ion_beta;
  const double kepler_s = 4.0 * 3600.0;
  const auto prn = [](const sensors::KeplerEphemeris& e) { return e.prn; };
  if (receives(receiver, GnssSystem::gps)) nav.gps = records_for_span(c.gps, start, duration_s, kepler_s, prn);
  if (receives(receiver, GnssSystem::galileo))
    nav.galileo = records_for_span(c.galileo, start, duration_s, kepler_s, prn);
  if (receives(receiver, GnssSystem::beidou)) nav.beidou = records_for_span(c.beidou, start, duration_s, kepler_s, prn);
  if (receives(receiver, GnssSystem::qzss)) nav.qzss = records_for_span(c.qzss, start, duration_s, kepler_s, prn);
  if (receives(receiver, GnssSystem::glonass)) {
    nav.glonass = records_for_span(c.glonass, start, duration_s, 1800.0,
                                   [](const sensors::GlonassEphemeris& e) { return e.slot; });
  }
  return nav;
}

sensors::NmeaEpoch nmea_epoch(const GnssEpoch& e, const GpsTime& t) {
  sensors::NmeaEpoch n;
  n.t_gps = t;
  n.fix_valid = e.fix.valid;
  n.position = e.fix.position;
  n.v_enu = e.fix.v_enu;
  n.pdop = e.fix.pdop;
  n.hdop = e.fix.hdop;
  n.vdop = e.fix.vdop;
  for (const GnssSatObservation& o : e.observations) {
    n.satellites.push_back({o.system, o.prn, o.elevation_rad, o.azimuth_rad, o.cn0_dbhz, e.fix.valid});
  }
  for (const GnssSatMissing& m : e.missing) {
    if (m.reason != NotReceivedReason::below_mask)
      n.satellites.push_back({m.system, m.prn, m.elevation_rad, m.azimuth_rad, 0.0, false});
  }
  std::sort(n.satellites.begin(), n.satellites.end(),
            [](const sensors::NmeaSatellite& a, const sensors::NmeaSatellite& b) {
              return std::pair(a.system, a.prn) < std::pair(b.system, b.prn);
            });
  return n;
}

// What one vehicle's files say, for the console and the manifest.
struct VehicleStats {
  long long imu_samples = 0;
  long long odo_samples = 0;
  long long epochs = 0;
  long long fixes = 0;
  long long los = 0;
  long long nlos = 0;
  long long blocked = 0;
  long long outage = 0;
  double sum_err2_h_m2 = 0.0;
  double max_err_h_m = 0.0;
};

template <class Config>
nlohmann::json resolved_fields(const std::vector<sensors::ConfigField<Config>>& fields, const Config& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : fields) j[f.key] = sensors::get_user_value(f, c);
  return j;
}

// RINEX's "PGM / RUN BY / DATE" date. The scenario's start rather than the wall clock, so that
// the same scenario and seed give byte-identical files.
std::string rinex_date(const UtcTime& t) {
  char text[32];
  std::snprintf(text, sizeof text, "%04d%02d%02d %02d%02d%02d UTC", t.year, t.month, t.day, t.hour, t.minute,
                static_cast<int>(t.second));
  return text;
}

// Six significant digits: the defaults come back from SI with round-off (1000.0000000000001).
std::string shown(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

template <class Config>
void print_table(const std::string& section, const std::vector<sensors::ConfigField<Config>>& fields,
                 const std::vector<std::pair<std::string, Config>>& defaults) {
  std::cout << section << ":\n";
  for (const auto& f : fields) {
    std::cout << "  " << f.key << " [" << f.unit << "] " << shown(f.min_user) << ".." << shown(f.max_user)
              << (f.integer ? " (whole number)" : "") << ": " << f.doc << "; default";
    for (const auto& [name, config] : defaults) {
      std::cout << (name.empty() ? " " : " " + name + " ") << shown(sensors::get_user_value(f, config));
    }
    std::cout << "\n";
  }
}

void print_fields() {
  std::vector<std::pair<std::string, sensors::ImuConfig>> presets;
  for (const std::string& name : sensors::imu_preset_names()) presets.emplace_back(name, sensors::imu_preset(name));
  print_table("sensors.imu (after 'preset: NAME'; defaults per preset)", sensors::imu_fields(), presets);
  print_table("sensors.odometer", sensors::odometer_fields(), {{"", sensors::OdometerConfig{}}});
  print_table("gnss (besides constellation, canyon and errors)", sensors::gnss_fields(), {{"", sensors::GnssConfig{}}});
}

// The scenario's explicit outages applied inside the receiver. Several visible counts and
// auto-placed outages are study variants scored by `sumonav run`, not sensor-level windows.
std::vector<sensors::Outage> receiver_windows(const scenarios::Scenario& s) {
  if (!s.auto_outages.empty()) {
    throw ConfigError(s.source,
                      "auto-placed outages ('auto:' in outages) need 'sumonav run'; "
                      "'sumonav sensors' applies only explicit windows and zones");
  }
  std::vector<sensors::Outage> out;
  for (const sensors::Outage& o : s.outages) {
    if (o.visible.size() != 1) {
      throw ConfigError(s.source, "the outage at " + shown(o.start_s) + " s lists " + std::to_string(o.visible.size()) +
                                      " visible counts; several counts need 'sumonav run' ('sumonav sensors' "
                                      "applies one count per window)");
    }
    sensors::Outage w = o;
    w.acts = sensors::OutageActs::receiver;
    out.push_back(w);
  }
  return out;
}

// What the command line asks for.
struct SensorsOptions {
  std::string input;
  std::string out;
  std::vector<std::string> vehicles;
  study::SourceChoice source;
  bool with_truth = false;
};

void add_sensors_options(cxxopts::Options& o) {
  // clang-format off
  o.add_options()
    ("input", "scenario (.yaml)", cxxopts::value<std::string>())
    ("out", "output folder (must not exist, or be empty)", cxxopts::value<std::string>())
    ("vehicles", "equip these vehicles (comma-separated ids) instead of the scenario's", cxxopts::value<std::string>())
    ("with-truth", "also write each vehicle's truth at the IMU rate, truth_<id>.csv (for sumonav replay --truth)")
    ("fields", "list every field a scenario's sensors.imu, sensors.odometer and gnss sections may set, "
     "with unit, range and default, and exit")
    ("h,help", "show this help");
  // clang-format on
  add_source_options(o);
  o.parse_positional({"input"});
  o.positional_help("SCENARIO");
}

SensorsOptions sensors_options(const cxxopts::ParseResult& a, const std::string& cmd) {
  SensorsOptions r;
  r.input = required_argument(a, "input", "SCENARIO", cmd);
  r.out = required(a, "out", cmd);
  if (a.count("vehicles")) r.vehicles = parse_name_list(a["vehicles"].as<std::string>(), "vehicles", cmd);
  r.source = source_choice(a, cmd);
  r.with_truth = a.count("with-truth") > 0;
  check_writable_folder(r.out, "--out");
  return r;
}

// What every vehicle's sensors and files share.
struct VehicleContext {
  const scenarios::Scenario& s;
  const sim::TruthConfig& truth_config;
  const sim::SensorSuite& suite;
  const StagedDirectory& dir;
  int leap_s;
  bool with_truth;
  std::map<int, int> glonass_channels;  // slot -> FDMA channel of the constellation's records
};

// One vehicle's six files, open while its sensors are synthesized.
struct VehicleFiles {
  VehicleFiles(const StagedDirectory& dir, const std::string& stem)
      : names{"imu_" + stem + ".csv",      "odo_" + stem + ".csv",  "gnss_obs_" + stem + ".csv",
              "gnss_fix_" + stem + ".csv", "gnss_" + stem + ".obs", "gnss_" + stem + ".nmea"},
        imu_file(open_output(dir.file(names[0]))),
        odo_file(open_output(dir.file(names[1]))),
        obs_file(open_output(dir.file(names[2]))),
        fix_file(open_output(dir.file(names[3]))),
        rinex_file(open_output(dir.file(names[4]))),
        nmea_file(open_output(dir.file(names[5]))),
        imu_csv(imu_file),
        odo_csv(odo_file),
        obs_csv(obs_file),
        fix_csv(fix_file) {}

  // Flushed and checked here, since a full disk shows only then; the messages name the files
  // as the manifest lists them.
  void close() {
    close_output(imu_file, names[0]);
    close_output(odo_file, names[1]);
    close_output(obs_file, names[2]);
    close_output(fix_file, names[3]);
    close_output(rinex_file, names[4]);
    close_output(nmea_file, names[5]);
  }

  std::vector<std::string> names;
  std::ofstream imu_file;
  std::ofstream odo_file;
  std::ofstream obs_file;
  std::ofstream fix_file;
  std::ofstream rinex_file;
  std::ofstream nmea_file;
  sensors::ImuCsvWriter imu_csv;
  sensors::OdoCsvWriter odo_csv;
  sensors::GnssObsCsvWriter obs_csv;
  sensors::GnssFixCsvWriter fix_csv;
  // Created on the first epoch: the RINEX header carries the vehicle's first position.
  std::unique_ptr<sensors::RinexObsWriter> rinex;
};

// gnss.nav, shared by every vehicle's receiver.
void write_nav_file(const StagedDirectory& dir, const scenarios::Scenario& s, int leap_s) {
  std::ofstream nav = open_output(dir.file("gnss.nav"));
  sensors::RinexNavWriteOptions options;
  options.leap_seconds = leap_s;
  options.date = rinex_date(s.start_utc);
  sensors::write_rinex3_nav(nav, nav_for_span(s.gnss.constellation, s.gnss.receiver, s.start_gps, s.duration_s),
                            options);
  close_output(nav, dir.file("gnss.nav"));
}

// Every GLONASS slot of the constellation with its channel, when the receiver tracks GLONASS:
// the header comes before the satellites of the drive are known.
std::map<int, int> glonass_channels(const scenarios::Scenario& s) {
  std::map<int, int> out;
  if (receives(s.gnss.receiver, GnssSystem::glonass)) {
    for (const sensors::GlonassEphemeris& e : s.gnss.constellation.glonass) out[e.slot] = e.frequency_channel;
  }
  return out;
}

sensors::RinexObsHeader rinex_header(const VehicleContext& ctx, const std::string& id, const TruthSample& first,
                                     const GpsTime& first_gps) {
  sensors::RinexObsHeader h;
  h.marker_name = id.substr(0, 60);
  h.approx_position_ecef_m = geodetic_to_ecef(first.position);
  h.interval_s = 1.0 / ctx.s.gnss.receiver.rate_hz;
  h.time_of_first_obs = first_gps;
  h.leap_seconds = ctx.leap_s;
  h.date = rinex_date(ctx.s.start_utc);
  h.systems = ctx.s.gnss.receiver.systems;
  h.glonass_channels = ctx.glonass_channels;
  return h;
}

// One epoch into the observation and fix CSVs, the RINEX observation file and the NMEA log.
void write_gnss_epoch(const VehicleContext& ctx, const std::string& id, VehicleFiles& f, const TruthSample& t,
                      const GnssEpoch& e, const GpsTime& t_gps) {
  f.obs_csv.write(e, t_gps);
  f.fix_csv.write(e, t_gps, t);
  if (!f.rinex) f.rinex = std::make_unique<sensors::RinexObsWriter>(f.rinex_file, rinex_header(ctx, id, t, t_gps));
  std::vector<sensors::RinexObservation> ro;
  for (const GnssSatObservation& ob : e.observations) {
    // A GLONASS slot's channel as the header lists it, from the constellation's records.
    const auto listed = ctx.glonass_channels.find(ob.prn);
    const int k = ob.system == GnssSystem::glonass && listed != ctx.glonass_channels.end() ? listed->second : 0;
    ro.push_back({ob.system, ob.prn, ob.pseudorange_m, sensors::rinex_doppler_hz(ob.system, k, ob.pseudorange_rate_mps),
                  ob.cn0_dbhz, k});
  }
  f.rinex->write_epoch(t_gps, ro);
  const sensors::NmeaEpoch n = nmea_epoch(e, t_gps);
  f.nmea_file << sensors::format_gga(n) << sensors::format_rmc(n);
  for (const std::string& line : sensors::format_gsa(n)) f.nmea_file << line;
  for (const std::string& line : sensors::format_gsv(n)) f.nmea_file << line;
}

void count_gnss_epoch(VehicleStats& st, const TruthSample& t, const GnssEpoch& e) {
  ++st.epochs;
  for (const GnssSatObservation& ob : e.observations) (ob.path == SignalPath::los ? st.los : st.nlos) += 1;
  for (const GnssSatMissing& m : e.missing) {
    if (m.reason == NotReceivedReason::blocked) ++st.blocked;
    if (m.reason == NotReceivedReason::outage || m.reason == NotReceivedReason::no_signal) ++st.outage;
  }
  if (e.fix.valid) {
    ++st.fixes;
    const Eigen::Matrix3d c = rot_ecef_to_enu(t.position.lat_rad, t.position.lon_rad);
    const Eigen::Vector3d d = c * (geodetic_to_ecef(e.fix.position) - geodetic_to_ecef(t.position));
    const double h_m = std::hypot(d.x(), d.y());
    st.sum_err2_h_m2 += h_m * h_m;
    st.max_err_h_m = std::max(st.max_err_h_m, h_m);
  }
}

// Every sample into the vehicle's files, and counted in `st`.
sim::SensorSinks vehicle_sinks(const VehicleContext& ctx, const std::string& id, VehicleFiles& f, VehicleStats& st) {
  sim::SensorSinks sinks;
  sinks.imu = [&f, &st](const TruthSample&, const ImuSample& m, const sensors::ImuTrueError& e) {
    f.imu_csv.write(m, e);
    ++st.imu_samples;
  };
  sinks.odometer = [&f, &st](const OdoSample& m, const sensors::OdoTrueError& e) {
    f.odo_csv.write(m, e);
    ++st.odo_samples;
  };
  sinks.gnss = [&ctx, &id, &f, &st](const TruthSample& t, const GnssEpoch& e) {
    const GpsTime t_gps = ctx.s.start_gps.plus(e.t_s);
    write_gnss_epoch(ctx, id, f, t, e, t_gps);
    count_gnss_epoch(st, t, e);
  };
  return sinks;
}

double fix_error_rms_m(const VehicleStats& st) {
  return st.fixes > 0 ? std::sqrt(st.sum_err2_h_m2 / static_cast<double>(st.fixes)) : 0.0;
}

void print_vehicle(const std::string& id, const sim::TruthTrajectory& truth, const VehicleStats& st) {
  const double received = static_cast<double>(st.los + st.nlos);
  char line[400];
  std::snprintf(line, sizeof line,
                "  %-24s %8.1f-%8.1f s  %lld IMU, %lld odometer, %lld GNSS epochs; fix %5.1f %%, %.1f sats/epoch "
                "(%.1f %% NLOS), fix error rms %.2f m, max %.2f m\n",
                id.c_str(), truth.start_s(), truth.end_s(), st.imu_samples, st.odo_samples, st.epochs,
                st.epochs > 0 ? 100.0 * static_cast<double>(st.fixes) / static_cast<double>(st.epochs) : 0.0,
                st.epochs > 0 ? received / static_cast<double>(st.epochs) : 0.0,
                received > 0 ? 100.0 * static_cast<double>(st.nlos) / received : 0.0, fix_error_rms_m(st),
                st.max_err_h_m);
  std::cout << line;
}

nlohmann::json vehicle_entry(const std::string& id, const sim::TruthTrajectory& truth,
                             const std::vector<std::string>& files, const VehicleStats& st) {
  return {{"vehicle", id},
          {"start_s", truth.start_s()},
          {"end_s", truth.end_s()},
          {"files", files},
          {"imu_samples", st.imu_samples},
          {"odometer_samples", st.odo_samples},
          {"gnss_epochs", st.epochs},
          {"fixes", st.fixes},
          {"los", st.los},
          {"nlos", st.nlos},
          {"blocked", st.blocked},
          {"outage", st.outage},
          {"fix_error_rms_2d_m", fix_error_rms_m(st)},
          {"fix_error_max_2d_m", st.max_err_h_m}};
}

// One vehicle's files, its console line, and its entry of the manifest.
nlohmann::json write_vehicle(const VehicleContext& ctx, const sim::VehicleTrack& track, std::set<std::string>& used) {
  const sim::TruthTrajectory truth(track, ctx.truth_config);
  const std::string id = track.vehicle_id;
  const std::string stem = unique_file_name(used, "", id, "");
  VehicleFiles f(ctx.dir, stem);
  VehicleStats st;
  sim::synthesize_sensors(truth, track, ctx.suite, vehicle_sinks(ctx, id, f, st));
  std::vector<std::string> files = f.names;
  if (ctx.with_truth) {
    files.push_back("truth_" + stem + ".csv");
    write_truth(truth, ctx.s.sensors.imu.rate_hz, ctx.dir.file(files.back()));
  }
  f.close();
  print_vehicle(id, truth, st);
  return vehicle_entry(id, truth, files, st);
}

void print_sensor_rates(const scenarios::Scenario& s) {
  std::cout << "sensors of " << s.name << ": IMU " << s.sensors.imu_preset << " at " << s.sensors.imu.rate_hz
            << " Hz, odometer at " << s.sensors.odometer.rate_hz << " Hz, GNSS at " << s.gnss.receiver.rate_hz
            << " Hz from " << s.gnss.constellation.source << "\n";
}

// sensors.json.
nlohmann::json sensors_manifest(const scenarios::Scenario& s, const nlohmann::json& building_report,
                                const nlohmann::json& vehicle_list) {
  return {
      {"scenario", s.name},
      {"source", s.source},
      {"seed", s.seed},
      {"start_gps", {{"week", s.start_gps.week}, {"tow_s", s.start_gps.tow_s}}},
      {"duration_s", s.duration_s},
      {"constellation", s.gnss.constellation.source},
      {"buildings", building_report},
      {"imu", {{"preset", s.sensors.imu_preset}, {"fields", resolved_fields(sensors::imu_fields(), s.sensors.imu)}}},
      {"odometer", resolved_fields(sensors::odometer_fields(), s.sensors.odometer)},
      {"gnss", resolved_fields(sensors::gnss_fields(), s.gnss.receiver)},
      {"vehicles", vehicle_list}};
}

}  // namespace

int run_sensors(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav sensors",
                     "Synthesize the sensors of every equipped vehicle of a scenario: imu_<id>.csv, odo_<id>.csv, "
                     "gnss_obs_<id>.csv, gnss_fix_<id>.csv (each with its true errors), gnss_<id>.obs (RINEX "
                     "3.04), gnss.nav, gnss_<id>.nmea and sensors.json.");
  add_sensors_options(o);
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  if (a.count("fields")) {
    print_fields();
    return 0;
  }
  const std::string cmd = "sumonav sensors";
  const SensorsOptions r = sensors_options(a, cmd);

  const scenarios::Scenario s = scenarios::load_scenario(r.input);
  print_warnings(s.gnss.constellation.skipped);
  const std::vector<sensors::Outage> windows = receiver_windows(s);
  const study::TrafficInput in = study::traffic_input(s, r.vehicles);
  const study::ScenarioWorld env(s, windows);
  if (!env.building_summary().empty()) std::cout << env.building_summary() << "\n";
  const sim::SensorSuite suite = env.suite(s);

  StagedDirectory dir(r.out, "--out");
  const int leap_s = gps_minus_utc_s(s.start_utc);
  write_nav_file(dir, s, leap_s);
  print_sensor_rates(s);
  const VehicleContext ctx{s, in.truth, suite, dir, leap_s, r.with_truth, glonass_channels(s)};
  std::set<std::string> used;
  nlohmann::json vehicle_list = nlohmann::json::array();
  study::run_traffic(in, r.source, r.input,
                     [&](sim::VehicleTrack&& track) { vehicle_list.push_back(write_vehicle(ctx, track, used)); });
  write_file_atomically(dir.file("sensors.json"),
                        sensors_manifest(s, env.building_report(), vehicle_list).dump(2) + "\n");
  dir.commit();
  std::cout << vehicle_list.size() << " vehicles' sensors in " << dir.final_path() << "\n";
  return 0;
}

}  // namespace sumonav::cli
