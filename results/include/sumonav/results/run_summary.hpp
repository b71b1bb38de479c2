#pragma once
// summary.json and outages.csv of a run or a Monte Carlo study: the per-outage errors of every
// method with their averages per scheme, per satellite count and per outage duration, and the
// study's distribution statistics (docs/results.md and docs/monte-carlo.md list every key and
// column). Metres, seconds, metres per second, percent.

#include <nlohmann/json.hpp>
#include <string>

#include "sumonav/results/monte_carlo_statistics.hpp"
#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

/// The content of summary.json: run description (with `runs`, `traffic_seeds` and
/// `failed_units`), vehicles, and per scheme the outages with, under each method's id,
/// {rms_2d_m, max_2d_m, end_2d_m, start_2d_m, samples, updates[, pci]}, the scheme's `average` (the mean RMS under
/// each method's id), `improvement_pct` (under the id of each method other than kBaselineMethod),
/// `updates` (per method, the filter's GNSS updates `before` and `during` its outages, added up
/// over all of them: {fused, rejected, resets, nis_per_dof}; UpdateCounts),
/// `by_visible_sats` and `by_duration_s` (averages over the outages scored by every method run;
/// see outage_statistics.hpp), and its `monte_carlo` statistics over all runs and vehicles
/// (monte_carlo_statistics.hpp; docs/monte-carlo.md lists the keys). Vehicles and outages carry
/// their `run`. A run whose receiver tracks more than one system adds `gnss_availability`, over
/// the fleet and under each vehicle (gnss_availability_summary.hpp). NaN and infinite values
/// become null; the 1 Hz error series are left out.
/// Throws DataError for inconsistent results (a bad or repeated method id, an outage of a
/// scheme not listed, a run number outside [0, runs), ...).
nlohmann::json summarize(const RunResults& run);

/// The content of outages.csv: the header
/// `run,scheme,vehicle,outage,start_s,duration_s,visible_sats,placed_by,method,rms_2d_m,max_2d_m,end_2d_m,start_2d_m,samples,`
/// `before_fused,before_rejected,before_resets,before_nis_per_dof,during_fused,during_rejected,during_resets,during_nis_per_dof,`
/// then eleven `pci_` columns (MethodOutageMetrics::pci; empty cells for a method without PCI),
/// in a run with a multi-system outage a last `systems_remaining` column
/// (OutageResult::systems_remaining), and one row per outage and method run (in RunResults::methods order, `method` holding its
/// id), in RunResults::outages order; `run` is the Monte Carlo run (0 for a single run); the
/// before_/during_ cells are MethodOutageMetrics::updates_before/_during. Numbers are the shortest text that reads
/// back exactly (at most 17 significant digits); NaN (or an infinite value) gives an empty
/// cell. A text cell containing a comma, a quote or a line break is quoted as in RFC 4180.
/// Throws DataError like summarize().
std::string outages_csv(const RunResults& run);

/// A sample's statistics as summary.json writes them: {n, mean, median, p95, sd, ci95: [lo, hi]}.
nlohmann::json sample_statistics_json(const SampleStatistics& s);

/// A paired improvement as summary.json writes it: {n, value, se, ci95: [lo, hi]} [%].
nlohmann::json paired_improvement_json(const PairedImprovement& p);

/// The 95 % interval of a statistic as summary.json writes it (sample_statistics_json,
/// paired_improvement_json) for a reader: "[lo, hi]" with `decimals` decimals; "n = 1" (or
/// "n = 0") when fewer than two outages leave no interval, rather than a zero-width one;
/// `missing` when an end is null otherwise (an unbounded Fieller interval). Without an "n" key
/// the sample counts as large enough. Used by report.html's tables and the console summary.
std::string interval_text(const nlohmann::json& stats, int decimals, const std::string& missing);

}  // namespace sumonav::results
