#pragma once
// GPS broadcast ephemeris and the IS-GPS-200 user algorithms (Table 20-IV: satellite position;
// 20.3.3.3.3.1: satellite clock correction with the relativistic term). Times are GPS time;
// positions ECEF [m] in the Earth-fixed frame at the time of the evaluation.

#include <Eigen/Core>
#include <vector>

#include "sumonav/core/gps_time.hpp"

namespace sumonav::sensors {

/// One broadcast ephemeris (RINEX navigation record), SI units: s, m, rad, rad/s.
struct GpsEphemeris {
  int prn = 0;
  GpsTime toc;             ///< clock reference time
  double af0_s = 0.0;      ///< clock bias [s]
  double af1 = 0.0;        ///< clock drift [s/s]
  double af2_per_s = 0.0;  ///< clock drift rate [1/s]
  double iode = 0.0;
  double crs_m = 0.0, crc_m = 0.0;
  double cus_rad = 0.0, cuc_rad = 0.0, cis_rad = 0.0, cic_rad = 0.0;
  double delta_n_radps = 0.0;
  double m0_rad = 0.0;
  double e = 0.0;
  double sqrt_a = 0.0;  ///< [sqrt(m)]
  GpsTime toe;          ///< ephemeris reference time
  double omega0_rad = 0.0;
  double i0_rad = 0.0;
  double omega_rad = 0.0;
  double omega_dot_radps = 0.0;
  double idot_radps = 0.0;
  double tgd_s = 0.0;  ///< group delay differential L1-L2 [s]
  double health = 0.0;
};

/// IS-GPS-200 constants.
inline constexpr double kGpsMu = 3.986005e14;                ///< [m^3/s^2]
inline constexpr double kGpsOmegaEDot = 7.2921151467e-5;     ///< [rad/s]
inline constexpr double kGpsRelativityF = -4.442807633e-10;  ///< [s/sqrt(m)]

/// Satellite position [m] at GPS time t, in the ECEF frame of time t (Table 20-IV).
Eigen::Vector3d gps_satellite_position(const GpsEphemeris& eph, const GpsTime& t);

/// Satellite velocity [m/s] at GPS time t in the ECEF frame: the time derivative of
/// gps_satellite_position (central difference over +-1 ms, truncation below 1e-7 m/s).
Eigen::Vector3d gps_satellite_velocity(const GpsEphemeris& eph, const GpsTime& t);

/// Satellite clock drift d(dt_sv)/dt [s/s] at GPS time t, including the relativistic term's
/// rate.
double gps_clock_drift(const GpsEphemeris& eph, const GpsTime& t);

/// Satellite clock correction dt_sv [s] at GPS time t, including the relativistic term,
/// for an L1 C/A user (TGD applied: dt_sv(L1) = dt_sv - TGD).
double gps_clock_correction_l1(const GpsEphemeris& eph, const GpsTime& t);

/// The ephemeris of `prn` whose toe is nearest to t (within 4 h), or nullptr.
const GpsEphemeris* nearest_ephemeris(const std::vector<GpsEphemeris>& all, int prn, const GpsTime& t);

}  // namespace sumonav::sensors
