// RISS pieces shared by the 2D and 3D mechanizations: the local Earth model, the odometer
// differentiator and the error helpers.

#include <cmath>
#include <sstream>

#include "riss_detail.hpp"
#include "sumonav/core/earth.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/nav/riss.hpp"

namespace sumonav::nav {

namespace riss_detail {

void throw_bad_value(const char* where, const char* what, double value) {
  std::ostringstream os;
  os.precision(17);
  os << what << " = " << value;
  throw DataError(where, os.str());
}

}  // namespace riss_detail

bool LocalEarth::near(double lat_rad, double h_m) const noexcept {
  return r_meridian_m > 0.0 && std::abs(lat_rad - lat_ref_rad) <= kMaxLatOffsetRad &&
         std::abs(h_m - h_ref_m) <= kMaxHeightOffsetM;
}

LocalEarth local_earth_at(double lat_rad, double h_m) {
  riss_detail::require_latitude("local_earth_at", lat_rad);
  riss_detail::require_finite("local_earth_at", "h_m", h_m);
  // Central differences: the radii and gravity are smooth in latitude (curvature ~ 0.02 and
  // 0.1 relative per rad^2), so steps of 1e-3 rad and 50 m give slopes to ~1e-7 relative,
  // far below what the linear model needs over its 1e-4 rad / 100 m validity box.
  constexpr double kDLat = 1e-3;
  constexpr double kDh = 50.0;
  LocalEarth e;
  e.lat_ref_rad = lat_rad;
  e.h_ref_m = h_m;
  e.r_meridian_m = earth::r_meridian(lat_rad);
  e.r_normal_m = earth::r_normal(lat_rad);
  e.dr_meridian_dlat_m = (earth::r_meridian(lat_rad + kDLat) - earth::r_meridian(lat_rad - kDLat)) / (2.0 * kDLat);
  e.dr_normal_dlat_m = (earth::r_normal(lat_rad + kDLat) - earth::r_normal(lat_rad - kDLat)) / (2.0 * kDLat);
  const Eigen::Vector3d g0 = earth::gravity_enu(lat_rad, h_m);
  const Eigen::Vector3d g_lat_plus = earth::gravity_enu(lat_rad + kDLat, h_m);
  const Eigen::Vector3d g_lat_minus = earth::gravity_enu(lat_rad - kDLat, h_m);
  const Eigen::Vector3d g_h_plus = earth::gravity_enu(lat_rad, h_m + kDh);
  const Eigen::Vector3d g_h_minus = earth::gravity_enu(lat_rad, h_m - kDh);
  e.g_mps2 = -g0.z();
  e.dg_dlat_mps2 = -(g_lat_plus.z() - g_lat_minus.z()) / (2.0 * kDLat);
  e.dg_dh_ps2 = -(g_h_plus.z() - g_h_minus.z()) / (2.0 * kDh);
  e.g_north_mps2 = g0.y();
  e.dg_north_dlat_mps2 = (g_lat_plus.y() - g_lat_minus.y()) / (2.0 * kDLat);
  e.dg_north_dh_ps2 = (g_h_plus.y() - g_h_minus.y()) / (2.0 * kDh);
  return e;
}

OdometerDifferentiator::OdometerDifferentiator(int window) : window_(window) {
  if (window < 2 || window > kMaxWindow) {
    throw ConfigError("OdometerDifferentiator",
                      "window must be in [2, " + std::to_string(kMaxWindow) + "], got " + std::to_string(window));
  }
}

void OdometerDifferentiator::reset() noexcept {
  count_ = 0;
  head_ = 0;
  last_t_s_ = 0.0;
  mean_t_s_ = 0.0;
  mean_speed_mps_ = 0.0;
  accel_mps2_ = 0.0;
}

void OdometerDifferentiator::push(double t_s, double speed_mps) {
  constexpr const char* kWhere = "OdometerDifferentiator::push";
  riss_detail::require_finite(kWhere, "t_s", t_s);
  riss_detail::require_finite(kWhere, "speed_mps", speed_mps);
  if (count_ > 0 && !(t_s > last_t_s_)) {
    riss_detail::throw_bad_value(kWhere, "t_s (must increase; previous sample is later or equal)", t_s);
  }
  const auto slot = static_cast<std::size_t>(head_);
  t_s_[slot] = t_s;
  v_mps_[slot] = speed_mps;
  head_ = (head_ + 1) % window_;
  if (count_ < window_) ++count_;
  last_t_s_ = t_s;

  // Least-squares line v = v_bar + a (t - t_bar) through the stored samples, with times taken
  // relative to the newest one for conditioning.
  const auto n = static_cast<std::size_t>(count_);
  double sum_tau = 0.0;
  double sum_v = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum_tau += t_s_[i] - t_s;
    sum_v += v_mps_[i];
  }
  const double tau_bar = sum_tau / static_cast<double>(n);
  const double v_bar = sum_v / static_cast<double>(n);
  double s_tt = 0.0;
  double s_tv = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dtau = (t_s_[i] - t_s) - tau_bar;
    s_tt += dtau * dtau;
    s_tv += dtau * (v_mps_[i] - v_bar);
  }
  mean_t_s_ = t_s + tau_bar;
  mean_speed_mps_ = v_bar;
  accel_mps2_ = n >= 2 ? s_tv / s_tt : 0.0;
}

}  // namespace sumonav::nav
