#pragma once
// report.html: one self-contained, offline HTML page describing a run (no external URL,
// font or script; CSS and SVG figures inline), for reading in any browser and archiving.

#include <nlohmann/json.hpp>
#include <string>

#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

struct ReportOptions {
  /// Add the paper's Tables 2 (lc2d) and 3 (tc3d) beside this run's numbers. Only meaningful
  /// when the scenario reproduces one of the paper's experiments; the caller decides.
  bool paper_tables = false;
};

/// The report of `run`. `summary` must be summarize(run): the tables are read from it so that
/// they show exactly what summary.json holds; the figures are drawn from `run`.
///
/// Contents: the run's description and vehicles; per scheme the per-outage table (the
/// paper's Table 2 layout, with an Average row), the averages per visible satellite count (the
/// paper's Table 3 layout), per outage duration, and the figures: map of roads and tracks
/// with numbered outages, error against time into each outage (first 24), RMS per outage,
/// RMS per satellite count; then the sky plot. A figure without data is left out. Each figure
/// is a <figure id="fig-..." data-figure="kind"> holding an inline <svg> and a <figcaption>.
/// An inline script sets document.title to "report-ok" once the page has loaded and every
/// figure's SVG has content and a non-zero size, or to "report-error: <reason>" (also on any
/// script error), so that a headless browser can check the rendering.
///
/// Deterministic: the same arguments give the same bytes. Throws DataError when `summary`
/// lacks a key or holds a value of the wrong type, and as summarize() for inconsistent results.
std::string report_html(const RunResults& run, const nlohmann::json& summary, const ReportOptions& options = {});

}  // namespace sumonav::results
