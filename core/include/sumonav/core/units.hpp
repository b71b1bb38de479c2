#pragma once
// Unit conversions. Everything inside the project is SI (m, s, rad, m/s^2, rad/s); these
// constants convert at the I/O boundary only, once. Multiply to convert into SI.

#include <numbers>

namespace sumonav::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
/// Standard gravity g0 [m/s^2] (CGPM 1901), the unit behind "mg" and "g" in datasheets.
inline constexpr double kStandardGravity = 9.80665;
inline constexpr double kMilliG = 1e-3 * kStandardGravity;  ///< 1 mg in m/s^2
inline constexpr double kMicroG = 1e-6 * kStandardGravity;  ///< 1 ug in m/s^2
inline constexpr double kDegPerHour = kDegToRad / 3600.0;   ///< 1 deg/h in rad/s
inline constexpr double kDegPerSecond = kDegToRad;          ///< 1 deg/s in rad/s
inline constexpr double kPpm = 1e-6;                        ///< 1 ppm as a fraction
inline constexpr double kSpeedOfLight = 299792458.0;        ///< [m/s], exact (IS-GPS-200)

constexpr double deg_to_rad(double deg) { return deg * kDegToRad; }
constexpr double rad_to_deg(double rad) { return rad * kRadToDeg; }

}  // namespace sumonav::units
