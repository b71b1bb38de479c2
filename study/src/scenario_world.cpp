#include "sumonav/study/scenario_world.hpp"

#include "sumonav/core/rng.hpp"
#include "sumonav/maps/building_sources.hpp"
#include "sumonav/maps/net_location.hpp"
#include "sumonav/maps/road_shapes.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/sim/sumo_simulation.hpp"

namespace sumonav::study {
namespace {

// The scenario's area: the middle of the network's converted boundary.
Geodetic region_centre(const std::string& net_file, const maps::NetProjection& projection) {
  const maps::NetLocation loc = maps::read_net_location(net_file);
  const double x = 0.5 * (loc.conv_boundary_m[0] + loc.conv_boundary_m[2]);
  const double y = 0.5 * (loc.conv_boundary_m[1] + loc.conv_boundary_m[3]);
  return projection.to_geodetic(x, y, 0.0);
}

}  // namespace

maps::BuildingFile read_scenario_buildings(const scenarios::Scenario& s, const maps::NetProjection& projection) {
  maps::BuildingReadOptions options = s.building_rules;
  options.projection = &projection;
  return maps::read_buildings(s.buildings, options);
}

nlohmann::json building_report_json(const maps::BuildingLoadReport& r, const maps::BuildingReadOptions& rules) {
  nlohmann::json lines = nlohmann::json::object();
  for (const maps::BuildingReportLine& line : maps::report_lines(r)) {
    lines[line.key] = {{"count", line.ids.size()}, {"meaning", line.meaning}, {"ids", line.ids}};
  }
  return {{"file", r.source},
          {"footprints_read", r.polys_read},
          {"buildings", r.buildings_kept},
          {"missing_height", r.missing_height.size()},
          {"zero_area_dropped", r.zero_area.size()},
          {"self_intersecting", r.self_intersecting.size()},
          {"unusable_height", r.unusable_height.size()},
          {"holes_ignored", r.holes_ignored.size()},
          {"height_rules",
           {{"default_height_m", rules.default_height_m},
            {"height_per_level_m", rules.level_height_m},
            {"type_heights_m", rules.type_heights_m}}},
          {"report", lines}};
}

ScenarioWorld::ScenarioWorld(const scenarios::Scenario& s, std::vector<sensors::Outage> windows)
    : net_file_(sim::resolved_net_file(s.traffic)),
      projection_(maps::NetProjection::from_net_file(net_file_, s.traffic.origin)),
      building_report_(nullptr) {
  if (!s.buildings.empty() && s.gnss.canyon) {
    maps::BuildingFile file = read_scenario_buildings(s, projection_);
    const maps::BuildingLoadReport& r = file.report;
    building_report_ = building_report_json(r, s.building_rules);
    building_summary_ = "buildings: " + std::to_string(r.buildings_kept) + " from " + s.buildings;
    const auto add = [&](std::size_t n, const std::string& what) {
      if (n > 0) building_summary_ += ", " + std::to_string(n) + " " + what;
    };
    add(r.missing_height.size(), "without a height (default used)");
    add(r.underground.size(), "underground skipped");
    add(r.outlines_replaced.size(), "outlines replaced by their parts");
    add(r.zero_area.size(), "zero-area footprints dropped");
    add(r.unusable_height.size(), "unusable height values (next rule used)");
    add(r.holes_ignored.size(), "with courtyards ignored");
    add(r.self_intersecting.size(), "self-intersecting kept");
    building_load_ = std::move(file.report);
    buildings_ = std::make_unique<maps::BuildingMap>(std::move(file.buildings));
  }
  canyon_ = std::make_unique<sensors::CanyonVisibility>(projection_, buildings_.get());
  outages_ = std::make_unique<sensors::OutageSchedule>(std::move(windows), s.outage_zones, s.seed, s.source);
  sky_ = std::make_unique<sensors::SatelliteSky>(s.gnss.constellation, s.gnss.receiver, s.start_gps, s.duration_s,
                                                 region_centre(net_file_, projection_), seeds::gnss_space(s.seed));
}

sim::SensorSuite ScenarioWorld::suite(const scenarios::Scenario& s) const {
  sim::SensorSuite suite;
  suite.imu = s.sensors.imu;
  suite.odometer = s.sensors.odometer;
  suite.gnss = s.gnss.receiver;
  suite.sky = sky_.get();
  suite.canyon = canyon_.get();
  suite.outages = outages_.get();
  suite.seed = s.seed;
  return suite;
}

namespace {

results::RoadLine lat_lon_line(const std::vector<Eigen::Vector2d>& xy_m, const maps::NetProjection& projection) {
  results::RoadLine line;
  for (const Eigen::Vector2d& p : xy_m) {
    const Geodetic g = projection.to_geodetic(p.x(), p.y(), 0.0);
    line.lat_lon_deg.emplace_back(units::rad_to_deg(g.lat_rad), units::rad_to_deg(g.lon_rad));
  }
  return line;
}

}  // namespace

std::vector<results::RoadLine> scenario_road_lines(const scenarios::Scenario& s) {
  const std::string net_file = sim::resolved_net_file(s.traffic);
  const maps::NetProjection projection = maps::NetProjection::from_net_file(net_file, s.traffic.origin);
  std::vector<results::RoadLine> out;
  for (const maps::RoadShape& r : maps::read_road_shapes(net_file)) out.push_back(lat_lon_line(r.shape_m, projection));
  return out;
}

std::vector<results::RoadLine> scenario_building_outlines(const scenarios::Scenario& s) {
  std::vector<results::RoadLine> out;
  if (s.buildings.empty()) return out;
  const std::string net_file = sim::resolved_net_file(s.traffic);
  const maps::NetProjection projection = maps::NetProjection::from_net_file(net_file, s.traffic.origin);
  for (const maps::ExtrudedBuilding& b : read_scenario_buildings(s, projection).buildings) {
    out.push_back(lat_lon_line(b.footprint_xy_m, projection));
  }
  return out;
}

}  // namespace sumonav::study
