#pragma once
// The tables of report.html, read from summary.json's content (run_summary.hpp) so that the
// report shows exactly the numbers the summary holds. Missing keys surface as nlohmann::json
// exceptions; report_html() turns them into DataError.

#include <nlohmann/json.hpp>
#include <string>

#include "sumonav/results/outage_statistics.hpp"

namespace sumonav::results::report {

/// The run's description (scenario, seed, start, duration, IMU, schemes, methods) and the
/// vehicle table.
std::string header_section(const nlohmann::json& summary);

/// The per-outage table of one scheme in the layout of the paper's Table 2 (with vehicle,
/// start, satellites, placement, speed, maximum and end errors and the improvement), ending
/// with the Average row. Outages are numbered 1.. in the summary's order ("No.").
std::string outage_table(const nlohmann::json& scheme_summary, const MethodsRun& methods);

/// The averages per number of visible satellites in the layout of the paper's Table 3.
std::string visible_sats_table(const nlohmann::json& scheme_summary, const MethodsRun& methods);

/// The averages per outage duration.
std::string duration_table(const nlohmann::json& scheme_summary, const MethodsRun& methods);

/// The paper's Table 2 (lc2d, eight 120 s outages) beside this run's first eight lc2d outages.
std::string paper_table2(const nlohmann::json& lc2d_summary);

/// The paper's Table 3 (tc3d, 60 s partial outages) beside this run's averages per satellite count.
std::string paper_table3(const nlohmann::json& tc3d_summary);

}  // namespace sumonav::results::report
