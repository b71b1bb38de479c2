#pragma once
// SUMO in a supervised worker process. libsumo is one instance per process and can abort its
// host on some inputs, so a study records each traffic seed's run in a child process
// (`sumonav _traffic-worker`, the same binary). The study follows the recording as the worker
// writes it (its drives run while SUMO does) but stores that traffic's units only once the
// worker succeeded: a crashed worker costs the units of that traffic, never the study.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sumonav/study/study.hpp"

namespace sumonav::cli {

/// The hidden command run in the child:
///   sumonav _traffic-worker SCENARIO --seed N --traffic-seed S [--vehicles A,B] --out FILE
/// Runs SUMO (seeded S) over the scenario's traffic, equips vehicles as `sumonav run` does
/// (study seed N decides the random ones), records the equipped vehicles' states into FILE and
/// writes "t <simulated seconds>" lines on stdout as it goes. When the environment variable
/// SUMONAV_FAULT_ABORT_TRAFFIC_SEED (SUMONAV_FAULT_KILL_TRAFFIC_SEED) equals S it calls
/// std::abort() (raises SIGKILL on itself) after the first step, or after the first step at or
/// past SUMONAV_FAULT_AFTER_S simulated seconds when that is set: the tests of the supervision,
/// documented in docs/monte-carlo.md.
int run_traffic_worker(const std::vector<std::string>& args);

/// Records `request` in the worker and waits for it, killing it when `stop` becomes true (the
/// study's StudyHooks::record_traffic). `on_time` (optional) receives the child's simulated
/// time. request.on_recorded (optional) receives the bytes of the worker's temp recording as
/// they are written (read every 0.1 s, and whenever the worker reports its time); when it
/// throws, the worker is killed, its temp file removed, and the exception rethrown. The recording appears only when the child succeeded (the recorder writes it
/// atomically); the child's stderr is kept in the recording's name + ".log". A child that
/// exits 2, or dies of a signal it raised itself (SUMO's assertions abort, a crash), is bad
/// input; any other failure (exit 1 such as a full disk, SIGKILL or SIGTERM from outside) is
/// retryable. The reason carries the status and the child's last stderr lines (SUMO's own
/// message). Throws Error when the child cannot be started.
study::RecordingOutcome record_traffic_supervised(const study::RecordingRequest& request, const std::atomic<bool>& stop,
                                                  const std::function<void(double t_s)>& on_time);

}  // namespace sumonav::cli
