// The LC KF-PCI's pseudo-outage target (docs/lc2d.md, "KF-PCI targets"): the shadow's closed
// form against the KF's own outage prediction, and what training on it learns.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "lc_test_support.hpp"
#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/nav/lc2d_kf_pci.hpp"

namespace sumonav::nav {
namespace {

using test::Drive;
using test::Outage;
using test::SensorErrorModel;
using test::SensorStream;

using test::drive_900s;
using test::kGnssEvery;
using test::kOdoEvery;

// The filter's stochastic model (its Gauss-Markov bias at `gm_share` of the sigma the filter
// assumes) plus a temperature-driven bias drift it does not model.
SensorErrorModel errors(const Lc2dConfig& c, double k_temp_radps_per_c, double gm_share = 1.0) {
  SensorErrorModel e = test::filter_model_errors(c);
  e.gyro_bias_sigma0 *= gm_share;
  e.gyro_bias_gm_sigma *= gm_share;
  e.k_temp_radps_per_c = k_temp_radps_per_c;
  return e;
}

double wrap(double a) { return std::remainder(a, 2.0 * test::kPi); }

// Two KFs on one stream, one losing its fixes at t0: the one that keeps them, plus the closed
// form from its own estimates, gives the other's azimuth through the outage.
TEST(Lc2dPseudoOutage, ClosedFormIsTheKfsOwnOutagePrediction) {
  const Lc2dConfig cfg;
  const Drive& d = drive_900s();
  const SensorStream s = test::make_stream(d, errors(cfg, 2e-5), 3);
  const double t0 = 400.0;
  const double horizon = 120.0;
  Lc2dFilter cut{cfg};
  Lc2dFilter kept{cfg};
  std::vector<double> cut_az, kept_az, kept_acs, t_epoch;
  Lc2dSensorEstimates at_start;
  double acs_start = 0.0;
  test::run_stream(kept, s, kOdoEvery, kGnssEvery, {}, [&](std::size_t k, bool gnss) {
    if (!gnss) return;
    const double t = s.imu[k].t_s;
    if (std::abs(t - (t0 - 1.0)) < 1e-6) {
      at_start = kept.sensor_estimates();
      acs_start = kept.accumulated_azimuth_correction_rad();
    }
    if (t >= t0 && t <= t0 - 1.0 + horizon + 1e-6) {
      kept_az.push_back(kept.nominal().azimuth_rad);
      kept_acs.push_back(kept.accumulated_azimuth_correction_rad());
      t_epoch.push_back(t);
    }
  });
  test::run_stream(cut, s, kOdoEvery, kGnssEvery, {{t0, t0 + horizon}}, [&](std::size_t k, bool gnss) {
    const double t = s.imu[k].t_s;
    if (gnss && t >= t0 && t <= t0 - 1.0 + horizon + 1e-6) cut_az.push_back(cut.nominal().azimuth_rad);
  });
  ASSERT_EQ(cut_az.size(), kept_az.size());
  ASSERT_EQ(cut_az.size(), 120u);
  double worst = 0.0;
  double largest = 0.0;
  for (std::size_t i = 0; i < cut_az.size(); ++i) {
    const double tau = t_epoch[i] - (t0 - 1.0);
    const double e = pseudo_outage_azimuth_error(tau, at_start.gyro_bias_radps, at_start.gyro_bias_gm_radps,
                                                 cfg.gyro_bias_gm_tau_s, kept_acs[i] - acs_start);
    worst = std::max(worst, std::abs(wrap(cut_az[i] - (kept_az[i] + e))));
    largest = std::max(largest, std::abs(e));
  }
  RecordProperty("largest_error_rad", std::to_string(largest));
  RecordProperty("closed_form_residual_rad", std::to_string(worst));
  EXPECT_GT(largest, 5e-3);  // the outage's azimuth error is there to predict
  EXPECT_LT(worst, 2e-5);    // the Earth-rate and transport-rate coupling the closed form leaves out
}

struct Gains {
  double kf_rms = 0.0;
  double pci_rms = 0.0;
  int fitted = 0;
  int gated = 0;
};

// Three 120 s outages per drive, `seeds` drives: the mean outage RMS of KF and KF-PCI.
// An IMU switched on cold: T(t) = 30 - 35 exp(-t / 900 s) [degC], read exactly, and a gyro
// bias of k_temp (T(t) - T(0)) on top of `em`'s errors.
void add_warm_up(SensorStream& s, double k_temp_radps_per_c) {
  const auto temperature = [](double t) { return 30.0 - 35.0 * std::exp(-t / 900.0); };
  const double t0 = temperature(0.0);
  for (ImuSample& m : s.imu) {
    m.temp_c = temperature(m.t_s);
    m.w_ib_b.z() += k_temp_radps_per_c * (m.temp_c - t0);
  }
}

Gains run(const PciAidingConfig& pc, const SensorErrorModel& em, int seeds, double k_temp = 0.0) {
  const Lc2dConfig cfg;
  const Drive& d = drive_900s();
  const std::vector<Outage> outages{{330.0, 450.0}, {540.0, 660.0}, {760.0, 880.0}};
  Gains g;
  int n_outages = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    SensorStream s = test::make_stream(d, em, static_cast<std::uint64_t>(100 + seed));
    if (k_temp != 0.0) add_warm_up(s, k_temp);
    Lc2dKfPci f{cfg, pc};
    std::vector<double> se_kf(outages.size(), 0.0), se_pci(outages.size(), 0.0);
    std::vector<int> n(outages.size(), 0);
    test::run_stream(f, s, kOdoEvery, kGnssEvery, outages, [&](std::size_t k, bool) {
      const double t = d.points[k].t_s;
      for (std::size_t i = 0; i < outages.size(); ++i) {
        if (t < outages[i].start_s || t >= outages[i].end_s) continue;
        const double ek = test::horizontal_error_m(f.kf_solution(), d.points[k]);
        const double ep = test::horizontal_error_m(f.solution(), d.points[k]);
        se_kf[i] += ek * ek;
        se_pci[i] += ep * ep;
        ++n[i];
      }
    });
    for (std::size_t i = 0; i < outages.size(); ++i) {
      g.kf_rms += std::sqrt(se_kf[i] / n[i]);
      g.pci_rms += std::sqrt(se_pci[i] / n[i]);
      ++n_outages;
    }
    for (const LcPciOutageReport& r : f.outage_reports()) {
      g.fitted += r.fitted ? 1 : 0;
      g.gated += r.gated ? 1 : 0;
    }
  }
  g.kf_rms /= n_outages;
  g.pci_rms /= n_outages;
  return g;
}

// The pseudo-outage KF-PCI; with a hold-out gate, the one of kfpci-warmup.yaml.
PciAidingConfig pseudo_outage(std::vector<LcPciInput> inputs, double validation_s) {
  PciAidingConfig pc;
  pc.target = LcPciTarget::pseudo_outage;
  pc.pseudo_outage.horizon_s = 120.0;
  pc.inputs = std::move(inputs);
  pc.fit.max_lag = 0;
  if (validation_s > 0.0) {
    pc.window_s = 600.0;
    pc.validation_s = validation_s;
    pc.validation_max_ratio = 0.7;
  }
  return pc;
}

// A bias drifting with the IMU's temperature over a cold start (the filter's Gauss-Markov
// wander small beside it), which the KF's bias model follows only with a lag: the seed's
// one-epoch target cannot see it; pseudo-outage training removes most of the outage error.
TEST(Lc2dPseudoOutage, LearnsATemperatureDriftTheOneEpochTargetCannot) {
  // 1e-4 rad/s per degC (21 deg/h/K): 3e-3 rad/s of drift over the warm-up; the odometer's
  // Gauss-Markov speed error, which no azimuth correction can remove, small too.
  const double k_temp = 1e-4;
  SensorErrorModel em = errors(Lc2dConfig{}, 0.0, 0.02);
  em.odo_accel_sigma *= 0.05;
  em.gyro_arw *= 0.1;
  const Gains paper = run(PciAidingConfig{}, em, 4, k_temp);
  const Gains pseudo =
      run(pseudo_outage(
              {LcPciInput::time_since_outage, LcPciInput::temperature_change, LcPciInput::temperature_integral}, 0.0),
          em, 4, k_temp);
  std::printf(
      "[ LC PCI   ] temperature drift: KF %.2f m, KF-PCI paper target %.2f m, pseudo-outage %.2f m (%d fitted)\n",
      paper.kf_rms, paper.pci_rms, pseudo.pci_rms, pseudo.fitted);
  EXPECT_NEAR(paper.kf_rms, pseudo.kf_rms, 1e-9);  // one KF, whatever its PCI does
  EXPECT_GT(paper.pci_rms, 0.95 * paper.kf_rms);
  EXPECT_LT(pseudo.pci_rms, 0.8 * pseudo.kf_rms);
}

// The negative control: biases the KF models exactly (random constant, Gauss-Markov, white
// noise) leave nothing an input predicts; the hold-out gate refuses most models. Measured: 16
// of 18 refused, and the 2 it let through cost 13 % (KF 16.13 m, KF-PCI 18.21 m): on this
// drive the gate is leaky, as docs/lc2d.md reports; these bounds keep it from getting worse.
TEST(Lc2dPseudoOutage, TheGateRefusesMostModelsWhereNothingIsPredictable) {
  const Gains g =
      run(pseudo_outage(
              {LcPciInput::time_since_outage, LcPciInput::temperature_change, LcPciInput::temperature_integral}, 60.0),
          errors(Lc2dConfig{}, 0.0), 6);
  std::printf("[ LC PCI   ] filter-model errors only: KF %.2f m, pseudo-outage KF-PCI %.2f m (%d fitted, %d gated)\n",
              g.kf_rms, g.pci_rms, g.fitted, g.gated);
  EXPECT_GE(g.gated, 14);
  EXPECT_LT(g.pci_rms, 1.2 * g.kf_rms);
}

TEST(Lc2dPseudoOutage, AnImuWithoutTemperatureGivesNoModelAndSaysWhy) {
  const Lc2dConfig cfg;
  const Drive& d = drive_900s();
  SensorStream s = test::make_stream(d, errors(cfg, 0.0), 5);
  for (ImuSample& m : s.imu) m.temp_c = std::nan("");
  Lc2dKfPci f{cfg, pseudo_outage({LcPciInput::time_since_outage, LcPciInput::imu_temperature}, 0.0)};
  test::run_stream(f, s, kOdoEvery, kGnssEvery, {{330.0, 450.0}}, [](std::size_t, bool) {});
  ASSERT_EQ(f.outage_reports().size(), 1u);
  EXPECT_FALSE(f.outage_reports()[0].fitted);
  EXPECT_NE(f.outage_reports()[0].reason.find("the IMU reports no temperature"), std::string::npos)
      << f.outage_reports()[0].reason;
}

// A filter reset (three fixes 500 m off) empties the one-epoch targets' window, and the next
// outage's report says when; the pseudo-outage rows are kept (no shadow spans the reset).
TEST(Lc2dPseudoOutage, AResetEmptiesTheOneEpochWindowAndTheReportSaysWhen) {
  const Lc2dConfig cfg;
  const Drive& d = drive_900s();
  SensorStream s = test::make_stream(d, errors(cfg, 0.0), 6);
  for (std::size_t i = 200; i < 203; ++i) s.gnss[i].position.lat_rad += 500.0 / 6.37e6;
  const std::vector<Outage> outage{{540.0, 660.0}};
  Lc2dKfPci seed_target{cfg, PciAidingConfig{}};
  Lc2dKfPci pseudo{cfg, pseudo_outage({LcPciInput::time_since_outage}, 0.0)};
  test::run_stream(seed_target, s, kOdoEvery, kGnssEvery, outage, [](std::size_t, bool) {});
  test::run_stream(pseudo, s, kOdoEvery, kGnssEvery, outage, [](std::size_t, bool) {});
  ASSERT_EQ(seed_target.outage_reports().size(), 1u);
  const double emptied = seed_target.outage_reports()[0].training_emptied_s;
  EXPECT_GE(emptied, 202.0);
  EXPECT_LE(emptied, 210.0);
  ASSERT_EQ(pseudo.outage_reports().size(), 1u);
  EXPECT_TRUE(std::isnan(pseudo.outage_reports()[0].training_emptied_s));
  EXPECT_TRUE(pseudo.outage_reports()[0].fitted) << pseudo.outage_reports()[0].reason;
}

TEST(Lc2dPseudoOutage, ConfigurationIsChecked) {
  PciAidingConfig pc = pseudo_outage({LcPciInput::time_since_outage}, 0.0);
  pc.pseudo_outage.horizon_s = 0.0;
  EXPECT_THROW(validate(pc), ConfigError);
  pc.pseudo_outage.horizon_s = 120.0;
  pc.pseudo_outage.every_s = 0.0;
  EXPECT_THROW(validate(pc), ConfigError);
  pc.pseudo_outage.every_s = 10.0;
  pc.validation_s = pc.window_s;
  EXPECT_THROW(validate(pc), ConfigError);
  pc.validation_s = 60.0;
  EXPECT_NO_THROW(validate(pc));
}

}  // namespace
}  // namespace sumonav::nav
