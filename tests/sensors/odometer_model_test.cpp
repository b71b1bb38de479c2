#include "sumonav/sensors/odometer_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::sensors {
namespace {

constexpr double kTruthHz = 100.0;

// An odometer with every error off: only pulse quantisation remains.
OdometerConfig ideal_odometer() {
  OdometerConfig c;
  c.scale_factor_sigma = 0.0;
  c.scale_factor_drift_sigma = 0.0;
  c.noise_sigma_mps = 0.0;
  c.slip_per_mps2 = 0.0;
  return c;
}

// Runs `seconds` of truth whose forward speed is speed(t), returning every output.
template <class Speed>
std::vector<OdoSample> run(OdometerModel& odo, double seconds, const Speed& speed,
                           std::vector<OdoTrueError>* errors = nullptr) {
  std::vector<OdoSample> out;
  const auto n = static_cast<long>(std::lround(seconds * kTruthHz));
  for (long k = 0; k <= n; ++k) {
    TruthSample t;
    t.t_s = static_cast<double>(k) / kTruthHz;
    t.forward_speed_mps = speed(t.t_s);
    if (const std::optional<OdoSample> s = odo.measure(t)) {
      out.push_back(*s);
      if (errors != nullptr) errors->push_back(odo.last_error());
    }
  }
  return out;
}

TEST(OdometerModel, SpeedIsQuantisedToOnePulsePerInterval) {
  OdometerModel odo(ideal_odometer(), kTruthHz, RngStream(1));
  const double res = 2.0 * units::kPi * 0.31 / (48.0 * 0.1);
  EXPECT_NEAR(odo.speed_resolution_mps(), res, 1e-15);
  const double v = 13.7;
  const std::vector<OdoSample> s = run(odo, 100.0, [&](double) { return v; });
  ASSERT_EQ(s.size(), 1000u);
  EXPECT_NEAR(s.front().t_s, 0.1, 1e-12);
  double sum = 0.0;
  for (const OdoSample& o : s) {
    const double pulses = o.speed_mps / res;
    EXPECT_NEAR(pulses, std::round(pulses), 1e-9);  // whole pulses
    EXPECT_TRUE(std::round(pulses) == std::floor(v / res) || std::round(pulses) == std::ceil(v / res)) << o.speed_mps;
    sum += o.speed_mps;
  }
  // Counting loses at most one pulse over the whole run.
  EXPECT_NEAR(sum / 1000.0, v, res / 1000.0 + 1e-12);
}

TEST(OdometerModel, ExactlyZeroAtStandstillWithEveryErrorOn) {
  OdometerConfig c;  // defaults: scale factor, drift, noise and slip all on
  OdometerModel odo(c, kTruthHz, RngStream(2));
  // Drive, brake hard to a stop at t = 10 s, stand for 20 s, then drive again.
  auto speed = [](double t) {
    if (t < 5.0) return 10.0;
    if (t < 10.0) return 10.0 - 2.0 * (t - 5.0);
    if (t < 30.0) return 0.0;
    return 0.5 * (t - 30.0);
  };
  std::vector<OdoTrueError> e;
  const std::vector<OdoSample> s = run(odo, 40.0, speed, &e);
  int zeros = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k].t_s > 10.0 + 1e-9 && s[k].t_s < 30.0 - 1e-9) {
      EXPECT_EQ(s[k].speed_mps, 0.0) << s[k].t_s;
      EXPECT_EQ(e[k].pulses, 0);
      ++zeros;
    }
  }
  EXPECT_EQ(zeros, 199);
  EXPECT_GT(s.back().speed_mps, 0.0);
}

TEST(OdometerModel, SlipsOnlyAboveTheAccelerationThreshold) {
  OdometerConfig c = ideal_odometer();
  c.slip_accel_threshold_mps2 = 2.5;
  c.slip_per_mps2 = 0.02;
  OdometerModel odo(c, kTruthHz, RngStream(3));
  // 2.4 m/s^2 for 5 s (no slip), 4 m/s^2 for 2 s, cruise, then braking at -5 m/s^2.
  auto speed = [](double t) {
    if (t < 5.0) return 2.0 + 2.4 * t;
    if (t < 7.0) return 14.0 + 4.0 * (t - 5.0);
    if (t < 10.0) return 22.0;
    return std::max(2.0, 22.0 - 5.0 * (t - 10.0));
  };
  std::vector<OdoTrueError> e;
  const std::vector<OdoSample> s = run(odo, 13.0, speed, &e);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double t = s[k].t_s;
    if (t < 5.0 - 1e-9 || (t > 7.0 + 1e-9 && t < 10.0 - 1e-9)) {
      EXPECT_EQ(e[k].slip_speed_mps, 0.0) << t;
    } else if (t > 5.0 + 1e-9 && t < 7.0 - 1e-9) {
      // slip fraction 0.02 * (4 - 2.5) = 0.03 of the speed, wheel faster than the ground
      EXPECT_NEAR(e[k].slip_speed_mps, 0.03 * e[k].true_speed_mps, 1e-9) << t;
    } else if (t > 10.0 + 1e-9 && t < 13.0 - 1e-9) {
      EXPECT_NEAR(e[k].slip_speed_mps, -0.05 * e[k].true_speed_mps, 1e-9) << t;
    }
  }
}

TEST(OdometerModel, ScaleFactorErrorShowsInTheDistance) {
  OdometerConfig c = ideal_odometer();
  c.scale_factor_sigma = 0.01;
  OdometerModel odo(c, kTruthHz, RngStream(4));
  std::vector<OdoTrueError> e;
  const std::vector<OdoSample> s = run(
      odo, 200.0, [](double) { return 20.0; }, &e);
  double measured = 0.0;
  for (const OdoSample& o : s) measured += o.speed_mps * 0.1;
  const double sf = e.front().scale_factor;
  EXPECT_NE(sf, 0.0);
  EXPECT_EQ(e.back().scale_factor, sf);  // no drift configured
  // Distance error within one pulse of the scale-factor error.
  EXPECT_NEAR(measured, 4000.0 * (1.0 + sf), 2.0 * units::kPi * 0.31 / 48.0 + 1e-9);
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_NEAR(e[k].speed_error_mps, s[k].speed_mps - 20.0, 1e-12);
  }
}

TEST(OdometerModel, SameSeedIsIdenticalOtherComponentDiffers) {
  const OdometerConfig c;
  auto speed = [](double t) { return 8.0 + 3.0 * std::sin(0.2 * t); };
  OdometerModel a(c, kTruthHz, RngStream::derive(42, 0, 1, "odometer"));
  OdometerModel b(c, kTruthHz, RngStream::derive(42, 0, 1, "odometer"));
  OdometerModel d(c, kTruthHz, RngStream::derive(42, 0, 1, "odometer-2"));
  const std::vector<OdoSample> sa = run(a, 60.0, speed);
  const std::vector<OdoSample> sb = run(b, 60.0, speed);
  const std::vector<OdoSample> sd = run(d, 60.0, speed);
  ASSERT_EQ(sa.size(), sb.size());
  int differ = 0;
  for (std::size_t k = 0; k < sa.size(); ++k) {
    ASSERT_EQ(sa[k].speed_mps, sb[k].speed_mps);
    if (sa[k].speed_mps != sd[k].speed_mps) ++differ;
  }
  EXPECT_GT(differ, 100);
}

TEST(OdometerModel, RejectsBadRatesTimesAndFields) {
  EXPECT_THROW(OdometerModel(OdometerConfig{}, 95.0, RngStream(1)), ConfigError);
  OdometerConfig bad;
  bad.ticks_per_rev = 0;
  EXPECT_THROW(OdometerModel(bad, kTruthHz, RngStream(1)), ConfigError);
  OdometerModel odo(OdometerConfig{}, kTruthHz, RngStream(1));
  TruthSample t;
  odo.measure(t);
  t.t_s = 0.02;
  EXPECT_THROW(odo.measure(t), DataError);

  const std::vector<OdometerField>& f = odometer_fields();
  auto named = [&](const std::string& key) -> const OdometerField& {
    const OdometerField* field = find_field(f, key);
    if (field == nullptr) throw std::runtime_error("no odometer field " + key);
    return *field;
  };
  OdometerConfig c;
  set_user_value(named("ticks_per_rev"), c, 96.0, "x");
  EXPECT_EQ(c.ticks_per_rev, 96);
  EXPECT_EQ(get_user_value(named("ticks_per_rev"), c), 96.0);
  EXPECT_THROW(set_user_value(named("ticks_per_rev"), c, 48.5, "x"), ConfigError);
  set_user_value(named("scale_factor_ppm"), c, 2000.0, "x");
  EXPECT_DOUBLE_EQ(c.scale_factor_sigma, 2e-3);
  EXPECT_THROW(set_user_value(named("wheel_radius_m"), c, -0.3, "x"), ConfigError);
  for (const OdometerField& field : f) {
    const double v = get_user_value(field, c);
    set_user_value(field, c, v, "x");
    EXPECT_EQ(get_user_value(field, c), v) << field.key;
  }
}

}  // namespace
}  // namespace sumonav::sensors
