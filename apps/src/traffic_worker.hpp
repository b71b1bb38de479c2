#pragma once
// SUMO in a supervised worker process. libsumo is one instance per process and can abort its
// host on some inputs, so a study records each traffic seed's run in a child process
// (`sumonav _traffic-worker`, the same binary) and only replays the finished recording: a
// crashed worker costs the units of that traffic, never the study.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sumonav::cli {

/// The hidden command run in the child:
///   sumonav _traffic-worker SCENARIO --seed N --traffic-seed S [--vehicles A,B] --out FILE
/// Runs SUMO (seeded S) over the scenario's traffic, equips vehicles as `sumonav run` does
/// (study seed N decides the random ones), records the equipped vehicles' states into FILE and
/// writes "t <simulated seconds>" lines on stdout as it goes. When the environment variable
/// SUMONAV_FAULT_ABORT_TRAFFIC_SEED equals S it calls std::abort() after the first step (the
/// test of the supervision; documented in docs/monte-carlo.md).
int run_traffic_worker(const std::vector<std::string>& args);

/// What became of one supervised recording.
struct WorkerOutcome {
  bool ok = false;
  bool interrupted = false;  ///< `stop` was raised; the child was killed, nothing recorded
  bool bad_input = false;    ///< the child exited 2: the scenario's traffic is bad input, not a crash
  std::string reason;        ///< why it failed: exit status or signal, and the child's last stderr lines
};

/// Runs the worker for `scenario_path` and waits for it, killing it when `stop` becomes true.
/// `on_time` (optional) receives the child's simulated time. The recording appears at
/// `recording` only when the child succeeded (the recorder writes it atomically); the child's
/// stderr is kept in `recording` + ".log". Throws Error when the child cannot be started.
WorkerOutcome record_traffic_supervised(const std::string& scenario_path, std::uint64_t study_seed,
                                        std::uint64_t traffic_seed, const std::vector<std::string>& vehicles,
                                        const std::string& recording, const std::atomic<bool>& stop,
                                        const std::function<void(double t_s)>& on_time);

}  // namespace sumonav::cli
