#pragma once
// What the traffic-driven commands and the study run: a scenario file or a bare .sumocfg with
// the command line's overrides, where its traffic comes from (embedded SUMO, TraCI, or a
// recording), the loop that turns the traffic into equipped vehicles' tracks, and the loop
// that records it.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sim/track_collector.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::study {

struct TrafficInput {
  sim::SumoConfig sumo;
  scenarios::Equipped equipped;  ///< empty: every vehicle
  sim::TruthConfig truth;
  std::uint64_t seed = 42;  ///< the study seed: it decides the randomly equipped vehicles
  std::string name;
};

/// Reads `path` (.yaml/.yml scenario, or .sumocfg). `vehicles` (if not empty) replaces the
/// equipped set; `duration_s` (> 0) replaces the duration. Throws ConfigError / DataError.
TrafficInput traffic_input(const std::string& path, const std::vector<std::string>& vehicles, double duration_s);

/// The same from an already loaded scenario.
TrafficInput traffic_input(const scenarios::Scenario& s, const std::vector<std::string>& vehicles);

/// How the traffic is obtained: a recording, SUMO over TraCI (a running sumo or sumo-gui, or
/// one launched for the purpose), or embedded SUMO (all empty, the default).
struct SourceChoice {
  std::string replay;
  int traci_port = 0;
  std::string traci_host = "localhost";
  std::string launch;

  bool over_traci() const noexcept { return traci_port > 0 || !launch.empty(); }
};

/// Runs the traffic until it ends (or in.sumo.end_s) and hands every equipped vehicle's
/// completed track to `sink`, in a deterministic order. Throws DataError naming `input` when
/// a named equipped vehicle never appears. `on_step` (optional) sees the time of every step.
/// `keep` (optional) picks the tracks whose states are kept (sim::TrackCollector::keep_only):
/// the others reach `sink` with no states. `states` (optional) takes the kept tracks' states
/// as they arrive (sim::TrackCollector::stream_states): every track then reaches `sink` with
/// no states.
void run_traffic(const TrafficInput& in, const SourceChoice& choice, const std::string& input,
                 const std::function<void(sim::VehicleTrack&&)>& sink,
                 const std::function<void(double t_s)>& on_step = {}, const sim::TrackCollector::Keep& keep = {},
                 const sim::TrackCollector::StateStream& states = {});

/// run_traffic's loop for steps that arrive one at a time (a recording followed while it is
/// written): the same tracks, in the same order.
class TrafficTracks {
 public:
  TrafficTracks(const TrafficInput& in, std::string input, std::function<void(sim::VehicleTrack&&)> sink,
                std::function<void(double t_s)> on_step = {}, sim::TrackCollector::Keep keep = {},
                sim::TrackCollector::StateStream states = {});
  /// Feeds one step; false (the step and all later ones ignored) once past in.sumo.end_s.
  bool add(const sim::TrafficStep& step);
  /// Hands over the running tracks. Throws DataError naming `input` when a named equipped
  /// vehicle never appeared.
  void finish();
  /// Whether vehicle `id` is equipped (a source's selector).
  bool equips(const std::string& id) { return collector_.equips(id); }

 private:
  double end_s_;
  std::string input_;
  std::function<void(double t_s)> on_step_;
  sim::TrackCollector collector_;
  bool open_ = true;
};

/// Records the equipped vehicles' states of SUMO's run (embedded, or over TraCI when `choice`
/// says so; a replay is not recorded again) into `recording`, equipping as run_traffic does,
/// until the traffic ends or in.sumo.end_s. `on_step` (optional) sees every recorded step and
/// may throw to abandon the recording (nothing is then written). Throws DataError naming
/// `input` when a named equipped vehicle never appears; the recording is written atomically
/// only after that check.
void record_traffic(const TrafficInput& in, const SourceChoice& choice, const std::string& input,
                    const std::string& recording, const std::function<void(double t_s)>& on_step = {});

}  // namespace sumonav::study
