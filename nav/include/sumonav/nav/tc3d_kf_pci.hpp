#pragma once
// KF-PCI, tightly coupled (seed section 9, Figs. 12-13; issue item 6). docs/tc3d.md.
//
// While enough satellites for a fix are usable (Tc3dUsableCount::full: 4 for GPS alone, one
// more per further system), the wrapped Tc3dFilter runs unchanged on the epoch (bit for bit
// the plain KF) and, after its update, each usable satellite's residual
//   y = measured pseudorange - pseudorange predicted from the KF position and clock (with its
//       system's inter-system bias)
// is appended to that satellite's sliding window (bounded by window_s; one window and one
// model per (system, PRN): G05 and E05 are two satellites). When the usable count first drops
// below a fix's (1-3 for GPS alone), one PCI model per remaining satellite is fitted on its
// window (bounded cost, timed); during the partial outage each remaining satellite's
// predicted residual is subtracted from its pseudorange before the KF update. With 0
// satellites the epoch goes to the KF untouched (identical to the KF).

#include <array>
#include <chrono>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sumonav/nav/pci/pci_config.hpp"
#include "sumonav/nav/pci_outage_diagnostics.hpp"
#include "sumonav/nav/pci/pci_model.hpp"
#include "sumonav/nav/tc3d_filter.hpp"

namespace sumonav::nav {

/// PCI model input channels (bit flags). The seed does not name the TC model's input (Fig. 12
/// shows the KF-predicted pseudorange entering the identification); the default here uses
/// quantities that stay known during the outage: the satellite's elevation and the time.
enum Tc3dPciInput : unsigned {
  kPciInputElevation = 1u,      ///< satellite elevation [rad]
  kPciInputTime = 2u,           ///< epoch time [s]
  kPciInputPredictedRange = 4u  ///< KF-predicted pseudorange [m] (closest to the seed's Fig. 12)
};

/// What the TC KF-PCI learns per satellite (docs/tc3d.md, "KF-PCI targets"). There is no
/// pseudo-outage target here: the TC PCI corrects the measurement, and a measurement's own
/// error (multipath, NLOS, the atmosphere's residual) does not grow with the outage's age;
/// what grows is the state's prediction error, which the kept satellites' updates are there
/// to remove, so a target that contained it would take from the measurement the very
/// information it brings.
enum class Tc3dPciTarget {
  posterior_residual,  ///< measured - predicted from the KF after the epoch's update (the seed's)
  prior_residual,      ///< measured - predicted from the KF before the update (the innovation)
};
std::string to_string(Tc3dPciTarget target);

struct Tc3dKfPciConfig {
  Tc3dConfig filter;
  Tc3dPciTarget target = Tc3dPciTarget::posterior_residual;
  double window_s = 300.0;   ///< training window per PRN [s]
  double gap_reset_s = 5.0;  ///< a PRN's window restarts after a gap longer than this [s]
  int min_samples = 60;      ///< fewer samples in the window: no model for that PRN
  unsigned inputs = kPciInputElevation | kPciInputTime;
  double max_abs_correction_m = 50.0;  ///< a prediction beyond this is not applied (recorded)
  pci::FitConfig fit = default_fit();

  /// Linear and memoryless by default: elevation and epoch time both move monotonically over
  /// the training window, so a cubic with memory extrapolates at every outage epoch (measured
  /// on paper-tc3d: cubic, memory 5: corrections uncorrelated with the satellites' true errors;
  /// docs/tc3d.md).
  static pci::FitConfig default_fit() {
    pci::FitConfig f;
    f.max_lag = 0;
    f.degree = 1;
    f.max_order = 2;
    f.max_cascades = 8;
    f.max_candidates = 60;
    f.max_consecutive_rejections = 30;
    return f;
  }
};

/// What KF-PCI did (for reports and tests).
struct Tc3dKfPciStats {
  int fits = 0;                 ///< models fitted
  int fit_failures = 0;         ///< windows the fit rejected (DataError) or too short
  double fit_time_s = 0.0;      ///< total wall time spent fitting [s]
  double max_fit_time_s = 0.0;  ///< longest single outage-start refit (all PRNs) [s]
  int corrections = 0;          ///< pseudoranges corrected
  int corrections_skipped = 0;  ///< predictions above max_abs_correction_m or outside the training range
  int inputs_clamped = 0;       ///< corrections whose inputs were held at the edge of their training range
};

class Tc3dKfPci {
 public:
  explicit Tc3dKfPci(const Tc3dKfPciConfig& config);

  void initialize(const NavSolution& start, double speed, double clock_bias_m, double clock_drift_mps) {
    kf_.initialize(start, speed, clock_bias_m, clock_drift_mps);
    tracks_.clear();
    in_partial_ = false;
    outages_.clear();
  }
  void on_imu(const ImuSample& imu) { kf_.on_imu(imu); }
  void on_odometer(const OdoSample& odo) { kf_.on_odometer(odo); }
  Tc3dEpochSummary on_gnss(const GnssEpoch& epoch);

  NavSolution solution() const { return kf_.solution(); }
  const Tc3dFilter& filter() const noexcept { return kf_; }
  Tc3dFilter& filter() noexcept { return kf_; }
  const Tc3dKfPciStats& stats() const noexcept { return stats_; }
  /// Samples held in a satellite's window (0 if none).
  std::size_t window_size(GnssSystem system, int prn) const;
  /// Correction applied to a satellite at the last partial-outage epoch [m] (nullopt if none).
  std::optional<double> last_correction(GnssSystem system, int prn) const;
  /// One entry per partial outage (fewer usable satellites than a fix needs, at least one)
  /// begun since initialize() and kept by the retention (set_retention), in metres.
  const std::vector<PciOutageDiagnostics>& outage_diagnostics() const noexcept { return outages_; }
  /// Which ended partial outages keep their entry in outage_diagnostics() (default: all).
  void set_retention(PciOutageRetention retention) { retention_ = std::move(retention); }

 private:
  // A satellite's training samples, oldest first, as (time, residual, then the configured
  // inputs other than time) in one flat deque: 24 B a sample for the default inputs, not 32.
  class Window {
   public:
    explicit Window(std::size_t extra_inputs) : stride_(2 + extra_inputs) {}
    std::size_t size() const noexcept { return values_.size() / stride_; }
    bool empty() const noexcept { return values_.empty(); }
    double t_s(std::size_t i) const { return values_[i * stride_]; }
    double residual_m(std::size_t i) const { return values_[i * stride_ + 1]; }
    /// The k-th configured input other than time of sample i.
    double input(std::size_t i, std::size_t k) const { return values_[i * stride_ + 2 + k]; }
    double front_t_s() const { return values_.front(); }
    double back_t_s() const { return values_[values_.size() - stride_]; }
    void push_back(double t_s, double residual_m, const std::array<double, 2>& inputs);
    void pop_front();
    void clear() noexcept { values_.clear(); }
    /// Gives the samples' memory back.
    void release() { std::deque<double>().swap(values_); }

   private:
    std::size_t stride_;
    std::deque<double> values_;
  };
  struct Track {
    explicit Track(std::size_t extra_inputs) : window(extra_inputs) {}
    Window window;
    // The size of a window whose satellite has not been usable for longer than gap_reset_s:
    // its samples are released (they would be cleared at the satellite's next sample, and a
    // partial outage counts it stale without them), so satellites that set cost nothing.
    std::size_t released = 0;
    std::unique_ptr<pci::StreamingPredictor> predictor;
    std::optional<double> last_correction;
    double training_max_abs_m = 0.0;     // largest |residual| in the window fitted
    Eigen::VectorXd input_lo, input_hi;  // per channel, the range of the window fitted
  };
  Eigen::VectorXd inputs_of(double t_s, double elevation_rad, double predicted_m) const;
  // The inputs of sample i of `w` (inputs_of on what was stored).
  Eigen::VectorXd inputs_of(const Window& w, std::size_t i) const;
  Track& track(GnssSystem system, int prn);
  int channels() const noexcept;
  void start_partial(const GnssEpoch& epoch);
  void release_stale_windows(double t_s);

  using SatelliteKey = std::pair<GnssSystem, int>;  // (system, PRN)

  Tc3dKfPciConfig config_;
  Tc3dFilter kf_;
  std::map<SatelliteKey, Track> tracks_;
  bool in_partial_ = false;
  Tc3dKfPciStats stats_;
  std::vector<PciOutageDiagnostics> outages_;
  PciOutageRetention retention_;
};

}  // namespace sumonav::nav
