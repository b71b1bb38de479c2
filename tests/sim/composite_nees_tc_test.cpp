// NEES of the LC and TC filters against the `adi-mems` preset's own composite errors: the IMU
// and the odometer are sensors::ImuModel and sensors::OdometerModel (turn-on biases, flicker
// instability, warm-up, g-sensitivity, scale factors, misalignment, quantisation, pulse
// counting), not the filters' error models, and each filter runs the tuning sim/filter_tuning
// derives from those sensors, as every scenario does. The GNSS errors here are white at the
// sigmas the receiver reports (the receiver's time-correlated errors are a separate mismatch,
// measured by the NIS in docs/kalman.md). 50 runs; the NEES averaged over runs and over the
// epochs from 10 s on must stay within a factor 2 of its dimension (docs/kalman.md,
// "Consistency against the sensors"). The states with a truth: LC latitude, longitude,
// azimuth and the whole gyro bias (its two parts added); TC all ten.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "composite_nees.hpp"
#include "sumonav/core/earth.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/nav/tc3d_filter.hpp"
#include "sumonav/sensors/imu_model.hpp"
#include "sumonav/sensors/odometer_model.hpp"
#include "sumonav/sim/filter_tuning.hpp"
#include "tc_test_support.hpp"

namespace sumonav::sim {
namespace {

using S = nav::Tc3dStates;

// The time-averaged NEES of the TC filter `cfg` over the composite-error runs, with the mean
// normalised squared error of each state.
test::NeesAverage tc_nees(const nav::Tc3dConfig& cfg, std::array<double, S::size>& per_state) {
  const sensors::ImuConfig imu_cfg = sensors::imu_preset("adi-mems");
  const sensors::OdometerConfig odo_cfg;
  constexpr double kPrSigmaM = 1.0;
  constexpr double kRateSigmaMps = 0.05;
  constexpr double kDuration = 300.0;
  const nav::test::Constellation sky;
  test::NeesAverage nees;
  per_state.fill(0.0);
  for (int run = 0; run < test::kNeesRuns; ++run) {
    sensors::ImuModel imu(imu_cfg, RngStream::derive(2025, static_cast<std::uint64_t>(run), 0, "imu"));
    sensors::OdometerModel odo(odo_cfg, 1.0 / test::kImuDt,
                               RngStream::derive(2025, static_cast<std::uint64_t>(run), 0, "odo"));
    RngStream rng = RngStream::derive(2025, static_cast<std::uint64_t>(run), 0, "gnss");
    nav::test::TruthGenerator tg(nav::test::rounded_rectangle(), nav::test::kingston(), test::kImuDt);
    const nav::test::TruthPoint p0 = tg.current();
    double cb = 120.0, cd = 0.8;
    NavSolution start = test::perturbed_start(p0, cfg.init_pos_sigma_m, cfg.init_azimuth_sigma_rad, rng);
    start.position.h_m += cfg.init_up_sigma_m * rng.normal();
    nav::Tc3dFilter f{cfg};
    f.initialize(start, p0.input.odo_speed_mps, cb + cfg.init_clock_bias_sigma_m * rng.normal(),
                 cd + cfg.init_clock_drift_sigma_mps * rng.normal());
    double odo_scale = 0.0;  // the filter's s: measured = true / (1 - s)
    const auto n = static_cast<long>(std::lround(kDuration / test::kImuDt));
    for (long k = 0; k <= n; ++k) {
      if (k > 0) {
        tg.advance();
        cb += cd * test::kImuDt + std::sqrt(cfg.clock_bias_psd_m2ps * test::kImuDt) * rng.normal();
        cd += std::sqrt(cfg.clock_drift_psd_m2ps3 * test::kImuDt) * rng.normal();
      }
      const nav::test::TruthPoint p = tg.current();
      const TruthSample t = test::truth_sample(p);
      if (const std::optional<OdoSample> o = odo.measure(t)) {
        const double sf = odo.last_error().scale_factor;
        odo_scale = sf / (1.0 + sf);
        f.on_odometer(*o);
      }
      const ImuSample m = imu.measure(t);
      const double gyro_bias_z = test::effective_bias(imu, t, true, 2);
      const double accel_bias_f = test::effective_bias(imu, t, false, 1);
      const double accel_bias_x = test::effective_bias(imu, t, false, 0);
      f.on_imu(m);
      if (k == 0 || k % 100 != 0) continue;
      const nav::test::ReceiverTruth rx{p.position, p.v_enu, cb, cd};
      GnssEpoch ep = nav::test::exact_epoch(sky, p.t_s, rx);
      for (GnssSatObservation& o : ep.observations) {
        o.sigma_m = kPrSigmaM;
        o.sigma_rate_mps = kRateSigmaMps;
        o.pseudorange_m += kPrSigmaM * rng.normal();
        o.pseudorange_rate_mps += kRateSigmaMps * rng.normal();
      }
      f.on_gnss(ep);
      if (p.t_s < 10.0 - 1e-9) continue;
      nav::Tc3dVec e;
      e.segment<3>(S::pos_e) = nav::test::enu_difference_m(p.position, f.riss_state().position);
      e(S::azimuth) = nav::test::angle_difference(p.azimuth_rad, f.riss_state().azimuth_rad);
      e(S::gyro_bias) = gyro_bias_z - f.gyro_bias_radps();
      e(S::odo_scale) = odo_scale - f.odo_scale();
      e(S::accel_bias_f) = accel_bias_f - f.accel_bias_f_mps2();
      e(S::accel_bias_x) = accel_bias_x - f.accel_bias_x_mps2();
      e(S::clock_bias) = cb - f.clock_bias_m();
      e(S::clock_drift) = cd - f.clock_drift_mps();
      nees.sum += e.dot(f.covariance().ldlt().solve(e));
      for (int i = 0; i < S::size; ++i) per_state[static_cast<std::size_t>(i)] += e(i) * e(i) / f.covariance()(i, i);
      ++nees.count;
    }
  }
  for (double& v : per_state) v /= nees.count;
  return nees;
}

void print_states(const std::array<double, S::size>& per_state) {
  for (int i = 0; i < S::size; ++i) {
    std::printf("  state %d: mean e^2 / P_ii %.2f\n", i, per_state[static_cast<std::size_t>(i)]);
  }
}

TEST(CompositeNees, TcWithinAFactorTwoOfItsDimension) {
  const nav::Tc3dConfig cfg = tc3d_tuning(sensors::imu_preset("adi-mems"), sensors::OdometerConfig{});
  std::array<double, S::size> per_state{};
  const test::NeesAverage nees = tc_nees(cfg, per_state);
  test::report_nees("TC", nees, S::size);
  std::printf("  pitch window %d odometer samples (the tuning rule's)\n", cfg.pitch_window);
  print_states(per_state);
  EXPECT_GT(nees.value(), S::size / 2.0);
  EXPECT_LT(nees.value(), S::size * 2.0);
  // The earlier pitch (3 samples: the white speed noise through the slope into a pitch the
  // model does not carry): printed for docs/tc3d.md, not asserted.
  nav::Tc3dConfig short_window = cfg;
  short_window.pitch_window = 3;
  const test::NeesAverage before = tc_nees(short_window, per_state);
  test::report_nees("TC with a 3-sample pitch window", before, S::size);
  print_states(per_state);
}

}  // namespace
}  // namespace sumonav::sim
