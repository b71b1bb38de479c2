// SUMO stepping with and without sumonav's state extraction, side by side in one run
// (docs/performance.md). The machine's speed drifts by tens of percent between runs, so each
// comparison alternates blocks of 50 steps of plain Simulation::step and of the adapter's full
// step within one simulation (reading states does not change the traffic), after an untimed
// warm-up into the busy part of the day. libsumo allows one simulation per process: the
// configurations run one after another.
// Run: build/bench/sumo_adapter_bench [SUMOCFG] [WARMUP_S] [STEPS]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "sumonav/core/rng.hpp"
#include "sumonav/sim/sumo_simulation.hpp"

namespace {

using namespace sumonav;
using Clock = std::chrono::steady_clock;

struct Comparison {
  double bare_s = 0.0;
  double adapter_s = 0.0;
  double vehicles_in_net = 0.0;  // summed over the adapter's steps
  double vehicles_read = 0.0;
  int steps = 0;  // of each kind
};

Comparison compare(const std::string& sumocfg, double warmup_s, int steps, sim::StateExtraction extraction,
                   const std::function<bool(const std::string&)>& selector) {
  sim::SumoConfig c;
  c.sumocfg = sumocfg;
  c.extraction = extraction;
  sim::SumoSimulation s(c);
  if (selector) s.select(selector);
  sim::TrafficStep step;
  while (s.time_s() < warmup_s - 1e-9) s.step(step);
  Comparison r;
  constexpr int kBlock = 50;
  for (int done = 0; done < steps; done += kBlock) {
    const auto t0 = Clock::now();
    for (int k = 0; k < kBlock; ++k) s.bare_step();
    const auto t1 = Clock::now();
    for (int k = 0; k < kBlock; ++k) {
      s.step(step);
      r.vehicles_read += static_cast<double>(step.vehicles.size());
    }
    const auto t2 = Clock::now();
    r.vehicles_in_net += kBlock * static_cast<double>(s.vehicles_in_network());
    r.bare_s += std::chrono::duration<double>(t1 - t0).count();
    r.adapter_s += std::chrono::duration<double>(t2 - t1).count();
    r.steps += kBlock;
  }
  return r;
}

void report(const char* name, const Comparison& r) {
  std::printf(
      "  %-38s %6.1f vehicles, %6.1f read  bare %6.3f ms/step  adapter %6.3f ms/step  %+6.1f %%  "
      "(%.0f vehicle updates/s by SUMO alone)\n",
      name, r.vehicles_in_net / r.steps, r.vehicles_read / r.steps, 1e3 * r.bare_s / r.steps,
      1e3 * r.adapter_s / r.steps, 100.0 * (r.adapter_s - r.bare_s) / r.bare_s, r.vehicles_in_net / r.bare_s);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string sumocfg = argc > 1 ? argv[1] : SUMONAV_KINGSTON_SUMOCFG;
  const double warmup = argc > 2 ? std::atof(argv[2]) : 1200.0;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 2000;
  std::printf("%s: after %.0f s, %d steps of each kind, alternating blocks of 50\n", sumocfg.c_str(), warmup, steps);
  report("getters, every vehicle", compare(sumocfg, warmup, steps, sim::StateExtraction::getters, {}));
  report("getters, 1 in 20 vehicles equipped", compare(sumocfg, warmup, steps, sim::StateExtraction::getters,
                                                       [](const std::string& id) { return hash_name(id) % 20 == 0; }));
  report("subscriptions, every vehicle", compare(sumocfg, warmup, steps, sim::StateExtraction::subscriptions, {}));
  return 0;
}
