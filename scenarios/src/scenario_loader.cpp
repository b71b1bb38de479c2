#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sim/filter_tuning.hpp"
#include "building_section.hpp"
#include "sensor_sections.hpp"
#include "study_sections.hpp"
#include "yaml_document.hpp"
#include "yaml_reader.hpp"

namespace sumonav::scenarios {
namespace {

using detail::YamlReader;

void load_traffic(const YamlReader& rd, const YAML::Node& t, Scenario& s) {
  rd.expect_keys(t, "traffic",
                 {"sumocfg", "net", "routes", "additional", "step_s", "lanechange_duration_s", "sumo_seed",
                  "extraction", "equipped", "origin", "sumo_args"});
  sim::SumoConfig& c = s.traffic;
  // The scenario's seed is SUMO's unless the .sumocfg or sumo_seed says otherwise.
  c.seed = s.seed % 2147483648ULL;  // SUMO takes a 31-bit seed
  if (t["sumocfg"]) {
    c.sumocfg = rd.existing_path(t["sumocfg"], "sumocfg");
    try {
      sim::adopt_sumocfg_settings(c);
    } catch (const DataError& e) {
      rd.fail(t["sumocfg"], e.what());
    }
  }
  if (t["net"]) c.net_file = rd.existing_path(t["net"], "net");
  if (c.sumocfg.empty() && c.net_file.empty()) rd.fail(t, "traffic needs 'sumocfg' or 'net'");
  if (!c.sumocfg.empty() && !c.net_file.empty()) rd.fail(t["net"], "give 'sumocfg' or 'net', not both");
  const auto paths = [&](const char* key, std::vector<std::string>& out) {
    if (!t[key]) return;
    const YAML::Node n = t[key];
    if (n.IsScalar()) {
      out.push_back(rd.existing_path(n, key));
    } else if (n.IsSequence()) {
      for (const auto& item : n) out.push_back(rd.existing_path(item, key));
    } else {
      rd.fail(n, std::string("'") + key + "' must be a file or a list of files");
    }
  };
  paths("routes", c.route_files);
  paths("additional", c.additional_files);
  if (t["step_s"]) c.step_s = rd.number(t["step_s"], "step_s", 0.001, 1.0);
  if (t["lanechange_duration_s"]) {
    c.lanechange_duration_s = rd.number(t["lanechange_duration_s"], "lanechange_duration_s", 0.0, 30.0);
  }
  if (t["sumo_seed"]) c.seed = static_cast<std::uint64_t>(rd.integer(t["sumo_seed"], "sumo_seed", 0, 2147483647));
  if (t["extraction"]) {
    const std::string e = rd.text(t["extraction"], "extraction");
    if (e == "getters") {
      c.extraction = sim::StateExtraction::getters;
    } else if (e == "subscriptions") {
      c.extraction = sim::StateExtraction::subscriptions;
    } else {
      rd.fail(t["extraction"], "'extraction' must be getters or subscriptions, got '" + e + "'");
    }
  }
  if (t["sumo_args"]) c.extra_args = rd.text_list(t["sumo_args"], "sumo_args");
  if (t["origin"]) {
    const YAML::Node o = t["origin"];
    rd.expect_keys(o, "traffic.origin", {"lat_deg", "lon_deg", "h_m"});
    if (!o["lat_deg"] || !o["lon_deg"]) rd.fail(o, "origin needs lat_deg and lon_deg");
    Geodetic g;
    g.lat_rad = units::deg_to_rad(rd.number(o["lat_deg"], "lat_deg", -90.0, 90.0));
    g.lon_rad = units::deg_to_rad(rd.number(o["lon_deg"], "lon_deg", -180.0, 180.0));
    if (o["h_m"]) g.h_m = rd.number(o["h_m"], "h_m", -500.0, 9000.0);
    c.origin = g;
  }
  if (t["equipped"]) {
    const YAML::Node e = t["equipped"];
    rd.expect_keys(e, "traffic.equipped", {"vehicles", "random"});
    if (e["vehicles"]) s.equipped.vehicles = rd.text_list(e["vehicles"], "vehicles");
    if (e["random"]) s.equipped.random = static_cast<int>(rd.integer(e["random"], "random", 0, 100000));
  }
  if (s.equipped.vehicles.empty() && s.equipped.random == 0) {
    rd.fail(t, "no vehicle is equipped: give traffic.equipped.vehicles and/or traffic.equipped.random");
  }
}

void load_truth(const YamlReader& rd, const YAML::Node& t, Scenario& s) {
  rd.expect_keys(t, "truth",
                 {"rate_hz", "speed_knot_s", "path_knot_m", "path_smoothing", "smoothing_speed_mps", "height_offset_m",
                  "streaming", "lookahead_m"});
  sim::TruthConfig& c = s.truth;
  if (t["streaming"]) s.truth_streaming = rd.boolean(t["streaming"], "streaming");
  if (t["lookahead_m"]) s.truth_lookahead_m = rd.number(t["lookahead_m"], "lookahead_m", 0.0, 1000.0);
  if (t["rate_hz"]) c.rate_hz = rd.number(t["rate_hz"], "rate_hz", 1.0, 1000.0);
  if (t["speed_knot_s"]) c.speed_knot_s = rd.number(t["speed_knot_s"], "speed_knot_s", 0.05, 5.0);
  if (t["path_knot_m"]) c.path_knot_m = rd.number(t["path_knot_m"], "path_knot_m", 0.1, 50.0);
  if (t["path_smoothing"]) c.path_smoothing = rd.number(t["path_smoothing"], "path_smoothing", 1e-6, 1e6);
  if (t["smoothing_speed_mps"]) {
    c.smoothing_speed_mps = rd.number(t["smoothing_speed_mps"], "smoothing_speed_mps", 0.1, 100.0);
  }
  if (t["height_offset_m"]) c.height_offset_m = rd.number(t["height_offset_m"], "height_offset_m", -500.0, 9000.0);
}

// What a streaming drive cannot do: it is run before its end is known, and the nav files'
// names are taken at that end.
void check_streaming(const YamlReader& rd, const YAML::Node& doc, const Scenario& s) {
  const YAML::Node& cdoc = doc;
  const YAML::Node streaming = cdoc["truth"]["streaming"];
  if (!s.auto_outages.empty()) {
    rd.fail(cdoc["outages"],
            "auto-placed outages are chosen over each whole drive, which truth.streaming does "
            "not know before the drive ends: give the outages as scenario times (start_s, "
            "duration_s), or leave truth.streaming off");
  }
  if (s.outputs.nav_csv) {
    rd.fail(streaming, "outputs.nav_csv is not written by streaming drives (truth.streaming): leave one of them off");
  }
  if (!s.study.ablation.empty()) {
    rd.fail(streaming, "study.ablation runs whole-track drives: leave truth.streaming off");
  }
  // A streaming drive observes each GNSS epoch at a truth sample, i.e. at an IMU instant of a
  // drive that departs on SUMO's step grid.
  const double imu_hz = s.sensors.imu.rate_hz;
  const auto on_imu_grid = [imu_hz](double interval_s) {
    const double n = interval_s * imu_hz;
    return std::abs(n - std::round(n)) <= 1e-6 * std::max(1.0, std::abs(n));
  };
  const double epoch_s = 1.0 / s.gnss.receiver.rate_hz;
  if (!on_imu_grid(s.traffic.step_s) || !on_imu_grid(s.traffic.begin_s) || !on_imu_grid(epoch_s)) {
    rd.fail(streaming, "truth.streaming needs the SUMO step (" + format_number(s.traffic.step_s) + " s), its begin (" +
                           format_number(s.traffic.begin_s) + " s) and the GNSS interval (" + format_number(epoch_s) +
                           " s) to be whole numbers of IMU intervals (1 / " + format_number(imu_hz) +
                           " Hz), so that every GNSS epoch falls on a truth sample");
  }
}

// The longest outage the scenario schedules [s] (0: none): the pseudo-outage horizon's default.
double longest_outage_s(const Scenario& s) {
  double longest = 0.0;
  for (const sensors::Outage& o : s.outages) longest = std::max(longest, o.duration_s);
  for (const AutoOutages& a : s.auto_outages) longest = std::max(longest, a.duration_s);
  return longest;
}

}  // namespace

const std::vector<std::string>& detail::scenario_keys() {
  static const std::vector<std::string> keys = {"name",      "seed",    "start_time",  "duration_s", "traffic",
                                                "buildings", "truth",   "sensors",     "gnss",       "outages",
                                                "nav",       "outputs", "monte_carlo", "study"};
  return keys;
}

Scenario load_scenario(const std::string& path) {
  const YAML::Node doc = detail::load_strict_yaml(path);
  const YamlReader rd(path);
  if (!doc.IsMap()) throw ConfigError(path, "a scenario must be a YAML mapping (key: value lines)");
  rd.expect_keys(doc, "the scenario", detail::scenario_keys());
  Scenario s;
  s.source = path;
  const auto required = [&](const char* key) {
    if (!doc[key]) throw ConfigError(path, std::string("missing required key '") + key + "'");
    return doc[key];
  };
  s.name = rd.text(required("name"), "name");
  // The name becomes part of file and folder names (the default run folder) and of every report.
  constexpr std::size_t kMaxNameBytes = 120;
  if (s.name.empty() || s.name.size() > kMaxNameBytes) {
    rd.fail(doc["name"], "'name' must have 1 to " + std::to_string(kMaxNameBytes) + " characters, got " +
                             std::to_string(s.name.size()));
  }
  for (const char c : s.name) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '/') {
      rd.fail(doc["name"], "'name' must not contain '/' or control characters");
    }
  }
  if (doc["seed"]) s.seed = static_cast<std::uint64_t>(rd.integer(doc["seed"], "seed", 0, INT64_MAX));
  const YAML::Node start = required("start_time");
  s.start_utc = parse_utc_iso8601(rd.text(start, "start_time"), rd.where(start));
  try {
    s.start_gps = gps_from_utc(s.start_utc);
  } catch (const ConfigError& e) {
    rd.fail(start, e.what());
  }
  s.duration_s = rd.number(required("duration_s"), "duration_s", 1.0, 30.0 * 86400.0);
  load_traffic(rd, required("traffic"), s);
  s.traffic.end_s = s.traffic.begin_s + s.duration_s;
  if (doc["buildings"]) detail::load_buildings(rd, doc["buildings"], s);
  if (doc["truth"]) load_truth(rd, doc["truth"], s);
  if (doc["sensors"]) detail::load_sensors(rd, doc["sensors"], s);
  s.gnss.constellation = detail::nominal_constellation(s);
  if (doc["gnss"]) detail::load_gnss(rd, doc["gnss"], s);
  detail::apply_error_sources(rd, doc, s);
  if (doc["outages"]) detail::load_outages(rd, doc["outages"], s);
  // The LC PCI's ring buffer holds window_s of GNSS epochs.
  s.nav.filters.lc2d_pci.sample_interval_s = 1.0 / s.gnss.receiver.rate_hz;
  // The filters' process models follow the sensors configured (nav.lc2d / nav.tc3d override).
  s.nav.filters.lc2d_filter = sim::lc2d_tuning(s.sensors.imu, s.sensors.odometer);
  s.nav.filters.tc3d.filter = sim::tc3d_tuning(s.sensors.imu, s.sensors.odometer, &s.gnss.receiver);
  if (doc["nav"]) {
    detail::load_nav(rd, doc["nav"], {s.sensors.imu.rate_hz, longest_outage_s(s)}, s.nav);
  } else if (s.nav.output_rate_hz > s.sensors.imu.rate_hz) {
    // Only an IMU rate set below the default output rate gets here: report it at that key.
    const YAML::Node& cdoc = doc;
    const YAML::Node sensors = cdoc["sensors"];
    const YAML::Node imu = sensors && sensors.IsMap() ? sensors["imu"] : sensors;
    const bool has_rate = imu && imu.IsMap() && imu["rate_hz"];
    rd.fail(has_rate ? imu["rate_hz"] : cdoc, "the IMU rate of " + format_number(s.sensors.imu.rate_hz) +
                                                  " Hz is below the default nav.output_rate_hz of " +
                                                  format_number(s.nav.output_rate_hz) +
                                                  " Hz; give nav: {output_rate_hz: ...}");
  }
  if (doc["outputs"]) detail::load_outputs(rd, doc["outputs"], s);
  if (doc["monte_carlo"]) detail::load_monte_carlo(rd, doc["monte_carlo"], s);
  if (doc["study"]) detail::load_study(rd, doc["study"], s);
  if (s.truth_streaming) check_streaming(rd, doc, s);
  return s;
}

}  // namespace sumonav::scenarios
