#pragma once
// One equipped vehicle of a study from its truth to its scored outages: the sensors of
// vehicle_sensors.hpp stream straight into a NavSession (nothing is written in between), the
// study outages are the scenario's explicit ones plus the auto-placed ones on this drive.
// A whole drive is the unit of work: it depends only on (truth, track, suite, config), so
// vehicles can run in any order or on any thread.

#include <functional>
#include <string>
#include <vector>

#include "sumonav/results/run_results.hpp"
#include "sumonav/sim/nav_session.hpp"
#include "sumonav/sim/outage_placement.hpp"
#include "sumonav/sim/truth_builder.hpp"
#include "sumonav/sim/vehicle_sensors.hpp"

namespace sumonav::sim {

struct PipelineConfig {
  NavSessionConfig nav;
  std::vector<sensors::Outage> explicit_outages;  ///< scenario times, for every vehicle
  std::vector<AutoOutages> auto_outages;          ///< placed on each vehicle's own drive
  bool keep_sky = false;                          ///< record the satellites' paths for the sky plot
  double sky_interval_s = 30.0;                   ///< between sky-plot samples [s]
  /// Optional: every output instant of every filter (nav_*.csv).
  std::function<void(const NavRow&)> rows;
};

struct VehicleRun {
  results::VehicleResult vehicle;
  std::vector<results::OutageResult> outages;
  std::vector<results::Track> tracks;
  std::vector<results::SkyTrack> sky;
};

/// Runs the sensors and the navigation of one vehicle. The auto outages are placed with the
/// navigation start taken as the truth's first instant at nav.start_speed_mps (the receiver's
/// first moving fix is not known before the drive is run). A drive too short for its auto
/// outages, or without a moving fix, is returned with `skipped_reason` set and no outages.
/// Throws DataError / ConfigError from the models and filters.
VehicleRun run_vehicle(const TruthTrajectory& truth, const VehicleTrack& track, const SensorSuite& suite,
                       const PipelineConfig& config);

/// The outages of one vehicle: the explicit ones, then the auto ones placed around them on
/// its drive profile (drive_profile of its truth), sorted by start. Throws DataError (from
/// place_outages) when they do not fit.
std::vector<sensors::Outage> vehicle_outages(const std::vector<DriveProfileSample>& profile, double truth_start_s,
                                             const PipelineConfig& config, const std::string& vehicle);

}  // namespace sumonav::sim
