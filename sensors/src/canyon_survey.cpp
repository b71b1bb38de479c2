// Canyon survey: satellite visibility, zones, PDOP and fix availability at sample points
// (canyon_survey.hpp).

#include "sumonav/sensors/canyon_survey.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::sensors {
namespace {

// The receiver's local frame at a point: ECEF position and the ECEF -> ENU rotation.
struct ReceiverFrame {
  Eigen::Vector3d r_ecef;
  Eigen::Matrix3d c_enu;
};

ReceiverFrame frame_at(const maps::NetProjection& projection, const SurveyPoint& p) {
  const Geodetic g = projection.to_geodetic(p.xy_m.x(), p.xy_m.y(), 0.0);
  return {geodetic_to_ecef(g), rot_ecef_to_enu(g.lat_rad, g.lon_rad)};
}

bool listed(const std::vector<GnssSystem>& systems, GnssSystem g) {
  return std::find(systems.begin(), systems.end(), g) != systems.end();
}

}  // namespace

const char* to_string(SurveySignal s) noexcept {
  switch (s) {
    case SurveySignal::los:
      return "los";
    case SurveySignal::nlos:
      return "nlos";
    case SurveySignal::blocked:
      return "blocked";
    case SurveySignal::outage:
      return "outage";
  }
  return "?";
}

CanyonSurvey::CanyonSurvey(const maps::NetProjection& projection, const CanyonVisibility& canyon,
                           const GnssConfig& receiver, std::vector<OutageZone> zones)
    : projection_(&projection),
      canyon_(&canyon),
      receiver_(receiver),
      schedule_({}, std::move(zones), 0, "canyon survey") {}

CanyonAntenna CanyonSurvey::antenna(const SurveyPoint& point) const {
  const Geodetic g = projection_->to_geodetic(point.xy_m.x(), point.xy_m.y(), 0.0);
  CanyonAntenna a = canyon_->locate(g, receiver_.antenna_height_m);
  // The round trip through WGS84 moves the point by nanometres; keep the caller's own.
  a.xy_m = point.xy_m;
  a.xyz_m = {point.xy_m.x(), point.xy_m.y(), receiver_.antenna_height_m};
  return a;
}

int CanyonSurvey::zone_at(const SurveyPoint& point) const {
  // The zone whose satellite count binds, else the first in force (an underpass or a jammer
  // sets no count).
  const OutageEffects effects = schedule_.effects(0.0, point.edge_id, point.xy_m);
  if (effects.limit) return -1 - effects.limit->source;
  return effects.zones.empty() ? -1 : effects.zones.front().zone;
}

std::vector<SurveySatellite> CanyonSurvey::satellites(const SurveyPoint& point, const SkyEpoch& sky) const {
  const ReceiverFrame f = frame_at(*projection_, point);
  const CanyonAntenna a = antenna(point);
  const bool reflect = receiver_.nlos == NlosMode::reflect;
  std::vector<SurveySatellite> out;
  for (const SatelliteState& s : sky.satellites) {
    if (!listed(receiver_.systems, s.system)) continue;
    const double mask_rad = system_mask_rad(receiver_, s.system);
    const Eigen::Vector3d e_enu = f.c_enu * (s.r_ecef - f.r_ecef).normalized();
    const double el = std::asin(std::clamp(e_enu.z(), -1.0, 1.0));
    if (el <= 0.0 || el < mask_rad) continue;
    double az = std::atan2(e_enu.x(), e_enu.y());
    if (az < 0.0) az += 2.0 * units::kPi;
    SurveySatellite sat{s.prn, az, el, SurveySignal::los, s.system};
    if (a.inside_building) sat.signal = SurveySignal::blocked;
    out.push_back(sat);
  }
  if (!a.inside_building && canyon_->has_buildings() && !out.empty()) {
    // Every satellite's signal at once: the blocked ones share one reflection search.
    std::vector<double> az(out.size());
    std::vector<double> el(out.size());
    for (std::size_t k = 0; k < out.size(); ++k) {
      az[k] = out[k].azimuth_rad;
      el[k] = out[k].elevation_rad;
    }
    std::vector<SignalGeometry> signals(out.size());
    canyon_->trace_all(a, az, el, reflect, receiver_.max_reflection_distance_m, signals);
    for (std::size_t k = 0; k < out.size(); ++k) {
      const SignalGeometry::Kind kind = signals[k].kind;
      out[k].signal = kind == SignalGeometry::Kind::los    ? SurveySignal::los
                      : kind == SignalGeometry::Kind::nlos ? SurveySignal::nlos
                                                           : SurveySignal::blocked;
    }
  }
  std::sort(out.begin(), out.end(), [](const SurveySatellite& x, const SurveySatellite& y) {
    return x.system != y.system ? system_index(x.system) < system_index(y.system) : x.prn < y.prn;
  });
  const OutageEffects zone = schedule_.effects(sky.t_s, point.edge_id, point.xy_m);
  for (SurveySatellite& sat : out) {
    const bool received = sat.signal == SurveySignal::los || sat.signal == SurveySignal::nlos;
    if (sat.elevation_rad > zone.blocked_above_rad && sat.signal != SurveySignal::outage) {
      sat.signal = SurveySignal::blocked;  // an underpass's deck
    } else if (received && zone.tunnel) {
      sat.signal = SurveySignal::outage;
    } else if (received && zone.cn0_drop_db > 0.0) {
      // The receiver's C/N0 model without its noise, as in GnssReceiver::observe.
      const double one_minus_sin = 1.0 - std::sin(sat.elevation_rad);
      double cn0 = receiver_.cn0_zenith_dbhz -
                   (receiver_.cn0_zenith_dbhz - receiver_.cn0_horizon_dbhz) * one_minus_sin * one_minus_sin +
                   receiver_.per_system[system_index(sat.system)].cn0_offset_db;
      if (sat.signal == SurveySignal::nlos) cn0 -= receiver_.reflection_loss_db;
      if (cn0 - zone.cn0_drop_db < receiver_.tracking_threshold_dbhz) sat.signal = SurveySignal::outage;
    }
  }
  // A zone keeps the N highest received satellites (ties to the lower system, then PRN), as
  // the receiver.
  const std::optional<OutageLimit>& limit = zone.limit;
  if (limit) {
    std::vector<std::size_t> received;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i].signal == SurveySignal::los || out[i].signal == SurveySignal::nlos) received.push_back(i);
    }
    std::stable_sort(received.begin(), received.end(),
                     [&](std::size_t x, std::size_t y) { return out[x].elevation_rad > out[y].elevation_rad; });
    for (std::size_t k = static_cast<std::size_t>(std::max(limit->visible, 0)); k < received.size(); ++k) {
      out[received[k]].signal = SurveySignal::outage;
    }
  }
  return out;
}

SurveyEpoch CanyonSurvey::summarize(const std::vector<SurveySatellite>& satellites) const {
  SurveyEpoch e;
  std::vector<ReceivedDirection> received;
  for (const SurveySatellite& s : satellites) {
    switch (s.signal) {
      case SurveySignal::los:
        ++e.los;
        break;
      case SurveySignal::nlos:
        ++e.nlos;
        break;
      case SurveySignal::blocked:
        ++e.blocked;
        break;
      case SurveySignal::outage:
        ++e.outage;
        break;
    }
    if (s.signal == SurveySignal::los || s.signal == SurveySignal::nlos) {
      received.push_back({s.system, s.azimuth_rad, s.elevation_rad});
    }
  }
  static_cast<EpochAvailability&>(e) = epoch_availability(received, receiver_.max_pdop);
  return e;
}

SurveyEpoch CanyonSurvey::epoch(const SurveyPoint& point, const SkyEpoch& sky) const {
  return summarize(satellites(point, sky));
}

PointSurvey CanyonSurvey::point(const SurveyPoint& point, const SatelliteSky& sky,
                                const std::vector<std::size_t>& epochs) const {
  if (epochs.empty()) throw DataError("canyon survey", "no epoch to survey");
  PointSurvey p;
  p.inside_building = antenna(point).inside_building;
  p.zone = zone_at(point);
  p.min_received = std::numeric_limits<int>::max();
  AvailabilityTally tally;
  for (const std::size_t k : epochs) {
    if (k >= sky.epochs()) {
      throw DataError("canyon survey", "epoch " + std::to_string(k) + " is past the sky's last epoch " +
                                           std::to_string(sky.epochs() == 0 ? 0 : sky.epochs() - 1));
    }
    const SurveyEpoch e = epoch(point, sky.epoch(k));
    p.mean_los += e.los;
    p.mean_nlos += e.nlos;
    p.mean_blocked += e.blocked;
    p.mean_outage += e.outage;
    p.min_received = std::min(p.min_received, e.received());
    tally.add(e);
  }
  const auto n = static_cast<double>(epochs.size());
  p.mean_los /= n;
  p.mean_nlos /= n;
  p.mean_blocked /= n;
  p.mean_outage /= n;
  const AvailabilityShare& all = tally.combined();
  p.mean_received = all.mean_received();
  p.lc_fix_fraction = all.lc_fix_fraction();
  p.tc_aiding_fraction = all.tc_aiding_fraction();
  p.median_pdop = all.median_pdop();
  for (const GnssSystem g : kAllGnssSystems) {
    const AvailabilityShare& one = tally.system(g);
    p.mean_received_by_system[system_index(g)] = one.mean_received();
    p.lc_fix_fraction_by_system[system_index(g)] = one.lc_fix_fraction();
    p.median_pdop_by_system[system_index(g)] = one.median_pdop();
  }
  return p;
}

std::vector<MaskSample> CanyonSurvey::obstruction_mask(const CanyonAntenna& antenna, double azimuth_step_rad) const {
  if (!(azimuth_step_rad > 0.0 && azimuth_step_rad <= 2.0 * units::kPi)) {
    throw ConfigError("obstruction mask",
                      "azimuth step " + std::to_string(azimuth_step_rad) + " rad is not in (0, 2 pi]");
  }
  const double half_pi = 0.5 * units::kPi;
  const double tolerance = units::deg_to_rad(0.01);
  const double lowest = units::deg_to_rad(0.01);  // the horizon itself is never clear
  std::vector<MaskSample> out;
  const auto steps = static_cast<std::size_t>(std::ceil(2.0 * units::kPi / azimuth_step_rad - 1e-9));
  for (std::size_t i = 0; i < steps; ++i) {
    const double az = static_cast<double>(i) * azimuth_step_rad;
    MaskSample m{az, 0.0};
    if (antenna.inside_building) {
      m.elevation_rad = half_pi;
    } else if (canyon_->has_buildings()) {
      const auto blocked = [&](double el) {
        return canyon_->trace(antenna, az, el, false, 0.0).kind == SignalGeometry::Kind::blocked;
      };
      if (blocked(lowest)) {
        double lo = lowest;   // blocked
        double hi = half_pi;  // clear (the zenith always is, outside a building)
        if (blocked(hi - tolerance)) {
          lo = hi;
        } else {
          hi -= tolerance;
          while (hi - lo > tolerance) {
            const double mid = 0.5 * (lo + hi);
            (blocked(mid) ? lo : hi) = mid;
          }
        }
        m.elevation_rad = 0.5 * (lo + hi);
      }
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace sumonav::sensors
