#pragma once
// SUMO over TraCI (libtraci): the same TrafficSource as the embedded adapter, for a SUMO or
// sumo-gui that runs as its own process on loopback, so a user can watch the fleet in
// sumo-gui while sumonav reads it. Slower than the embedded adapter (every call is a socket
// round trip); the states are identical for the same SUMO arguments.

#include <functional>
#include <memory>
#include <string>

#include "sumonav/sim/sumo_simulation.hpp"

namespace sumonav::sim {

class SumoTraciSimulation final : public TrafficSource {
 public:
  /// Connects to a SUMO already started with `--remote-port port` on `host`. `config` names
  /// the same network (for its projection) and the extraction settings; its demand files are
  /// validated. Tries `retries` more times, a second apart (libtraci reports each try on
  /// stdout). Throws DataError when no SUMO answers.
  SumoTraciSimulation(const SumoConfig& config, int port, const std::string& host = "localhost", int retries = 10);
  /// Starts `binary` ("sumo" or "sumo-gui", from PATH) directly (no shell) with
  /// sumo_arguments(config) and --remote-port on a free loopback port, waits for it to listen
  /// (at most 30 s; a SUMO that exits on bad input is reported at once with its message) and
  /// connects to it. The SUMO process ends with this object.
  static std::unique_ptr<SumoTraciSimulation> launch(const SumoConfig& config, const std::string& binary = "sumo");
  ~SumoTraciSimulation() override;
  SumoTraciSimulation(const SumoTraciSimulation&) = delete;
  SumoTraciSimulation& operator=(const SumoTraciSimulation&) = delete;

  bool step(TrafficStep& out) override;
  double step_length_s() const override;
  const maps::NetProjection& projection() const override;
  /// As SumoSimulation::select.
  void select(std::function<bool(const std::string&)> selector);

 private:
  SumoTraciSimulation();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sumonav::sim
