#pragma once
// What a KF-PCI method's PCI did in one outage, in one shape for both schemes, so that a study
// can report it beside the outage's errors. Units follow the scheme's target: radians of
// azimuth for the loosely coupled KF-PCI, metres of pseudorange for the tightly coupled one.

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace sumonav::nav {

struct PciOutageDiagnostics {
  double start_s = 0.0;              ///< when the PCI saw the outage begin [s]
  int models_attempted = 0;          ///< LC: 1; TC: the satellites remaining at the outage start
  int models_fitted = 0;             ///< of those, models fitted and used
  int cascades = 0;                  ///< cascades accepted, summed over the fitted models
  int training_samples = 0;          ///< samples of the records fitted, summed
  double training_span_s = 0.0;      ///< the longest record's time span [s]
  double target_rms = std::nan("");  ///< RMS of every fitted record's targets [rad | m]
  double vaf_pct = std::nan("");     ///< variance accounted for on the training records, mean over models [%]
  int inputs_clamped = 0;            ///< predictions whose inputs were held at their training range's edge
  int corrections_applied = 0;       ///< predictions applied
  int corrections_guarded = 0;       ///< predictions withheld by the output guard
  double max_abs_correction = 0.0;   ///< largest correction applied [rad | m]
  int models_gated = 0;              ///< models the hold-out gate refused
  /// Held-out RMS error / RMS of no correction (NaN: no gate).
  double validation_ratio = std::nan("");
  std::string reason;  ///< why no model was used (empty when one was)
  /// When a filter reset last emptied the training window before this outage [s] (NaN: never).
  double training_emptied_s = std::nan("");
};

/// Which outages' entries a KF-PCI keeps once they have ended: by default all; given windows
/// [start_s, start_s + duration_s) (a session's study outages, the only ones it reports), only
/// those of outages begun inside one. The entry of the outage in progress and of the last one
/// are always held. Without it, a long drive through a canyon holds one entry per natural
/// outage until it ends (about 10 KB per vehicle-hour for each KF-PCI method).
class PciOutageRetention {
 public:
  struct Window {
    double start_s = 0.0;
    double duration_s = 0.0;
  };
  PciOutageRetention() = default;
  explicit PciOutageRetention(std::vector<Window> windows) : all_(false), windows_(std::move(windows)) {}
  /// True if an outage begun at start_s [s] is kept (the test a session applies to report it).
  bool keeps(double start_s) const noexcept {
    if (all_) return true;
    for (const Window& w : windows_) {
      if (start_s >= w.start_s && start_s < w.start_s + w.duration_s) return true;
    }
    return false;
  }

 private:
  bool all_ = true;
  std::vector<Window> windows_;
};

}  // namespace sumonav::nav
