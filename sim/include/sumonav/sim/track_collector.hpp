#pragma once
// Gathers the traffic states of the equipped vehicles into whole tracks and hands each one
// over as soon as it is complete (the vehicle arrived, or left the network for a while, e.g.
// a SUMO teleport, which starts a new track "<id>#2"), so memory holds only running tracks.

#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "sumonav/sim/traffic_source.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim {

/// Whether the seeded per-vehicle draw equips vehicle `id` (probability 1/2; used to pick
/// "random" equipped vehicles independently of the order in which vehicles are seen).
bool equipped_by_draw(std::uint64_t seed, const std::string& id);

class TrackCollector {
 public:
  using Sink = std::function<void(VehicleTrack&&)>;
  /// Whether the track with this start index is wanted here (see keep_only).
  using Keep = std::function<bool(std::int64_t start_index)>;

  /// Equips the named vehicles, plus `random` others chosen by equipped_by_draw in departure
  /// order; with no names and random == 0, every vehicle.
  TrackCollector(std::vector<std::string> named, int random, std::uint64_t seed, Sink sink);

  /// Feeds one traffic step.
  void add(const TrafficStep& step);
  /// Hands over every running track (end of the traffic).
  void finish();
  /// Whether vehicle `id` is equipped; decided at its first query and kept (suitable as a
  /// SumoSimulation selector, which asks at departure).
  bool equips(const std::string& id);
  /// Keeps the states of the tracks `keep` accepts (asked once, when a track starts). The
  /// others are still followed and handed over at the same moment and in the same order, with
  /// their id and start index but no states, so a shard that drives only some tracks holds
  /// only those in memory and still numbers every track as the others do.
  void keep_only(Keep keep) { keep_ = std::move(keep); }
  /// Where the kept tracks' states go when they are streamed instead of kept (stream_states).
  struct StateStream {
    /// Each state of a kept track as it arrives, with the track's start index and id.
    std::function<void(std::int64_t start_index, const std::string& track_id, const VehicleState&)> state;
    /// A kept track that ended with fewer than two states, which is never handed over.
    std::function<void(std::int64_t start_index)> dropped;
  };
  /// Passes the kept tracks' states to `stream` as they arrive instead of keeping them: the
  /// tracks are still handed over at the same moments and in the same order, with no states
  /// (streaming drives, docs/truth.md).
  void stream_states(StateStream stream) { stream_ = std::move(stream); }
  /// Named vehicles never seen so far.
  std::vector<std::string> missing_named() const;
  std::size_t tracks_completed() const noexcept { return completed_; }

 private:
  void complete(const std::string& id);
  std::set<std::string> named_;
  std::set<std::string> seen_named_;
  int random_left_ = 0;
  bool all_ = false;
  std::uint64_t seed_ = 0;
  Sink sink_;
  std::unordered_map<std::string, bool> decided_;
  struct Running {
    VehicleTrack track;
    std::size_t states = 0;  // received, kept or not
    double last_t_s = 0.0;
    bool kept = true;
  };
  Keep keep_;
  StateStream stream_;
  std::unordered_map<std::string, Running> running_;
  std::int64_t started_ = 0;
  std::unordered_map<std::string, int> segments_;
  std::vector<std::string> order_;  // running track ids in start order (deterministic hand-over)
  std::size_t completed_ = 0;
  double step_s_ = 0.0;
};

}  // namespace sumonav::sim
