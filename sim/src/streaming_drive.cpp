#include "sumonav/sim/streaming_drive.hpp"

#include <cmath>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "vehicle_nav.hpp"

namespace sumonav::sim {
namespace {

// The truth sampled at the IMU's instants: start + i / rate_hz, as run_vehicle samples it.
TruthConfig at_imu_rate(TruthConfig truth, const SensorSuite& suite) {
  truth.rate_hz = suite.imu.rate_hz;
  return truth;
}

const PipelineConfig& explicit_outages_only(const PipelineConfig& config) {
  if (!config.auto_outages.empty()) {
    throw ConfigError("truth.streaming",
                      "auto-placed outages are chosen over the whole drive, which a streaming drive does not know "
                      "before it ends: give the outages as scenario times (start_s, duration_s) or turn streaming off");
  }
  return config;
}

}  // namespace

StreamingDrive::StreamingDrive(std::string vehicle_id, const SensorSuite& suite, const PipelineConfig& config,
                               const TruthConfig& truth, double lookahead_m)
    : id_(std::move(vehicle_id)),
      suite_(suite),
      config_(explicit_outages_only(config)),
      truth_(id_, at_imu_rate(truth, suite), lookahead_m),
      nav_(std::make_unique<VehicleNav>(id_, config_.explicit_outages, suite_, config_)) {}

StreamingDrive::~StreamingDrive() = default;

void StreamingDrive::push(const VehicleState& state) {
  if (std::isnan(start_s_)) {
    start_s_ = state.t_s;
    sensors_ =
        std::make_unique<SensorStream>(id_, state.t_s, std::numeric_limits<double>::infinity(), suite_, nav_->sinks());
  }
  end_s_ = state.t_s;
  // One entry per run of states on the same edge: a vehicle waiting at a light for a minute
  // adds 600 states and no entry.
  if (edges_.empty() || edges_.back().second != state.edge_id) edges_.emplace_back(state.t_s, state.edge_id);
  // Each sample goes to the sensors as it is made: a wait's samples, which come at once when
  // the vehicle moves on (a minute: 6,000), are never held together.
  truth_.push(state, [this](const TruthSample& s) { consume(s); });
}

void StreamingDrive::consume(const TruthSample& s) {
  const SensorStream::TruthAt truth_at = [this, &s](double t_s) {
    // GNSS epochs fall on the IMU grid when the first state does (SUMO steps of 0.01 s
    // multiples at a 100 Hz IMU); between two samples the streaming truth has no value.
    if (std::abs(t_s - s.t_s) > 1e-6) {
      throw DataError("streaming drive of vehicle '" + id_ + "'",
                      "the GNSS epoch at " + format_number(t_s) + " s falls between the truth's samples (" +
                          format_number(s.t_s) + " s is the nearest): the first state (" + format_number(start_s_) +
                          " s) is not on the IMU grid of whole seconds");
    }
    TruthSample at = s;
    at.t_s = t_s;
    return at;
  };
  const SensorStream::EdgeAt edge_at = [this](double t_s) -> const std::string& {
    while (edges_.size() > 1 && edges_[1].first <= t_s + 1e-9) edges_.pop_front();
    return edges_.front().second;
  };
  sensors_->epochs_until(s.t_s, truth_at, edge_at);
  sensors_->imu_instant(s);
  // Only states after the newest sample can still name an epoch's edge.
  edge_at(s.t_s);
  const double whole = std::round(s.t_s);
  if (std::abs(s.t_s - whole) <= 1e-6) {
    const double speed = std::hypot(s.v_enu.x(), s.v_enu.y());
    if (!std::isnan(last_whole_s_)) distance_m_ += 0.5 * (speed + last_whole_speed_mps_) * (whole - last_whole_s_);
    last_whole_s_ = whole;
    last_whole_speed_mps_ = speed;
  }
}

VehicleRun StreamingDrive::finish() {
  truth_.finish([this](const TruthSample& s) { consume(s); });
  edges_.clear();
  VehicleRun run;
  run.vehicle.vehicle = id_;
  run.vehicle.start_s = start_s_;
  run.vehicle.end_s = end_s_;
  run.vehicle.distance_m = distance_m_;
  nav_->finish(run);
  return run;
}

}  // namespace sumonav::sim
