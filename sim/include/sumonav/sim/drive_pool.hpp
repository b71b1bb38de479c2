#pragma once
// Whole drives run on a pool of threads while the traffic keeps stepping on the caller's
// thread (libsumo is one instance per process and not safe for concurrent use). Results are
// kept by submission index, so the order in which drives finish never shows in the output.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "sumonav/sim/track_collector.hpp"
#include "sumonav/sim/vehicle_pipeline.hpp"

namespace sumonav::sim {

class DrivePool {
 public:
  /// Runs one drive; `index` is the track's submission index (0 for the first).
  using Work = std::function<VehicleRun(const VehicleTrack&, std::size_t index)>;
  /// `threads` workers (1: drives run inline in submit()). At most `2 * threads` tracks wait
  /// in the queue; submit() blocks beyond that, which bounds memory on a large fleet.
  DrivePool(int threads, Work work);
  /// Without finish() (the traffic failed), drives still queued are dropped, not run.
  ~DrivePool();
  DrivePool(const DrivePool&) = delete;
  DrivePool& operator=(const DrivePool&) = delete;

  void submit(VehicleTrack&& track);
  /// Waits for every drive; rethrows the exception of the lowest-index drive that failed.
  /// The runs come back in submission order.
  std::vector<VehicleRun> finish();
  /// Drives completed so far (for progress reports; any thread).
  std::size_t done() const;

 private:
  void worker();
  Work work_;
  int threads_;
  std::vector<std::thread> workers_;
  mutable std::mutex mutex_;
  std::condition_variable has_work_;
  std::condition_variable has_room_;
  std::vector<std::pair<std::size_t, VehicleTrack>> queue_;
  std::vector<std::optional<VehicleRun>> runs_;
  std::vector<std::exception_ptr> errors_;
  std::size_t submitted_ = 0;
  std::size_t done_ = 0;
  bool closing_ = false;
  bool finished_ = false;
};

}  // namespace sumonav::sim
