// 3D RISS mechanization (seed section 6, eqs. 13-17), trapezoidal rule (docs/riss.md).

#include <cmath>

#include "riss_detail.hpp"
#include "sumonav/nav/riss.hpp"

namespace sumonav::nav {

using riss_detail::earth_near;
using riss_detail::SinCos;

RissTilt riss3d_tilt(const RissInput& u, double g_mps2, double g_north_mps2, double lat_rad, double azimuth_rad) {
  const riss_detail::Tilt t = riss_detail::tilt(u, g_mps2, g_north_mps2, riss_detail::sincos(lat_rad),
                                                riss_detail::sincos(azimuth_rad), "riss3d_tilt");
  return {std::asin(t.pitch.s), std::asin(t.roll.s)};
}

RissRates riss3d_rates(const Geodetic& position, double azimuth_rad, double pitch_rad, double roll_rad,
                       double speed_mps, double w_z_radps, const LocalEarth& earth) {
  const double lat = position.lat_rad;
  Eigen::Vector3d v_enu;
  return riss_detail::rates3d(riss_detail::sincos(azimuth_rad), riss_detail::sincos(pitch_rad),
                              riss_detail::sincos(roll_rad), riss_detail::sincos(lat), speed_mps, w_z_radps,
                              earth.r_meridian(lat) + position.h_m, earth.r_normal(lat) + position.h_m, v_enu);
}

Riss3dState riss3d_init(const Geodetic& position, double azimuth_rad, const RissInput& u) {
  constexpr const char* kWhere = "riss3d_init";
  riss_detail::require_latitude(kWhere, position.lat_rad);
  riss_detail::require_finite(kWhere, "lon_rad", position.lon_rad);
  riss_detail::require_finite(kWhere, "h_m", position.h_m);
  riss_detail::require_finite(kWhere, "azimuth_rad", azimuth_rad);
  riss_detail::require_finite(kWhere, "w_z_radps", u.w_z_radps);
  riss_detail::require_finite(kWhere, "odo_speed_mps", u.odo_speed_mps);
  Riss3dState s;
  s.t_s = u.t_s;
  s.position = position;
  s.azimuth_rad = riss_detail::wrap_azimuth(azimuth_rad);
  s.speed_mps = u.odo_speed_mps;
  s.w_z_radps = u.w_z_radps;
  s.earth = local_earth_at(position.lat_rad, position.h_m);
  const riss_detail::Tilt t = riss_detail::tilt(
      u, s.earth.gravity(position.lat_rad, position.h_m), s.earth.gravity_north(position.lat_rad, position.h_m),
      riss_detail::sincos(position.lat_rad), riss_detail::sincos(s.azimuth_rad), kWhere);
  s.pitch_rad = std::asin(t.pitch.s);
  s.roll_rad = std::asin(t.roll.s);
  return riss3d_reevaluate(s);
}

Riss3dState riss3d_reevaluate(const Riss3dState& s) {
  riss_detail::require_latitude("riss3d_reevaluate", s.position.lat_rad);
  Riss3dState out = s;
  out.azimuth_rad = riss_detail::wrap_azimuth(s.azimuth_rad);
  out.earth = earth_near(s.earth, s.position.lat_rad, s.position.h_m);
  const double lat = out.position.lat_rad;
  out.rates = riss_detail::rates3d(riss_detail::sincos(out.azimuth_rad), riss_detail::sincos(out.pitch_rad),
                                   riss_detail::sincos(out.roll_rad), riss_detail::sincos(lat), out.speed_mps,
                                   out.w_z_radps, out.earth.r_meridian(lat) + out.position.h_m,
                                   out.earth.r_normal(lat) + out.position.h_m, out.v_enu);
  return out;
}

Riss3dState riss3d_step(const Riss3dState& s, const RissInput& u, double dt_s) {
  constexpr const char* kWhere = "riss3d_step";
  riss_detail::require_dt(kWhere, dt_s);
  riss_detail::require_resolvable_turn(kWhere, u.w_z_radps, dt_s);
  // f_x, f_y, a_odo, w_z and the speed are checked through the asin arguments of tilt(): a
  // non-finite value in any of them makes an argument NaN or infinite.
  const double lat0 = s.position.lat_rad;
  const double h0 = s.position.h_m;
  riss_detail::require_latitude(kWhere, lat0);
  const LocalEarth earth = earth_near(s.earth, lat0, h0);
  const SinCos lat0_sc = riss_detail::sincos(lat0);
  const RissRates& k1 = s.rates;

  // Predictor (Euler) with the rates stored at s.t_s.
  const double lat_p = lat0 + dt_s * k1.lat_rate_radps;
  const double h_p = h0 + dt_s * k1.h_rate_mps;
  const double az_p = s.azimuth_rad + dt_s * k1.azimuth_rate_radps;
  const SinCos lat_p_sc = riss_detail::sincos_near(lat0, lat0_sc, lat_p);
  const SinCos az_p_sc = riss_detail::sincos(az_p);

  // Pitch and roll at the new sample (algebraic, seed eqs. 13-14), gravity at the predictor.
  const riss_detail::Tilt t =
      riss_detail::tilt(u, earth.gravity(lat_p, h_p), earth.gravity_north(lat_p, h_p), lat_p_sc, az_p_sc, kWhere);

  Eigen::Vector3d v_enu;
  const RissRates k2 = riss_detail::rates3d(az_p_sc, t.pitch, t.roll, lat_p_sc, u.odo_speed_mps, u.w_z_radps,
                                            earth.r_meridian(lat_p) + h_p, earth.r_normal(lat_p) + h_p, v_enu);

  // Corrector: trapezoid of the two rate evaluations.
  const double half_dt = 0.5 * dt_s;
  Riss3dState out;
  out.t_s = s.t_s + dt_s;
  out.position.lat_rad = lat0 + half_dt * (k1.lat_rate_radps + k2.lat_rate_radps);
  out.position.lon_rad = s.position.lon_rad + half_dt * (k1.lon_rate_radps + k2.lon_rate_radps);
  out.position.h_m = h0 + half_dt * (k1.h_rate_mps + k2.h_rate_mps);
  const double az = s.azimuth_rad + half_dt * (k1.azimuth_rate_radps + k2.azimuth_rate_radps);
  out.pitch_rad = std::asin(t.pitch.s);
  out.roll_rad = std::asin(t.roll.s);
  out.speed_mps = u.odo_speed_mps;
  out.w_z_radps = u.w_z_radps;
  out.earth = earth;

  // Velocity and rates at the new state (the first stage of the next step).
  const double lat1 = out.position.lat_rad;
  const double h1 = out.position.h_m;
  out.rates = riss_detail::rates3d(riss_detail::sincos(az), t.pitch, t.roll,
                                   riss_detail::sincos_near(lat0, lat0_sc, lat1), out.speed_mps, out.w_z_radps,
                                   earth.r_meridian(lat1) + h1, earth.r_normal(lat1) + h1, out.v_enu);
  out.azimuth_rad = riss_detail::wrap_azimuth_once(az);
  return out;
}

Riss3dState riss3d_step(const Riss3dState& s, const RissInput& u) { return riss3d_step(s, u, u.t_s - s.t_s); }

NavSolution to_nav_solution(const Riss3dState& s) {
  NavSolution n;
  n.t_s = s.t_s;
  n.position = s.position;
  n.v_enu = s.v_enu;
  n.roll_rad = s.roll_rad;
  n.pitch_rad = s.pitch_rad;
  n.azimuth_rad = s.azimuth_rad;
  return n;
}

}  // namespace sumonav::nav
