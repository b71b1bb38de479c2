#include "sumonav/sensors/gnss_receiver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/atmosphere.hpp"
#include "sumonav/sensors/gnss_fix.hpp"
#include "sumonav/sensors/gnss_pvt.hpp"
#include "sumonav/sensors/gnss_signals.hpp"
#include "sumonav/sensors/tracking_noise.hpp"

namespace sumonav::sensors {
namespace {

constexpr double kC = units::kSpeedOfLight;
// Relative humidity of the receiver's standard atmosphere (RTKLIB's pntpos uses the same).
constexpr double kModelHumidity = 0.7;

double multipath_sigma_m(const GnssConfig& c, double elevation_rad) {
  return c.mp_sigma_zenith_m + c.mp_sigma_horizon_m * std::exp(-elevation_rad / c.mp_elevation_scale_rad);
}

struct Candidate {
  GnssSatObservation obs;
  std::size_t index = 0;  // position among the epoch's satellites
};

constexpr std::size_t kNotTraced = static_cast<std::size_t>(-1);

// A satellite above the horizon after the first pass: its geometry and its draws.
struct Sighting {
  std::size_t index = 0;  // position among the epoch's satellites
  Eigen::Vector3d r_tx = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_tx = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_enu = Eigen::Vector3d::Zero();
  double rho_m = 0.0;
  double lead_s = 0.0;  // reference lead minus the signal's travel time
  double el_rad = 0.0;
  double az_rad = 0.0;
  double n_cn0 = 0.0;
  double n_code = 0.0;
  double n_rate = 0.0;
  double n_mp_rate = 0.0;
  double mp = 0.0;                        // the multipath process's value this epoch
  std::optional<NotReceivedReason> lost;  // lost before the buildings are looked at
  std::size_t traced = kNotTraced;        // index of its signal among the traced ones
};

}  // namespace

GnssReceiver::GnssReceiver(const GnssConfig& config, const SatelliteSky& sky, const CanyonVisibility* canyon,
                           const OutageSchedule* outages, RngStream rng)
    : config_(config), sky_(&sky), canyon_(canyon), outages_(outages), rng_(rng) {
  for (std::array<long long, kMaxPrn>& epochs : multipath_epoch_) epochs.fill(-2);
  // The systems' sub-streams hang off the receiver stream's first output, read from a copy:
  // the receiver's own draws (clock, GPS satellites) are those of a GPS-only receiver.
  RngStream probe = rng_;
  const std::uint64_t receiver_key = probe.next_u64();
  for (const GnssSystem system : kAllGnssSystems) system_rng_.push_back(seeds::receiver_system(receiver_key, system));
  for (const GnssSystem system : config_.systems) {
    const std::size_t s = system_index(system);
    tracked_[s] = true;
    mask_rad_[s] = system_mask_rad(config_, system);
    // The first draw of the system's stream: a per-vehicle constant.
    if (system != GnssSystem::gps) isb_m_[s] = kC * config_.inter_system_bias_sigma_s * system_rng_[s].normal();
  }
  const double dt = 1.0 / sky.rate_hz();
  // Two-state clock (bias, drift) driven by white frequency noise S_f = h0 / 2 and random-walk
  // frequency noise S_g = 2 pi^2 h_-2 (Brown & Hwang, sec. 9.3); exact discrete covariance.
  const double s_f = config_.clock_h0 / 2.0;
  const double s_g = 2.0 * units::kPi * units::kPi * config_.clock_h_minus2;
  const double q_bb = kC * kC * (s_f * dt + s_g * dt * dt * dt / 3.0);
  const double q_bd = kC * kC * (s_g * dt * dt / 2.0);
  const double q_dd = kC * kC * (s_g * dt);
  const double l00 = std::sqrt(q_bb);
  const double l10 = l00 > 0.0 ? q_bd / l00 : 0.0;
  clock_chol_ = {l00, l10, std::sqrt(std::max(0.0, q_dd - l10 * l10))};
  clock_bias_m_ = kC * config_.clock_bias_initial_sigma_s * rng_.normal();
  clock_drift_mps_ = kC * config_.clock_drift_initial_sigma * rng_.normal();
  multipath_unit_ = GaussMarkov(1.0, config_.mp_correlation_s, dt);
  if (outages_ != nullptr && canyon_ == nullptr) {
    for (const OutageZone& z : outages_->zones()) {
      if (!z.polygon_m.empty()) {
        throw ConfigError("outage zone '" + z.name + "'",
                          "a polygon zone needs the network's projection (a CanyonVisibility) to place the antenna");
      }
      if (z.rule == ZoneRule::jammer) {
        throw ConfigError("outage zone '" + z.name + "'",
                          "a jammer zone needs the network's projection (a CanyonVisibility) to place the antenna");
      }
    }
  }
}

GnssEpoch GnssReceiver::observe(std::size_t k, const TruthSample& truth, std::string_view edge_id) {
  if (k >= sky_->epochs()) {
    throw DataError("GNSS receiver", "epoch " + std::to_string(k) + " is past the scenario's last epoch " +
                                         std::to_string(sky_->epochs() - 1));
  }
  if (last_epoch_ && k <= *last_epoch_) {
    throw DataError("GNSS receiver",
                    "epoch " + std::to_string(k) + " does not follow epoch " + std::to_string(*last_epoch_));
  }
  const SkyEpoch& sky = sky_->epoch(k);
  if (std::abs(truth.t_s - sky.t_s) > 1e-6) {
    throw DataError("GNSS receiver", "truth at t = " + std::to_string(truth.t_s) +
                                         " s given for the GNSS epoch at t = " + std::to_string(sky.t_s) + " s");
  }
  if (last_epoch_) {
    const double step_s = 1.0 / sky_->rate_hz();
    // A gap of several epochs takes several clock steps, so the clock's statistics do not
    // depend on when the receiver was asked.
    for (std::size_t step = *last_epoch_; step < k; ++step) {
      const double w0 = rng_.normal();
      const double w1 = rng_.normal();
      clock_bias_m_ += clock_drift_mps_ * step_s + clock_chol_[0] * w0;
      clock_drift_mps_ += clock_chol_[1] * w0 + clock_chol_[2] * w1;
    }
  }
  last_epoch_ = k;

  GnssEpoch out;
  out.t_s = sky.t_s;
  out.true_clock_bias_m = clock_bias_m_;
  out.true_clock_drift_mps = clock_drift_mps_;
  out.true_inter_system_bias_m = isb_m_;

  const Geodetic& p = truth.position;
  const Eigen::Vector3d r_rx = geodetic_to_ecef(p);
  const Eigen::Matrix3d c_enu = rot_ecef_to_enu(p.lat_rad, p.lon_rad);
  const Eigen::Vector3d v_rx = c_enu.transpose() * truth.v_enu;
  std::optional<CanyonAntenna> antenna;
  if (canyon_ != nullptr) antenna = canyon_->locate(p, config_.antenna_height_m);
  const bool errors = config_.errors_enabled;
  const double tow = sky.t_gps.tow_s;
  // What the schedule imposes here and now: a pure look-up (no draws). Its neutral values
  // (factor 1, drop 0, deck at +infinity) leave every number below exactly as without it.
  OutageEffects zone;
  if (outages_ != nullptr && !outages_->empty()) {
    zone = outages_->effects(sky.t_s, edge_id, antenna ? antenna->xy_m : Eigen::Vector2d::Zero());
  }

  // Two passes. The first solves every satellite's geometry and makes its draws, in the
  // satellites' order, and lists those the buildings must decide; their signals are traced
  // together (one reflection search for all the blocked ones); the second builds the
  // observations in the same order. Nothing in the second pass draws.
  std::vector<Sighting> sightings;
  sightings.reserve(sky.satellites.size());
  std::vector<double> traced_az;
  std::vector<double> traced_el;
  traced_az.reserve(sky.satellites.size());
  traced_el.reserve(sky.satellites.size());
  for (std::size_t i = 0; i < sky.satellites.size(); ++i) {
    const SatelliteState& s = sky.satellites[i];
    const std::size_t sys = system_index(s.system);
    if (!tracked_[sys]) continue;  // not searched for: no draws, not listed
    // Transmit time: the satellite state extrapolated to t - tau, rotated into the ECEF
    // frame of reception; three passes converge to < 1e-9 m.
    double tau = kReferenceLead_s;
    Eigen::Vector3d r_tx = s.r_ecef;
    Eigen::Vector3d los = Eigen::Vector3d::Zero();
    double rho = 0.0;
    for (int pass = 0; pass < 4; ++pass) {
      const double d = kReferenceLead_s - tau;
      r_tx = s.r_ecef + s.v_ecef * d + 0.5 * d * d * s.a_ecef;
      los = sagnac_rotate(r_tx, tau) - r_rx;
      rho = los.norm();
      tau = rho / kC;
    }
    const double d = kReferenceLead_s - tau;
    const Eigen::Vector3d v_tx = s.v_ecef + s.a_ecef * d;
    const Eigen::Vector3d e_ecef = los / rho;
    const Eigen::Vector3d e_enu = c_enu * e_ecef;
    const double el = std::asin(std::clamp(e_enu.z(), -1.0, 1.0));
    if (el <= 0.0) continue;
    double az = std::atan2(e_enu.x(), e_enu.y());
    if (az < 0.0) az += 2.0 * units::kPi;

    // The same draws, in a fixed order, for every satellite above the horizon, whatever the
    // mask, the buildings or the outage schedule then do to it: a satellite's noise never
    // depends on which other satellites were received (common random numbers across canyon
    // and outage variants). Multipath evolves while the satellite is above the horizon.
    // GPS satellites draw from the receiver's stream, every other system from its own, so
    // adding a system leaves the GPS satellites' noise unchanged.
    RngStream& rng = s.system == GnssSystem::gps ? rng_ : system_rng_[sys];
    const auto slot = static_cast<std::size_t>(s.prn) % kMaxPrn;
    double& mp = multipath_[sys][slot];
    long long& mp_epoch = multipath_epoch_[sys][slot];
    const double n_cn0 = rng.normal();
    const double n_code = rng.normal();
    const double n_rate = rng.normal();
    const double n_mp_rate = rng.normal();
    if (mp_epoch == static_cast<long long>(k) - 1) {
      mp = multipath_unit_.phi() * mp + std::sqrt(1.0 - multipath_unit_.phi() * multipath_unit_.phi()) * rng.normal();
    } else {
      mp = rng.normal();  // rose, or the receiver started: stationary start
    }
    mp_epoch = static_cast<long long>(k);

    Sighting& sight = sightings.emplace_back();
    sight.index = i;
    sight.r_tx = r_tx;
    sight.v_tx = v_tx;
    sight.e_enu = e_enu;
    sight.rho_m = rho;
    sight.lead_s = d;
    sight.el_rad = el;
    sight.az_rad = az;
    sight.n_cn0 = n_cn0;
    sight.n_code = n_code;
    sight.n_rate = n_rate;
    sight.n_mp_rate = n_mp_rate;
    sight.mp = mp;
    if (zone.tunnel) {
      sight.lost = NotReceivedReason::no_signal;
    } else if (el < mask_rad_[sys]) {
      sight.lost = NotReceivedReason::below_mask;
    } else if (el > zone.blocked_above_rad) {  // an underpass's deck
      sight.lost = NotReceivedReason::blocked;
    } else if (antenna && canyon_->has_buildings() && !antenna->inside_building) {
      sight.traced = traced_az.size();
      traced_az.push_back(az);
      traced_el.push_back(el);
    }
  }
  std::vector<SignalGeometry> traced(traced_az.size());
  if (!traced.empty()) {
    canyon_->trace_all(*antenna, traced_az, traced_el, config_.nlos == NlosMode::reflect,
                       config_.max_reflection_distance_m, traced);
  }

  std::vector<Candidate> received;
  received.reserve(sightings.size());
  out.missing.reserve(sightings.size());
  for (const Sighting& sight : sightings) {
    const std::size_t i = sight.index;
    const SatelliteState& s = sky.satellites[i];
    const std::size_t sys = system_index(s.system);
    const Eigen::Vector3d& r_tx = sight.r_tx;
    const Eigen::Vector3d& v_tx = sight.v_tx;
    const Eigen::Vector3d& e_enu = sight.e_enu;
    const double rho = sight.rho_m;
    const double d = sight.lead_s;
    const double el = sight.el_rad;
    const double az = sight.az_rad;
    const double n_cn0 = sight.n_cn0;
    const double n_code = sight.n_code;
    const double n_rate = sight.n_rate;
    const double n_mp_rate = sight.n_mp_rate;
    const double mp = sight.mp;
    GnssSatMissing missing{s.system, s.prn, el, az, NotReceivedReason::below_mask};
    if (sight.lost) {
      missing.reason = *sight.lost;
      out.missing.push_back(missing);
      continue;
    }
    const SignalGeometry geometry = sight.traced != kNotTraced ? traced[sight.traced] : SignalGeometry{};
    if (geometry.kind == SignalGeometry::Kind::blocked) {
      missing.reason = NotReceivedReason::blocked;
      out.missing.push_back(missing);
      continue;
    }
    const bool nlos = geometry.kind == SignalGeometry::Kind::nlos;

    const double one_minus_sin = 1.0 - std::sin(el);
    double cn0 =
        config_.cn0_zenith_dbhz - (config_.cn0_zenith_dbhz - config_.cn0_horizon_dbhz) * one_minus_sin * one_minus_sin;
    cn0 += config_.per_system[sys].cn0_offset_db;  // the signal's received power against GPS C/A
    if (nlos) cn0 -= config_.reflection_loss_db;
    if (errors) cn0 += config_.cn0_noise_db * n_cn0;
    cn0 -= zone.cn0_drop_db;  // a jammer; the tracking noise below follows this C/N0
    if (cn0 < config_.tracking_threshold_dbhz) {
      missing.reason = NotReceivedReason::weak;
      out.missing.push_back(missing);
      continue;
    }

    GnssSatObservation o;
    o.system = s.system;
    o.prn = s.prn;
    o.frequency_channel = s.frequency_channel;
    o.elevation_rad = el;
    o.azimuth_rad = az;
    o.cn0_dbhz = cn0;
    o.r_sat_ecef = r_tx;
    o.v_sat_ecef = v_tx;
    o.sat_clock_m = kC * (s.clock_s + s.clock_drift * d);
    o.sat_clock_drift_mps = kC * s.clock_drift;
    // Klobuchar's L1 delay on this carrier (exactly itself on L1).
    o.iono_model_m = klobuchar_delay_l1_m(sky_->ion_alpha(), sky_->ion_beta(), p.lat_rad, p.lon_rad, az, el, tow) *
                     iono_l1_scale(s.system, s.frequency_channel);
    o.tropo_model_m = saastamoinen_delay_m(p.lat_rad, p.h_m, el, kModelHumidity);
    o.path = nlos ? SignalPath::nlos : SignalPath::los;
    // A deep canyon lengthens the reflection's excess path (and its rate) by its factor.
    o.nlos_delay_m = nlos ? geometry.extra_delay_m * zone.nlos_delay_factor : 0.0;

    const double sigma_code = dll_sigma_m(s.system, cn0, config_.dll_bandwidth_hz, config_.correlator_spacing_chips,
                                          config_.coherent_integration_s);
    const double sigma_fll = fll_sigma_mps(cn0, config_.fll_bandwidth_hz, config_.coherent_integration_s,
                                           carrier_wavelength_m(s.system, s.frequency_channel));
    // A deep canyon scales the multipath envelope, so the same unit Gauss-Markov value (and
    // the same rate draw) give factor-times-larger errors and the budget below grows alike.
    const double sigma_mp = multipath_sigma_m(config_, el) * zone.multipath_factor;
    const double mp_envelope_max = config_.mp_sigma_zenith_m + config_.mp_sigma_horizon_m;
    const double mp_rate_sigma = config_.mp_rate_sigma_mps * zone.multipath_factor;
    const double mp_rate_scale = mp_envelope_max > 0.0 ? sigma_mp / mp_envelope_max : 0.0;
    double error = 0.0;
    double rate_error = 0.0;
    if (errors) {
      // The ionosphere only ever delays the code: a scale below -1 would advance it.
      const double iono_residual = o.iono_model_m * std::max(s.iono_scale, -1.0);
      const double tropo_residual =
          sky_->tropo_wet_residual_m() * niell_mapping(sky_->day_of_year(), p.lat_rad, p.h_m, el).wet;
      error = iono_residual + tropo_residual + s.sis_error_m + sigma_mp * mp + o.nlos_delay_m + sigma_code * n_code;
      rate_error = sigma_fll * n_rate + config_.mp_rate_sigma_mps * mp_rate_scale * n_mp_rate;
      if (nlos) {
        // The excess path 2 d_perp (d.n) grows as the antenna moves away from the wall.
        rate_error += 2.0 * geometry.facade_normal_enu.dot(truth.v_enu) * geometry.facade_normal_enu.dot(e_enu) *
                      zone.nlos_delay_factor;
      }
    } else {
      o.nlos_delay_m = 0.0;
    }
    const double rate_geometric = geometric_range_rate(r_tx, v_tx, r_rx, v_rx);
    o.pseudorange_m = rho + (clock_bias_m_ + isb_m_[sys]) - o.sat_clock_m + o.iono_model_m + o.tropo_model_m + error;
    o.pseudorange_rate_mps = rate_geometric + clock_drift_mps_ - o.sat_clock_drift_mps + rate_error;
    o.true_error_m = error;
    o.true_rate_error_mps = rate_error;
    // The receiver's own error budget (it cannot tell NLOS from LOS): tracking noise at this
    // C/N0, the multipath envelope at this elevation and the broadcast residuals.
    const double iono_budget = config_.iono_scale_sigma * o.iono_model_m;
    o.sigma_m = std::sqrt(sigma_code * sigma_code + sigma_mp * sigma_mp +
                          config_.orbit_clock_sigma_m * config_.orbit_clock_sigma_m + iono_budget * iono_budget);
    o.sigma_rate_mps = std::sqrt(sigma_fll * sigma_fll + mp_rate_sigma * mp_rate_sigma);
    received.push_back({o, i});
  }

  // Everything below removes satellites after the draws above, so a satellite that stays
  // sees exactly the errors it would see without outages.
  const bool no_signal = antenna && antenna->inside_building;
  const std::optional<OutageLimit>& limit = zone.limit;
  if (limit && static_cast<std::size_t>(limit->visible) < received.size()) {
    if (limit->selection == OutageSelection::highest_elevation) {
      std::stable_sort(received.begin(), received.end(), [](const Candidate& a, const Candidate& b) {
        return a.obs.elevation_rad > b.obs.elevation_rad;
      });
    } else {
      const int source = limit->source;
      std::stable_sort(received.begin(), received.end(), [&](const Candidate& a, const Candidate& b) {
        return outages_->random_rank(source, a.obs.system, a.obs.prn) <
               outages_->random_rank(source, b.obs.system, b.obs.prn);
      });
    }
    for (std::size_t i = static_cast<std::size_t>(limit->visible); i < received.size(); ++i) {
      const GnssSatObservation& o = received[i].obs;
      out.missing.push_back({o.system, o.prn, o.elevation_rad, o.azimuth_rad, NotReceivedReason::outage});
    }
    received.resize(static_cast<std::size_t>(limit->visible));
    std::sort(received.begin(), received.end(),
              [](const Candidate& a, const Candidate& b) { return a.index < b.index; });
  }
  out.observations.reserve(received.size());
  for (const Candidate& c : received) {
    if (no_signal) {
      out.missing.push_back(
          {c.obs.system, c.obs.prn, c.obs.elevation_rad, c.obs.azimuth_rad, NotReceivedReason::no_signal});
    } else {
      out.observations.push_back(c.obs);
    }
  }
  std::sort(out.missing.begin(), out.missing.end(), [](const GnssSatMissing& a, const GnssSatMissing& b) {
    return a.system != b.system ? a.system < b.system : a.prn < b.prn;
  });

  out.fix = receiver_fix(out.observations, last_fix_ecef_, config_.max_pdop);
  if (out.fix.valid) last_fix_ecef_ = geodetic_to_ecef(out.fix.position);
  return out;
}

}  // namespace sumonav::sensors
