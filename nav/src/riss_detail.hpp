#pragma once
// Internal kernels shared by riss2d.cpp and riss3d.cpp: the rate equations written on
// precomputed sines and cosines, so that a step evaluates each trigonometric function once.

#include <cmath>

#include "sumonav/core/earth.hpp"
#include "sumonav/nav/riss.hpp"

namespace sumonav::nav::riss_detail {

/// Throws DataError("<where>: <what> = <value>"). Out of line: keeps the hot paths small.
[[noreturn]] void throw_bad_value(const char* where, const char* what, double value);

inline void require_finite(const char* where, const char* what, double value) {
  if (!std::isfinite(value)) throw_bad_value(where, what, value);
}

inline void require_dt(const char* where, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw_bad_value(where, "dt_s (must be finite and > 0)", dt_s);
}

/// A heading change of half a turn or more within one step cannot be told from its opposite
/// (the sampled rate aliases): no vehicle turns so fast (pi rad in a 0.01 s step is 314 rad/s),
/// so such a rate is bad input, refused whatever the speed.
inline void require_resolvable_turn(const char* where, double w_z_radps, double dt_s) {
  if (!(std::abs(w_z_radps * dt_s) < 3.14159265358979323846)) {
    throw_bad_value(where, "w_z_radps (|w_z dt| must be below pi rad, half a turn per step)", w_z_radps);
  }
}

/// Latitude beyond which RISS (1 / cos lat in the longitude rate) is refused.
inline constexpr double kMaxAbsLatRad = 89.9 * 3.14159265358979323846 / 180.0;

inline void require_latitude(const char* where, double lat_rad) {
  if (!(std::abs(lat_rad) < kMaxAbsLatRad)) {
    throw_bad_value(where, "latitude [rad] (|lat| must be below 89.9 deg)", lat_rad);
  }
}

/// e if (lat_rad, h_m) is within its limits, else a fresh LocalEarth there.
inline LocalEarth earth_near(const LocalEarth& e, double lat_rad, double h_m) {
  return e.near(lat_rad, h_m) ? e : local_earth_at(lat_rad, h_m);
}

struct SinCos {
  double s = 0.0;
  double c = 1.0;
};

inline SinCos sincos(double x) { return {std::sin(x), std::cos(x)}; }

/// sin/cos of lat0 + d from those of lat0: second-order Taylor (error |d|^3 / 6, below
/// 2e-13 for |d| <= 1e-4 rad, i.e. 640 m of latitude in one step), otherwise exact.
inline SinCos sincos_near(double lat0, const SinCos& t0, double lat) {
  const double d = lat - lat0;
  if (std::abs(d) > 1e-4) return sincos(lat);
  const double half_d2 = 0.5 * d * d;
  return {t0.s * (1.0 - half_d2) + t0.c * d, t0.c * (1.0 - half_d2) - t0.s * d};
}

/// Wraps an angle into [0, 2pi), assuming it is within one turn of that range.
inline double wrap_azimuth_once(double a) {
  constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
  if (a >= kTwoPi) return a - kTwoPi;
  if (a < 0.0) return a + kTwoPi;
  return a;
}

/// Wraps any finite angle into [0, 2pi).
inline double wrap_azimuth(double a) {
  constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  if (r >= kTwoPi) r -= kTwoPi;  // fmod of a tiny negative number plus 2pi rounds to 2pi
  return r;
}

/// 2D rates (seed eq. 12 and the horizontal part of eq. 17, pitch 0).
/// m_h = r_meridian + h, n_h = r_normal + h.
inline RissRates rates2d(const SinCos& az, const SinCos& lat, double speed_mps, double w_z_radps, double m_h,
                         double n_h) {
  const double v_e = speed_mps * az.s;
  const double v_n = speed_mps * az.c;
  const double lon_rate = v_e / (n_h * lat.c);
  RissRates r;
  r.lat_rate_radps = v_n / m_h;
  r.lon_rate_radps = lon_rate;
  r.h_rate_mps = 0.0;
  // v_e tan(lat) / (r_normal + h) = lon_rate * sin(lat).
  r.azimuth_rate_radps = -(w_z_radps - earth::kOmegaIe * lat.s - lon_rate * lat.s);
  return r;
}

/// 3D rates (seed eqs. 15-17 with the Earth and transport rates projected on body z):
/// dA/dt = -(w_z - w_in . z_b) / (cos p cos r). Writes v_enu.
inline RissRates rates3d(const SinCos& az, const SinCos& pitch, const SinCos& roll, const SinCos& lat, double speed_mps,
                         double w_z_radps, double m_h, double n_h, Eigen::Vector3d& v_enu) {
  const double v_h = speed_mps * pitch.c;
  const double v_e = v_h * az.s;
  const double v_n = v_h * az.c;
  const double v_u = speed_mps * pitch.s;
  v_enu = Eigen::Vector3d(v_e, v_n, v_u);
  const double lat_rate = v_n / m_h;
  const double lon_rate = v_e / (n_h * lat.c);
  // w_in = w_ie + w_en in ENU: (-v_n/(M+h), w_ie cos lat + v_e/(N+h), (w_ie + lon_rate) sin lat).
  const double w_in_e = -lat_rate;
  const double w_in_n = earth::kOmegaIe * lat.c + v_e / n_h;
  const double w_in_u = (earth::kOmegaIe + lon_rate) * lat.s;
  // Body z in ENU: third column of C_b^n for C_b^n = Rz(-A) Rx(p) Ry(r).
  const double cpcr = pitch.c * roll.c;
  const double z_e = az.c * roll.s - az.s * pitch.s * roll.c;
  const double z_n = -az.s * roll.s - az.c * pitch.s * roll.c;
  const double w_in_z = w_in_e * z_e + w_in_n * z_n + w_in_u * cpcr;
  RissRates r;
  r.lat_rate_radps = lat_rate;
  r.lon_rate_radps = lon_rate;
  r.h_rate_mps = v_u;
  r.azimuth_rate_radps = -(w_z_radps - w_in_z) / cpcr;
  return r;
}

/// Pitch and roll (sines and cosines) from one sample; see riss3d_tilt(). With C_b^n =
/// Rz(-A) Rx(p) Ry(r) and -g_n = (0, -g_north, g) in ENU, a vehicle without sideslip reads
///   f_y - a_odo                 = g sin p - g_north cos A cos p
///   f_x + v (w_z + w_ie . z_b)  = -g cos p sin r + g_north (sin A cos r - cos A sin p sin r)
/// (seed eqs. 13-14 when g_north = 0 and the Earth rate is dropped). The g_north and Earth-rate
/// terms are 1e-8..1e-4 relative, so fixed-point passes converge by that factor each: one for
/// pitch, three for roll (from r = 0) leave < 1e-12 rad.
struct Tilt {
  SinCos pitch;
  SinCos roll;
};

inline Tilt tilt(const RissInput& u, double g_mps2, double g_north_mps2, const SinCos& lat, const SinCos& az,
                 const char* where) {
  Tilt t;
  const double inv_g = 1.0 / g_mps2;
  const double x = u.f_y_mps2 - u.odo_accel_mps2;
  const double sp0 = x * inv_g;
  if (!(std::abs(sp0) <= 1.0)) throw_bad_value(where, "(f_y - a_odo) / g (pitch asin argument)", sp0);
  const double sp = (x + g_north_mps2 * az.c * std::sqrt(1.0 - sp0 * sp0)) * inv_g;
  if (!(std::abs(sp) <= 1.0)) throw_bad_value(where, "(f_y - a_odo) / g (pitch asin argument)", sp);
  t.pitch = {sp, std::sqrt(1.0 - sp * sp)};
  const double inv_g_cp = inv_g / t.pitch.c;
  // w_ie . z_b with z_b = (cA sr - sA sp cr, -sA sr - cA sp cr, cp cr); w_ie = (0, w cos, w sin).
  const double wc = earth::kOmegaIe * lat.c;
  const double ws = earth::kOmegaIe * lat.s;
  double sr = 0.0;
  double cr = 1.0;
  for (int pass = 0; pass < 3; ++pass) {
    const double w_ie_z = wc * (-az.s * sr - az.c * sp * cr) + ws * t.pitch.c * cr;
    const double num =
        u.f_x_mps2 + u.odo_speed_mps * (u.w_z_radps + w_ie_z) - g_north_mps2 * (az.s * cr - az.c * sp * sr);
    const double minus_sr = num * inv_g_cp;
    if (!(std::abs(minus_sr) <= 1.0)) {
      throw_bad_value(where, "(f_x + v (w_z + w_ie_z)) / (g cos p) (roll asin argument)", minus_sr);
    }
    sr = -minus_sr;
    cr = std::sqrt(1.0 - sr * sr);
  }
  t.roll = {sr, cr};
  return t;
}

}  // namespace sumonav::nav::riss_detail
