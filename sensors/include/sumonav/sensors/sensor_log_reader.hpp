#pragma once
// Readers of drive logs in the formats `sumonav sensors` writes (docs/formats.md "Sensor
// files"), so that users run the filters on their own drives: only the measurement columns
// are required, true-error columns are ignored. Every problem is a DataError naming the file,
// the data row and the column: a missing column, a non-numeric or non-finite cell, time not
// strictly increasing, a gap longer than allowed. Shorter gaps are tolerated and reported in
// the log's warnings (the caller decides whether to print them).

#include <string>
#include <vector>

#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sensors/rinex_nav.hpp"

namespace sumonav::sensors {

struct LogReadOptions {
  /// Longest tolerated gap between consecutive samples [s]; a longer one is an error. IMU
  /// gaps beyond 1.5 nominal steps and GNSS gaps beyond 1.5 nominal epochs are warnings.
  double max_gap_s = 1.0;
};

struct ImuLog {
  std::vector<ImuSample> samples;
  double step_s = 0.0;  ///< median sample spacing [s]
  std::vector<std::string> warnings;
};

struct OdoLog {
  std::vector<OdoSample> samples;
  double step_s = 0.0;
  std::vector<std::string> warnings;
};

/// One receiver fix with its time (t_s, scenario seconds).
struct TimedFix {
  double t_s = 0.0;
  GnssFix fix;
};

struct FixLog {
  std::vector<TimedFix> fixes;
  double step_s = 0.0;
  std::vector<std::string> warnings;
};

/// GNSS epochs with their observations (received satellites only).
struct ObsLog {
  std::vector<GnssEpoch> epochs;
  double step_s = 0.0;
  std::vector<std::string> warnings;
  std::size_t rows_skipped = 0;  ///< rows of other systems or without a pseudorange
  GpsTime gps_start;             ///< GPS time of t_s = 0 (from the first row)
};

/// The truth of one vehicle (truth_<id>.csv of `sumonav truth`): positions and velocities.
struct TruthLog {
  std::vector<TruthSample> samples;
  double step_s = 0.0;
};

/// imu_<id>.csv: t_s, w_{x,y,z}_radps, f_{x,y,z}_mps2, and optionally temp_c (the unit's
/// temperature reading [degC]; empty or absent: none; DataError outside -60 .. 150 degC).
ImuLog read_imu_log(const std::string& path, const LogReadOptions& options = {});
/// odo_<id>.csv: t_s, speed_mps.
OdoLog read_odo_log(const std::string& path, const LogReadOptions& options = {});
/// gnss_fix_<id>.csv: t_s, valid (0/1), and for valid rows lat_deg, lon_deg, h_m and the
/// columns v_east_mps, v_north_mps, v_up_mps (empty cells: no velocity at that fix); optional
/// satellites (absent or empty: satellites_used = 0, "unknown"), pdop, hdop, sigma_east_m,
/// sigma_north_m, sigma_up_m, sigma_v_mps (empty cells of invalid rows are allowed).
FixLog read_fix_log(const std::string& path, const LogReadOptions& options = {});

/// gnss_obs_<id>.csv, or a user's log with at least t_s, gps_week, gps_tow_s, prn,
/// pseudorange_m (every row's GPS time must be the first row's minus its t_s plus t_s: one
/// time base, shared with the IMU and odometer logs) (optional: system, label, pseudorange_rate_mps, cn0_dbhz, sigma_m,
/// sigma_rate_mps). Rows of other systems than G and rows without a pseudorange are skipped
/// (counted). With `nav`, the satellites' broadcast positions, velocities and clocks are
/// computed from it (transmit time t - p / c, as a receiver does), and elevation, azimuth,
/// Klobuchar and Saastamoinen delays at each epoch's own least-squares position (the last one
/// where fewer than four satellites); without it the log must carry them (sat_x_m ...
/// sat_clock_drift_mps, elevation_deg, azimuth_deg, iono_model_m, tropo_model_m), as
/// `sumonav sensors` writes. Missing sigmas become 1 m / sin(el) and 0.1 m/s / sin(el).
ObsLog read_obs_log(const std::string& path, const RinexNav* nav, const LogReadOptions& options = {});

/// truth_<id>.csv: t_s, lat_deg, lon_deg, h_m, v_east_mps, v_north_mps, v_up_mps and, if
/// present, roll_deg, pitch_deg, azimuth_deg.
TruthLog read_truth_log(const std::string& path);

}  // namespace sumonav::sensors
