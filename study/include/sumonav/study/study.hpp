#pragma once
// A study (`sumonav run`): runs x equipped vehicles as work units. Each traffic seed's SUMO run
// is recorded once (through an injected recorder: the CLI runs SUMO in a supervised worker
// process) and replayed, the recording consumed as the recorder produces it when the recorder
// passes its bytes on (RecordingRequest::on_recorded), so drives run while SUMO does; every
// (run, vehicle) drive runs on the thread pool and is committed to the work store in its own
// transaction (a traffic's units once its recording is complete), so an interrupted study
// resumes where it stopped and ends with the results of an uninterrupted one. Work in progress lives in
// "<out>.partial" (work_folder.hpp); the run folder appears complete at the end.
// docs/monte-carlo.md describes the folder, the seeds and the resume.

#include <atomic>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/traffic_input.hpp"

namespace sumonav::study {

struct StudyOptions {
  std::string input;  ///< the scenario file
  std::string out;    ///< the run folder to create
  int threads = 1;
  std::vector<std::string> vehicles;  ///< replaces the scenario's equipped set when not empty
  SourceChoice source;
  int shard_index = 0;  ///< this process runs the units u with u mod shard_count == shard_index
  int shard_count = 1;
  /// Where the traffic recordings live when several studies share them (an ablation's
  /// groups); empty: the work folder's traffic/.
  std::string shared_traffic;
  /// What sets this study apart from others of the same scenario and options (an ablation
  /// group: "ablation group only-turn_on"); part of its fingerprint.
  std::string variant;
};

/// One traffic seed's SUMO run to record (embedded SUMO over the scenario at `scenario_path`).
struct RecordingRequest {
  std::string scenario_path;
  std::uint64_t study_seed = 0;       ///< decides the randomly equipped vehicles
  std::uint64_t traffic_seed = 0;     ///< SUMO's seed
  std::vector<std::string> vehicles;  ///< StudyOptions::vehicles
  std::string recording;              ///< where the recording must appear (atomically) on success
  /// Set by the study: a recorder may pass on the recording's bytes as they are written, in
  /// order from the first byte (any prefix of the file: the study reads the rest from
  /// `recording` after success). It runs the drives of the vehicles whose track is complete
  /// and may block while they run. When it throws, the recorder stops its SUMO run (leaving no
  /// recording) and rethrows.
  std::function<void(std::string_view bytes)> on_recorded;
};

/// What became of one recording.
struct RecordingOutcome {
  bool interrupted = false;  ///< the stop flag was raised; nothing recorded
  /// The traffic is bad input, e.g. SUMO aborted on it (the study throws DataError with `reason`).
  bool bad_input = false;
  /// The recording failed for a reason that may pass (the worker killed, a full disk): the study
  /// throws Error with `reason` and keeps its work folder for the resume.
  bool retryable = false;
  std::string reason;  ///< why, when bad_input or retryable
};

/// How the study reaches the world outside it. Every hook is optional.
struct StudyHooks {
  /// Records one traffic seed's run. Unset: SUMO runs embedded in this process (libsumo can
  /// abort its host on some inputs, which is why the CLI runs it in a worker process). Must
  /// watch `stop` and report `on_time` (simulated seconds) as it goes.
  std::function<RecordingOutcome(const RecordingRequest&, const std::atomic<bool>& stop,
                                 const std::function<void(double t_s)>& on_time)>
      record_traffic;
  /// Progress: a position in [0, progress_span_s(s)] and the work units stored so far. Called
  /// from the traffic loop and never concurrently with itself.
  std::function<void(double position_s, std::size_t units_stored)> progress;
  /// Lines for a person (the buildings loaded, a resume); a quiet CLI drops them.
  std::function<void(const std::string&)> info;
  /// Warnings (a drive not scored, a traffic that failed); a quiet CLI still prints them.
  std::function<void(const std::string&)> warning;
};

/// The span of the progress positions: every traffic seed is recorded, then replayed (by
/// every group of an ablation).
double progress_span_s(const scenarios::Scenario& s);

struct StudyOutcome {
  bool interrupted = false;
  std::size_t units_stored = 0;   ///< units in the work store (this session's and earlier ones)
  std::size_t units_resumed = 0;  ///< of which were already there when the study started
  std::string partial;            ///< the work folder (kept when interrupted)
  std::string final_path;         ///< the run folder (when finished)
  nlohmann::json summary;         ///< its summary.json (when finished)
};

/// Runs (or resumes) the study of `s` (seed and monte_carlo already overridden by the command
/// line); with study.ablation set, the error-source ablation of ablation_study.hpp. Returns
/// with interrupted = true, the work store intact, when `stop` was raised.
/// Throws ConfigError for bad input (the partial folder of another study or in use by another
/// process, an unwritable folder), DataError for bad data (also: a single-shard study in which
/// no work unit produced a result), Error for a failure that may pass (its work folder is kept
/// and the same call resumes). A study this call began that fails on bad input before storing
/// a unit leaves nothing; a folder it did not begin is never removed.
StudyOutcome run_study(const scenarios::Scenario& s, const StudyOptions& o, const StudyHooks& hooks,
                       const std::atomic<bool>& stop);

}  // namespace sumonav::study
