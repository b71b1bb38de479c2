#include "sumonav/sim/vehicle_sensors.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sumonav/core/rng.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/sensors/gnss_receiver.hpp"

namespace sumonav::sim {

void synthesize_sensors(const TruthTrajectory& truth, const VehicleTrack& track, const SensorSuite& suite,
                        const SensorSinks& sinks) {
  sensors::ImuModel imu(suite.imu, seeds::imu(suite.seed, suite.run, track.vehicle_id));
  sensors::OdometerModel odo(suite.odometer, suite.imu.rate_hz,
                             seeds::odometer(suite.seed, suite.run, track.vehicle_id));
  std::optional<sensors::GnssReceiver> gnss;
  std::size_t epoch = 0;
  std::size_t last_epoch = 0;
  bool has_epochs = false;
  if (suite.sky != nullptr) {
    gnss.emplace(suite.gnss, *suite.sky, suite.canyon, suite.outages,
                 seeds::gnss_receiver(suite.seed, suite.run, track.vehicle_id));
    const double rate = suite.sky->rate_hz();
    const double first = std::ceil(truth.start_s() * rate - 1e-9);
    const double last =
        std::min(std::floor(truth.end_s() * rate + 1e-9), static_cast<double>(suite.sky->epochs()) - 1.0);
    if (first >= 0.0 && last >= first) {
      epoch = static_cast<std::size_t>(first);
      last_epoch = static_cast<std::size_t>(last);
      has_epochs = true;
    }
  }
  const double dt = 1.0 / suite.imu.rate_hz;
  const auto count = static_cast<long long>(std::floor((truth.end_s() - truth.start_s()) / dt + 1e-9)) + 1;
  std::size_t state = 0;  // SUMO state at or before the GNSS epoch, for its edge
  const auto edge_at = [&](double t_s) -> const std::string& {
    while (state + 1 < track.states.size() && track.states[state + 1].t_s <= t_s + 1e-9) ++state;
    return track.states[state].edge_id;
  };
  const auto emit_epochs_until = [&](double t_s) {
    while (has_epochs && epoch <= last_epoch && suite.sky->epoch(epoch).t_s <= t_s + 1e-9) {
      const TruthSample at_epoch = truth.at(suite.sky->epoch(epoch).t_s);
      const GnssEpoch e = gnss->observe(epoch, at_epoch, edge_at(at_epoch.t_s));
      if (sinks.gnss) sinks.gnss(at_epoch, e);
      ++epoch;
    }
  };
  for (long long i = 0; i < count; ++i) {
    const double t = truth.start_s() + static_cast<double>(i) * dt;
    emit_epochs_until(t);  // GNSS epochs up to this IMU time first, so sinks see time order
    const TruthSample s = truth.at(t);
    const ImuSample m = imu.measure(s);
    // A wheel-speed sample at t is known when the IMU interval ending at t is processed.
    if (const std::optional<OdoSample> o = odo.measure(s)) {
      if (sinks.odometer) sinks.odometer(*o, odo.last_error());
    }
    if (sinks.imu) sinks.imu(s, m, imu.last_error());
  }
  emit_epochs_until(truth.end_s());
}

}  // namespace sumonav::sim
