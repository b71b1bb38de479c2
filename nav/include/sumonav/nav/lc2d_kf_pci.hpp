#pragma once
// Loosely coupled KF-PCI (seed section 8, Figs. 9-10): the LC 2D KF plus a PCI model of the
// KF's azimuth error, trained while GNSS is available and used during outages.
// docs/lc2d.md ("KF-PCI") has the scheme, the targets, the input definitions and the figures.
//
//   GNSS available (Fig. 9): the KF runs as usual and training pairs are kept for a sliding
//     window: inputs = the configured signals (default: the KF's accumulated azimuth
//     correction); output = the target (LcPciTarget): by default the seed's residual azimuth
//     error, KF-corrected (posterior) azimuth - atan2(v_e, v_n) of the GNSS velocity, one pair
//     per GNSS epoch above min_speed_mps; under pseudo_outage, the prediction-only azimuth
//     error of shadow predictions started from the KF every every_s, one pair per shadow and
//     later epoch up to horizon_s, each shadow one segment of the record.
//   Outage (Fig. 10; first epoch with an invalid fix or < 4 satellites): the model is fitted
//     on the window (refit policy) and, with a hold-out gate, kept only if it beats no
//     correction on the window's last validation_s; a second 2D RISS mechanization starts
//     from the KF state, and at every outage epoch its azimuth is set to the KF azimuth minus
//     the PCI prediction (held between epochs); its position and velocity are the KF-PCI
//     solution. The KF itself continues prediction-only and is the KF solution.
//   Without an outage the KF-PCI solution is the KF solution, bit for bit.
//
// One Lc2dFilter is shared by both outputs, so KF and KF-PCI see identical sensor streams by
// construction and the KF costs nothing extra. A shadow is the KF's own outage prediction in
// closed form (pseudo_outage_azimuth_error): no second mechanization runs while GNSS is there.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sumonav/core/types.hpp"
#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/nav/pci_outage_diagnostics.hpp"
#include "sumonav/nav/pci/pci_config.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"
#include "sumonav/nav/pci/pci_model.hpp"
#include "sumonav/nav/riss.hpp"

namespace sumonav::nav {

/// PCI input channels (one column of the training record each). Every channel is defined
/// relative to the start of the prediction the target or the correction covers: the KF's
/// previous GNSS epoch for a one-epoch target (LcPciTarget::posterior_residual,
/// prior_residual), the last GNSS epoch before the outage in a real outage, the shadow's
/// start in a pseudo-outage (docs/lc2d.md, "KF-PCI inputs").
enum class LcPciInput {
  /// The KF's accumulated azimuth correction (Lc2dFilter::accumulated_azimuth_correction_rad):
  /// sum of the azimuth corrections fed back plus the integral of the gyro-bias estimate [rad].
  /// The paper's "KF azimuth-error prediction" in closed-loop form (docs/lc2d.md).
  kf_azimuth_correction,
  gyro_rate,      ///< corrected vertical gyro at the epoch [rad/s]
  forward_speed,  ///< corrected odometer speed at the epoch [m/s]
  /// Length of the prediction so far [s]: the time since the prediction's start. About one
  /// GNSS interval at every epoch with a fix (a constant, which the fit rejects, under the
  /// one-epoch targets); under pseudo-outage training, the age of the shadow.
  time_since_outage,
  /// Integral of the gyro-bias estimate since the filter started [rad]
  /// (Lc2dFilter::bias_integral_rad; in a pseudo-outage, the shadow's prediction-only one).
  bias_integral,
  /// Azimuth change the mechanization made since the prediction's start, the KF's corrections
  /// excluded [rad] (unwrapped; the signed angle turned, which a scale-factor error scales).
  heading_change,
  /// Integral of |corrected gyro| since the prediction's start [rad]: the angle turned either
  /// way, which scale-factor asymmetry and g-sensitivity act on.
  abs_heading_change,
  /// The IMU's own temperature reading (ImuSample::temp_c), averaged over the GNSS interval
  /// that ends at the epoch [degC]: what warm-up drift follows. An IMU that reports none gives
  /// no model (the reason says so); so do the two temperature inputs below.
  imu_temperature,
  /// imu_temperature now minus at the prediction's start [K]: a bias proportional to the
  /// temperature has changed by the coefficient times this.
  temperature_change,
  /// Integral of (reading - imu_temperature at the prediction's start) over the prediction
  /// [K s]: the azimuth error of such a bias change is the coefficient times this.
  temperature_integral,
};
std::string to_string(LcPciInput input);
/// Parses the names above ("kf_azimuth_correction", ...); ConfigError naming `where` otherwise.
LcPciInput parse_lc_pci_input(const std::string& text, const std::string& where);
/// Every input, in declaration order.
const std::vector<LcPciInput>& all_lc_pci_inputs();

/// What the LC KF-PCI learns to predict (docs/lc2d.md, "KF-PCI targets").
enum class LcPciTarget {
  /// The seed's: KF-corrected (posterior) azimuth - GNSS course, at every GNSS epoch with a
  /// velocity above min_speed_mps: a one-epoch residual.
  posterior_residual,
  /// The KF's azimuth before the epoch's update (after one interval of prediction) - GNSS
  /// course: the one-epoch prediction error.
  prior_residual,
  /// The prediction-only azimuth error of shadow predictions: one starts from the KF's
  /// posterior every every_s and runs for horizon_s as the KF itself would in an outage
  /// (azimuth held by its bias estimate, the Gauss-Markov part decaying), compared at each
  /// later epoch with the KF's posterior azimuth (reference posterior) or with the GNSS course
  /// (reference course). What an outage of that length needs.
  pseudo_outage,
};
std::string to_string(LcPciTarget target);
LcPciTarget parse_lc_pci_target(const std::string& text, const std::string& where);

enum class PseudoOutageReference { posterior, course };
std::string to_string(PseudoOutageReference reference);

struct PseudoOutageConfig {
  double every_s = 10.0;  ///< a shadow starts at the first epoch with a fix every_s after the last [s]
  /// Each shadow's length [s]; 0: not set (the scenario loader sets it to the longest outage
  /// the study schedules; validation refuses 0 with the pseudo-outage target).
  double horizon_s = 0.0;
  PseudoOutageReference reference = PseudoOutageReference::posterior;
};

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
  LcPciTarget target = LcPciTarget::posterior_residual;
  PseudoOutageConfig pseudo_outage;
  double window_s = 300.0;         ///< sliding training window [s] (pseudo-outage: shadows started in it)
  double sample_interval_s = 1.0;  ///< nominal GNSS interval [s]; sizes the ring buffer
  double min_speed_mps = 3.0;      ///< GNSS azimuth used only above this horizontal speed
  double min_training_s = 60.0;    ///< fewer training samples (x interval) => no model
  LcPciRefit refit = LcPciRefit::at_outage_start;
  double refit_period_s = 60.0;  ///< for LcPciRefit::periodic [s]
  /// Hold-out gate: the samples of the last validation_s of the window are left out of the fit
  /// and the model is used only if its RMS error on them is at most validation_max_ratio times
  /// the RMS of the targets themselves (the error of no correction). 0: no gate.
  double validation_s = 0.0;
  double validation_max_ratio = 0.9;
};

/// Throws ConfigError naming the field.
void validate(const PciAidingConfig& config);

/// What one outage did.
struct LcPciOutageReport {
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN while it lasts
  bool fitted = false;                                      ///< a model was available and used
  std::string reason;                                       ///< why not (empty when fitted)
  int cascades = 0;
  int training_samples = 0;      ///< samples in the record fitted (scored rows)
  double training_span_s = 0.0;  ///< time covered by them
  int shadows = 0;               ///< pseudo-outage segments in the record (0 for the one-epoch targets)
  double target_rms_rad =
      std::numeric_limits<double>::quiet_NaN();  ///< RMS of the targets in the record (NaN: none built)
  double fit_vaf_pct =
      std::numeric_limits<double>::quiet_NaN();  ///< PCI variance accounted for on the record (NaN: no fit)
  double fit_time_us = 0.0;                      ///< wall time of pci::fit (not part of the navigation output)
  /// Hold-out gate: the model's RMS error on the held-out samples over their RMS (NaN: no gate
  /// or no fit), and whether the gate refused the model.
  double validation_ratio = std::numeric_limits<double>::quiet_NaN();
  int validation_samples = 0;
  bool gated = false;
  /// When a filter reset last emptied the training window before this outage [s] (NaN: never
  /// since the start); the one-epoch targets restart their window there.
  double training_emptied_s = std::numeric_limits<double>::quiet_NaN();
  int predictions = 0;  ///< outage epochs with a PCI correction
  double max_abs_correction_rad = 0.0;
  /// Outage epochs at which an input lay outside its training range and was held at the
  /// range's edge: a polynomial cascade has no support beyond the inputs it was fitted on
  /// (the accumulated azimuth correction drifts out of its range during every outage).
  int inputs_clamped = 0;
  /// Outage epochs whose prediction exceeded the largest |target| of the record the model was
  /// fitted on: not applied (the KF azimuth is used at that epoch), as a polynomial's output
  /// has no support beyond its training targets.
  int corrections_guarded = 0;
  double training_max_abs_rad = 0.0;  ///< that largest |target| [rad]
};

/// The KF's prediction-only azimuth error after tau_s of an outage begun at a posterior with
/// gyro-bias estimates (random constant b_const, Gauss-Markov part b_gm decaying with
/// gm_tau_s), relative to the posterior azimuth of a KF that kept its fixes:
///   e = b_const tau + b_gm tau_gm (1 - exp(-tau / tau_gm)) - (acs(t0 + tau) - acs(t0)),
/// where `acs_change_rad` is that KF's accumulated-correction change (feedback plus its own
/// bias integral) over the same time [rad]. Exact for the mechanization up to its Earth-rate
/// and transport-rate coupling to the position and azimuth difference (docs/lc2d.md).
double pseudo_outage_azimuth_error(double tau_s, double b_const_radps, double b_gm_radps, double gm_tau_s,
                                   double acs_change_rad);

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
  /// PCI prediction of the azimuth error in use (0 when not active) [rad].
  double azimuth_correction_rad() const noexcept { return pci_active_ ? current_correction_ : 0.0; }
  /// One report per outage begun since construction or the last take_outage_reports() and kept
  /// by the retention (set_retention).
  const std::vector<LcPciOutageReport>& outage_reports() const noexcept { return reports_; }
  /// Removes and returns the reports of the outages that have ended, oldest first; the one in
  /// progress stays (its counts still change).
  std::vector<LcPciOutageReport> take_outage_reports();
  /// Which ended outages keep their report in outage_reports() (default: all).
  void set_retention(PciOutageRetention retention) { retention_ = std::move(retention); }
  /// Training pairs currently held: one-epoch targets, pairs in the ring (<= its capacity);
  /// pseudo-outage, GNSS epochs in the epoch ring.
  std::size_t training_samples() const noexcept;
  std::size_t training_capacity() const noexcept;
  const pci::Model* model() const noexcept { return model_ ? &*model_ : nullptr; }
  /// The training record the last fit used (for tests and diagnostics).
  const pci::Record& last_record() const noexcept { return last_record_; }

 private:
  /// What the KF-PCI keeps of every GNSS epoch with a fix under the pseudo-outage target.
  struct EpochRow {
    double t_s = 0.0;
    double unwrapped_azimuth_rad = 0.0;  // the KF's azimuth, continuous
    double abs_turn_rad = 0.0;           // integral of |corrected gyro| since the start
    double bias_integral_rad = 0.0;
    double acs_rad = 0.0;  // accumulated azimuth correction
    double azimuth_rad = 0.0;
    double b_const_radps = 0.0;
    double b_gm_radps = 0.0;
    double odo_error_mps = 0.0;
    double odo_accel_error_mps2 = 0.0;
    double gyro_radps = 0.0;
    double speed_mps = 0.0;
    double temp_c = 0.0;            // mean reading over the interval ending here
    double temp_integral_cs = 0.0;  // integral of the readings since the start [degC s]
    double course_rad = 0.0;
    bool course_valid = false;
    bool shadow_start = false;
    std::uint64_t run = 0;  // rows of one run have no reset or outage between them
  };

  // Where a prediction started: the quantities its inputs are differences from.
  struct PredictionStart {
    double t_s = 0.0;
    double unwrapped_azimuth_rad = 0.0;
    double abs_turn_rad = 0.0;
    double bias_integral_rad = 0.0;
    double acs_rad = 0.0;
    double temp_c = 0.0;
    double temp_integral_cs = 0.0;
  };
  PredictionStart start_now() const;
  // The inputs of the KF now, its prediction begun at `p`.
  void inputs_now(const PredictionStart& p, double* out) const;
  // The inputs of the shadow begun at row `s`, seen at row `k`; returns its azimuth error.
  double shadow_at(const EpochRow& s, const EpochRow& k, double* out) const;
  void push_training(double t_s, double y, const PredictionStart& p);
  void push_epoch(double t_s, bool course_valid, double course_rad);
  // The training record for a fit at t_s (rows, scored and held-out flags); the reason it
  // cannot be built, or empty.
  std::string build_record(double t_s, pci::Record& rec, std::vector<bool>& held_out, LcPciOutageReport& report);
  std::string build_epoch_record(double t_s, pci::Record& rec, std::vector<bool>& held_out, LcPciOutageReport& report);
  std::string build_pseudo_outage_record(double t_s, pci::Record& rec, std::vector<bool>& held_out,
                                         LcPciOutageReport& report);
  // Fits on the window ending at t_s; on failure keeps no model and returns the reason.
  std::string fit_window(double t_s, LcPciOutageReport& report);
  void begin_outage(double t_s);
  void outage_epoch(double t_s);
  void clear_training(double t_s);

  PciAidingConfig pci_config_;
  Lc2dFilter kf_;
  int channels_ = 0;
  bool pseudo_ = false;
  // What the inputs need followed at the IMU rate (nothing, for the seed's default input).
  bool follow_heading_ = false;      // heading_change: the continuous azimuth
  bool follow_turn_ = false;         // abs_heading_change: the angle turned
  bool follow_temperature_ = false;  // the temperature inputs: the readings' mean and integral
  // One-epoch targets: pairs of the window, oldest first from (head_ - count_).
  std::size_t capacity_ = 0;
  std::size_t head_ = 0;  // next write slot
  std::size_t count_ = 0;
  std::vector<double> ring_t_;
  std::vector<double> ring_y_;
  std::vector<double> ring_x_;  // capacity_ x channels_, row-major
  // Pseudo-outage: every epoch with a fix, and its inputs as a one-epoch prediction.
  std::vector<EpochRow> epochs_;
  std::vector<double> epoch_x_;  // epochs_.size() x channels_
  std::size_t epoch_head_ = 0;
  std::size_t epoch_count_ = 0;
  std::uint64_t run_ = 0;
  double last_shadow_t_s_ = -std::numeric_limits<double>::infinity();
  std::optional<pci::Model> model_;
  pci::Record last_record_;
  LcPciOutageReport last_fit_;  // statistics of the fit behind model_
  double last_fit_t_s_ = -std::numeric_limits<double>::infinity();
  double emptied_t_s_ = std::numeric_limits<double>::quiet_NaN();
  std::unique_ptr<pci::StreamingPredictor> predictor_;
  bool in_outage_ = false;
  bool pci_active_ = false;
  double current_correction_ = 0.0;
  PredictionStart last_epoch_;  // the KF after the last epoch with a fix
  // Continuous KF azimuth and angle turned, followed at the IMU rate.
  double unwrapped_azimuth_rad_ = 0.0;
  double last_azimuth_rad_ = 0.0;
  double abs_turn_rad_ = 0.0;
  double last_gyro_radps_ = 0.0;
  // The IMU's temperature readings: their integral, and their mean over the GNSS interval.
  double temp_c_ = std::numeric_limits<double>::quiet_NaN();  // last reading
  double temp_integral_cs_ = 0.0;
  double temp_sum_c_ = 0.0;
  int temp_count_ = 0;
  double epoch_temp_c_ = std::numeric_limits<double>::quiet_NaN();
  void close_temperature_interval();
  void follow_temperature(const ImuSample& imu, double dt);
  Riss2dState pci_state_;
  Eigen::VectorXd input_buffer_;
  Eigen::VectorXd input_lo_;  // per channel, the fitted record's range
  Eigen::VectorXd input_hi_;
  double target_max_abs_rad_ = 0.0;  // the fitted record's largest |target|
  std::vector<LcPciOutageReport> reports_;
  PciOutageRetention retention_;
};

}  // namespace sumonav::nav
