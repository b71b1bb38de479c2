// The error-source switches: a source switched off leaves the output, and every other source
// keeps exactly the numbers it has with all sources on (common random numbers).

#include "sumonav/sensors/error_sources.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/sensors/imu_model.hpp"
#include "sumonav/sensors/odometer_model.hpp"

namespace sumonav::sensors {
namespace {

// A turning, accelerating vehicle: every error term acts (g-sensitivity through f_b, the
// scale factors through the rates).
TruthSample moving_truth(double t_s) {
  TruthSample t;
  t.t_s = t_s;
  t.w_ib_b = Eigen::Vector3d(0.01 * std::sin(0.3 * t_s), -0.02, 0.3 * std::sin(0.1 * t_s));
  t.f_b = Eigen::Vector3d(0.5 * std::cos(0.2 * t_s), 1.0 + 0.3 * std::sin(0.05 * t_s), 9.8);
  return t;
}

ImuConfig switched(ImuConfig c, const std::vector<ErrorSource>& on) {
  OdometerConfig odo;
  GnssConfig gnss;
  for (const ErrorSource e : error_sources()) {
    bool keep = false;
    for (const ErrorSource x : on) keep = keep || x == e;
    set_error_source(e, keep, {&c, &odo, &gnss});
  }
  return c;
}

struct ImuErrors {
  std::vector<Eigen::Vector3d> w, f;
};

ImuErrors run_imu(const ImuConfig& c, std::uint64_t seed, int samples) {
  ImuModel imu(c, RngStream(seed));
  ImuErrors e;
  for (int k = 0; k < samples; ++k) {
    imu.measure(moving_truth(k / c.rate_hz));
    e.w.push_back(imu.last_error().w_ib_b_error);
    e.f.push_back(imu.last_error().f_b_error);
  }
  return e;
}

TEST(ErrorSources, NamesRoundTripAndSwitchTheirConfigs) {
  ImuConfig imu = imu_preset("adi-mems");
  OdometerConfig odo;
  GnssConfig gnss;
  const SensorConfigs c{&imu, &odo, &gnss};
  EXPECT_EQ(error_sources().size(), 11u);
  for (const ErrorSource e : error_sources()) {
    EXPECT_EQ(error_source_named(error_source_name(e)), e);
    EXPECT_TRUE(error_source_on(e, c));
    set_error_source(e, false, c);
    EXPECT_FALSE(error_source_on(e, c)) << error_source_name(e);
  }
  EXPECT_EQ(imu.errors, (ImuErrorSwitches{false, false, false, false, false, false, false, false, false}));
  EXPECT_FALSE(odo.errors_enabled);
  EXPECT_FALSE(gnss.errors_enabled);
  EXPECT_FALSE(error_source_named("turn-on"));
  EXPECT_THROW(set_error_source(ErrorSource::gnss, true, {&imu, nullptr, &gnss}), Error);
}

TEST(ErrorSources, EverySourceOffGivesTheTruthExactly) {
  const ImuErrors e = run_imu(switched(imu_preset("adi-mems"), {}), 7, 3000);
  for (std::size_t k = 0; k < e.w.size(); ++k) {
    ASSERT_EQ(e.w[k], Eigen::Vector3d::Zero()) << k;
    ASSERT_EQ(e.f[k], Eigen::Vector3d::Zero()) << k;
  }
}

// The additive sources add up: all of them on is, sample for sample, the sum of each alone.
// A source whose switch shifted another's random numbers would break the sum at once.
TEST(ErrorSources, AdditiveSourcesAloneSumToAllOfThemTogether) {
  const std::vector<ErrorSource> additive{ErrorSource::turn_on,     ErrorSource::bias_instability,
                                          ErrorSource::arw,         ErrorSource::vrw,
                                          ErrorSource::temperature, ErrorSource::g_sensitivity};
  ImuConfig base = imu_preset("adi-mems");
  base.temperature.start_c = 10.0;
  base.temperature.final_c = 35.0;
  base.temperature.warmup_tau_s = 30.0;
  constexpr int kSamples = 12000;  // 120 s: several coarse points of every slow process
  const ImuErrors all = run_imu(switched(base, additive), 11, kSamples);
  std::vector<ImuErrors> alone;
  for (const ErrorSource e : additive) alone.push_back(run_imu(switched(base, {e}), 11, kSamples));
  double largest_w = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (const ImuErrors& a : alone) {
      w += a.w[static_cast<std::size_t>(k)];
      f += a.f[static_cast<std::size_t>(k)];
    }
    const auto i = static_cast<std::size_t>(k);
    ASSERT_LT((all.w[i] - w).norm(), 1e-15 + 1e-12 * all.w[i].norm()) << k;
    ASSERT_LT((all.f[i] - f).norm(), 1e-13 + 1e-12 * all.f[i].norm()) << k;
    largest_w = std::max(largest_w, all.w[i].norm());
  }
  EXPECT_GT(largest_w, 1e-3);  // the sources did act (turn-on sigma 0.5 deg/s = 8.7e-3 rad/s)
}

// Scale factor alone: exactly (s x + a |x| + q x^2) with the constants the all-on unit drew.
TEST(ErrorSources, ScaleFactorAloneUsesTheConstantsOfTheFullUnit) {
  const ImuConfig full = switched(imu_preset("adi-mems"), error_sources());
  ImuModel reference(full, RngStream(5));
  const TriadRealisation drawn = reference.realisation().gyro;
  ImuConfig c = switched(imu_preset("adi-mems"), {ErrorSource::scale_factor});
  ImuModel imu(c, RngStream(5));
  for (int k = 0; k < 500; ++k) {
    const TruthSample t = moving_truth(k / c.rate_hz);
    imu.measure(t);
    for (int i = 0; i < 3; ++i) {
      const double x = t.w_ib_b[i];
      const double expected = drawn.scale_factor[i] * x + drawn.asymmetry[i] * std::abs(x) + drawn.quadratic[i] * x * x;
      ASSERT_NEAR(imu.last_error().w_ib_b_error[i], expected, 1e-17 + 1e-12 * std::abs(x)) << k << " " << i;
    }
  }
  EXPECT_GT(drawn.scale_factor.norm(), 0.0);
}

TEST(ErrorSources, OdometerWithErrorsOffKeepsOnlyThePulseQuantisation) {
  OdometerConfig c;
  c.errors_enabled = false;
  c.slip_accel_threshold_mps2 = 0.5;  // the drive below would slip with errors on
  OdometerModel odo(c, 100.0, RngStream(3));
  const double pulse_m = 2.0 * 3.14159265358979323846 * c.wheel_radius_m / c.ticks_per_rev;
  double true_m = 0.0;
  double measured_m = 0.0;
  for (int k = 0; k <= 6000; ++k) {
    TruthSample t;
    t.t_s = k / 100.0;
    t.forward_speed_mps = 5.0 + 10.0 * std::sin(0.2 * t.t_s) * std::sin(0.2 * t.t_s);
    if (const std::optional<OdoSample> s = odo.measure(t)) {
      const OdoTrueError& e = odo.last_error();
      ASSERT_EQ(e.scale_factor, 0.0);
      ASSERT_EQ(e.slip_speed_mps, 0.0);
      ASSERT_EQ(e.noise_speed_mps, 0.0);
      true_m += e.true_speed_mps * 0.1;
      measured_m += s->speed_mps * 0.1;
    }
  }
  // Quantisation never accumulates: the counted distance stays within one pulse of the truth.
  EXPECT_LT(std::abs(measured_m - true_m), pulse_m + 1e-9);
  EXPECT_GT(true_m, 500.0);
}

}  // namespace
}  // namespace sumonav::sensors
