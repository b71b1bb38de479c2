#pragma once
// results.sqlite: one run's vehicles, outages and per-method errors as SQL tables, for
// queries across outages (and, with Monte Carlo, across runs). Metres, seconds, m/s.
//
// Schema (PRAGMA user_version = 1). NULL stands for "no value" (NaN in RunResults).
//
//   runs       one row describing the run
//     scenario TEXT, scenario_file TEXT,
//     seed INTEGER          the scenario seed's 64 bits as a signed integer (a seed >= 2^63
//                           is stored as seed - 2^64; cast back to unsigned to read it),
//     start_utc TEXT (ISO 8601), gps_week INTEGER, gps_tow_s REAL, duration_s REAL,
//     imu_preset TEXT,
//     schemes TEXT, methods TEXT   comma-separated, in the run's order ("lc2d,tc3d", "kf,kf_pci"),
//     created_by TEXT       the writing program and version, e.g. "sumonav 0.1.0"
//   vehicles   one row per vehicle, UNIQUE(run, vehicle)
//     id INTEGER PRIMARY KEY, run INTEGER NOT NULL DEFAULT 0, vehicle TEXT,
//     start_s REAL, end_s REAL, nav_start_s REAL, gnss_epochs INTEGER, fixes INTEGER,
//     distance_m REAL, skipped_reason TEXT ('' when the vehicle was scored)
//   outages    one row per scored outage, UNIQUE(run, scheme, vehicle, outage, visible_sats)
//     id INTEGER PRIMARY KEY, run INTEGER NOT NULL DEFAULT 0, scheme TEXT, vehicle TEXT,
//     outage INTEGER (1-based id in the vehicle's list), start_s REAL, duration_s REAL,
//     visible_sats INTEGER, placed_by TEXT, mean_speed_mps REAL
//   metrics    one row per outage and method run, PRIMARY KEY(outage_row, method)
//     outage_row INTEGER REFERENCES outages(id), run INTEGER NOT NULL DEFAULT 0,
//     method TEXT ('kf' or 'kf_pci'), rms_2d_m REAL, max_2d_m REAL, end_2d_m REAL,
//     samples INTEGER (0, with NULL errors, when the method has no instant in the outage)
//   outage_metrics   a view joining outages and metrics (one row per outage and method)
//
// The `run` columns are 0 for a single run; Monte Carlo studies number their runs there.

#include <string>

#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

/// The schema version written to PRAGMA user_version.
inline constexpr int kResultsSchemaVersion = 1;

/// Writes `run` to an SQLite database at `path`, with `created_by` (e.g. "sumonav 0.1.0") in
/// runs.created_by. Everything is inserted in one transaction into a temporary file beside
/// `path`, which is then renamed over it: an existing file at `path` is replaced as a whole,
/// and after any failure `path` is left as it was and no temporary file remains.
/// Throws Error naming the path with SQLite's or the system's message (missing or unwritable
/// directory, `path` is a directory, disk full, ...), and DataError for inconsistent results
/// (as summarize() does).
void write_results_sqlite(const std::string& path, const RunResults& run, const std::string& created_by);

}  // namespace sumonav::results
