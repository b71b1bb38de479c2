#pragma once
// The navigation filters' process models derived from the simulated sensors' error models, so
// that a filter's model matches the sensors a scenario configures (docs/kalman.md, "Tuning
// from the sensor model", has the table). One rule for every method: KF and KF-PCI share these
// filters. A scenario's nav.lc2d / nav.tc3d sections override single fields afterwards, for
// model-mismatch studies (the report then says the model was changed).
//
// Vertical gyro (the only gyro the 2D filter uses; the 3D filter's is the same axis):
//   random constant  sigma_c^2  = turn_on^2 + (g_sensitivity * g)^2     (level: f_z = g)
//   Gauss-Markov     sigma_gm^2 = (instability / 0.664)^2 + (temp_coeff * |T_final - T_start|)^2
//                                 + (g_sensitivity * kManoeuvreSpecificForce)^2
//                    tau_gm     = the variance-weighted mean of sqrt(tau_min tau_max) (the
//                                 instability's Allan band), the warm-up time constant and
//                                 kManoeuvreTau_s
//   white noise      ARW^2 + quantisation^2 / (12 f_imu)
// Odometer: white speed noise = (2 pi r f_odo / ticks)^2 / 12 + noise^2 per sample, at the
// odometer rate; the TC filter's scale error sigma^2 = scale^2 + drift^2 (its correlation time
// stays Tc3dConfig's: the run-to-run part is constant); the TC pitch window N, the shortest
// (3..32) whose speed slope noise white sqrt(12 / (N (N^2 - 1))) / T_odo is within the forward
// accelerometer's Gauss-Markov sigma.
// Accelerometers (TC, forward and transversal) follow the gyro's rules with their own terms.
// Receiver (TC, multi-system only): each further system's inter-system bias starts with
// sigma = c * inter_system_bias_sigma (the receiver draws it from N(0, that sigma) per vehicle,
// at least 1 mm); it is constant over a run, so its random walk keeps Tc3dConfig's small PSD.

#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/nav/tc3d_filter.hpp"
#include "sumonav/sensors/config_field.hpp"
#include "sumonav/sensors/gnss_config.hpp"
#include "sumonav/sensors/imu_config.hpp"
#include "sumonav/sensors/odometer_config.hpp"

namespace sumonav::sim {

/// The horizontal specific force of ordinary driving that g-sensitivity turns into a varying
/// bias [m/s^2], and the correlation time of manoeuvres [s].
inline constexpr double kManoeuvreSpecificForce_mps2 = 2.0;
inline constexpr double kManoeuvreTau_s = 10.0;

/// The LC 2D filter for these sensors: Lc2dConfig's defaults with the gyro and odometer terms
/// derived as above (the default model, GyroBiasModel::constant_plus_gm).
nav::Lc2dConfig lc2d_tuning(const sensors::ImuConfig& imu, const sensors::OdometerConfig& odo);

/// The TC 3D filter for these sensors: Tc3dConfig's defaults with the gyro, accelerometer and
/// odometer terms derived as above (its gyro bias is one Gauss-Markov state whose estimate is
/// held: P0 from the random constant, steady state from the Gauss-Markov part) and, when the
/// receiver is known (a simulated one), the inter-system biases' initial sigma from its
/// (isb_sigma_m); without one (a replay of a real receiver's log, whose biases nobody drew)
/// Tc3dConfig's wide default stays.
nav::Tc3dConfig tc3d_tuning(const sensors::ImuConfig& imu, const sensors::OdometerConfig& odo,
                            const sensors::GnssConfig* receiver = nullptr);

/// The receiver's inter-system bias sigma in metres: c * inter_system_bias_sigma_s, at least
/// 1 mm (the filter needs a positive prior) [m].
double isb_sigma_m(const sensors::GnssConfig& receiver);

using Lc2dFilterField = sensors::ConfigField<nav::Lc2dConfig>;
using Tc3dFilterField = sensors::ConfigField<nav::Tc3dConfig>;

/// Every field a scenario's nav.lc2d section may set (numbers; gyro_bias_model is a name),
/// with user keys and units ("gyro.arw_deg_rt_h", "gyro.bias_gm_sigma_deg_h", ...).
const std::vector<Lc2dFilterField>& lc2d_filter_fields();
/// Every field a scenario's nav.tc3d section may set.
const std::vector<Tc3dFilterField>& tc3d_filter_fields();

}  // namespace sumonav::sim
