#include "sumonav/sim/vehicle_sensors.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sumonav/core/rng.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/sensors/gnss_receiver.hpp"

namespace sumonav::sim {

SensorStream::SensorStream(const std::string& vehicle, double start_s, double end_s, const SensorSuite& suite,
                           const SensorSinks& sinks)
    : suite_(suite),
      sinks_(sinks),
      imu_(suite.imu, seeds::imu(suite.seed, suite.run, vehicle)),
      odo_(suite.odometer, suite.imu.rate_hz, seeds::odometer(suite.seed, suite.run, vehicle)) {
  if (suite.sky == nullptr) return;
  gnss_.emplace(suite.gnss, *suite.sky, suite.canyon, suite.outages,
                seeds::gnss_receiver(suite.seed, suite.run, vehicle));
  const double rate = suite.sky->rate_hz();
  const double first = std::ceil(start_s * rate - 1e-9);
  const double last = std::min(std::floor(end_s * rate + 1e-9), static_cast<double>(suite.sky->epochs()) - 1.0);
  if (first >= 0.0 && last >= first) {
    epoch_ = static_cast<std::size_t>(first);
    last_epoch_ = static_cast<std::size_t>(last);
    has_epochs_ = true;
  }
}

void SensorStream::epochs_until(double t_s, const TruthAt& truth_at, const EdgeAt& edge_at) {
  while (has_epochs_ && epoch_ <= last_epoch_ && suite_.sky->epoch(epoch_).t_s <= t_s + 1e-9) {
    const TruthSample at_epoch = truth_at(suite_.sky->epoch(epoch_).t_s);
    const GnssEpoch e = gnss_->observe(epoch_, at_epoch, edge_at(at_epoch.t_s));
    if (sinks_.gnss) sinks_.gnss(at_epoch, e);
    ++epoch_;
  }
}

void SensorStream::imu_instant(const TruthSample& s) {
  const ImuSample m = imu_.measure(s);
  // A wheel-speed sample at t is known when the IMU interval ending at t is processed.
  if (const std::optional<OdoSample> o = odo_.measure(s)) {
    if (sinks_.odometer) sinks_.odometer(*o, odo_.last_error());
  }
  if (sinks_.imu) sinks_.imu(s, m, imu_.last_error());
}

void synthesize_sensors(const TruthTrajectory& truth, const VehicleTrack& track, const SensorSuite& suite,
                        const SensorSinks& sinks) {
  SensorStream stream(track.vehicle_id, truth.start_s(), truth.end_s(), suite, sinks);
  const double dt = 1.0 / suite.imu.rate_hz;
  const auto count = static_cast<long long>(std::floor((truth.end_s() - truth.start_s()) / dt + 1e-9)) + 1;
  std::size_t state = 0;  // SUMO state at or before the GNSS epoch, for its edge
  const SensorStream::EdgeAt edge_at = [&](double t_s) -> const std::string& {
    while (state + 1 < track.states.size() && track.states[state + 1].t_s <= t_s + 1e-9) ++state;
    return track.states[state].edge_id;
  };
  const SensorStream::TruthAt truth_at = [&truth](double t_s) { return truth.at(t_s); };
  for (long long i = 0; i < count; ++i) {
    const double t = truth.start_s() + static_cast<double>(i) * dt;
    stream.epochs_until(t, truth_at, edge_at);  // GNSS epochs up to this IMU time first: sinks see time order
    stream.imu_instant(truth.at(t));
  }
  stream.epochs_until(truth.end_s(), truth_at, edge_at);
}

}  // namespace sumonav::sim
