// TrafficReplay throughput (docs/performance.md): the Kingston map's traffic with every vehicle
// (background included) over its first 1200 s, recorded once with SUMO into a temporary file,
// then opened (read whole and checked) and replayed step by step, states converted to
// geodetic as a study's replay does.
// Run: build/bench/traffic_replay_bench [--benchmark_repetitions=N]
// SUMONAV_BENCH_RECORDING=FILE replays FILE instead (made by `sumonav record`, or by this
// benchmark when FILE does not exist yet: it then records into FILE and keeps it).

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "sumonav/sim/sumo_simulation.hpp"
#include "sumonav/sim/traffic_recording.hpp"

namespace {

using namespace sumonav;

/// Removes the recording made here at exit.
struct Recording {
  std::string path;
  bool owned = false;
  ~Recording() {
    std::error_code ec;
    if (owned) std::filesystem::remove(path, ec);
  }
};

const std::string& recording_path() {
  static const Recording recording = [] {
    Recording r;
    if (const char* given = std::getenv("SUMONAV_BENCH_RECORDING")) {
      r.path = given;
      if (std::filesystem::exists(r.path)) return r;
    } else {
      r.path =
          (std::filesystem::temp_directory_path() / ("sumonav_replay_bench_" + std::to_string(::getpid()) + ".trec"))
              .string();
      r.owned = true;
    }
    sim::SumoConfig c;
    c.sumocfg = SUMONAV_KINGSTON_SUMOCFG;
    c.end_s = 1200.0;
    sim::SumoSimulation s(c);
    sim::TrafficRecorder rec(r.path, s.step_length_s(), s.projection());
    sim::TrafficStep step;
    while (s.step(step)) rec.record(step);
    rec.finish();
    return r;
  }();
  return recording.path;
}

/// Opening alone: reading the file and checking its header (and, from format 2 on, its blocks).
void BM_TrafficReplayOpen(benchmark::State& state) {
  const std::string& path = recording_path();
  for (auto _ : state) {
    sim::TrafficReplay replay(path);
    benchmark::DoNotOptimize(replay.step_length_s());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(std::filesystem::file_size(path)) * state.iterations());
}
BENCHMARK(BM_TrafficReplayOpen)->Unit(benchmark::kMillisecond);

/// Opening and every step: what a study pays per replay of its traffic.
void BM_TrafficReplayWhole(benchmark::State& state) {
  const std::string& path = recording_path();
  double states = 0.0;
  for (auto _ : state) {
    sim::TrafficReplay replay(path);
    sim::TrafficStep step;
    while (replay.step(step)) states += static_cast<double>(step.vehicles.size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(std::filesystem::file_size(path)) * state.iterations());
  state.counters["states_per_s"] = benchmark::Counter(states, benchmark::Counter::kIsRate);
  state.counters["states"] = benchmark::Counter(states / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_TrafficReplayWhole)->Unit(benchmark::kMillisecond);

/// Every step of an opened replay (opening untimed): the decoding alone.
void BM_TrafficReplaySteps(benchmark::State& state) {
  const std::string& path = recording_path();
  double states = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::TrafficReplay replay(path);
    state.ResumeTiming();
    sim::TrafficStep step;
    while (replay.step(step)) states += static_cast<double>(step.vehicles.size());
  }
  state.counters["states_per_s"] = benchmark::Counter(states, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrafficReplaySteps)->Unit(benchmark::kMillisecond);

}  // namespace
