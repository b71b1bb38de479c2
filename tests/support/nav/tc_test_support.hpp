#pragma once
// Test support for the TC 3D filter: an analytic drive (rounded rectangle with a gentle hill,
// truth and exact IMU/odometer samples from riss_test_support.hpp), a circular-orbit GPS-like
// constellation (6 planes x 4, a = 26559.7 km, i = 55 deg; positions by Kepler at the
// transmit time, rotated into the ECEF frame of that time) and exact pseudoranges and rates
// from the model the receiver synthesis uses, written here independently of the filter:
//   p    = |R3(w_e tau) r_sat(t - tau) - r| + clock_bias - sat_clock + iono + tropo + error
//   rate = e . (R3(w_e tau) v_sat - v_rx) + clock_drift - sat_clock_drift + error.
// Only core and nav headers.

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "riss_test_support.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::nav::test {

inline constexpr double kOmegaE = 7.2921151467e-5;
inline constexpr double kPiTc = 3.14159265358979323846;

/// Rounded rectangle: straight legs of `leg_s` seconds, 90-degree right turns of `turn_s`
/// seconds (smooth azimuth rate: raised-cosine profile), speed 15 m/s + 3 m/s sin, pitch a
/// gentle hill 0.03 rad sin(2 pi t / 240 s).
inline Motion rounded_rectangle(double leg_s = 40.0, double turn_s = 10.0) {
  const double period = leg_s + turn_s;
  const double w_peak = (kPiTc / 2.0) / turn_s * 2.0;  // raised cosine integrates to pi/2
  auto phase = [=](double t, double& tau) {
    const double k = std::floor(t / period);
    tau = t - k * period;
    return k;
  };
  Motion m;
  m.speed = [](double t) { return 15.0 + 3.0 * std::sin(2.0 * kPiTc * t / 180.0); };
  m.speed_dot = [](double t) { return 3.0 * 2.0 * kPiTc / 180.0 * std::cos(2.0 * kPiTc * t / 180.0); };
  m.azimuth_dot = [=](double t) {
    double tau = 0.0;
    phase(t, tau);
    if (tau < leg_s) return 0.0;
    const double s = (tau - leg_s) / turn_s;
    return w_peak * 0.5 * (1.0 - std::cos(2.0 * kPiTc * s));
  };
  m.azimuth = [=](double t) {
    double tau = 0.0;
    const double k = phase(t, tau);
    double a = 0.3 + k * kPiTc / 2.0;
    if (tau >= leg_s) {
      const double s = (tau - leg_s) / turn_s;
      a += w_peak * 0.5 * turn_s * (s - std::sin(2.0 * kPiTc * s) / (2.0 * kPiTc));
    }
    return std::remainder(a, 2.0 * kPiTc) < 0.0 ? std::remainder(a, 2.0 * kPiTc) + 2.0 * kPiTc
                                                : std::remainder(a, 2.0 * kPiTc);
  };
  m.pitch = [](double t) { return 0.03 * std::sin(2.0 * kPiTc * t / 240.0); };
  m.pitch_dot = [](double t) { return 0.03 * 2.0 * kPiTc / 240.0 * std::cos(2.0 * kPiTc * t / 240.0); };
  return m;
}

inline Geodetic kingston() { return Geodetic{44.2312 * units::kDegToRad, -76.4860 * units::kDegToRad, 75.0}; }

/// 24 satellites in circular orbits.
class Constellation {
 public:
  static constexpr int kCount = 24;
  static constexpr double kA = 26559.7e3;
  static constexpr double kMu = 3.986005e14;

  /// ECEF position and velocity of satellite i at time t (ECEF frame of time t).
  void state(int i, double t, Eigen::Vector3d& r, Eigen::Vector3d& v) const {
    const int plane = i / 4, slot = i % 4;
    const double raan = plane * kPiTc / 3.0;
    const double u0 = slot * kPiTc / 2.0 + plane * 0.5;
    const double n = std::sqrt(kMu / (kA * kA * kA));
    const double u = u0 + n * (t + t0_);
    const double inc = 55.0 * units::kDegToRad;
    const Eigen::Vector3d r_orb(kA * std::cos(u), kA * std::sin(u), 0.0);
    const Eigen::Vector3d v_orb(-kA * n * std::sin(u), kA * n * std::cos(u), 0.0);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                Eigen::AngleAxisd(inc, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d e = Eigen::AngleAxisd(-kOmegaE * (t + t0_), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d ri = rot * r_orb;
    r = e * ri;
    v = e * (rot * v_orb) - Eigen::Vector3d(0.0, 0.0, kOmegaE).cross(r);
  }
  double t0_ = 1000.0;  ///< epoch offset of the orbits [s]
};

/// Receiver truth at an epoch.
struct ReceiverTruth {
  Geodetic position;
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();
  double clock_bias_m = 0.0;
  double clock_drift_mps = 0.0;
};

inline Eigen::Vector3d rot_z(const Eigen::Vector3d& v, double a) {
  return Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitZ()).toRotationMatrix() * v;
}

/// Exact observations of every satellite above `mask_rad` (errors added by the caller).
inline GnssEpoch exact_epoch(const Constellation& c, double t, const ReceiverTruth& rx,
                             double mask_rad = 5.0 * units::kDegToRad) {
  GnssEpoch ep;
  ep.t_s = t;
  const Eigen::Vector3d r = geodetic_to_ecef(rx.position);
  const Eigen::Matrix3d c_e_n = rot_ecef_to_enu(rx.position.lat_rad, rx.position.lon_rad);
  const Eigen::Vector3d v_rx = c_e_n.transpose() * rx.v_enu;
  for (int i = 0; i < Constellation::kCount; ++i) {
    Eigen::Vector3d rs, vs;
    c.state(i, t, rs, vs);
    double tau = (rs - r).norm() / units::kSpeedOfLight;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (int pass = 0; pass < 6; ++pass) {
      c.state(i, t - tau, rs, vs);
      d = rot_z(rs, kOmegaE * tau) - r;
      tau = d.norm() / units::kSpeedOfLight;
    }
    const Eigen::Vector3d enu = c_e_n * d;
    const double el = std::asin(enu.z() / enu.norm());
    if (el < mask_rad) continue;
    GnssSatObservation o;
    o.prn = i + 1;
    o.elevation_rad = el;
    o.azimuth_rad = std::atan2(enu.x(), enu.y());
    o.r_sat_ecef = rs;
    o.v_sat_ecef = vs;
    o.sat_clock_m = 10.0 * std::sin(0.3 * i);
    o.sat_clock_drift_mps = 1e-3 * std::cos(0.7 * i);
    o.iono_model_m = 2.0 + 3.0 * (1.0 - std::sin(el));
    o.tropo_model_m = 2.4 / std::sin(el + 0.05);
    const Eigen::Vector3d e = d.normalized();
    o.pseudorange_m = d.norm() + rx.clock_bias_m - o.sat_clock_m + o.iono_model_m + o.tropo_model_m;
    o.pseudorange_rate_mps = e.dot(rot_z(vs, kOmegaE * tau) - v_rx) + rx.clock_drift_mps - o.sat_clock_drift_mps;
    o.sigma_m = 1.0;
    o.sigma_rate_mps = 0.05;
    ep.observations.push_back(o);
  }
  return ep;
}

/// Keeps the `n` highest-elevation satellites of the epoch.
inline void keep_highest(GnssEpoch& ep, int n) {
  std::sort(ep.observations.begin(), ep.observations.end(),
            [](const GnssSatObservation& a, const GnssSatObservation& b) { return a.elevation_rad > b.elevation_rad; });
  if (static_cast<int>(ep.observations.size()) > n) {
    ep.observations.resize(static_cast<std::size_t>(n));
  }
}

}  // namespace sumonav::nav::test
