#pragma once
// Reduced Inertial Sensor System (RISS) mechanization as pure functions (seed sections 5-6,
// docs/riss.md has the equations, the integration scheme and the test figures).
//
//   2D RISS (seed eq. 12): one vertical gyro + odometer; azimuth from the gyro with the Earth
//     rate and the transport rate removed; latitude/longitude from odometer speed and azimuth;
//     height held.
//   3D RISS (seed eqs. 13-17): adds the forward and transversal accelerometers; pitch and roll
//     are algebraic (from specific force, odometer acceleration and v*w_z), so they do not
//     drift; velocity is the odometer speed projected with azimuth and pitch; height
//     integrates v_u.
//
// Conventions (DESIGN.md): local level ENU; body x = right (transversal), y = forward, z = up;
// azimuth A clockwise from north in [0, 2pi); pitch positive nose up; roll positive right side
// down (right-handed about body y), so at rest f_b = g (-cos p sin r, sin p, cos p cos r).
// A left turn has positive w_z and decreasing A. The seed's R_N / R_M names are swapped: here
// r_meridian drives the latitude rate, r_normal the longitude rate and the transport rate.
//
// Every step integrates one sensor interval with the explicit trapezoidal rule (Heun's
// predictor-corrector, second order): the state carries the rates evaluated at its own time,
// the step evaluates the rates once at the Euler predictor and once at the new state (which
// the new state stores for the next step). No heap, no I/O; bad input throws DataError.
//
// Sensor values in RissInput are used as given: the caller (the filter) removes its bias and
// scale-factor estimates first (seed eq. 12's b_z is such a bias).

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/types.hpp"

namespace sumonav::nav {

/// One RISS sensor sample, all at time t_s (the end of the interval a step integrates).
struct RissInput {
  double t_s = 0.0;
  double w_z_radps = 0.0;       ///< vertical gyro, body z (up), inertial rate [rad/s]
  double f_x_mps2 = 0.0;        ///< transversal accelerometer, body x (right) [m/s^2] (3D only)
  double f_y_mps2 = 0.0;        ///< forward accelerometer, body y [m/s^2] (3D only)
  double odo_speed_mps = 0.0;   ///< odometer forward speed [m/s] (signed; negative reversing)
  double odo_accel_mps2 = 0.0;  ///< odometer-derived forward acceleration [m/s^2] (3D only)
};

/// Earth quantities the mechanization needs, linearised in latitude (and height for gravity)
/// about a reference point and refreshed when the vehicle moves away from it. The core
/// gravity model costs about 0.2 us per call (more than a whole RISS step), the radii about
/// 17 ns each. Within the refresh limits the linear model is exact to < 1e-9 relative for
/// the radii and < 1e-8 m/s^2 for gravity (docs/riss.md).
struct LocalEarth {
  static constexpr double kMaxLatOffsetRad = 1e-4;    ///< refresh beyond this |lat - lat_ref| (~640 m)
  static constexpr double kMaxHeightOffsetM = 100.0;  ///< refresh beyond this |h - h_ref|

  double lat_ref_rad = 0.0;
  double h_ref_m = 0.0;
  double r_meridian_m = 0.0;        ///< earth::r_meridian(lat_ref) [m]; 0 = not set
  double r_normal_m = 0.0;          ///< earth::r_normal(lat_ref) [m]
  double dr_meridian_dlat_m = 0.0;  ///< d r_meridian / d lat [m/rad]
  double dr_normal_dlat_m = 0.0;    ///< d r_normal / d lat [m/rad]
  double g_mps2 = 0.0;              ///< normal gravity, magnitude of its up component [m/s^2]
  double dg_dlat_mps2 = 0.0;        ///< d g / d lat [m/s^2/rad]
  double dg_dh_ps2 = 0.0;           ///< d g / d h [1/s^2] (about -3.1e-6)
  /// North component of normal gravity (earth::gravity_enu().y()) [m/s^2]: zero on the
  /// ellipsoid, about -1e-6 m/s^2 per 100 m of height at mid latitudes; ignoring it would tilt
  /// the accelerometer pitch and roll by g_north / g (4e-8 rad at 75 m).
  double g_north_mps2 = 0.0;
  double dg_north_dlat_mps2 = 0.0;  ///< d g_north / d lat [m/s^2/rad]
  double dg_north_dh_ps2 = 0.0;     ///< d g_north / d h [1/s^2]

  /// Linearised values at (lat_rad, h_m); valid near the reference (see near()).
  double r_meridian(double lat_rad) const noexcept {
    return r_meridian_m + dr_meridian_dlat_m * (lat_rad - lat_ref_rad);
  }
  double r_normal(double lat_rad) const noexcept { return r_normal_m + dr_normal_dlat_m * (lat_rad - lat_ref_rad); }
  double gravity(double lat_rad, double h_m) const noexcept {
    return g_mps2 + dg_dlat_mps2 * (lat_rad - lat_ref_rad) + dg_dh_ps2 * (h_m - h_ref_m);
  }
  double gravity_north(double lat_rad, double h_m) const noexcept {
    return g_north_mps2 + dg_north_dlat_mps2 * (lat_rad - lat_ref_rad) + dg_north_dh_ps2 * (h_m - h_ref_m);
  }
  /// True when (lat_rad, h_m) is within the refresh limits of the reference.
  bool near(double lat_rad, double h_m) const noexcept;
};

/// LocalEarth about (lat_rad, h_m), from the core Earth model (radii and normal gravity; the
/// slopes by central differences). |lat_rad| must be below 89.9 deg, else DataError.
LocalEarth local_earth_at(double lat_rad, double h_m);

/// Time derivatives of the mechanized quantities at one instant. An error-state filter
/// linearises these (docs/riss.md lists the partial derivatives).
struct RissRates {
  double lat_rate_radps = 0.0;      ///< v_n / (r_meridian + h)
  double lon_rate_radps = 0.0;      ///< v_e / ((r_normal + h) cos lat)
  double h_rate_mps = 0.0;          ///< v_u (0 in 2D)
  double azimuth_rate_radps = 0.0;  ///< dA/dt, seed eq. 12 / 15
};

// ---------------------------------------------------------------------------------------
// 2D RISS
// ---------------------------------------------------------------------------------------

/// 2D RISS state at time t_s. Primary fields: position, azimuth, speed, w_z (the last two
/// are the sensor values at t_s, the start of the next trapezoid). Derived: rates, earth.
/// After changing a primary field (a filter correction), call riss2d_reevaluate().
struct Riss2dState {
  double t_s = 0.0;
  Geodetic position;         ///< height held constant by the 2D mechanization
  double azimuth_rad = 0.0;  ///< clockwise from north, [0, 2pi)
  double speed_mps = 0.0;    ///< odometer speed at t_s [m/s]
  double w_z_radps = 0.0;    ///< vertical gyro at t_s [rad/s]
  RissRates rates;           ///< derivatives at t_s (h_rate 0)
  LocalEarth earth;          ///< radii about a point near position
};

/// ENU velocity of a 2D state: v (sin A, cos A, 0) [m/s].
Eigen::Vector3d velocity_enu(const Riss2dState& s);

/// 2D RISS rates (seed eq. 12, position rates of eq. 17 with pitch 0):
///   dA/dt   = -(w_z - w_ie sin(lat) - v_e tan(lat) / (r_normal + h)),  v_e = v sin A
///   dlat/dt = v cos A / (r_meridian + h),  dlon/dt = v sin A / ((r_normal + h) cos lat).
RissRates riss2d_rates(const Geodetic& position, double azimuth_rad, double speed_mps, double w_z_radps,
                       const LocalEarth& earth);

/// Initial 2D state at a known position and azimuth; speed and w_z from the sample u
/// (t_s = u.t_s). Throws DataError for non-finite values or |lat| >= 89.9 deg.
Riss2dState riss2d_init(const Geodetic& position, double azimuth_rad, const RissInput& u);

/// Recomputes the derived fields (rates, and earth if the position moved beyond its limits)
/// from the primary fields; the azimuth is wrapped into [0, 2pi).
Riss2dState riss2d_reevaluate(const Riss2dState& s);

/// Integrates from s.t_s to s.t_s + dt_s with the sample u taken at the end of the interval
/// (u.t_s is not used; pass dt_s explicitly). Trapezoidal rule (Heun), second order.
/// Throws DataError if dt_s is not finite and positive, u.w_z / u.odo_speed not finite, or
/// |u.w_z dt_s| not below pi (half a turn within one step: not a vehicle's rate).
Riss2dState riss2d_step(const Riss2dState& s, const RissInput& u, double dt_s);

/// Same, with dt_s = u.t_s - s.t_s.
Riss2dState riss2d_step(const Riss2dState& s, const RissInput& u);

NavSolution to_nav_solution(const Riss2dState& s);

// ---------------------------------------------------------------------------------------
// 3D RISS
// ---------------------------------------------------------------------------------------

/// 3D RISS state at time t_s. Primary fields: position, azimuth, pitch, roll, speed, w_z
/// (pitch, roll, speed and w_z come from the sample at t_s). Derived: v_enu, rates, earth.
/// After changing a primary field, call riss3d_reevaluate().
struct Riss3dState {
  double t_s = 0.0;
  Geodetic position;
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();  ///< v (sinA cosp, cosA cosp, sinp) [m/s]
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double azimuth_rad = 0.0;  ///< clockwise from north, [0, 2pi)
  double speed_mps = 0.0;    ///< odometer speed at t_s [m/s]
  double w_z_radps = 0.0;    ///< vertical gyro at t_s [rad/s]
  RissRates rates;
  LocalEarth earth;
};

/// Pitch and roll from one sample (seed eqs. 13-14 in our frames):
///   p = asin((f_y - a_odo) / g)
///   r = -asin((f_x + v (w_z + w_ie . z_b)) / (g cos p))
/// Note the + v w_z: with body x right and z up a left turn (w_z > 0) has its centripetal
/// acceleration along -x, so f_x = -v w_z - g cos p sin r (the seed prints f_x - v w_z, which
/// belongs to the opposite sign convention of w_z or x). w_ie . z_b, the Earth rate along body
/// z (about w_ie sin lat), makes the Coriolis term exact for a vehicle without sideslip. Two
/// refinements make the tilt exact for the core gravity model: the north component of normal
/// gravity g_north (LocalEarth::gravity_north, 0 on the ellipsoid) enters as
///   f_y - a_odo = g sin p - g_north cos A cos p, and
///   f_x + v (w_z + w_ie . z_b) = -g cos p sin r + g_north (sin A cos r - cos A sin p sin r);
/// both are solved by fixed-point passes (each converges by ~1e-4). Throws DataError when an
/// asin argument is not in [-1, 1] (including NaN in any input).
struct RissTilt {
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
};
RissTilt riss3d_tilt(const RissInput& u, double g_mps2, double g_north_mps2, double lat_rad, double azimuth_rad);

/// 3D RISS rates (seed eqs. 15-17):
///   v_enu = v (sinA cosp, cosA cosp, sinp)
///   dA/dt = -(w_z - w_in . z_b) / (cos p cos r)
///   with w_in = w_ie + w_en in ENU and z_b = body z in ENU; for p = r = 0 this is exactly
///   seed eq. 15, and it is exact for any constant pitch (the 3D-RISS model has no pitch-rate
///   gyro, so a changing pitch on a banked road adds -(dp/dt) sin r / (cos p cos r)).
///   dlat/dt = v_n / (r_meridian + h), dlon/dt = v_e / ((r_normal + h) cos lat), dh/dt = v_u.
RissRates riss3d_rates(const Geodetic& position, double azimuth_rad, double pitch_rad, double roll_rad,
                       double speed_mps, double w_z_radps, const LocalEarth& earth);

/// Initial 3D state at a known position and azimuth; pitch and roll from the sample's
/// accelerometers (riss3d_tilt), speed and w_z from the sample, t_s = u.t_s.
Riss3dState riss3d_init(const Geodetic& position, double azimuth_rad, const RissInput& u);

/// Recomputes v_enu, rates (and earth if needed) from the primary fields.
Riss3dState riss3d_reevaluate(const Riss3dState& s);

/// Integrates from s.t_s to s.t_s + dt_s with the sample u at the end of the interval: pitch
/// and roll from u's accelerometers (gravity at the predicted position), then the
/// trapezoidal rule (Heun) for azimuth, latitude, longitude and height. Second order.
/// Throws DataError as riss2d_step does, and for a tilt whose asin argument exceeds 1.
Riss3dState riss3d_step(const Riss3dState& s, const RissInput& u, double dt_s);

/// Same, with dt_s = u.t_s - s.t_s.
Riss3dState riss3d_step(const Riss3dState& s, const RissInput& u);

NavSolution to_nav_solution(const Riss3dState& s);

// ---------------------------------------------------------------------------------------
// Odometer-derived acceleration
// ---------------------------------------------------------------------------------------

/// Forward acceleration from odometer speed samples: the least-squares slope of a straight
/// line through the last `window` samples (at their own time stamps, so irregular sampling
/// is fine). For window 2 it is the backward difference. The estimate belongs to the mean
/// time of the window, i.e. it lags the newest sample by delay_s() = (window - 1)/2 sample
/// intervals; it is exact for a speed linear in time. Fixed capacity, no heap.
class OdometerDifferentiator {
 public:
  static constexpr int kMaxWindow = 32;

  /// window in [2, kMaxWindow], else ConfigError.
  explicit OdometerDifferentiator(int window = 5);

  /// Adds a sample. Throws DataError if a value is not finite or t_s does not increase.
  void push(double t_s, double speed_mps);

  /// At least two samples seen since construction or reset().
  bool ready() const noexcept { return count_ >= 2; }
  /// LS slope over the last min(samples, window) samples [m/s^2]; 0 before ready().
  double acceleration_mps2() const noexcept { return accel_mps2_; }
  /// The fitted line evaluated at t_s (smoothed speed; extrapolates beyond the newest sample).
  double speed_mps(double t_s) const noexcept { return mean_speed_mps_ + accel_mps2_ * (t_s - mean_t_s_); }
  /// Newest sample time minus the window's mean time [s]: the lag of acceleration_mps2().
  double delay_s() const noexcept { return last_t_s_ - mean_t_s_; }
  int window() const noexcept { return window_; }
  void reset() noexcept;

 private:
  int window_;
  int count_ = 0;  // samples seen (saturates at window_)
  int head_ = 0;   // index of the next slot to write
  std::array<double, kMaxWindow> t_s_{};
  std::array<double, kMaxWindow> v_mps_{};
  double last_t_s_ = 0.0;
  double mean_t_s_ = 0.0;
  double mean_speed_mps_ = 0.0;
  double accel_mps2_ = 0.0;
};

}  // namespace sumonav::nav
