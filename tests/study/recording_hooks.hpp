#pragma once
// Recorders a study test injects (StudyHooks::record_traffic): SUMO embedded in the test
// process, as the CLI's worker runs it, with the recording passed on in pieces as the worker
// passes on its temp file.

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "sumonav/core/file_io.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/study.hpp"
#include "sumonav/study/traffic_input.hpp"

namespace sumonav::study::test {

// What the CLI's worker does for a recording request, in this process: SUMO embedded.
inline RecordingOutcome record_here(const RecordingRequest& q, const std::function<void(double)>& on_time = {}) {
  TrafficInput in = traffic_input(scenarios::load_scenario(q.scenario_path), q.vehicles);
  in.seed = q.study_seed;
  in.sumo.seed = q.traffic_seed;
  record_traffic(in, {}, q.scenario_path, q.recording, on_time);
  return RecordingOutcome{};
}

// Records `q` here at a scratch path next to q.recording; returns that path.
inline std::string record_at_scratch_path(const RecordingRequest& q) {
  RecordingRequest scratch = q;
  scratch.recording = q.recording + ".scratch";
  record_here(scratch);
  return scratch.recording;
}

// Passes the recording of `q`, made at a scratch path, on to q.on_recorded in pieces of 4096
// bytes as the CLI's worker passes on its temp file (`between` is called after each piece),
// then moves it into place.
inline RecordingOutcome record_and_pass_on(const RecordingRequest& q,
                                           const std::function<void(std::size_t passed, std::size_t total)>& between) {
  const std::string scratch = record_at_scratch_path(q);
  const std::string bytes = read_file(scratch);
  for (std::size_t at = 0; at < bytes.size(); at += 4096) {
    q.on_recorded(std::string_view(bytes).substr(at, 4096));
    if (between) between(std::min(at + 4096, bytes.size()), bytes.size());
  }
  std::filesystem::rename(scratch, q.recording);
  return RecordingOutcome{};
}

}  // namespace sumonav::study::test
