#pragma once
// One equipped vehicle's drive run as its SUMO states arrive (docs/truth.md, "Streaming
// drives"): a StreamingTruth sampled at the IMU rate, the sensors of vehicle_sensors.hpp and
// the navigation of run_vehicle fed each truth sample as soon as it is final, so a drive of any
// length holds a bounded window of its traffic instead of its whole track.
//
// The same models, RNG streams and order of outputs as run_vehicle on the whole track; the
// truth differs from the whole-track truth by the streaming fit's look-ahead error (<= 1 cm,
// 1e-3 rad at the default look-ahead). Study outages are the scenario's explicit ones only:
// auto-placed outages are chosen over the whole drive, which is not known before it ends.

#include <cstddef>
#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sumonav/sim/streaming_truth.hpp"
#include "sumonav/sim/truth_builder.hpp"
#include "sumonav/sim/vehicle_pipeline.hpp"
#include "sumonav/sim/vehicle_sensors.hpp"

namespace sumonav::sim {

class VehicleNav;

class StreamingDrive {
 public:
  /// Default path look-ahead of a streaming drive [m]. StreamingTruth's 44 m meets 1 cm and
  /// 1e-3 rad, but its specific force and angular rate still differ by up to 0.2 m/s^2 and
  /// 1e-2 rad/s, which moves the outage errors of the test grid's probe by up to 23 %; from
  /// 60 m they agree within 0.15 %, at 80 m within 0.05 % (docs/truth.md, "Streaming drives").
  static constexpr double kDefaultLookaheadM = 80.0;

  /// The drive of track `vehicle_id` (its id as TrackCollector names it), with copies of
  /// `suite` (whose pointers must outlive the drive) and `config`. Throws ConfigError when
  /// `config` has auto outages.
  StreamingDrive(std::string vehicle_id, const SensorSuite& suite, const PipelineConfig& config,
                 const TruthConfig& truth, double lookahead_m = kDefaultLookaheadM);
  ~StreamingDrive();
  StreamingDrive(const StreamingDrive&) = delete;
  StreamingDrive& operator=(const StreamingDrive&) = delete;

  /// Takes the track's next SUMO state and runs the sensors and filters over every truth
  /// sample that became final. Throws DataError (the truth's, the models', or a GNSS epoch
  /// that falls between two truth samples: the SUMO step must put the first state on the
  /// IMU grid's phase of whole seconds) naming the vehicle.
  void push(const VehicleState& state);
  /// Ends the track and returns the drive's results (as run_vehicle's). Throws DataError when
  /// fewer than two states came.
  VehicleRun finish();

 private:
  void consume(const TruthSample& s);

  std::string id_;
  SensorSuite suite_;
  PipelineConfig config_;
  StreamingTruth truth_;
  std::unique_ptr<VehicleNav> nav_;
  std::unique_ptr<SensorStream> sensors_;
  std::deque<std::pair<double, std::string>>
      edges_;  // (first time, edge) of each run of states on one edge not yet sampled past
  double start_s_ = std::numeric_limits<double>::quiet_NaN();
  double end_s_ = std::numeric_limits<double>::quiet_NaN();
  // The drive profile's trapezoid distance over the truth at whole seconds (drive_profile).
  double distance_m_ = 0.0;
  double last_whole_s_ = std::numeric_limits<double>::quiet_NaN();
  double last_whole_speed_mps_ = 0.0;
};

}  // namespace sumonav::sim
