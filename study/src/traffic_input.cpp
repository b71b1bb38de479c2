#include "sumonav/study/traffic_input.hpp"

#include <filesystem>
#include <memory>

#include "sumonav/core/errors.hpp"
#include "sumonav/sim/sumo_simulation.hpp"
#include "sumonav/sim/sumo_traci_simulation.hpp"
#include "sumonav/sim/track_collector.hpp"
#include "sumonav/sim/traffic_recording.hpp"

namespace sumonav::study {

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

TrafficInput traffic_input(const std::string& path, const std::vector<std::string>& vehicles, double duration_s) {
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

namespace {

// SUMO reads only the equipped vehicles' states (the collector decides at departure), which
// keeps the adapter's cost small.
// A source whose states are only recorded skips their geodetic positions (the recording keeps
// x/y/z; the replay converts them).
template <class Simulation, class Equipper>
std::unique_ptr<sim::TrafficSource> selecting(std::unique_ptr<Simulation> sumo, Equipper& collector,
                                              bool recording_only) {
  sumo->select([&collector](const std::string& id) { return collector.equips(id); });
  if (recording_only) sumo->skip_geodetic();
  return sumo;
}

template <class Equipper>
std::unique_ptr<sim::TrafficSource> open_sumo(const TrafficInput& in, const SourceChoice& choice, Equipper& collector,
                                              bool recording_only) {
  if (choice.traci_port > 0) {
    return selecting(std::make_unique<sim::SumoTraciSimulation>(in.sumo, choice.traci_port, choice.traci_host),
                     collector, recording_only);
  }
  if (!choice.launch.empty()) {
    return selecting(sim::SumoTraciSimulation::launch(in.sumo, choice.launch), collector, recording_only);
  }
  return selecting(std::make_unique<sim::SumoSimulation>(in.sumo), collector, recording_only);
}

void throw_if_missing(const sim::TrackCollector& collector, const std::string& input) {
  const std::vector<std::string> missing = collector.missing_named();
  if (missing.empty()) return;
  // A city-scale list can name thousands; the first ten and the count say what went wrong.
  constexpr std::size_t kNamed = 10;
  std::string list;
  for (std::size_t k = 0; k < missing.size() && k < kNamed; ++k) list += (list.empty() ? "" : ", ") + missing[k];
  if (missing.size() > kNamed) list += " and " + std::to_string(missing.size() - kNamed) + " more";
  throw DataError(input, std::to_string(missing.size()) +
                             (missing.size() == 1 ? " equipped vehicle" : " equipped vehicles") +
                             " never appeared in the traffic: " + list);
}

bool past_end(double end_s, double t_s) { return end_s >= 0.0 && t_s > end_s + 1e-9; }

}  // namespace

TrafficTracks::TrafficTracks(const TrafficInput& in, std::string input, std::function<void(sim::VehicleTrack&&)> sink,
                             std::function<void(double t_s)> on_step, sim::TrackCollector::Keep keep,
                             sim::TrackCollector::StateStream states)
    : end_s_(in.sumo.end_s),
      input_(std::move(input)),
      on_step_(std::move(on_step)),
      collector_(in.equipped.vehicles, in.equipped.random, in.seed, std::move(sink)) {
  if (keep) collector_.keep_only(std::move(keep));
  if (states.state) collector_.stream_states(std::move(states));
}

bool TrafficTracks::add(const sim::TrafficStep& step) {
  // A replay runs as long as its recording unless cut here.
  if (!open_ || past_end(end_s_, step.t_s)) {
    open_ = false;
    return false;
  }
  collector_.add(step);
  if (on_step_) on_step_(step.t_s);
  return true;
}

void TrafficTracks::finish() {
  collector_.finish();
  throw_if_missing(collector_, input_);
}

void run_traffic(const TrafficInput& in, const SourceChoice& choice, const std::string& input,
                 const std::function<void(sim::VehicleTrack&&)>& sink, const std::function<void(double t_s)>& on_step,
                 const sim::TrackCollector::Keep& keep, const sim::TrackCollector::StateStream& states) {
  TrafficTracks tracks(in, input, sink, on_step, keep, states);
  std::unique_ptr<sim::TrafficSource> source;
  if (!choice.replay.empty()) {
    // Only the equipped vehicles' states are delivered (and converted to geodetic).
    auto replay = std::make_unique<sim::TrafficReplay>(choice.replay);
    replay->select([&tracks](const std::string& id) { return tracks.equips(id); });
    source = std::move(replay);
  } else {
    source = open_sumo(in, choice, tracks, false);
  }
  sim::TrafficStep step;
  while (source->step(step) && tracks.add(step)) {
  }
  tracks.finish();
}

void record_traffic(const TrafficInput& in, const SourceChoice& choice, const std::string& input,
                    const std::string& recording, const std::function<void(double t_s)>& on_step) {
  if (!choice.replay.empty()) throw ConfigError(input, "a replayed traffic is not recorded again");
  sim::TrackCollector collector(in.equipped.vehicles, in.equipped.random, in.seed, [](sim::VehicleTrack&&) {});
  std::unique_ptr<sim::TrafficSource> source = open_sumo(in, choice, collector, true);
  sim::TrafficRecorder rec(recording, source->step_length_s(), source->projection());
  sim::TrafficStep step;
  while (source->step(step)) {
    if (past_end(in.sumo.end_s, step.t_s)) break;
    rec.record(step);
    if (on_step) on_step(step.t_s);
  }
  throw_if_missing(collector, input);
  rec.finish();
}

}  // namespace sumonav::study
