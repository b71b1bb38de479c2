#pragma once
// Value types that flow between modules (DESIGN.md "Data flow"). Plain structs, SI units.
// Frames: local level ENU; body x = right (transversal), y = forward, z = up; azimuth A
// clockwise from north, so v_e = v sinA cos(pitch), v_n = v cosA cos(pitch).
// t_s is scenario time [s] since the scenario start (GPS time = start + t_s).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sumonav/core/geodesy.hpp"

namespace sumonav {

/// One vehicle's state as the traffic simulation reports it at its step, in the network's
/// projected frame (metres) plus geodetic position.
struct VehicleState {
  double t_s = 0.0;
  std::string vehicle_id;
  double x_m = 0.0;              ///< network x (east-ish) [m]
  double y_m = 0.0;              ///< network y (north-ish) [m]
  double z_m = 0.0;              ///< network z [m]
  Geodetic position;             ///< from the network's projection
  double speed_mps = 0.0;        ///< along the lane [m/s]
  double accel_mps2 = 0.0;       ///< along the lane [m/s^2]
  double heading_rad = 0.0;      ///< clockwise from north [rad]
  double slope_rad = 0.0;        ///< road slope, positive uphill [rad]
  std::string edge_id;
  int lane_index = 0;
};

/// Exact kinematic truth at the IMU rate; self-consistent (its rates and forces integrate to
/// its positions).
struct TruthSample {
  double t_s = 0.0;
  Geodetic position;                                   ///< WGS84
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();     ///< [m/s]
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double azimuth_rad = 0.0;                            ///< clockwise from north, [0, 2pi)
  Eigen::Vector3d w_ib_b = Eigen::Vector3d::Zero();    ///< inertial angular rate, body [rad/s]
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();       ///< specific force, body [m/s^2]
  double forward_speed_mps = 0.0;                      ///< along body y [m/s]
};

/// One IMU output: angular rate and specific force in the body frame.
struct ImuSample {
  double t_s = 0.0;
  Eigen::Vector3d w_ib_b = Eigen::Vector3d::Zero();  ///< [rad/s]
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();     ///< [m/s^2]
};

/// One odometer output: forward speed from wheel pulses.
struct OdoSample {
  double t_s = 0.0;
  double speed_mps = 0.0;
};

/// GNSS constellation a satellite belongs to.
enum class GnssSystem : std::uint8_t { gps, galileo };

/// One satellite's measurements at one epoch, with what the receiver knows of the satellite
/// (broadcast position and clock) and the true errors, which the simulator knows exactly.
struct GnssSatObservation {
  GnssSystem system = GnssSystem::gps;
  int prn = 0;
  double pseudorange_m = 0.0;
  double pseudorange_rate_mps = 0.0;
  double cn0_dbhz = 0.0;
  double elevation_rad = 0.0;
  double azimuth_rad = 0.0;
  Eigen::Vector3d r_sat_ecef = Eigen::Vector3d::Zero();  ///< at transmit time, ECEF of receive
  Eigen::Vector3d v_sat_ecef = Eigen::Vector3d::Zero();  ///< [m/s]
  double sat_clock_m = 0.0;        ///< broadcast satellite clock correction c*dt_sat [m]
  double iono_model_m = 0.0;       ///< broadcast ionosphere model delay the receiver applies
  double tropo_model_m = 0.0;      ///< troposphere model delay the receiver applies
  bool line_of_sight = true;       ///< false: NLOS (reflected path only)
  double true_error_m = 0.0;       ///< pseudorange minus geometric range with known terms removed
};

/// Receiver position/velocity fix (least squares), valid with four or more satellites.
struct GnssFix {
  bool valid = false;
  Geodetic position;
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();
  double clock_bias_m = 0.0;
  double clock_drift_mps = 0.0;
  double pdop = 0.0;
  int satellites_used = 0;
};

/// Everything the receiver outputs at one epoch.
struct GnssEpoch {
  double t_s = 0.0;
  std::vector<GnssSatObservation> observations;
  GnssFix fix;
};

/// One navigation filter output.
struct NavSolution {
  double t_s = 0.0;
  Geodetic position;
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double azimuth_rad = 0.0;
  bool gnss_aided = false;  ///< a GNSS update was fused at this epoch
};

}  // namespace sumonav
