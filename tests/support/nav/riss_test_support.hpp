#pragma once
// Analytic truth for the RISS tests: a vehicle motion given by closed-form speed, azimuth,
// pitch and roll (and their derivatives), positions from a fine RK4 integration of the
// geodetic position rates with the core radii, and exact inertial measurements built from
// rotation matrices and the navigation equation (independently of the mechanization's own
// formulas):
//   C_b^n   = Rz(-A) Rx(p) Ry(r)                      (ENU, body x right, y forward, z up)
//   w_nb_b  = Ry(r)^T Rx(p)^T (0, 0, -dA/dt) + Ry(r)^T (dp/dt, 0, 0) + (0, dr/dt, 0)
//   w_ib_b  = w_nb_b + C_n^b (w_ie_n + w_en_n)
//   f_b     = C_n^b (dv_n/dt + (2 w_ie_n + w_en_n) x v_n - g_n),  v_n = v C_b^n (0, 1, 0)
// Only core is used (earth.hpp for the radii, Earth rate, transport rate and gravity).

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "sumonav/core/earth.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/nav/riss.hpp"

namespace sumonav::nav::test {

/// Closed-form motion: each quantity with its time derivative.
struct Motion {
  std::function<double(double)> speed = [](double) { return 0.0; };
  std::function<double(double)> speed_dot = [](double) { return 0.0; };
  std::function<double(double)> azimuth = [](double) { return 0.0; };
  std::function<double(double)> azimuth_dot = [](double) { return 0.0; };
  std::function<double(double)> pitch = [](double) { return 0.0; };
  std::function<double(double)> pitch_dot = [](double) { return 0.0; };
  std::function<double(double)> roll = [](double) { return 0.0; };
  std::function<double(double)> roll_dot = [](double) { return 0.0; };
};

inline Motion constant_motion(double speed_mps, double azimuth0_rad, double azimuth_rate_radps, double pitch_rad = 0.0,
                              double roll_rad = 0.0) {
  Motion m;
  m.speed = [=](double) { return speed_mps; };
  m.azimuth = [=](double t) { return azimuth0_rad + azimuth_rate_radps * t; };
  m.azimuth_dot = [=](double) { return azimuth_rate_radps; };
  m.pitch = [=](double) { return pitch_rad; };
  m.roll = [=](double) { return roll_rad; };
  return m;
}

inline Eigen::Matrix3d c_b_n(double azimuth_rad, double pitch_rad, double roll_rad) {
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(-azimuth_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return rz * rx * ry;
}

/// Truth at one instant plus the exact sensor sample.
struct TruthPoint {
  double t_s = 0.0;
  Geodetic position;
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();
  double azimuth_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  Eigen::Vector3d w_ib_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();
  RissInput input;
};

/// Streams truth at t_k = k dt: positions by RK4 with `substeps` steps per interval. The
/// integrator carries offsets from the start point (small numbers), so that its own rounding
/// stays far below the mechanization's (which adds each step's increment to an absolute
/// longitude of ~1.3 rad: up to 0.5 ulp = 1.1e-16 rad, 0.5 nm, per step).
class TruthGenerator {
 public:
  TruthGenerator(Motion m, const Geodetic& start, double dt_s, int substeps = 4)
      : m_(std::move(m)), start_(start.lat_rad, start.lon_rad, start.h_m), dt_s_(dt_s), substeps_(substeps) {}

  TruthPoint current() const { return point(t_s(), start_ + dy_); }
  double t_s() const { return static_cast<double>(k_) * dt_s_; }

  /// Advances to the next sample time.
  void advance() {
    const double t0 = t_s();
    const double h = dt_s_ / substeps_;
    for (int i = 0; i < substeps_; ++i) {
      const double t = t0 + i * h;
      const Eigen::Vector3d k1 = rate(t, dy_);
      const Eigen::Vector3d k2 = rate(t + 0.5 * h, dy_ + 0.5 * h * k1);
      const Eigen::Vector3d k3 = rate(t + 0.5 * h, dy_ + 0.5 * h * k2);
      const Eigen::Vector3d k4 = rate(t + h, dy_ + h * k3);
      dy_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    ++k_;
  }

 private:
  Eigen::Vector3d v_enu_at(double t) const {
    const double v = m_.speed(t);
    const double a = m_.azimuth(t);
    const double p = m_.pitch(t);
    return {v * std::sin(a) * std::cos(p), v * std::cos(a) * std::cos(p), v * std::sin(p)};
  }

  // (lat, lon, h) rates from the ENU velocity with the exact core radii, at start + dy.
  Eigen::Vector3d rate(double t, const Eigen::Vector3d& dy) const {
    const Eigen::Vector3d y = start_ + dy;
    const Eigen::Vector3d v = v_enu_at(t);
    return {v.y() / (earth::r_meridian(y.x()) + y.z()), v.x() / ((earth::r_normal(y.x()) + y.z()) * std::cos(y.x())),
            v.z()};
  }

  TruthPoint point(double t, const Eigen::Vector3d& y) const {
    TruthPoint p;
    p.t_s = t;
    p.position = Geodetic{y.x(), y.y(), y.z()};
    p.azimuth_rad = m_.azimuth(t);
    p.pitch_rad = m_.pitch(t);
    p.roll_rad = m_.roll(t);
    const double v = m_.speed(t);
    const double a = p.azimuth_rad, pitch = p.pitch_rad, roll = p.roll_rad;
    const double a_dot = m_.azimuth_dot(t), p_dot = m_.pitch_dot(t), r_dot = m_.roll_dot(t);
    const Eigen::Matrix3d c = c_b_n(a, pitch, roll);
    const Eigen::Matrix3d rx = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d ry = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d w_nb_b = ry.transpose() * rx.transpose() * Eigen::Vector3d(0.0, 0.0, -a_dot) +
                                   ry.transpose() * Eigen::Vector3d(p_dot, 0.0, 0.0) + Eigen::Vector3d(0.0, r_dot, 0.0);
    p.v_enu = v * c.col(1);
    const Eigen::Vector3d w_ie = earth::w_ie_enu(y.x());
    const Eigen::Vector3d w_en = earth::w_en_enu(p.v_enu, y.x(), y.z());
    p.w_ib_b = w_nb_b + c.transpose() * (w_ie + w_en);
    // d/dt of v (sinA cosp, cosA cosp, sinp).
    const double v_dot = m_.speed_dot(t);
    const double sa = std::sin(a), ca = std::cos(a), sp = std::sin(pitch), cp = std::cos(pitch);
    const Eigen::Vector3d a_enu(v_dot * sa * cp + v * (a_dot * ca * cp - p_dot * sa * sp),
                                v_dot * ca * cp + v * (-a_dot * sa * cp - p_dot * ca * sp),
                                v_dot * sp + v * p_dot * cp);
    const Eigen::Vector3d g_enu = earth::gravity_enu(y.x(), y.z());
    p.f_b = c.transpose() * (a_enu + (2.0 * w_ie + w_en).cross(p.v_enu) - g_enu);
    p.input.t_s = t;
    p.input.w_z_radps = p.w_ib_b.z();
    p.input.f_x_mps2 = p.f_b.x();
    p.input.f_y_mps2 = p.f_b.y();
    p.input.odo_speed_mps = v;
    p.input.odo_accel_mps2 = v_dot;
    return p;
  }

  Motion m_;
  Eigen::Vector3d start_;
  Eigen::Vector3d dy_ = Eigen::Vector3d::Zero();
  double dt_s_;
  int substeps_;
  long k_ = 0;
};

/// Position difference a - b in local metres (east, north, up).
inline Eigen::Vector3d enu_difference_m(const Geodetic& a, const Geodetic& b) {
  const double lat = b.lat_rad;
  return {(a.lon_rad - b.lon_rad) * (earth::r_normal(lat) + b.h_m) * std::cos(lat),
          (a.lat_rad - b.lat_rad) * (earth::r_meridian(lat) + b.h_m), a.h_m - b.h_m};
}

/// Smallest signed difference of two angles [rad].
inline double angle_difference(double a, double b) { return std::remainder(a - b, 2.0 * 3.14159265358979323846); }

struct RunErrors {
  double final_horizontal_m = 0.0;
  double max_horizontal_m = 0.0;
  double final_up_m = 0.0;
  double max_up_m = 0.0;
  double max_azimuth_rad = 0.0;
  double max_pitch_rad = 0.0;
  double max_roll_rad = 0.0;
  double max_velocity_mps = 0.0;
};

/// Runs the 2D (is_3d false) or 3D mechanization against the truth for `steps` samples.
inline RunErrors run_against_truth(const Motion& m, const Geodetic& start, double dt_s, long steps, bool is_3d) {
  TruthGenerator truth(m, start, dt_s);
  TruthPoint tp = truth.current();
  Riss2dState s2 = riss2d_init(start, tp.azimuth_rad, tp.input);
  Riss3dState s3 = riss3d_init(start, tp.azimuth_rad, tp.input);
  RunErrors e;
  for (long k = 1; k <= steps; ++k) {
    truth.advance();
    tp = truth.current();
    Geodetic pos;
    double az = 0.0;
    if (is_3d) {
      s3 = riss3d_step(s3, tp.input, dt_s);
      pos = s3.position;
      az = s3.azimuth_rad;
      e.max_pitch_rad = std::max(e.max_pitch_rad, std::abs(s3.pitch_rad - tp.pitch_rad));
      e.max_roll_rad = std::max(e.max_roll_rad, std::abs(s3.roll_rad - tp.roll_rad));
      e.max_velocity_mps = std::max(e.max_velocity_mps, (s3.v_enu - tp.v_enu).norm());
    } else {
      s2 = riss2d_step(s2, tp.input, dt_s);
      pos = s2.position;
      az = s2.azimuth_rad;
      e.max_velocity_mps = std::max(e.max_velocity_mps, (velocity_enu(s2) - tp.v_enu).norm());
    }
    const Eigen::Vector3d d = enu_difference_m(pos, tp.position);
    const double horizontal = std::hypot(d.x(), d.y());
    e.final_horizontal_m = horizontal;
    e.max_horizontal_m = std::max(e.max_horizontal_m, horizontal);
    e.final_up_m = std::abs(d.z());
    e.max_up_m = std::max(e.max_up_m, std::abs(d.z()));
    e.max_azimuth_rad = std::max(e.max_azimuth_rad, std::abs(angle_difference(az, tp.azimuth_rad)));
  }
  return e;
}

}  // namespace sumonav::nav::test
