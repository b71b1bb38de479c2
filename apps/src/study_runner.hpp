#pragma once
// A study (`sumonav run`): runs x equipped vehicles as work units. Each traffic seed's SUMO run
// is recorded once in a supervised worker process (traffic_worker.hpp) and replayed; every
// (run, vehicle) drive runs on the thread pool and is committed to the work store in its own
// transaction, so an interrupted study resumes where it stopped and ends with the results of
// an uninterrupted one. Work in progress lives in "<out>.partial"; the run folder appears
// complete at the end. docs/monte-carlo.md describes the folder, the seeds and the resume.

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sumonav/scenarios/scenario.hpp"
#include "traffic_input.hpp"

namespace sumonav::cli {

struct StudyOptions {
  std::string input;                  ///< the scenario file
  std::string out;                    ///< the run folder to create
  int threads = 1;
  bool quiet = false;
  std::vector<std::string> vehicles;  ///< replaces the scenario's equipped set when not empty
  SourceChoice source;
  int shard_index = 0;                ///< this process runs the units u with u mod shard_count == shard_index
  int shard_count = 1;
};

struct StudyOutcome {
  bool interrupted = false;
  std::size_t units_stored = 0;   ///< units in the work store (this session's and earlier ones)
  std::size_t units_resumed = 0;  ///< of which were already there when the study started
  std::string partial;            ///< the work folder (kept when interrupted)
  std::string final_path;         ///< the run folder (when finished)
  nlohmann::json summary;         ///< its summary.json (when finished)
};

/// The folder holding a study's work in progress.
std::string partial_folder(const std::string& out);

/// Runs (or resumes) the study of `s` (seed and monte_carlo already overridden by the command
/// line). Returns with interrupted = true, the work store intact, when `stop` was raised.
/// Throws ConfigError for bad input (the partial folder of another study, an unwritable
/// folder), DataError / Error otherwise.
StudyOutcome run_study(const scenarios::Scenario& s, const StudyOptions& o, const std::atomic<bool>& stop);

}  // namespace sumonav::cli
