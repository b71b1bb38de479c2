#pragma once
// Value types that flow between modules (DESIGN.md "Data flow"). Plain structs, SI units.
// Frames: local level ENU; body x = right (transversal), y = forward, z = up; azimuth A
// clockwise from north, so v_e = v sinA cos(pitch), v_n = v cosA cos(pitch).
// t_s is scenario time [s] since the scenario start (GPS time = start + t_s).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sumonav/core/geodesy.hpp"

namespace sumonav {

/// One vehicle's state as the traffic simulation reports it at its step, in the network's
/// projected frame (metres) plus geodetic position.
struct VehicleState {
  double t_s = 0.0;
  std::string vehicle_id;
  double x_m = 0.0;          ///< network x (east-ish) [m]
  double y_m = 0.0;          ///< network y (north-ish) [m]
  double z_m = 0.0;          ///< network z [m]
  Geodetic position;         ///< from the network's projection; NaN from a source told skip_geodetic()
  double speed_mps = 0.0;    ///< along the lane [m/s]
  double accel_mps2 = 0.0;   ///< along the lane [m/s^2]
  double heading_rad = 0.0;  ///< clockwise from north [rad]
  double slope_rad = 0.0;    ///< road slope, positive uphill [rad]
  std::string edge_id;
  int lane_index = 0;
};

/// Exact kinematic truth at the IMU rate; self-consistent (its rates and forces integrate to
/// its positions).
struct TruthSample {
  double t_s = 0.0;
  Geodetic position;                                ///< WGS84
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();  ///< [m/s]
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double azimuth_rad = 0.0;                          ///< clockwise from north, [0, 2pi)
  Eigen::Vector3d w_ib_b = Eigen::Vector3d::Zero();  ///< inertial angular rate, body [rad/s]
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();     ///< specific force, body [m/s^2]
  double forward_speed_mps = 0.0;                    ///< along body y [m/s]
};

/// One IMU output: angular rate and specific force in the body frame, and the unit's own
/// temperature reading (most MEMS IMUs report one, the ADIS16405's TEMP_OUT among them).
struct ImuSample {
  double t_s = 0.0;
  Eigen::Vector3d w_ib_b = Eigen::Vector3d::Zero();          ///< [rad/s]
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();             ///< [m/s^2]
  double temp_c = std::numeric_limits<double>::quiet_NaN();  ///< reported temperature [degC]; NaN: none
};

/// One odometer output: forward speed from wheel pulses.
struct OdoSample {
  double t_s = 0.0;
  double speed_mps = 0.0;
};

/// GNSS constellation a satellite belongs to (core/gnss_system.hpp: names, RINEX letters,
/// indices). The order is the order of outputs: GPS first.
enum class GnssSystem : std::uint8_t { gps, galileo, beidou, glonass, qzss };

/// How a satellite's signal reaches the antenna.
enum class SignalPath : std::uint8_t {
  los,   ///< direct line of sight
  nlos,  ///< only a facade reflection is received (extra path delay)
};

/// Why a satellite above the horizon gives no measurement at an epoch.
enum class NotReceivedReason : std::uint8_t {
  below_mask,  ///< elevation under the receiver's mask
  blocked,     ///< a building blocks the direct path and no reflection is usable
  weak,        ///< received, but C/N0 under the tracking threshold
  no_signal,   ///< antenna inside a building, a tunnel or a no-signal zone
  outage,      ///< removed by the scenario's outage schedule
};

/// One satellite's measurements at one epoch, with what the receiver knows of the satellite
/// (broadcast position and clock, model delays) and the true errors, which the simulator
/// knows exactly.
struct GnssSatObservation {
  GnssSystem system = GnssSystem::gps;
  int prn = 0;
  int frequency_channel = 0;  ///< GLONASS FDMA channel k (-7..+6); 0 for the CDMA systems
  double pseudorange_m = 0.0;
  double pseudorange_rate_mps = 0.0;
  double cn0_dbhz = 0.0;
  double elevation_rad = 0.0;
  double azimuth_rad = 0.0;                              ///< clockwise from north
  Eigen::Vector3d r_sat_ecef = Eigen::Vector3d::Zero();  ///< at transmit time, ECEF of that time [m]
  Eigen::Vector3d v_sat_ecef = Eigen::Vector3d::Zero();  ///< [m/s]
  double sat_clock_m = 0.0;                              ///< broadcast satellite clock correction c*dt_sv (L1) [m]
  double sat_clock_drift_mps = 0.0;                      ///< its rate [m/s]
  double iono_model_m = 0.0;                             ///< broadcast (Klobuchar) delay the receiver applies [m]
  double tropo_model_m = 0.0;                            ///< troposphere model delay the receiver applies [m]
  double sigma_m = 1.0;                                  ///< the receiver's own 1-sigma estimate of the code error [m]
  double sigma_rate_mps = 0.1;                           ///< and of the rate error [m/s]
  SignalPath path = SignalPath::los;
  double nlos_delay_m = 0.0;  ///< extra path length of the reflection (0 for LOS) [m]
  /// pseudorange - (true geometric range + c*(dt_rx + isb_S) - sat_clock_m + iono_model_m +
  /// tropo_model_m): everything a receiver that knows its clock (and the inter-system bias
  /// of this satellite's system, GnssEpoch::true_inter_system_bias_m) cannot model [m].
  double true_error_m = 0.0;
  /// pseudorange_rate - (true range rate + clock drift - sat clock drift) [m/s].
  double true_rate_error_mps = 0.0;
};

/// A satellite above the horizon that gave no measurement, and why.
struct GnssSatMissing {
  GnssSystem system = GnssSystem::gps;
  int prn = 0;
  double elevation_rad = 0.0;
  double azimuth_rad = 0.0;
  NotReceivedReason reason = NotReceivedReason::blocked;
};

/// Receiver position/velocity fix (weighted least squares), valid with three satellites
/// more than the systems they belong to (one clock per system).
struct GnssFix {
  bool valid = false;
  Geodetic position;
  Eigen::Vector3d v_enu = Eigen::Vector3d::Zero();
  bool velocity_valid = false;
  double clock_bias_m = 0.0;
  double clock_drift_mps = 0.0;
  double gdop = 0.0;
  double pdop = 0.0;
  double hdop = 0.0;
  double vdop = 0.0;
  double tdop = 0.0;
  double sigma_east_m = 0.0;  ///< accuracy estimates from the weights and the geometry
  double sigma_north_m = 0.0;
  double sigma_up_m = 0.0;
  double sigma_v_mps = 0.0;  ///< horizontal velocity, per axis
  double rms_residual_m = 0.0;
  int satellites_used = 0;  ///< 0 for a valid fix: not known (a log without the count)
  /// Systems whose pseudoranges the fix used: one receiver clock unknown each.
  int systems_used = 0;
  /// Satellites used per system, indexed by system_index (core/gnss_system.hpp).
  std::array<int, static_cast<std::size_t>(GnssSystem::qzss) + 1> satellites_per_system{};
  /// The receiver clock each system's pseudoranges carry, c (dt_r + isb_S), per system_index
  /// [m]; 0 for a system not used. clock_bias_m is the first used system's (GPS when used).
  std::array<double, static_cast<std::size_t>(GnssSystem::qzss) + 1> clock_bias_per_system_m{};
};

/// Everything the receiver outputs at one epoch, plus its true clock.
struct GnssEpoch {
  double t_s = 0.0;
  std::vector<GnssSatObservation> observations;  ///< received satellites (LOS or NLOS)
  std::vector<GnssSatMissing> missing;           ///< satellites above the horizon not received
  GnssFix fix;
  double true_clock_bias_m = 0.0;  ///< c * receiver clock bias [m]
  double true_clock_drift_mps = 0.0;
  /// c isb_S the receiver adds to system S's pseudoranges on top of true_clock_bias_m, per
  /// system_index [m]: its inter-system bias against GPS time (0 for GPS and for a system not
  /// tracked). true_error_m excludes it, as it excludes the clock.
  std::array<double, static_cast<std::size_t>(GnssSystem::qzss) + 1> true_inter_system_bias_m{};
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
