#pragma once
// What one `sumonav run` produced, in the form the results layer summarises, stores and
// draws: per vehicle and scheme, every scored outage with each method's errors against truth,
// plus the tracks and the sky the report draws. Plain values (degrees for latitudes and
// longitudes, metres, seconds), filled in by the pipeline (sim/) and read by the writers here.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sumonav/core/types.hpp"

namespace sumonav::results {

/// The method every other one is compared with: the plain Kalman filter.
inline constexpr std::string_view kBaselineMethod = "kf";

/// One method's horizontal error over one outage. The statistics cover the output instants
/// inside [start, start + duration); with no instant (the run or the truth did not cover the
/// outage) `samples` is 0 and the statistics are NaN (written as null).
/// What a method's Kalman filter did with the GNSS measurements over one interval: its update
/// records (nav's UpdateRecord), counted. The normalised innovation squared (NIS) is summed
/// over the fused updates only (the gate's rejections are counted, not averaged in): per
/// degree of freedom it is about 1 for a filter whose covariance matches its errors, above 1
/// for an overconfident one.
struct UpdateCounts {
  int fused = 0;         ///< measurement updates applied (a vector update counts once)
  int rejected = 0;      ///< updates the innovation gate refused
  int resets = 0;        ///< restarts from a fix after repeated rejections
  double nis_sum = 0.0;  ///< sum of NIS over the fused updates [-]
  int nis_dof = 0;       ///< sum of their measurement dimensions

  /// nis_sum / nis_dof; NaN without a fused update.
  double nis_per_dof() const noexcept { return nis_dof > 0 ? nis_sum / nis_dof : std::nan(""); }
  UpdateCounts& operator+=(const UpdateCounts& o) noexcept {
    fused += o.fused;
    rejected += o.rejected;
    resets += o.resets;
    nis_sum += o.nis_sum;
    nis_dof += o.nis_dof;
    return *this;
  }
  bool operator==(const UpdateCounts&) const = default;
};

/// What a KF-PCI method's PCI did in one outage (nav::PciOutageDiagnostics). The target's
/// unit is the scheme's: radians of azimuth (lc2d), metres of pseudorange (tc3d).
struct PciOutageMetrics {
  int models_attempted = 0;  ///< 0: the PCI did not act in this outage (tc3d: no satellite kept)
  int models_fitted = 0;
  int cascades = 0;                  ///< accepted, summed over the models
  int training_samples = 0;          ///< summed over the models
  double training_span_s = 0.0;      ///< the longest record's span [s]
  double target_rms = std::nan("");  ///< [rad | m]
  double vaf_pct = std::nan("");     ///< on the training records, mean over the models [%]
  int inputs_clamped = 0;            ///< predictions with inputs held at their training range's edge
  int corrections_applied = 0;
  int corrections_guarded = 0;      ///< withheld: beyond the largest training target
  double max_abs_correction = 0.0;  ///< [rad | m]
  int models_gated = 0;             ///< refused by the hold-out gate
  /// Held-out RMS error / RMS of no correction (NaN: no gate).
  double validation_ratio = std::nan("");
  std::string reason;  ///< why no model was used (empty when one was)
  /// When a filter reset last emptied the training window before the outage [s] (NaN: never).
  double training_emptied_s = std::nan("");
  bool operator==(const PciOutageMetrics&) const = default;
};

struct MethodOutageMetrics {
  std::string method;  ///< the method's id ("kf", "kf-pci", ...: nav's method registry)
  double rms_2d_m = std::nan("");
  double max_2d_m = std::nan("");
  double end_2d_m = std::nan("");    ///< at the last output instant inside the outage
  double start_2d_m = std::nan("");  ///< at the first output instant inside it: the error the method brought in
  int samples = 0;
  /// The 2D error at whole seconds into the outage (0, 1, 2, ... s; at most one value per
  /// second, the first output instant at or after it), for the error-vs-time figures [m].
  std::vector<double> error_1hz_m;
  /// The filter's GNSS updates on the way into the outage (from the end of the previous outage,
  /// or the filters' start, to this outage's start) and inside it (partial outages keep
  /// satellites; a complete one has none).
  UpdateCounts updates_before;
  UpdateCounts updates_during;
  /// Set for a method with PCI (KF-PCI), unset for the others.
  std::optional<PciOutageMetrics> pci;
};

/// One scored outage of one vehicle under one scheme and satellite count.
struct OutageResult {
  int run = 0;  ///< Monte Carlo run (0 for a single run)
  int id = 0;   ///< 1-based position of the outage in the vehicle's list
  std::string vehicle;
  std::string scheme;                    ///< "lc2d" or "tc3d"
  double start_s = 0.0;                  ///< scenario time [s]
  double duration_s = 0.0;               ///< [s]
  int visible_sats = 0;                  ///< satellites the outage kept
  std::string placed_by;                 ///< "explicit", or the condition that placed it ("high_speed", ...)
  double mean_speed_mps = std::nan("");  ///< the truth's mean horizontal speed inside the outage
  /// The systems the kept satellites came from at some epoch of the outage, in output order
  /// joined by '+' ("gps+galileo", "none" when it kept none); "" when the vehicle received
  /// GPS alone (then no output carries the field).
  std::string systems_remaining;
  /// One entry per method the run scored, in RunResults::methods order.
  std::vector<MethodOutageMetrics> methods;

  /// The metrics of the method with id `method`, or nullptr when it did not run.
  const MethodOutageMetrics* metrics(std::string_view method) const noexcept {
    for (const MethodOutageMetrics& m : methods) {
      if (m.method == method) return &m;
    }
    return nullptr;
  }
};

/// A horizontal track sampled at the scenario's track rate.
struct TrackPoint {
  double t_s = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  int outage = 0;  ///< id of the outage the instant falls in, 0 outside every outage
};

struct Track {
  std::string vehicle;
  std::string scheme;     ///< "" for the truth
  std::string method;     ///< "truth" or the method's id
  int visible_sats = -1;  ///< the satellite-count variant the track comes from; -1 for the truth
  std::vector<TrackPoint> points;
};

/// One satellite's path across one vehicle's sky, for the sky plot.
struct SkyPoint {
  double t_s = 0.0;
  double azimuth_deg = 0.0;  ///< clockwise from north
  double elevation_deg = 0.0;
  /// "los", "nlos", "blocked", "below_mask", "weak", "no_signal" or "outage"
  std::string label;
};

struct SkyTrack {
  int prn = 0;  ///< PRN, or the GLONASS slot
  std::vector<SkyPoint> points;
  GnssSystem system = GnssSystem::gps;
};

/// The `prn` column of results.sqlite's sky table: the PRN for GPS (as before other systems
/// existed), 100 x system index + PRN for the others (Galileo 1xx, BeiDou 2xx, GLONASS 3xx,
/// QZSS 4xx), so one vehicle's tracks of two systems with the same PRN keep apart.
int sky_track_key(GnssSystem system, int prn) noexcept;
/// The inverse; throws DataError(where) for a key outside those ranges.
SkyTrack sky_track_from_key(int key, const std::string& where);

/// A road of the network as a polyline, for the map.
struct RoadLine {
  std::vector<std::pair<double, double>> lat_lon_deg;
};

/// GNSS availability over one drive's receiver epochs (every epoch the receiver output over
/// the drive, with the scenario's zones, before any study outage), for one system alone
/// or for all the receiver's systems together (sensors/gnss_availability.hpp has the rules:
/// an LC fix takes satellites_needed_for_fix(systems received) satellites and a PDOP within
/// the receiver's max_pdop, one system alone 4 of its own; TC aiding >= 1 satellite).
struct GnssAvailability {
  std::string system;                   ///< "gps", "galileo", ... or "combined"
  long long epochs = 0;                 ///< receiver epochs
  long long lc_fix_epochs = 0;          ///< with an LC fix
  long long tc_aiding_epochs = 0;       ///< with >= 1 satellite received (of that system)
  double mean_received = std::nan("");  ///< satellites received, over the epochs
  long long pdop_epochs = 0;            ///< epochs with a PDOP (enough satellites, a regular geometry)
  double mean_pdop = std::nan("");      ///< over those epochs; NaN when none
  double median_pdop = std::nan("");    ///< over those epochs; NaN when none
  bool operator==(const GnssAvailability&) const = default;
};

/// Per vehicle: how its drive and its navigation went outside the outages.
struct VehicleResult {
  int run = 0;  ///< Monte Carlo run (0 for a single run)
  /// The study's sort key of this work unit (run * 2^20 + position in its traffic), kept by
  /// results.sqlite so that shard files merge in study order; -1: not known (by position).
  std::int64_t unit_order = -1;
  std::string vehicle;
  double start_s = 0.0;               ///< first truth instant [s]
  double end_s = 0.0;                 ///< last truth instant [s]
  double nav_start_s = std::nan("");  ///< the filters' start (first moving fix), NaN if none
  long long gnss_epochs = 0;
  long long fixes = 0;                    ///< receiver fixes (before study outages)
  long long gnss_epochs_in_imu_gaps = 0;  ///< epochs not fused: they fell into a gap of the IMU stream
  double distance_m = 0.0;                ///< truth path length
  /// "" when the vehicle ran; otherwise why it was not scored (e.g. "no valid fix while moving").
  std::string skipped_reason;
  /// For a receiver of more than one system: each of its systems alone, in the scenario's
  /// order, then "combined"; empty for one system (GPS alone).
  std::vector<GnssAvailability> gnss_availability;
};

/// A work unit (one vehicle's drive in one run) that produced no result, and why: its traffic
/// worker died (libsumo aborted, a signal), or its sensors or filters threw.
struct FailedUnit {
  int run = 0;
  std::int64_t unit_order = -1;  ///< as VehicleResult::unit_order
  std::string vehicle;           ///< "" when the whole traffic of the run failed
  std::uint64_t traffic_seed = 0;
  std::string reason;
};

/// Everything the writers need from one run (or one Monte Carlo study of `runs` runs).
struct RunResults {
  std::string scenario;  ///< its name
  std::string scenario_file;
  std::uint64_t seed = 0;
  std::string start_utc;  ///< ISO 8601
  int gps_week = 0;
  double gps_tow_s = 0.0;
  double duration_s = 0.0;
  std::string imu_preset;
  /// What each scheme's KF-PCI learns ("lc2d: target pseudo_outage, ..."; "" without KF-PCI):
  /// the report names it with every table, so a target other than the seed's is never silent.
  std::string pci_settings;
  /// The sensor error sources that act when the scenario names them (sensors.errors: the others
  /// are switched off while the filters keep the full sensors' tuning, a mismatch the report
  /// states); "" when every source acts.
  std::string error_sources;
  std::vector<std::string> schemes;  ///< in the order the scenario lists them
  /// The ids of the methods run, in the study's order ("kf", "kf-pci", ...). Every other
  /// method's improvement is measured against kBaselineMethod, when it ran.
  std::vector<std::string> methods;
  int runs = 1;                              ///< Monte Carlo runs (1: a single run)
  std::vector<std::uint64_t> traffic_seeds;  ///< SUMO seeds used, in run order of first use
  /// Ordered by (run, vehicle order).
  std::vector<VehicleResult> vehicles;
  /// Every outage result, ordered by (scheme, run, vehicle order, id, visible_sats descending).
  std::vector<OutageResult> outages;
  std::vector<FailedUnit> failed_units;
  std::vector<Track> tracks;  ///< run 0's only
  std::string sky_vehicle;    ///< whose sky is drawn
  std::vector<SkyTrack> sky;
  std::vector<RoadLine> roads;
  std::vector<RoadLine> buildings;  ///< footprint rings of the scenario's buildings, for the map
};

}  // namespace sumonav::results
