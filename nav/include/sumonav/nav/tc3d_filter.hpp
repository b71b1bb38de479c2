#pragma once
// Tightly coupled 3D RISS/GNSS error-state Kalman filter (seed sections 6, 7 and 9; issue item
// 4). docs/tc3d.md has the error model F, G, Q, the discretisation, the measurement model
// (with the Sagnac term), gating and the measured figures.
//
//   nominal : 3D RISS mechanization at the IMU rate (riss3d_step), the odometer speed and
//             acceleration corrected by the estimated scale-factor error, the gyro and the two
//             accelerometers by the estimated biases; receiver clock bias/drift integrated.
//   errors  : Tc3dStates (10 states, below), propagated at Tc3dConfig::covariance_rate_hz with
//             first-order phi and trapezoidal qd (docs/kalman.md).
//   updates : per usable satellite one scalar pseudorange and one scalar pseudorange-rate
//             update (sequential, chi-square gated, one UpdateRecord each, index = PRN,
//             group = system_index); any number of satellites >= 1 is used, 0 gives
//             prediction only. Closed loop: after each epoch the error estimate is fed back
//             and riss3d_reevaluate() called.
//   clocks  : the receiver clock bias and drift are GPS's; every further system present in
//             the observations adds one inter-system bias state (Tc3dIsbStates), appended the
//             first time a usable satellite of that system is seen. A GPS-only stream never
//             leaves the 10-state filter, so its arithmetic is the 10-state one bit for bit.
//
// Error convention: x = truth - nominal (additive correction), position errors in local ENU
// metres (delta lat = x_n / (M + h), delta lon = x_e / ((N + h) cos lat)).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <variant>

#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/riss.hpp"

namespace sumonav::nav {

/// Earth rotation rate used for the Sagnac correction (IS-GPS-200) [rad/s].
inline constexpr double kGpsOmegaEDot = 7.2921151467e-5;

/// Error-state index table. Velocity is not a separate state: in the 3D RISS the velocity is
/// algebraic, v_enu = v_odo (sinA cosp, cosA cosp, sinp), so its error is a linear function
/// of the odometer scale error, the azimuth error and the pitch error (which is the forward
/// accelerometer bias and the odometer-acceleration error through the tilt equation); extra
/// velocity states would be exact linear combinations of these and make P singular.
/// tc3d_velocity_jacobian() gives that map (the reported velocity covariance is J P J^T).
struct Tc3dStates {
  static constexpr int pos_e = 0;         ///< east position error [m]
  static constexpr int pos_n = 1;         ///< north position error [m]
  static constexpr int pos_u = 2;         ///< up position error [m]
  static constexpr int azimuth = 3;       ///< azimuth error [rad]
  static constexpr int gyro_bias = 4;     ///< vertical gyro bias error [rad/s], Gauss-Markov
  static constexpr int odo_scale = 5;     ///< odometer scale-factor error [-], Gauss-Markov
  static constexpr int accel_bias_f = 6;  ///< forward (body y) accelerometer bias [m/s^2], GM
  static constexpr int accel_bias_x = 7;  ///< transversal (body x) accelerometer bias [m/s^2], GM
  static constexpr int clock_bias = 8;    ///< receiver clock bias c dt_r [m], random walk
  static constexpr int clock_drift = 9;   ///< its rate [m/s], random walk
  static constexpr int size = 10;
};
static_assert(Tc3dStates::size == Tc3dStates::clock_drift + 1, "state table has a gap");
static_assert(Tc3dStates::pos_u - Tc3dStates::pos_e == 2, "position block must be contiguous");

/// At most one inter-system bias per system other than GPS.
inline constexpr int kTc3dMaxIsb = static_cast<int>(kGnssSystemCount) - 1;

/// The states after Tc3dStates when NIsb further systems are present: one inter-system bias
/// each, isb_m(system) = the extra pseudorange delay of that system's signals over GPS's in
/// this receiver [m] (hardware and the residual of the system time offsets), a random
/// constant with a small random walk (Tc3dConfig::init_isb_sigma_m, isb_psd_m2ps). It adds
/// to the GPS clock bias in that system's pseudoranges only; the rates share the one clock
/// drift (one oscillator). Slot i belongs to the i-th further system to appear.
template <int NIsb>
struct Tc3dIsbStates {
  static_assert(NIsb >= 0 && NIsb <= kTc3dMaxIsb, "one ISB per further system at most");
  static constexpr int isb_first = Tc3dStates::size;  ///< first inter-system bias [m], random walk
  static constexpr int isb_count = NIsb;
  static constexpr int size = Tc3dStates::size + NIsb;
};
static_assert(Tc3dIsbStates<0>::size == Tc3dStates::size, "GPS only is the 10-state filter");
static_assert(Tc3dIsbStates<kTc3dMaxIsb>::size == Tc3dStates::size + kTc3dMaxIsb, "state table has a gap");

using Tc3dVec = Eigen::Matrix<double, Tc3dStates::size, 1>;
using Tc3dMat = Eigen::Matrix<double, Tc3dStates::size, Tc3dStates::size>;
using Tc3dRow = Eigen::Matrix<double, 1, Tc3dStates::size>;
using Tc3dVelJac = Eigen::Matrix<double, 3, Tc3dStates::size>;

/// Every noise and Gauss-Markov parameter, SI units. Defaults are the tuning derived from the
/// `adi-mems` preset and the default odometer (sim/filter_tuning.hpp; docs/kalman.md) and a
/// TCXO receiver clock.
struct Tc3dConfig {
  // Gyro (vertical axis).
  double gyro_bias_sigma_radps = 2.63e-3;  ///< GM steady-state sigma (instability, warm-up, manoeuvres)
  double gyro_bias_tau_s = 892.5;          ///< GM correlation time [s]
  /// angle random walk, sqrt of the white-rate PSD [rad/s/sqrt(Hz)] (0.3 deg/sqrt(h) = 8.7e-5)
  double gyro_arw_radps_sqrthz = 5.82e-4;
  // Odometer.
  double odo_scale_sigma = 0.0051;       ///< GM steady-state sigma of the scale error [-]
  double odo_scale_tau_s = 3600.0;       ///< GM correlation time [s]
  double odo_speed_psd_m2ps = 1.382e-3;  ///< white speed noise PSD [m^2/s^2 / Hz] (0.118 m/s at 10 Hz)
  int odo_diff_window = 3;               ///< OdometerDifferentiator window of the speed [samples]
  /// The pitch's window [odometer samples, 2..32]: the pitch is taken from the least-squares
  /// slope of the last pitch_window odometer speeds and the forward specific force averaged
  /// over the intervals those speeds average (an odometer's speed is the mean over the
  /// interval before it), both estimates at the span's middle, so the window delays the pitch
  /// (half the span) without biasing it when the acceleration changes. The default is the
  /// tuning rule's for adi-mems and the default odometer (sim/filter_tuning.hpp).
  int pitch_window = 21;
  // Accelerometers (forward y, transversal x).
  double accel_bias_f_sigma_mps2 = 4.42e-2;  ///< GM sigma, forward (4.5 mg: instability, warm-up)
  double accel_bias_f_tau_s = 896.9;         ///< [s]
  double accel_bias_x_sigma_mps2 = 4.42e-2;  ///< GM sigma, transversal
  double accel_bias_x_tau_s = 896.9;         ///< [s]
  double accel_vrw_mps2_sqrthz = 3.46e-3;    ///< white specific-force PSD sqrt [m/s^2/sqrt(Hz)]
  // Receiver clock (two-state model; h0 / h-2 style white PSDs of the random walks).
  double clock_bias_psd_m2ps = 0.1;     ///< white frequency noise, q_b = c^2 h0 / 2 [m^2/s]
  double clock_drift_psd_m2ps3 = 0.01;  ///< random-walk frequency, q_d = c^2 2 pi^2 h-2 [m^2/s^3]
  /// Inter-system bias of each further system (Tc3dIsbStates): its uncertainty when the system
  /// first appears [m] (it starts at 0) and the PSD of its random walk [m^2/s] (1e-5: 0.19 m
  /// in an hour; a receiver's inter-system bias moves with temperature, slowly).
  double init_isb_sigma_m = 30.0;
  double isb_psd_m2ps = 1e-5;
  // Measurements.
  double pseudorange_sigma_floor_m = 0.5;                   ///< r = max(obs.sigma_m, floor)^2
  double rate_sigma_floor_mps = 0.05;                       ///< r = max(obs.sigma_rate_mps, floor)^2
  bool use_rate = true;                                     ///< fuse pseudorange rates
  double gate_probability = 0.999;                          ///< chi-square(1) gate; 1.0 disables it
  double elevation_mask_rad = 10.0 * 0.017453292519943295;  ///< satellites below are not used
  // Initial uncertainty (1 sigma).
  double init_pos_sigma_m = 5.0;
  double init_up_sigma_m = 5.0;
  double init_azimuth_sigma_rad = 0.02;
  double init_clock_bias_sigma_m = 30.0;
  double init_clock_drift_sigma_mps = 1.0;
  /// Initial (turn-on) sensor-bias uncertainty: the random constants (gyro: turn-on and the
  /// constant part of g-sensitivity), which the in-run Gauss-Markov sigmas above do not contain.
  double init_gyro_bias_sigma_radps = 8.77e-3;
  double init_accel_bias_sigma_mps2 = 6e-3 * 9.80665;
  /// White error of the odometer speed that the velocity (hence every rate) carries: the
  /// pulse quantisation of the default odometer, (2 pi 0.31 m / 48) / 0.1 s / sqrt(12), and
  /// its noise [m/s]. Added to each rate update's variance.
  double odo_speed_white_sigma_mps = 0.1176;
  /// The odometer's sample interval [s]. With pitch_window it gives the noise of the
  /// differentiated speed, odo_speed_white_sigma_mps sqrt(12 / (N (N^2 - 1))) / T: it reaches
  /// the pitch (forward specific force less that acceleration) and through it the velocity
  /// every rate is predicted from, so its share is added to each rate update's variance.
  double odo_period_s = 0.1;
  /// After this many consecutive epochs with >= 4 usable satellites and more than half of
  /// their pseudoranges rejected, restart position, azimuth (moving) and clock from the epoch's receiver fix
  /// (GnssEpoch::fix) with the initial sigmas; 0 disables it.
  int reset_after_rejections = 3;
  double reset_min_speed_mps = 3.0;
  // Covariance propagation rate [Hz] (mechanization runs at the IMU rate).
  double covariance_rate_hz = 10.0;
  /// IMU to GNSS antenna in the body frame (x right, y forward, z up) [m]: ranges are predicted
  /// from the antenna, p + C_b^n l_b with the filter's attitude (lever_arm.hpp).
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();
};

/// Throws ConfigError naming the offending field.
void validate(const Tc3dConfig& config);

// ---------------------------------------------------------------------------------------------
// Measurement model (tc3d_gnss_model.cpp); exposed for the Jacobian tests.
// ---------------------------------------------------------------------------------------------

/// Geometric range with light time and Earth rotation (Sagnac), r_sat_ecef given at transmit
/// time in the ECEF frame of transmit time:  rho = |R3(w_e tau) r_sat - r|, tau = rho / c,
/// solved by fixed-point iteration. Also returns the line of sight and d rho / d r.
struct GnssRange {
  double range_m = 0.0;
  double tau_s = 0.0;
  Eigen::Vector3d los_ecef = Eigen::Vector3d::Zero();   ///< unit, receiver to rotated satellite
  Eigen::Vector3d r_sat_rot = Eigen::Vector3d::Zero();  ///< R3(w_e tau) r_sat [m]
  Eigen::Vector3d drange_dr = Eigen::Vector3d::Zero();  ///< d range / d r_rx (ECEF) [-]
};
GnssRange gnss_range(const Eigen::Vector3d& r_sat_ecef, const Eigen::Vector3d& r_rx_ecef);

/// Predicted pseudorange: range + clock_bias - sat_clock + iono_model + tropo_model [m].
double predicted_pseudorange(const GnssSatObservation& obs, const Eigen::Vector3d& r_rx_ecef, double clock_bias_m);
/// Predicted rate: los . (R3(w_e tau) v_sat - v_rx) + clock_drift - sat_clock_drift [m/s];
/// v_rx_ecef is the receiver velocity relative to the Earth, in ECEF.
double predicted_pseudorange_rate(const GnssSatObservation& obs, const Eigen::Vector3d& r_rx_ecef,
                                  const Eigen::Vector3d& v_rx_ecef, double clock_drift_mps);

/// Analytic Jacobians in ECEF: pseudorange w.r.t. (r_rx, clock_bias), rate w.r.t.
/// (r_rx, v_rx, clock_drift). Clock partials are exactly 1.
struct GnssJacobians {
  Eigen::Vector3d dpr_dr = Eigen::Vector3d::Zero();
  double dpr_dclock = 1.0;
  Eigen::Vector3d drate_dr = Eigen::Vector3d::Zero();
  Eigen::Vector3d drate_dv = Eigen::Vector3d::Zero();
  double drate_ddrift = 1.0;
};
GnssJacobians gnss_jacobians(const GnssSatObservation& obs, const Eigen::Vector3d& r_rx_ecef,
                             const Eigen::Vector3d& v_rx_ecef);

/// The three above from one `range` = gnss_range(obs.r_sat_ecef, r_rx_ecef), bit for bit what
/// they give from r_rx_ecef: an update of a satellite needs all three at one receiver position,
/// and the light-time iteration is most of their cost (five sine-cosine pairs).
double predicted_pseudorange(const GnssSatObservation& obs, const GnssRange& range, double clock_bias_m);
double predicted_pseudorange_rate(const GnssSatObservation& obs, const GnssRange& range,
                                  const Eigen::Vector3d& v_rx_ecef, double clock_drift_mps);
GnssJacobians gnss_jacobians(const GnssSatObservation& obs, const GnssRange& range, const Eigen::Vector3d& v_rx_ecef);

// ---------------------------------------------------------------------------------------------
// Error model; exposed for the Jacobian tests.
// ---------------------------------------------------------------------------------------------

/// What the error model needs of the nominal state at one instant: the mechanization state
/// and the corrected sensor values it was computed from.
struct Tc3dLinearization {
  Riss3dState riss;             ///< nominal mechanization state
  double speed_raw_mps = 0.0;   ///< odometer speed before the scale correction [m/s]
  double accel_raw_mps2 = 0.0;  ///< odometer acceleration before the scale correction
  double accel_mps2 = 0.0;      ///< odometer acceleration after the scale correction
  double f_x_mps2 = 0.0;        ///< corrected transversal specific force
  double f_y_mps2 = 0.0;        ///< corrected forward specific force
};

/// d v_enu / d x (3 x size): v_enu error as a function of the error state.
Tc3dVelJac tc3d_velocity_jacobian(const Tc3dLinearization& lin);

/// Continuous-time error dynamics dx/dt = F x + G w. F (size x size) and Qc = G Q G^T.
Tc3dMat tc3d_f_matrix(const Tc3dLinearization& lin, const Tc3dConfig& config);
Tc3dMat tc3d_qc_matrix(const Tc3dLinearization& lin, const Tc3dConfig& config);

/// Nonlinear "true rates" used to check F numerically: the ENU position rate [m/s] and the
/// azimuth rate [rad/s] the mechanization would compute if its sensor corrections and azimuth
/// were changed by the error x (position errors enter only through the Earth model and are
/// ignored here, as in F). Row order: e, n, u, azimuth.
Eigen::Vector4d tc3d_true_rates(const Tc3dLinearization& lin, const Tc3dVec& x);

// ---------------------------------------------------------------------------------------------
// The filter
// ---------------------------------------------------------------------------------------------

/// What one GNSS epoch did (for KF-PCI and the tests).
struct Tc3dEpochSummary {
  double t_s = 0.0;
  int usable = 0;          ///< satellites that passed the usability checks
  int usable_systems = 0;  ///< distinct systems among them
  int pr_fused = 0;        ///< pseudorange updates fused
  int rate_fused = 0;      ///< rate updates fused
  int rejected = 0;        ///< updates rejected by the gate
  bool reset = false;      ///< the filter restarted from the epoch's fix
};

/// The usable satellites of an epoch and the distinct systems they come from.
struct Tc3dUsableCount {
  int satellites = 0;
  int systems = 0;
  /// Satellites a single-epoch fix needs from these systems: 3 + one clock per system (the
  /// rule of sensors::satellites_needed_for_fix, which nav cannot include; a test holds the
  /// two equal). 4 for GPS alone: fewer usable satellites are a partial outage.
  int needed_for_fix() const noexcept { return 3 + (systems < 1 ? 1 : systems); }
  bool full() const noexcept { return satellites >= needed_for_fix(); }
};

class Tc3dFilter {
 public:
  static constexpr std::size_t kRecordCapacity = 128;
  using RecordRing = UpdateRecordRing<kRecordCapacity>;

  explicit Tc3dFilter(const Tc3dConfig& config);

  /// Sets the start: position and azimuth from `start`, odometer speed `speed` until the
  /// first odometer sample, receiver clock bias [m] and drift [m/s]. The mechanization is
  /// initialised at the first IMU sample with t_s >= start.t_s (pitch and roll from it).
  void initialize(const NavSolution& start, double speed, double clock_bias_m, double clock_drift_mps);

  /// Mechanization step (and, at the covariance rate, a KF predict). Samples before
  /// initialize() or at non-increasing times throw DataError.
  void on_imu(const ImuSample& imu);
  void on_odometer(const OdoSample& odo);

  /// Fuses every usable satellite (pseudorange, then rate) at the current mechanization time;
  /// the epoch must be within one IMU interval of the last IMU sample (the filter does not
  /// extrapolate), else DataError. 0 usable satellites: nothing is fused.
  Tc3dEpochSummary on_gnss(const GnssEpoch& epoch);

  /// True when the observation passes the filter's checks (finite values, positive sigmas,
  /// elevation at or above the mask).
  bool usable(const GnssSatObservation& obs) const noexcept;
  /// The epoch's usable satellites and their systems.
  Tc3dUsableCount usable_count(const GnssEpoch& epoch) const noexcept;

  /// Pseudorange predicted from the current nominal position and clock (KF-PCI's reference).
  double predicted_pseudorange(const GnssSatObservation& obs) const;

  /// The navigation solution at the last IMU sample; after initialize() and before the first
  /// IMU sample, the start solution.
  NavSolution solution() const;
  bool initialized() const noexcept { return riss_ready_; }
  double clock_bias_m() const noexcept { return clock_bias_m_; }
  double clock_drift_mps() const noexcept { return clock_drift_mps_; }
  /// Inter-system bias states held (further systems seen since initialize()).
  int isb_count() const noexcept { return isb_count_; }
  /// The further system of ISB slot i < isb_count().
  GnssSystem isb_system(int slot) const noexcept { return isb_systems_[static_cast<std::size_t>(slot)]; }
  /// A system's inter-system bias [m] and its 1-sigma [m]: 0 and 0 for GPS (the reference),
  /// nullopt for a system not seen yet.
  std::optional<double> isb_m(GnssSystem system) const noexcept;
  /// The fix's receiver clock on GPS time [m]: GPS's own when the fix used GPS (or tells no
  /// systems), else a used system's clock less this filter's bias of that system.
  double gps_referenced_clock_m(const GnssFix& fix) const noexcept;
  std::optional<double> isb_sigma_m(GnssSystem system) const noexcept;
  /// The receiver clock bias in that system's pseudoranges: clock_bias_m() + isb_m(system) [m].
  double clock_bias_m(GnssSystem system) const noexcept;
  /// Nominal sensor-error estimates (accumulated feedback).
  double gyro_bias_radps() const noexcept { return gyro_bias_; }
  double odo_scale() const noexcept { return odo_scale_; }
  double accel_bias_f_mps2() const noexcept { return accel_bias_f_; }
  double accel_bias_x_mps2() const noexcept { return accel_bias_x_; }
  /// Covariance of the 10 states of Tc3dStates (the ISB rows and columns left out).
  Tc3dMat covariance() const noexcept;
  /// Every state's: Tc3dStates, then the isb_count() ISB states [size 10 + isb_count()].
  Eigen::MatrixXd full_covariance() const;
  const Riss3dState& riss_state() const noexcept { return riss_; }
  Tc3dLinearization linearization() const;
  const Tc3dConfig& config() const noexcept { return config_; }

  /// The latest update records (drain once per epoch; see UpdateRecordRing).
  RecordRing& records() noexcept { return records_; }
  const RecordRing& records() const noexcept { return records_; }

 private:
  // The velocity error [m/s, ENU] one sigma of the differentiated odometer speed's noise causes
  // through the pitch (Tc3dConfig::odo_period_s).
  Eigen::Vector3d pitch_noise_velocity_mps() const;
  void propagate_covariance(double dt_s);
  void apply_feedback();
  Eigen::Vector3d r_ecef() const;
  /// The antenna's position, r_ecef() + C_n^e C_b^n l_b [m, ECEF].
  Eigen::Vector3d antenna_ecef() const;
  Eigen::Vector3d v_ecef() const;

  // One error-state KF per ISB count (the variant's index); see Tc3dIsbStates.
  template <class Seq>
  struct KfOf;
  template <int... I>
  struct KfOf<std::integer_sequence<int, I...>> {
    using type = std::variant<ErrorStateKf<Tc3dIsbStates<I>::size>...>;
  };
  using KfVariant = KfOf<std::make_integer_sequence<int, kTc3dMaxIsb + 1>>::type;

  // Appends an ISB state for every usable system of the epoch not yet held (x is zero here:
  // the previous epoch's error was fed back).
  void add_isb_states(const GnssEpoch& epoch);
  template <int N>
  void add_isb_state(const ErrorStateKf<N>& kf, GnssSystem system);
  template <int N>
  void propagate(ErrorStateKf<N>& kf, double dt_s);
  template <int N>
  void fuse(ErrorStateKf<N>& kf, const GnssEpoch& epoch, Tc3dEpochSummary& sum);
  template <int N>
  void feedback(ErrorStateKf<N>& kf);
  template <int N>
  void restart(ErrorStateKf<N>& kf, const GnssFix& fix, bool azimuth);
  int isb_slot(GnssSystem system) const noexcept { return isb_slot_[system_index(system)]; }

  Tc3dConfig config_;
  KfVariant kf_;
  std::array<GnssSystem, kTc3dMaxIsb> isb_systems_{};
  std::array<int, kGnssSystemCount> isb_slot_{};  // slot of a system's ISB, -1: none (GPS: always)
  std::array<double, kTc3dMaxIsb> isb_m_{};
  int isb_count_ = 0;
  RecordRing records_;
  GateConfig gate_;
  OdometerDifferentiator odo_diff_;
  // The pitch's inputs over the last pitch_window odometer samples: the slope of their speeds
  // and the forward specific force averaged over each interval between them.
  OdometerDifferentiator pitch_diff_;
  std::array<double, OdometerDifferentiator::kMaxWindow> f_y_interval_mean_{};
  int f_y_intervals_ = 0;  // filled slots (at most pitch_window)
  int f_y_head_ = 0;       // next slot to write
  double f_y_window_mean_ = 0.0;
  double f_y_sum_ = 0.0;  // the current interval's samples
  int f_y_samples_ = 0;
  Riss3dState riss_;
  bool started_ = false;
  bool riss_ready_ = false;
  NavSolution start_;
  double speed_start_ = 0.0;
  bool have_odo_ = false;
  double last_odo_speed_ = 0.0;
  double clock_bias_m_ = 0.0;
  double clock_drift_mps_ = 0.0;
  double gyro_bias_ = 0.0;
  double odo_scale_ = 0.0;
  double accel_bias_f_ = 0.0;
  double accel_bias_x_ = 0.0;
  double last_imu_t_s_ = -std::numeric_limits<double>::infinity();
  int rejected_epochs_ = 0;  // consecutive epochs with most pseudoranges rejected
  void reset_to(const GnssFix& fix);
  double last_imu_dt_s_ = 0.01;
  double pending_dt_s_ = 0.0;  // mechanization time not yet covered by a covariance predict
  RissInput raw_;              // last raw sensor sample (odometer speed/acceleration before correction)
  RissInput corrected(const RissInput& raw) const noexcept;
  bool aided_ = false;
};

}  // namespace sumonav::nav
