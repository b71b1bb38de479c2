#pragma once
// The error-source ablation's results (docs/monte-carlo.md, "Error-source ablation"): one
// ordinary study per group of sources switched on ("all", "none", each source alone, all but
// each), on common random numbers, compared outage by outage. This module turns the groups'
// RunResults into the ablation table, its summary.json and its report.html.
//
// Every number is over the outages scored by every method in the group (outage_statistics.hpp's
// rule), pooled over runs and vehicles, with the Monte Carlo intervals of
// monte_carlo_statistics.hpp. Comparisons between groups pair the same outage (run, vehicle,
// outage id, satellites kept) across them, which common random numbers make meaningful.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sumonav/results/monte_carlo_statistics.hpp"
#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

/// One group of an ablation.
struct AblationGroup {
  std::string name;             ///< "all", "none", "only-<source>", "without-<source>"
  std::string kind;             ///< "all", "none", "only" or "without"
  std::string source;           ///< the source of an "only" or "without" group, else ""
  std::vector<std::string> on;  ///< the ablated sources switched on, in the ablation's order
  std::string folder;           ///< its run folder, relative to the ablation's
};

/// One group's row of a slice.
struct AblationRow {
  std::string group;
  int outages_scored = 0;
  /// Per method run (the groups' methods order): RMS statistics and the paired improvement
  /// over kBaselineMethod, as in the Monte Carlo section of a run's report.
  std::vector<MethodStatistics> methods;
  /// Per method compared with the baseline (compared_methods() order): the paired per-outage
  /// difference method - baseline [m].
  std::vector<SampleStatistics> minus_baseline_m;
  /// What the group's source does to the baseline's error, paired per outage [m]: for
  /// "only-x", this group minus "none"; for "without-x", "all" minus this group (x added to
  /// the others). n = 0 for "all" and "none".
  std::string effect_reference;  ///< "none", "all" or ""
  SampleStatistics baseline_effect_m;
};

/// The rows of one scheme's outages, or of those that kept one satellite count.
struct AblationSlice {
  std::string scheme;
  int visible_sats = -1;          ///< -1: every outage of the scheme
  std::vector<AblationRow> rows;  ///< one per group, in the groups' order
};

struct AblationTable {
  std::vector<std::string> sources;  ///< the ablated sources, in the scenario's order
  std::vector<AblationGroup> groups;
  std::vector<std::string> methods;   ///< every group's methods (the same in all)
  std::vector<AblationSlice> slices;  ///< per scheme: every outage, then each satellite count when it has several
};

/// The table of `groups` (each with its results; same size and order). Throws DataError when
/// the groups ran different schemes or methods, or when the sizes differ.
AblationTable ablation_table(const std::vector<std::string>& sources, const std::vector<AblationGroup>& groups,
                             const std::vector<const RunResults*>& results);

/// summary.json of an ablation folder: the study ("ablation"), the scenario's name, the study
/// description of `any_group` (file, seed, runs, ...), the sources and groups, and the table
/// (docs/monte-carlo.md lists every key).
nlohmann::json ablation_summary(const AblationTable& table, const std::string& scenario, const RunResults& any_group,
                                const std::string& program);

/// report.html of an ablation folder: the groups, the table per slice, a figure of every
/// method's mean error per group with its interval, and links to the groups' own reports.
std::string ablation_report_html(const AblationTable& table, const std::string& scenario, const RunResults& any_group,
                                 bool group_reports);

}  // namespace sumonav::results
