#pragma once
// WGS84 Earth model for navigation equations: rotation rate, radii of curvature and normal
// gravity, all through GeographicLib. Angles in rad, lengths in m, rates in rad/s.
//
// Naming: the seed paper swaps R_M and R_N relative to most texts; here the names say what
// the radius is. r_meridian drives the latitude rate, r_normal the longitude rate and the
// transport-rate term v_e tan(lat) / (r_normal + h).

#include <Eigen/Core>

namespace sumonav::earth {

/// WGS84 angular velocity of the Earth about its axis [rad/s] (NIMA TR8350.2; IS-GPS-200).
inline constexpr double kOmegaIe = 7.2921151467e-5;

/// Meridian radius of curvature M(lat) [m] (north-south curvature).
double r_meridian(double lat_rad);

/// Normal (prime-vertical) radius of curvature N(lat) [m] (east-west curvature).
double r_normal(double lat_rad);

/// Normal gravity (gravitation plus centrifugal) in the local ENU frame at geodetic latitude
/// lat_rad and ellipsoidal height h_m [m/s^2]; the up component is negative (about -9.8).
Eigen::Vector3d gravity_enu(double lat_rad, double h_m);

/// Earth rate expressed in ENU at latitude lat_rad: (0, w cos lat, w sin lat) [rad/s].
Eigen::Vector3d w_ie_enu(double lat_rad);

/// Transport rate of the ENU frame over the ellipsoid for ENU velocity v_enu [m/s] at
/// (lat_rad, h_m): (-v_n/(M+h), v_e/(N+h), v_e tan(lat)/(N+h)) [rad/s].
Eigen::Vector3d w_en_enu(const Eigen::Vector3d& v_enu, double lat_rad, double h_m);

}  // namespace sumonav::earth
