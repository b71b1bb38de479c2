#include "sensor_sections.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "config_fields_yaml.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/net_projection.hpp"
#include "sumonav/sensors/nominal_constellation.hpp"
#include "sumonav/sensors/outage_schedule.hpp"
#include "sumonav/sensors/rinex_nav.hpp"
#include "sumonav/sensors/yuma_almanac.hpp"
#include "sumonav/scenarios/day_constellation.hpp"
#include "sumonav/sim/sumo_simulation.hpp"

namespace sumonav::scenarios::detail {

sensors::GnssConstellation nominal_constellation(const Scenario& s) {
  // Sets at 0, 2 h, ... while below duration + 2 h.
  return nominal_constellation_sets(s.start_gps, 0, static_cast<int>(std::ceil((s.duration_s + 7200.0) / 7200.0)) - 1,
                                    s.gnss.receiver.systems);
}

void load_sensors(const YamlReader& rd, const YAML::Node& node, Scenario& s) {
  rd.expect_keys(node, "sensors", {"imu", "odometer", "errors"});
  if (const YAML::Node imu = node["imu"]) {
    if (!imu.IsMap()) rd.fail(imu, "sensors.imu must be a mapping (preset: NAME, then any field to override)");
    if (imu["preset"]) {
      const std::string name = rd.text(imu["preset"], "preset");
      const std::vector<std::string> names = sensors::imu_preset_names();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        rd.unknown_key(imu["preset"], name, "the IMU presets", names);
      }
      s.sensors.imu_preset = name;
      s.sensors.imu = sensors::imu_preset(name);
    }
    apply_fields(rd, imu, "sensors.imu", sensors::imu_fields(), {"preset"}, s.sensors.imu);
    sensors::validate(s.sensors.imu, rd.where(imu));
  }
  if (const YAML::Node odo = node["odometer"]) {
    apply_fields(rd, odo, "sensors.odometer", sensors::odometer_fields(), {}, s.sensors.odometer);
    sensors::validate(s.sensors.odometer, rd.where(odo));
  }
  if (const YAML::Node v = node["errors"]) {
    if (!v.IsSequence()) rd.fail(v, "'sensors.errors' must be a list of error sources (an empty one: none acts)");
    std::vector<std::string> known;
    for (sensors::ErrorSource e : sensors::error_sources()) known.emplace_back(sensors::error_source_name(e));
    std::vector<sensors::ErrorSource> acting;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string name = rd.text(v[i], "sensors.errors");
      const std::optional<sensors::ErrorSource> e = sensors::error_source_named(name);
      if (!e) rd.unknown_key(v[i], name, "the error sources", known);
      if (std::find(acting.begin(), acting.end(), *e) != acting.end()) {
        rd.fail(v[i], "'sensors.errors' lists '" + name + "' twice");
      }
      acting.push_back(*e);
    }
    s.sensors.errors = acting;
  }
}

void apply_error_sources(const YamlReader& rd, const YAML::Node& doc, Scenario& s) {
  if (!s.sensors.errors) return;
  const YAML::Node gnss = doc["gnss"];
  if (gnss && gnss.IsMap() && gnss["errors"]) {
    rd.fail(gnss["errors"], "give the GNSS errors in one place: 'sensors.errors' names the sources that act");
  }
  const sensors::SensorConfigs configs{&s.sensors.imu, &s.sensors.odometer, &s.gnss.receiver};
  for (sensors::ErrorSource e : sensors::error_sources()) {
    const bool on = std::find(s.sensors.errors->begin(), s.sensors.errors->end(), e) != s.sensors.errors->end();
    sensors::set_error_source(e, on, configs);
  }
}

namespace {

// The systems' names as the scenario spells them, for "did you mean".
std::vector<std::string> system_names() {
  std::vector<std::string> names;
  for (const GnssSystem g : kAllGnssSystems) names.emplace_back(system_name(g));
  return names;
}

bool lists(const std::vector<GnssSystem>& systems, GnssSystem g) {
  return std::find(systems.begin(), systems.end(), g) != systems.end();
}

// `gnss.systems: [gps, galileo, ...]`: at least one, each once, in the order given.
std::vector<GnssSystem> load_systems(const YamlReader& rd, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) {
    rd.fail(node, "'gnss.systems' must be a list of one or more of gps, galileo, beidou, glonass, qzss");
  }
  std::vector<GnssSystem> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string name = rd.text(node[i], "gnss.systems");
    const std::optional<GnssSystem> g = system_from_name(name);
    if (!g) rd.unknown_key(node[i], name, "the GNSS systems", system_names());
    if (lists(out, *g)) rd.fail(node[i], "'gnss.systems' lists '" + name + "' twice");
    out.push_back(*g);
  }
  return out;
}

// `gnss.per_system: {galileo: {mask_deg: 15, cn0_offset_db: 1.5}, ...}`, for systems listed.
void load_per_system(const YamlReader& rd, const YAML::Node& node, sensors::GnssConfig& receiver) {
  if (!node.IsMap()) {
    rd.fail(node, "'gnss.per_system' must map systems to settings, e.g. {galileo: {mask_deg: 15}}");
  }
  for (const auto& kv : node) {
    const std::string name = rd.text(kv.first, "gnss.per_system");
    const std::optional<GnssSystem> g = system_from_name(name);
    if (!g) rd.unknown_key(kv.first, name, "the GNSS systems of 'gnss.per_system'", system_names());
    if (!lists(receiver.systems, *g)) {
      rd.fail(kv.first, "'gnss.per_system' sets " + name + ", which 'gnss.systems' does not list");
    }
    const std::string where = "gnss.per_system." + name;
    rd.expect_keys(kv.second, where, {"mask_deg", "cn0_offset_db"});
    sensors::GnssSystemSettings& set = receiver.per_system[system_index(*g)];
    if (kv.second["mask_deg"])
      set.mask_rad = units::deg_to_rad(rd.number(kv.second["mask_deg"], "mask_deg", 0.0, 90.0));
    if (kv.second["cn0_offset_db"])
      set.cn0_offset_db = rd.number(kv.second["cn0_offset_db"], "cn0_offset_db", -30.0, 30.0);
  }
}

sensors::GnssConstellation load_constellation(const YamlReader& rd, const YAML::Node& c, const Scenario& s) {
  rd.expect_keys(c, "gnss.constellation", {"source", "rinex_nav", "yuma"});
  const int given = (c["source"] ? 1 : 0) + (c["rinex_nav"] ? 1 : 0) + (c["yuma"] ? 1 : 0);
  if (given != 1) rd.fail(c, "gnss.constellation needs exactly one of source: nominal, rinex_nav: FILE, yuma: FILE");
  const std::vector<GnssSystem>& systems = s.gnss.receiver.systems;
  if (c["source"]) {
    const std::string src = rd.text(c["source"], "source");
    // "nominal": the nominal constellations of gnss.systems; "nominal-gps" (GPS's name from
    // before multi-GNSS) means the same.
    if (src != "nominal" && src != "nominal-gps") {
      rd.unknown_key(c["source"], src, "gnss.constellation.source", {"nominal", "nominal-gps"});
    }
    if (lists(systems, GnssSystem::qzss)) {
      rd.fail(c["source"],
              "there is no nominal QZSS constellation: give a rinex_nav file, or leave qzss out of gnss.systems");
    }
    return nominal_constellation(s);
  }
  const bool rinex = static_cast<bool>(c["rinex_nav"]);
  const YAML::Node file_node = rinex ? c["rinex_nav"] : c["yuma"];
  const std::string file = rd.existing_path(file_node, rinex ? "rinex_nav" : "yuma");
  if (!rinex && (systems.size() != 1 || systems.front() != GnssSystem::gps)) {
    rd.fail(file_node, "a YUMA almanac holds GPS only, but gnss.systems lists others: give a rinex_nav file");
  }
  sensors::GnssConstellation out;
  // The file's own errors carry its line; the scenario's location says which key named it.
  try {
    if (rinex) {
      const sensors::RinexNav nav = sensors::read_rinex_nav(file);
      // Only the systems listed reach the sky: a mixed file's others are not tracked.
      if (lists(systems, GnssSystem::gps)) out.gps = nav.gps;
      if (lists(systems, GnssSystem::galileo)) out.galileo = nav.galileo;
      if (lists(systems, GnssSystem::beidou)) out.beidou = nav.beidou;
      if (lists(systems, GnssSystem::qzss)) out.qzss = nav.qzss;
      if (lists(systems, GnssSystem::glonass)) out.glonass = nav.glonass;
      out.skipped = sensors::rinex_nav_skipped_lines(nav);
      out.ion_alpha = nav.has_klobuchar ? nav.ion_alpha : sensors::default_ion_alpha();
      out.ion_beta = nav.has_klobuchar ? nav.ion_beta : sensors::default_ion_beta();
    } else {
      out.gps = sensors::read_yuma_almanac(file, s.start_gps);
      out.ion_alpha = sensors::default_ion_alpha();
      out.ion_beta = sensors::default_ion_beta();
    }
  } catch (const DataError& e) {
    rd.fail(file_node, std::string("cannot use the navigation data: ") + e.what());
  }
  out.source = file;
  for (const GnssSystem g : systems) {
    if (constellation_satellites(out, g) == 0) {
      rd.fail(file_node, "'" + file + "' holds no " + std::string(system_name(g)) +
                             " satellite, but gnss.systems lists " + std::string(system_name(g)));
    }
  }
  return out;
}

}  // namespace

void load_gnss(const YamlReader& rd, const YAML::Node& node, Scenario& s) {
  if (!node.IsMap()) rd.fail(node, "gnss must be a mapping of keys to values");
  if (const YAML::Node systems = node["systems"]) {
    s.gnss.receiver.systems = load_systems(rd, systems);
    // The loader's default constellation is GPS's: regenerate it for the systems listed.
    if (!node["constellation"]) {
      if (lists(s.gnss.receiver.systems, GnssSystem::qzss)) {
        rd.fail(systems, "there is no nominal QZSS constellation: give gnss.constellation: {rinex_nav: FILE}");
      }
      s.gnss.constellation = nominal_constellation(s);
    }
  }
  if (const YAML::Node per = node["per_system"]) load_per_system(rd, per, s.gnss.receiver);
  if (const YAML::Node c = node["constellation"]) {
    s.gnss.constellation = load_constellation(rd, c, s);
  }
  if (const YAML::Node canyon = node["canyon"]) {
    rd.expect_keys(canyon, "gnss.canyon", {"enabled", "nlos", "reflection_loss_db", "max_reflection_distance_m"});
    if (canyon["enabled"]) {
      bool on = true;
      if (!canyon["enabled"].IsScalar() || !YAML::convert<bool>::decode(canyon["enabled"], on)) {
        rd.fail(canyon["enabled"], "'enabled' must be true or false");
      }
      s.gnss.canyon = on;
      if (on && s.buildings.empty()) {
        rd.fail(canyon["enabled"], "gnss.canyon.enabled is true but the scenario names no 'buildings' file");
      }
    }
    if (canyon["nlos"]) {
      const std::string mode = rd.text(canyon["nlos"], "nlos");
      if (mode == "reflect") {
        s.gnss.receiver.nlos = sensors::NlosMode::reflect;
      } else if (mode == "drop") {
        s.gnss.receiver.nlos = sensors::NlosMode::drop;
      } else {
        rd.unknown_key(canyon["nlos"], mode, "gnss.canyon.nlos", {"reflect", "drop"});
      }
    }
    YAML::Node numbers(YAML::NodeType::Map);
    for (const char* key : {"reflection_loss_db", "max_reflection_distance_m"}) {
      if (canyon[key]) numbers[key] = canyon[key];
    }
    if (numbers.size() > 0) apply_fields(rd, numbers, "gnss.canyon", sensors::gnss_fields(), {}, s.gnss.receiver);
  }
  if (node["errors"]) {
    bool on = true;
    if (!node["errors"].IsScalar() || !YAML::convert<bool>::decode(node["errors"], on)) {
      rd.fail(node["errors"], "'errors' must be true or false (false: an error-free receiver)");
    }
    s.gnss.receiver.errors_enabled = on;
  }
  apply_fields(rd, node, "gnss", sensors::gnss_fields(), {"constellation", "canyon", "errors", "systems", "per_system"},
               s.gnss.receiver);
  sensors::validate(s.gnss.receiver, rd.where(node));
}

namespace {

// The ids of the <edge> elements of the scenario's network (internal ":..." edges included).
std::vector<std::string> edge_ids_of(const Scenario& s) {
  const std::string net = sim::resolved_net_file(s.traffic);
  const std::string text = read_file(net);
  std::vector<std::string> ids;
  for (std::size_t at = text.find("<edge "); at != std::string::npos; at = text.find("<edge ", at + 6)) {
    const std::size_t end = text.find('>', at);
    const std::size_t id = text.find(" id=\"", at);
    if (id == std::string::npos || id > end) continue;
    const std::size_t v0 = id + 5;
    ids.push_back(text.substr(v0, text.find('"', v0) - v0));
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

// The few ids closest to `id`, so the "did you mean" search stays cheap on a large net.
std::vector<std::string> nearest_ids(const std::vector<std::string>& ids, const std::string& id) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& e : ids) scored.emplace_back(edit_distance(id, e), e);
  std::partial_sort(scored.begin(),
                    scored.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(5, scored.size())),
                    scored.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < std::min<std::size_t>(5, scored.size()); ++i) out.push_back(scored[i].second);
  return out;
}

}  // namespace

int visible_count(const YamlReader& rd, const YAML::Node& node, const Scenario& s) {
  const auto v = static_cast<int>(rd.integer(node, "visible", 0, 1000));
  const std::size_t satellites = constellation_satellites(s.gnss.constellation);
  if (v > static_cast<int>(satellites)) {
    rd.fail(node, "'visible' = " + std::to_string(v) + " is more than the constellation's " +
                      std::to_string(satellites) + " satellites");
  }
  return v;
}

namespace {

// The keys only one rule takes.
struct RuleKey {
  const char* key;
  sensors::ZoneRule rule;
};
constexpr RuleKey kRuleKeys[] = {
    {"elevation_above_deg", sensors::ZoneRule::underpass},
    {"multipath_factor", sensors::ZoneRule::deep_canyon},
    {"nlos_delay_factor", sensors::ZoneRule::deep_canyon},
    {"position", sensors::ZoneRule::jammer},
    {"power_db", sensors::ZoneRule::jammer},
    {"reference_m", sensors::ZoneRule::jammer},
    {"radius_m", sensors::ZoneRule::jammer},
};

// The key node of `key` in the mapping (for the error's location), or the mapping itself.
YAML::Node key_node(const YAML::Node& map, const std::string& key) {
  for (const auto& kv : map) {
    if (kv.first.as<std::string>() == key) return kv.first;
  }
  return map;
}

sensors::ZoneRule zone_rule_of(const YamlReader& rd, const YAML::Node& node, const std::string& zone) {
  const std::string name = rd.text(node, "rule");
  std::vector<std::string> names;
  for (sensors::ZoneRule r : sensors::zone_rules()) {
    if (name == sensors::zone_rule_name(r)) return r;
    names.emplace_back(sensors::zone_rule_name(r));
  }
  rd.unknown_key(node, name, "the zone rules (zone '" + zone + "')", names);
}

}  // namespace

void load_outage_zone(const YamlReader& rd, const YAML::Node& item, Scenario& s, std::vector<std::string>& net_edges) {
  rd.expect_keys(item, "an outage zone",
                 {"zone", "edges", "polygon", "visible", "rule", "elevation_above_deg", "multipath_factor",
                  "nlos_delay_factor", "position", "power_db", "reference_m", "radius_m"});
  sensors::OutageZone z;
  z.name = rd.text(item["zone"], "zone");
  if (item["rule"]) z.rule = zone_rule_of(rd, item["rule"], z.name);
  const std::string rule_name = sensors::zone_rule_name(z.rule);
  for (const RuleKey& k : kRuleKeys) {
    if (item[k.key] && k.rule != z.rule) {
      rd.fail(key_node(item, k.key), std::string("'") + k.key +
                                         "' belongs to rule: " + sensors::zone_rule_name(k.rule) + ", but zone '" +
                                         z.name + "' has rule: " + rule_name);
    }
  }
  if (item["edges"]) {
    z.edges = rd.text_list(item["edges"], "edges");
    // A mistyped edge id would silently never match: every id must be one of the net's.
    if (net_edges.empty()) net_edges = edge_ids_of(s);
    for (const std::string& e : z.edges) {
      if (!std::binary_search(net_edges.begin(), net_edges.end(), e)) {
        rd.unknown_key(item["edges"], e, "the network's edges (zone '" + z.name + "')", nearest_ids(net_edges, e));
      }
    }
  }
  if (const YAML::Node poly = item["polygon"]) {
    if (!poly.IsSequence() || poly.size() < 3)
      rd.fail(poly, "'polygon' must be a list of at least 3 [x, y] points (network metres)");
    for (const auto& pt : poly) {
      if (!pt.IsSequence() || pt.size() != 2) rd.fail(pt, "a polygon point must be [x, y]");
      z.polygon_m.emplace_back(rd.number(pt[0], "x", -1e8, 1e8), rd.number(pt[1], "y", -1e8, 1e8));
    }
  }
  if (const YAML::Node pos = item["position"]) {
    if (!pos.IsSequence() || pos.size() != 2) rd.fail(pos, "'position' must be [x, y] (network metres)");
    z.position_m = Eigen::Vector2d(rd.number(pos[0], "x", -1e8, 1e8), rd.number(pos[1], "y", -1e8, 1e8));
  }
  if (z.rule == sensors::ZoneRule::jammer) {
    if (!z.position_m && z.polygon_m.empty()) {
      rd.fail(item,
              "jammer zone '" + z.name + "' needs 'position: [x, y]' (or a 'polygon', whose centroid it then uses)");
    }
  } else if (z.edges.empty() && z.polygon_m.empty()) {
    rd.fail(item, "outage zone '" + z.name + "' needs 'edges' or 'polygon'");
  }
  if (const YAML::Node n = item["elevation_above_deg"]) {
    z.elevation_above_rad = units::deg_to_rad(rd.number(n, "elevation_above_deg", 0.0, 90.0));
  }
  if (const YAML::Node n = item["multipath_factor"]) {
    z.multipath_factor = rd.number(n, "multipath_factor", 1.0, 100.0);
    if (!(z.multipath_factor > 1.0))
      rd.fail(n, "'multipath_factor' must be > 1 (a deep canyon adds multipath), got " + n.Scalar());
  }
  if (const YAML::Node n = item["nlos_delay_factor"])
    z.nlos_delay_factor = rd.number(n, "nlos_delay_factor", 1.0, 100.0);
  if (z.rule == sensors::ZoneRule::jammer) {
    if (!item["power_db"])
      rd.fail(item, "jammer zone '" + z.name + "' needs 'power_db' (its J/S at reference_m [dB], 0..150)");
    z.power_db = rd.number(item["power_db"], "power_db", 0.0, 150.0);
  }
  if (const YAML::Node n = item["reference_m"]) z.reference_m = rd.number(n, "reference_m", 1.0, 1e6);
  if (const YAML::Node n = item["radius_m"]) {
    z.radius_m = rd.number(n, "radius_m", 0.0, 1e8);
    if (!(*z.radius_m > 0.0)) rd.fail(n, "'radius_m' must be > 0, got " + n.Scalar());
  }
  if (item["visible"]) {
    z.visible = visible_count(rd, item["visible"], s);
  } else {
    z.visible = z.rule == sensors::ZoneRule::visible ? 0 : sensors::kNoVisibleLimit;
  }
  s.outage_zones.push_back(z);
}

}  // namespace sumonav::scenarios::detail
