#include "sumonav/sensors/imu_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sumonav/core/errors.hpp"
#include "sumonav/sensors/ziggurat_normal.hpp"

namespace sumonav::sensors {
namespace {

// A coarse-grid process is sampled at least this many times per correlation time, so linear
// interpolation between grid points leaves its Allan deviation unchanged at cluster times
// above a fraction of that time (where it matters; below, white noise dominates by far).
constexpr double kSlowPointsPerTau = 20.0;
constexpr double kRandomWalkGridS = 1.0;  // coarse step of the rate random walk [s]

Eigen::Vector3d draw3(RngStream& rng, double sigma) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = sigma * rng.normal();
  return v;
}

// Per-sample white noise: the ziggurat sampler, several times faster than rng.normal().
Eigen::Vector3d white3(RngStream& rng, double sigma) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = sigma * ziggurat_normal(rng);
  return v;
}

// Fixed draw order: changing it changes every unit of every existing scenario.
TriadRealisation draw_triad(const InertialTriadSpec& spec, RngStream& rng) {
  TriadRealisation r;
  r.turn_on_bias = draw3(rng, spec.turn_on_bias_sigma);
  r.scale_factor = draw3(rng, spec.scale_factor_sigma);
  r.asymmetry = draw3(rng, spec.scale_factor_asymmetry_sigma);
  r.quadratic = draw3(rng, spec.nonlinearity_quadratic_sigma) / spec.range;
  r.misalignment.setIdentity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j) r.misalignment(i, j) = spec.misalignment_sigma * rng.normal();
    }
  }
  r.bias_temp_coeff = draw3(rng, spec.bias_temp_coeff_sigma);
  r.scale_factor_temp_coeff = draw3(rng, spec.scale_factor_temp_coeff_sigma);
  return r;
}

// Round to the nearest integer (ties to even), as std::nearbyint in the default rounding mode,
// but inline: baseline x86-64 has no rounding instruction, so nearbyint is a library call per
// axis. Adding and subtracting 1.5 * 2^52 leaves no fraction bits; exact for |v| < 2^51, and
// beyond that v is already whole.
double round_to_integer(double v) {
  constexpr double kShift = 0x1.8p52;
  if (!(std::abs(v) < 0x1.0p51)) return v;
  return (v + kShift) - kShift;
}

// Sensing model of one triad, without noise and bias: misalignment, then per axis linear,
// asymmetric and quadratic scale factor; then bias and noise are added, and the result clamped
// and quantised.
Eigen::Vector3d triad_output(const TriadRealisation& r, const Eigen::Vector3d& x, const Eigen::Vector3d& scale_factor,
                             const Eigen::Vector3d& bias, const Eigen::Vector3d& noise, double range, double lsb,
                             double inv_lsb, bool& saturated) {
  const Eigen::Vector3d xm = r.misalignment * x;
  Eigen::Vector3d y;
  saturated = false;
  for (int i = 0; i < 3; ++i) {
    const double v = xm[i];
    double out =
        (1.0 + scale_factor[i]) * v + r.asymmetry[i] * std::abs(v) + r.quadratic[i] * v * v + bias[i] + noise[i];
    if (out > range) {
      out = range;
      saturated = true;
    } else if (out < -range) {
      out = -range;
      saturated = true;
    }
    if (lsb > 0.0) out = lsb * round_to_integer(out * inv_lsb);
    y[i] = out;
  }
  return y;
}

std::string time_message(std::uint64_t index, double t_s, double expected_s) {
  std::ostringstream s;
  s.precision(12);
  s << "truth sample " << index << " has t_s = " << t_s << ", expected " << expected_s
    << " (samples must come at exactly the IMU rate)";
  return s.str();
}

}  // namespace

namespace {
// A stream of its own for the temperature reading, keyed off the model's stream without
// consuming it (a copy's first output, hashed with the component's name).
RngStream temperature_stream(RngStream rng) { return RngStream(rng.next_u64() ^ hash_name("imu temperature reading")); }
}  // namespace

ImuModel::ImuModel(const ImuConfig& config, RngStream rng)
    : config_(config), rng_(rng), temp_rng_(temperature_stream(rng)) {
  validate(config_, "imu");
  dt_s_ = 1.0 / config_.rate_hz;
  realisation_.gyro = draw_triad(config_.gyro, rng_);
  realisation_.accel = draw_triad(config_.accel, rng_);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      realisation_.gyro_g_sensitivity(i, j) = config_.gyro_g_sensitivity_sigma * rng_.normal();
    }
  }
  // Switched-off sources were drawn all the same (the stream stays the one of all sources on);
  // they are removed from what acts.
  const ImuErrorSwitches& on = config_.errors;
  for (TriadRealisation* r : {&realisation_.gyro, &realisation_.accel}) {
    if (!on.turn_on) r->turn_on_bias.setZero();
    if (!on.scale_factor) {
      r->scale_factor.setZero();
      r->asymmetry.setZero();
      r->quadratic.setZero();
    }
    if (!on.misalignment) r->misalignment.setIdentity();
    if (!on.temperature) {
      r->bias_temp_coeff.setZero();
      r->scale_factor_temp_coeff.setZero();
    }
  }
  if (!on.g_sensitivity) realisation_.gyro_g_sensitivity.setZero();
  slow_gain_ = on.bias_instability ? 1.0 : 0.0;
  init_triad(config_.gyro, gyro_);
  init_triad(config_.accel, accel_);
  if (!on.quantisation) {
    for (TriadState* t : {&gyro_, &accel_}) {
      t->lsb = 0.0;
      t->inv_lsb = 0.0;
    }
  }
  temp_delta_c_ = config_.temperature.final_c - config_.temperature.start_c;
  temp_decay_ = std::exp(-dt_s_ / config_.temperature.warmup_tau_s);
}

void ImuModel::init_triad(const InertialTriadSpec& spec, TriadState& state) {
  state.white_sigma = spec.white_noise_density / std::sqrt(dt_s_);
  state.range = spec.range;
  state.lsb = spec.quantisation;
  state.inv_lsb = spec.quantisation > 0.0 ? 1.0 / spec.quantisation : 0.0;
  state.slow_count = 0;
  auto add_gm = [&](double sigma, double tau_s) {
    if (sigma == 0.0) return;
    SlowProcess& p = state.slow[state.slow_count++];
    p.interval = std::max(1, static_cast<int>(std::floor(tau_s / (kSlowPointsPerTau * dt_s_))));
    for (int i = 0; i < 3; ++i) {
      p.gm[static_cast<std::size_t>(i)] = GaussMarkov(sigma, tau_s, p.interval * dt_s_);
      p.gm[static_cast<std::size_t>(i)].start(rng_);
      p.base[i] = p.gm[static_cast<std::size_t>(i)].value();
    }
    for (int i = 0; i < 3; ++i) p.next[i] = p.gm[static_cast<std::size_t>(i)].step(rng_);
    p.increment = (p.next - p.base) / static_cast<double>(p.interval);
  };
  const FlickerTerms flicker =
      flicker_terms(spec.bias_instability, spec.bias_instability_tau_min_s, spec.bias_instability_tau_max_s);
  for (int k = 0; k < flicker.count; ++k) {
    const GaussMarkovTerm& t = flicker.terms[static_cast<std::size_t>(k)];
    add_gm(t.sigma, t.tau_s);
  }
  add_gm(spec.bias_gm_sigma, spec.bias_gm_tau_s);
  if (spec.rate_random_walk > 0.0) {
    SlowProcess& p = state.slow[state.slow_count++];
    p.random_walk = true;
    p.interval = std::max(1, static_cast<int>(std::lround(kRandomWalkGridS / dt_s_)));
    p.walk_step_sigma = spec.rate_random_walk * std::sqrt(p.interval * dt_s_);
    p.base.setZero();  // the walk starts at 0: its initial value is part of the turn-on bias
    for (int i = 0; i < 3; ++i) p.next[i] = p.walk_step_sigma * rng_.normal();
    p.increment = (p.next - p.base) / static_cast<double>(p.interval);
  }
  resum_slow(state);
}

void ImuModel::resum_slow(TriadState& state) {
  state.slow_value.setZero();
  state.slow_increment.setZero();
  state.countdown = std::numeric_limits<int>::max();
  for (std::size_t k = 0; k < state.slow_count; ++k) {
    const SlowProcess& p = state.slow[k];
    state.slow_value += p.base + p.increment * static_cast<double>(p.count);
    state.slow_increment += p.increment;
    state.countdown = std::min(state.countdown, p.interval - p.count);
  }
  state.span = state.countdown;
}

void ImuModel::advance_slow(TriadState& state) {
  if (state.slow_count == 0) return;
  if (--state.countdown > 0) {
    state.slow_value += state.slow_increment;
    return;
  }
  for (std::size_t k = 0; k < state.slow_count; ++k) {
    SlowProcess& p = state.slow[k];
    p.count += state.span;
    if (p.count < p.interval) continue;
    p.count = 0;
    p.base = p.next;
    for (int i = 0; i < 3; ++i) {
      p.next[i] =
          p.random_walk ? p.base[i] + p.walk_step_sigma * rng_.normal() : p.gm[static_cast<std::size_t>(i)].step(rng_);
    }
    p.increment = (p.next - p.base) / static_cast<double>(p.interval);
  }
  // Recomputed from the grid values, so rounding in the increments never accumulates.
  resum_slow(state);
}

ImuSample ImuModel::measure(const TruthSample& truth) {
  if (!std::isfinite(truth.t_s) || !truth.w_ib_b.allFinite() || !truth.f_b.allFinite()) {
    throw DataError("imu", "truth sample " + std::to_string(samples_) + " is not finite");
  }
  if (started_) {
    const double expected = last_t_s_ + dt_s_;
    if (std::abs(truth.t_s - expected) > 1e-3 * dt_s_) {
      throw DataError("imu", time_message(samples_, truth.t_s, expected));
    }
  }
  started_ = true;
  last_t_s_ = truth.t_s;
  ++samples_;

  const double temp_rise_c = temp_delta_c_ * (1.0 - temp_remaining_);
  const TriadRealisation& rg = realisation_.gyro;
  const TriadRealisation& ra = realisation_.accel;

  // slow_gain_ is 1 or 0: a product by 1 is exact, so all sources on give the unswitched sums.
  const Eigen::Vector3d gyro_bias = rg.turn_on_bias + slow_gain_ * gyro_.slow_value.matrix() +
                                    rg.bias_temp_coeff * temp_rise_c + realisation_.gyro_g_sensitivity * truth.f_b;
  const Eigen::Vector3d accel_bias =
      ra.turn_on_bias + slow_gain_ * accel_.slow_value.matrix() + ra.bias_temp_coeff * temp_rise_c;
  const Eigen::Vector3d gyro_sf = rg.scale_factor + rg.scale_factor_temp_coeff * temp_rise_c;
  const Eigen::Vector3d accel_sf = ra.scale_factor + ra.scale_factor_temp_coeff * temp_rise_c;
  Eigen::Vector3d gyro_noise = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_noise = Eigen::Vector3d::Zero();
  if (gyro_.white_sigma > 0.0) gyro_noise = white3(rng_, gyro_.white_sigma);
  if (accel_.white_sigma > 0.0) accel_noise = white3(rng_, accel_.white_sigma);
  if (!config_.errors.arw) gyro_noise.setZero();
  if (!config_.errors.vrw) accel_noise.setZero();

  ImuSample out;
  out.t_s = truth.t_s;
  out.w_ib_b = triad_output(rg, truth.w_ib_b, gyro_sf, gyro_bias, gyro_noise, gyro_.range, gyro_.lsb, gyro_.inv_lsb,
                            error_.gyro_saturated);
  out.f_b = triad_output(ra, truth.f_b, accel_sf, accel_bias, accel_noise, accel_.range, accel_.lsb, accel_.inv_lsb,
                         error_.accel_saturated);

  error_.t_s = truth.t_s;
  error_.w_ib_b_error = out.w_ib_b - truth.w_ib_b;
  error_.f_b_error = out.f_b - truth.f_b;
  error_.gyro_bias = gyro_bias;
  error_.accel_bias = accel_bias;
  error_.gyro_scale_factor = gyro_sf;
  error_.accel_scale_factor = accel_sf;
  error_.temperature_c = config_.temperature.start_c + temp_rise_c;
  const TemperatureSensorSpec& ts = config_.temperature_sensor;
  double reading_c = error_.temperature_c;
  if (ts.noise_c > 0.0) reading_c += ts.noise_c * temp_rng_.normal();
  out.temp_c = ts.resolution_c > 0.0 ? ts.resolution_c * std::round(reading_c / ts.resolution_c) : reading_c;

  advance_slow(gyro_);
  advance_slow(accel_);
  temp_remaining_ *= temp_decay_;
  return out;
}

}  // namespace sumonav::sensors
