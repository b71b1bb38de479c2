#pragma once
// Where a scenario's canyons are: for sample points on the roads (network x/y and the edge
// they lie on) and a set of sky epochs, how many satellites above the mask reach the antenna
// directly (LOS), by a single facade reflection (NLOS) or not at all (blocked), what the
// scenario's outage zones leave of them, the PDOP of the received ones, and whether a
// loosely coupled fix (satellites_needed_for_fix(systems received) received satellites, 4 for
// one system, and PDOP <= max_pdop) and tightly coupled aiding (>= 1 received satellite) are
// available, for all the receiver's systems together and for each system alone. Used by
// `sumonav canyon` (docs/canyon.md).
//
// Geometry only, deterministic, no RNG: the receiver's C/N0 (gain pattern, reflection loss,
// C/N0 noise) and its tracking threshold are NOT modelled here, so a weak NLOS or low
// satellite the receiver would drop (docs/gnss.md, "weak") counts as received. Time windows
// of a study are not applied either: they are times, not places. Zones are, by their rule:
// a tunnel cuts every satellite, an underpass those above its deck (blocked), a `visible`
// zone keeps the N highest, and a jammer cuts those whose nominal C/N0 (the receiver's
// elevation model and reflection loss, without its noise) minus the jammer's drop falls below
// the tracking threshold; a deep canyon changes errors, not counts, and is only drawn.
//
// Satellite directions are taken from the sky epoch's reference positions (no light-time or
// Earth-rotation correction: below 1e-3 deg, irrelevant for visibility). Angles in rad,
// azimuth clockwise from true north.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/maps/net_projection.hpp"
#include "sumonav/sensors/canyon_visibility.hpp"
#include "sumonav/sensors/gnss_availability.hpp"
#include "sumonav/sensors/gnss_config.hpp"
#include "sumonav/sensors/outage_schedule.hpp"
#include "sumonav/sensors/satellite_sky.hpp"

namespace sumonav::sensors {

/// One place to survey.
struct SurveyPoint {
  std::string edge_id;                             ///< SUMO edge it lies on (edge zones); may be empty
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();  ///< network x/y [m]
};

/// What reaches the antenna from one satellite above the mask.
enum class SurveySignal {
  los,      ///< direct path clear
  nlos,     ///< direct path blocked, received by a single facade reflection
  blocked,  ///< nothing arrives (also: every satellite when the antenna is inside a building)
  outage,   ///< would arrive, but an outage zone keeps only its N highest satellites
};
const char* to_string(SurveySignal s) noexcept;

struct SurveySatellite {
  int prn = 0;                 ///< PRN, or the GLONASS slot
  double azimuth_rad = 0.0;    ///< [0, 2 pi), clockwise from true north
  double elevation_rad = 0.0;  ///< >= its system's mask
  SurveySignal signal = SurveySignal::los;
  GnssSystem system = GnssSystem::gps;
};

/// One point at one epoch: the counts by signal, and the availability of the received (LOS +
/// NLOS) satellites (gnss_availability.hpp).
struct SurveyEpoch : EpochAvailability {
  int los = 0;
  int nlos = 0;
  int blocked = 0;
  int outage = 0;
  int received() const noexcept { return los + nlos; }
};

/// One point over all epochs surveyed.
struct PointSurvey {
  double mean_los = 0.0;
  double mean_nlos = 0.0;
  double mean_blocked = 0.0;
  double mean_outage = 0.0;
  double mean_received = 0.0;
  double lc_fix_fraction = 0.0;     ///< share of epochs with an LC fix, 0..1
  double tc_aiding_fraction = 0.0;  ///< share of epochs with TC aiding, 0..1
  double median_pdop = 0.0;         ///< over the epochs with a finite PDOP; NaN when none has one
  int min_received = 0;
  bool inside_building = false;
  int zone = -1;                                  ///< index of the zone in force, -1 for none
  PerSystem<double> mean_received_by_system{};    ///< each system's received satellites
  PerSystem<double> lc_fix_fraction_by_system{};  ///< share of epochs with a fix of that system alone
  PerSystem<double> median_pdop_by_system{};      ///< that system alone, as median_pdop; NaN when none
};

/// The highest elevation [rad] at which a building blocks the direct path, per azimuth.
struct MaskSample {
  double azimuth_rad = 0.0;    ///< clockwise from true north
  double elevation_rad = 0.0;  ///< 0: open down to the horizon; pi/2 inside a building
};

class CanyonSurvey {
 public:
  /// `projection`, `canyon` must outlive the survey. Uses the receiver's systems, mask_rad
  /// (and each system's own mask, per_system), antenna_height_m, nlos mode,
  /// max_reflection_distance_m and max_pdop, and for a jammer the C/N0 model with each
  /// system's cn0_offset_db; nothing else of `receiver`. Satellites of a system the receiver
  /// does not list are left out. `zones` are the scenario's outage zones (highest satellites kept, as in the
  /// receiver). Throws ConfigError as OutageSchedule does for a malformed zone.
  CanyonSurvey(const maps::NetProjection& projection, const CanyonVisibility& canyon, const GnssConfig& receiver,
               std::vector<OutageZone> zones);

  /// The antenna at a point (antenna_height_m above the ground).
  CanyonAntenna antenna(const SurveyPoint& point) const;
  /// Index of the outage zone in force at a point (the smallest visible count wins, as in the
  /// receiver), or -1.
  int zone_at(const SurveyPoint& point) const;

  /// Every satellite of `sky` above its system's mask at `point`, ascending (system, PRN),
  /// classified.
  std::vector<SurveySatellite> satellites(const SurveyPoint& point, const SkyEpoch& sky) const;
  /// Counts, PDOP and availability at `point` for one epoch.
  SurveyEpoch epoch(const SurveyPoint& point, const SkyEpoch& sky) const;
  /// The counts of one epoch from classified satellites (as satellites() returns them).
  SurveyEpoch summarize(const std::vector<SurveySatellite>& satellites) const;
  /// Aggregate over the epochs `epochs` (indices into `sky`). Throws DataError for an empty
  /// list or an index out of range.
  PointSurvey point(const SurveyPoint& point, const SatelliteSky& sky, const std::vector<std::size_t>& epochs) const;

  /// For azimuths 0, step, 2 step, ... < 2 pi, the highest elevation at which the direct path
  /// is blocked (CanyonVisibility::trace without reflections), found by bisection to 0.01 deg
  /// (blockage is monotone in elevation: walls stand on the ground, so a ray blocked at one
  /// elevation is blocked at every lower one). Throws ConfigError unless 0 < step <= 2 pi.
  std::vector<MaskSample> obstruction_mask(const CanyonAntenna& antenna, double azimuth_step_rad) const;

  const GnssConfig& receiver() const noexcept { return receiver_; }
  const std::vector<OutageZone>& zones() const noexcept { return schedule_.zones(); }

 private:
  const maps::NetProjection* projection_;
  const CanyonVisibility* canyon_;
  GnssConfig receiver_;
  OutageSchedule schedule_;  // zones only
};

}  // namespace sumonav::sensors
