#pragma once
// The pieces of the kinematic truth (docs/truth.md) shared by the whole-track TruthTrajectory
// and the StreamingTruth (internal to sim): the path fit's point weights and speed-aware
// penalty, the speed spline's coefficient rule, the Earth-model knots and their
// interpolation, and the analytic sample from one point of the curve r(sigma(t)).

#include <Eigen/Core>

#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim::detail {

/// Below this travelled distance a vehicle is treated as never having moved [m].
inline constexpr double kStationaryDistanceM = 0.05;
/// Spacing of the Earth-model knots [s].
inline constexpr double kEarthKnotS = 0.25;

/// Weight of a path point standing for the road halfway to its neighbours: `before_m` and
/// `after_m` are the distances to them (0 at an end) [m], `knot_m` the path knot spacing.
double path_point_weight(double before_m, double after_m, double knot_m);
/// Scale of the path penalty at a local speed v_mps: (v / smoothing_speed)^2, at least 1.
double path_penalty_scale(double v_mps, const TruthConfig& config);
/// Speed-spline coefficient from the distance travelled in one knot window [m] over the
/// knot spacing h_s [s]; zero unless the vehicle moved forward.
double speed_coefficient(double distance_m, double h_s);

/// Exact Earth-model terms at one knot: geodetic position and its rates, sin/cos of latitude
/// and longitude, radii of curvature, normal gravity.
struct EarthKnot {
  double lat, lon, h, dlat, dlon, dh;
  double sin_lat, cos_lat, sin_lon, cos_lon;
  double rm, rn;
  Eigen::Vector3d g;
};
/// Earth-model terms interpolated between two knots.
struct EarthAt {
  Geodetic p;
  double sin_lat, cos_lat, sin_lon, cos_lon, rm, rn;
  Eigen::Vector3d g;
};

/// The knot at tangent-frame position r [m] moving with velocity r1 * sigma_dot [m/s];
/// c_0_e rotates tangent-frame components to ECEF.
EarthKnot make_earth_knot(const LocalEnuFrame& frame, const Eigen::Matrix3d& c_0_e, const Eigen::Vector3d& r,
                          const Eigen::Vector3d& r1, double sigma_dot);
/// Interpolation at tau in [0, 1] of the knot interval from a to b (kEarthKnotS long):
/// cubic Hermite on position with the knots' rates, linear for gravity and radii.
EarthAt interpolate_earth(const EarthKnot& a, const EarthKnot& b, double tau);

/// One point of the curve: the path r(s) and its first two derivatives in s at s = sigma(t)
/// [m, 1, 1/m], and sigma's first two time derivatives [m/s, m/s^2].
struct CurvePoint {
  Eigen::Vector3d r1 = Eigen::Vector3d::UnitY();
  Eigen::Vector3d r2 = Eigen::Vector3d::Zero();
  double sigma_dot = 0.0;
  double sigma_ddot = 0.0;
};
/// The truth sample at t_s from the curve point and the Earth terms there (docs/truth.md,
/// "Derived quantities").
TruthSample kinematic_sample(double t_s, const CurvePoint& c, const EarthAt& e, const Eigen::Matrix3d& c_0_e);

}  // namespace sumonav::sim::detail
