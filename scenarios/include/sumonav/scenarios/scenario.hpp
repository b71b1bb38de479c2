#pragma once
// A scenario: everything one sumonav run needs, validated and in SI units. Loaded from YAML
// (docs/scenarios.md) by load_scenario(), the one loader; later issues add their sections
// (sensors, GNSS, outages, navigation) to it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/gps_time.hpp"
#include "sumonav/maps/building_polygons.hpp"
#include "sumonav/sensors/error_sources.hpp"
#include "sumonav/sensors/gnss_config.hpp"
#include "sumonav/sensors/imu_config.hpp"
#include "sumonav/sensors/odometer_config.hpp"
#include "sumonav/sensors/outage_schedule.hpp"
#include "sumonav/sensors/satellite_sky.hpp"
#include "sumonav/sim/nav_session.hpp"
#include "sumonav/sim/outage_placement.hpp"
#include "sumonav/sim/sumo_simulation.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::scenarios {

/// Which vehicles carry the sensors and are studied.
struct Equipped {
  std::vector<std::string> vehicles;  ///< named vehicles (SUMO ids)
  /// Additionally this many other vehicles: the first to depart that sim::equipped_by_draw
  /// picks (a seeded per-vehicle draw), so the choice does not depend on the order of ids.
  int random = 0;
};

/// The vehicles' inertial sensors.
struct SensorSettings {
  std::string imu_preset = "adi-mems";
  sensors::ImuConfig imu = sensors::imu_preset("adi-mems");  ///< the preset with the overrides
  sensors::OdometerConfig odometer;
  /// sensors.errors: the error sources that act (nullopt: all). The others are switched off
  /// after their draws, as the error-source ablation does; the filters keep the tuning of the
  /// sensors configured.
  std::optional<std::vector<sensors::ErrorSource>> errors;
};

/// The vehicles' GNSS receivers and what they receive.
struct GnssSettings {
  sensors::GnssConfig receiver;
  /// Broadcast data, loaded: the nominal constellation at the start time unless the
  /// scenario names a RINEX navigation file or a YUMA almanac.
  sensors::GnssConstellation constellation;
  bool canyon = true;  ///< buildings block and reflect signals (when the scenario has buildings)
};

using sim::AutoOutages;
using sim::DriveCondition;

/// What the navigation layer runs on every studied vehicle: the type the session takes.
using NavSettings = sim::NavSettings;

/// What a run writes besides summary.json and outages.csv.
struct OutputSettings {
  std::string dir;             ///< default run folder's parent (resolved), empty: results/runs
  bool report = true;          ///< report.html
  bool sqlite = true;          ///< results.sqlite
  bool tracks = true;          ///< tracks.geojson (and the report's map)
  double track_rate_hz = 1.0;  ///< [Hz]
  bool nav_csv = false;        ///< nav_[r<run>_]<vehicle>_<scheme>_<method>[_variant<k>].csv at the output rate
  bool paper_tables = false;   ///< the report sets the seed paper's Tables 2 and 3 beside ours
};

/// A Monte Carlo study: `runs` runs over the equipped vehicles, run r with its own sensor and
/// selection streams (seed, r, vehicle, component); the traffic of run r is SUMO seeded
/// traffic.seed + (r mod traffic_seeds), recorded once per traffic seed and replayed for the
/// other runs that share it.
struct MonteCarloSettings {
  int runs = 1;
  int traffic_seeds = 1;  ///< 1 <= traffic_seeds <= runs
};

/// A study mode beyond runs x vehicles (docs/monte-carlo.md, "Error-source ablation").
struct StudySettings {
  /// The sensor error sources an ablation compares, at least two and distinct; empty: no
  /// ablation. The study then runs "all", "none", each source alone and all but each.
  std::vector<sensors::ErrorSource> ablation;
};

struct Scenario {
  std::string source;  ///< the YAML file it came from
  std::string name;
  std::uint64_t seed = 42;
  UtcTime start_utc;
  GpsTime start_gps;        ///< start_utc in GPS time
  double duration_s = 0.0;  ///< simulated time after which the run stops [s]
  sim::SumoConfig traffic;  ///< input files resolved against the scenario's folder
  Equipped equipped;
  std::string buildings;  ///< building file (resolved): SUMO polygons or GeoJSON, or empty
  /// The height rules of `buildings: {file, default_height_m, height_per_level_m,
  /// type_heights_m}` (the reader's defaults for a plain path); projection unset.
  maps::BuildingReadOptions building_rules;
  sim::TruthConfig truth;
  /// `truth: {streaming: true}`: each drive runs as its states arrive, from a truth fitted with
  /// a bounded look-ahead, instead of from its whole track (docs/truth.md, "Streaming drives").
  bool truth_streaming = false;
  double truth_lookahead_m = 80.0;  ///< the streaming fit's path look-ahead [m] (sim::StreamingDrive's default)
  SensorSettings sensors;
  GnssSettings gnss;
  std::vector<sensors::Outage> outages;           ///< explicit study outages, by start time
  std::vector<AutoOutages> auto_outages;          ///< auto-placed study outages
  std::vector<sensors::OutageZone> outage_zones;  ///< where the receiver loses satellites
  NavSettings nav;
  OutputSettings outputs;
  MonteCarloSettings monte_carlo;
  StudySettings study;
};

/// Reads and validates a scenario file. Every problem is a ConfigError whose location is
/// "file:line:column" and whose message names the key, the expected type or range, and for
/// an unknown key the closest known one.
Scenario load_scenario(const std::string& path);

}  // namespace sumonav::scenarios
