#pragma once
// Recording of a traffic run and its replay without SUMO (format: docs/formats.md, "traffic
// recording"). States are stored at the resolution the adapter delivers them (quantize()):
// 1 mm, 1e-4 m/s, 1e-4 m/s^2, 1e-6 rad, delta-coded per vehicle with variable-length
// integers, so a replay reproduces the live run's states bit for bit. The header, every step
// and the end record (the step count) are blocks with a CRC-32C each; a replay checks them all
// when it opens the file, so a damaged or truncated recording yields no state at all.

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/pending_outputs.hpp"
#include "sumonav/sim/traffic_source.hpp"

namespace sumonav::sim {

/// Rounds a state to the recording resolution (what SumoSimulation delivers), recomputing its
/// geodetic position from the rounded x/y/z with `projection`.
void quantize(VehicleState& state, const maps::NetProjection& projection);

/// Writes a recording. The file appears (atomically) at finish(); a recorder destroyed
/// without finish() leaves nothing behind.
class TrafficRecorder {
 public:
  /// Throws ConfigError when the target folder does not exist or is not writable.
  TrafficRecorder(const std::string& path, double step_s, const maps::NetProjection& projection);
  ~TrafficRecorder();
  TrafficRecorder(const TrafficRecorder&) = delete;
  TrafficRecorder& operator=(const TrafficRecorder&) = delete;

  /// Appends one step (its states must already be quantized, as SumoSimulation gives them).
  void record(const TrafficStep& step);
  /// Completes the file and moves it into place. Throws Error on a write failure.
  void finish();
  std::uint64_t steps() const noexcept { return steps_; }

 private:
  struct Last {
    std::int64_t q[7];
  };
  void write_bytes(const std::string& bytes);
  std::uint64_t index_of(std::unordered_map<std::string, std::uint64_t>& table, const std::string& name,
                         std::uint8_t tag, std::string& out);
  std::string path_;
  std::string tmp_;
  pending_outputs::Guard pending_;  // an interrupted process removes the temp file
  std::ofstream out_;
  std::unordered_map<std::string, std::uint64_t> vehicles_;
  std::unordered_map<std::string, std::uint64_t> edges_;
  std::unordered_map<std::uint64_t, Last> last_;
  std::uint64_t steps_ = 0;
  bool finished_ = false;
};

/// A file that cannot be replayed as it is: not a recording, of another format, damaged (a
/// checksum mismatch) or truncated. Its where() is the file, then (for damage) the block and its
/// first byte, e.g. "t.trec step 1234 (byte 56789)"; the message says what to do.
class UnusableRecording : public DataError {
 public:
  using DataError::DataError;
};

/// Replays a recording as a TrafficSource.
class TrafficReplay final : public TrafficSource {
 public:
  /// Reads the whole file and checks it: the format, every block's CRC-32C, the end record and
  /// its step count, nothing after it. Throws UnusableRecording naming the file, the block
  /// ("header", "step k" counted from 1, "end record") and the byte where the block starts,
  /// e.g. "t.trec step 1234 (byte 56789): checksum mismatch: the recording is damaged; record
  /// it again", or for a foreign file; DataError for a missing or unreadable one.
  explicit TrafficReplay(const std::string& path);
  ~TrafficReplay() override;

  /// The next step; false after the last. Throws UnusableRecording for records that
  /// contradict themselves inside a block whose checksum holds (a writer's bug, or a crafted file).
  bool step(TrafficStep& out) override;
  double step_length_s() const override { return step_s_; }
  const maps::NetProjection& projection() const override { return *projection_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double step_s_ = 0.1;
  std::unique_ptr<maps::NetProjection> projection_;
};

}  // namespace sumonav::sim
