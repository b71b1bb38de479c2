#include "sumonav/results/report_html.hpp"

#include <algorithm>

#include "html_text.hpp"
#include "report_tables.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/results/outage_statistics.hpp"
#include "svg_figures.hpp"

namespace sumonav::results {

const char* const html::kReportStyle = R"css(
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, Helvetica, Arial, sans-serif; margin: 1.5em auto;
       max-width: 1100px; padding: 0 1em; color: #222; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.3em; }
h2 { font-size: 1.3em; margin-top: 2em; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.05em; margin-top: 1.4em; }
h4 { font-size: 0.95em; margin: 1em 0 0.3em; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.85em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; }
th { background: #f0f0f0; font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.facts th { text-align: left; }
tfoot th, tfoot td { background: #f7f7f7; font-weight: 600; }
.paper { background: #fff6dd; }
caption { caption-side: top; text-align: left; font-style: italic; padding: 0.3em 0; }
figure { margin: 1.2em 0; overflow-x: auto; }
figcaption { font-size: 0.85em; color: #444; max-width: 60em; }
svg { font-size: 11px; }
svg text.tick { fill: #555; font-size: 10px; }
svg text.axis-title { fill: #333; font-size: 11px; }
svg text.panel-title { fill: #222; font-size: 11px; font-weight: 600; }
svg text.marker { font-size: 10px; font-weight: 700; fill: #222; }
svg text.prn { font-size: 9px; fill: #444; }
.note { font-size: 0.85em; color: #444; }
.defect { color: #a00; border-left: 4px solid #a00; padding-left: 0.5em; }
)css";

namespace {

std::string scheme_title(const std::string& scheme) {
  if (scheme == "lc2d") return "lc2d: loosely coupled 2D RISS/GNSS";
  if (scheme == "tc3d") return "tc3d: tightly coupled 3D RISS/GNSS";
  return scheme;
}

// KF-PCI cannot beat a perfect model of what it predicts (its oracle, kf-oracle): a gain above
// the oracle's, over the scheme or a satellite-count group, is a defect in KF-PCI or in the
// oracle, and said so. "" when none is, or either did not run.
std::string ceiling_check(const nlohmann::json& js, const std::vector<std::string>& methods) {
  const auto ran = [&](const char* id) { return std::find(methods.begin(), methods.end(), id) != methods.end(); };
  if (!ran("kf-pci") || !ran("kf-oracle")) return "";
  const auto above = [](const nlohmann::json& pct) {
    const nlohmann::json& p = pct.contains("kf-pci") ? pct.at("kf-pci") : nlohmann::json();
    const nlohmann::json& o = pct.contains("kf-oracle") ? pct.at("kf-oracle") : nlohmann::json();
    return p.is_number() && o.is_number() && p.get<double>() > o.get<double>() + 1e-9;
  };
  std::string where;
  if (above(js.at("improvement_pct"))) where += "all outages";
  for (const nlohmann::json& g : js.at("by_visible_sats")) {
    if (above(g.at("improvement_pct"))) {
      where += (where.empty() ? "" : ", ") + std::to_string(g.at("visible_sats").get<int>()) + " satellites";
    }
  }
  if (where.empty()) return "";
  return "<p class=\"defect\"><strong>Defect:</strong> KF-PCI gains more than its ceiling (KF-ORACLE, a perfect "
         "model of what KF-PCI predicts) over " +
         html::escape(where) + ". Look for a bug in one of the two before reading these figures.</p>\n";
}

std::string scheme_section(const RunResults& run, const SchemeStatistics& stats, const nlohmann::json& summary,
                           const std::vector<std::string>& methods, const ReportOptions& options) {
  const nlohmann::json& js = summary.at("schemes").at(stats.scheme);
  std::string s = "<section class=\"scheme\" id=\"scheme-" + html::id_token(stats.scheme) + "\"><h2>" +
                  html::escape(scheme_title(stats.scheme)) + "</h2>\n";
  if (stats.outages.empty()) return s + "<p>No outage was scored under this scheme.</p></section>\n";
  s += ceiling_check(js, methods);

  if (stats.scheme == "tc3d" || stats.by_visible_sats.size() > 1) {
    s += "<h3>RMS horizontal position error by number of visible satellites (layout of the paper's Table 3)</h3>\n";
    s += report::visible_sats_table(js, methods);
  }
  if (stats.scheme == "tc3d") {
    const std::string budget = report::error_budget_table(js, methods);
    if (!budget.empty()) s += "<h3>Error budget by number of visible satellites</h3>\n" + budget;
  }
  s += "<h3>Per-outage 2D position errors (layout of the paper's Table 2)</h3>\n";
  s += report::outage_table(js, methods, run.runs > 1);
  if (stats.by_duration_s.size() > 1) {
    s += "<h3>Averages by outage duration</h3>\n" + report::duration_table(js, methods);
  }
  s += "<h3>Filter updates</h3>\n<p class=\"note\">The Kalman filters' GNSS measurement updates on the way into each "
       "outage (since the previous one ended) and inside it, added up over the outages: fused, rejected by the "
       "innovation gate, resets after repeated rejections, and the normalised innovation squared of the fused updates "
       "per degree of freedom (about 1 when the filter's covariance matches its errors, above 1 when it is "
       "overconfident).</p>\n" +
       report::updates_table(js, methods);
  const std::string pci = report::pci_table(js, methods, stats.scheme == "lc2d" ? "rad" : "m");
  if (!pci.empty()) {
    s += "<h3>PCI per outage</h3>\n<p class=\"note\">What each KF-PCI method's PCI did in the outage: the models "
         "fitted at its start (LC: one azimuth model; TC: one per satellite kept) and their training records, and the "
         "corrections applied or withheld by the output guard (larger than every training target).</p>\n" +
         pci;
  }
  if (options.paper_tables && stats.scheme == "lc2d") s += "<h3>Against the paper</h3>\n" + report::paper_table2(js);
  if (options.paper_tables && stats.scheme == "tc3d") s += "<h3>Against the paper</h3>\n" + report::paper_table3(js);

  s += svg::figure_html(svg::map_figure(run, stats.scheme));
  s += svg::figure_html(svg::error_vs_time_figure(stats, methods));
  s += svg::figure_html(svg::outage_bars_figure(stats, methods));
  s += svg::figure_html(svg::visible_sats_figure(stats, methods));
  s += "</section>\n";
  return s;
}

// " The improvement is 100 (KF - KF-PCI) / KF ...", naming the method compared with the
// baseline, or standing for each of several; "" when none is.
std::string improvement_note(const std::vector<std::string>& methods) {
  const std::vector<std::string> compared = compared_methods(methods);
  if (compared.empty() || std::find(methods.begin(), methods.end(), kBaselineMethod) == methods.end()) return "";
  const std::string kf = method_label(kBaselineMethod);
  const bool one = compared.size() == 1;
  const std::string other = one ? method_label(compared.front()) : "M";
  return std::string(one ? " The improvement is " : " The improvement of each method M other than " + kf + " is ") +
         "100 (" + kf + " \u2212 " + other + ") / " + kf +
         " of the two means, paired over the same outages, with Fieller's 95 % interval (a dash: fewer than two "
         "outages, or an unbounded interval).";
}

// The distribution over all runs and vehicles, per scheme with scored outages; "" when no
// scheme has any. For a single run it is the distribution over the fleet.
std::string monte_carlo_section(const RunResults& run, const std::vector<SchemeStatistics>& stats,
                                const nlohmann::json& summary, const std::vector<std::string>& methods) {
  std::string body;
  for (const SchemeStatistics& st : stats) {
    const nlohmann::json& mc = summary.at("schemes").at(st.scheme).at("monte_carlo");
    if (mc.at("outages_scored").get<int>() == 0) continue;
    body += "<section class=\"monte-carlo-scheme\" id=\"monte-carlo-" + html::id_token(st.scheme) + "\"><h3>" +
            html::escape(scheme_title(st.scheme)) + "</h3>\n";
    body += report::monte_carlo_table(mc, methods);
    if (run.runs > 1) body += "<h4>Averages per run</h4>\n" + report::monte_carlo_runs_table(mc, methods);
    body += svg::figure_html(svg::error_cdf_figure(st, methods));
    body += svg::figure_html(svg::drift_figure(st, methods));
    body += "</section>\n";
  }
  if (body.empty()) return "";
  const std::string over =
      run.runs > 1 ? "all " + std::to_string(run.runs) + " runs and every vehicle" : "every vehicle of the run";
  return "<section id=\"monte-carlo\"><h2>Monte Carlo statistics</h2>\n<p class=\"note\">Per-outage RMS 2D errors "
         "over " +
         html::escape(over) +
         ", counting the outages scored by every method. Mean with its 95 % Student-t interval; median and 95th "
         "percentile by linear interpolation between order statistics (type 7); SD with divisor n \u2212 1." +
         improvement_note(methods) +
         " Outages are treated as independent; those of one vehicle in one run share its sensor errors "
         "(docs/monte-carlo.md).</p>\n" +
         body + "</section>\n";
}

}  // namespace

std::string report_html(const RunResults& run, const nlohmann::json& summary, const ReportOptions& options) {
  const std::vector<std::string> methods = methods_run(run);
  const std::vector<SchemeStatistics> stats = scheme_statistics(run);
  std::string body;
  try {
    body += report::header_section(summary);
    body += report::gnss_availability_section(summary, run.runs > 1);
    body += monte_carlo_section(run, stats, summary, methods);
    for (const SchemeStatistics& s : stats) body += scheme_section(run, s, summary, methods, options);
  } catch (const nlohmann::json::exception& e) {
    throw DataError("report summary", std::string("not the summary of this run: ") + e.what());
  }
  const std::string sky = svg::figure_html(svg::sky_figure(run));
  if (!sky.empty()) body += "<section id=\"sky\"><h2>GNSS sky</h2>\n" + sky + "</section>\n";

  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n";
  page += "<meta name=\"generator\" content=\"sumonav\"/>\n";
  page += "<title>sumonav report: " + html::escape(run.scenario) + "</title>\n";
  page += "<style>" + std::string(html::kReportStyle) + "</style>\n";
  page += "<script>" + std::string(html::kFigureCheckScript) + "</script>\n";
  page += "</head>\n<body>\n" + body +
          "<footer class=\"note\">Written by sumonav. Errors are horizontal (2D) position errors "
          "against the truth in metres; the tables hold the numbers of summary.json (docs/results.md).</footer>\n";
  page += "</body>\n</html>\n";
  return page;
}

}  // namespace sumonav::results
