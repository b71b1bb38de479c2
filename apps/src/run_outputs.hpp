#pragma once
// The files of a finished run folder, written from its RunResults (by `sumonav run` after the
// last work unit, and by `sumonav merge` from shard stores): summary.json, outages.csv,
// results.sqlite, tracks.geojson, report.html. Formats: docs/results.md, docs/monte-carlo.md.

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "sumonav/results/run_results.hpp"
#include "sumonav/scenarios/scenario.hpp"

namespace sumonav::cli {

/// The program and version written into results.sqlite.
inline constexpr const char* kProgramVersion = "sumonav 0.1.0";

struct OutputFlags {
  bool sqlite = true;
  bool tracks = true;
  bool report = true;
  bool paper_tables = false;  ///< the seed paper's values beside ours (paper-* scenarios)
};

/// Writes the files into `folder` (each atomically) and returns the summary. `study` goes to
/// results.sqlite's study table. Throws Error (disk full, unwritable) / DataError.
nlohmann::json write_run_outputs(const std::string& folder, const results::RunResults& r,
                                 const std::map<std::string, std::string>& study, const OutputFlags& flags);

/// The scenario's roads as WGS84 polylines, for the report's map (its net file, projected as
/// the run projects it).
std::vector<results::RoadLine> scenario_road_lines(const scenarios::Scenario& s);

/// The console tables of a summary (per scheme: outages scored, average RMS, improvement; with
/// Monte Carlo runs, the 95 % confidence intervals).
void print_summary_tables(const nlohmann::json& summary);

}  // namespace sumonav::cli
