#include "traffic_input.hpp"

#include <filesystem>
#include <memory>

#include "cli_support.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/sim/sumo_simulation.hpp"
#include "sumonav/sim/sumo_traci_simulation.hpp"
#include "sumonav/sim/track_collector.hpp"
#include "sumonav/sim/traffic_recording.hpp"

namespace sumonav::cli {

TrafficInput traffic_input(const scenarios::Scenario& s, const std::vector<std::string>& vehicles) {
  TrafficInput in;
  in.sumo = s.traffic;
  in.equipped = s.equipped;
  in.truth = s.truth;
  in.seed = s.seed;
  in.name = s.name;
  if (!vehicles.empty()) {
    in.equipped.vehicles = vehicles;
    in.equipped.random = 0;
  }
  return in;
}

TrafficInput traffic_input(const std::string& path, const std::vector<std::string>& vehicles,
                           double duration_s) {
  TrafficInput in;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    in = traffic_input(scenarios::load_scenario(path), vehicles);
  } else if (ext == ".sumocfg") {
    if (!std::filesystem::is_regular_file(path)) {
      throw ConfigError(path, "SUMO configuration file does not exist");
    }
    in.sumo.sumocfg = path;
    sim::adopt_sumocfg_settings(in.sumo);
    in.name = std::filesystem::path(path).stem().string();
    if (!vehicles.empty()) in.equipped.vehicles = vehicles;
  } else {
    throw ConfigError(path, "expected a scenario (.yaml, .yml) or a SUMO configuration (.sumocfg)");
  }
  if (duration_s > 0.0) in.sumo.end_s = in.sumo.begin_s + duration_s;
  return in;
}

void add_source_options(cxxopts::Options& o) {
  o.add_options()
    ("replay", "take the traffic from this recording (sumonav record) instead of running SUMO",
     cxxopts::value<std::string>())
    ("traci-port", "read a SUMO or sumo-gui already running with --remote-port P (TraCI) instead "
     "of embedding SUMO; it must run the same scenario", cxxopts::value<std::string>())
    ("traci-host", "host of --traci-port (loopback)", cxxopts::value<std::string>()->default_value("localhost"))
    ("launch", "start this SUMO binary (e.g. sumo-gui, to watch the fleet) and read it over TraCI",
     cxxopts::value<std::string>());
}

SourceChoice source_choice(const cxxopts::ParseResult& a, const std::string& command) {
  SourceChoice choice;
  if (a.count("replay")) choice.replay = a["replay"].as<std::string>();
  if (a.count("traci-port")) choice.traci_port = static_cast<int>(int_in_range(a, "traci-port", 1, 65535));
  choice.traci_host = a["traci-host"].as<std::string>();
  if (a.count("launch")) choice.launch = a["launch"].as<std::string>();
  if ((choice.replay.empty() ? 0 : 1) + (choice.traci_port > 0 ? 1 : 0) + (choice.launch.empty() ? 0 : 1) > 1) {
    throw UsageError(command, "give at most one of --replay, --traci-port and --launch");
  }
  return choice;
}

namespace {

// SUMO reads only the equipped vehicles' states (the collector decides at departure), which
// keeps the adapter's cost small; a replay delivers what was recorded.
std::unique_ptr<sim::TrafficSource> open_source(const TrafficInput& in, const SourceChoice& choice,
                                                sim::TrackCollector& collector) {
  if (!choice.replay.empty()) return std::make_unique<sim::TrafficReplay>(choice.replay);
  const auto equips = [&collector](const std::string& id) { return collector.equips(id); };
  if (choice.traci_port > 0) {
    auto traci = std::make_unique<sim::SumoTraciSimulation>(in.sumo, choice.traci_port, choice.traci_host);
    traci->select(equips);
    return traci;
  }
  if (!choice.launch.empty()) {
    auto traci = sim::SumoTraciSimulation::launch(in.sumo, choice.launch);
    traci->select(equips);
    return traci;
  }
  auto sumo = std::make_unique<sim::SumoSimulation>(in.sumo);
  sumo->select(equips);
  return sumo;
}

}  // namespace

void run_traffic(const TrafficInput& in, const SourceChoice& choice, const std::string& input,
                 const std::function<void(sim::VehicleTrack&&)>& sink,
                 const std::function<void(double t_s)>& on_step) {
  sim::TrackCollector collector(in.equipped.vehicles, in.equipped.random, in.seed, sink);
  std::unique_ptr<sim::TrafficSource> source = open_source(in, choice, collector);
  sim::TrafficStep step;
  const double end_s = in.sumo.end_s;  // a replay runs as long as its recording unless cut here
  while (source->step(step)) {
    if (end_s >= 0.0 && step.t_s > end_s + 1e-9) break;
    collector.add(step);
    if (on_step) on_step(step.t_s);
  }
  collector.finish();
  const std::vector<std::string> missing = collector.missing_named();
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw DataError(input, "these equipped vehicles never appeared in the traffic: " + list);
  }
}

}  // namespace sumonav::cli
