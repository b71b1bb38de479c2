#pragma once
// The Kingston map's three test routes driven by SUMO with the map's full background traffic:
// the tracks of the test vehicles, collected as the pipeline collects them.

#include <map>
#include <string>
#include <vector>

#include "sumonav/sim/sumo_simulation.hpp"
#include "sumonav/sim/track_collector.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim::test {

inline const std::vector<std::string>& kingston_test_routes() {
  static const std::vector<std::string> routes = {"rmc-downtown-loop", "highway-run", "west-end-arterials"};
  return routes;
}

/// The tracks of kingston_test_routes(), keyed by vehicle id.
inline std::map<std::string, VehicleTrack> kingston_test_tracks() {
  SumoConfig c;
  c.sumocfg = std::string(SUMONAV_MAPS_DIR) + "/kingston/kingston.sumocfg";
  c.only_vehicles = kingston_test_routes();
  SumoSimulation sim(c);
  std::map<std::string, VehicleTrack> tracks;
  TrackCollector collector(kingston_test_routes(), 0, 42,
                           [&](VehicleTrack&& t) { tracks[t.vehicle_id] = std::move(t); });
  TrafficStep step;
  while (sim.step(step)) collector.add(step);
  collector.finish();
  return tracks;
}

}  // namespace sumonav::sim::test
