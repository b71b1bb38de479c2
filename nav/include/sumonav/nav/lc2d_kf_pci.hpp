#pragma once
// Loosely coupled KF-PCI (seed section 8, Figs. 9-10): the LC 2D KF plus a PCI model of the
// residual azimuth error, trained while GNSS is available and used during outages.
// docs/lc2d.md ("KF-PCI") has the scheme, the input definitions and the measured figures.
//
//   GNSS available (Fig. 9): the KF runs as usual; at every GNSS epoch with a valid velocity
//     above min_speed_mps one training pair is stored in a bounded sliding window:
//       input  = the configured signals (default: the KF's accumulated azimuth correction),
//       output = residual azimuth error = KF-corrected (posterior) azimuth - atan2(v_e, v_n)
//                of the GNSS velocity.
//   Outage (Fig. 10; first epoch with an invalid fix or < 4 satellites): the model is fitted
//     on the window (refit policy), a second 2D RISS mechanization starts from the KF state,
//     and at every outage epoch its azimuth is set to the KF azimuth minus the PCI prediction
//     (held between epochs); its position and velocity are the KF-PCI solution. The KF itself
//     continues prediction-only and is the KF solution.
//   Without an outage the KF-PCI solution is the KF solution, bit for bit.
//
// One Lc2dFilter is shared by both outputs, so KF and KF-PCI see identical sensor streams by
// construction and the KF costs nothing extra.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/types.hpp"
#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/nav/pci/pci_config.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"
#include "sumonav/nav/pci/pci_model.hpp"
#include "sumonav/nav/riss.hpp"

namespace sumonav::nav {

/// PCI input channels (one column of the training record each, sampled at GNSS epochs).
enum class LcPciInput {
  /// The KF's accumulated azimuth correction (Lc2dFilter::accumulated_azimuth_correction_rad):
  /// sum of the azimuth corrections fed back plus the integral of the gyro-bias estimate [rad].
  /// The paper's "KF azimuth-error prediction" in closed-loop form (docs/lc2d.md).
  kf_azimuth_correction,
  gyro_rate,      ///< corrected vertical gyro at the epoch [rad/s]
  forward_speed,  ///< corrected odometer speed at the epoch [m/s]
  /// Time since the current outage began [s]; 0 while GNSS is available, so alone or with
  /// other constant channels the fit rejects it (constant channel, reported per outage).
  time_since_outage,
};
std::string to_string(LcPciInput input);
/// Parses the names above ("kf_azimuth_correction", ...); ConfigError naming `where` otherwise.
LcPciInput parse_lc_pci_input(const std::string& text, const std::string& where);

enum class LcPciRefit {
  at_outage_start,  ///< fit once when an outage begins, on the window before it (default)
  periodic,         ///< fit every refit_period_s while GNSS is available; the outage uses the latest
};

struct PciAidingConfig {
  /// PCI settings for 1 Hz training records of a few hundred samples (docs/lc2d.md).
  pci::FitConfig fit = [] {
    pci::FitConfig f;
    f.max_lag = 10;
    f.degree = 3;
    f.max_order = 2;
    f.max_cascades = 10;
    f.max_candidates = 100;
    f.max_consecutive_rejections = 50;
    return f;
  }();
  std::vector<LcPciInput> inputs{LcPciInput::kf_azimuth_correction};
  double window_s = 300.0;         ///< sliding training window [s]
  double sample_interval_s = 1.0;  ///< nominal GNSS interval [s]; sizes the ring buffer
  double min_speed_mps = 3.0;      ///< GNSS azimuth used only above this horizontal speed
  double min_training_s = 60.0;    ///< fewer training samples (x interval) => no model
  LcPciRefit refit = LcPciRefit::at_outage_start;
  double refit_period_s = 60.0;  ///< for LcPciRefit::periodic [s]
};

/// Throws ConfigError naming the field.
void validate(const PciAidingConfig& config);

/// What happened in one outage.
struct LcPciOutageReport {
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN while it lasts
  bool fitted = false;                                      ///< a model was available and used
  std::string reason;                                       ///< why not (empty when fitted)
  int cascades = 0;
  int training_samples = 0;      ///< samples in the record fitted
  double training_span_s = 0.0;  ///< time covered by them
  double target_rms_rad =
      std::numeric_limits<double>::quiet_NaN();  ///< RMS of the residual azimuth error in the record (NaN: none built)
  double fit_vaf_pct =
      std::numeric_limits<double>::quiet_NaN();  ///< PCI variance accounted for on the record (NaN: no fit)
  double fit_time_us = 0.0;                      ///< wall time of pci::fit (not part of the navigation output)
  int predictions = 0;                           ///< outage epochs with a PCI correction
  double max_abs_correction_rad = 0.0;
  /// Outage epochs at which an input lay outside its training range and was held at the
  /// range's edge: a polynomial cascade has no support beyond the inputs it was fitted on
  /// (the accumulated azimuth correction drifts out of its range during every outage).
  int inputs_clamped = 0;
  /// Outage epochs whose prediction exceeded the largest |residual azimuth error| of the
  /// record the model was fitted on: not applied (the KF azimuth is used at that epoch), as
  /// a polynomial's output has no support beyond its training targets.
  int corrections_guarded = 0;
  double training_max_abs_rad = 0.0;  ///< that largest |target| [rad]
};

class Lc2dKfPci {
 public:
  Lc2dKfPci(const Lc2dConfig& kf_config, const PciAidingConfig& pci_config);

  void initialize(const NavSolution& start, double speed_mps);
  void on_imu(const ImuSample& imu);
  void on_odometer(const OdoSample& odo);
  Lc2dGnssResult on_gnss_fix(double t_s, const GnssFix& fix);

  /// KF-PCI solution: the corrected mechanization during an outage with a model, else the KF's.
  NavSolution solution() const;
  /// The plain KF solution (prediction only during outages).
  NavSolution kf_solution() const { return kf_.solution(); }
  const Lc2dFilter& kf() const noexcept { return kf_; }
  Lc2dFilter& kf() noexcept { return kf_; }
  bool pci_active() const noexcept { return pci_active_; }
  /// PCI prediction of the residual azimuth error in use (0 when not active) [rad].
  double azimuth_correction_rad() const noexcept { return pci_active_ ? current_correction_ : 0.0; }
  /// One report per outage begun since construction or the last take_outage_reports().
  const std::vector<LcPciOutageReport>& outage_reports() const noexcept { return reports_; }
  std::vector<LcPciOutageReport> take_outage_reports();
  /// Training pairs currently held (<= ring capacity).
  std::size_t training_samples() const noexcept { return count_; }
  std::size_t training_capacity() const noexcept { return capacity_; }
  const pci::Model* model() const noexcept { return model_ ? &*model_ : nullptr; }

 private:
  void inputs_now(double* out) const;
  void push_training(double t_s, double y);
  // Fits on the window ending at t_s; on failure keeps no model and returns the reason.
  std::string fit_window(double t_s, LcPciOutageReport& report);
  void begin_outage(double t_s);
  void outage_epoch(double t_s);

  PciAidingConfig pci_config_;
  Lc2dFilter kf_;
  int channels_ = 0;
  std::size_t capacity_ = 0;
  std::size_t head_ = 0;  // next write slot
  std::size_t count_ = 0;
  std::vector<double> ring_t_;
  std::vector<double> ring_y_;
  std::vector<double> ring_x_;  // capacity_ x channels_, row-major
  std::optional<pci::Model> model_;
  LcPciOutageReport last_fit_;  // statistics of the fit behind model_
  double last_fit_t_s_ = -std::numeric_limits<double>::infinity();
  std::unique_ptr<pci::StreamingPredictor> predictor_;
  bool in_outage_ = false;
  bool pci_active_ = false;
  double outage_start_s_ = 0.0;
  double current_correction_ = 0.0;
  Riss2dState pci_state_;
  Eigen::VectorXd input_buffer_;
  Eigen::VectorXd input_lo_;  // per channel, the fitted record's range
  Eigen::VectorXd input_hi_;
  double target_max_abs_rad_ = 0.0;  // the fitted record's largest |target|
  std::vector<LcPciOutageReport> reports_;
};

}  // namespace sumonav::nav
