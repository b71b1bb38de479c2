// sumonav canyon: where a scenario's canyons are. Samples the roads (every edge, a route's
// edges or a list), classifies every satellite above the mask at each sample and epoch (LOS,
// NLOS, blocked, cut by an outage zone), and writes canyon.csv, canyon.json and canyon.html
// (docs/canyon.md).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_polygons.hpp"
#include "sumonav/maps/road_shapes.hpp"
#include "sumonav/maps/route_edges.hpp"
#include "sumonav/results/canyon_report.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sensors/canyon_survey.hpp"
#include "sumonav/sim/route_validation.hpp"
#include "sumonav/study/scenario_world.hpp"

namespace sumonav::cli {
namespace {

constexpr std::size_t kMaxEpochs = 3600;
constexpr std::size_t kMaxSkyEpochs = 120;  // epochs drawn per sky plot
constexpr std::size_t kWorstEdges = 10;

struct Sample {
  sensors::SurveyPoint point;
  double length_m = 0.0;  // road length the sample stands for
  Geodetic geo;
  sensors::PointSurvey survey;
};

double parse_double(const std::string& text, const std::string& option) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty() || !std::isfinite(v)) {
    throw ConfigError(option, "'" + text + "' is not a number");
  }
  return v;
}

// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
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
      throw ConfigError("--span", "'" + text + "' is not within the scenario's 0:" + format_number(duration_s) +
                                      " s with A <= B");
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
    throw ConfigError("--time", format_number(t) + " s is outside the scenario's 0.." + format_number(duration_s) + " s");
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < sky.epochs(); ++k) {
    if (std::abs(sky.epoch(k).t_s - t) < std::abs(sky.epoch(best).t_s - t)) best = k;
  }
  out.push_back(best);
  return out;
}

// Samples at the middle of n equal pieces of a polyline, n = max(1, round(length / step)).
void sample_shape(const maps::RoadShape& road, double step_m, std::vector<Sample>& out) {
  std::vector<double> cumulative{0.0};
  for (std::size_t i = 1; i < road.shape_m.size(); ++i) {
    cumulative.push_back(cumulative.back() + (road.shape_m[i] - road.shape_m[i - 1]).norm());
  }
  const double length = cumulative.back();
  if (!(length > 0.0)) return;
  const auto n = static_cast<std::size_t>(std::max(1.0, std::round(length / step_m)));
  std::size_t seg = 1;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = (static_cast<double>(k) + 0.5) * length / static_cast<double>(n);
    while (seg + 1 < cumulative.size() && cumulative[seg] < s) ++seg;
    const double piece = cumulative[seg] - cumulative[seg - 1];
    const double f = piece > 0.0 ? (s - cumulative[seg - 1]) / piece : 0.0;
    Sample x;
    x.point.edge_id = road.edge_id;
    x.point.xy_m = road.shape_m[seg - 1] + f * (road.shape_m[seg] - road.shape_m[seg - 1]);
    x.length_m = length / static_cast<double>(n);
    out.push_back(std::move(x));
  }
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
    ids = known;
    what = "every edge";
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

}  // namespace

int run_canyon(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav canyon",
                     "Survey a scenario's GNSS canyons: along every edge, a route or given edges, the satellites "
                     "received (LOS, NLOS), blocked and cut by outage zones, PDOP, and where a loosely coupled fix "
                     "and tightly coupled aiding are available; writes canyon.csv, canyon.json and canyon.html.");
  o.add_options()
    ("input", "scenario (.yaml)", cxxopts::value<std::string>())
    ("time", "one epoch at this scenario time [s] (default 0)", cxxopts::value<std::string>())
    ("span", "every GNSS epoch in A:B [s] (at most 3600, thinned evenly beyond)", cxxopts::value<std::string>())
    ("route", "sample this route's edges: a <route id> or a <vehicle>/<flow> id of the route files",
     cxxopts::value<std::string>())
    ("edges", "sample these edges (comma-separated ids)", cxxopts::value<std::string>())
    ("step", "sample spacing along the roads [m], 1..1000", cxxopts::value<std::string>()->default_value("25"))
    ("out", "output folder (must not exist, or be empty)", cxxopts::value<std::string>())
    ("h,help", "show this help");
  o.parse_positional({"input"});
  o.positional_help("SCENARIO");
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav canyon";
  const std::string input = required(a, "input", cmd);
  const std::string out = required(a, "out", cmd);
  if (a.count("time") && a.count("span")) throw UsageError(cmd, "--time and --span exclude each other");
  if (a.count("route") && a.count("edges")) throw UsageError(cmd, "--route and --edges exclude each other");
  const double step_m = double_in_range(a, "step", 1.0, 1000.0);
  check_writable_folder(out, "--out");

  const scenarios::Scenario s = scenarios::load_scenario(input);
  const study::ScenarioWorld env(s, {});
  const sim::SensorSuite suite = env.suite(s);
  const maps::NetProjection& projection = env.projection();
  const sensors::SatelliteSky& sky = env.sky();
  if (sky.epochs() == 0) throw DataError(input, "the scenario has no GNSS epoch");
  std::string epoch_note;
  const std::vector<std::size_t> epochs = epochs_of(a, sky, s.duration_s, epoch_note);

  const std::vector<maps::RoadShape> roads = maps::read_road_shapes(env.net_file());
  std::map<std::string, const maps::RoadShape*> by_id;
  for (const maps::RoadShape& r : roads) by_id.emplace(r.edge_id, &r);
  std::string what;
  const std::vector<std::string> edges = selected_edges(a, s, by_id, roads, what);

  std::vector<Sample> samples;
  for (const std::string& id : edges) sample_shape(*by_id.at(id), step_m, samples);
  if (samples.empty()) throw DataError(what, "no road length to sample");

  const sensors::CanyonSurvey survey(projection, *suite.canyon, s.gnss.receiver, s.outage_zones);
  for (Sample& x : samples) {
    x.geo = projection.to_geodetic(x.point.xy_m.x(), x.point.xy_m.y(), 0.0);
    x.survey = survey.point(x.point, sky, epochs);
  }

  // Aggregates, weighted by the road length each sample stands for.
  double total_m = 0.0, lc_m = 0.0, tc_m = 0.0, received_m = 0.0;
  struct EdgeAgg {
    double length_m = 0.0, lc_m = 0.0, tc_m = 0.0, received_m = 0.0;
    int points = 0;
  };
  std::map<std::string, EdgeAgg> per_edge;
  for (const Sample& x : samples) {
    total_m += x.length_m;
    lc_m += x.length_m * x.survey.lc_fix_fraction;
    tc_m += x.length_m * x.survey.tc_aiding_fraction;
    received_m += x.length_m * x.survey.mean_received;
    EdgeAgg& e = per_edge[x.point.edge_id];
    e.length_m += x.length_m;
    e.lc_m += x.length_m * x.survey.lc_fix_fraction;
    e.tc_m += x.length_m * x.survey.tc_aiding_fraction;
    e.received_m += x.length_m * x.survey.mean_received;
    ++e.points;
  }
  std::vector<results::CanyonEdgeRow> edge_rows;
  for (const std::string& id : edges) {
    const auto it = per_edge.find(id);
    if (it == per_edge.end()) continue;
    const EdgeAgg& e = it->second;
    edge_rows.push_back({id, e.length_m, e.points, e.received_m / e.length_m, 100.0 * e.lc_m / e.length_m,
                         100.0 * e.tc_m / e.length_m});
  }
  std::stable_sort(edge_rows.begin(), edge_rows.end(), [](const results::CanyonEdgeRow& x, const results::CanyonEdgeRow& y) {
    if (x.lc_fix_pct != y.lc_fix_pct) return x.lc_fix_pct < y.lc_fix_pct;
    return x.mean_received < y.mean_received;
  });
  if (edge_rows.size() > kWorstEdges) edge_rows.resize(kWorstEdges);

  const std::vector<sensors::OutageZone>& zones = survey.zones();
  const auto zone_name = [&](int z) { return z >= 0 ? zones[static_cast<std::size_t>(z)].name : std::string(); };

  // canyon.csv
  std::string csv = "edge,x_m,y_m,lat_deg,lon_deg,los,nlos,blocked,outage,received,pdop,lc_fix_pct,tc_aiding_pct,"
                    "inside_building,in_zone\n";
  for (const Sample& x : samples) {
    const sensors::PointSurvey& p = x.survey;
    csv += csv_field(x.point.edge_id);
    for (const double v : {x.point.xy_m.x(), x.point.xy_m.y(), units::rad_to_deg(x.geo.lat_rad),
                           units::rad_to_deg(x.geo.lon_rad), p.mean_los, p.mean_nlos, p.mean_blocked, p.mean_outage,
                           p.mean_received}) {
      csv += ',' + format_number(v);
    }
    csv += ',' + (std::isfinite(p.median_pdop) ? format_number(p.median_pdop) : std::string());
    csv += ',' + format_number(100.0 * p.lc_fix_fraction) + ',' + format_number(100.0 * p.tc_aiding_fraction);
    csv += std::string(",") + (p.inside_building ? "1" : "0") + ',' + csv_field(zone_name(p.zone)) + '\n';
  }

  // canyon.json
  const double t_first = sky.epoch(epochs.front()).t_s;
  const double t_last = sky.epoch(epochs.back()).t_s;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.source;
  j["sampled"] = what;
  j["step_m"] = step_m;
  j["epochs"] = {{"count", epochs.size()}, {"first_t_s", t_first}, {"last_t_s", t_last}};
  if (!epoch_note.empty()) j["epochs"]["note"] = epoch_note;
  j["receiver"] = {{"mask_deg", units::rad_to_deg(s.gnss.receiver.mask_rad)},
                   {"antenna_height_m", s.gnss.receiver.antenna_height_m},
                   {"nlos", s.gnss.receiver.nlos == sensors::NlosMode::reflect ? "reflect" : "drop"},
                   {"max_reflection_distance_m", s.gnss.receiver.max_reflection_distance_m},
                   {"max_pdop", s.gnss.receiver.max_pdop}};
  j["buildings"] = env.building_report();
  j["points"] = samples.size();
  j["edges"] = edges.size();
  j["road_length_m"] = total_m;
  j["lc_fix_share"] = lc_m / total_m;
  j["tc_aiding_share"] = tc_m / total_m;
  j["mean_received"] = received_m / total_m;
  nlohmann::json worst = nlohmann::json::array();
  for (const results::CanyonEdgeRow& e : edge_rows) {
    worst.push_back({{"edge", e.edge}, {"length_m", e.length_m}, {"points", e.points}, {"mean_received", e.mean_received},
                     {"lc_fix_pct", e.lc_fix_pct}, {"tc_aiding_pct", e.tc_aiding_pct}});
  }
  j["worst_edges"] = worst;
  nlohmann::json zone_json = nlohmann::json::array();
  for (std::size_t z = 0; z < zones.size(); ++z) {
    int n = 0;
    for (const Sample& x : samples) n += x.survey.zone == static_cast<int>(z) ? 1 : 0;
    zone_json.push_back({{"name", zones[z].name},
                         {"rule", sensors::zone_rule_name(zones[z].rule)},
                         {"visible", zones[z].visible == sensors::kNoVisibleLimit ? nlohmann::json(nullptr)
                                                                                   : nlohmann::json(zones[z].visible)},
                         {"points", n}});
  }
  j["zones"] = zone_json;
  j["geometry_only"] = "C/N0 and the tracking threshold are not modelled; study windows are not applied";

  // canyon.html
  results::CanyonReport report;
  report.title = s.name;
  report.facts = {{"scenario", s.source},
                  {"sampled", what + ", every " + format_number(step_m) + " m: " + std::to_string(samples.size()) +
                                  " points on " + std::to_string(edges.size()) + " edges, " +
                                  format_number(std::round(total_m)) + " m of road"},
                  {"epochs", std::to_string(epochs.size()) + " (t = " + format_number(t_first) + " .. " +
                                 format_number(t_last) + " s)" + (epoch_note.empty() ? "" : "; " + epoch_note)},
                  {"buildings", env.building_summary().empty() ? "none (open sky)" : env.building_summary()},
                  {"road with an LC fix", pct_text(lc_m / total_m)},
                  {"road with TC aiding", pct_text(tc_m / total_m)},
                  {"mean received satellites", format_number(std::round(100.0 * received_m / total_m) / 100.0)}};
  for (const maps::RoadShape& r : roads) report.roads.push_back(lat_lon(r.shape_m, projection));
  if (!s.buildings.empty() && s.gnss.canyon) {
    maps::BuildingReadOptions options;
    options.projection = &projection;
    for (const maps::ExtrudedBuilding& b : maps::read_building_polygons(s.buildings, options).buildings) {
      report.buildings.push_back(lat_lon(b.footprint_xy_m, projection));
    }
  }
  for (const Sample& x : samples) {
    report.points.push_back({units::rad_to_deg(x.geo.lat_rad), units::rad_to_deg(x.geo.lon_rad), x.point.edge_id,
                             x.survey.mean_received, 100.0 * x.survey.lc_fix_fraction,
                             100.0 * x.survey.tc_aiding_fraction});
  }
  for (const sensors::OutageZone& z : zones) {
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
      const auto it = by_id.find(e);
      if (it != by_id.end()) shape.edges.push_back(lat_lon(it->second->shape_m, projection));
    }
    report.zones.push_back(std::move(shape));
  }
  // Sky plots: the worst, the best and two in between by LC fix share (then received).
  std::vector<std::size_t> order(samples.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const sensors::PointSurvey& p = samples[x].survey;
    const sensors::PointSurvey& q = samples[y].survey;
    if (p.lc_fix_fraction != q.lc_fix_fraction) return p.lc_fix_fraction < q.lc_fix_fraction;
    return p.mean_received < q.mean_received;
  });
  std::vector<std::pair<std::size_t, std::string>> chosen;
  const std::size_t last = order.size() - 1;
  for (const auto& [pos, label] : std::vector<std::pair<std::size_t, std::string>>{
           {0, "worst"}, {last / 3, "between"}, {(2 * last) / 3, "between"}, {last, "best"}}) {
    const std::size_t idx = order[pos];
    bool dup = false;
    for (const auto& c : chosen) dup = dup || c.first == idx;
    if (!dup) chosen.emplace_back(idx, label);
  }
  std::vector<std::size_t> sky_epochs;
  const std::size_t sky_stride = (epochs.size() + kMaxSkyEpochs - 1) / kMaxSkyEpochs;
  for (std::size_t i = 0; i < epochs.size(); i += sky_stride) sky_epochs.push_back(epochs[i]);
  for (const auto& [idx, label] : chosen) {
    const Sample& x = samples[idx];
    results::CanyonSkyPlot plot;
    char where[160];
    std::snprintf(where, sizeof where, "%s: edge %s at %.5f, %.5f (LC fix %.0f %%, %.1f received)", label.c_str(),
                  x.point.edge_id.c_str(), units::rad_to_deg(x.geo.lat_rad), units::rad_to_deg(x.geo.lon_rad),
                  100.0 * x.survey.lc_fix_fraction, x.survey.mean_received);
    plot.title = where;
    for (const sensors::MaskSample& m : survey.obstruction_mask(survey.antenna(x.point), units::deg_to_rad(2.0))) {
      plot.mask_deg.emplace_back(units::rad_to_deg(m.azimuth_rad), units::rad_to_deg(m.elevation_rad));
    }
    for (const std::size_t k : sky_epochs) {
      for (const sensors::SurveySatellite& sat : survey.satellites(x.point, sky.epoch(k))) {
        plot.satellites.push_back({sat.prn, units::rad_to_deg(sat.azimuth_rad), units::rad_to_deg(sat.elevation_rad),
                                   sensors::to_string(sat.signal)});
      }
    }
    report.skies.push_back(std::move(plot));
  }
  report.worst_edges = edge_rows;

  StagedDirectory dir(out, "--out");
  write_file_atomically(dir.file("canyon.csv"), csv);
  write_file_atomically(dir.file("canyon.json"), j.dump(2) + "\n");
  write_file_atomically(dir.file("canyon.html"), results::canyon_report_html(report));
  dir.commit();
  std::cout << samples.size() << " points on " << edges.size() << " edges (" << format_number(std::round(total_m))
            << " m of road), " << epochs.size() << " epoch" << (epochs.size() == 1 ? "" : "s") << "\n";
  std::cout << "road with an LC fix: " << pct_text(lc_m / total_m) << ", with TC aiding: " << pct_text(tc_m / total_m)
            << "\n";
  std::cout << "report: " << (std::filesystem::path(dir.final_path()) / "canyon.html").string() << "\n";
  return 0;
}

}  // namespace sumonav::cli
