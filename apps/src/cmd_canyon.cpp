// sumonav canyon: where a scenario's canyons are. Samples the roads (every road for passenger
// cars, every edge, a route's edges or a list), classifies every satellite above the mask at
// each sample and epoch (LOS, NLOS, blocked, cut by an outage zone), and writes canyon.csv,
// canyon.json and canyon.html; with --over-day, the same points at start times over the
// start's UTC day as well (canyon_over_day.csv; docs/canyon.md).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "building_report_text.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_polygons.hpp"
#include "sumonav/maps/road_shapes.hpp"
#include "sumonav/maps/route_edges.hpp"
#include "sumonav/results/canyon_report.hpp"
#include "sumonav/scenarios/day_constellation.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/results/canyon_files.hpp"
#include "sumonav/sensors/canyon_over_day.hpp"
#include "sumonav/sensors/canyon_road_survey.hpp"
#include "sumonav/sensors/canyon_survey.hpp"
#include "sumonav/sim/route_validation.hpp"
#include "sumonav/study/scenario_world.hpp"

namespace sumonav::cli {
namespace {

constexpr std::size_t kMaxEpochs = 3600;
constexpr std::size_t kMaxSkyEpochs = 120;  // epochs drawn per sky plot
constexpr std::size_t kWorstEdges = 10;
constexpr std::size_t kWorstStreets = 10;

double parse_double(const std::string& text, const std::string& option) {
  const std::optional<double> v = parse_finite_number(text);
  if (!v) throw ConfigError(option, "'" + text + "' is not a number");
  return *v;
}

// Sky epochs to survey: --time T (the epoch nearest T) or --span A:B (every epoch in [A, B],
// thinned evenly to at most kMaxEpochs).
std::vector<std::size_t> epochs_of(const cxxopts::ParseResult& a, const sensors::SatelliteSky& sky, double duration_s,
                                   std::string& note) {
  const double last_t = sky.epoch(sky.epochs() - 1).t_s;
  std::vector<std::size_t> out;
  if (a.count("span")) {
    const std::string text = a["span"].as<std::string>();
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos) throw ConfigError("--span", "'" + text + "' is not A:B (scenario seconds)");
    const double t0 = parse_double(text.substr(0, colon), "--span");
    const double t1 = parse_double(text.substr(colon + 1), "--span");
    if (t0 < 0.0 || t1 < t0 || t1 > duration_s) {
      throw ConfigError(
          "--span", "'" + text + "' is not within the scenario's 0:" + format_number(duration_s) + " s with A <= B");
    }
    for (std::size_t k = 0; k < sky.epochs(); ++k) {
      const double t = sky.epoch(k).t_s;
      if (t >= t0 - 1e-9 && t <= t1 + 1e-9) out.push_back(k);
    }
    if (out.empty()) throw ConfigError("--span", "'" + text + "' holds no GNSS epoch");
    if (out.size() > kMaxEpochs) {
      const std::size_t stride = (out.size() + kMaxEpochs - 1) / kMaxEpochs;
      std::vector<std::size_t> thin;
      for (std::size_t i = 0; i < out.size(); i += stride) thin.push_back(out[i]);
      note = std::to_string(out.size()) + " epochs in the span, every " + std::to_string(stride) + "th surveyed";
      out = std::move(thin);
    }
    return out;
  }
  const double t = a.count("time") ? parse_double(a["time"].as<std::string>(), "--time") : 0.0;
  if (t < 0.0 || t > duration_s || t > last_t + 0.5 / sky.rate_hz()) {
    throw ConfigError("--time",
                      format_number(t) + " s is outside the scenario's 0.." + format_number(duration_s) + " s");
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < sky.epochs(); ++k) {
    if (std::abs(sky.epoch(k).t_s - t) < std::abs(sky.epoch(best).t_s - t)) best = k;
  }
  out.push_back(best);
  return out;
}

// The edges to sample, in order, each once.
std::vector<std::string> selected_edges(const cxxopts::ParseResult& a, const scenarios::Scenario& s,
                                        const std::map<std::string, const maps::RoadShape*>& by_id,
                                        const std::vector<maps::RoadShape>& roads, std::string& what) {
  std::vector<std::string> ids;
  std::vector<std::string> known;
  for (const maps::RoadShape& r : roads) known.push_back(r.edge_id);
  const auto check = [&](const std::string& id, const std::string& where) {
    if (by_id.count(id) != 0) return;
    std::string message = "edge '" + id + "' is not a (non-internal) edge of the network";
    const std::vector<std::string> near = maps::closest_names(known, id, 5);
    if (!near.empty()) {
      message += "; did you mean";
      for (std::size_t i = 0; i < near.size(); ++i) message += (i == 0 ? " '" : ", '") + near[i] + "'";
      message += "?";
    }
    throw DataError(where, message);
  };
  if (a.count("edges")) {
    ids = parse_name_list(a["edges"].as<std::string>(), "edges", "sumonav canyon");
    for (const std::string& id : ids) check(id, "--edges");
    what = "edges " + a["edges"].as<std::string>();
  } else if (a.count("route")) {
    std::vector<std::string> files = s.traffic.route_files;
    if (!s.traffic.sumocfg.empty()) {
      for (const std::string& f : sim::route_files_of_sumocfg(s.traffic.sumocfg)) {
        if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
      }
    }
    if (files.empty()) throw DataError("--route", "the scenario names no route files");
    const std::vector<maps::NamedRoute> routes = maps::read_named_routes(files);
    const std::string id = a["route"].as<std::string>();
    const maps::NamedRoute& r = maps::find_named_route(routes, id, "--route");
    for (const std::string& e : r.edges) check(e, r.file + ":" + std::to_string(r.line));
    ids = r.edges;
    what = "route " + id;
  } else {
    const bool all = a.count("all-edges") != 0;
    for (const maps::RoadShape& r : roads) {
      if (maps::selected(r, all ? maps::RoadSelection::all : maps::RoadSelection::passenger)) ids.push_back(r.edge_id);
    }
    what = all ? "every edge" : "every road for passenger cars";
    if (ids.empty() && !all) {
      throw DataError(s.traffic.net_file.empty() ? s.traffic.sumocfg : s.traffic.net_file,
                      "the network has no road for passenger cars (no lane admits the vehicle class 'passenger'); "
                      "--all-edges samples every edge");
    }
  }
  std::vector<std::string> unique;
  std::set<std::string> seen;
  for (const std::string& id : ids) {
    if (seen.insert(id).second) unique.push_back(id);
  }
  return unique;
}

std::string pct_text(double fraction) {
  char t[32];
  std::snprintf(t, sizeof t, "%.1f %%", 100.0 * fraction);
  return t;
}

results::LatLonLine lat_lon(const std::vector<Eigen::Vector2d>& xy, const maps::NetProjection& projection) {
  results::LatLonLine out;
  for (const Eigen::Vector2d& p : xy) {
    const Geodetic g = projection.to_geodetic(p.x(), p.y(), 0.0);
    out.emplace_back(units::rad_to_deg(g.lat_rad), units::rad_to_deg(g.lon_rad));
  }
  return out;
}

void add_canyon_options(cxxopts::Options& o) {
  // clang-format off
  o.add_options()
    ("input", "scenario (.yaml)", cxxopts::value<std::string>())
    ("time", "one epoch at this scenario time [s] (default 0)", cxxopts::value<std::string>())
    ("span", "every GNSS epoch in A:B [s] (at most 3600, thinned evenly beyond)", cxxopts::value<std::string>())
    ("route", "sample this route's edges: a <route id> or a <vehicle>/<flow> id of the route files",
     cxxopts::value<std::string>())
    ("edges", "sample these edges (comma-separated ids)", cxxopts::value<std::string>())
    ("all-edges", "sample every edge, not only the roads passenger cars may use (subways, footways, rail)")
    ("step", "sample spacing along the roads [m], 1..1000", cxxopts::value<std::string>()->default_value("25"))
    ("over-day", "also survey the same points at start times over the start's UTC day (canyon_over_day.csv)")
    ("step-min", "the over-day step [min], 1..360", cxxopts::value<std::string>()->default_value("15"))
    ("out", "output folder (must not exist, or be empty)", cxxopts::value<std::string>())
    ("h,help", "show this help");
  // clang-format on
  o.parse_positional({"input"});
  o.positional_help("SCENARIO");
}

// The scenario's world, the epochs and roads chosen on the command line, and the survey of them.
struct CanyonRun {
  scenarios::Scenario s;
  study::ScenarioWorld world;
  std::vector<std::size_t> epochs;
  std::string epoch_note;
  std::vector<maps::RoadShape> roads;
  std::map<std::string, const maps::RoadShape*> by_id;
  std::vector<std::string> edges;
  std::string what;  // what was sampled, for the reader
  double step_m = 0.0;
  bool all_edges = false;  // --all-edges
  sensors::CanyonSurvey survey;
  sensors::RoadSurvey road;

  CanyonRun(scenarios::Scenario scenario, const cxxopts::ParseResult& a, double step)
      : s(std::move(scenario)),
        world(s, {}),
        step_m(step),
        all_edges(a.count("all-edges") != 0),
        survey(world.projection(), *world.suite(s).canyon, s.gnss.receiver, s.outage_zones) {
    const sensors::SatelliteSky& sky = world.sky();
    if (sky.epochs() == 0) throw DataError(s.source, "the scenario has no GNSS epoch");
    epochs = epochs_of(a, sky, s.duration_s, epoch_note);
    roads = maps::read_road_shapes(world.net_file());
    for (const maps::RoadShape& r : roads) by_id.emplace(r.edge_id, &r);
    edges = selected_edges(a, s, by_id, roads, what);
    std::vector<const maps::RoadShape*> chosen;
    for (const std::string& id : edges) chosen.push_back(by_id.at(id));
    road = sensors::survey_roads(survey, world.projection(), sky, epochs, chosen, step_m, what);
  }
  std::string zone_name(int z) const {
    return z >= 0 ? survey.zones()[static_cast<std::size_t>(z)].name : std::string();
  }
};

std::vector<results::CanyonEdgeRow> worst_edge_rows(const CanyonRun& c) {
  std::vector<results::CanyonEdgeRow> rows;
  for (const sensors::RoadShare& e : sensors::worst_edges(c.road, kWorstEdges)) {
    rows.push_back({e.edge_id, e.length_m, e.points, e.mean_received(), e.lc_fix_pct(), e.tc_aiding_pct(), e.street});
  }
  return rows;
}

std::vector<results::CanyonStreetRow> worst_street_rows(const CanyonRun& c) {
  std::vector<results::CanyonStreetRow> rows;
  for (const sensors::StreetShare& st : sensors::worst_streets(c.road, kWorstStreets)) {
    const sensors::RoadShare& e = st.share;
    rows.push_back(
        {st.street, st.edge_ids, e.length_m, e.points, e.mean_received(), e.lc_fix_pct(), e.tc_aiding_pct()});
  }
  return rows;
}

std::vector<results::CanyonPointRow> point_rows(const CanyonRun& c) {
  const std::vector<GnssSystem>& systems = c.s.gnss.receiver.systems;
  std::vector<results::CanyonPointRow> rows;
  for (const sensors::RoadSample& x : c.road.samples) {
    const sensors::PointSurvey& p = x.survey;
    rows.push_back({x.point.edge_id, x.point.xy_m.x(), x.point.xy_m.y(), units::rad_to_deg(x.geo.lat_rad),
                    units::rad_to_deg(x.geo.lon_rad), p.mean_los, p.mean_nlos, p.mean_blocked, p.mean_outage,
                    p.mean_received, p.median_pdop, 100.0 * p.lc_fix_fraction, 100.0 * p.tc_aiding_fraction,
                    p.inside_building, c.zone_name(p.zone), x.street});
    // One system: its figures are the combined ones already in the row.
    if (systems.size() < 2) continue;
    for (const GnssSystem g : systems) {
      const std::size_t k = system_index(g);
      rows.back().systems.push_back({std::string(system_name(g)), p.mean_received_by_system[k],
                                     100.0 * p.lc_fix_fraction_by_system[k], p.median_pdop_by_system[k]});
    }
  }
  return rows;
}

// Availability per system and combined over the whole survey; empty for one system.
std::vector<results::CanyonSystemRow> system_rows(const CanyonRun& c) {
  const std::vector<GnssSystem>& systems = c.s.gnss.receiver.systems;
  std::vector<results::CanyonSystemRow> rows;
  if (systems.size() < 2) return rows;
  const sensors::RoadShare& t = c.road.total;
  for (const GnssSystem g : systems) {
    rows.push_back({std::string(system_name(g)), t.mean_received(g), t.lc_fix_pct(g), t.mean_pdop(g)});
  }
  rows.push_back({"combined", t.mean_received(), t.lc_fix_pct(), t.mean_pdop()});
  return rows;
}

std::string system_row_text(const results::CanyonSystemRow& r) {
  return "LC fix " + pct_text(r.lc_fix_pct / 100.0) + ", " +
         format_number(std::round(100.0 * r.mean_received) / 100.0) + " received, PDOP " +
         (std::isfinite(r.pdop) ? format_number(std::round(100.0 * r.pdop) / 100.0) : "-");
}

results::CanyonSummary canyon_summary(const CanyonRun& c) {
  const sensors::GnssConfig& rx = c.s.gnss.receiver;
  results::CanyonSummary j;
  j.scenario = c.s.name;
  j.scenario_file = c.s.source;
  j.sampled = c.what;
  j.step_m = c.step_m;
  j.epochs = c.epochs.size();
  j.first_t_s = c.world.sky().epoch(c.epochs.front()).t_s;
  j.last_t_s = c.world.sky().epoch(c.epochs.back()).t_s;
  j.epoch_note = c.epoch_note;
  j.receiver = {{"mask_deg", units::rad_to_deg(rx.mask_rad)},
                {"antenna_height_m", rx.antenna_height_m},
                {"nlos", rx.nlos == sensors::NlosMode::reflect ? "reflect" : "drop"},
                {"max_reflection_distance_m", rx.max_reflection_distance_m},
                {"max_pdop", rx.max_pdop}};
  j.buildings = c.world.building_report();
  j.points = c.road.samples.size();
  j.edges = c.edges.size();
  j.road_length_m = c.road.total.length_m;
  j.lc_fix_share = c.road.total.lc_fix_share();
  j.tc_aiding_share = c.road.total.tc_aiding_share();
  j.mean_received = c.road.total.mean_received();
  j.worst_edges = worst_edge_rows(c);
  j.worst_streets = worst_street_rows(c);
  j.systems = system_rows(c);
  const std::vector<sensors::OutageZone>& zones = c.survey.zones();
  for (std::size_t z = 0; z < zones.size(); ++z) {
    int n = 0;
    for (const sensors::RoadSample& x : c.road.samples) n += x.survey.zone == static_cast<int>(z) ? 1 : 0;
    const bool counted = zones[z].visible != sensors::kNoVisibleLimit;
    j.zones.push_back({zones[z].name, sensors::zone_rule_name(zones[z].rule),
                       counted ? std::optional<int>(zones[z].visible) : std::nullopt, n});
  }
  return j;
}

results::CanyonZoneShape zone_shape(const CanyonRun& c, const sensors::OutageZone& z) {
  const maps::NetProjection& projection = c.world.projection();
  results::CanyonZoneShape shape;
  shape.name = z.name;
  shape.effect = z.rule == sensors::ZoneRule::visible ? std::to_string(z.visible) + " satellites"
                                                      : sensors::zone_rule_name(z.rule);
  if (z.rule == sensors::ZoneRule::jammer) shape.effect += " " + format_number(z.power_db) + " dB";
  if (!z.polygon_m.empty()) shape.polygon = lat_lon(z.polygon_m, projection);
  if (z.rule == sensors::ZoneRule::jammer && z.polygon_m.empty() && z.edges.empty() && z.position_m && z.radius_m) {
    // A jammer bounded by its radius only: drawn as that circle.
    std::vector<Eigen::Vector2d> circle;
    for (int k = 0; k <= 48; ++k) {
      const double angle_rad = 2.0 * units::kPi * k / 48.0;
      circle.push_back(*z.position_m + *z.radius_m * Eigen::Vector2d(std::cos(angle_rad), std::sin(angle_rad)));
    }
    shape.polygon = lat_lon(circle, projection);
  }
  for (const std::string& e : z.edges) {
    const auto it = c.by_id.find(e);
    if (it != c.by_id.end()) shape.edges.push_back(lat_lon(it->second->shape_m, projection));
  }
  return shape;
}

// Sky plots at the worst, the best and two points in between, over at most kMaxSkyEpochs epochs.
std::vector<results::CanyonSkyPlot> sky_plots(const CanyonRun& c) {
  std::vector<std::size_t> sky_epochs;
  const std::size_t sky_stride = (c.epochs.size() + kMaxSkyEpochs - 1) / kMaxSkyEpochs;
  for (std::size_t i = 0; i < c.epochs.size(); i += sky_stride) sky_epochs.push_back(c.epochs[i]);
  std::vector<results::CanyonSkyPlot> plots;
  for (const auto& [idx, label] : sensors::sky_plot_samples(c.road)) {
    const sensors::RoadSample& x = c.road.samples[idx];
    results::CanyonSkyPlot plot;
    char where[120];
    std::snprintf(where, sizeof where, " at %.5f, %.5f (LC fix %.0f %%, %.1f received)",
                  units::rad_to_deg(x.geo.lat_rad), units::rad_to_deg(x.geo.lon_rad), 100.0 * x.survey.lc_fix_fraction,
                  x.survey.mean_received);
    plot.title = label + ": edge " + x.point.edge_id + (x.street.empty() ? "" : " (" + x.street + ")") + where;
    for (const sensors::MaskSample& m : c.survey.obstruction_mask(c.survey.antenna(x.point), units::deg_to_rad(2.0))) {
      plot.mask_deg.emplace_back(units::rad_to_deg(m.azimuth_rad), units::rad_to_deg(m.elevation_rad));
    }
    for (const std::size_t k : sky_epochs) {
      for (const sensors::SurveySatellite& sat : c.survey.satellites(x.point, c.world.sky().epoch(k))) {
        plot.satellites.push_back({sat.prn, units::rad_to_deg(sat.azimuth_rad), units::rad_to_deg(sat.elevation_rad),
                                   sensors::to_string(sat.signal), sat.system});
      }
    }
    plots.push_back(std::move(plot));
  }
  return plots;
}

results::CanyonReport canyon_report(const CanyonRun& c, const results::CanyonSummary& j) {
  const maps::NetProjection& projection = c.world.projection();
  const sensors::RoadShare& total = c.road.total;
  results::CanyonReport report;
  report.title = c.s.name;
  report.facts = {
      {"scenario", c.s.source},
      {"sampled", c.what + ", every " + format_number(c.step_m) + " m: " + std::to_string(j.points) + " points on " +
                      std::to_string(j.edges) + " edges, " + format_number(std::round(total.length_m)) + " m of road"},
      {"epochs", std::to_string(j.epochs) + " (t = " + format_number(j.first_t_s) + " .. " + format_number(j.last_t_s) +
                     " s)" + (c.epoch_note.empty() ? "" : "; " + c.epoch_note)},
      {"buildings", c.world.building_summary().empty() ? "none (open sky)" : c.world.building_summary()},
      {"road with an LC fix", pct_text(total.lc_fix_share())},
      {"road with TC aiding", pct_text(total.tc_aiding_share())},
      {"mean received satellites", format_number(std::round(100.0 * total.mean_received()) / 100.0)}};
  for (const results::CanyonSystemRow& r : j.systems) {
    report.facts.emplace_back(r.system == "combined" ? "all systems together" : r.system + " alone",
                              system_row_text(r));
  }
  // The background roads: those of the class sampled (car roads unless --all-edges).
  const maps::RoadSelection layer = c.all_edges ? maps::RoadSelection::all : maps::RoadSelection::passenger;
  for (const maps::RoadShape& r : c.roads) {
    if (maps::selected(r, layer)) report.roads.push_back(lat_lon(r.shape_m, projection));
  }
  if (const maps::BuildingMap* buildings = c.world.building_map()) {
    for (const maps::ExtrudedBuilding& b : buildings->buildings()) {
      report.buildings.push_back(lat_lon(b.footprint_xy_m, projection));
    }
  }
  for (const sensors::RoadSample& x : c.road.samples) {
    report.points.push_back({units::rad_to_deg(x.geo.lat_rad), units::rad_to_deg(x.geo.lon_rad), x.point.edge_id,
                             x.survey.mean_received, 100.0 * x.survey.lc_fix_fraction,
                             100.0 * x.survey.tc_aiding_fraction});
  }
  for (const sensors::OutageZone& z : c.survey.zones()) report.zones.push_back(zone_shape(c, z));
  report.skies = sky_plots(c);
  report.worst_edges = j.worst_edges;
  report.worst_streets = j.worst_streets;
  return report;
}

// The survey over the day: its rows, and which are the best and worst times.
struct OverDay {
  std::vector<results::CanyonOverDayRow> rows;
  std::size_t best = 0, worst = 0;
};

// The same points at start times over the start's UTC day, every step_min minutes.
OverDay over_day_survey(const CanyonRun& c, double step_min) {
  const std::vector<double> offsets = sensors::over_day_offsets(c.s.start_gps, 60.0 * step_min);
  const sensors::GnssConstellation constellation = scenarios::constellation_over(c.s, offsets.front(), offsets.back());
  const Geodetic& region = c.road.samples.front().geo;
  const double lon_deg = units::rad_to_deg(region.lon_rad);
  const std::vector<sensors::OverDayTime> times = sensors::survey_over_day(
      c.survey, c.road.samples, constellation, c.s.gnss.receiver, c.s.start_gps, offsets, region);
  OverDay out{{}, sensors::best_over_day(times), sensors::worst_over_day(times)};
  for (const sensors::OverDayTime& t : times) {
    results::CanyonOverDayRow r;
    r.offset_s = t.offset_s;
    r.utc = format_utc_iso8601(t.utc);
    r.utc_hour = t.utc_hour;
    r.solar_hour = std::fmod(t.utc_hour + lon_deg / 15.0 + 48.0, 24.0);
    r.lc_fix_share = t.lc_fix_share;
    r.tc_aiding_share = t.tc_aiding_share;
    r.mean_received = t.mean_received;
    r.open_sky_above_mask = t.open_sky_above_mask;
    r.open_sky_lc_fix_share = t.open_sky_lc_fix_share;
    r.scenario_start = t.offset_s == 0.0;
    out.rows.push_back(r);
  }
  return out;
}

void print_over_day(const OverDay& day) {
  const std::vector<results::CanyonOverDayRow>& rows = day.rows;
  const auto line = [&](const char* label, std::size_t i) {
    const results::CanyonOverDayRow& r = rows[i];
    std::cout << label << r.utc << " (solar " << format_number(std::round(10.0 * r.solar_hour) / 10.0) << " h): LC fix "
              << pct_text(r.lc_fix_share) << ", " << format_number(std::round(100.0 * r.mean_received) / 100.0)
              << " received, " << format_number(std::round(100.0 * r.open_sky_above_mask) / 100.0)
              << " above the mask in open sky\n";
  };
  std::cout << "over the day (" << rows.size() << " start times):\n";
  line("  best:  ", day.best);
  line("  worst: ", day.worst);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].scenario_start) line("  start: ", i);
  }
}

}  // namespace

int run_canyon(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav canyon",
                     "Survey a scenario's GNSS canyons: along every road for passenger cars (every edge with "
                     "--all-edges), a route or given edges, the satellites "
                     "received (LOS, NLOS), blocked and cut by outage zones, PDOP, and where a loosely coupled fix "
                     "and tightly coupled aiding are available; writes canyon.csv, canyon.json and canyon.html.");
  add_canyon_options(o);
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav canyon";
  const std::string input = required_argument(a, "input", "SCENARIO", cmd);
  const std::string out = required(a, "out", cmd);
  if (a.count("time") && a.count("span")) throw UsageError(cmd, "--time and --span exclude each other");
  if (a.count("route") + a.count("edges") + a.count("all-edges") > 1) {
    throw UsageError(cmd, "--route, --edges and --all-edges exclude each other");
  }
  const double step_m = double_in_range(a, "step", 1.0, 1000.0);
  const bool over_day = a.count("over-day") != 0;
  if (!over_day && a.count("step-min")) throw UsageError(cmd, "--step-min needs --over-day");
  const double step_min = double_in_range(a, "step-min", 1.0, 360.0);
  check_writable_folder(out, "--out");

  scenarios::Scenario s = scenarios::load_scenario(input);
  print_warnings(s.gnss.constellation.skipped);
  const CanyonRun c(std::move(s), a, step_m);
  results::CanyonSummary summary = canyon_summary(c);
  results::CanyonReport report = canyon_report(c, summary);
  OverDay day;
  if (over_day) {
    day = over_day_survey(c, step_min);
    summary.over_day_step_min = step_min;
    summary.over_day = day.rows;
    report.over_day = day.rows;
  }
  StagedDirectory dir(out, "--out");
  write_file_atomically(dir.file("canyon.csv"), results::canyon_csv(point_rows(c)));
  write_file_atomically(dir.file("canyon.json"), results::canyon_json(summary).dump(2) + "\n");
  write_file_atomically(dir.file("canyon.html"), results::canyon_report_html(report));
  if (over_day) write_file_atomically(dir.file("canyon_over_day.csv"), results::canyon_over_day_csv(summary.over_day));
  dir.commit();
  const sensors::RoadShare& total = c.road.total;
  if (const maps::BuildingLoadReport* r = c.world.building_load_report()) std::cout << building_report_text(*r, "  ");
  std::cout << summary.points << " points on " << summary.edges << " edges ("
            << format_number(std::round(total.length_m)) << " m of road), " << summary.epochs << " epoch"
            << (summary.epochs == 1 ? "" : "s") << "\n";
  std::cout << "road with an LC fix: " << pct_text(total.lc_fix_share())
            << ", with TC aiding: " << pct_text(total.tc_aiding_share()) << "\n";
  for (const results::CanyonSystemRow& r : summary.systems) {
    std::cout << "  " << (r.system == "combined" ? "all systems together" : r.system + " alone") << ": "
              << system_row_text(r) << "\n";
  }
  if (over_day) print_over_day(day);
  std::cout << "report: " << (std::filesystem::path(dir.final_path()) / "canyon.html").string() << "\n";
  return 0;
}

}  // namespace sumonav::cli
