// Pseudorange and pseudorange-rate model of the tightly coupled filter (docs/tc3d.md).
#include <cmath>

#include "sumonav/core/units.hpp"
#include "sumonav/nav/tc3d_filter.hpp"

namespace sumonav::nav {
namespace {

// R3(a) v: the ECEF frame of transmit time rotated into the frame of receive time.
Eigen::Vector3d rotate_z(const Eigen::Vector3d& v, double a) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}

// d/da of R3(a) v.
Eigen::Vector3d rotate_z_derivative(const Eigen::Vector3d& v, double a) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  return {-s * v.x() + c * v.y(), -c * v.x() - s * v.y(), 0.0};
}

}  // namespace

GnssRange gnss_range(const Eigen::Vector3d& r_sat_ecef, const Eigen::Vector3d& r_rx_ecef) {
  GnssRange g;
  double tau = (r_sat_ecef - r_rx_ecef).norm() / units::kSpeedOfLight;
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  // Contraction factor w_e |r_sat| / c ~ 6e-6: four passes leave < 1e-15 relative.
  for (int pass = 0; pass < 4; ++pass) {
    g.r_sat_rot = rotate_z(r_sat_ecef, kGpsOmegaEDot * tau);
    d = g.r_sat_rot - r_rx_ecef;
    tau = d.norm() / units::kSpeedOfLight;
  }
  g.range_m = d.norm();
  g.tau_s = tau;
  g.los_ecef = d / g.range_m;
  // rho = |R(w rho / c) r_s - r|  =>  d rho (1 - e . R'(a) r_s w / c) = -e . dr.
  const double k =
      g.los_ecef.dot(rotate_z_derivative(r_sat_ecef, kGpsOmegaEDot * tau)) * kGpsOmegaEDot / units::kSpeedOfLight;
  g.drange_dr = -g.los_ecef / (1.0 - k);
  return g;
}

double predicted_pseudorange(const GnssSatObservation& obs, const GnssRange& g, double clock_bias_m) {
  return g.range_m + clock_bias_m - obs.sat_clock_m + obs.iono_model_m + obs.tropo_model_m;
}

double predicted_pseudorange_rate(const GnssSatObservation& obs, const GnssRange& g, const Eigen::Vector3d& v_rx_ecef,
                                  double clock_drift_mps) {
  const Eigen::Vector3d v_sat_rot = rotate_z(obs.v_sat_ecef, kGpsOmegaEDot * g.tau_s);
  return g.los_ecef.dot(v_sat_rot - v_rx_ecef) + clock_drift_mps - obs.sat_clock_drift_mps;
}

GnssJacobians gnss_jacobians(const GnssSatObservation& obs, const GnssRange& g, const Eigen::Vector3d& v_rx_ecef) {
  GnssJacobians j;
  j.dpr_dr = g.drange_dr;
  const Eigen::Vector3d v_rel = rotate_z(obs.v_sat_ecef, kGpsOmegaEDot * g.tau_s) - v_rx_ecef;
  // e = (R r_s - r) / rho: d e / d r = -(I - e e^T) / rho (the light-time dependence of R is
  // a relative 6e-6 of this already small term and is left out; the test bounds it).
  const Eigen::Vector3d& e = g.los_ecef;
  j.drate_dr = -(v_rel - e * e.dot(v_rel)) / g.range_m;
  j.drate_dv = -e;
  return j;
}

double predicted_pseudorange(const GnssSatObservation& obs, const Eigen::Vector3d& r_rx_ecef, double clock_bias_m) {
  return predicted_pseudorange(obs, gnss_range(obs.r_sat_ecef, r_rx_ecef), clock_bias_m);
}

double predicted_pseudorange_rate(const GnssSatObservation& obs, const Eigen::Vector3d& r_rx_ecef,
                                  const Eigen::Vector3d& v_rx_ecef, double clock_drift_mps) {
  return predicted_pseudorange_rate(obs, gnss_range(obs.r_sat_ecef, r_rx_ecef), v_rx_ecef, clock_drift_mps);
}

GnssJacobians gnss_jacobians(const GnssSatObservation& obs, const Eigen::Vector3d& r_rx_ecef,
                             const Eigen::Vector3d& v_rx_ecef) {
  return gnss_jacobians(obs, gnss_range(obs.r_sat_ecef, r_rx_ecef), v_rx_ecef);
}

}  // namespace sumonav::nav
