#include "sumonav/core/earth.hpp"

#include <GeographicLib/Ellipsoid.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>

#include "sumonav/core/units.hpp"

namespace sumonav::earth {

double r_meridian(double lat_rad) {
  return GeographicLib::Ellipsoid::WGS84().MeridionalCurvatureRadius(units::rad_to_deg(lat_rad));
}

double r_normal(double lat_rad) {
  return GeographicLib::Ellipsoid::WGS84().TransverseCurvatureRadius(units::rad_to_deg(lat_rad));
}

Eigen::Vector3d gravity_enu(double lat_rad, double h_m) {
  double g_n = 0.0;
  double g_u = 0.0;
  // Normal gravity has no east component: the ellipsoid's field is axially symmetric.
  GeographicLib::NormalGravity::WGS84().Gravity(units::rad_to_deg(lat_rad), h_m, g_n, g_u);
  return {0.0, g_n, g_u};
}

Eigen::Vector3d w_ie_enu(double lat_rad) { return {0.0, kOmegaIe * std::cos(lat_rad), kOmegaIe * std::sin(lat_rad)}; }

Eigen::Vector3d w_en_enu(const Eigen::Vector3d& v_enu, double lat_rad, double h_m) {
  const double rn_h = r_normal(lat_rad) + h_m;
  const double rm_h = r_meridian(lat_rad) + h_m;
  return {-v_enu.y() / rm_h, v_enu.x() / rn_h, v_enu.x() * std::tan(lat_rad) / rn_h};
}

}  // namespace sumonav::earth
