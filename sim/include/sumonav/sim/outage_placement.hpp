#pragma once
// Auto-placed study outages: K outages of D seconds put on one vehicle's own drive where
// named conditions hold (high speed, slow speed, turns, straights, stops), as the seed placed
// its eight 120 s outages (section 8, Figure 11). Deterministic: the same drive and spec give
// the same windows.

#include <string>
#include <vector>

#include "sumonav/sensors/outage_schedule.hpp"

namespace sumonav::sim {

/// Drive conditions an auto-placed outage can be centred on.
enum class DriveCondition { high_speed, slow_speed, turns, straights, stops };

/// The condition's name as scenarios spell it ("high_speed", ...).
const char* drive_condition_name(DriveCondition c) noexcept;

/// `count` outages of `duration_s` placed on each studied vehicle's own drive, cycling
/// through `where` (one condition per outage, in order), at least `min_gap_s` apart and not
/// before `earliest_s` after the vehicle's navigation starts (the PCI training window).
struct AutoOutages {
  int count = 0;
  double duration_s = 120.0;          ///< [s]
  double min_gap_s = 60.0;            ///< between the end of one and the start of the next [s]
  double earliest_s = 300.0;          ///< after the navigation start [s]
  std::vector<DriveCondition> where;  ///< empty: spread evenly over the drive
  /// Satellites kept; several run the navigation once per count (see sensors::Outage).
  std::vector<int> visible{0};
  sensors::OutageSelection selection = sensors::OutageSelection::highest_elevation;
};

/// The truth at whole seconds, as the placement sees the drive.
struct DriveProfileSample {
  double t_s = 0.0;             ///< scenario time [s]
  double speed_mps = 0.0;       ///< horizontal speed [m/s]
  double yaw_rate_radps = 0.0;  ///< rate of change of azimuth [rad/s]
};

class TruthTrajectory;

/// The drive as the placement sees it: the truth at every whole second of scenario time in
/// [truth.start_s(), truth.end_s()]; speed = |(v_e, v_n)|, yaw rate = the azimuth's rate of
/// change (central difference over +-0.05 s, clamped to the truth's span; positive clockwise).
std::vector<DriveProfileSample> drive_profile(const TruthTrajectory& truth);

struct PlacedOutage {
  double start_s = 0.0;
  double duration_s = 0.0;
  std::string placed_by;  ///< the condition's name, or "spread"
};

/// Places spec.count outages on a drive. Candidates are windows [t, t + duration) inside
/// [nav_start_s + earliest_s, last profile instant], keeping min_gap_s from each other and
/// from the `taken` windows (the explicit outages, [start, end) pairs [s]). Outage i goes
/// where condition where[i % where.size()] scores best over the window among the candidates
/// still free: high_speed the highest mean speed, slow_speed the lowest mean speed while
/// moving, turns the largest mean |yaw rate|, straights the smallest mean |yaw rate| while
/// moving, stops the largest share of time at standstill. With `where` empty the outages are
/// spread evenly. The result is sorted by start time. Throws DataError naming the vehicle
/// (`where`) and how many outages fit when the drive cannot hold them all.
std::vector<PlacedOutage> place_outages(const std::vector<DriveProfileSample>& profile, double nav_start_s,
                                        const AutoOutages& spec, const std::vector<std::pair<double, double>>& taken,
                                        const std::string& where);

}  // namespace sumonav::sim
