#pragma once
// A reference strapdown mechanization (test-only) for the truth self-consistency checks:
// attitude by rotation vectors with the coning term, velocity and position by the trapezoid
// rule in a predictor-corrector loop, all in the local-level ENU frame over WGS84, with the
// same Earth model as the truth. Second order in the sample interval.

#include <Eigen/Geometry>

#include "sumonav/core/earth.hpp"
#include "sumonav/core/types.hpp"

namespace sumonav::sim::test {

struct StrapdownState {
  Eigen::Matrix3d c_b_n = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();
  Geodetic position;
};

inline Eigen::Matrix3d rotation(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

inline Eigen::Matrix3d c_b_n_of(const TruthSample& s) {
  const double sa = std::sin(s.azimuth_rad), ca = std::cos(s.azimuth_rad);
  const double sp = std::sin(s.pitch_rad), cp = std::cos(s.pitch_rad);
  Eigen::Matrix3d c;
  c.col(0) = Eigen::Vector3d(ca, -sa, 0.0);
  c.col(1) = Eigen::Vector3d(sa * cp, ca * cp, sp);
  c.col(2) = Eigen::Vector3d(-sa * sp, -ca * sp, cp);
  return c;
}

inline StrapdownState initial_state(const TruthSample& s) { return {c_b_n_of(s), s.v_enu, s.position}; }

inline Eigen::Vector3d position_rates(const Eigen::Vector3d& v, const Geodetic& p) {
  const double rm = earth::r_meridian(p.lat_rad) + p.h_m;
  const double rn = earth::r_normal(p.lat_rad) + p.h_m;
  return {v.y() / rm, v.x() / (rn * std::cos(p.lat_rad)), v.z()};
}

/// Advances `x` from sample a to sample b.
inline StrapdownState strapdown_step(const StrapdownState& x, const TruthSample& a, const TruthSample& b) {
  const double dt = b.t_s - a.t_s;
  const Eigen::Vector3d phi = 0.5 * (a.w_ib_b + b.w_ib_b) * dt + a.w_ib_b.cross(b.w_ib_b) * (dt * dt / 12.0);
  const auto w_in = [](const StrapdownState& s) {
    return Eigen::Vector3d(earth::w_ie_enu(s.position.lat_rad) +
                           earth::w_en_enu(s.v_enu, s.position.lat_rad, s.position.h_m));
  };
  const auto accel = [](const StrapdownState& s, const Eigen::Vector3d& f_b) {
    const Eigen::Vector3d w_ie = earth::w_ie_enu(s.position.lat_rad);
    const Eigen::Vector3d w_en = earth::w_en_enu(s.v_enu, s.position.lat_rad, s.position.h_m);
    return Eigen::Vector3d(s.c_b_n * f_b - (2.0 * w_ie + w_en).cross(s.v_enu) +
                           earth::gravity_enu(s.position.lat_rad, s.position.h_m));
  };
  const Eigen::Vector3d w_in_a = w_in(x);
  const Eigen::Vector3d acc_a = accel(x, a.f_b);
  const Eigen::Vector3d rate_a = position_rates(x.v_enu, x.position);
  StrapdownState next = x;
  for (int iter = 0; iter < 3; ++iter) {
    const Eigen::Vector3d zeta = 0.5 * (w_in_a + w_in(next)) * dt;
    StrapdownState trial;
    trial.c_b_n = rotation(-zeta) * x.c_b_n * rotation(phi);
    trial.position = next.position;
    trial.v_enu = next.v_enu;
    const Eigen::Vector3d acc_b = accel(trial, b.f_b);
    trial.v_enu = x.v_enu + 0.5 * (acc_a + acc_b) * dt;
    const Eigen::Vector3d rate_b = position_rates(trial.v_enu, next.position);
    const Eigen::Vector3d d = 0.5 * (rate_a + rate_b) * dt;
    trial.position = {x.position.lat_rad + d.x(), x.position.lon_rad + d.y(), x.position.h_m + d.z()};
    next = trial;
  }
  return next;
}

/// Integrates samples[0..] from the first sample's state; returns the final state.
inline StrapdownState integrate(const std::vector<TruthSample>& samples) {
  StrapdownState x = initial_state(samples.front());
  for (std::size_t k = 1; k < samples.size(); ++k) x = strapdown_step(x, samples[k - 1], samples[k]);
  return x;
}

}  // namespace sumonav::sim::test
