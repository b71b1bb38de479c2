#pragma once
// Synthetic drives and sensor errors for the LC 2D KF / KF-PCI tests (core + nav only).
//
// Truth: riss_test_support's TruthGenerator (closed-form motion, RK4 positions, exact inertial
// measurements) on a drive of straights and smooth 90-degree turns: 30 s straight, 10 s turn
// with a raised-cosine turn rate (peak 0.314 rad/s), four turns one way then four the other
// (two rounded squares traced in opposite senses, i.e. a figure-eight of squares), speed
// 15 + 3 sin(2 pi t / 70) m/s.
//
// Sensor errors (SensorErrorModel): exactly the LC filter's stochastic model - gyro bias
// first-order Gauss-Markov (exact discretisation at the IMU rate) plus white noise, odometer
// speed error integrating a Gauss-Markov acceleration error plus white noise per sample,
// white GNSS position/velocity noise - and, optionally, a composite nonlinear gyro error the
// filter does not model (temperature-driven bias drift and scale-factor nonlinearity).

#include <cmath>
#include <vector>

#include "riss_test_support.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/nav/lc2d_filter.hpp"

namespace sumonav::nav::test {

inline constexpr double kPi = 3.14159265358979323846;

inline Motion figure_eight_of_squares(double straight_s = 30.0, double turn_s = 10.0, double azimuth0_rad = 0.3) {
  const double period = straight_s + turn_s;
  auto sign = [](long k) { return ((k / 4) % 2 == 0) ? -1.0 : 1.0; };  // -1: left (A decreases)
  Motion m;
  m.speed = [](double t) { return 15.0 + 3.0 * std::sin(2.0 * kPi * t / 70.0); };
  m.speed_dot = [](double t) { return 3.0 * 2.0 * kPi / 70.0 * std::cos(2.0 * kPi * t / 70.0); };
  m.azimuth = [=](double t) {
    const auto k = static_cast<long>(std::floor(t / period));
    double a = azimuth0_rad;
    for (long i = 0; i < k; ++i) a += sign(i) * 0.5 * kPi;
    const double u = t - static_cast<double>(k) * period - straight_s;
    if (u > 0.0) a += sign(k) * 0.5 * kPi * (u / turn_s - std::sin(2.0 * kPi * u / turn_s) / (2.0 * kPi));
    return a;
  };
  m.azimuth_dot = [=](double t) {
    const auto k = static_cast<long>(std::floor(t / period));
    const double u = t - static_cast<double>(k) * period - straight_s;
    if (u <= 0.0) return 0.0;
    return sign(k) * 0.5 * kPi / turn_s * (1.0 - std::cos(2.0 * kPi * u / turn_s));
  };
  return m;
}

inline Geodetic kingston() { return Geodetic{44.2312 * kPi / 180.0, -76.4860 * kPi / 180.0, 75.0}; }

/// Truth at 100 Hz for `duration_s`, generated once.
struct Drive {
  double dt_s = 0.01;
  std::vector<TruthPoint> points;
};

inline Drive make_drive(double duration_s, double dt_s = 0.01) {
  Drive d;
  d.dt_s = dt_s;
  TruthGenerator gen(figure_eight_of_squares(), kingston(), dt_s);
  const auto n = static_cast<long>(std::llround(duration_s / dt_s));
  d.points.reserve(static_cast<std::size_t>(n + 1));
  for (long k = 0; k <= n; ++k) {
    d.points.push_back(gen.current());
    if (k < n) gen.advance();
  }
  return d;
}

inline constexpr int kOdoEvery = 10;    ///< odometer every 10th IMU sample: 10 Hz
inline constexpr int kGnssEvery = 100;  ///< GNSS every 100th: 1 Hz

/// The 900 s figure-eight drive, generated once per test binary.
inline const Drive& drive_900s() {
  static const Drive d = make_drive(900.0);
  return d;
}

struct SensorErrorModel {
  bool enabled = false;
  double gyro_bias_sigma0 = 0.0, gyro_bias_gm_sigma = 0.0, gyro_bias_tau_s = 600.0, gyro_arw = 0.0;
  double gyro_bias_const_sigma = 0.0;  // a random-constant bias besides the GM one (own stream)
  double odo_speed_sigma0 = 0.0, odo_accel_sigma = 0.0, odo_accel_tau_s = 10.0, odo_white = 0.0;
  double gnss_pos_sigma = 0.0, gnss_vel_sigma = 0.0;
  double init_pos_sigma = 0.0, init_azimuth_sigma = 0.0;
  // Composite nonlinear gyro error (not in the filter's model):
  //   w_m += k_temp (T(t) - T(0)) + k_quad w |w| + k_cubic w^3,
  //   T(t) = 15 (1 - exp(-t / 400)) + 2 sin(2 pi t / 900)  [degC above start].
  double k_temp_radps_per_c = 0.0;
  double k_quad_s_per_rad = 0.0;
  double k_cubic_s2_per_rad2 = 0.0;
};

/// One run's sensor stream: IMU at every truth point, odometer every `odo_every` points,
/// GNSS every `gnss_every` points, plus the true sensor errors for NEES.
struct SensorStream {
  std::vector<ImuSample> imu;
  std::vector<double> gyro_bias;  // true GM bias at each IMU sample
  double gyro_bias_const = 0.0;   // true random-constant bias
  std::vector<double> odo_error;  // true integrated odometer speed error s(t) at each IMU sample
  std::vector<double> odo_accel;  // true odometer acceleration error a(t)
  std::vector<OdoSample> odo;     // at IMU index i * odo_every
  std::vector<GnssFix> gnss;      // at IMU index i * gnss_every
  NavSolution start;
  double start_speed = 0.0;
};

inline double temperature_c(double t) {
  return 15.0 * (1.0 - std::exp(-t / 400.0)) + 2.0 * std::sin(2.0 * kPi * t / 900.0);
}

inline SensorStream make_stream(const Drive& d, const SensorErrorModel& e, std::uint64_t seed, int odo_every = 10,
                                int gnss_every = 100) {
  RngStream rng(seed);
  const double dt = d.dt_s;
  SensorStream s;
  const std::size_t n = d.points.size();
  s.imu.resize(n);
  s.gyro_bias.resize(n);
  s.odo_error.resize(n);
  s.odo_accel.resize(n);
  double b = e.enabled ? e.gyro_bias_sigma0 * rng.normal() : 0.0;
  if (e.enabled) s.gyro_bias_const = e.gyro_bias_const_sigma * RngStream(seed ^ 0x5bd1e995u).normal();
  double a = e.enabled ? e.odo_accel_sigma * rng.normal() : 0.0;
  double sp = e.enabled ? e.odo_speed_sigma0 * rng.normal() : 0.0;
  const double fb = std::exp(-dt / e.gyro_bias_tau_s);
  const double fa = std::exp(-dt / e.odo_accel_tau_s);
  const double qb = e.gyro_bias_gm_sigma * std::sqrt(1.0 - fb * fb);
  const double qa = e.odo_accel_sigma * std::sqrt(1.0 - fa * fa);
  const double sg = e.gyro_arw / std::sqrt(dt);
  for (std::size_t k = 0; k < n; ++k) {
    const TruthPoint& p = d.points[k];
    if (k > 0 && e.enabled) {
      b = fb * b + qb * rng.normal();
      const double a_new = fa * a + qa * rng.normal();
      sp += 0.5 * (a + a_new) * dt;
      a = a_new;
    }
    s.gyro_bias[k] = b;
    s.odo_error[k] = sp;
    s.odo_accel[k] = a;
    ImuSample imu;
    imu.t_s = p.t_s;
    imu.w_ib_b = p.w_ib_b;
    imu.f_b = p.f_b;
    // The unit's temperature reading: the profile the drift follows, read exactly.
    if (e.enabled) imu.temp_c = 20.0 + temperature_c(p.t_s);
    if (e.enabled) {
      const double w = p.w_ib_b.z();
      imu.w_ib_b.z() += s.gyro_bias_const + b + sg * rng.normal() +
                        e.k_temp_radps_per_c * (temperature_c(p.t_s) - temperature_c(0.0)) +
                        e.k_quad_s_per_rad * w * std::abs(w) + e.k_cubic_s2_per_rad2 * w * w * w;
    }
    s.imu[k] = imu;
    if (k % static_cast<std::size_t>(odo_every) == 0) {
      OdoSample o;
      o.t_s = p.t_s;
      o.speed_mps = p.input.odo_speed_mps + (e.enabled ? sp + e.odo_white * rng.normal() : 0.0);
      s.odo.push_back(o);
    }
    if (k % static_cast<std::size_t>(gnss_every) == 0) {
      GnssFix f;
      f.valid = true;
      f.velocity_valid = true;
      f.satellites_used = 8;
      f.position = p.position;
      f.v_enu = p.v_enu;
      if (e.enabled) {
        const double lat = p.position.lat_rad;
        const double m = earth::r_meridian(lat) + p.position.h_m;
        const double nn = (earth::r_normal(lat) + p.position.h_m) * std::cos(lat);
        f.position.lon_rad += e.gnss_pos_sigma * rng.normal() / nn;
        f.position.lat_rad += e.gnss_pos_sigma * rng.normal() / m;
        f.v_enu.x() += e.gnss_vel_sigma * rng.normal();
        f.v_enu.y() += e.gnss_vel_sigma * rng.normal();
        f.sigma_east_m = f.sigma_north_m = e.gnss_pos_sigma;
        f.sigma_v_mps = e.gnss_vel_sigma;
      }
      s.gnss.push_back(f);
    }
  }
  const TruthPoint& p0 = d.points.front();
  s.start.t_s = p0.t_s;
  s.start.position = p0.position;
  s.start.azimuth_rad = p0.azimuth_rad;
  if (e.enabled) {
    const double lat = p0.position.lat_rad;
    s.start.position.lon_rad +=
        e.init_pos_sigma * rng.normal() / ((earth::r_normal(lat) + p0.position.h_m) * std::cos(lat));
    s.start.position.lat_rad += e.init_pos_sigma * rng.normal() / (earth::r_meridian(lat) + p0.position.h_m);
    s.start.azimuth_rad += e.init_azimuth_sigma * rng.normal();
  }
  s.start_speed = s.odo.front().speed_mps;
  return s;
}

/// The filter's own stochastic model, from its configuration: a random-constant bias plus a
/// stationary Gauss-Markov one, or (GyroBiasModel::gauss_markov) one Gauss-Markov bias
/// starting at the initial sigma.
inline SensorErrorModel filter_model_errors(const Lc2dConfig& c) {
  SensorErrorModel e;
  e.enabled = true;
  const bool constant = c.gyro_bias_model == GyroBiasModel::constant_plus_gm;
  e.gyro_bias_const_sigma = constant ? c.gyro_bias_initial_sigma_radps : 0.0;
  e.gyro_bias_sigma0 = constant ? c.gyro_bias_gm_sigma_radps : c.gyro_bias_initial_sigma_radps;
  e.gyro_bias_gm_sigma = c.gyro_bias_gm_sigma_radps;
  e.gyro_bias_tau_s = c.gyro_bias_gm_tau_s;
  e.gyro_arw = c.gyro_arw_radpsqrts;
  e.odo_speed_sigma0 = c.odo_speed_initial_sigma_mps;
  e.odo_accel_sigma = c.odo_accel_gm_sigma_mps2;
  e.odo_accel_tau_s = c.odo_accel_gm_tau_s;
  e.odo_white = c.odo_speed_noise_mps;
  e.gnss_pos_sigma = 2.5;
  e.gnss_vel_sigma = 0.1;
  e.init_pos_sigma = c.initial_position_sigma_m;
  e.init_azimuth_sigma = c.initial_azimuth_sigma_rad;
  return e;
}

/// Outage intervals [start, end) in seconds; GNSS epochs inside them are invalid fixes.
struct Outage {
  double start_s;
  double end_s;
};

inline bool in_outage(double t, const std::vector<Outage>& outages) {
  for (const Outage& o : outages) {
    if (t >= o.start_s - 1e-9 && t < o.end_s - 1e-9) return true;
  }
  return false;
}

/// Feeds the stream to `filter` (Lc2dFilter or Lc2dKfPci) and calls on_sample(k, is_gnss)
/// after every IMU sample (after the GNSS epoch, if one falls on it).
template <typename Filter, typename OnSample>
void run_stream(Filter& filter, const SensorStream& s, int odo_every, int gnss_every,
                const std::vector<Outage>& outages, OnSample&& on_sample) {
  filter.initialize(s.start, s.start_speed);
  const std::size_t n = s.imu.size();
  const auto oe = static_cast<std::size_t>(odo_every);
  const auto ge = static_cast<std::size_t>(gnss_every);
  for (std::size_t k = 0; k < n; ++k) {
    if (k % oe == 0) filter.on_odometer(s.odo[k / oe]);
    filter.on_imu(s.imu[k]);
    const bool gnss = k > 0 && k % ge == 0;
    if (gnss) {
      GnssFix f = s.gnss[k / ge];
      if (in_outage(s.imu[k].t_s, outages)) {
        f.valid = false;
        f.satellites_used = 2;
      }
      filter.on_gnss_fix(s.imu[k].t_s, f);
    }
    on_sample(k, gnss);
  }
}

inline double horizontal_error_m(const NavSolution& sol, const TruthPoint& tp) {
  const Eigen::Vector3d d = enu_difference_m(sol.position, tp.position);
  return std::hypot(d.x(), d.y());
}

}  // namespace sumonav::nav::test
