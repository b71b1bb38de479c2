#pragma once
// The tables of report.html, read from summary.json's content (run_summary.hpp) so that the
// report shows exactly the numbers the summary holds. Missing keys surface as nlohmann::json
// exceptions; report_html() turns them into DataError. `methods` are the ids of the methods run
// (methods_run()): a column per method, labelled method_label(), and, when the baseline ran,
// an improvement column per other method.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sumonav/results/outage_statistics.hpp"

namespace sumonav::results::report {

/// The run's description (scenario, seed, start, duration, IMU, schemes, methods, Monte Carlo
/// runs, traffic seeds, vehicles, failed units), the failed-unit table when any, and the
/// vehicle table (with a Run column when there are several runs).
std::string header_section(const nlohmann::json& summary);

/// The per-outage table of one scheme in the layout of the paper's Table 2 (with vehicle,
/// start, satellites, placement, speed, maximum and end errors and the improvement), ending
/// with the Average row. Outages are numbered 1.. in the summary's order ("No."); `with_run`
/// adds a Run column after it.
std::string outage_table(const nlohmann::json& scheme_summary, const std::vector<std::string>& methods, bool with_run);

/// A scheme's `monte_carlo` object as a table: per method the mean with its 95 % interval,
/// median, 95th percentile and standard deviation of the per-outage RMS errors, and the
/// improvement of each method over the baseline with its interval; a row for all outages, then one per duration and one per
/// satellite count when there are several.
std::string monte_carlo_table(const nlohmann::json& monte_carlo, const std::vector<std::string>& methods);

/// The averages of each run (`monte_carlo.by_run`).
std::string monte_carlo_runs_table(const nlohmann::json& monte_carlo, const std::vector<std::string>& methods);

/// What each KF-PCI method's PCI did per outage (the `pci` objects of the scheme's outages):
/// models fitted of those attempted, cascades, training record, target RMS, VAF, clamped
/// inputs, corrections applied and guarded, the largest correction; `unit` is the target's
/// ("rad", "m"). "" when no outage has any.
std::string pci_table(const nlohmann::json& scheme_summary, const std::vector<std::string>& methods,
                      const std::string& unit);

/// The error budget per number of satellites kept (means over the outages the KF scored):
/// the KF's error at the outage start (what no model of the outage can remove), its RMS, the
/// KF-PCI's and the ceiling's (kf-oracle) RMS, and the dead-reckoning bracket (the KF over the
/// same outages with 0 satellites). "" without the KF.
std::string error_budget_table(const nlohmann::json& scheme_summary, const std::vector<std::string>& methods);

/// The averages per number of visible satellites in the layout of the paper's Table 3.
std::string visible_sats_table(const nlohmann::json& scheme_summary, const std::vector<std::string>& methods);

/// The averages per outage duration.
std::string duration_table(const nlohmann::json& scheme_summary, const std::vector<std::string>& methods);

/// The filters' GNSS updates before and during the scheme's outages, added up per method
/// (the scheme's `updates`): fused, rejected, resets and NIS per degree of freedom.
std::string updates_table(const nlohmann::json& scheme_summary, const std::vector<std::string>& methods);

/// The paper's Table 2 (lc2d, eight 120 s outages) beside this run's first eight lc2d outages.
std::string paper_table2(const nlohmann::json& lc2d_summary);

/// The paper's Table 3 (tc3d, 60 s partial outages) beside this run's averages per satellite count.
std::string paper_table3(const nlohmann::json& tc3d_summary);

/// The section "GNSS availability" of a multi-system run (summary.json's `gnss_availability`):
/// the fleet's table, one row per system and combined, then each drive's LC fix share and
/// satellites received per system (with a Run column when `with_run`). "" when the summary has
/// no such key (a receiver of one system).
std::string gnss_availability_section(const nlohmann::json& summary, bool with_run);

}  // namespace sumonav::results::report
