#pragma once
// SUMO over TraCI (libtraci): the same TrafficSource as the embedded adapter, for a SUMO or
// sumo-gui that runs as its own process on loopback, so a user can watch the fleet in
// sumo-gui while sumonav reads it. Slower than the embedded adapter (every call is a socket
// round trip); the states are identical for the same SUMO arguments.
//
// Several sessions may be alive at once in one process, and be stepped interleaved or from
// different threads: each has its own libtraci connection (label), every call switches to it
// under one process-wide lock, and destroying a session closes only its own connection.

#include <functional>
#include <memory>
#include <string>

#include "sumonav/sim/sumo_simulation.hpp"

namespace sumonav::sim {

class SumoTraciSimulation final : public TrafficSource {
 public:
  /// Connects to a SUMO already started with `--remote-port port` on `host`. `config` names
  /// the same network (for its projection), the extraction settings and the step length; its
  /// demand files are validated. On loopback it waits up to `retries` seconds for SUMO to
  /// listen and then connects once; to another host it tries `retries` more times, a second
  /// apart (libtraci reports each try on stdout). Throws DataError when no SUMO answers, and
  /// when SUMO's step length (the server's, Simulation::getDeltaT) is not config.step_s (both
  /// values named).
  SumoTraciSimulation(const SumoConfig& config, int port, const std::string& host = "localhost", int retries = 10);
  /// Starts `binary` ("sumo" or "sumo-gui", from PATH) directly (no shell) with
  /// sumo_arguments(config) and --remote-port on a free loopback port, waits for it to listen
  /// (at most 30 s; a SUMO that exits on bad input is reported at once with its message) and
  /// connects to it. The SUMO process ends with this object. Throws DataError as the
  /// constructor (SUMO rounds its step to 1 ms, so a config.step_s of 0.1234 s disagrees).
  static std::unique_ptr<SumoTraciSimulation> launch(const SumoConfig& config, const std::string& binary = "sumo");
  ~SumoTraciSimulation() override;
  SumoTraciSimulation(const SumoTraciSimulation&) = delete;
  SumoTraciSimulation& operator=(const SumoTraciSimulation&) = delete;

  bool step(TrafficStep& out) override;
  /// The step length the SUMO server runs with [s], read from it at the connection.
  double step_length_s() const override;
  const maps::NetProjection& projection() const override;
  /// As SumoSimulation::select.
  void select(std::function<bool(const std::string&)> selector);
  /// As SumoSimulation::skip_geodetic.
  void skip_geodetic();

 private:
  SumoTraciSimulation();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sumonav::sim
