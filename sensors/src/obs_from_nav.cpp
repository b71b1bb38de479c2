#include "obs_from_nav.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/atmosphere.hpp"
#include "sumonav/sensors/glonass_ephemeris.hpp"
#include "sumonav/sensors/gnss_fix.hpp"
#include "sumonav/sensors/kepler_ephemeris.hpp"
#include "sumonav/sensors/gnss_signals.hpp"
#include "sumonav/sensors/satellite_sky.hpp"

namespace sumonav::sensors::detail {
namespace {

// Elevation, azimuth and the receiver's model delays at a receiver position.
void geometry_at(const Eigen::Vector3d& r_rx, const RinexNav& nav, const GpsTime& t, GnssSatObservation& o) {
  const Geodetic p = ecef_to_geodetic(r_rx);
  const Eigen::Matrix3d c = rot_ecef_to_enu(p.lat_rad, p.lon_rad);
  const Eigen::Vector3d e = c * (o.r_sat_ecef - r_rx).normalized();
  o.elevation_rad = std::asin(std::clamp(e.z(), -1.0, 1.0));
  o.azimuth_rad = std::atan2(e.x(), e.y());
  if (o.azimuth_rad < 0.0) o.azimuth_rad += 2.0 * units::kPi;
  const std::array<double, 4> alpha = nav.has_klobuchar ? nav.ion_alpha : default_ion_alpha();
  const std::array<double, 4> beta = nav.has_klobuchar ? nav.ion_beta : default_ion_beta();
  // Klobuchar gives the L1 delay; the receiver scales it to each signal's carrier (1 for L1).
  o.iono_model_m = klobuchar_delay_l1_m(alpha, beta, p.lat_rad, p.lon_rad, o.azimuth_rad, o.elevation_rad, t.tow_s) *
                   iono_l1_scale(o.system, o.frequency_channel);
  o.tropo_model_m = saastamoinen_delay_m(p.lat_rad, p.h_m, o.elevation_rad, 0.7);
}

}  // namespace

bool ObsFromNav::has_records(GnssSystem system) const noexcept {
  switch (system) {
    case GnssSystem::galileo:
      return !nav_.galileo.empty();
    case GnssSystem::beidou:
      return !nav_.beidou.empty();
    case GnssSystem::glonass:
      return !nav_.glonass.empty();
    case GnssSystem::qzss:
      return !nav_.qzss.empty();
    case GnssSystem::gps:
      break;
  }
  return true;
}

std::optional<int> ObsFromNav::glonass_channel(int slot, const GpsTime& t) const {
  const GlonassEphemeris* eph = nearest_glonass_ephemeris(nav_.glonass, slot, t);
  return eph == nullptr ? std::nullopt : std::optional<int>(eph->frequency_channel);
}

bool ObsFromNav::satellite(GnssSatObservation& o, const GpsTime& t_rx, double t_s, std::size_t row,
                           LogWarnings& warnings) {
  const char letter = rinex_system_letter(o.system);
  const auto missing = [&](const char* age) {
    const std::string sat =
        std::string(1, letter) + std::to_string(o.prn) + " without an ephemeris within " + age + " (skipped)";
    warnings.add({"observation of " + sat, "observations of " + sat, ""}, t_s, row);
    return false;
  };
  if (o.system == GnssSystem::glonass) {
    const GlonassEphemeris* eph = nearest_glonass_ephemeris(nav_.glonass, o.prn, t_rx);
    if (eph == nullptr) return missing("30 min");
    if (eph->health != 0.0) {
      ++unhealthy_[{o.system, o.prn}];
      return false;
    }
    o.frequency_channel = eph->frequency_channel;
    GpsTime t_tx = t_rx.plus(-o.pseudorange_m / units::kSpeedOfLight);
    t_tx = t_tx.plus(-glonass_clock_correction(*eph, t_tx));
    const GlonassState state = glonass_satellite_state(*eph, t_tx);
    o.r_sat_ecef = state.r_m;
    o.v_sat_ecef = state.v_mps;
    o.sat_clock_m = units::kSpeedOfLight * glonass_clock_correction(*eph, t_tx);
    o.sat_clock_drift_mps = units::kSpeedOfLight * glonass_clock_drift(*eph);
    return true;
  }
  const std::vector<KeplerEphemeris>& records = o.system == GnssSystem::galileo  ? nav_.galileo
                                                : o.system == GnssSystem::beidou ? nav_.beidou
                                                : o.system == GnssSystem::qzss   ? nav_.qzss
                                                                                 : nav_.gps;
  const KeplerEphemeris* eph = nearest_ephemeris(records, o.prn, t_rx);
  if (eph == nullptr) return missing("4 h");
  // As RTKLIB does: a satellite flagged unhealthy is not used.
  if (eph->health != 0.0) {
    ++unhealthy_[{o.system, o.prn}];
    return false;
  }
  GpsTime t_tx = t_rx.plus(-o.pseudorange_m / units::kSpeedOfLight);
  const double dt_sv = kepler_clock_correction_l1(*eph, t_tx);
  t_tx = t_tx.plus(-dt_sv);
  o.r_sat_ecef = kepler_satellite_position(*eph, t_tx);
  o.v_sat_ecef = kepler_satellite_velocity(*eph, t_tx);
  o.sat_clock_m = units::kSpeedOfLight * kepler_clock_correction_l1(*eph, t_tx);
  o.sat_clock_drift_mps = units::kSpeedOfLight * kepler_clock_drift(*eph, t_tx);
  return true;
}

void ObsFromNav::complete_epoch(GnssEpoch& epoch, const GpsTime& t_rx, std::size_t row, LogWarnings& warnings) {
  // Geometry and model delays at this epoch's own fix: first without the models, then with
  // them (they move the fix by metres, the geometry by nothing that matters).
  std::vector<GnssSatObservation> unit = epoch.observations;
  for (GnssSatObservation& o : unit) o.sigma_m = 1.0;
  for (int pass = 0; pass < 2; ++pass) {
    const GnssFix fix = receiver_fix(unit, last_fix_ecef_);
    if (fix.valid) last_fix_ecef_ = geodetic_to_ecef(fix.position);
    if (last_fix_ecef_.norm() == 0.0) break;
    for (std::size_t i = 0; i < unit.size(); ++i) {
      geometry_at(last_fix_ecef_, nav_, t_rx, unit[i]);
      geometry_at(last_fix_ecef_, nav_, t_rx, epoch.observations[i]);
    }
  }
  if (last_fix_ecef_.norm() == 0.0 && !epoch.observations.empty()) {
    // No position yet (fewer than four satellites so far): no elevation or model delays to
    // give these satellites, so the epoch carries none (reported).
    const std::string what = "before the first fix (its observations are not used)";
    warnings.add({"epoch " + what, "epochs " + what, "observations"}, epoch.t_s, row,
                 static_cast<double>(epoch.observations.size()));
    epoch.observations.clear();
  }
}

void default_sigmas(GnssEpoch& epoch) {
  for (GnssSatObservation& o : epoch.observations) {
    const double s_el = std::max(std::sin(o.elevation_rad), 0.1);
    if (std::isnan(o.sigma_m)) o.sigma_m = 1.0 / s_el;
    if (std::isnan(o.sigma_rate_mps)) o.sigma_rate_mps = 0.1 / s_el;
  }
}

void ObsFromNav::finish(std::vector<std::string>& warnings) const {
  for (const auto& [sat, count] : unhealthy_) {
    warnings.push_back(path_ + ": " + std::string(1, rinex_system_letter(sat.first)) + std::to_string(sat.second) +
                       " excluded from " + std::to_string(count) + " observations: the navigation file (" + nav_.path +
                       ") flags it unhealthy (SV health not 0) in the ephemeris nearest in time");
  }
}

}  // namespace sumonav::sensors::detail
