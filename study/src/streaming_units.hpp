#pragma once
// The work units of a streaming study (truth.streaming, docs/truth.md "Streaming drives"): each
// kept track's drives (one per run of this shard not stored yet) run as the track's states
// arrive, a batch of traffic steps at a time, on up to `threads` threads; a drive handed over
// ends at the next batch (or flush()), and its result goes to `finished` in hand-over order.
// Only the states of the current batch are held, so memory does not grow with drive length.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "sumonav/core/types.hpp"
#include "sumonav/sim/streaming_drive.hpp"
#include "sumonav/study/work_units.hpp"

namespace sumonav::study {

class StreamingUnits {
 public:
  /// The runs whose drives a track started as `start_index` gets here.
  using RunsOf = std::function<std::vector<int>(std::int64_t start_index, const std::string& track_id)>;
  /// A new drive of track `track_id` in run `run`.
  using MakeDrive = std::function<std::unique_ptr<sim::StreamingDrive>(const std::string& track_id, int run)>;
  /// One ended unit: its results, or (failure not empty) the DataError that failed it.
  using Finished = std::function<void(const UnitKey& key, const std::string& track_id, sim::VehicleRun&& run,
                                      const std::string& failure)>;

  /// Traffic steps per batch: the states held per track (50 x 160 B, reserved once per batch).
  /// 20 would hold 4.8 KB less per track but ran the fleet benchmark 5 % slower on 2 threads
  /// (docs/performance.md, "Streaming drives").
  static constexpr int kBatchSteps = 50;

  /// `batch_steps` >= 1 (the results do not depend on it).
  StreamingUnits(int threads, RunsOf runs_of, MakeDrive make_drive, Finished finished, int batch_steps = kBatchSteps);

  /// A kept track's state (TrackCollector::StateStream::state); its first starts the drives.
  void state(std::int64_t start_index, const std::string& track_id, const VehicleState& s);
  /// A kept track that ended with fewer than two states: its drives are dropped.
  void dropped(std::int64_t start_index);
  /// The track was handed over: its drives end with these units (one per run they drive).
  void hand_over(std::int64_t start_index, std::vector<UnitKey> keys);
  /// After each traffic step: every kBatchSteps steps the buffered states are run.
  void after_step();
  /// Runs what is buffered and ends the handed-over drives. Rethrows what is not a DataError
  /// of a drive (the lowest track's first), after every thread is done.
  void flush();

 private:
  struct Drive {
    int run = 0;
    std::unique_ptr<sim::StreamingDrive> drive;
    std::string failure;
    sim::VehicleRun result;
  };
  struct Track {
    std::string id;
    std::vector<VehicleState> pending;
    std::vector<Drive> drives;
    bool ended = false;
    std::vector<UnitKey> keys;
  };
  static void advance(Track& t);

  int threads_;
  RunsOf runs_of_;
  MakeDrive make_drive_;
  Finished finished_;
  int batch_steps_;
  std::map<std::int64_t, Track> tracks_;
  std::set<std::int64_t> not_here_;  // running tracks no run of this shard drives
  std::vector<std::int64_t> ended_;  // hand-over order
  int steps_ = 0;
};

}  // namespace sumonav::study
