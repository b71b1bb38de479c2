// 2D RISS mechanization (seed section 5, eq. 12), trapezoidal rule (docs/riss.md).

#include <cmath>

#include "riss_detail.hpp"
#include "sumonav/nav/riss.hpp"

namespace sumonav::nav {

using riss_detail::earth_near;
using riss_detail::SinCos;

Eigen::Vector3d velocity_enu(const Riss2dState& s) {
  return {s.speed_mps * std::sin(s.azimuth_rad), s.speed_mps * std::cos(s.azimuth_rad), 0.0};
}

RissRates riss2d_rates(const Geodetic& position, double azimuth_rad, double speed_mps, double w_z_radps,
                       const LocalEarth& earth) {
  const double lat = position.lat_rad;
  return riss_detail::rates2d(riss_detail::sincos(azimuth_rad), riss_detail::sincos(lat), speed_mps, w_z_radps,
                              earth.r_meridian(lat) + position.h_m, earth.r_normal(lat) + position.h_m);
}

Riss2dState riss2d_init(const Geodetic& position, double azimuth_rad, const RissInput& u) {
  constexpr const char* kWhere = "riss2d_init";
  riss_detail::require_latitude(kWhere, position.lat_rad);
  riss_detail::require_finite(kWhere, "lon_rad", position.lon_rad);
  riss_detail::require_finite(kWhere, "h_m", position.h_m);
  riss_detail::require_finite(kWhere, "azimuth_rad", azimuth_rad);
  riss_detail::require_finite(kWhere, "w_z_radps", u.w_z_radps);
  riss_detail::require_finite(kWhere, "odo_speed_mps", u.odo_speed_mps);
  Riss2dState s;
  s.t_s = u.t_s;
  s.position = position;
  s.azimuth_rad = azimuth_rad;
  s.speed_mps = u.odo_speed_mps;
  s.w_z_radps = u.w_z_radps;
  s.earth = local_earth_at(position.lat_rad, position.h_m);
  return riss2d_reevaluate(s);
}

Riss2dState riss2d_reevaluate(const Riss2dState& s) {
  Riss2dState out = s;
  riss_detail::require_latitude("riss2d_reevaluate", s.position.lat_rad);
  out.azimuth_rad = riss_detail::wrap_azimuth(s.azimuth_rad);
  out.earth = earth_near(s.earth, s.position.lat_rad, s.position.h_m);
  out.rates = riss2d_rates(out.position, out.azimuth_rad, out.speed_mps, out.w_z_radps, out.earth);
  return out;
}

Riss2dState riss2d_step(const Riss2dState& s, const RissInput& u, double dt_s) {
  constexpr const char* kWhere = "riss2d_step";
  riss_detail::require_dt(kWhere, dt_s);
  riss_detail::require_resolvable_turn(kWhere, u.w_z_radps, dt_s);
  riss_detail::require_finite(kWhere, "w_z_radps", u.w_z_radps);
  riss_detail::require_finite(kWhere, "odo_speed_mps", u.odo_speed_mps);

  const double lat0 = s.position.lat_rad;
  const double h = s.position.h_m;
  riss_detail::require_latitude(kWhere, lat0);
  const LocalEarth earth = earth_near(s.earth, lat0, h);
  const SinCos lat0_sc = riss_detail::sincos(lat0);
  const RissRates& k1 = s.rates;

  // Predictor (Euler) with the rates stored at s.t_s, then the rates there with the new sample.
  const double lat_p = lat0 + dt_s * k1.lat_rate_radps;
  const double az_p = s.azimuth_rad + dt_s * k1.azimuth_rate_radps;
  const RissRates k2 =
      riss_detail::rates2d(riss_detail::sincos(az_p), riss_detail::sincos_near(lat0, lat0_sc, lat_p), u.odo_speed_mps,
                           u.w_z_radps, earth.r_meridian(lat_p) + h, earth.r_normal(lat_p) + h);

  // Corrector: trapezoid of the two rate evaluations.
  const double half_dt = 0.5 * dt_s;
  Riss2dState out;
  out.t_s = s.t_s + dt_s;
  out.position.lat_rad = lat0 + half_dt * (k1.lat_rate_radps + k2.lat_rate_radps);
  out.position.lon_rad = s.position.lon_rad + half_dt * (k1.lon_rate_radps + k2.lon_rate_radps);
  out.position.h_m = h;
  const double az = s.azimuth_rad + half_dt * (k1.azimuth_rate_radps + k2.azimuth_rate_radps);
  out.speed_mps = u.odo_speed_mps;
  out.w_z_radps = u.w_z_radps;
  out.earth = earth;

  // Rates at the new state (the first stage of the next step).
  const double lat1 = out.position.lat_rad;
  out.rates = riss_detail::rates2d(riss_detail::sincos(az), riss_detail::sincos_near(lat0, lat0_sc, lat1),
                                   out.speed_mps, out.w_z_radps, earth.r_meridian(lat1) + h, earth.r_normal(lat1) + h);
  out.azimuth_rad = riss_detail::wrap_azimuth_once(az);
  return out;
}

Riss2dState riss2d_step(const Riss2dState& s, const RissInput& u) { return riss2d_step(s, u, u.t_s - s.t_s); }

NavSolution to_nav_solution(const Riss2dState& s) {
  NavSolution n;
  n.t_s = s.t_s;
  n.position = s.position;
  n.v_enu = velocity_enu(s);
  n.azimuth_rad = s.azimuth_rad;
  return n;
}

}  // namespace sumonav::nav
