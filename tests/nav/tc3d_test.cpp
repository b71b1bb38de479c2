// Tests of the tightly coupled 3D RISS/GNSS KF and its KF-PCI variant (docs/tc3d.md).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>
#include <vector>

#include "sumonav/core/chi_square.hpp"
#include "sumonav/core/earth.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/nav/kf_oracles.hpp"
#include "sumonav/nav/method_registry.hpp"
#include "sumonav/nav/tc3d_filter.hpp"
#include "sumonav/nav/tc3d_kf_pci.hpp"
#include "tc_test_support.hpp"

namespace sumonav::nav {
namespace {

using S = Tc3dStates;
using test::Constellation;
using test::ReceiverTruth;

// Sensor and clock errors injected into the synthetic streams, in the filter's own model.
struct InjectedErrors {
  bool enabled = false;
  Tc3dConfig model;             // GM sigmas/taus, white PSDs, clock PSDs as the filter's
  double pr_sigma_m = 0.0;      // white pseudorange noise
  double rate_sigma_mps = 0.0;  // white rate noise
  bool initial_errors = false;  // draw initial position/azimuth/clock errors from P0
  // Correlated pseudorange error (KF-PCI study): elevation-dependent GM plus slow sinusoid.
  bool correlated = false;
  double mp_sigma_m = 1.5;  // GM sigma at zenith, scaled by 1 / sin(el)
  double mp_tau_s = 60.0;
  double sine_amp_m = 3.0;
  double sine_period_s = 400.0;
};

struct Stream {
  std::vector<ImuSample> imu;           // 100 Hz, imu[0] at t = 0
  std::vector<OdoSample> odo;           // 10 Hz
  std::vector<test::TruthPoint> truth;  // at every IMU sample
  std::vector<GnssEpoch> epochs;        // 1 Hz, t = 1, 2, ...
  std::vector<ReceiverTruth> rx;        // per epoch
  // Truth sensor errors at each epoch (for NEES).
  std::vector<Tc3dVec> sensor_truth;  // gyro, odo scale, accel f, accel x, clock b, clock d
  NavSolution start;
  double clock_bias0 = 0.0, clock_drift0 = 0.0;
};

double gm_step(double x, double sigma, double tau, double dt, RngStream& rng) {
  const double phi = std::exp(-dt / tau);
  return phi * x + sigma * std::sqrt(1.0 - phi * phi) * rng.normal();
}

Stream make_stream(double duration_s, const InjectedErrors& err, std::uint64_t seed) {
  Stream st;
  const double dt = 0.01;
  const Geodetic start = test::kingston();
  test::TruthGenerator tg(test::rounded_rectangle(), start, dt);
  RngStream rng = RngStream::derive(seed, 0, 0, "tc3d_test");
  const Tc3dConfig& m = err.model;
  double bg = 0.0, s = 0.0, bf = 0.0, bx = 0.0, cb = 120.0, cd = 0.8;
  if (err.enabled) {
    // Initial biases from the filter's P0 (turn-on sigmas), then Gauss-Markov as its model.
    bg = std::max(m.gyro_bias_sigma_radps, m.init_gyro_bias_sigma_radps) * rng.normal();
    s = m.odo_scale_sigma * rng.normal();
    bf = std::max(m.accel_bias_f_sigma_mps2, m.init_accel_bias_sigma_mps2) * rng.normal();
    bx = std::max(m.accel_bias_x_sigma_mps2, m.init_accel_bias_sigma_mps2) * rng.normal();
  }
  st.start.t_s = 0.0;
  st.start.position = start;
  st.start.azimuth_rad = test::rounded_rectangle().azimuth(0.0);
  st.clock_bias0 = cb;
  st.clock_drift0 = cd;
  if (err.initial_errors) {
    const double de = m.init_pos_sigma_m * rng.normal(), dn = m.init_pos_sigma_m * rng.normal();
    const double du = m.init_up_sigma_m * rng.normal();
    st.start.position.lat_rad -= dn / (earth::r_meridian(start.lat_rad) + start.h_m);
    st.start.position.lon_rad -= de / ((earth::r_normal(start.lat_rad) + start.h_m) * std::cos(start.lat_rad));
    st.start.position.h_m -= du;
    st.start.azimuth_rad -= m.init_azimuth_sigma_rad * rng.normal();
    st.clock_bias0 -= m.init_clock_bias_sigma_m * rng.normal();
    st.clock_drift0 -= m.init_clock_drift_sigma_mps * rng.normal();
  }
  Constellation c;
  std::vector<double> mp(Constellation::kCount + 1, 0.0);
  const auto n = static_cast<long>(std::lround(duration_s / dt));
  for (long k = 0; k <= n; ++k) {
    if (k > 0) {
      tg.advance();
      if (err.enabled) {
        bg = gm_step(bg, m.gyro_bias_sigma_radps, m.gyro_bias_tau_s, dt, rng);
        s = gm_step(s, m.odo_scale_sigma, m.odo_scale_tau_s, dt, rng);
        bf = gm_step(bf, m.accel_bias_f_sigma_mps2, m.accel_bias_f_tau_s, dt, rng);
        bx = gm_step(bx, m.accel_bias_x_sigma_mps2, m.accel_bias_x_tau_s, dt, rng);
        cb += cd * dt + std::sqrt(m.clock_bias_psd_m2ps * dt) * rng.normal();
        cd += std::sqrt(m.clock_drift_psd_m2ps3 * dt) * rng.normal();
      } else {
        cb += cd * dt;
      }
    }
    const test::TruthPoint tp = tg.current();
    st.truth.push_back(tp);
    ImuSample imu;
    imu.t_s = tp.t_s;
    imu.w_ib_b = tp.w_ib_b;
    imu.f_b = tp.f_b;
    if (err.enabled) {
      imu.w_ib_b.z() += bg + m.gyro_arw_radps_sqrthz / std::sqrt(dt) * rng.normal();
      imu.f_b.y() += bf + m.accel_vrw_mps2_sqrthz / std::sqrt(dt) * rng.normal();
      imu.f_b.x() += bx;
    }
    st.imu.push_back(imu);
    if (k % 10 == 0) {
      OdoSample o;
      o.t_s = tp.t_s;
      o.speed_mps = tp.input.odo_speed_mps / (1.0 - s);
      if (err.enabled) o.speed_mps += std::sqrt(m.odo_speed_psd_m2ps / 0.1) * rng.normal();
      st.odo.push_back(o);
    }
    if (k > 0 && k % 100 == 0) {
      ReceiverTruth rx{tp.position, tp.v_enu, cb, cd};
      GnssEpoch ep = test::exact_epoch(c, tp.t_s, rx);
      for (GnssSatObservation& o : ep.observations) {
        o.sigma_m = std::max(err.pr_sigma_m, 0.1);
        o.sigma_rate_mps = std::max(err.rate_sigma_mps, 0.01);
        // The labels a receiver simulation gives every observation (what the oracle reads).
        const double pr_error = err.pr_sigma_m * rng.normal();
        o.pseudorange_m += pr_error;
        o.true_error_m = pr_error;
        o.pseudorange_rate_mps += err.rate_sigma_mps * rng.normal();
        if (err.correlated) {
          double& g = mp[static_cast<std::size_t>(o.prn)];
          g = gm_step(g, err.mp_sigma_m, err.mp_tau_s, 1.0, rng);
          const double correlated =
              g / std::sin(o.elevation_rad) +
              err.sine_amp_m * std::sin(2.0 * test::kPiTc * tp.t_s / err.sine_period_s + 0.9 * o.prn);
          o.pseudorange_m += correlated;
          o.true_error_m += correlated;
        }
      }
      st.epochs.push_back(ep);
      st.rx.push_back(rx);
      Tc3dVec v = Tc3dVec::Zero();
      v(S::gyro_bias) = bg;
      v(S::odo_scale) = s;
      v(S::accel_bias_f) = bf;
      v(S::accel_bias_x) = bx;
      v(S::clock_bias) = cb;
      v(S::clock_drift) = cd;
      st.sensor_truth.push_back(v);
    }
  }
  return st;
}

// Epoch filter: modifies the epoch at index i (time t) before it is given to the filters.
using EpochEdit = std::function<void(GnssEpoch&, std::size_t)>;

// Drives a filter over a stream; calls `after_epoch(i)` after each GNSS epoch.
template <typename Filter>
void drive(Filter& f, const Stream& st, const EpochEdit& edit, const std::function<void(std::size_t)>& after_epoch) {
  f.initialize(st.start, st.odo.front().speed_mps, st.clock_bias0, st.clock_drift0);
  std::size_t io = 0, ie = 0;
  for (const ImuSample& imu : st.imu) {
    while (io < st.odo.size() && st.odo[io].t_s <= imu.t_s) f.on_odometer(st.odo[io++]);
    f.on_imu(imu);
    if (ie < st.epochs.size() && std::abs(st.epochs[ie].t_s - imu.t_s) < 1e-9) {
      GnssEpoch ep = st.epochs[ie];
      if (edit) edit(ep, ie);
      f.on_gnss(ep);
      if (after_epoch) after_epoch(ie);
      ++ie;
    }
  }
}

double horizontal_error(const NavSolution& s, const Geodetic& truth) {
  const Eigen::Vector3d d = test::enu_difference_m(s.position, truth);
  return std::hypot(d.x(), d.y());
}

Tc3dVec true_error(const Tc3dFilter& f, const Stream& st, std::size_t i) {
  const std::size_t k = (i + 1) * 100;
  const test::TruthPoint& tp = st.truth[k];
  Tc3dVec e;
  const Eigen::Vector3d d = test::enu_difference_m(tp.position, f.riss_state().position);
  e.segment<3>(S::pos_e) = d;
  e(S::azimuth) = test::angle_difference(tp.azimuth_rad, f.riss_state().azimuth_rad);
  const Tc3dVec& t = st.sensor_truth[i];
  e(S::gyro_bias) = t(S::gyro_bias) - f.gyro_bias_radps();
  e(S::odo_scale) = t(S::odo_scale) - f.odo_scale();
  e(S::accel_bias_f) = t(S::accel_bias_f) - f.accel_bias_f_mps2();
  e(S::accel_bias_x) = t(S::accel_bias_x) - f.accel_bias_x_mps2();
  e(S::clock_bias) = t(S::clock_bias) - f.clock_bias_m();
  e(S::clock_drift) = t(S::clock_drift) - f.clock_drift_mps();
  return e;
}

// ------------------------------------------------------------------------------------------

// The pitch comes from a window of pitch_window odometer samples (2 s by default), so it lags
// the hill by 1 s: with perfect sensors that alone leaves about a decimetre.
TEST(Tc3d, PerfectSensorsAndPseudorangesStayBelowFifteenCentimetres) {
  const Stream st = make_stream(300.0, InjectedErrors{}, 1);
  Tc3dFilter f{Tc3dConfig{}};
  double max_err = 0.0, max_clock = 0.0;
  drive(f, st, nullptr, [&](std::size_t i) {
    max_err = std::max(max_err, (test::enu_difference_m(f.solution().position, st.rx[i].position)).norm());
    max_clock = std::max(max_clock, std::abs(f.clock_bias_m() - st.rx[i].clock_bias_m));
  });
  std::printf("perfect: max 3D position error %.3e m, clock %.3e m over %zu epochs\n", max_err, max_clock,
              st.epochs.size());
  EXPECT_LT(max_err, 0.15);
  EXPECT_LT(max_clock, 0.1);
  // Without the lag (a 3-sample window: 0.1 s) the same drive stays within 2 cm.
  Tc3dConfig short_window;
  short_window.pitch_window = 3;
  Tc3dFilter g{short_window};
  double max_short = 0.0;
  drive(g, st, nullptr, [&](std::size_t i) {
    max_short = std::max(max_short, (test::enu_difference_m(g.solution().position, st.rx[i].position)).norm());
  });
  EXPECT_LT(max_short, 0.02);
}

TEST(Tc3d, PseudorangeAndRateJacobiansMatchNumerical) {
  const Eigen::Vector3d r = geodetic_to_ecef(test::kingston());
  const Eigen::Matrix3d c_e_n = rot_ecef_to_enu(test::kingston().lat_rad, test::kingston().lon_rad);
  const Eigen::Vector3d v = c_e_n.transpose() * Eigen::Vector3d(3.0, -14.0, 0.4);
  Constellation c;
  ReceiverTruth rx{test::kingston(), Eigen::Vector3d(3.0, -14.0, 0.4), 50.0, 0.3};
  const GnssEpoch ep = test::exact_epoch(c, 100.0, rx);
  ASSERT_GE(ep.observations.size(), 4u);
  double sagnac = 0.0;
  double worst_pr = 0.0, worst_rate_r = 0.0, worst_rate_v = 0.0, worst_clock = 0.0;
  for (const GnssSatObservation& o : ep.observations) {
    const GnssJacobians j = gnss_jacobians(o, r, v);
    // The model reproduces the independent synthesis.
    EXPECT_NEAR(predicted_pseudorange(o, r, 50.0), o.pseudorange_m, 1e-6);
    EXPECT_NEAR(predicted_pseudorange_rate(o, r, v, 0.3), o.pseudorange_rate_mps, 1e-9);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d dr = Eigen::Vector3d::Zero();
      dr(k) = 1.0;
      const double num_pr = (predicted_pseudorange(o, r + dr, 50.0) - predicted_pseudorange(o, r - dr, 50.0)) / 2.0;
      worst_pr = std::max(worst_pr, std::abs(num_pr - j.dpr_dr(k)));
      const double num_rr =
          (predicted_pseudorange_rate(o, r + dr, v, 0.3) - predicted_pseudorange_rate(o, r - dr, v, 0.3)) / 2.0;
      worst_rate_r = std::max(worst_rate_r, std::abs(num_rr - j.drate_dr(k)));
      Eigen::Vector3d dv = Eigen::Vector3d::Zero();
      dv(k) = 0.1;
      const double num_rv =
          (predicted_pseudorange_rate(o, r, v + dv, 0.3) - predicted_pseudorange_rate(o, r, v - dv, 0.3)) / 0.2;
      worst_rate_v = std::max(worst_rate_v, std::abs(num_rv - j.drate_dv(k)));
    }
    const double num_c = (predicted_pseudorange(o, r, 51.0) - predicted_pseudorange(o, r, 49.0)) / 2.0;
    const double num_d = (predicted_pseudorange_rate(o, r, v, 0.4) - predicted_pseudorange_rate(o, r, v, 0.2)) / 0.2;
    worst_clock = std::max({worst_clock, std::abs(num_c - j.dpr_dclock), std::abs(num_d - j.drate_ddrift)});
    // The Sagnac factor on d rho / d r, larger than the tolerance below for some satellite.
    const GnssRange g = gnss_range(o.r_sat_ecef, r);
    sagnac = std::max(sagnac, (g.drange_dr + g.los_ecef).norm());
  }
  std::printf("jacobian worst |num - analytic|: pr/r %.2e, rate/r %.2e, rate/v %.2e, clock %.2e\n", worst_pr,
              worst_rate_r, worst_rate_v, worst_clock);
  std::printf("largest Sagnac term in d pr / d r: %.2e\n", sagnac);
  EXPECT_GT(sagnac, 3e-8);
  EXPECT_LT(worst_pr, 1e-8);
  EXPECT_LT(worst_rate_r, 1e-9);
  EXPECT_LT(worst_rate_v, 1e-9);
  EXPECT_LT(worst_clock, 1e-9);
}

TEST(Tc3d, TransitionMatrixMatchesNumericalDerivativeOfMechanization) {
  // Linearisation points on the drive (turns and slopes), with nonzero estimated corrections.
  InjectedErrors err;
  err.enabled = true;
  const Stream st = make_stream(120.0, err, 7);
  Tc3dFilter f{Tc3dConfig{}};
  std::vector<Tc3dLinearization> points;
  drive(f, st, nullptr, [&](std::size_t i) {
    if (i % 7 == 3) points.push_back(f.linearization());
  });
  ASSERT_GE(points.size(), 10u);
  const double steps[S::size] = {1, 1, 1, 1e-5, 1e-6, 1e-5, 1e-4, 1e-4, 1, 1};
  double worst_rel = 0.0;
  for (const Tc3dLinearization& lin : points) {
    const Tc3dMat fm = tc3d_f_matrix(lin, Tc3dConfig{});
    for (int j = S::azimuth; j <= S::accel_bias_x; ++j) {
      Tc3dVec dx = Tc3dVec::Zero();
      dx(j) = steps[j];
      const Eigen::Vector4d num = (tc3d_true_rates(lin, dx) - tc3d_true_rates(lin, -dx)) / (2.0 * steps[j]);
      const double scale = std::max(num.head<3>().cwiseAbs().maxCoeff(), 1e-12);
      for (int i = 0; i < 3; ++i) {
        worst_rel = std::max(worst_rel, std::abs(num(i) - fm(i, j)) / scale);
      }
      // Azimuth row: absolute, relative to the largest azimuth-rate sensitivity 1/(cp cr).
      const double tol_a = 1e-6 * std::max(std::abs(num(3)), 1.0) + 2e-9;
      if (std::abs(num(3) - fm(S::azimuth, j)) > tol_a) {
        ADD_FAILURE() << "azimuth row, state " << j << ": numerical " << num(3) << " analytic " << fm(S::azimuth, j);
      }
    }
  }
  std::printf("F position rows: worst relative error %.2e over %zu points\n", worst_rel, points.size());
  EXPECT_LT(worst_rel, 1e-5);
}

TEST(Tc3d, NeesInsideChiSquareBoundsOverSeededRuns) {
  constexpr int kRuns = 50;
  InjectedErrors err;
  err.enabled = true;
  err.initial_errors = true;
  // White odometer-speed and forward specific-force noise are off (in truth and filter): they
  // reach the pitch through the odometer differentiator and the velocity instantaneously,
  // which the error model does not carry (docs/tc3d.md, "Model limits").
  err.model.odo_speed_psd_m2ps = 0.0;
  err.model.accel_vrw_mps2_sqrthz = 0.0;
  err.model.odo_speed_white_sigma_mps = 0.0;
  // Small turn-on biases (as small as the in-run ones): NEES tests the linear regime; a
  // 0.5 deg/s gyro bias makes azimuth errors the linearisation does not follow for a while.
  err.model.init_gyro_bias_sigma_radps = err.model.gyro_bias_sigma_radps;
  err.model.init_accel_bias_sigma_mps2 = err.model.accel_bias_f_sigma_mps2;
  err.pr_sigma_m = 1.0;
  err.rate_sigma_mps = 0.05;
  const std::vector<std::size_t> at = {9, 29, 59, 89, 119};  // epochs (t = 10 .. 120 s)
  std::vector<double> nees_sum(at.size(), 0.0);
  for (int run = 0; run < kRuns; ++run) {
    const Stream st = make_stream(120.0, err, 1000 + static_cast<std::uint64_t>(run));
    Tc3dFilter f{err.model};
    drive(f, st, nullptr, [&](std::size_t i) {
      for (std::size_t k = 0; k < at.size(); ++k) {
        if (at[k] != i) continue;
        const Tc3dVec e = true_error(f, st, i);
        const Tc3dVec w = f.covariance().ldlt().solve(e);
        nees_sum[k] += e.dot(w);
      }
    });
  }
  const double dof = static_cast<double>(S::size * kRuns);
  const double lo = chi_square_quantile_upper(0.975, dof) / kRuns;
  const double hi = chi_square_quantile_upper(0.025, dof) / kRuns;
  for (std::size_t k = 0; k < at.size(); ++k) {
    const double avg = nees_sum[k] / kRuns;
    std::printf("NEES at t = %3zu s: %.2f  (95 %% band [%.2f, %.2f], %d dof)\n", at[k] + 1, avg, lo, hi, S::size);
    EXPECT_GT(avg, lo);
    EXPECT_LT(avg, hi);
  }
}

// Realistic (non-zero) errors; a 60 s outage from t = 200 s keeping n satellites.
InjectedErrors realistic() {
  InjectedErrors err;
  err.enabled = true;
  err.pr_sigma_m = 1.0;
  err.rate_sigma_mps = 0.05;
  return err;
}

struct OutageResult {
  double rms_m = 0.0;
  double max_m = 0.0;
};

template <typename Filter>
OutageResult run_outage(Filter& f, const Stream& st, int n, double t0, double t1,
                        std::vector<NavSolution>* sols = nullptr) {
  std::vector<int> keep;
  double sum2 = 0.0, mx = 0.0;
  int count = 0;
  drive(
      f, st,
      [&](GnssEpoch& ep, std::size_t) {
        if (ep.t_s < t0 || ep.t_s >= t1) return;
        if (keep.empty()) {
          GnssEpoch tmp = ep;
          test::keep_highest(tmp, n);
          for (const auto& o : tmp.observations) keep.push_back(o.prn);
          if (keep.empty()) keep.push_back(-1);
        }
        std::vector<GnssSatObservation> kept;
        for (const auto& o : ep.observations) {
          if (std::find(keep.begin(), keep.end(), o.prn) != keep.end()) kept.push_back(o);
        }
        ep.observations = kept;
      },
      [&](std::size_t i) {
        if (sols) sols->push_back(f.solution());
        const double t = st.epochs[i].t_s;
        if (t < t0 || t >= t1) return;
        const double e = horizontal_error(f.solution(), st.rx[i].position);
        sum2 += e * e;
        mx = std::max(mx, e);
        ++count;
      });
  return {std::sqrt(sum2 / std::max(count, 1)), mx};
}

// Mean RMS over 20 noise realisations of a 60 s outage keeping 0..3 satellites (one drive says
// little: with the filter's own error model a single seed's outage ranges from 1 to 6 m with
// no satellite at all).
std::array<double, 4> partial_outage_means(const InjectedErrors& e) {
  constexpr int kSeeds = 20;
  std::array<double, 4> mean_rms{};
  for (int seed = 0; seed < kSeeds; ++seed) {
    const Stream st = make_stream(270.0, e, 42u + static_cast<std::uint64_t>(seed));
    for (int n = 0; n <= 3; ++n) {
      Tc3dFilter f{e.model};
      const OutageResult r = run_outage(f, st, n, 200.0, 260.0);
      EXPECT_TRUE(std::isfinite(r.rms_m));
      EXPECT_LT(r.max_m, 50.0);
      mean_rms[static_cast<std::size_t>(n)] += r.rms_m / kSeeds;
    }
  }
  return mean_rms;
}

// The odometer's white speed noise reaches the pitch through the speed slope and every rate
// update through the velocity. With the pitch's 3-sample window one satellite did worse than
// none (8.30 against 7.98 m over these seeds: the noise on the pitch, which the model does not
// carry); over the pitch window the tuning rule picks (21 samples) every kept satellite helps,
// with the odometer's noise and without it.
TEST(Tc3d, PartialOutagesBeatPredictionOnlyWithAndWithoutOdometerNoise) {
  const std::array<double, 4> with = partial_outage_means(realistic());
  InjectedErrors quiet = realistic();
  quiet.model.odo_speed_psd_m2ps = 1e-8;
  quiet.model.odo_speed_white_sigma_mps = 1e-4;
  const std::array<double, 4> without = partial_outage_means(quiet);
  for (int n = 0; n <= 3; ++n) {
    std::printf("60 s outage, %d satellites, mean RMS over 20 seeds: %.2f m with odometer noise, %.2f m without\n", n,
                with[static_cast<std::size_t>(n)], without[static_cast<std::size_t>(n)]);
  }
  for (std::size_t n = 1; n <= 3; ++n) {
    EXPECT_LT(without[n], without[0]) << n << " satellites, no odometer noise";
    EXPECT_LT(with[n], with[0]) << n << " satellites";
  }
}

TEST(Tc3dKfPci, IdenticalToKfWithFourOrMoreAndWithZeroSatellites) {
  const Stream st = make_stream(400.0, realistic(), 5);
  for (int n : {99, 0}) {
    Tc3dFilter kf{Tc3dConfig{}};
    Tc3dKfPciConfig pc;
    Tc3dKfPci pci(pc);
    std::vector<NavSolution> a, b;
    run_outage(kf, st, n, 330.0, 390.0, &a);
    run_outage(pci, st, n, 330.0, 390.0, &b);
    ASSERT_EQ(a.size(), b.size());
    bool identical = true;
    for (std::size_t i = 0; i < a.size(); ++i) {
      identical = identical && a[i].position.lat_rad == b[i].position.lat_rad &&
                  a[i].position.lon_rad == b[i].position.lon_rad && a[i].position.h_m == b[i].position.h_m &&
                  a[i].azimuth_rad == b[i].azimuth_rad && a[i].v_enu == b[i].v_enu;
    }
    EXPECT_TRUE(identical) << "satellites kept " << n;
    EXPECT_EQ(pci.stats().corrections, 0);
    std::size_t longest = 0;
    for (int prn = 1; prn <= Constellation::kCount; ++prn)
      longest = std::max(longest, pci.window_size(GnssSystem::gps, prn));
    if (n == 99) {  // no outage: windows full and bounded by window_s = 300 s at 1 Hz
      EXPECT_GE(longest, 290u);
      EXPECT_LE(longest, 301u);
    } else {  // windows restart after the 60 s gap
      EXPECT_LE(longest, 11u);
    }
  }
}

TEST(Tc3dKfPci, CorrelatedPseudorangeErrorsDuringPartialOutagesReport) {
  InjectedErrors err = realistic();
  err.pr_sigma_m = 0.5;
  err.correlated = true;
  const Stream st = make_stream(425.0, err, 11);
  for (int n = 3; n >= 1; --n) {
    Tc3dConfig fc;
    Tc3dFilter kf{fc};
    Tc3dKfPciConfig pc;
    pc.filter = fc;
    Tc3dKfPci pci(pc);
    const OutageResult a = run_outage(kf, st, n, 360.0, 420.0);
    const OutageResult b = run_outage(pci, st, n, 360.0, 420.0);
    std::printf(
        "correlated errors, %d satellites, 60 s: KF RMS %.2f m (max %.2f), KF-PCI RMS %.2f m "
        "(max %.2f); fits %d, failures %d, fit time %.1f ms, corrections %d\n",
        n, a.rms_m, a.max_m, b.rms_m, b.max_m, pci.stats().fits, pci.stats().fit_failures, 1e3 * pci.stats().fit_time_s,
        pci.stats().corrections);
    EXPECT_TRUE(std::isfinite(a.rms_m) && std::isfinite(b.rms_m));
    EXPECT_LT(a.max_m, 100.0);
    EXPECT_LT(b.max_m, 100.0);
    EXPECT_EQ(pci.stats().fits + pci.stats().fit_failures, n);
    EXPECT_GT(pci.stats().corrections, 0);
  }
}

// The training windows hold only the configured inputs (tc3d_kf_pci.hpp, Window): whatever
// the inputs, the same samples, targets and spans go into every satellite's fit.
TEST(Tc3dKfPci, WindowsHoldTheSameSamplesForEveryInputChoice) {
  const Stream st = make_stream(400.0, realistic(), 5);
  const unsigned choices[] = {kPciInputTime,
                              kPciInputElevation,
                              kPciInputPredictedRange,
                              kPciInputElevation | kPciInputTime,
                              kPciInputElevation | kPciInputPredictedRange,
                              kPciInputTime | kPciInputPredictedRange,
                              kPciInputElevation | kPciInputTime | kPciInputPredictedRange};
  std::vector<PciOutageDiagnostics> first;
  std::vector<std::size_t> sizes;
  for (const unsigned inputs : choices) {
    Tc3dKfPciConfig pc;
    pc.inputs = inputs;
    Tc3dKfPci pci(pc);
    run_outage(pci, st, 2, 330.0, 390.0);
    ASSERT_EQ(pci.outage_diagnostics().size(), 1u) << inputs;
    const PciOutageDiagnostics& d = pci.outage_diagnostics()[0];
    std::vector<std::size_t> now;
    for (int prn = 1; prn <= Constellation::kCount; ++prn) now.push_back(pci.window_size(GnssSystem::gps, prn));
    if (first.empty()) {
      first.push_back(d);
      sizes = now;
      EXPECT_EQ(d.models_attempted, 2);
      EXPECT_GT(d.training_samples, 100);
      continue;
    }
    EXPECT_EQ(now, sizes) << inputs;
    EXPECT_EQ(d.models_attempted, first[0].models_attempted) << inputs;
    EXPECT_EQ(d.training_span_s, first[0].training_span_s) << inputs;
    if (d.models_fitted == first[0].models_fitted && d.models_fitted > 0) {
      EXPECT_EQ(d.training_samples, first[0].training_samples) << inputs;
      EXPECT_EQ(d.target_rms, first[0].target_rms) << inputs;
    }
  }
}

// Four partial outages of 10 s with 2 satellites: with a retention window over the second and
// the fourth, the first and third lose their entries once the next begins; the entries kept
// and the navigation are those of keeping all.
TEST(Tc3dKfPci, RetentionDropsTheEntriesOfOutagesOutsideItsWindows) {
  const Stream st = make_stream(400.0, realistic(), 5);
  const auto partial = [](GnssEpoch& ep, std::size_t) {
    for (const double t0 : {300.0, 320.0, 340.0, 360.0}) {
      if (ep.t_s >= t0 && ep.t_s < t0 + 10.0) test::keep_highest(ep, 2);
    }
  };
  Tc3dKfPci all{Tc3dKfPciConfig{}};
  Tc3dKfPci kept{Tc3dKfPciConfig{}};
  kept.set_retention(PciOutageRetention({{319.5, 1.0}, {359.5, 1.0}}));
  std::vector<NavSolution> a, b;
  drive(all, st, partial, [&](std::size_t) { a.push_back(all.solution()); });
  drive(kept, st, partial, [&](std::size_t) { b.push_back(kept.solution()); });
  ASSERT_EQ(all.outage_diagnostics().size(), 4u);
  ASSERT_EQ(kept.outage_diagnostics().size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const PciOutageDiagnostics& x = all.outage_diagnostics()[2 * k + 1];
    const PciOutageDiagnostics& y = kept.outage_diagnostics()[k];
    EXPECT_EQ(y.start_s, x.start_s);
    EXPECT_EQ(y.models_attempted, x.models_attempted);
    EXPECT_EQ(y.models_fitted, x.models_fitted);
    EXPECT_EQ(y.reason, x.reason);
    EXPECT_EQ(y.training_samples, x.training_samples);
    EXPECT_EQ(y.corrections_applied, x.corrections_applied);
    EXPECT_EQ(y.max_abs_correction, x.max_abs_correction);
  }
  EXPECT_EQ(kept.outage_diagnostics()[0].start_s, 320.0);
  EXPECT_EQ(kept.outage_diagnostics()[0].models_attempted, 2);
  EXPECT_EQ(kept.outage_diagnostics()[1].start_s, 360.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].position.lat_rad, b[i].position.lat_rad) << i;
    ASSERT_EQ(a[i].position.h_m, b[i].position.h_m) << i;
  }
}

// The TC oracle (the ceiling of KF-PCI): the KF bit for bit outside partial outages, and with
// each kept pseudorange corrected by its labelled error, better than the KF inside them.
TEST(Tc3dKfOracle, KfOutsidePartialOutagesAndBelowItInside) {
  InjectedErrors err = realistic();
  err.pr_sigma_m = 0.5;
  err.correlated = true;
  const Stream st = make_stream(425.0, err, 11);
  {
    Tc3dFilter kf{Tc3dConfig{}};
    Tc3dKfOracle oracle{Tc3dConfig{}};
    std::vector<NavSolution> a, b;
    run_outage(kf, st, 0, 360.0, 420.0, &a);
    run_outage(oracle, st, 0, 360.0, 420.0, &b);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].position.lat_rad, b[i].position.lat_rad) << i;
      ASSERT_EQ(a[i].position.lon_rad, b[i].position.lon_rad) << i;
    }
  }
  // KF and oracle over the 60 s outage keeping n satellites, printed.
  const auto kf_and_oracle = [](const Stream& stream, int n, const char* errors) {
    Tc3dFilter kf{Tc3dConfig{}};
    Tc3dKfOracle oracle{Tc3dConfig{}};
    const OutageResult a = run_outage(kf, stream, n, 360.0, 420.0);
    const OutageResult b = run_outage(oracle, stream, n, 360.0, 420.0);
    std::printf("%s, %d satellites, 60 s: KF RMS %.2f m, oracle RMS %.2f m\n", errors, n, a.rms_m, b.rms_m);
    return std::pair<OutageResult, OutageResult>{a, b};
  };
  // White pseudorange noise: the corrected pseudoranges are exact, and the oracle does better
  // on average (over 8 seeds: in one drive the error at the outage start can outweigh it).
  InjectedErrors white = realistic();
  white.pr_sigma_m = 2.0;
  std::array<double, 4> kf_sum{}, oracle_sum{};
  for (std::uint64_t seed = 11; seed < 19; ++seed) {
    const Stream ws = make_stream(425.0, white, seed);
    for (int n = 3; n >= 1; --n) {
      const auto [kf, oracle] = kf_and_oracle(ws, n, "white 2 m errors");
      kf_sum[static_cast<std::size_t>(n)] += kf.rms_m;
      oracle_sum[static_cast<std::size_t>(n)] += oracle.rms_m;
    }
  }
  for (int n = 3; n >= 2; --n) {
    EXPECT_LT(oracle_sum[static_cast<std::size_t>(n)], kf_sum[static_cast<std::size_t>(n)]) << n << " satellites";
  }
  // One satellite hardly informs the position (its range mostly goes to the clock): exact or
  // not, the two stay within 2 % (53.2 m and 53.5 m summed over the seeds).
  EXPECT_LT(oracle_sum[1], 1.02 * kf_sum[1]);
  // Correlated errors: the KF's clock and position at the outage start carry the errors
  // of before, and the corrected pseudoranges of the kept satellites disagree with them by
  // those; reported, not bounded (docs/tc3d.md, "Ceiling").
  for (int n = 3; n >= 1; --n) EXPECT_TRUE(std::isfinite(kf_and_oracle(st, n, "correlated errors").second.rms_m));
}

// Counts the records a method hands over.
class RecordCount final : public UpdateSink {
 public:
  void on_update(const UpdateRecord& r) noexcept override {
    ++records;
    if (r.fused) ++fused;
  }
  int records = 0;
  int fused = 0;
};

TEST(Tc3dMethod, HandsOverEachEpochsRecordsAndRefusesToLoseAny) {
  const Stream st = make_stream(20.0, InjectedErrors{}, 3);
  const MethodRow* row = MethodRegistry::find(Scheme::tc3d, "kf");
  ASSERT_NE(row, nullptr);
  const std::unique_ptr<NavMethod> m = row->make(MethodSettings{});
  GnssFix fix;
  fix.clock_bias_m = st.clock_bias0;
  fix.clock_drift_mps = st.clock_drift0;
  m->start(st.start, st.odo.front().speed_mps, fix);
  RecordCount none;
  m->updates(none);
  EXPECT_EQ(none.records, 0);  // nothing before the first epoch
  std::size_t io = 0, ie = 0;
  for (const ImuSample& imu : st.imu) {
    while (io < st.odo.size() && st.odo[io].t_s <= imu.t_s) m->odometer(st.odo[io++]);
    m->imu(imu);
    if (ie >= st.epochs.size() || std::abs(st.epochs[ie].t_s - imu.t_s) >= 1e-9) continue;
    GnssEpoch ep = st.epochs[ie++];
    const double mask_rad = Tc3dConfig{}.elevation_mask_rad;
    std::erase_if(ep.observations, [&](const GnssSatObservation& o) { return o.elevation_rad < mask_rad; });
    ASSERT_GE(ep.observations.size(), 4u);
    if (ie < 10) {
      m->gnss(ep);
      // The latest epoch's records only: a pseudorange and a rate per satellite above the
      // mask, all fused with exact observations.
      RecordCount c;
      m->updates(c);
      EXPECT_EQ(c.records, 2 * static_cast<int>(ep.observations.size())) << ie;
      EXPECT_EQ(c.fused, c.records) << ie;
      continue;
    }
    // 72 satellites (copies of the real ones under new PRNs): 144 records, more than the
    // ring holds. Counts that silently lost some would misreport the filter.
    std::vector<GnssSatObservation> copies;
    while (copies.size() < 72) {
      GnssSatObservation c = ep.observations[copies.size() % ep.observations.size()];
      c.prn = 100 + static_cast<int>(copies.size());
      copies.push_back(c);
    }
    ep.observations = copies;
    EXPECT_THROW(m->gnss(ep), FilterError);
    break;
  }
  EXPECT_EQ(ie, 10u);
}

TEST(Tc3d, RejectsBadInput) {
  Tc3dConfig c;
  c.gyro_bias_tau_s = -1.0;
  EXPECT_THROW(Tc3dFilter{c}, ConfigError);
  Tc3dFilter f{Tc3dConfig{}};
  ImuSample imu;
  EXPECT_THROW(f.on_imu(imu), DataError);
  NavSolution s;
  s.position = test::kingston();
  f.initialize(s, 10.0, 0.0, 0.0);
  imu.f_b = Eigen::Vector3d(0.0, 0.0, 9.8);
  f.on_imu(imu);
  EXPECT_THROW(f.on_imu(imu), DataError);
  GnssEpoch ep;
  ep.t_s = 5.0;
  EXPECT_THROW(f.on_gnss(ep), DataError);
}

// A solution asked for between the start and the first IMU sample (the session writes a row at
// its start epoch) is the start, not the empty mechanization (latitude 0, longitude 0, t 0, which
// made replay's aided RMS read 172 km).
TEST(Tc3d, SolutionBeforeTheFirstImuSampleIsTheStart) {
  Tc3dFilter f{Tc3dConfig{}};
  NavSolution s;
  s.t_s = 12.5;
  s.position = test::kingston();
  s.v_enu = Eigen::Vector3d(3.0, 4.0, 0.0);
  s.azimuth_rad = std::atan2(3.0, 4.0);
  f.initialize(s, 5.0, 0.0, 0.0);
  const NavSolution n = f.solution();
  EXPECT_EQ(n.t_s, 12.5);
  EXPECT_EQ(n.position.lat_rad, s.position.lat_rad);
  EXPECT_EQ(n.position.lon_rad, s.position.lon_rad);
  EXPECT_EQ(n.position.h_m, s.position.h_m);
  EXPECT_EQ(n.v_enu, s.v_enu);
  EXPECT_EQ(n.azimuth_rad, s.azimuth_rad);
  EXPECT_FALSE(n.gnss_aided);
}

}  // namespace
}  // namespace sumonav::nav
