#pragma once
// One vehicle's sensors over its whole drive: the IMU and the odometer sampled from its truth
// at the IMU rate, the GNSS receiver at every sky epoch the drive covers, each with its own
// RNG stream derived from (study seed, run, vehicle, component), so a vehicle's measurements
// never depend on which other vehicles run or in which order.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "sumonav/core/types.hpp"
#include "sumonav/sensors/canyon_visibility.hpp"
#include "sumonav/sensors/gnss_receiver.hpp"
#include "sumonav/sensors/gnss_config.hpp"
#include "sumonav/sensors/imu_config.hpp"
#include "sumonav/sensors/imu_model.hpp"
#include "sumonav/sensors/odometer_config.hpp"
#include "sumonav/sensors/odometer_model.hpp"
#include "sumonav/sensors/outage_schedule.hpp"
#include "sumonav/sensors/satellite_sky.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim {

/// What every vehicle of a run shares. Pointers must outlive the synthesis; canyon and
/// outages may be null.
struct SensorSuite {
  sensors::ImuConfig imu;
  sensors::OdometerConfig odometer;
  sensors::GnssConfig gnss;
  const sensors::SatelliteSky* sky = nullptr;
  const sensors::CanyonVisibility* canyon = nullptr;
  const sensors::OutageSchedule* outages = nullptr;
  std::uint64_t seed = 0;
  std::uint64_t run = 0;
};

/// Receives the measurements in time order: at each IMU instant t, first the GNSS epochs up to
/// t, then the odometer sample at t (when one falls there), then the IMU sample at t.
struct SensorSinks {
  std::function<void(const TruthSample&, const ImuSample&, const sensors::ImuTrueError&)> imu;
  std::function<void(const OdoSample&, const sensors::OdoTrueError&)> odometer;
  std::function<void(const TruthSample&, const GnssEpoch&)> gnss;
};

/// One vehicle's sensor models fed one truth instant at a time, for the whole-track and the
/// streaming drives alike: the same models, RNG streams and order of outputs.
class SensorStream {
 public:
  /// The truth at a GNSS epoch's time [s] (throws when it cannot give it).
  using TruthAt = std::function<TruthSample(double t_s)>;
  /// The SUMO edge the vehicle is on at a time [s] (for edge zones).
  using EdgeAt = std::function<const std::string&(double t_s)>;

  /// The sensors of `vehicle` for a drive from `start_s` to `end_s` [s] (end_s infinite when
  /// not known yet: the caller then stops at the drive's last instant).
  SensorStream(const std::string& vehicle, double start_s, double end_s, const SensorSuite& suite,
               const SensorSinks& sinks);

  /// Observes the GNSS epochs not observed yet whose time is <= t_s (within 1e-9 s).
  void epochs_until(double t_s, const TruthAt& truth_at, const EdgeAt& edge_at);
  /// The odometer (when a sample falls at s.t_s) and the IMU at one IMU instant.
  void imu_instant(const TruthSample& s);

 private:
  const SensorSuite& suite_;
  const SensorSinks& sinks_;
  sensors::ImuModel imu_;
  sensors::OdometerModel odo_;
  std::optional<sensors::GnssReceiver> gnss_;
  std::size_t epoch_ = 0;
  std::size_t last_epoch_ = 0;
  bool has_epochs_ = false;
};

/// Runs the sensors over `truth` (IMU samples at start + i / imu.rate_hz while inside the
/// truth's span; GNSS at the sky epochs inside it). `track` gives the SUMO edge at each epoch
/// for edge zones. Throws DataError / ConfigError from the models.
void synthesize_sensors(const TruthTrajectory& truth, const VehicleTrack& track, const SensorSuite& suite,
                        const SensorSinks& sinks);

}  // namespace sumonav::sim
