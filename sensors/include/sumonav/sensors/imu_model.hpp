#pragma once
// Synthetic strapdown IMU: turns exact truth (TruthSample: w_ib_b [rad/s], f_b [m/s^2], body
// x right, y forward, z up) into what a real unit of the configured class would output, and
// reports each sample's true error. Model and discretisation: docs/sensors.md. Per triad, axis i:
//
//   x_m = M x                                   (M = I + misalignment, drawn once)
//   y_i = (1 + s_i + k_s,i dT) x_m,i + a_i |x_m,i| + q_i x_m,i^2 + b_i(t) + n_i
//   b_i = b_on,i + b_flicker,i(t) + b_gm,i(t) + b_rrw,i(t) + k_b,i dT  (+ (G f_b)_i for gyros)
//   output = quantise(clamp(y, +-range))
//   temperature reading = round(T(t) + n_T, resolution)
//
// with dT = T(t) - T_start along the warm-up profile and n_i white noise of density N (sample
// sigma N / sqrt(dt)). ImuConfig::errors switches sources off after their draws. One call
// per truth sample, at exactly the configured rate; no heap allocation per sample.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

#include "sumonav/core/rng.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sensors/bias_instability.hpp"
#include "sumonav/sensors/gauss_markov.hpp"
#include "sumonav/sensors/imu_config.hpp"

namespace sumonav::sensors {

/// One unit's constants, drawn from the config's sigmas at construction (u: rad/s or m/s^2).
struct TriadRealisation {
  Eigen::Vector3d turn_on_bias = Eigen::Vector3d::Zero();             ///< b_on [u]
  Eigen::Vector3d scale_factor = Eigen::Vector3d::Zero();             ///< s [1]
  Eigen::Vector3d asymmetry = Eigen::Vector3d::Zero();                ///< a [1]
  Eigen::Vector3d quadratic = Eigen::Vector3d::Zero();                ///< q [1/u]
  Eigen::Matrix3d misalignment = Eigen::Matrix3d::Identity();         ///< M = I + off-diagonal angles
  Eigen::Vector3d bias_temp_coeff = Eigen::Vector3d::Zero();          ///< k_b [u/K]
  Eigen::Vector3d scale_factor_temp_coeff = Eigen::Vector3d::Zero();  ///< k_s [1/K]
};

struct ImuRealisation {
  TriadRealisation gyro;
  TriadRealisation accel;
  Eigen::Matrix3d gyro_g_sensitivity = Eigen::Matrix3d::Zero();  ///< G [(rad/s)/(m/s^2)]
};

/// The true error of the last output: what a filter would have to estimate.
struct ImuTrueError {
  double t_s = 0.0;
  Eigen::Vector3d w_ib_b_error = Eigen::Vector3d::Zero();  ///< measured - truth [rad/s]
  Eigen::Vector3d f_b_error = Eigen::Vector3d::Zero();     ///< measured - truth [m/s^2]
  /// Additive gyro bias now: turn-on + in-run (flicker, GM, random walk) + temperature +
  /// g-sensitivity [rad/s]. The rest of the error is scale factor, nonlinearity, misalignment,
  /// white noise, saturation and quantisation.
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();          ///< same, without g-sensitivity [m/s^2]
  Eigen::Vector3d gyro_scale_factor = Eigen::Vector3d::Zero();   ///< s + k_s dT now [1]
  Eigen::Vector3d accel_scale_factor = Eigen::Vector3d::Zero();  ///< [1]
  double temperature_c = 0.0;                                    ///< sensor temperature now [degC]
  bool gyro_saturated = false;                                   ///< some gyro axis hit its range
  bool accel_saturated = false;
};

class ImuModel {
 public:
  /// Validates `config` (ConfigError, where "imu") and draws the unit's constants from `rng`,
  /// which the model then owns.
  ImuModel(const ImuConfig& config, RngStream rng);

  /// The output for one truth sample. The first call fixes the time origin; every later
  /// sample must come 1 / rate_hz after the previous one (within 1e-3 of a step), otherwise
  /// DataError. Non-finite truth is a DataError too.
  ImuSample measure(const TruthSample& truth);

  /// True error of the last measure() output.
  const ImuTrueError& last_error() const noexcept { return error_; }
  /// The unit's constants as they act: drawn, then those of switched-off sources zeroed
  /// (misalignment: the identity).
  const ImuRealisation& realisation() const noexcept { return realisation_; }
  const ImuConfig& config() const noexcept { return config_; }

 private:
  // A slowly varying bias process evaluated on a coarse grid of `interval` samples and
  // linearly interpolated in between, so that processes with long correlation times cost a
  // random draw per axis every `interval` samples instead of every sample.
  struct SlowProcess {
    std::array<GaussMarkov, 3> gm{};  // used when !random_walk
    bool random_walk = false;
    double walk_step_sigma = 0.0;                       // random walk: sigma of one coarse step [u]
    int interval = 1;                                   // coarse step, in samples
    int count = 0;                                      // samples since the last coarse point
    Eigen::Array3d base = Eigen::Array3d::Zero();       // value at the last coarse point [u]
    Eigen::Array3d next = Eigen::Array3d::Zero();       // value at the next coarse point
    Eigen::Array3d increment = Eigen::Array3d::Zero();  // per sample
  };
  // Flicker terms, the extra GM and the random walk.
  static constexpr std::size_t kMaxSlow = static_cast<std::size_t>(kMaxFlickerTerms) + 2;

  struct TriadState {
    std::array<SlowProcess, kMaxSlow> slow{};
    std::size_t slow_count = 0;
    // The sum of the slow processes is piecewise linear too: it is advanced by one addition
    // per sample and recomputed from the processes whenever one reaches a coarse point.
    Eigen::Array3d slow_value = Eigen::Array3d::Zero();
    Eigen::Array3d slow_increment = Eigen::Array3d::Zero();
    int countdown = 0;         // samples until the next coarse point of any process
    int span = 0;              // samples between the last two such events
    double white_sigma = 0.0;  // per sample [u]
    double range = 0.0;
    double lsb = 0.0;
    double inv_lsb = 0.0;
  };

  void init_triad(const InertialTriadSpec& spec, TriadState& state);
  void advance_slow(TriadState& state);
  static void resum_slow(TriadState& state);

  ImuConfig config_;
  RngStream rng_;
  RngStream temp_rng_;  // the temperature reading's noise, apart so the inertial draws stay as they were
  ImuRealisation realisation_;
  TriadState gyro_;
  TriadState accel_;
  double dt_s_ = 0.0;
  double slow_gain_ = 1.0;       // 1, or 0 with the in-run biases switched off
  double temp_delta_c_ = 0.0;    // T_final - T_start
  double temp_decay_ = 0.0;      // exp(-dt / tau) per sample
  double temp_remaining_ = 1.0;  // exp(-t / tau)
  bool started_ = false;
  double last_t_s_ = 0.0;
  std::uint64_t samples_ = 0;
  ImuTrueError error_;
};

}  // namespace sumonav::sensors
