// Loosely coupled KF-PCI (docs/lc2d.md, "KF-PCI").

#include "sumonav/nav/lc2d_kf_pci.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::nav {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

double wrap_pi(double a) { return std::remainder(a, kTwoPi); }

// Closed-form integral of a Gauss-Markov conditional mean x0 exp(-t / tau) over [0, t].
double gm_integral(double x0, double tau_s, double t_s) { return x0 * tau_s * -std::expm1(-t_s / tau_s); }
}  // namespace

std::string to_string(LcPciInput input) {
  switch (input) {
    case LcPciInput::kf_azimuth_correction:
      return "kf_azimuth_correction";
    case LcPciInput::gyro_rate:
      return "gyro_rate";
    case LcPciInput::forward_speed:
      return "forward_speed";
    case LcPciInput::time_since_outage:
      return "time_since_outage";
    case LcPciInput::bias_integral:
      return "bias_integral";
    case LcPciInput::heading_change:
      return "heading_change";
    case LcPciInput::abs_heading_change:
      return "abs_heading_change";
    case LcPciInput::imu_temperature:
      return "imu_temperature";
    case LcPciInput::temperature_change:
      return "temperature_change";
    case LcPciInput::temperature_integral:
      return "temperature_integral";
  }
  return "unknown";
}

const std::vector<LcPciInput>& all_lc_pci_inputs() {
  static const std::vector<LcPciInput> all = {LcPciInput::kf_azimuth_correction, LcPciInput::gyro_rate,
                                              LcPciInput::forward_speed,         LcPciInput::time_since_outage,
                                              LcPciInput::bias_integral,         LcPciInput::heading_change,
                                              LcPciInput::abs_heading_change,    LcPciInput::imu_temperature,
                                              LcPciInput::temperature_change,    LcPciInput::temperature_integral};
  return all;
}

LcPciInput parse_lc_pci_input(const std::string& text, const std::string& where) {
  std::string known;
  for (LcPciInput v : all_lc_pci_inputs()) {
    if (text == to_string(v)) return v;
    known += (known.empty() ? "" : ", ") + to_string(v);
  }
  throw ConfigError(where, "unknown PCI input '" + text + "'; known: " + known);
}

std::string to_string(LcPciTarget target) {
  switch (target) {
    case LcPciTarget::posterior_residual:
      return "posterior_residual";
    case LcPciTarget::prior_residual:
      return "prior_residual";
    case LcPciTarget::pseudo_outage:
      return "pseudo_outage";
  }
  return "unknown";
}

LcPciTarget parse_lc_pci_target(const std::string& text, const std::string& where) {
  for (LcPciTarget v : {LcPciTarget::posterior_residual, LcPciTarget::prior_residual, LcPciTarget::pseudo_outage}) {
    if (text == to_string(v)) return v;
  }
  throw ConfigError(where,
                    "unknown PCI target '" + text + "'; known: posterior_residual, prior_residual, pseudo_outage");
}

std::string to_string(PseudoOutageReference reference) {
  return reference == PseudoOutageReference::posterior ? "posterior" : "course";
}

void validate(const PciAidingConfig& c) {
  pci::validate(c.fit);
  if (c.inputs.empty()) throw ConfigError("pci.inputs", "at least one input is required");
  auto positive = [](double v, const std::string& field) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw ConfigError("pci." + field, "must be finite and > 0, got " + format_number(v));
    }
  };
  positive(c.window_s, "window_s");
  positive(c.sample_interval_s, "sample_interval_s");
  positive(c.refit_period_s, "refit_period_s");
  if (!(std::isfinite(c.min_speed_mps) && c.min_speed_mps >= 0.0)) {
    throw ConfigError("pci.min_speed_mps", "must be finite and >= 0, got " + format_number(c.min_speed_mps));
  }
  if (!(std::isfinite(c.min_training_s) && c.min_training_s >= 0.0 && c.min_training_s <= c.window_s)) {
    throw ConfigError("pci.min_training_s", "must be in [0, window_s], got " + format_number(c.min_training_s));
  }
  if (!(std::isfinite(c.validation_s) && c.validation_s >= 0.0 && c.validation_s < c.window_s)) {
    throw ConfigError("pci.validation_s", "must be in [0, window_s), got " + format_number(c.validation_s));
  }
  if (!(std::isfinite(c.validation_max_ratio) && c.validation_max_ratio > 0.0)) {
    throw ConfigError("pci.validation_max_ratio",
                      "must be finite and > 0, got " + format_number(c.validation_max_ratio));
  }
  if (c.target == LcPciTarget::pseudo_outage) {
    positive(c.pseudo_outage.every_s, "pseudo_outage.every_s");
    if (!(std::isfinite(c.pseudo_outage.horizon_s) && c.pseudo_outage.horizon_s > 0.0)) {
      throw ConfigError("pci.pseudo_outage.horizon_s",
                        "must be finite and > 0 with the pseudo_outage target (no outage length to take it from), "
                        "got " +
                            format_number(c.pseudo_outage.horizon_s));
    }
    // Every epoch of window + horizon is kept per vehicle, and every shadow of the window is
    // a segment of the record fitted: both bounded to an hour.
    if (c.pseudo_outage.horizon_s > 3600.0) {
      throw ConfigError("pci.pseudo_outage.horizon_s",
                        "must be <= 3600 s, got " + format_number(c.pseudo_outage.horizon_s));
    }
    if (c.window_s > 3600.0) {
      throw ConfigError("pci.window_s",
                        "must be <= 3600 s with the pseudo_outage target, got " + format_number(c.window_s));
    }
  }
}

double pseudo_outage_azimuth_error(double tau_s, double b_const_radps, double b_gm_radps, double gm_tau_s,
                                   double acs_change_rad) {
  return b_const_radps * tau_s + gm_integral(b_gm_radps, gm_tau_s, tau_s) - acs_change_rad;
}

Lc2dKfPci::Lc2dKfPci(const Lc2dConfig& kf_config, const PciAidingConfig& pci_config)
    : pci_config_(pci_config), kf_(kf_config) {
  validate(pci_config_);
  channels_ = static_cast<int>(pci_config_.inputs.size());
  pseudo_ = pci_config_.target == LcPciTarget::pseudo_outage;
  for (const LcPciInput in : pci_config_.inputs) {
    follow_heading_ = follow_heading_ || in == LcPciInput::heading_change;
    follow_turn_ = follow_turn_ || in == LcPciInput::abs_heading_change;
    follow_temperature_ = follow_temperature_ || in == LcPciInput::imu_temperature ||
                          in == LcPciInput::temperature_change || in == LcPciInput::temperature_integral;
  }
  const double interval = pci_config_.sample_interval_s;
  if (pseudo_) {
    const double span = pci_config_.window_s + pci_config_.pseudo_outage.horizon_s;
    const auto rows =
        static_cast<std::size_t>(std::ceil(span / interval)) + static_cast<std::size_t>(pci_config_.fit.max_lag) + 2;
    epochs_.assign(rows, EpochRow{});
    epoch_x_.assign(rows * static_cast<std::size_t>(channels_), 0.0);
  } else {
    capacity_ = static_cast<std::size_t>(std::ceil(pci_config_.window_s / interval)) + 1;
    ring_t_.assign(capacity_, 0.0);
    ring_y_.assign(capacity_, 0.0);
    ring_x_.assign(capacity_ * static_cast<std::size_t>(channels_), 0.0);
  }
  input_buffer_ = Eigen::VectorXd::Zero(channels_);
}

std::size_t Lc2dKfPci::training_samples() const noexcept { return pseudo_ ? epoch_count_ : count_; }
std::size_t Lc2dKfPci::training_capacity() const noexcept { return pseudo_ ? epochs_.size() : capacity_; }

void Lc2dKfPci::initialize(const NavSolution& start, double speed_mps) {
  kf_.initialize(start, speed_mps);
  head_ = count_ = 0;
  epoch_head_ = epoch_count_ = 0;
  ++run_;
  last_shadow_t_s_ = -std::numeric_limits<double>::infinity();
  model_.reset();
  predictor_.reset();
  last_fit_t_s_ = -std::numeric_limits<double>::infinity();
  emptied_t_s_ = std::numeric_limits<double>::quiet_NaN();
  in_outage_ = pci_active_ = false;
  current_correction_ = 0.0;
  unwrapped_azimuth_rad_ = kf_.nominal().azimuth_rad;
  last_azimuth_rad_ = kf_.nominal().azimuth_rad;
  abs_turn_rad_ = 0.0;
  last_gyro_radps_ = kf_.corrected_gyro_radps();
  temp_c_ = std::numeric_limits<double>::quiet_NaN();
  temp_integral_cs_ = 0.0;
  temp_sum_c_ = 0.0;
  temp_count_ = 0;
  epoch_temp_c_ = std::numeric_limits<double>::quiet_NaN();
  last_epoch_ = start_now();
}

void Lc2dKfPci::on_odometer(const OdoSample& odo) { kf_.on_odometer(odo); }

void Lc2dKfPci::on_imu(const ImuSample& imu) {
  const double t0 = kf_.nominal().t_s;
  kf_.on_imu(imu);
  const double dt = kf_.nominal().t_s - t0;
  if (follow_heading_) {
    unwrapped_azimuth_rad_ += wrap_pi(kf_.nominal().azimuth_rad - last_azimuth_rad_);
    last_azimuth_rad_ = kf_.nominal().azimuth_rad;
  }
  if (follow_turn_) {
    const double gyro = kf_.corrected_gyro_radps();
    if (dt > 0.0) abs_turn_rad_ += 0.5 * (std::abs(last_gyro_radps_) + std::abs(gyro)) * dt;
    last_gyro_radps_ = gyro;
  }
  if (follow_temperature_) follow_temperature(imu, dt);
  if (pci_active_) pci_state_ = follow_kf_sensors(pci_state_, kf_);
}

void Lc2dKfPci::follow_temperature(const ImuSample& imu, double dt) {
  // A reading that goes missing (NaN) after others makes the integral NaN from then on; an IMU
  // that never reports one leaves the interval means NaN. Either gives no model with the
  // temperature inputs, and says so.
  if (dt > 0.0 && !std::isnan(temp_c_)) temp_integral_cs_ += 0.5 * (temp_c_ + imu.temp_c) * dt;
  temp_c_ = imu.temp_c;
  temp_sum_c_ += imu.temp_c;
  ++temp_count_;
}

Lc2dKfPci::PredictionStart Lc2dKfPci::start_now() const {
  PredictionStart p;
  p.t_s = kf_.nominal().t_s;
  p.unwrapped_azimuth_rad = unwrapped_azimuth_rad_;
  p.abs_turn_rad = abs_turn_rad_;
  p.bias_integral_rad = kf_.bias_integral_rad();
  p.acs_rad = kf_.accumulated_azimuth_correction_rad();
  p.temp_c = epoch_temp_c_;
  p.temp_integral_cs = temp_integral_cs_;
  return p;
}

void Lc2dKfPci::close_temperature_interval() {
  if (temp_count_ > 0) epoch_temp_c_ = temp_sum_c_ / static_cast<double>(temp_count_);
  temp_sum_c_ = 0.0;
  temp_count_ = 0;
}

void Lc2dKfPci::inputs_now(const PredictionStart& p, double* out) const {
  const double acs = kf_.accumulated_azimuth_correction_rad();
  const double bias_integral = kf_.bias_integral_rad();
  for (int i = 0; i < channels_; ++i) {
    double v = 0.0;
    switch (pci_config_.inputs[static_cast<std::size_t>(i)]) {
      case LcPciInput::kf_azimuth_correction:
        v = acs;
        break;
      case LcPciInput::gyro_rate:
        v = kf_.corrected_gyro_radps();
        break;
      case LcPciInput::forward_speed:
        v = kf_.corrected_speed_mps();
        break;
      case LcPciInput::time_since_outage:
        v = kf_.nominal().t_s - p.t_s;
        break;
      case LcPciInput::bias_integral:
        v = bias_integral;
        break;
      case LcPciInput::heading_change:
        // The corrections fed back since p are acs - bias integral changes: take them out.
        v = (unwrapped_azimuth_rad_ - p.unwrapped_azimuth_rad) - (acs - p.acs_rad) +
            (bias_integral - p.bias_integral_rad);
        break;
      case LcPciInput::abs_heading_change:
        v = abs_turn_rad_ - p.abs_turn_rad;
        break;
      case LcPciInput::imu_temperature:
        v = epoch_temp_c_;
        break;
      case LcPciInput::temperature_change:
        v = epoch_temp_c_ - p.temp_c;
        break;
      case LcPciInput::temperature_integral:
        v = (temp_integral_cs_ - p.temp_integral_cs) - p.temp_c * (kf_.nominal().t_s - p.t_s);
        break;
    }
    out[i] = v;
  }
}

double Lc2dKfPci::shadow_at(const EpochRow& s, const EpochRow& k, double* out) const {
  const Lc2dConfig& c = kf_.config();
  const double tau = k.t_s - s.t_s;
  // The shadow's bias removal over tau: what the KF would have integrated in an outage.
  const double bias_int = s.b_const_radps * tau + gm_integral(s.b_gm_radps, c.gyro_bias_gm_tau_s, tau);
  const double acs_change = k.acs_rad - s.acs_rad;
  const double error = bias_int - acs_change;
  for (int i = 0; i < channels_; ++i) {
    double v = 0.0;
    switch (pci_config_.inputs[static_cast<std::size_t>(i)]) {
      case LcPciInput::kf_azimuth_correction:
        v = s.acs_rad + bias_int;
        break;
      case LcPciInput::gyro_rate: {
        const double b_shadow = s.b_const_radps + s.b_gm_radps * std::exp(-tau / c.gyro_bias_gm_tau_s);
        v = k.gyro_radps + (k.b_const_radps + k.b_gm_radps) - b_shadow;
        break;
      }
      case LcPciInput::forward_speed: {
        const double odo_shadow = s.odo_error_mps + gm_integral(s.odo_accel_error_mps2, c.odo_accel_gm_tau_s, tau);
        v = k.speed_mps + k.odo_error_mps - odo_shadow;
        break;
      }
      case LcPciInput::time_since_outage:
        v = tau;
        break;
      case LcPciInput::bias_integral:
        v = s.bias_integral_rad + bias_int;
        break;
      case LcPciInput::heading_change:
        v = (k.unwrapped_azimuth_rad - s.unwrapped_azimuth_rad) - acs_change + bias_int;
        break;
      case LcPciInput::abs_heading_change:
        v = k.abs_turn_rad - s.abs_turn_rad;
        break;
      case LcPciInput::imu_temperature:
        v = k.temp_c;
        break;
      case LcPciInput::temperature_change:
        v = k.temp_c - s.temp_c;
        break;
      case LcPciInput::temperature_integral:
        v = (k.temp_integral_cs - s.temp_integral_cs) - s.temp_c * tau;
        break;
    }
    out[i] = v;
  }
  return error;
}

void Lc2dKfPci::push_training(double t_s, double y, const PredictionStart& p) {
  ring_t_[head_] = t_s;
  ring_y_[head_] = y;
  inputs_now(p, &ring_x_[head_ * static_cast<std::size_t>(channels_)]);
  head_ = (head_ + 1) % capacity_;
  if (count_ < capacity_) ++count_;
}

void Lc2dKfPci::push_epoch(double t_s, bool course_valid, double course_rad) {
  const std::size_t cap = epochs_.size();
  const std::size_t prev = (epoch_head_ + cap - 1) % cap;
  const bool first_of_run = epoch_count_ == 0 || epochs_[prev].run != run_;
  EpochRow& r = epochs_[epoch_head_];
  r.t_s = t_s;
  r.unwrapped_azimuth_rad = unwrapped_azimuth_rad_;
  r.abs_turn_rad = abs_turn_rad_;
  r.bias_integral_rad = kf_.bias_integral_rad();
  r.acs_rad = kf_.accumulated_azimuth_correction_rad();
  r.azimuth_rad = kf_.nominal().azimuth_rad;
  r.b_const_radps = kf_.sensor_estimates().gyro_bias_radps;
  r.b_gm_radps = kf_.sensor_estimates().gyro_bias_gm_radps;
  r.odo_error_mps = kf_.sensor_estimates().odo_speed_error_mps;
  r.odo_accel_error_mps2 = kf_.sensor_estimates().odo_accel_error_mps2;
  r.gyro_radps = kf_.corrected_gyro_radps();
  r.speed_mps = kf_.corrected_speed_mps();
  r.temp_c = epoch_temp_c_;
  r.temp_integral_cs = temp_integral_cs_;
  r.course_rad = course_rad;
  r.course_valid = course_valid;
  r.run = run_;
  r.shadow_start = first_of_run || t_s - last_shadow_t_s_ >= pci_config_.pseudo_outage.every_s - 1e-6;
  if (r.shadow_start) last_shadow_t_s_ = t_s;
  inputs_now(last_epoch_, &epoch_x_[epoch_head_ * static_cast<std::size_t>(channels_)]);
  epoch_head_ = (epoch_head_ + 1) % cap;
  if (epoch_count_ < cap) ++epoch_count_;
}

void Lc2dKfPci::clear_training(double t_s) {
  // A reset breaks the input/output relation of the one-epoch pairs (the accumulated
  // correction jumps): their window restarts. Pseudo-outage rows keep: no shadow spans the
  // reset, since a new run begins.
  if (!pseudo_) {
    if (count_ > 0) emptied_t_s_ = t_s;
    head_ = count_ = 0;
  }
  ++run_;
}

namespace {

// Rows of a record under construction, with their times and flags.
struct RecordRows {
  std::vector<double> x;  // row-major, channels per row
  std::vector<double> y;
  std::vector<double> t;
  std::vector<bool> scored;
  std::vector<bool> held_out;
  void add(const double* inputs, int channels, double target, double t_s, bool is_scored, bool is_held_out) {
    x.insert(x.end(), inputs, inputs + channels);
    y.push_back(target);
    t.push_back(t_s);
    scored.push_back(is_scored);
    held_out.push_back(is_held_out);
  }
};

void to_record(const RecordRows& rows, int channels, pci::Record& rec, std::vector<bool>& held_out) {
  const auto n = static_cast<Eigen::Index>(rows.y.size());
  rec.x.resize(n, channels);
  rec.y.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    rec.y(i) = rows.y[static_cast<std::size_t>(i)];
    for (int c = 0; c < channels; ++c) {
      rec.x(i, c) =
          rows.x[static_cast<std::size_t>(i) * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
    }
  }
  rec.scored = rows.scored;
  held_out = rows.held_out;
}
}  // namespace

std::string Lc2dKfPci::build_epoch_record(double t_s, pci::Record& rec, std::vector<bool>& held_out,
                                          LcPciOutageReport& report) {
  std::size_t first = (head_ + capacity_ - count_) % capacity_;
  std::size_t n = count_;
  while (n > 0 && ring_t_[first] < t_s - pci_config_.window_s) {
    first = (first + 1) % capacity_;
    --n;
  }
  const double cut = pci_config_.validation_s > 0.0 ? t_s - pci_config_.validation_s : t_s + 1.0;
  RecordRows rows;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (first + i) % capacity_;
    const bool held = ring_t_[k] > cut;
    rows.add(&ring_x_[k * static_cast<std::size_t>(channels_)], channels_, ring_y_[k], ring_t_[k], !held, held);
  }
  to_record(rows, channels_, rec, held_out);
  // Without a gate every row is scored: no mask, the seed's record exactly.
  if (pci_config_.validation_s <= 0.0) rec.scored.clear();
  report.training_samples = static_cast<int>(std::count(rows.scored.begin(), rows.scored.end(), true));
  if (n > 0) report.training_span_s = rows.t.back() - rows.t.front();
  return {};
}

std::string Lc2dKfPci::build_pseudo_outage_record(double t_s, pci::Record& rec, std::vector<bool>& held_out,
                                                  LcPciOutageReport& report) {
  const std::size_t cap = epochs_.size();
  const std::size_t oldest = (epoch_head_ + cap - epoch_count_) % cap;
  const auto row = [&](std::size_t i) -> const EpochRow& { return epochs_[(oldest + i) % cap]; };
  const auto row_x = [&](std::size_t i) {
    return &epoch_x_[((oldest + i) % cap) * static_cast<std::size_t>(channels_)];
  };
  const auto r = static_cast<std::size_t>(pci_config_.fit.max_lag);
  const PseudoOutageConfig& po = pci_config_.pseudo_outage;
  const double cut = pci_config_.validation_s > 0.0 ? t_s - pci_config_.validation_s : t_s + 1.0;
  RecordRows rows;
  std::vector<double> x(static_cast<std::size_t>(channels_));
  double t_first = std::numeric_limits<double>::infinity();
  double t_last = -std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < epoch_count_; ++s) {
    const EpochRow& start = row(s);
    if (!start.shadow_start || start.t_s < t_s - pci_config_.window_s) continue;
    // R rows of the shadow's own history lead its segment, as they prime the predictor in an
    // outage; a shadow without them (just after a reset or an outage) is left out.
    if (s + 1 < r || (r > 0 && row(s + 1 - r).run != start.run)) continue;
    std::size_t end = s + 1;
    while (end < epoch_count_ && row(end).run == start.run && row(end).t_s - start.t_s <= po.horizon_s + 1e-6) ++end;
    if (end == s + 1) continue;
    for (std::size_t h = s + 1 - r; h <= s; ++h) {
      if (r == 0) break;
      rows.add(row_x(h), channels_, 0.0, row(h).t_s, false, false);
    }
    for (std::size_t k = s + 1; k < end; ++k) {
      const EpochRow& at = row(k);
      const double e = shadow_at(start, at, x.data());
      double y = e;
      bool valid = true;
      if (po.reference == PseudoOutageReference::course) {
        valid = at.course_valid;
        y = valid ? wrap_pi(at.azimuth_rad + e - at.course_rad) : 0.0;
      }
      const bool held = at.t_s > cut;
      rows.add(x.data(), channels_, y, at.t_s, valid && !held, valid && held);
      if (valid && !held) {
        t_first = std::min(t_first, at.t_s);
        t_last = std::max(t_last, at.t_s);
      }
    }
    ++report.shadows;
  }
  to_record(rows, channels_, rec, held_out);
  report.training_samples = static_cast<int>(std::count(rows.scored.begin(), rows.scored.end(), true));
  if (report.training_samples > 0) report.training_span_s = t_last - t_first;
  if (report.shadows == 0) return "no pseudo-outage shadow in the window yet";
  return {};
}

std::string Lc2dKfPci::build_record(double t_s, pci::Record& rec, std::vector<bool>& held_out,
                                    LcPciOutageReport& report) {
  return pseudo_ ? build_pseudo_outage_record(t_s, rec, held_out, report)
                 : build_epoch_record(t_s, rec, held_out, report);
}

std::string Lc2dKfPci::fit_window(double t_s, LcPciOutageReport& report) {
  model_.reset();
  report.training_emptied_s = emptied_t_s_;
  pci::Record rec;
  std::vector<bool> held_out;
  const std::string unbuilt = build_record(t_s, rec, held_out, report);
  if (!unbuilt.empty()) return unbuilt;
  const auto n = static_cast<std::size_t>(report.training_samples);
  const auto needed = static_cast<std::size_t>(std::ceil(pci_config_.min_training_s / pci_config_.sample_interval_s));
  if (n == 0 || n < needed) {
    return "too few training samples (" + std::to_string(n) + ", need " + std::to_string(needed) + ")";
  }
  for (int c = 0; c < channels_; ++c) {
    if (!rec.x.col(c).allFinite()) {
      const LcPciInput in = pci_config_.inputs[static_cast<std::size_t>(c)];
      const bool temperature = in == LcPciInput::imu_temperature || in == LcPciInput::temperature_change ||
                               in == LcPciInput::temperature_integral;
      return "input '" + to_string(in) + "' is not available" + (temperature ? ": the IMU reports no temperature" : "");
    }
  }
  const bool all_scored = rec.scored.empty();
  const auto is_scored = [&](Eigen::Index i) { return all_scored || rec.scored[static_cast<std::size_t>(i)]; };
  const auto is_held = [&](Eigen::Index i) { return !held_out.empty() && held_out[static_cast<std::size_t>(i)]; };
  double ss = 0.0;
  target_max_abs_rad_ = 0.0;
  for (Eigen::Index i = 0; i < rec.y.size(); ++i) {
    if (is_scored(i)) ss += rec.y(i) * rec.y(i);
    if (is_scored(i) || is_held(i)) target_max_abs_rad_ = std::max(target_max_abs_rad_, std::abs(rec.y(i)));
  }
  // The inputs' training range: the rows the fit saw (the held-out ones are after the cut).
  input_lo_ = Eigen::VectorXd::Constant(channels_, std::numeric_limits<double>::infinity());
  input_hi_ = Eigen::VectorXd::Constant(channels_, -std::numeric_limits<double>::infinity());
  for (Eigen::Index i = 0; i < rec.x.rows(); ++i) {
    if (is_held(i)) continue;
    input_lo_ = input_lo_.cwiseMin(rec.x.row(i).transpose());
    input_hi_ = input_hi_.cwiseMax(rec.x.row(i).transpose());
  }
  report.training_max_abs_rad = target_max_abs_rad_;
  report.target_rms_rad = std::sqrt(ss / static_cast<double>(n));
  for (const LcPciInput in : pci_config_.inputs) rec.input_names.push_back(to_string(in));
  rec.output_name = pseudo_ ? "pseudo_outage_azimuth_error_rad" : "residual_azimuth_error_rad";
  std::optional<pci::Model> model;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    pci::FitResult fitted = pci::fit(rec, pci_config_.fit);
    const auto t1 = std::chrono::steady_clock::now();
    report.fit_time_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    report.cascades = fitted.report.cascades_accepted;
    report.fit_vaf_pct = fitted.report.vaf_pct;
    model = std::move(fitted.model);
    last_fit_t_s_ = t_s;
  } catch (const Error& e) {
    last_record_ = std::move(rec);
    // A record shorter than the memory and degree need says so in the settings' own terms.
    const auto for_fit = static_cast<std::size_t>(pci_config_.fit.max_lag + pci_config_.fit.degree + 1);
    const std::string few = n < for_fit
                                ? "too few training samples for memory " + std::to_string(pci_config_.fit.max_lag) +
                                      " and degree " + std::to_string(pci_config_.fit.degree) + " (" +
                                      std::to_string(n) + ", need " + std::to_string(for_fit) + "): "
                                : std::string();
    return few + "fit failed: " + e.what();
  }
  if (pci_config_.validation_s > 0.0) {
    // The hold-out gate: the model against no correction on the samples it never saw, with
    // their inputs held inside the training range as an outage holds them.
    Eigen::MatrixXd x_clamped = rec.x;
    for (Eigen::Index i = 0; i < x_clamped.rows(); ++i) {
      x_clamped.row(i) = x_clamped.row(i).cwiseMax(input_lo_.transpose()).cwiseMin(input_hi_.transpose());
    }
    const Eigen::VectorXd y_hat = pci::predict(*model, x_clamped);
    const Eigen::Index r = model->max_lag;
    double se_model = 0.0;
    double se_none = 0.0;
    int held = 0;
    for (Eigen::Index i = r; i < rec.y.size(); ++i) {
      if (!is_held(i)) continue;
      const double err = rec.y(i) - y_hat(i - r);
      se_model += err * err;
      se_none += rec.y(i) * rec.y(i);
      ++held;
    }
    report.validation_samples = held;
    last_record_ = std::move(rec);
    if (held == 0) {
      report.gated = true;
      return "hold-out gate: no held-out sample in the last " + format_number(pci_config_.validation_s) + " s";
    }
    report.validation_ratio = se_none > 0.0 ? std::sqrt(se_model / se_none) : std::numeric_limits<double>::infinity();
    if (!(report.validation_ratio <= pci_config_.validation_max_ratio)) {
      report.gated = true;
      return "hold-out gate: RMS error on the held-out samples is " + format_number(report.validation_ratio) +
             " of no correction's (at most " + format_number(pci_config_.validation_max_ratio) + " accepted)";
    }
    // The gate judged the model this window yields; the one used is fitted on all of it, the
    // newest samples (the ones most like the outage ahead) included.
    pci::Record all = last_record_;
    for (std::size_t i = 0; i < all.scored.size(); ++i) all.scored[i] = all.scored[i] || held_out[i];
    input_lo_ = all.x.colwise().minCoeff().transpose();
    input_hi_ = all.x.colwise().maxCoeff().transpose();
    try {
      pci::FitResult refitted = pci::fit(all, pci_config_.fit);
      report.cascades = refitted.report.cascades_accepted;
      report.fit_vaf_pct = refitted.report.vaf_pct;
      report.training_samples = refitted.report.samples_used;
      model = std::move(refitted.model);
    } catch (const Error& e) {
      return std::string("fit on the whole window failed: ") + e.what();
    }
    last_record_ = std::move(all);
  } else {
    last_record_ = std::move(rec);
  }
  model_ = std::move(model);
  return {};
}

void Lc2dKfPci::begin_outage(double t_s) {
  in_outage_ = true;
  LcPciOutageReport report;
  report.start_s = t_s;
  std::string reason;
  if (pci_config_.refit == LcPciRefit::at_outage_start || !model_) {
    reason = fit_window(t_s, report);
    last_fit_ = report;
  } else {
    report = last_fit_;
    report.start_s = t_s;
    report.end_s = std::numeric_limits<double>::quiet_NaN();
  }
  if (model_ && reason.empty()) {
    predictor_ = std::make_unique<pci::StreamingPredictor>(*model_);
    // Prime the memory with the inputs of the last R epochs before the outage (of the pairs,
    // under a one-epoch target; of every epoch with a fix under the pseudo-outage one).
    const auto r = static_cast<std::size_t>(model_->max_lag);
    const std::size_t held = pseudo_ ? epoch_count_ : count_;
    const std::size_t cap = pseudo_ ? epochs_.size() : capacity_;
    const std::size_t head = pseudo_ ? epoch_head_ : head_;
    const std::vector<double>& xs = pseudo_ ? epoch_x_ : ring_x_;
    const std::size_t m = std::min(r, held);
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t k = (head + cap - m + i) % cap;
      for (int c = 0; c < channels_; ++c) {
        // A periodic refit's model may predate these inputs: held inside its range too.
        input_buffer_(c) = std::clamp(xs[k * static_cast<std::size_t>(channels_) + static_cast<std::size_t>(c)],
                                      input_lo_(c), input_hi_(c));
      }
      (void)predictor_->push(input_buffer_);
    }
    pci_state_ = kf_.nominal();
    current_correction_ = 0.0;
    pci_active_ = true;
    report.fitted = true;
  } else {
    report.fitted = false;
    report.reason = reason.empty() ? "no model" : reason;
    pci_active_ = false;
  }
  // The previous outage has ended: its report goes if nobody will read it.
  if (!reports_.empty() && !retention_.keeps(reports_.back().start_s)) reports_.pop_back();
  reports_.push_back(report);
}

void Lc2dKfPci::outage_epoch(double) {
  if (!pci_active_) return;
  inputs_now(last_epoch_, input_buffer_.data());
  LcPciOutageReport& rep = reports_.back();
  bool clamped = false;
  for (int c = 0; c < channels_; ++c) {
    const double v = std::clamp(input_buffer_(c), input_lo_(c), input_hi_(c));
    clamped = clamped || v != input_buffer_(c);
    input_buffer_(c) = v;
  }
  if (clamped) ++rep.inputs_clamped;
  const std::optional<double> prediction = predictor_->push(input_buffer_);
  if (!prediction) return;
  // The output guard (as the TC KF-PCI's): a prediction beyond every target the model saw is
  // an extrapolation, not applied; the KF azimuth stands at this epoch.
  double y = *prediction;
  if (!std::isfinite(y) || std::abs(y) > target_max_abs_rad_) {
    ++rep.corrections_guarded;
    y = 0.0;
  } else {
    ++rep.predictions;
    rep.max_abs_correction_rad = std::max(rep.max_abs_correction_rad, std::abs(y));
  }
  // Corrected azimuth = KF azimuth - predicted azimuth error; the PCI mechanization carries
  // the same gyro, so only the change of the prediction is applied.
  pci_state_.azimuth_rad = kf_.nominal().azimuth_rad - y;
  pci_state_ = riss2d_reevaluate(pci_state_);
  current_correction_ = y;
}

Lc2dGnssResult Lc2dKfPci::on_gnss_fix(double t_s, const GnssFix& fix) {
  const double azimuth_prior = kf_.nominal().azimuth_rad;
  if (follow_temperature_) close_temperature_interval();
  const Lc2dGnssResult r = kf_.on_gnss_fix(t_s, fix);
  if (r.outage) {
    if (!in_outage_) begin_outage(t_s);
    outage_epoch(t_s);
    return r;
  }
  // The feedback (or a reset) moved the azimuth and the corrected gyro: what follows them too.
  if (follow_heading_) {
    unwrapped_azimuth_rad_ += wrap_pi(kf_.nominal().azimuth_rad - last_azimuth_rad_);
    last_azimuth_rad_ = kf_.nominal().azimuth_rad;
  }
  if (follow_turn_) last_gyro_radps_ = kf_.corrected_gyro_radps();
  if (in_outage_) {
    in_outage_ = false;
    pci_active_ = false;
    predictor_.reset();
    current_correction_ = 0.0;
    if (!reports_.empty()) reports_.back().end_s = t_s;
    ++run_;  // no shadow spans the outage
  }
  if (r.reset) clear_training(t_s);
  const double ve = fix.v_enu.x();
  const double vn = fix.v_enu.y();
  const bool course_valid = fix.velocity_valid && std::hypot(ve, vn) >= pci_config_.min_speed_mps;
  const double course = course_valid ? std::atan2(ve, vn) : 0.0;
  if (pseudo_) {
    push_epoch(t_s, course_valid, course);
  } else if (course_valid) {
    const double azimuth =
        pci_config_.target == LcPciTarget::prior_residual ? azimuth_prior : kf_.nominal().azimuth_rad;
    push_training(kf_.nominal().t_s, wrap_pi(azimuth - course), last_epoch_);
  }
  last_epoch_ = start_now();
  if (pci_config_.refit == LcPciRefit::periodic && t_s - last_fit_t_s_ >= pci_config_.refit_period_s) {
    LcPciOutageReport rep;
    (void)fit_window(t_s, rep);
    last_fit_ = rep;
    last_fit_t_s_ = t_s;  // also after a failed fit: retry one period later
  }
  return r;
}

NavSolution Lc2dKfPci::solution() const {
  if (!pci_active_) return kf_.solution();
  NavSolution s = to_nav_solution(pci_state_);
  s.gnss_aided = false;
  return s;
}

std::vector<LcPciOutageReport> Lc2dKfPci::take_outage_reports() {
  std::vector<LcPciOutageReport> out;
  out.swap(reports_);
  if (in_outage_ && !out.empty()) {
    // keep the open outage's report so outage_epoch() can still update it
    reports_.push_back(std::move(out.back()));
    out.pop_back();
  }
  return out;
}

}  // namespace sumonav::nav
