// LC 2D RISS/GNSS KF and KF-PCI (docs/lc2d.md has the figures these tests produce).

#include <gtest/gtest.h>

#include <string_view>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lc_test_support.hpp"
#include "sumonav/core/chi_square.hpp"
#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/nav/lc2d_kf_pci.hpp"

namespace sumonav::nav {
namespace {

using test::Drive;
using test::Outage;
using test::SensorErrorModel;
using test::SensorStream;
using S = Lc2dStates;

using test::drive_900s;
using test::kGnssEvery;
using test::kOdoEvery;

SensorErrorModel model_errors(const Lc2dConfig& c) { return test::filter_model_errors(c); }

TEST(Lc2dModel, AnalyticJacobianMatchesNumericalJacobianOfRissRates) {
  const Lc2dConfig cfg;
  for (const double az : {0.3, 1.9, 3.6, 5.5}) {
    for (const double lat_deg : {-60.0, 5.0, 44.2}) {
      RissInput u;
      u.w_z_radps = 0.12;
      u.odo_speed_mps = 17.0;
      const Geodetic p{lat_deg * test::kPi / 180.0, 0.4, 120.0};
      const Riss2dState s = riss2d_init(p, az, u);
      const Lc2dErrorModel m = lc2d_error_model(s, cfg);
      auto rates = [&](double lat, double a, double v, double w) {
        const RissRates r = riss2d_rates(Geodetic{lat, p.lon_rad, p.h_m}, a, v, w, s.earth);
        return Eigen::Vector3d(r.lat_rate_radps, r.lon_rate_radps, r.azimuth_rate_radps);
      };
      // Columns: lat, A (truth = nominal + x), odo_speed and gyro_bias (truth = corrected - x).
      const double hl = 1e-6, ha = 1e-6, hv = 1e-4, hw = 1e-6;
      const Eigen::Vector3d d_lat =
          (rates(p.lat_rad + hl, az, 17.0, 0.12) - rates(p.lat_rad - hl, az, 17.0, 0.12)) / (2 * hl);
      const Eigen::Vector3d d_az =
          (rates(p.lat_rad, az + ha, 17.0, 0.12) - rates(p.lat_rad, az - ha, 17.0, 0.12)) / (2 * ha);
      const Eigen::Vector3d d_v =
          -(rates(p.lat_rad, az, 17.0 + hv, 0.12) - rates(p.lat_rad, az, 17.0 - hv, 0.12)) / (2 * hv);
      const Eigen::Vector3d d_w =
          -(rates(p.lat_rad, az, 17.0, 0.12 + hw) - rates(p.lat_rad, az, 17.0, 0.12 - hw)) / (2 * hw);
      const int rows[3] = {S::lat, S::lon, S::azimuth};
      for (int i = 0; i < 3; ++i) {
        const int r = rows[i];
        const double abs_tol = i == 2 ? 1e-11 : 1e-15;
        EXPECT_NEAR(m.f(r, S::lat), d_lat(i), 1e-5 * std::abs(d_lat(i)) + abs_tol) << r;
        EXPECT_NEAR(m.f(r, S::azimuth), d_az(i), 1e-5 * std::abs(d_az(i)) + abs_tol) << r;
        EXPECT_NEAR(m.f(r, S::odo_speed), d_v(i), 1e-5 * std::abs(d_v(i)) + abs_tol) << r;
        EXPECT_NEAR(m.f(r, S::gyro_bias), d_w(i), 1e-9) << r;
        // Both bias parts enter the gyro the same way.
        EXPECT_EQ(m.f(r, S::gyro_bias_gm), m.f(r, S::gyro_bias)) << r;
        EXPECT_EQ(m.f(r, S::lon), 0.0);
      }
      EXPECT_EQ(m.f(S::odo_speed, S::odo_accel), 1.0);
      EXPECT_DOUBLE_EQ(m.f(S::odo_accel, S::odo_accel), -1.0 / cfg.odo_accel_gm_tau_s);
      // The random constant has no dynamics and no noise; the Gauss-Markov part decays.
      EXPECT_EQ(m.f.row(S::gyro_bias).norm(), 0.0);
      EXPECT_EQ(m.qc(S::gyro_bias, S::gyro_bias), 0.0);
      EXPECT_DOUBLE_EQ(m.f(S::gyro_bias_gm, S::gyro_bias_gm), -1.0 / cfg.gyro_bias_gm_tau_s);
      EXPECT_DOUBLE_EQ(m.qc(S::gyro_bias_gm, S::gyro_bias_gm),
                       2.0 * cfg.gyro_bias_gm_sigma_radps * cfg.gyro_bias_gm_sigma_radps / cfg.gyro_bias_gm_tau_s);
    }
  }
}

TEST(Lc2dFilter, PerfectSensorsAndGnssStayBelowTenCentimetres) {
  const Drive& d = drive_900s();
  const SensorStream s = test::make_stream(d, SensorErrorModel{}, 1);
  for (const bool extrapolate : {false, true}) {
    Lc2dConfig cfg;
    cfg.odo_extrapolate = extrapolate;
    Lc2dFilter f{cfg};
    double worst = 0.0;
    test::run_stream(f, s, kOdoEvery, kGnssEvery, {}, [&](std::size_t k, bool) {
      worst = std::max(worst, test::horizontal_error_m(f.solution(), d.points[k]));
    });
    std::printf("perfect sensors + GNSS, 900 s, odometer %s: max horizontal error %.4g m\n",
                extrapolate ? "extrapolated" : "held", worst);
    if (extrapolate) {
      EXPECT_LT(worst, 0.1);
    } else {
      EXPECT_LT(worst, 0.3);  // the hold lag, a (T/2) per second (docs/lc2d.md)
    }
  }
  Lc2dFilter f{Lc2dConfig{}};
  test::run_stream(f, s, kOdoEvery, kGnssEvery, {}, [](std::size_t, bool) {});
  EXPECT_GT(f.records().total(), 1700u);
}

// A filter far off with a confident covariance rejects every fix; after
// reset_after_rejections epochs it resets to the fix and tracks again. Without the reset it
// stays off for good (the bug a 2400 s Kingston replay showed: after an outage the filter
// rejected every fix and drifted kilometres).
TEST(Lc2dFilter, ResetsToTheFixAfterConsecutiveRejections) {
  const Drive& d = drive_900s();
  SensorStream s = test::make_stream(d, SensorErrorModel{}, 1);
  s.start.position.lon_rad += 300.0 / (6378137.0 * std::cos(s.start.position.lat_rad));
  for (const int reset_after : {3, 0}) {
    Lc2dConfig cfg;
    cfg.initial_position_sigma_m = 1.0;
    cfg.reset_after_rejections = reset_after;
    Lc2dFilter f{cfg};
    double error_after_20s = 0.0;
    int resets = 0;
    test::run_stream(f, s, kOdoEvery, kGnssEvery, {}, [&](std::size_t k, bool gnss) {
      if (gnss && f.records().size() > 0 && std::string_view(f.records().back().tag) == "lc2d_reset") ++resets;
      if (d.points[k].t_s <= 20.0) error_after_20s = test::horizontal_error_m(f.solution(), d.points[k]);
    });
    std::printf("300 m initial error, reset after %d rejections: error at 20 s %.3g m, resets %d\n", reset_after,
                error_after_20s, resets);
    if (reset_after > 0) {
      EXPECT_EQ(resets, 1);
      EXPECT_LT(error_after_20s, 1.0);
    } else {
      EXPECT_GT(error_after_20s, 100.0);
    }
  }
}

TEST(Lc2dFilter, PerfectSensors120sOutageStaysBelowOneMetre) {
  const Drive& d = drive_900s();
  const SensorStream s = test::make_stream(d, SensorErrorModel{}, 1);
  Lc2dFilter f{Lc2dConfig{}};
  const std::vector<Outage> outages{{300.0, 420.0}};
  double worst = 0.0;
  test::run_stream(f, s, kOdoEvery, kGnssEvery, outages, [&](std::size_t k, bool) {
    if (test::in_outage(d.points[k].t_s, outages)) {
      worst = std::max(worst, test::horizontal_error_m(f.solution(), d.points[k]));
    }
  });
  std::printf("perfect sensors, 120 s outage: max horizontal error %.4g m\n", worst);
  EXPECT_LT(worst, 1.0);
}

/// The LC filter of the seed's era: one decaying Gauss-Markov gyro bias (0.02 deg/s, 600 s)
/// starting at the turn-on sigma.
Lc2dConfig decaying_bias_config() {
  Lc2dConfig c;
  c.gyro_bias_model = GyroBiasModel::gauss_markov;
  c.gyro_bias_gm_sigma_radps = 3.5e-4;
  c.gyro_bias_gm_tau_s = 600.0;
  c.gyro_bias_initial_sigma_radps = 8.7e-3;
  return c;
}

class Lc2dNees : public ::testing::TestWithParam<GyroBiasModel> {};

TEST_P(Lc2dNees, InsideChiSquareBoundsWhenErrorsFollowTheFilterModel) {
  const bool constant = GetParam() == GyroBiasModel::constant_plus_gm;
  const Lc2dConfig cfg = constant ? Lc2dConfig{} : decaying_bias_config();
  const SensorErrorModel em = model_errors(cfg);
  // The decaying model's random-constant state is inert (no error, no variance): left out.
  const int dof_per_run = constant ? S::size : S::size - 1;
  static const Drive d = test::make_drive(300.0);
  constexpr int kRuns = 50;
  const std::size_t epochs = d.points.size() / kGnssEvery;
  std::vector<double> nees_sum(epochs + 1, 0.0);
  for (int run = 0; run < kRuns; ++run) {
    const SensorStream s = test::make_stream(d, em, 1000u + static_cast<std::uint64_t>(run));
    Lc2dFilter f{cfg};
    test::run_stream(f, s, kOdoEvery, kGnssEvery, {}, [&](std::size_t k, bool gnss) {
      if (!gnss) return;
      const test::TruthPoint& tp = d.points[k];
      const Riss2dState& nom = f.nominal();
      const Lc2dSensorEstimates& se = f.sensor_estimates();
      Lc2dVec x;
      x(S::lat) = tp.position.lat_rad - nom.position.lat_rad;
      x(S::lon) = tp.position.lon_rad - nom.position.lon_rad;
      x(S::odo_speed) = s.odo_error[k] - se.odo_speed_error_mps;
      x(S::azimuth) = test::angle_difference(tp.azimuth_rad, nom.azimuth_rad);
      x(S::odo_accel) = s.odo_accel[k] - se.odo_accel_error_mps2;
      x(S::gyro_bias) = s.gyro_bias_const - se.gyro_bias_radps;
      x(S::gyro_bias_gm) = s.gyro_bias[k] - se.gyro_bias_gm_radps;
      const Lc2dMat p = f.covariance_now();
      double nees = 0.0;
      if (constant) {
        nees = x.dot(p.ldlt().solve(x));
      } else {
        Eigen::Matrix<double, S::size - 1, 1> xr;
        xr << x.head<S::gyro_bias>(), x(S::gyro_bias_gm);
        Eigen::Matrix<double, S::size - 1, S::size - 1> pr;
        const int keep[S::size - 1] = {S::lat, S::lon, S::odo_speed, S::azimuth, S::odo_accel, S::gyro_bias_gm};
        for (int i = 0; i < S::size - 1; ++i) {
          for (int j = 0; j < S::size - 1; ++j) pr(i, j) = p(keep[i], keep[j]);
        }
        nees = xr.dot(pr.ldlt().solve(xr));
      }
      nees_sum[k / kGnssEvery] += nees;
    });
  }
  const double dof = static_cast<double>(kRuns * dof_per_run);
  const double lo = chi_square_quantile_upper(0.975, dof) / kRuns;
  const double hi = chi_square_quantile_upper(0.025, dof) / kRuns;
  int inside = 0, counted = 0;
  double mean = 0.0;
  for (std::size_t e = 10; e <= epochs; ++e) {
    const double avg = nees_sum[e] / kRuns;
    ++counted;
    mean += avg;
    if (avg >= lo && avg <= hi) ++inside;
  }
  mean /= counted;
  std::printf(
      "NEES (%s), %d runs x %d epochs (10..300 s): mean %.3f (%d dof), band [%.3f, %.3f], "
      "%d of %d epochs inside (%.1f %%)\n",
      gyro_bias_model_name(GetParam()), kRuns, counted, mean, dof_per_run, lo, hi, inside, counted,
      100.0 * inside / counted);
  for (const std::size_t e : {10u, 30u, 60u, 120u, 200u, 300u}) {
    std::printf("  t = %3zu s: average NEES %.3f\n", e, nees_sum[e] / kRuns);
  }
  EXPECT_GE(mean, lo);
  EXPECT_LE(mean, hi);
  EXPECT_GE(static_cast<double>(inside) / counted, 0.85);
}

INSTANTIATE_TEST_SUITE_P(BiasModels, Lc2dNees,
                         ::testing::Values(GyroBiasModel::constant_plus_gm, GyroBiasModel::gauss_markov),
                         [](const ::testing::TestParamInfo<GyroBiasModel>& i) {
                           return std::string(gyro_bias_model_name(i.param));
                         });

TEST(Lc2dKfPci, IdenticalToKfWithoutOutageBitForBit) {
  const Lc2dConfig cfg;
  const Drive& d = drive_900s();
  const SensorStream s = test::make_stream(d, model_errors(cfg), 7);
  Lc2dFilter kf{cfg};
  Lc2dKfPci pci{cfg, PciAidingConfig{}};
  std::vector<NavSolution> a, b;
  a.reserve(d.points.size());
  b.reserve(d.points.size());
  test::run_stream(kf, s, kOdoEvery, kGnssEvery, {}, [&](std::size_t, bool) { a.push_back(kf.solution()); });
  test::run_stream(pci, s, kOdoEvery, kGnssEvery, {}, [&](std::size_t, bool) { b.push_back(pci.solution()); });
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool same = a[i].t_s == b[i].t_s && a[i].position.lat_rad == b[i].position.lat_rad &&
                      a[i].position.lon_rad == b[i].position.lon_rad && a[i].position.h_m == b[i].position.h_m &&
                      a[i].azimuth_rad == b[i].azimuth_rad && a[i].v_enu == b[i].v_enu &&
                      a[i].gnss_aided == b[i].gnss_aided;
    if (!same) ++differ;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(pci.training_samples(), 250u);
  EXPECT_TRUE(pci.outage_reports().empty());
}

struct OutageRms {
  std::vector<double> kf_rms, pci_rms;
  std::vector<LcPciOutageReport> reports;
};

OutageRms run_outages(const SensorErrorModel& em, std::uint64_t seed, const std::vector<Outage>& outages,
                      const PciAidingConfig& pc) {
  const Drive& d = drive_900s();
  const SensorStream s = test::make_stream(d, em, seed);
  Lc2dKfPci f{Lc2dConfig{}, pc};
  std::vector<double> se_kf(outages.size(), 0.0), se_pci(outages.size(), 0.0);
  std::vector<int> n(outages.size(), 0);
  test::run_stream(f, s, kOdoEvery, kGnssEvery, outages, [&](std::size_t k, bool) {
    const double t = d.points[k].t_s;
    for (std::size_t i = 0; i < outages.size(); ++i) {
      if (t >= outages[i].start_s && t < outages[i].end_s) {
        const double ek = test::horizontal_error_m(f.kf_solution(), d.points[k]);
        const double ep = test::horizontal_error_m(f.solution(), d.points[k]);
        se_kf[i] += ek * ek;
        se_pci[i] += ep * ep;
        ++n[i];
      }
    }
  });
  OutageRms r;
  for (std::size_t i = 0; i < outages.size(); ++i) {
    r.kf_rms.push_back(std::sqrt(se_kf[i] / n[i]));
    r.pci_rms.push_back(std::sqrt(se_pci[i] / n[i]));
  }
  r.reports = f.outage_reports();
  return r;
}

const std::vector<Outage>& three_outages() {
  static const std::vector<Outage> o{{330.0, 450.0}, {540.0, 660.0}, {760.0, 880.0}};
  return o;
}

void print(const char* title, std::uint64_t seed, const OutageRms& r) {
  for (std::size_t i = 0; i < r.kf_rms.size(); ++i) {
    const LcPciOutageReport& rep = r.reports[i];
    std::printf(
        "%s seed %llu outage %zu: KF %.3f m, KF-PCI %.3f m | fitted %d cascades %d samples %d "
        "target rms %.3g rad VAF %.1f %% fit %.0f us max corr %.3g rad (target max %.3g, %d guarded) %s\n",
        title, static_cast<unsigned long long>(seed), i, r.kf_rms[i], r.pci_rms[i], rep.fitted ? 1 : 0, rep.cascades,
        rep.training_samples, rep.target_rms_rad, rep.fit_vaf_pct, rep.fit_time_us, rep.max_abs_correction_rad,
        rep.training_max_abs_rad, rep.corrections_guarded, rep.reason.c_str());
  }
}

// Four outages, a retention window over the second: the first and third lose their reports
// when the next begins, the last stays; the reports kept and the navigation are those of
// keeping all.
TEST(Lc2dKfPci, RetentionDropsTheReportsOfOutagesOutsideItsWindows) {
  const Drive& d = drive_900s();
  const SensorStream s = test::make_stream(d, model_errors(Lc2dConfig{}), 12);
  const std::vector<Outage> four{{330.0, 390.0}, {450.0, 510.0}, {570.0, 630.0}, {690.0, 750.0}};
  Lc2dKfPci all{Lc2dConfig{}, PciAidingConfig{}};
  Lc2dKfPci kept{Lc2dConfig{}, PciAidingConfig{}};
  kept.set_retention(PciOutageRetention({{445.0, 10.0}}));
  std::vector<NavSolution> a, b;
  test::run_stream(all, s, kOdoEvery, kGnssEvery, four, [&](std::size_t, bool) { a.push_back(all.solution()); });
  test::run_stream(kept, s, kOdoEvery, kGnssEvery, four, [&](std::size_t, bool) { b.push_back(kept.solution()); });
  ASSERT_EQ(all.outage_reports().size(), 4u);
  ASSERT_EQ(kept.outage_reports().size(), 2u);
  const std::size_t from[] = {1, 3};
  for (std::size_t k = 0; k < 2; ++k) {
    const LcPciOutageReport& x = all.outage_reports()[from[k]];
    const LcPciOutageReport& y = kept.outage_reports()[k];
    EXPECT_EQ(y.start_s, x.start_s);
    EXPECT_EQ(y.end_s, x.end_s);
    EXPECT_EQ(y.fitted, x.fitted);
    EXPECT_EQ(y.cascades, x.cascades);
    EXPECT_EQ(y.training_samples, x.training_samples);
    EXPECT_EQ(y.predictions, x.predictions);
    EXPECT_EQ(y.max_abs_correction_rad, x.max_abs_correction_rad);
  }
  EXPECT_GE(kept.outage_reports()[0].start_s, 450.0);
  EXPECT_LT(kept.outage_reports()[0].start_s, 455.0);
  EXPECT_GE(kept.outage_reports()[1].start_s, 690.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].position.lat_rad, b[i].position.lat_rad) << i;
    ASSERT_EQ(a[i].azimuth_rad, b[i].azimuth_rad) << i;
  }
}

TEST(Lc2dKfPci, WithinFivePercentOfKfWhenErrorsFollowTheKfLinearModel) {
  const SensorErrorModel em = model_errors(Lc2dConfig{});
  double ss_kf = 0.0, ss_pci = 0.0;
  for (const std::uint64_t seed : {11u, 12u, 13u}) {
    const OutageRms r = run_outages(em, seed, three_outages(), PciAidingConfig{});
    print("linear-model", seed, r);
    ASSERT_EQ(r.reports.size(), three_outages().size());
    for (std::size_t i = 0; i < r.kf_rms.size(); ++i) {
      ss_kf += r.kf_rms[i] * r.kf_rms[i];
      ss_pci += r.pci_rms[i] * r.pci_rms[i];
    }
  }
  const double kf = std::sqrt(ss_kf / 9.0), pci = std::sqrt(ss_pci / 9.0);
  std::printf("linear-model errors, 9 outages of 120 s: RMS KF %.3f m, KF-PCI %.3f m (%+.2f %%)\n", kf, pci,
              100.0 * (pci - kf) / kf);
  EXPECT_LE(std::abs(pci - kf), 0.05 * kf);
}

TEST(Lc2dKfPci, CompositeNonlinearGyroErrorReportedHonestly) {
  SensorErrorModel em = model_errors(Lc2dConfig{});
  em.k_temp_radps_per_c = 0.01 * test::kPi / 180.0;  // 0.01 deg/s per degC (ADIS16405 class)
  em.k_quad_s_per_rad = 0.01;                        // 1 % of w per rad/s, odd-symmetric
  em.k_cubic_s2_per_rad2 = 0.05;
  double ss_kf = 0.0, ss_pci = 0.0;
  for (const std::uint64_t seed : {21u, 22u, 23u}) {
    const OutageRms r = run_outages(em, seed, three_outages(), PciAidingConfig{});
    print("composite", seed, r);
    // The accumulated azimuth correction leaves its training range during an outage (it
    // integrates the bias estimate); the model is then evaluated at the range's edge, never
    // extrapolated. (The bug: a cubic cascade extrapolated along the drifting input and made
    // high-speed outages of the Kingston study 70 % worse than the KF.)
    int clamped = 0;
    for (const LcPciOutageReport& rep : r.reports) {
      EXPECT_LE(rep.inputs_clamped, rep.predictions + rep.corrections_guarded);
      clamped += rep.inputs_clamped;
      // The output guard: no correction applied beyond the largest training target.
      EXPECT_LE(rep.max_abs_correction_rad, rep.training_max_abs_rad);
    }
    EXPECT_GT(clamped, 0);
    for (std::size_t i = 0; i < r.kf_rms.size(); ++i) {
      EXPECT_TRUE(std::isfinite(r.kf_rms[i]) && std::isfinite(r.pci_rms[i]));
      EXPECT_LT(r.kf_rms[i], 1000.0);
      EXPECT_LT(r.pci_rms[i], 1000.0);
      ss_kf += r.kf_rms[i] * r.kf_rms[i];
      ss_pci += r.pci_rms[i] * r.pci_rms[i];
    }
  }
  std::printf("composite nonlinear gyro error, 9 outages of 120 s: RMS KF %.3f m, KF-PCI %.3f m\n",
              std::sqrt(ss_kf / 9.0), std::sqrt(ss_pci / 9.0));
}

TEST(Lc2dKfPci, OutputGuardWithholdsCorrectionsBeyondTheTrainingTargets) {
  // An over-fitting model (degree 9, memory 20, three inputs, every candidate accepted) on
  // the composite gyro error: its outputs leave the range of the targets it was fitted on at
  // some outage epochs. None of those is applied, and each is counted.
  SensorErrorModel em = model_errors(Lc2dConfig{});
  em.k_temp_radps_per_c = 0.01 * test::kPi / 180.0;
  em.k_quad_s_per_rad = 0.01;
  em.k_cubic_s2_per_rad2 = 0.05;
  PciAidingConfig pc;
  pc.fit.degree = 9;
  pc.fit.max_lag = 20;
  pc.fit.acceptance = pci::Acceptance::paper;
  pc.fit.paper_factor = 1e-6;
  pc.fit.refit = pci::Refit::joint;
  pc.inputs = {LcPciInput::kf_azimuth_correction, LcPciInput::gyro_rate, LcPciInput::forward_speed};
  int guarded = 0, predictions = 0;
  for (const std::uint64_t seed : {21u, 22u, 23u}) {
    const OutageRms r = run_outages(em, seed, three_outages(), pc);
    print("over-fitted", seed, r);
    for (const LcPciOutageReport& rep : r.reports) {
      EXPECT_LE(rep.max_abs_correction_rad, rep.training_max_abs_rad);
      guarded += rep.corrections_guarded;
      predictions += rep.predictions;
    }
  }
  std::printf("over-fitted model: %d corrections applied, %d guarded\n", predictions, guarded);
  EXPECT_GT(guarded, 0);
  EXPECT_GT(predictions, 0);
}

TEST(Lc2dFilter, RejectsBadInputAndConfig) {
  Lc2dConfig bad;
  bad.gyro_bias_gm_tau_s = -1.0;
  EXPECT_THROW(Lc2dFilter{bad}, ConfigError);
  Lc2dFilter f{Lc2dConfig{}};
  ImuSample imu;
  EXPECT_THROW(f.on_imu(imu), DataError);  // not initialized
  NavSolution start;
  start.position = test::kingston();
  f.initialize(start, 10.0);
  imu.t_s = 0.0;
  f.on_imu(imu);
  EXPECT_THROW(f.on_imu(imu), DataError);  // time does not increase
  GnssFix fix;
  fix.valid = true;
  fix.satellites_used = 6;
  fix.position = start.position;
  EXPECT_THROW(f.on_gnss_fix(5.0, fix), DataError);  // not at the filter time
  fix.satellites_used = 3;
  EXPECT_TRUE(f.on_gnss_fix(5.0, fix).outage);
  PciAidingConfig pc;
  pc.inputs.clear();
  EXPECT_THROW((Lc2dKfPci{Lc2dConfig{}, pc}), ConfigError);
}

}  // namespace
}  // namespace sumonav::nav
