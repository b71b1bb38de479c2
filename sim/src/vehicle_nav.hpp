#pragma once
// The navigation side of one equipped vehicle's drive, shared by the whole-track pipeline
// (run_vehicle) and the streaming drive: its NavSession, the sky-plot recorder and the
// per-system availability tally behind one set of sensor sinks, and the drive's results.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sumonav/sensors/gnss_availability.hpp"
#include "sumonav/sim/nav_session.hpp"
#include "sumonav/sim/vehicle_pipeline.hpp"
#include "sumonav/sim/vehicle_sensors.hpp"

namespace sumonav::sim {

// The satellites' paths across the sky, sampled every `interval_s`, labelled as received.
class SkyRecorder {
 public:
  explicit SkyRecorder(double interval_s) : interval_s_(interval_s) {}
  void add(const GnssEpoch& e);
  std::vector<results::SkyTrack> tracks() const;

 private:
  void point(GnssSystem system, int prn, double t_s, double az_rad, double el_rad, const char* label);
  double interval_s_;
  double next_s_ = -1e300;
  std::map<std::pair<GnssSystem, int>, std::vector<results::SkyPoint>> by_satellite_;
};

class VehicleNav {
 public:
  /// The session of `vehicle` with its study outages; `suite` and `config` outlive this.
  VehicleNav(const std::string& vehicle, std::vector<sensors::Outage> outages, const SensorSuite& suite,
             const PipelineConfig& config);
  VehicleNav(const VehicleNav&) = delete;
  VehicleNav& operator=(const VehicleNav&) = delete;

  /// What the sensors feed (they point into this object).
  const SensorSinks& sinks() const noexcept { return sinks_; }
  /// Fills the session's part of `run` (epochs, fixes, start, outages, tracks, sky, or the
  /// reason the filters never started); run.vehicle's id, span and distance are the caller's.
  void finish(VehicleRun& run) const;

 private:
  const SensorSuite& suite_;
  const PipelineConfig& config_;
  std::string vehicle_;
  double start_speed_mps_;
  NavSession session_;
  SkyRecorder sky_;
  bool multi_system_;
  sensors::AvailabilityTally availability_;
  SensorSinks sinks_;
};

}  // namespace sumonav::sim
