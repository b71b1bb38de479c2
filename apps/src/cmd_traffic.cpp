// sumonav truth | record: SUMO-driven truth trajectories, and traffic recordings.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sim/sumo_simulation.hpp"
#include "sumonav/sim/sumo_traci_simulation.hpp"
#include "sumonav/sim/track_collector.hpp"
#include "sumonav/sim/traffic_recording.hpp"
#include "sumonav/sim/truth_builder.hpp"
#include "source_options.hpp"
#include "sumonav/study/traffic_input.hpp"
#include "truth_csv.hpp"

namespace sumonav::cli {
namespace {

using units::rad_to_deg;

// The arguments `truth` and `record` share: the input, --out, --vehicles and --duration.
struct CommonArgs {
  std::string input;
  std::string out;
  std::vector<std::string> vehicles;
  double duration_s = 0.0;
};

void add_common_options(cxxopts::Options& o, const std::string& out_help, const std::string& vehicles_help) {
  // clang-format off
  o.add_options()
    ("input", "scenario (.yaml) or SUMO configuration (.sumocfg)", cxxopts::value<std::string>())
    ("out", out_help, cxxopts::value<std::string>())
    ("vehicles", vehicles_help, cxxopts::value<std::string>())
    ("duration", "simulated seconds to run (default: the scenario's, or until the traffic ends)",
     cxxopts::value<std::string>())
    ("h,help", "show this help");
  // clang-format on
  o.parse_positional({"input"});
  o.positional_help("SCENARIO_OR_SUMOCFG");
}

CommonArgs common_args(const cxxopts::ParseResult& a, const std::string& cmd) {
  CommonArgs c;
  c.input = required_argument(a, "input", "SCENARIO_OR_SUMOCFG", cmd);
  c.out = required(a, "out", cmd);
  if (a.count("vehicles")) c.vehicles = parse_name_list(a["vehicles"].as<std::string>(), "vehicles", cmd);
  if (a.count("duration")) c.duration_s = double_in_range(a, "duration", 1.0, 30.0 * 86400.0);
  return c;
}

}  // namespace

int run_truth(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav truth",
                     "Run the traffic (SUMO, or a recording) and write the exact truth trajectory of "
                     "every equipped vehicle: truth_<id>.csv (units in the header) and tracks.geojson.");
  add_common_options(o, "output folder (must not exist, or be empty)",
                     "equip these vehicles (comma-separated ids) instead of the scenario's");
  // clang-format off
  o.add_options()("rate", "truth rate [Hz]", cxxopts::value<std::string>());
  // clang-format on
  add_source_options(o);
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav truth";
  const CommonArgs c = common_args(a, cmd);
  const std::string& input = c.input;
  const std::string& out = c.out;
  study::TrafficInput in = study::traffic_input(input, c.vehicles, c.duration_s);
  if (in.equipped.vehicles.empty() && in.equipped.random == 0) {
    throw UsageError(cmd, "no vehicle to follow: give --vehicles ID,... (a .sumocfg names none)");
  }
  if (a.count("rate")) in.truth.rate_hz = double_in_range(a, "rate", 1.0, 1000.0);
  const study::SourceChoice choice = source_choice(a, cmd);
  StagedDirectory dir(out, "--out");

  nlohmann::json features = nlohmann::json::array();
  std::set<std::string> used_files;
  sim::TruthExtremes worst;
  int written = 0;
  char line[512];
  std::cout << "truth of " << in.name << " at " << in.truth.rate_hz << " Hz:\n";
  study::run_traffic(in, choice, input, [&](sim::VehicleTrack&& track) {
    const sim::TruthTrajectory truth(track, in.truth);
    const sim::TruthExtremes e = truth.extremes();
    const std::string file = unique_file_name(used_files, "truth_", track.vehicle_id, ".csv");
    nlohmann::json coords = write_truth(truth, in.truth.rate_hz, dir.file(file));
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", coords}}},
                        {"properties",
                         {{"vehicle", track.vehicle_id},
                          {"kind", "truth"},
                          {"start_s", truth.start_s()},
                          {"end_s", truth.end_s()},
                          {"file", file},
                          {"max_speed_mps", e.max_speed_mps},
                          {"max_lateral_accel_mps2", e.max_lateral_accel_mps2},
                          {"max_longitudinal_accel_mps2", e.max_longitudinal_accel_mps2},
                          {"max_yaw_rate_dps", rad_to_deg(e.max_yaw_rate_radps)},
                          {"max_path_deviation_m", e.max_path_deviation_m}}}});
    std::snprintf(line, sizeof line,
                  "  %-24s %8.1f-%8.1f s  max speed %5.1f m/s, lateral %4.2f m/s^2, longitudinal %4.2f "
                  "m/s^2, yaw rate %5.1f deg/s, path deviation %4.2f m\n",
                  track.vehicle_id.c_str(), truth.start_s(), truth.end_s(), e.max_speed_mps, e.max_lateral_accel_mps2,
                  e.max_longitudinal_accel_mps2, rad_to_deg(e.max_yaw_rate_radps), e.max_path_deviation_m);
    std::cout << line;
    worst.max_speed_mps = std::max(worst.max_speed_mps, e.max_speed_mps);
    worst.max_lateral_accel_mps2 = std::max(worst.max_lateral_accel_mps2, e.max_lateral_accel_mps2);
    worst.max_longitudinal_accel_mps2 = std::max(worst.max_longitudinal_accel_mps2, e.max_longitudinal_accel_mps2);
    worst.max_yaw_rate_radps = std::max(worst.max_yaw_rate_radps, e.max_yaw_rate_radps);
    worst.max_path_deviation_m = std::max(worst.max_path_deviation_m, e.max_path_deviation_m);
    ++written;
  });
  const nlohmann::json geo = {{"type", "FeatureCollection"}, {"features", features}};
  write_file_atomically(dir.file("tracks.geojson"), geo.dump() + "\n");
  dir.commit();
  std::snprintf(line, sizeof line,
                "%d truth trajectories in %s; maxima: speed %.1f m/s, lateral accel %.2f m/s^2, "
                "longitudinal accel %.2f m/s^2, yaw rate %.1f deg/s, path deviation %.2f m\n",
                written, dir.final_path().c_str(), worst.max_speed_mps, worst.max_lateral_accel_mps2,
                worst.max_longitudinal_accel_mps2, rad_to_deg(worst.max_yaw_rate_radps), worst.max_path_deviation_m);
  std::cout << line;
  return 0;
}

int run_record(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav record",
                     "Run SUMO and record the per-vehicle states into a compact file that "
                     "'sumonav truth --replay' (and later runs) replay without SUMO, bit for bit.");
  add_common_options(o, "recording file to write", "record only these vehicles (default: every vehicle)");
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const CommonArgs c = common_args(a, "sumonav record");
  const std::string& out = c.out;
  study::TrafficInput in = study::traffic_input(c.input, {}, c.duration_s);
  in.sumo.only_vehicles = c.vehicles;
  check_writable_target(out, "--out");
  sim::SumoSimulation sim(in.sumo);
  sim.skip_geodetic();
  sim::TrafficRecorder rec(out, sim.step_length_s(), sim.projection());
  sim::TrafficStep step;
  std::size_t vehicle_steps = 0;
  while (sim.step(step)) {
    rec.record(step);
    vehicle_steps += step.vehicles.size();
  }
  rec.finish();
  std::cout << "recorded " << rec.steps() << " steps, " << vehicle_steps << " vehicle states, to " << out << "\n";
  return 0;
}

}  // namespace sumonav::cli
