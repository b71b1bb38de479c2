#pragma once
// SUMO embedded through libsumo: the only part of sumonav that talks to SUMO. libsumo is a
// process-wide singleton, so at most one SumoSimulation may exist in a process at a time;
// Monte Carlo studies reuse one traffic run through TrafficRecorder / TrafficReplay, and
// parallel traffic runs use separate processes.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/geodesy.hpp"
#include "sumonav/sim/traffic_source.hpp"

namespace sumonav::sim {

/// How vehicle states are read each step.
enum class StateExtraction {
  getters,        ///< one libsumo getter call per variable (measured fastest, docs/performance.md)
  subscriptions,  ///< variable subscriptions, one result map per vehicle
};

struct SumoConfig {
  std::string sumocfg;  ///< a .sumocfg, or else the files below
  std::string net_file;
  std::vector<std::string> route_files;
  std::vector<std::string> additional_files;
  double step_s = 0.1;  ///< SUMO step length [s]
  double begin_s = 0.0;
  double end_s = -1.0;  ///< < 0: run until no vehicle is left
  /// Lateral lane changes take this long [s] (SUMO --lanechange.duration); 0 makes vehicles
  /// jump a lane width in one step, which no real vehicle does.
  double lanechange_duration_s = 3.0;
  std::uint64_t seed = 42;              ///< SUMO's own random seed
  std::vector<std::string> extra_args;  ///< passed to SUMO unchanged
  std::optional<Geodetic> origin;       ///< places an unprojected network
  StateExtraction extraction = StateExtraction::getters;
  /// When not empty, only these vehicles' states are read (all are still simulated).
  std::vector<std::string> only_vehicles;
};

/// Takes begin, step length, seed and lane-change duration from the .sumocfg that `config`
/// names, where the file sets them, so that sumo_arguments() (which always passes them)
/// repeats the file's values rather than overriding them. Throws DataError for a malformed
/// value.
void adopt_sumocfg_settings(SumoConfig& config);

/// The network file SUMO runs on: `net_file`, or the one the .sumocfg names (resolved against
/// the .sumocfg's folder). Throws DataError when the .sumocfg names none.
std::string resolved_net_file(const SumoConfig& config);

/// The SUMO command-line arguments a config stands for (without the program name).
std::vector<std::string> sumo_arguments(const SumoConfig& config, const std::string& error_log);

class SumoSimulation final : public TrafficSource {
 public:
  /// Loads the simulation. Throws ConfigError when another SumoSimulation is alive in this
  /// process or the config names no network, and DataError with SUMO's own message when SUMO
  /// rejects the input.
  explicit SumoSimulation(const SumoConfig& config);
  ~SumoSimulation() override;
  SumoSimulation(const SumoSimulation&) = delete;
  SumoSimulation& operator=(const SumoSimulation&) = delete;

  /// True while a thread of this process is inside libsumo (loading or stepping a
  /// simulation): an abort then is SUMO's. Async-signal-safe: a signal handler may ask it.
  static bool inside_sumo() noexcept;

  bool step(TrafficStep& out) override;
  /// SUMO's own step length (getDeltaT() once loaded) [s]; the constructor throws DataError
  /// when it is not the configuration's (SUMO rounds to milliseconds).
  double step_length_s() const override;
  const maps::NetProjection& projection() const override;

  /// Reads states only of vehicles for which `selector(id)` is true, decided once, when the
  /// vehicle departs (together with SumoConfig::only_vehicles). Call before the first step.
  /// Reading fewer vehicles is what keeps the adapter cheap: see docs/performance.md.
  void select(std::function<bool(const std::string&)> selector);
  /// From now on leaves each state's `position` NaN instead of converting its x/y/z to WGS84
  /// (GeographicLib's transverse Mercator, about 0.5 us a state), for a caller that only
  /// records the states: the recording keeps x/y/z and a replay converts them.
  void skip_geodetic();

  /// One SUMO step without reading any state, for measuring SUMO's own cost (it keeps only
  /// the departure bookkeeping, so it may alternate with step()). Returns the number of
  /// vehicles in the network afterwards.
  int bare_step();
  double time_s() const;
  /// Vehicles in the network now (selected or not).
  int vehicles_in_network() const;
  /// SUMO's own conversion of network x/y [m] to WGS84 (for checking NetProjection).
  Geodetic sumo_geo(double x_m, double y_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sumonav::sim
