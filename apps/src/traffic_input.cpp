#include "traffic_input.hpp"

#include <filesystem>

#include "sumonav/core/errors.hpp"

namespace sumonav::cli {

TrafficInput traffic_input(const std::string& path, const std::vector<std::string>& vehicles,
                           double duration_s) {
  TrafficInput in;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    const scenarios::Scenario s = scenarios::load_scenario(path);
    in.sumo = s.traffic;
    in.equipped = s.equipped;
    in.truth = s.truth;
    in.seed = s.seed;
    in.name = s.name;
  } else if (ext == ".sumocfg") {
    if (!std::filesystem::is_regular_file(path)) {
      throw ConfigError(path, "SUMO configuration file does not exist");
    }
    in.sumo.sumocfg = path;
    sim::adopt_sumocfg_settings(in.sumo);
    in.name = std::filesystem::path(path).stem().string();
  } else {
    throw ConfigError(path, "expected a scenario (.yaml, .yml) or a SUMO configuration (.sumocfg)");
  }
  if (!vehicles.empty()) {
    in.equipped.vehicles = vehicles;
    in.equipped.random = 0;
  }
  if (duration_s > 0.0) in.sumo.end_s = in.sumo.begin_s + duration_s;
  return in;
}

}  // namespace sumonav::cli
