#pragma once
// The figures of report.html, each an inline <svg> inside a <figure>. A figure without data
// comes back with an empty `svg` and is left out of the report rather than drawn empty.
// `methods` are the ids of the methods run (methods_run()); every figure draws each of them
// in its method_style() (svg_plot.hpp).

#include <string>
#include <vector>

#include "sumonav/results/outage_statistics.hpp"
#include "sumonav/results/run_results.hpp"

namespace sumonav::results::svg {

struct Figure {
  std::string id;       ///< unique in the report, e.g. "fig-map-lc2d"
  std::string kind;     ///< data-figure attribute: "map", "error-vs-time", "outage-bars", ...
  std::string caption;  ///< plain text (escaped when written)
  std::string svg;      ///< the <svg> element; empty when there is nothing to draw
};

/// The <figure> element of `f` ("" when it has no svg).
std::string figure_html(const Figure& f);

/// Most error-vs-time panels drawn per scheme; the caption counts the ones left out.
inline constexpr std::size_t kMaxErrorPanels = 24;
/// Most outages drawn in a per-outage bar chart.
inline constexpr std::size_t kMaxOutageBars = 48;
/// Most points drawn per track on the map (outage boundaries are always kept) ...
inline constexpr std::size_t kMaxTrackPoints = 2000;
/// ... and about the most drawn on one map in all, so a fleet's map stays light: with many
/// tracks each gets a share of this, but never fewer than kMinTrackPoints.
inline constexpr std::size_t kMaxMapPoints = 60000;
inline constexpr std::size_t kMinTrackPoints = 200;
/// Most points drawn per satellite on the sky plot.
inline constexpr std::size_t kMaxSkyPoints = 360;
/// Most outages drawn as exact steps on an error CDF; more are drawn through this many
/// evenly spaced ranks.
inline constexpr std::size_t kMaxCdfPoints = 1000;
/// Most duration panels in a drift figure; the caption counts the ones left out.
inline constexpr std::size_t kMaxDriftPanels = 12;

/// (a) Roads, truth and the scheme's navigation tracks (those of RunResults::methods in its
/// order, then any other), outages highlighted and numbered, on an equirectangular projection
/// around the tracks' centre with a scale bar.
Figure map_figure(const RunResults& run, const std::string& scheme);

/// (b) 2D error against time into each outage (small multiples), one line per method.
Figure error_vs_time_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods);

/// (c) RMS error per outage, the methods' bars side by side. Bars are numbered like the
/// per-outage table.
Figure outage_bars_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods);

/// (d) Average RMS error per number of visible satellites.
Figure visible_sats_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods);

/// (e) Polar sky plot of RunResults::sky: azimuth clockwise from north, elevation rings.
Figure sky_figure(const RunResults& run);

/// (f) Empirical CDF of the RMS 2D error per scored outage (all runs and vehicles), one step
/// curve per method, with guides at 0.5 and 0.95. Empty when nothing was scored.
Figure error_cdf_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods);

/// (g) Drift: mean and 95th percentile of the 1 Hz 2D error against time into the outage over
/// the scored outages (drift_profile() of monte_carlo_statistics.hpp), per method; one panel
/// per outage duration when the scheme has several. Empty without any error series.
Figure drift_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods);

/// Indices of the points of a track to draw: about every n / max_points-th point plus the
/// first, the last and both sides of every change of outage, so outages keep their ends.
std::vector<std::size_t> downsample(const std::vector<TrackPoint>& points, std::size_t max_points);

}  // namespace sumonav::results::svg
