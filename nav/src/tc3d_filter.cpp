// Tightly coupled 3D RISS/GNSS KF (docs/tc3d.md).
#include "sumonav/nav/tc3d_filter.hpp"

#include "config_checks.hpp"

#include "sumonav/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sumonav/core/earth.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/nav/lever_arm.hpp"

namespace sumonav::nav {
namespace {

using S = Tc3dStates;

void require_positive(double v, const char* name) { detail::require_positive(v, "tc3d", name); }
void require_non_negative(double v, const char* name) { detail::require_non_negative(v, "tc3d", name); }

// Sines and cosines of azimuth, pitch and roll, taken once per linearization: the Jacobians
// below all need them (36 sine and cosine calls of these angles per covariance step before,
// now 6), and the same call on the same angle gives the same bits, so sharing them changes
// nothing.
struct AttitudeTrig {
  double sa, ca, sp, cp, sr, cr;
};
AttitudeTrig attitude_trig(double a, double p, double r) {
  return {std::sin(a), std::cos(a), std::sin(p), std::cos(p), std::sin(r), std::cos(r)};
}
AttitudeTrig attitude_trig(const Riss3dState& s) { return attitude_trig(s.azimuth_rad, s.pitch_rad, s.roll_rad); }

// Direction of the forward axis and its partials: u = (sA cp, cA cp, sp).
struct Direction {
  Eigen::Vector3d u, du_da, du_dp;
};
Direction direction(const AttitudeTrig& t) {
  const double sa = t.sa, ca = t.ca, sp = t.sp, cp = t.cp;
  return {Eigen::Vector3d(sa * cp, ca * cp, sp), Eigen::Vector3d(ca * cp, -sa * cp, 0.0),
          Eigen::Vector3d(-sa * sp, -ca * sp, cp)};
}
// For angles other than the linearization's (the true-rate check, the pitch noise): the roll
// does not enter the forward axis.
Direction direction(double a, double p) {
  return direction(AttitudeTrig{std::sin(a), std::cos(a), std::sin(p), std::cos(p), 0.0, 1.0});
}

// Body z in ENU and its partials (docs/riss.md).
struct BodyZ {
  Eigen::Vector3d z, dz_da, dz_dp, dz_dr;
};
BodyZ body_z(const AttitudeTrig& t) {
  const double sa = t.sa, ca = t.ca, sp = t.sp, cp = t.cp;
  const double sr = t.sr, cr = t.cr;
  BodyZ b;
  b.z = Eigen::Vector3d(ca * sr - sa * sp * cr, -sa * sr - ca * sp * cr, cp * cr);
  b.dz_da = Eigen::Vector3d(-sa * sr - ca * sp * cr, -ca * sr + sa * sp * cr, 0.0);
  b.dz_dp = Eigen::Vector3d(-sa * cp * cr, -ca * cp * cr, -sp * cr);
  b.dz_dr = Eigen::Vector3d(ca * cr + sa * sp * sr, -sa * cr + ca * sp * sr, -cp * sr);
  return b;
}

// Partials of pitch and roll with respect to the error state (tilt equations, g_north and the
// Earth-rate dependence of z_b on the tilt left out: relative 1e-6 and 1e-4 of the kept terms).
struct TiltJacobian {
  Tc3dRow dp = Tc3dRow::Zero();
  Tc3dRow dr = Tc3dRow::Zero();
};
TiltJacobian tilt_jacobian(const Tc3dLinearization& lin, const AttitudeTrig& trig, const BodyZ& bz) {
  const Riss3dState& s = lin.riss;
  const double g = s.earth.gravity(s.position.lat_rad, s.position.h_m);
  const double cp = trig.cp, cr = trig.cr;
  TiltJacobian t;
  // p = asin((f_y - a) / g): f_y = f_y_raw - (b + db), a = a_raw (1 - (s + ds)).
  t.dp(S::accel_bias_f) = -1.0 / (g * cp);
  t.dp(S::odo_scale) = lin.accel_raw_mps2 / (g * cp);
  // rho = (f_x + v (w + w_ie . z_b)) / (g cp) = -sin r.
  const double wz_ie = earth::w_ie_enu(s.position.lat_rad).dot(bz.z);
  const double v = s.speed_mps, w = s.w_z_radps;
  Tc3dRow drho = Tc3dRow::Zero();
  drho(S::accel_bias_x) = -1.0 / (g * cp);
  drho(S::odo_scale) = -lin.speed_raw_mps * (w + wz_ie) / (g * cp);
  drho(S::gyro_bias) = -v / (g * cp);
  const double rho = -trig.sr;
  drho += rho * std::tan(s.pitch_rad) * t.dp;
  t.dr = -drho / cr;
  return t;
}

Tc3dVelJac velocity_jacobian(const Tc3dLinearization& lin, const AttitudeTrig& trig, const TiltJacobian& t) {
  const Riss3dState& s = lin.riss;
  const Direction d = direction(trig);
  const double v = s.speed_mps;
  Tc3dVelJac j = Tc3dVelJac::Zero();
  // v_enu = v u(A, p):  d v_enu = u dv + v du/dA dA + v du/dp dp,  dv = -v_raw ds.
  j.col(S::odo_scale) = -lin.speed_raw_mps * d.u;
  j.col(S::azimuth) = v * d.du_da;
  const Eigen::Vector3d vdp = v * d.du_dp;
  j += vdp * t.dp;
  return j;
}

Tc3dMat f_matrix(const Tc3dLinearization& lin, const Tc3dConfig& c, const AttitudeTrig& trig) {
  const Riss3dState& s = lin.riss;
  Tc3dMat f = Tc3dMat::Zero();
  const BodyZ bz = body_z(trig);
  const TiltJacobian t = tilt_jacobian(lin, trig, bz);
  const Tc3dVelJac jv = velocity_jacobian(lin, trig, t);
  f.block<3, S::size>(S::pos_e, 0) = jv;

  // dA/dt = -(w - w_in . z_b) / (cp cr).
  const double lat = s.position.lat_rad, h = s.position.h_m;
  const double cp = trig.cp, cr = trig.cr;
  const double cpcr = cp * cr;
  const double adot = s.rates.azimuth_rate_radps;
  const double rn = s.earth.r_normal(lat) + h, rm = s.earth.r_meridian(lat) + h;
  const double tl = std::tan(lat);
  const Eigen::Vector3d w_in(-s.v_enu.y() / rm, earth::kOmegaIe * std::cos(lat) + s.v_enu.x() / rn,
                             earth::kOmegaIe * std::sin(lat) + s.v_enu.x() * tl / rn);
  const double dadot_dp = w_in.dot(bz.dz_dp) / cpcr + adot * std::tan(s.pitch_rad);
  const double dadot_dr = w_in.dot(bz.dz_dr) / cpcr + adot * std::tan(s.roll_rad);
  const double dadot_da = w_in.dot(bz.dz_da) / cpcr;
  // Transport rate through the velocity error: d w_in / d v_e = (0, 1/rn, tan/rn),
  // d w_in / d v_n = (-1/rm, 0, 0).
  const Eigen::Matrix<double, 1, 3> dadot_dv(bz.z.y() / rn + bz.z.z() * tl / rn, -bz.z.x() / rm, 0.0);
  Tc3dRow row = dadot_dp * t.dp + dadot_dr * t.dr;
  row += (dadot_dv / cpcr) * jv;
  row(S::azimuth) += dadot_da;
  row(S::gyro_bias) += 1.0 / cpcr;  // w = w_raw - (b + db)
  f.row(S::azimuth) = row;

  f(S::gyro_bias, S::gyro_bias) = -1.0 / c.gyro_bias_tau_s;
  f(S::odo_scale, S::odo_scale) = -1.0 / c.odo_scale_tau_s;
  f(S::accel_bias_f, S::accel_bias_f) = -1.0 / c.accel_bias_f_tau_s;
  f(S::accel_bias_x, S::accel_bias_x) = -1.0 / c.accel_bias_x_tau_s;
  f(S::clock_bias, S::clock_drift) = 1.0;
  return f;
}

Tc3dMat qc_matrix(const Tc3dLinearization& lin, const Tc3dConfig& c, const AttitudeTrig& trig) {
  const Riss3dState& s = lin.riss;
  Tc3dMat q = Tc3dMat::Zero();
  const Direction d = direction(trig);
  const double g = s.earth.gravity(s.position.lat_rad, s.position.h_m);
  const double cp = trig.cp, cr = trig.cr;
  // White odometer speed noise along the forward axis.
  q.block<3, 3>(S::pos_e, S::pos_e) += c.odo_speed_psd_m2ps * (d.u * d.u.transpose());
  // White forward specific-force noise through the pitch: d v_enu = v du/dp (-n_f / (g cp)).
  const Eigen::Vector3d gp = (s.speed_mps / (g * cp)) * d.du_dp;
  q.block<3, 3>(S::pos_e, S::pos_e) += c.accel_vrw_mps2_sqrthz * c.accel_vrw_mps2_sqrthz * (gp * gp.transpose());
  // Gyro white noise.
  q(S::azimuth, S::azimuth) = c.gyro_arw_radps_sqrthz * c.gyro_arw_radps_sqrthz / (cp * cr * cp * cr);
  // Gauss-Markov drivers: q = 2 sigma^2 / tau.
  q(S::gyro_bias, S::gyro_bias) = 2.0 * c.gyro_bias_sigma_radps * c.gyro_bias_sigma_radps / c.gyro_bias_tau_s;
  q(S::odo_scale, S::odo_scale) = 2.0 * c.odo_scale_sigma * c.odo_scale_sigma / c.odo_scale_tau_s;
  q(S::accel_bias_f, S::accel_bias_f) =
      2.0 * c.accel_bias_f_sigma_mps2 * c.accel_bias_f_sigma_mps2 / c.accel_bias_f_tau_s;
  q(S::accel_bias_x, S::accel_bias_x) =
      2.0 * c.accel_bias_x_sigma_mps2 * c.accel_bias_x_sigma_mps2 / c.accel_bias_x_tau_s;
  q(S::clock_bias, S::clock_bias) = c.clock_bias_psd_m2ps;
  q(S::clock_drift, S::clock_drift) = c.clock_drift_psd_m2ps3;
  return q;
}

}  // namespace

void validate(const Tc3dConfig& c) {
  require_positive(c.gyro_bias_sigma_radps, "gyro_bias_sigma_radps");
  require_positive(c.gyro_bias_tau_s, "gyro_bias_tau_s");
  require_non_negative(c.gyro_arw_radps_sqrthz, "gyro_arw_radps_sqrthz");
  require_positive(c.odo_scale_sigma, "odo_scale_sigma");
  require_positive(c.odo_scale_tau_s, "odo_scale_tau_s");
  require_non_negative(c.odo_speed_psd_m2ps, "odo_speed_psd_m2ps");
  if (c.pitch_window < 2 || c.pitch_window > OdometerDifferentiator::kMaxWindow) {
    throw ConfigError("tc3d.pitch_window", "must be in [2, 32], got " + std::to_string(c.pitch_window));
  }
  if (c.odo_diff_window < 2 || c.odo_diff_window > OdometerDifferentiator::kMaxWindow) {
    throw ConfigError("tc3d.odo_diff_window", "must be in [2, 32], got " + std::to_string(c.odo_diff_window));
  }
  require_positive(c.accel_bias_f_sigma_mps2, "accel_bias_f_sigma_mps2");
  require_positive(c.accel_bias_f_tau_s, "accel_bias_f_tau_s");
  require_positive(c.accel_bias_x_sigma_mps2, "accel_bias_x_sigma_mps2");
  require_positive(c.accel_bias_x_tau_s, "accel_bias_x_tau_s");
  require_non_negative(c.accel_vrw_mps2_sqrthz, "accel_vrw_mps2_sqrthz");
  require_non_negative(c.clock_bias_psd_m2ps, "clock_bias_psd_m2ps");
  require_non_negative(c.clock_drift_psd_m2ps3, "clock_drift_psd_m2ps3");
  require_positive(c.pseudorange_sigma_floor_m, "pseudorange_sigma_floor_m");
  require_positive(c.rate_sigma_floor_mps, "rate_sigma_floor_mps");
  if (!(c.gate_probability > 0.0 && c.gate_probability <= 1.0)) {
    throw ConfigError("tc3d.gate_probability", "must be in (0, 1], got " + std::to_string(c.gate_probability));
  }
  if (!(c.elevation_mask_rad >= -1.5707963267948966 && c.elevation_mask_rad < 1.5707963267948966)) {
    throw ConfigError("tc3d.elevation_mask_rad",
                      "must be in [-pi/2, pi/2), got " + std::to_string(c.elevation_mask_rad));
  }
  require_positive(c.init_pos_sigma_m, "init_pos_sigma_m");
  require_positive(c.init_up_sigma_m, "init_up_sigma_m");
  require_positive(c.init_azimuth_sigma_rad, "init_azimuth_sigma_rad");
  require_positive(c.init_clock_bias_sigma_m, "init_clock_bias_sigma_m");
  require_positive(c.init_clock_drift_sigma_mps, "init_clock_drift_sigma_mps");
  require_positive(c.init_isb_sigma_m, "init_isb_sigma_m");
  require_non_negative(c.isb_psd_m2ps, "isb_psd_m2ps");
  require_non_negative(c.init_gyro_bias_sigma_radps, "init_gyro_bias_sigma_radps");
  require_non_negative(c.init_accel_bias_sigma_mps2, "init_accel_bias_sigma_mps2");
  require_non_negative(c.odo_speed_white_sigma_mps, "odo_speed_white_sigma_mps");
  require_positive(c.odo_period_s, "odo_period_s");
  if (c.reset_after_rejections < 0) {
    throw ConfigError("tc3d.reset_after_rejections",
                      "must be >= 0 (0: never reset), got " + std::to_string(c.reset_after_rejections));
  }
  require_positive(c.covariance_rate_hz, "covariance_rate_hz");
  validate_lever_arm(c.lever_arm_b_m, "tc3d.lever_arm_b_m");
}

// ---------------------------------------------------------------------------------------------
// Error model
// ---------------------------------------------------------------------------------------------

Tc3dVelJac tc3d_velocity_jacobian(const Tc3dLinearization& lin) {
  const AttitudeTrig trig = attitude_trig(lin.riss);
  return velocity_jacobian(lin, trig, tilt_jacobian(lin, trig, body_z(trig)));
}

Tc3dMat tc3d_f_matrix(const Tc3dLinearization& lin, const Tc3dConfig& c) {
  return f_matrix(lin, c, attitude_trig(lin.riss));
}

Tc3dMat tc3d_qc_matrix(const Tc3dLinearization& lin, const Tc3dConfig& c) {
  return qc_matrix(lin, c, attitude_trig(lin.riss));
}

Eigen::Vector4d tc3d_true_rates(const Tc3dLinearization& lin, const Tc3dVec& x) {
  const Riss3dState& s = lin.riss;
  const double ds = x(S::odo_scale);
  RissInput u;
  u.w_z_radps = s.w_z_radps - x(S::gyro_bias);
  u.f_x_mps2 = lin.f_x_mps2 - x(S::accel_bias_x);
  u.f_y_mps2 = lin.f_y_mps2 - x(S::accel_bias_f);
  u.odo_speed_mps = s.speed_mps - lin.speed_raw_mps * ds;
  u.odo_accel_mps2 = lin.accel_mps2 - lin.accel_raw_mps2 * ds;
  const double a = s.azimuth_rad + x(S::azimuth);
  const double lat = s.position.lat_rad, h = s.position.h_m;
  const RissTilt tilt = riss3d_tilt(u, s.earth.gravity(lat, h), s.earth.gravity_north(lat, h), lat, a);
  const RissRates r = riss3d_rates(s.position, a, tilt.pitch_rad, tilt.roll_rad, u.odo_speed_mps, u.w_z_radps, s.earth);
  const Direction d = direction(a, tilt.pitch_rad);
  const Eigen::Vector3d v = u.odo_speed_mps * d.u;
  return {v.x(), v.y(), v.z(), r.azimuth_rate_radps};
}

// ---------------------------------------------------------------------------------------------
// Filter
// ---------------------------------------------------------------------------------------------

namespace {
Tc3dMat initial_covariance(const Tc3dConfig& c) {
  Tc3dVec sd;
  sd(S::pos_e) = c.init_pos_sigma_m;
  sd(S::pos_n) = c.init_pos_sigma_m;
  sd(S::pos_u) = c.init_up_sigma_m;
  sd(S::azimuth) = c.init_azimuth_sigma_rad;
  sd(S::gyro_bias) = std::max(c.gyro_bias_sigma_radps, c.init_gyro_bias_sigma_radps);
  sd(S::odo_scale) = c.odo_scale_sigma;
  sd(S::accel_bias_f) = std::max(c.accel_bias_f_sigma_mps2, c.init_accel_bias_sigma_mps2);
  sd(S::accel_bias_x) = std::max(c.accel_bias_x_sigma_mps2, c.init_accel_bias_sigma_mps2);
  sd(S::clock_bias) = c.init_clock_bias_sigma_m;
  sd(S::clock_drift) = c.init_clock_drift_sigma_mps;
  const Tc3dVec var = sd.cwiseProduct(sd);
  return var.asDiagonal();
}
}  // namespace

Tc3dFilter::Tc3dFilter(const Tc3dConfig& config)
    : config_(config),
      kf_(std::in_place_index<0>, Tc3dMat::Identity()),
      odo_diff_(config.odo_diff_window),
      pitch_diff_(config.pitch_window) {
  validate(config_);
  gate_ = config_.gate_probability < 1.0 ? GateConfig::chi_square(config_.gate_probability, 1) : GateConfig::disabled();
  std::get<0>(kf_).set_sink(&records_);
  isb_slot_.fill(-1);
}

void Tc3dFilter::initialize(const NavSolution& start, double speed, double clock_bias_m, double clock_drift_mps) {
  if (!std::isfinite(speed) || !std::isfinite(clock_bias_m) || !std::isfinite(clock_drift_mps) ||
      !std::isfinite(start.t_s)) {
    throw DataError("Tc3dFilter::initialize", "non-finite speed, clock or time");
  }
  start_ = start;
  // The start is the antenna's fix; its attitude is not known yet, so the vehicle is taken
  // level (the first IMU sample gives roll and pitch; the filter corrects the rest).
  if (!config_.lever_arm_b_m.isZero()) {
    start_.position =
        imu_behind_antenna(start.position, lever_arm_enu(config_.lever_arm_b_m, 0.0, 0.0, start.azimuth_rad));
  }
  speed_start_ = speed;
  clock_bias_m_ = clock_bias_m;
  clock_drift_mps_ = clock_drift_mps;
  gyro_bias_ = odo_scale_ = accel_bias_f_ = accel_bias_x_ = 0.0;
  odo_diff_.reset();
  pitch_diff_.reset();
  f_y_intervals_ = f_y_head_ = f_y_samples_ = 0;
  f_y_window_mean_ = f_y_sum_ = 0.0;
  have_odo_ = false;
  started_ = true;
  riss_ready_ = false;
  pending_dt_s_ = 0.0;
  last_imu_t_s_ = -std::numeric_limits<double>::infinity();
  rejected_epochs_ = 0;
  // Back to the 10 states: the inter-system biases return with their systems' satellites.
  kf_.emplace<0>(initial_covariance(config_), start.t_s);
  std::get<0>(kf_).set_sink(&records_);
  isb_slot_.fill(-1);
  isb_m_.fill(0.0);
  isb_count_ = 0;
}

RissInput Tc3dFilter::corrected(const RissInput& raw) const noexcept {
  RissInput u = raw;
  u.w_z_radps = raw.w_z_radps - gyro_bias_;
  u.f_x_mps2 = raw.f_x_mps2 - accel_bias_x_;
  u.f_y_mps2 = raw.f_y_mps2 - accel_bias_f_;
  u.odo_speed_mps = raw.odo_speed_mps * (1.0 - odo_scale_);
  u.odo_accel_mps2 = raw.odo_accel_mps2 * (1.0 - odo_scale_);
  return u;
}

void Tc3dFilter::on_odometer(const OdoSample& odo) {
  odo_diff_.push(odo.t_s, odo.speed_mps);
  pitch_diff_.push(odo.t_s, odo.speed_mps);
  if (f_y_samples_ > 0) {
    f_y_interval_mean_[static_cast<std::size_t>(f_y_head_)] = f_y_sum_ / f_y_samples_;
    f_y_head_ = (f_y_head_ + 1) % config_.pitch_window;
    f_y_intervals_ = std::min(f_y_intervals_ + 1, config_.pitch_window);
    double sum = 0.0;
    for (int i = 0; i < f_y_intervals_; ++i) sum += f_y_interval_mean_[static_cast<std::size_t>(i)];
    f_y_window_mean_ = sum / f_y_intervals_;
    f_y_sum_ = 0.0;
    f_y_samples_ = 0;
  }
  have_odo_ = true;
  last_odo_speed_ = odo.speed_mps;
}

void Tc3dFilter::on_imu(const ImuSample& imu) {
  if (!started_) throw DataError("Tc3dFilter::on_imu", "IMU sample before initialize()");
  if (!(imu.t_s > last_imu_t_s_)) {
    throw DataError("Tc3dFilter::on_imu", "IMU time does not increase: " + std::to_string(imu.t_s));
  }
  if (imu.t_s < start_.t_s) return;  // before the start: ignored
  RissInput raw;
  raw.t_s = imu.t_s;
  raw.w_z_radps = imu.w_ib_b.z();
  raw.f_x_mps2 = imu.f_b.x();
  f_y_sum_ += imu.f_b.y();
  ++f_y_samples_;
  // The pitch's two inputs over the same span: an odometer speed is the mean over the interval
  // before it (pulses counted), so the last pitch_window speeds cover pitch_window intervals,
  // and f_y is averaged over the same ones. Their white noise is averaged down, and an
  // acceleration that changes within the span biases neither.
  raw.f_y_mps2 = pitch_diff_.ready() && f_y_intervals_ > 0 ? f_y_window_mean_ : imu.f_b.y();
  if (odo_diff_.ready()) {
    raw.odo_speed_mps = odo_diff_.speed_mps(imu.t_s);
    raw.odo_accel_mps2 = pitch_diff_.acceleration_mps2();
  } else {
    raw.odo_speed_mps = have_odo_ ? last_odo_speed_ : speed_start_;
    raw.odo_accel_mps2 = 0.0;
  }
  const RissInput u = corrected(raw);
  if (!riss_ready_) {
    riss_ = riss3d_init(start_.position, start_.azimuth_rad, u);
    riss_ready_ = true;
  } else {
    const double dt = imu.t_s - last_imu_t_s_;
    riss_ = riss3d_step(riss_, u, dt);
    clock_bias_m_ += clock_drift_mps_ * dt;
    last_imu_dt_s_ = dt;
    pending_dt_s_ += dt;
    raw_ = raw;
    if (pending_dt_s_ >= 1.0 / config_.covariance_rate_hz - 1e-9) {
      propagate_covariance(pending_dt_s_);
      pending_dt_s_ = 0.0;
    }
  }
  raw_ = raw;
  last_imu_t_s_ = imu.t_s;
  std::visit([&](auto& kf) { kf.set_time(imu.t_s); }, kf_);
  aided_ = false;
}

Tc3dLinearization Tc3dFilter::linearization() const {
  Tc3dLinearization lin;
  lin.riss = riss_;
  const RissInput u = corrected(raw_);
  lin.speed_raw_mps = raw_.odo_speed_mps;
  lin.accel_raw_mps2 = raw_.odo_accel_mps2;
  lin.accel_mps2 = u.odo_accel_mps2;
  lin.f_x_mps2 = u.f_x_mps2;
  lin.f_y_mps2 = u.f_y_mps2;
  return lin;
}

template <int N>
void Tc3dFilter::propagate(ErrorStateKf<N>& kf, double dt_s) {
  const Tc3dLinearization lin = linearization();
  const AttitudeTrig trig = attitude_trig(lin.riss);
  const Tc3dMat f = f_matrix(lin, config_, trig);
  const Tc3dMat qc = qc_matrix(lin, config_, trig);
  if constexpr (N == S::size) {
    const Discrete<S::size> d = discretize_first_order<S::size>(f, qc, dt_s, true);
    kf.predict(d);
  } else {
    // The ISB states: no dynamics, a random walk of PSD isb_psd_m2ps each.
    using MatN = Eigen::Matrix<double, N, N>;
    MatN fn = MatN::Zero();
    fn.template topLeftCorner<S::size, S::size>() = f;
    MatN qn = MatN::Zero();
    qn.template topLeftCorner<S::size, S::size>() = qc;
    for (int i = S::size; i < N; ++i) qn(i, i) = config_.isb_psd_m2ps;
    const Discrete<N> d = discretize_first_order<N>(fn, qn, dt_s, true);
    kf.predict(d);
  }
}

void Tc3dFilter::propagate_covariance(double dt_s) {
  std::visit([&](auto& kf) { propagate(kf, dt_s); }, kf_);
}

template <int N>
void Tc3dFilter::add_isb_state(const ErrorStateKf<N>& kf, GnssSystem system) {
  if constexpr (N < Tc3dIsbStates<kTc3dMaxIsb>::size) {
    using MatN1 = Eigen::Matrix<double, N + 1, N + 1>;
    MatN1 p = MatN1::Zero();
    p.template topLeftCorner<N, N>() = kf.P();
    p(N, N) = config_.init_isb_sigma_m * config_.init_isb_sigma_m;
    const double t_s = kf.time_s();
    const int slot = isb_count_;
    // Replaces `kf` (read above, not after): the filter with one more state.
    ErrorStateKf<N + 1>& grown = kf_.template emplace<N + 1 - S::size>(p, t_s);
    grown.set_sink(&records_);
    isb_systems_[static_cast<std::size_t>(slot)] = system;
    isb_slot_[system_index(system)] = slot;
    isb_m_[static_cast<std::size_t>(slot)] = 0.0;
    ++isb_count_;
  }
}

void Tc3dFilter::add_isb_states(const GnssEpoch& epoch) {
  for (const GnssSatObservation& o : epoch.observations) {
    if (o.system == GnssSystem::gps || isb_slot(o.system) >= 0 || !usable(o)) continue;
    std::visit([&](const auto& kf) { add_isb_state(kf, o.system); }, kf_);
  }
}

std::optional<double> Tc3dFilter::isb_m(GnssSystem system) const noexcept {
  if (system == GnssSystem::gps) return 0.0;
  const int slot = isb_slot(system);
  if (slot < 0) return std::nullopt;
  return isb_m_[static_cast<std::size_t>(slot)];
}

std::optional<double> Tc3dFilter::isb_sigma_m(GnssSystem system) const noexcept {
  if (system == GnssSystem::gps) return 0.0;
  const int slot = isb_slot(system);
  if (slot < 0) return std::nullopt;
  return std::visit([&](const auto& kf) { return std::sqrt(kf.P()(S::size + slot, S::size + slot)); }, kf_);
}

double Tc3dFilter::gps_referenced_clock_m(const GnssFix& fix) const noexcept {
  // A fix's clock_bias_m is its first system's clock, c (dt + isb_S) when GPS is absent; the
  // filter's clock is on GPS time, so a GPS-less fix is brought back by the bias the filter
  // holds for a system it used.
  if (fix.systems_used == 0 || fix.satellites_per_system[system_index(GnssSystem::gps)] > 0) return fix.clock_bias_m;
  for (const GnssSystem s : kAllGnssSystems) {
    const int slot = isb_slot(s);
    if (s == GnssSystem::gps || slot < 0 || fix.satellites_per_system[system_index(s)] == 0) continue;
    return fix.clock_bias_per_system_m[system_index(s)] - isb_m_[static_cast<std::size_t>(slot)];
  }
  return fix.clock_bias_m;
}

double Tc3dFilter::clock_bias_m(GnssSystem system) const noexcept {
  const int slot = isb_slot(system);
  return slot < 0 ? clock_bias_m_ : clock_bias_m_ + isb_m_[static_cast<std::size_t>(slot)];
}

Tc3dMat Tc3dFilter::covariance() const noexcept {
  return std::visit([](const auto& kf) -> Tc3dMat { return kf.P().template topLeftCorner<S::size, S::size>(); }, kf_);
}

Eigen::MatrixXd Tc3dFilter::full_covariance() const {
  return std::visit([](const auto& kf) -> Eigen::MatrixXd { return kf.P(); }, kf_);
}

Eigen::Vector3d Tc3dFilter::r_ecef() const { return geodetic_to_ecef(riss_.position); }

Eigen::Vector3d Tc3dFilter::antenna_ecef() const {
  const Eigen::Vector3d l_enu =
      lever_arm_enu(config_.lever_arm_b_m, riss_.roll_rad, riss_.pitch_rad, riss_.azimuth_rad);
  const Eigen::Matrix3d c_n_e = rot_ecef_to_enu(riss_.position.lat_rad, riss_.position.lon_rad).transpose();
  return r_ecef() + c_n_e * l_enu;
}

Eigen::Vector3d Tc3dFilter::v_ecef() const {
  const Eigen::Matrix3d c_e_n = rot_ecef_to_enu(riss_.position.lat_rad, riss_.position.lon_rad);
  return c_e_n.transpose() * riss_.v_enu;
}

bool Tc3dFilter::usable(const GnssSatObservation& o) const noexcept {
  return std::isfinite(o.pseudorange_m) && std::isfinite(o.pseudorange_rate_mps) && o.r_sat_ecef.allFinite() &&
         o.v_sat_ecef.allFinite() && std::isfinite(o.sat_clock_m) && std::isfinite(o.sat_clock_drift_mps) &&
         std::isfinite(o.iono_model_m) && std::isfinite(o.tropo_model_m) && o.sigma_m > 0.0 && o.sigma_rate_mps > 0.0 &&
         std::isfinite(o.sigma_m) && std::isfinite(o.sigma_rate_mps) && o.elevation_rad >= config_.elevation_mask_rad;
}

Tc3dUsableCount Tc3dFilter::usable_count(const GnssEpoch& epoch) const noexcept {
  Tc3dUsableCount c;
  std::array<bool, kGnssSystemCount> seen{};
  for (const GnssSatObservation& o : epoch.observations) {
    if (!usable(o)) continue;
    ++c.satellites;
    bool& s = seen[system_index(o.system)];
    if (!s) ++c.systems;
    s = true;
  }
  return c;
}

double Tc3dFilter::predicted_pseudorange(const GnssSatObservation& obs) const {
  return nav::predicted_pseudorange(obs, antenna_ecef(), clock_bias_m(obs.system));
}

Eigen::Vector3d Tc3dFilter::pitch_noise_velocity_mps() const {
  const double n = static_cast<double>(config_.pitch_window);
  const double sigma_a =
      config_.odo_speed_white_sigma_mps * std::sqrt(12.0 / (n * (n * n - 1.0))) / config_.odo_period_s;
  const double g = riss_.earth.gravity(riss_.position.lat_rad, riss_.position.h_m);
  const Direction d = direction(riss_.azimuth_rad, riss_.pitch_rad);
  // d pitch = -n_a / (g cos p); d v_enu = v du/dp d pitch (the same path as the forward
  // specific-force noise in tc3d_qc_matrix).
  return (riss_.speed_mps * sigma_a / (g * std::cos(riss_.pitch_rad))) * d.du_dp;
}

template <int N>
void Tc3dFilter::fuse(ErrorStateKf<N>& kf, const GnssEpoch& epoch, Tc3dEpochSummary& sum) {
  using Row = Eigen::Matrix<double, 1, N>;
  // Ranges from the antenna (lever_arm.hpp; its velocity term is left out).
  const Eigen::Vector3d r = antenna_ecef();
  const Eigen::Vector3d v = v_ecef();
  const Eigen::Matrix3d c_n_e = rot_ecef_to_enu(riss_.position.lat_rad, riss_.position.lon_rad).transpose();
  const Tc3dVelJac jv = tc3d_velocity_jacobian(linearization());
  const Eigen::Vector3d dv_pitch = pitch_noise_velocity_mps();
  for (const GnssSatObservation& o : epoch.observations) {
    if (!usable(o)) continue;
    const int system = static_cast<int>(system_index(o.system));
    const int slot = isb_slot(o.system);  // -1 for GPS (and in the 10-state filter, always)
    const GnssRange range = gnss_range(o.r_sat_ecef, r);
    const GnssJacobians j = gnss_jacobians(o, range, v);
    Row h = Row::Zero();
    h.template segment<3>(S::pos_e) = (c_n_e.transpose() * j.dpr_dr).transpose();
    h(S::clock_bias) = j.dpr_dclock;
    if constexpr (N > S::size) {
      if (slot >= 0) h(S::size + slot) = 1.0;
    }
    const double sig = std::max(o.sigma_m, config_.pseudorange_sigma_floor_m);
    const double innov = o.pseudorange_m - nav::predicted_pseudorange(o, range, clock_bias_m(o.system));
    const UpdateRecord rec = kf.update_scalar(h, innov, sig * sig, gate_, "tc3d_pseudorange", o.prn, system);
    if (rec.fused) {
      ++sum.pr_fused;
    } else {
      ++sum.rejected;
    }
    if (!config_.use_rate) continue;
    Row hr = Row::Zero();
    hr.template segment<3>(S::pos_e) = (c_n_e.transpose() * j.drate_dr).transpose();
    const Eigen::Matrix<double, 1, 3> dv_enu = (c_n_e.transpose() * j.drate_dv).transpose();
    if constexpr (N == S::size) {
      hr += dv_enu * jv;
    } else {
      hr.template head<S::size>() += dv_enu * jv;
    }
    hr(S::clock_drift) += j.drate_ddrift;
    const double sr = std::hypot(std::max(o.sigma_rate_mps, config_.rate_sigma_floor_mps),
                                 config_.odo_speed_white_sigma_mps, (dv_enu * dv_pitch)(0));
    const double innov_r = o.pseudorange_rate_mps - predicted_pseudorange_rate(o, range, v, clock_drift_mps_);
    const UpdateRecord rr = kf.update_scalar(hr, innov_r, sr * sr, gate_, "tc3d_rate", o.prn, system);
    if (rr.fused) {
      ++sum.rate_fused;
    } else {
      ++sum.rejected;
    }
  }
}

Tc3dEpochSummary Tc3dFilter::on_gnss(const GnssEpoch& epoch) {
  Tc3dEpochSummary sum;
  sum.t_s = epoch.t_s;
  if (!riss_ready_) throw DataError("Tc3dFilter::on_gnss", "GNSS epoch before the first IMU sample");
  if (!(std::abs(epoch.t_s - last_imu_t_s_) <= 1.01 * last_imu_dt_s_)) {
    throw DataError("Tc3dFilter::on_gnss", "epoch time " + std::to_string(epoch.t_s) +
                                               " is not within one IMU interval of " + std::to_string(last_imu_t_s_));
  }
  const Tc3dUsableCount count = usable_count(epoch);
  sum.usable = count.satellites;
  sum.usable_systems = count.systems;
  if (sum.usable == 0) return sum;
  add_isb_states(epoch);
  if (pending_dt_s_ > 0.0) {
    propagate_covariance(pending_dt_s_);
    pending_dt_s_ = 0.0;
  }
  std::visit([&](auto& kf) { fuse(kf, epoch, sum); }, kf_);
  apply_feedback();
  aided_ = sum.pr_fused + sum.rate_fused > 0;
  // With enough satellites for a fix, an epoch with most pseudoranges rejected means the filter
  // is off by more than its covariance says (a few NLOS satellites are rejected, not most);
  // after a few such epochs it restarts from the receiver's own fix rather than reject epoch
  // after epoch from then on.
  rejected_epochs_ = (count.full() && 2 * sum.pr_fused < sum.usable) ? rejected_epochs_ + 1 : 0;
  if (config_.reset_after_rejections > 0 && rejected_epochs_ >= config_.reset_after_rejections && epoch.fix.valid) {
    reset_to(epoch.fix);
    sum.reset = true;
    aided_ = true;
  }
  return sum;
}

void Tc3dFilter::reset_to(const GnssFix& fix) {
  riss_.position = fix.position;
  const double course_speed = std::hypot(fix.v_enu.x(), fix.v_enu.y());
  const bool azimuth = fix.velocity_valid && course_speed >= config_.reset_min_speed_mps;
  if (azimuth) {
    double a = std::atan2(fix.v_enu.x(), fix.v_enu.y());
    if (a < 0.0) a += 2.0 * units::kPi;
    riss_.azimuth_rad = a;
  }
  if (!config_.lever_arm_b_m.isZero()) {
    // The fix is the antenna's: the IMU is C_b^n l_b behind it.
    const Eigen::Vector3d offset = antenna_ecef() - r_ecef();
    riss_.position = ecef_to_geodetic(geodetic_to_ecef(fix.position) - offset);
  }
  clock_bias_m_ = gps_referenced_clock_m(fix);
  if (fix.velocity_valid) clock_drift_mps_ = fix.clock_drift_mps;
  riss_ = riss3d_reevaluate(riss_);
  std::visit([&](auto& kf) { restart(kf, fix, azimuth); }, kf_);
  rejected_epochs_ = 0;
  UpdateRecord rec;
  rec.tag = "tc3d_reset";
  rec.reset = true;
  rec.t_s = riss_.t_s;
  rec.fused = true;
  records_.on_update(rec);
}

template <int N>
void Tc3dFilter::restart(ErrorStateKf<N>& kf, const GnssFix& fix, bool azimuth) {
  Eigen::Matrix<double, N, N> p = kf.P();
  const auto renew = [&](int i, double sigma) {
    p.row(i).setZero();
    p.col(i).setZero();
    p(i, i) = sigma * sigma;
  };
  renew(S::pos_e, std::max(config_.init_pos_sigma_m, fix.sigma_east_m));
  renew(S::pos_n, std::max(config_.init_pos_sigma_m, fix.sigma_north_m));
  renew(S::pos_u, std::max(config_.init_up_sigma_m, fix.sigma_up_m));
  if (azimuth) renew(S::azimuth, config_.init_azimuth_sigma_rad);
  renew(S::clock_bias, config_.init_clock_bias_sigma_m);
  if (fix.velocity_valid) renew(S::clock_drift, config_.init_clock_drift_sigma_mps);
  // The ISB estimates are kept, their uncertainty restarted: they are relative to a clock
  // the fix has just replaced.
  for (int i = S::size; i < N; ++i) renew(i, config_.init_isb_sigma_m);
  kf.reset(p, riss_.t_s);
}

template <int N>
void Tc3dFilter::feedback(ErrorStateKf<N>& kf) {
  const Eigen::Matrix<double, N, 1> x = kf.take_error();
  Geodetic& p = riss_.position;
  const double lat = p.lat_rad;
  p.lat_rad += x(S::pos_n) / (earth::r_meridian(lat) + p.h_m);
  p.lon_rad += x(S::pos_e) / ((earth::r_normal(lat) + p.h_m) * std::cos(lat));
  p.h_m += x(S::pos_u);
  riss_.azimuth_rad += x(S::azimuth);
  gyro_bias_ += x(S::gyro_bias);
  odo_scale_ += x(S::odo_scale);
  accel_bias_f_ += x(S::accel_bias_f);
  accel_bias_x_ += x(S::accel_bias_x);
  clock_bias_m_ += x(S::clock_bias);
  clock_drift_mps_ += x(S::clock_drift);
  for (int i = 0; i < N - S::size; ++i) isb_m_[static_cast<std::size_t>(i)] += x(S::size + i);
}

void Tc3dFilter::apply_feedback() {
  std::visit([&](auto& kf) { feedback(kf); }, kf_);
  Geodetic& p = riss_.position;
  // Re-derive the sensor-dependent primary fields with the new corrections.
  const RissInput u = corrected(raw_);
  const RissTilt tilt = riss3d_tilt(u, riss_.earth.gravity(p.lat_rad, p.h_m),
                                    riss_.earth.gravity_north(p.lat_rad, p.h_m), p.lat_rad, riss_.azimuth_rad);
  riss_.pitch_rad = tilt.pitch_rad;
  riss_.roll_rad = tilt.roll_rad;
  riss_.speed_mps = u.odo_speed_mps;
  riss_.w_z_radps = u.w_z_radps;
  riss_ = riss3d_reevaluate(riss_);
}

NavSolution Tc3dFilter::solution() const {
  // Between initialize() and the first IMU sample the mechanization holds nothing yet (its
  // state would read latitude 0, longitude 0, t 0): the solution is the start itself.
  if (!riss_ready_) {
    NavSolution n = start_;
    n.gnss_aided = false;
    return n;
  }
  NavSolution n = to_nav_solution(riss_);
  n.gnss_aided = aided_;
  return n;
}

}  // namespace sumonav::nav
