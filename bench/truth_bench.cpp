// TruthBuilder throughput (docs/performance.md): building and sampling the truth of the test
// grid's probe (1074 s of SUMO-driven city driving), replayed from a recording made once.
// Run: build/bench/truth_bench

#include <benchmark/benchmark.h>

#include "sumonav/sim/streaming_truth.hpp"
#include "sumonav/sim/sumo_simulation.hpp"
#include "sumonav/sim/traffic_recording.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace {

using namespace sumonav;

const sim::VehicleTrack& probe_track() {
  static const sim::VehicleTrack track = [] {
    sim::SumoConfig c;
    c.sumocfg = SUMONAV_GRID_SUMOCFG;
    c.only_vehicles = {"probe"};
    sim::SumoSimulation s(c);
    sim::VehicleTrack t;
    t.vehicle_id = "probe";
    sim::TrafficStep step;
    while (s.step(step)) {
      for (const VehicleState& v : step.vehicles) t.states.push_back(v);
    }
    return t;
  }();
  return track;
}

void BM_TruthBuild(benchmark::State& state) {
  const sim::VehicleTrack& track = probe_track();
  for (auto _ : state) {
    const sim::TruthTrajectory truth(track, sim::TruthConfig{});
    benchmark::DoNotOptimize(truth.end_s());
  }
  const double seconds = track.states.back().t_s - track.states.front().t_s;
  state.counters["vehicle_s_per_s"] =
      benchmark::Counter(seconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TruthBuild)->Unit(benchmark::kMillisecond);

// Build plus every 100 Hz sample: what `sumonav truth` and the sensor models pay.
void BM_TruthBuildAndSample100Hz(benchmark::State& state) {
  const sim::VehicleTrack& track = probe_track();
  for (auto _ : state) {
    const sim::TruthTrajectory truth(track, sim::TruthConfig{});
    double checksum = 0.0;
    const double dt = 0.01;
    for (double t = truth.start_s(); t <= truth.end_s(); t += dt) checksum += truth.at(t).f_b.y();
    benchmark::DoNotOptimize(checksum);
  }
  const double seconds = track.states.back().t_s - track.states.front().t_s;
  state.counters["vehicle_s_per_s"] =
      benchmark::Counter(seconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TruthBuildAndSample100Hz)->Unit(benchmark::kMillisecond);

// The same truth built as the states arrive (StreamingTruth, default look-ahead), every 100 Hz
// sample emitted: the cost of bounded memory.
void BM_StreamingTruthBuildAndSample100Hz(benchmark::State& state) {
  const sim::VehicleTrack& track = probe_track();
  std::vector<TruthSample> out;
  for (auto _ : state) {
    sim::StreamingTruth truth(track.vehicle_id, sim::TruthConfig{});
    double checksum = 0.0;
    for (const VehicleState& v : track.states) {
      truth.push(v, out);
      for (const TruthSample& s : out) checksum += s.f_b.y();
      out.clear();
    }
    truth.finish(out);
    for (const TruthSample& s : out) checksum += s.f_b.y();
    out.clear();
    benchmark::DoNotOptimize(checksum);
  }
  const double seconds = track.states.back().t_s - track.states.front().t_s;
  state.counters["vehicle_s_per_s"] =
      benchmark::Counter(seconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StreamingTruthBuildAndSample100Hz)->Unit(benchmark::kMillisecond);

void BM_TruthSampleOne(benchmark::State& state) {
  const sim::TruthTrajectory truth(probe_track(), sim::TruthConfig{});
  double t = truth.start_s();
  for (auto _ : state) {
    benchmark::DoNotOptimize(truth.at(t));
    t += 0.01;
    if (t > truth.end_s()) t = truth.start_s();
  }
}
BENCHMARK(BM_TruthSampleOne);

}  // namespace
