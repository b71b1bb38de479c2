#pragma once
// Exact, self-consistent kinematic truth for one vehicle from its SUMO-rate states.
//
// SUMO positions are converted to WGS84 with the network's projection and then to a fixed
// Earth-fixed Cartesian frame (the local tangent plane at the vehicle's first position, so
// the geometry is exact 3-D geometry, free of map-projection scale). The truth is one smooth
// curve r(sigma(t)):
//   - the path r(s): a cubic P-spline of the positions against travelled distance s, which
//     rounds the corners SUMO's polylines have at junctions and keeps curvature continuous;
//   - the along-track motion sigma(t): the running integral of a cubic B-spline speed whose
//     coefficients are the distances travelled in windows of `speed_knot_s` (never negative,
//     exactly zero while the vehicle waits).
// Velocity, acceleration, attitude (azimuth and pitch from the path tangent, roll 0) and the
// inertial quantities are derived analytically from that one curve:
//   v_n = C_0^n r' sigma',   f_n = C_0^n (r'' sigma'^2 + r' sigma'') + 2 w_ie x v_n - g_n,
//   w_ib_b = C_n^b (w_nb_n + w_ie_n + w_en_n),
// so integrating the truth's own rates and forces reproduces its positions, and a waiting
// vehicle reads exactly gravity and Earth rate.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/maps/net_projection.hpp"

namespace sumonav::sim {

struct TruthConfig {
  double rate_hz = 100.0;     ///< output rate of sample_all() [Hz]
  double speed_knot_s = 0.5;  ///< knot spacing of the speed spline [s]
  double path_knot_m = 2.0;   ///< knot spacing of the path spline [m]
  /// P-spline penalty weight per second difference of the path coefficients: 20 rounds the
  /// corners of SUMO's junction polylines to turns a car can drive (docs/truth.md) while
  /// staying within about 2 m of SUMO's positions on the Kingston drives.
  double path_smoothing = 20.0;
  /// Above this speed the path penalty grows as (v / smoothing_speed)^2, since lateral
  /// acceleration is v^2 times curvature [m/s].
  double smoothing_speed_mps = 6.0;
  double height_offset_m = 0.0;  ///< added to SUMO z to give ellipsoidal height [m]
};

/// Consecutive SUMO states of one vehicle (equal steps).
struct VehicleTrack {
  std::string vehicle_id;
  std::vector<VehicleState> states;
  /// The track's rank among the tracks a TrackCollector started (0, 1, ...: the order in which
  /// they started, the same in every process that reads the traffic); -1 when not collected.
  std::int64_t start_index = -1;
};

/// Largest values a truth trajectory reaches, for the smoothness checks.
struct TruthExtremes {
  double max_speed_mps = 0.0;
  double max_lateral_accel_mps2 = 0.0;
  double max_longitudinal_accel_mps2 = 0.0;
  double max_yaw_rate_radps = 0.0;
  double max_path_deviation_m = 0.0;  ///< largest distance of a SUMO position from the path
};

class TruthTrajectory {
 public:
  /// Builds the curve. Throws DataError when the track has fewer than two states, is not in
  /// time order with constant step, or has non-finite values.
  TruthTrajectory(const VehicleTrack& track, const TruthConfig& config);
  ~TruthTrajectory();
  TruthTrajectory(TruthTrajectory&&) noexcept;
  TruthTrajectory& operator=(TruthTrajectory&&) noexcept;

  double start_s() const noexcept;
  double end_s() const noexcept;
  const std::string& vehicle_id() const noexcept;

  /// The truth at time t_s in [start_s, end_s].
  TruthSample at(double t_s) const;
  /// Samples at config.rate_hz from start_s to end_s (both included when on the grid).
  std::vector<TruthSample> sample_all() const;
  /// Extremes over the samples at config.rate_hz and the path deviation at the SUMO states.
  TruthExtremes extremes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sumonav::sim
