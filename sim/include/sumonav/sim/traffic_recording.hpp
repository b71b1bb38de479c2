#pragma once
// Recording of a traffic run and its replay without SUMO (format: docs/formats.md, "traffic
// recording"). States are stored at the resolution the adapter delivers them (quantize()):
// 1 mm, 1e-4 m/s, 1e-4 m/s^2, 1e-6 rad, delta-coded per vehicle with variable-length
// integers, so a replay reproduces the live run's states bit for bit. The header, every step
// and the end record (the step count) are blocks with a CRC-32C each; a replay checks them all
// when it opens the file, so a damaged or truncated recording yields no state at all.
// TrafficStream decodes a recording while its recorder is still writing it, block by block.

#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/pending_outputs.hpp"
#include "sumonav/sim/traffic_source.hpp"

namespace sumonav::sim {

/// Rounds a state to the recording resolution (what SumoSimulation delivers), recomputing its
/// geodetic position from the rounded x/y/z with `projection`.
void quantize(VehicleState& state, const maps::NetProjection& projection);
/// Rounds a state to the recording resolution and leaves its geodetic position NaN: for states
/// that are only recorded (the recording keeps x/y/z; a replay converts them).
void quantize_planar(VehicleState& state);

/// Writes a recording. The file appears (atomically) at finish(); a recorder destroyed
/// without finish() leaves nothing behind. Until then it grows in temp_path_of(path, its
/// process id), every step written through to the file as it is recorded, so another process
/// can follow it with a TrafficStream.
class TrafficRecorder {
 public:
  /// Throws ConfigError when the target folder does not exist or is not writable.
  TrafficRecorder(const std::string& path, double step_s, const maps::NetProjection& projection);
  /// The file a recorder of `path` in process `pid` writes before finish() moves it to `path`.
  static std::string temp_path_of(const std::string& path, long pid);
  ~TrafficRecorder();
  TrafficRecorder(const TrafficRecorder&) = delete;
  TrafficRecorder& operator=(const TrafficRecorder&) = delete;

  /// Appends one step (its states must already be quantized, as SumoSimulation gives them) and
  /// hands it to the operating system, so a reader of the temp file sees it.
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

namespace detail {
struct RecordingDecoder;
}

/// Which vehicles' states a replay delivers: asked once per vehicle, first for each step's
/// departed vehicles in departure order, then for the vehicles of its states in their order,
/// as SumoSimulation asks its selector (TrackCollector::equips fits).
using VehicleSelector = std::function<bool(const std::string& vehicle_id)>;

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
  double step_length_s() const override;
  const maps::NetProjection& projection() const override;
  /// From now on delivers only the states of the vehicles `keep` accepts, and computes the
  /// geodetic position of those only; the others are decoded and skipped.
  void select(VehicleSelector keep);

 private:
  std::unique_ptr<detail::RecordingDecoder> impl_;
};

/// Decodes a recording from its bytes as they arrive (a recording still being written: the
/// temp file of a TrafficRecorder in another process). A step is delivered once its whole block
/// is there and its CRC-32C holds; the steps and states are those TrafficReplay gives for the
/// finished file, bit for bit. Unlike TrafficReplay it cannot check the file's end before the
/// first step: finish() does that once the bytes are complete.
class TrafficStream {
 public:
  /// `name` (the recording's path) is what messages name.
  explicit TrafficStream(std::string name);
  ~TrafficStream();
  TrafficStream(const TrafficStream&) = delete;
  TrafficStream& operator=(const TrafficStream&) = delete;

  /// Appends the file's next bytes (in order, from its first byte).
  void append(std::string_view bytes);
  /// The next step whose block is complete; false when none is complete yet or after the end
  /// record. Throws UnusableRecording as TrafficReplay does (a foreign file, a format, a
  /// checksum mismatch, an end record that miscounts, records contradicting themselves).
  bool next(TrafficStep& out);
  /// As TrafficReplay::select.
  void select(VehicleSelector keep);
  /// Bytes appended so far.
  std::uint64_t bytes() const noexcept;
  /// Call once every byte is appended and next() returned false: throws UnusableRecording
  /// (truncated) unless the end record was read, and when bytes follow it.
  void finish() const;

 private:
  std::unique_ptr<detail::RecordingDecoder> impl_;
};

}  // namespace sumonav::sim
