// KF-PCI for the tightly coupled filter (docs/tc3d.md).
#include "sumonav/nav/tc3d_kf_pci.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"

namespace sumonav::nav {
namespace {

// The inputs other than time, in the window's order: elevation, then the predicted range.
std::size_t extra_inputs(unsigned inputs) {
  return ((inputs & kPciInputElevation) != 0u ? 1u : 0u) + ((inputs & kPciInputPredictedRange) != 0u ? 1u : 0u);
}

// PRNs of one system stay below this (BeiDou's 63 are the most): the fit seeds of two systems'
// satellites never meet.
constexpr std::uint64_t kSeedsPerSystem = 256;

// Why no satellite of a partial outage got a model, from the counts of start_partial().
std::string no_model_reason(const Tc3dKfPciConfig& config, int attempted, int untracked, int short_windows,
                            Eigen::Index longest_short, int stale, const std::string& fit_error) {
  if (attempted == 0) return "no usable satellite at the outage start";
  std::string out = "no model for any of the " + std::to_string(attempted) + " satellites kept:";
  std::string sep = " ";
  if (untracked > 0) {
    out += sep + std::to_string(untracked) + " never trained before the outage";
    sep = "; ";
  }
  if (short_windows > 0) {
    out += sep + std::to_string(short_windows) + " with too few training samples (at most " +
           std::to_string(longest_short) + ", need min_samples = " + std::to_string(config.min_samples) + ")";
    sep = "; ";
  }
  if (stale > 0) {
    out += sep + std::to_string(stale) +
           " whose training ended more than gap_reset_s = " + format_number(config.gap_reset_s) +
           " s before the outage";
    sep = "; ";
  }
  if (!fit_error.empty()) out += sep + "fit failed: " + fit_error;
  return out;
}

}  // namespace

std::string to_string(Tc3dPciTarget target) {
  return target == Tc3dPciTarget::posterior_residual ? "posterior_residual" : "prior_residual";
}

Tc3dKfPci::Tc3dKfPci(const Tc3dKfPciConfig& config) : config_(config), kf_(config.filter) {
  if (!(config_.window_s > 0.0)) throw ConfigError("tc3d_pci.window_s", "must be > 0");
  if (!(config_.gap_reset_s > 0.0)) throw ConfigError("tc3d_pci.gap_reset_s", "must be > 0");
  if (channels() == 0) throw ConfigError("tc3d_pci.inputs", "at least one input channel");
  if (config_.min_samples < config_.fit.max_lag + config_.fit.degree + 2) {
    throw ConfigError("tc3d_pci.min_samples", "must be >= max_lag + degree + 2");
  }
  pci::validate(config_.fit);
}

int Tc3dKfPci::channels() const noexcept {
  int n = 0;
  if ((config_.inputs & kPciInputElevation) != 0u) ++n;
  if ((config_.inputs & kPciInputTime) != 0u) ++n;
  if ((config_.inputs & kPciInputPredictedRange) != 0u) ++n;
  return n;
}

Eigen::VectorXd Tc3dKfPci::inputs_of(double t_s, double elevation_rad, double predicted_m) const {
  Eigen::VectorXd x(channels());
  Eigen::Index i = 0;
  if ((config_.inputs & kPciInputElevation) != 0u) x(i++) = elevation_rad;
  if ((config_.inputs & kPciInputTime) != 0u) x(i++) = t_s;
  if ((config_.inputs & kPciInputPredictedRange) != 0u) x(i++) = predicted_m;
  return x;
}

void Tc3dKfPci::Window::push_back(double t_s, double residual_m, const std::array<double, 2>& inputs) {
  values_.push_back(t_s);
  values_.push_back(residual_m);
  for (std::size_t k = 2; k < stride_; ++k) values_.push_back(inputs[k - 2]);
}

void Tc3dKfPci::Window::pop_front() {
  for (std::size_t k = 0; k < stride_; ++k) values_.pop_front();
}

Eigen::VectorXd Tc3dKfPci::inputs_of(const Window& w, std::size_t i) const {
  const bool elevation = (config_.inputs & kPciInputElevation) != 0u;
  const bool predicted = (config_.inputs & kPciInputPredictedRange) != 0u;
  return inputs_of(w.t_s(i), elevation ? w.input(i, 0) : 0.0, predicted ? w.input(i, elevation ? 1 : 0) : 0.0);
}

Tc3dKfPci::Track& Tc3dKfPci::track(GnssSystem system, int prn) {
  return tracks_.try_emplace({system, prn}, extra_inputs(config_.inputs)).first->second;
}

std::size_t Tc3dKfPci::window_size(GnssSystem system, int prn) const {
  const auto it = tracks_.find({system, prn});
  if (it == tracks_.end()) return 0;
  return it->second.released > 0 ? it->second.released : it->second.window.size();
}

std::optional<double> Tc3dKfPci::last_correction(GnssSystem system, int prn) const {
  const auto it = tracks_.find({system, prn});
  return it == tracks_.end() ? std::nullopt : it->second.last_correction;
}

void Tc3dKfPci::start_partial(const GnssEpoch& epoch) {
  const auto t0 = std::chrono::steady_clock::now();
  const int lag = config_.fit.max_lag;
  PciOutageDiagnostics diag;
  diag.start_s = epoch.t_s;
  double target_ss = 0.0;
  double vaf_sum = 0.0;
  // Why satellites got no model (the diagnostics' reason when none did).
  int untracked = 0;
  int short_windows = 0;
  Eigen::Index longest_short = 0;
  int stale = 0;
  std::string fit_error;
  for (const GnssSatObservation& o : epoch.observations) {
    if (!kf_.usable(o)) continue;
    ++diag.models_attempted;
    auto it = tracks_.find({o.system, o.prn});
    if (it == tracks_.end()) {
      ++untracked;
      continue;
    }
    Track& tr = it->second;
    tr.predictor.reset();
    const auto n = static_cast<Eigen::Index>(tr.released > 0 ? tr.released : tr.window.size());
    if (n < config_.min_samples || tr.released > 0 || epoch.t_s - tr.window.back_t_s() > config_.gap_reset_s) {
      ++stats_.fit_failures;
      if (n < config_.min_samples) {
        ++short_windows;
        longest_short = std::max(longest_short, n);
      } else {
        ++stale;
      }
      continue;
    }
    pci::Record rec;
    rec.x.resize(n, channels());
    rec.y.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      rec.x.row(i) = inputs_of(tr.window, static_cast<std::size_t>(i)).transpose();
      rec.y(i) = tr.window.residual_m(static_cast<std::size_t>(i));
    }
    tr.training_max_abs_m = rec.y.cwiseAbs().maxCoeff();
    tr.input_lo = rec.x.colwise().minCoeff().transpose();
    tr.input_hi = rec.x.colwise().maxCoeff().transpose();
    try {
      pci::FitConfig fc = config_.fit;
      // One stream per satellite; GPS's seeds as before (system index 0).
      fc.seed = config_.fit.seed + static_cast<std::uint64_t>(o.prn) + kSeedsPerSystem * system_index(o.system);
      pci::FitResult fr = pci::fit(rec, fc);
      tr.predictor = std::make_unique<pci::StreamingPredictor>(std::move(fr.model));
      // Prime the history with the window's last R samples (inputs are known there).
      for (Eigen::Index i = n - lag; i < n; ++i) {
        (void)tr.predictor->push(rec.x.row(i).transpose());
      }
      ++stats_.fits;
      ++diag.models_fitted;
      diag.cascades += fr.report.cascades_accepted;
      diag.training_samples += static_cast<int>(n);
      diag.training_span_s = std::max(diag.training_span_s, tr.window.back_t_s() - tr.window.front_t_s());
      target_ss += rec.y.squaredNorm();
      vaf_sum += fr.report.vaf_pct;
    } catch (const DataError& e) {
      ++stats_.fit_failures;
      if (fit_error.empty()) fit_error = e.what();
    }
  }
  if (diag.models_fitted > 0) {
    diag.target_rms = std::sqrt(target_ss / diag.training_samples);
    diag.vaf_pct = vaf_sum / diag.models_fitted;
  } else {
    diag.reason =
        no_model_reason(config_, diag.models_attempted, untracked, short_windows, longest_short, stale, fit_error);
  }
  // The previous partial outage has ended: its entry goes if nobody will read it.
  if (!outages_.empty() && !retention_.keeps(outages_.back().start_s)) outages_.pop_back();
  outages_.push_back(diag);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stats_.fit_time_s += dt;
  stats_.max_fit_time_s = std::max(stats_.max_fit_time_s, dt);
}

void Tc3dKfPci::release_stale_windows(double t_s) {
  for (auto& kv : tracks_) {
    Track& tr = kv.second;
    if (tr.window.empty() || t_s - tr.window.back_t_s() <= config_.gap_reset_s) continue;
    tr.released = tr.window.size();
    tr.window.release();
  }
}

Tc3dEpochSummary Tc3dKfPci::on_gnss(const GnssEpoch& epoch) {
  const Tc3dUsableCount usable = kf_.usable_count(epoch);
  if (usable.full()) {
    if (in_partial_) {
      in_partial_ = false;
      for (auto& kv : tracks_) {
        kv.second.predictor.reset();
        kv.second.last_correction.reset();
      }
    }
    // The prior target's predictions come from the KF before the update.
    std::vector<double> prior;
    if (config_.target == Tc3dPciTarget::prior_residual) {
      for (const GnssSatObservation& o : epoch.observations) {
        prior.push_back(kf_.usable(o) ? kf_.predicted_pseudorange(o) : 0.0);
      }
    }
    const Tc3dEpochSummary sum = kf_.on_gnss(epoch);
    for (std::size_t i = 0; i < epoch.observations.size(); ++i) {
      const GnssSatObservation& o = epoch.observations[i];
      if (!kf_.usable(o)) continue;
      Track& tr = track(o.system, o.prn);
      if (!tr.window.empty() && epoch.t_s - tr.window.back_t_s() > config_.gap_reset_s) {
        tr.window.clear();
      }
      tr.released = 0;
      const double pred = prior.empty() ? kf_.predicted_pseudorange(o) : prior[i];
      // The inputs other than time, in extra_inputs()'s order.
      std::array<double, 2> inputs{};
      std::size_t k = 0;
      if ((config_.inputs & kPciInputElevation) != 0u) inputs[k++] = o.elevation_rad;
      if ((config_.inputs & kPciInputPredictedRange) != 0u) inputs[k++] = pred;
      tr.window.push_back(epoch.t_s, o.pseudorange_m - pred, inputs);
      while (!tr.window.empty() && tr.window.front_t_s() < epoch.t_s - config_.window_s) {
        tr.window.pop_front();
      }
    }
    release_stale_windows(epoch.t_s);
    return sum;
  }
  if (usable.satellites == 0) return kf_.on_gnss(epoch);
  if (!in_partial_) {
    in_partial_ = true;
    start_partial(epoch);
  }
  GnssEpoch corrected = epoch;
  for (GnssSatObservation& o : corrected.observations) {
    if (!kf_.usable(o)) continue;
    auto it = tracks_.find({o.system, o.prn});
    if (it == tracks_.end() || !it->second.predictor) continue;
    Track& tr = it->second;
    const double pred = kf_.predicted_pseudorange(o);
    // Inputs held inside the range the model was fitted on (as the LC KF-PCI does): epoch
    // time always leaves it during an outage.
    const Eigen::VectorXd raw = inputs_of(epoch.t_s, o.elevation_rad, pred);
    const Eigen::VectorXd x = raw.cwiseMax(tr.input_lo).cwiseMin(tr.input_hi);
    PciOutageDiagnostics& diag = outages_.back();
    if (x != raw) {
      ++stats_.inputs_clamped;
      ++diag.inputs_clamped;
    }
    const std::optional<double> y = tr.predictor->push(x);
    tr.last_correction.reset();
    if (!y || !std::isfinite(*y)) continue;
    // A prediction outside the residuals the model was trained on is an extrapolation of a
    // polynomial model: not applied (counted), the raw pseudorange goes to the KF.
    if (std::abs(*y) > config_.max_abs_correction_m || std::abs(*y) > tr.training_max_abs_m) {
      ++stats_.corrections_skipped;
      ++diag.corrections_guarded;
      continue;
    }
    o.pseudorange_m -= *y;
    tr.last_correction = *y;
    ++stats_.corrections;
    ++diag.corrections_applied;
    diag.max_abs_correction = std::max(diag.max_abs_correction, std::abs(*y));
  }
  return kf_.on_gnss(corrected);
}

}  // namespace sumonav::nav
