#include "truth_kinematics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sumonav/core/earth.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::sim::detail {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

double wrap_two_pi(double a) {
  const double two_pi = 2.0 * units::kPi;
  a = std::fmod(a, two_pi);
  return a < 0.0 ? a + two_pi : a;
}

}  // namespace

double path_point_weight(double before_m, double after_m, double knot_m) { return 0.5 * (before_m + after_m) / knot_m; }

double path_penalty_scale(double v_mps, const TruthConfig& config) {
  return std::max(1.0, (v_mps / config.smoothing_speed_mps) * (v_mps / config.smoothing_speed_mps));
}

double speed_coefficient(double distance_m, double h_s) { return distance_m > 0.0 ? distance_m / h_s : 0.0; }

EarthKnot make_earth_knot(const LocalEnuFrame& frame, const Matrix3d& c_0_e, const Vector3d& r, const Vector3d& r1,
                          double sigma_dot) {
  const Geodetic p = frame.to_geodetic(r);
  const Vector3d v_n = rot_ecef_to_enu(p.lat_rad, p.lon_rad) * c_0_e * (r1 * sigma_dot);
  EarthKnot e;
  e.lat = p.lat_rad;
  e.lon = p.lon_rad;
  e.h = p.h_m;
  e.rm = earth::r_meridian(p.lat_rad);
  e.rn = earth::r_normal(p.lat_rad);
  e.sin_lat = std::sin(p.lat_rad);
  e.cos_lat = std::cos(p.lat_rad);
  e.sin_lon = std::sin(p.lon_rad);
  e.cos_lon = std::cos(p.lon_rad);
  e.dlat = v_n.y() / (e.rm + p.h_m);
  e.dlon = v_n.x() / ((e.rn + p.h_m) * e.cos_lat);
  e.dh = v_n.z();
  e.g = earth::gravity_enu(p.lat_rad, p.h_m);
  return e;
}

EarthAt interpolate_earth(const EarthKnot& a, const EarthKnot& b, double tau) {
  const double tau2 = tau * tau;
  const double tau3 = tau2 * tau;
  const double h00 = 2.0 * tau3 - 3.0 * tau2 + 1.0;
  const double h10 = (tau3 - 2.0 * tau2 + tau) * kEarthKnotS;
  const double h01 = -2.0 * tau3 + 3.0 * tau2;
  const double h11 = (tau3 - tau2) * kEarthKnotS;
  EarthAt e;
  e.p.lat_rad = h00 * a.lat + h10 * a.dlat + h01 * b.lat + h11 * b.dlat;
  // Longitude difference across the antimeridian taken the short way.
  double dlon = b.lon - a.lon;
  if (dlon > units::kPi) dlon -= 2.0 * units::kPi;
  if (dlon < -units::kPi) dlon += 2.0 * units::kPi;
  e.p.lon_rad = a.lon + h10 * a.dlon + h01 * dlon + h11 * b.dlon;
  e.p.h_m = h00 * a.h + h10 * a.dh + h01 * b.h + h11 * b.dh;
  // sin/cos by angle addition from the knot: the offsets are below 1e-5 rad, so the series
  // are exact to rounding.
  const auto rotate = [](double s0, double c0, double d, double& s, double& c) {
    const double d2 = d * d;
    const double sd = d * (1.0 - d2 / 6.0);
    const double cd = 1.0 - d2 / 2.0 + d2 * d2 / 24.0;
    s = s0 * cd + c0 * sd;
    c = c0 * cd - s0 * sd;
  };
  rotate(a.sin_lat, a.cos_lat, e.p.lat_rad - a.lat, e.sin_lat, e.cos_lat);
  rotate(a.sin_lon, a.cos_lon, e.p.lon_rad - a.lon, e.sin_lon, e.cos_lon);
  if (e.p.lon_rad > units::kPi) e.p.lon_rad -= 2.0 * units::kPi;
  if (e.p.lon_rad <= -units::kPi) e.p.lon_rad += 2.0 * units::kPi;
  e.rm = a.rm + tau * (b.rm - a.rm);
  e.rn = a.rn + tau * (b.rn - a.rn);
  e.g = a.g + tau * (b.g - a.g);
  return e;
}

TruthSample kinematic_sample(double t_s, const CurvePoint& c, const EarthAt& e, const Matrix3d& c_0_e) {
  const Vector3d& r1 = c.r1;
  const Vector3d& r2 = c.r2;
  const double sigma_dot = c.sigma_dot;
  const Vector3d r_dot = r1 * sigma_dot;
  const Vector3d r_ddot = r2 * (sigma_dot * sigma_dot) + r1 * c.sigma_ddot;

  TruthSample out;
  out.t_s = t_s;
  out.position = e.p;
  const double h = e.p.h_m;
  Matrix3d c_e_n;
  c_e_n << -e.sin_lon, e.cos_lon, 0.0, -e.sin_lat * e.cos_lon, -e.sin_lat * e.sin_lon, e.cos_lat, e.cos_lat * e.cos_lon,
      e.cos_lat * e.sin_lon, e.sin_lat;
  const Matrix3d c_0_n = c_e_n * c_0_e;
  out.v_enu = c_0_n * r_dot;
  const Vector3d w_ie(0.0, earth::kOmegaIe * e.cos_lat, earth::kOmegaIe * e.sin_lat);
  const double rn_h = e.rn + h;
  const Vector3d w_en(-out.v_enu.y() / (e.rm + h), out.v_enu.x() / rn_h,
                      out.v_enu.x() * (e.sin_lat / e.cos_lat) / rn_h);
  const Vector3d& g = e.g;

  // Attitude from the path tangent; its rate from the tangent's rate in the rotating frame.
  const Vector3d u = c_0_n * r1;
  const Vector3d du = -w_en.cross(u) + c_0_n * r2 * sigma_dot;
  const double norm_u = u.norm();
  const Vector3d f = u / norm_u;
  const Vector3d df = (du - f * f.dot(du)) / norm_u;
  const double horiz2 = f.x() * f.x() + f.y() * f.y();
  const double azimuth = std::atan2(f.x(), f.y());
  const double azimuth_rate = (f.y() * df.x() - f.x() * df.y()) / horiz2;
  const double pitch = std::asin(std::clamp(f.z(), -1.0, 1.0));
  const double pitch_rate = df.z() / std::sqrt(horiz2);
  // Body axes in ENU: x right (horizontal, roll 0), y forward (the tangent), z = x cross y.
  const double horiz = std::sqrt(horiz2);
  Matrix3d c_b_n;
  c_b_n.col(0) = Vector3d(f.y() / horiz, -f.x() / horiz, 0.0);
  c_b_n.col(1) = f;
  c_b_n.col(2) = c_b_n.col(0).cross(f);
  const Vector3d w_nb_n = -azimuth_rate * Vector3d::UnitZ() + pitch_rate * c_b_n.col(0);
  out.w_ib_b = c_b_n.transpose() * (w_nb_n + w_ie + w_en);
  const Vector3d f_n = c_0_n * r_ddot + 2.0 * w_ie.cross(out.v_enu) - g;
  out.f_b = c_b_n.transpose() * f_n;
  out.roll_rad = 0.0;
  out.pitch_rad = pitch;
  out.azimuth_rad = wrap_two_pi(azimuth);
  out.forward_speed_mps = r_dot.norm();
  return out;
}

}  // namespace sumonav::sim::detail
