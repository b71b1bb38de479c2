// Loosely coupled KF-PCI (docs/lc2d.md, "KF-PCI").

#include "sumonav/nav/lc2d_kf_pci.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "sumonav/core/errors.hpp"

namespace sumonav::nav {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

double wrap_pi(double a) { return std::remainder(a, kTwoPi); }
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
  }
  return "unknown";
}

LcPciInput parse_lc_pci_input(const std::string& text, const std::string& where) {
  for (LcPciInput v : {LcPciInput::kf_azimuth_correction, LcPciInput::gyro_rate, LcPciInput::forward_speed,
                       LcPciInput::time_since_outage}) {
    if (text == to_string(v)) return v;
  }
  throw ConfigError(where, "unknown PCI input '" + text +
                               "'; known: kf_azimuth_correction, gyro_rate, forward_speed, "
                               "time_since_outage");
}

void validate(const PciAidingConfig& c) {
  pci::validate(c.fit);
  if (c.inputs.empty()) throw ConfigError("pci.inputs", "at least one input is required");
  auto positive = [](double v, const char* field) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw ConfigError(std::string("pci.") + field, "must be finite and > 0, got " + std::to_string(v));
    }
  };
  positive(c.window_s, "window_s");
  positive(c.sample_interval_s, "sample_interval_s");
  positive(c.refit_period_s, "refit_period_s");
  if (!(std::isfinite(c.min_speed_mps) && c.min_speed_mps >= 0.0)) {
    throw ConfigError("pci.min_speed_mps", "must be finite and >= 0, got " + std::to_string(c.min_speed_mps));
  }
  if (!(std::isfinite(c.min_training_s) && c.min_training_s >= 0.0 && c.min_training_s <= c.window_s)) {
    throw ConfigError("pci.min_training_s", "must be in [0, window_s], got " + std::to_string(c.min_training_s));
  }
}

Lc2dKfPci::Lc2dKfPci(const Lc2dConfig& kf_config, const PciAidingConfig& pci_config)
    : pci_config_(pci_config), kf_(kf_config) {
  validate(pci_config_);
  channels_ = static_cast<int>(pci_config_.inputs.size());
  capacity_ = static_cast<std::size_t>(std::ceil(pci_config_.window_s / pci_config_.sample_interval_s)) + 1;
  ring_t_.assign(capacity_, 0.0);
  ring_y_.assign(capacity_, 0.0);
  ring_x_.assign(capacity_ * static_cast<std::size_t>(channels_), 0.0);
  input_buffer_ = Eigen::VectorXd::Zero(channels_);
}

void Lc2dKfPci::initialize(const NavSolution& start, double speed_mps) {
  kf_.initialize(start, speed_mps);
  head_ = count_ = 0;
  model_.reset();
  predictor_.reset();
  last_fit_t_s_ = -std::numeric_limits<double>::infinity();
  in_outage_ = pci_active_ = false;
  current_correction_ = 0.0;
}

void Lc2dKfPci::on_odometer(const OdoSample& odo) { kf_.on_odometer(odo); }

void Lc2dKfPci::on_imu(const ImuSample& imu) {
  kf_.on_imu(imu);
  if (pci_active_) pci_state_ = follow_kf_sensors(pci_state_, kf_);
}

void Lc2dKfPci::inputs_now(double* out) const {
  for (int i = 0; i < channels_; ++i) {
    double v = 0.0;
    switch (pci_config_.inputs[static_cast<std::size_t>(i)]) {
      case LcPciInput::kf_azimuth_correction:
        v = kf_.accumulated_azimuth_correction_rad();
        break;
      case LcPciInput::gyro_rate:
        v = kf_.corrected_gyro_radps();
        break;
      case LcPciInput::forward_speed:
        v = kf_.corrected_speed_mps();
        break;
      case LcPciInput::time_since_outage:
        v = in_outage_ ? kf_.nominal().t_s - outage_start_s_ : 0.0;
        break;
    }
    out[i] = v;
  }
}

void Lc2dKfPci::push_training(double t_s, double y) {
  ring_t_[head_] = t_s;
  ring_y_[head_] = y;
  inputs_now(&ring_x_[head_ * static_cast<std::size_t>(channels_)]);
  head_ = (head_ + 1) % capacity_;
  if (count_ < capacity_) ++count_;
}

std::string Lc2dKfPci::fit_window(double t_s, LcPciOutageReport& report) {
  // Samples of the window, oldest first.
  std::size_t first = (head_ + capacity_ - count_) % capacity_;
  std::size_t n = count_;
  while (n > 0 && ring_t_[first] < t_s - pci_config_.window_s) {
    first = (first + 1) % capacity_;
    --n;
  }
  report.training_samples = static_cast<int>(n);
  const auto needed = static_cast<std::size_t>(std::ceil(pci_config_.min_training_s / pci_config_.sample_interval_s));
  if (n == 0 || n < needed) {
    return "too few training samples (" + std::to_string(n) + ", need " + std::to_string(needed) + ")";
  }
  pci::Record rec;
  rec.x.resize(static_cast<Eigen::Index>(n), channels_);
  rec.y.resize(static_cast<Eigen::Index>(n));
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (first + i) % capacity_;
    const auto row = static_cast<Eigen::Index>(i);
    rec.y(row) = ring_y_[k];
    ss += ring_y_[k] * ring_y_[k];
    for (int c = 0; c < channels_; ++c) {
      rec.x(row, c) = ring_x_[k * static_cast<std::size_t>(channels_) + static_cast<std::size_t>(c)];
    }
  }
  input_lo_ = rec.x.colwise().minCoeff().transpose();
  input_hi_ = rec.x.colwise().maxCoeff().transpose();
  target_max_abs_rad_ = rec.y.cwiseAbs().maxCoeff();
  report.training_max_abs_rad = target_max_abs_rad_;
  for (const LcPciInput in : pci_config_.inputs) rec.input_names.push_back(to_string(in));
  rec.output_name = "residual_azimuth_error_rad";
  report.training_span_s = ring_t_[(first + n - 1) % capacity_] - ring_t_[first];
  report.target_rms_rad = std::sqrt(ss / static_cast<double>(n));
  try {
    const auto t0 = std::chrono::steady_clock::now();
    pci::FitResult r = pci::fit(rec, pci_config_.fit);
    const auto t1 = std::chrono::steady_clock::now();
    report.fit_time_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    report.cascades = r.report.cascades_accepted;
    report.fit_vaf_pct = r.report.vaf_pct;
    model_ = std::move(r.model);
    last_fit_t_s_ = t_s;
  } catch (const Error& e) {
    model_.reset();
    return std::string("fit failed: ") + e.what();
  }
  return {};
}

void Lc2dKfPci::begin_outage(double t_s) {
  in_outage_ = true;
  outage_start_s_ = t_s;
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
    // Prime the memory with the last R training inputs (the epochs just before the outage).
    const auto r = static_cast<std::size_t>(model_->max_lag);
    const std::size_t m = std::min(r, count_);
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t k = (head_ + capacity_ - m + i) % capacity_;
      for (int c = 0; c < channels_; ++c) {
        // A periodic refit's model may predate these inputs: held inside its range too.
        input_buffer_(c) = std::clamp(ring_x_[k * static_cast<std::size_t>(channels_) + static_cast<std::size_t>(c)],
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
  reports_.push_back(report);
}

void Lc2dKfPci::outage_epoch(double) {
  if (!pci_active_) return;
  inputs_now(input_buffer_.data());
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
  // Corrected azimuth = KF azimuth - predicted residual error; the PCI mechanization carries
  // the same gyro, so only the change of the prediction is applied.
  pci_state_.azimuth_rad = kf_.nominal().azimuth_rad - y;
  pci_state_ = riss2d_reevaluate(pci_state_);
  current_correction_ = y;
}

Lc2dGnssResult Lc2dKfPci::on_gnss_fix(double t_s, const GnssFix& fix) {
  const Lc2dGnssResult r = kf_.on_gnss_fix(t_s, fix);
  if (r.outage) {
    if (!in_outage_) begin_outage(t_s);
    outage_epoch(t_s);
    return r;
  }
  if (in_outage_) {
    in_outage_ = false;
    pci_active_ = false;
    predictor_.reset();
    current_correction_ = 0.0;
    if (!reports_.empty()) reports_.back().end_s = t_s;
  }
  // A reset breaks the input/output relation the window holds: train on what follows it.
  if (r.reset) head_ = count_ = 0;
  if (fix.velocity_valid) {
    const double ve = fix.v_enu.x();
    const double vn = fix.v_enu.y();
    if (std::hypot(ve, vn) >= pci_config_.min_speed_mps && pci_config_.min_speed_mps >= 0.0) {
      const double y = wrap_pi(kf_.nominal().azimuth_rad - std::atan2(ve, vn));
      push_training(kf_.nominal().t_s, y);
    }
  }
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
