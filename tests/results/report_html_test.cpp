// report.html: well formed, self-contained, escaped, with the tables' numbers and every figure.

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "html_check.hpp"
#include "html_text.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/results/report_html.hpp"
#include "sumonav/results/run_summary.hpp"
#include "svg_figures.hpp"
#include "svg_plot.hpp"
#include "synthetic_results.hpp"

namespace sumonav::results {
namespace {

std::string report(const RunResults& r, ReportOptions o = {}) { return report_html(r, summarize(r), o); }

/// The <figure> element with this id, or "" when the report has none.
std::string figure(const std::string& page, const std::string& id) {
  const std::size_t start = page.find("<figure id=\"" + id + "\"");
  if (start == std::string::npos) return "";
  const std::size_t end = page.find("</figure>", start);
  return end == std::string::npos ? "" : page.substr(start, end + 9 - start);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

TEST(HtmlChecker, CatchesWhatItShould) {
  EXPECT_EQ(test::check_html("<p>a <b>b</b> &amp; <br> <svg><g/></svg></p>"), "");
  EXPECT_NE(test::check_html("<p><b>x</p></b>"), "");
  EXPECT_NE(test::check_html("<p>a < b</p>"), "");
  EXPECT_NE(test::check_html("<p>a & b</p>"), "");
  EXPECT_NE(test::check_html("<p title=\"a<b\">x</p>"), "");
  EXPECT_NE(test::check_html("<div><p>x</p>"), "");
  EXPECT_EQ(test::check_html("<script>if (a < b && c) {}</script>"), "");
}

TEST(ReportHtml, WellFormedAndSelfContained) {
  const std::string page = report(test::synthetic_results(), {true});
  EXPECT_EQ(test::check_html(page), "");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  // The only URL is the SVG namespace name, which is never fetched.
  std::string stripped = page;
  const std::string ns = "http://www.w3.org/2000/svg";
  for (std::size_t p; (p = stripped.find(ns)) != std::string::npos;) stripped.erase(p, ns.size());
  EXPECT_EQ(stripped.find("http:"), std::string::npos);
  EXPECT_EQ(stripped.find("https:"), std::string::npos);
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("@import"), std::string::npos);
  EXPECT_EQ(page.find("@font-face"), std::string::npos);
  EXPECT_EQ(std::regex_search(page, std::regex("(href|src)=\"[^#]")), false);
}

TEST(ReportHtml, HeaderDescribesTheRun) {
  const std::string page = report(test::synthetic_results());
  EXPECT_NE(page.find("<h1>sumonav report: synthetic &lt;test&gt; &amp; co</h1>"), std::string::npos);
  for (const char* fact : {"scenarios/synthetic.yaml", "<td>42</td>", "2021-06-16T14:00:00Z", "2162, 309618",
                           "<td>600</td>", "adi-mems", "lc2d, tc3d", "KF, KF-PCI"}) {
    EXPECT_NE(page.find(fact), std::string::npos) << fact;
  }
}

TEST(ReportHtml, TablesCarryTheNumbers) {
  const std::string page = report(test::synthetic_results());
  // lc2d averages 62/3, 34/3 and 100 * 28 / 62 %; per outage: 20 -> 10 is 50 %.
  EXPECT_NE(page.find("Average over 3 scored outages"), std::string::npos);
  EXPECT_NE(page.find(">20.67<"), std::string::npos);
  EXPECT_NE(page.find(">11.33<"), std::string::npos);
  EXPECT_NE(page.find(">45.16<"), std::string::npos);
  EXPECT_NE(page.find(">50.00<"), std::string::npos);
  // tc3d by satellites: 3 -> 8 / 4.5 (43.75 %), 2 -> 10.5 / 8.5 (19.05 %).
  EXPECT_NE(page.find("The Number of Visible Satellites"), std::string::npos);
  EXPECT_NE(page.find(">43.75<"), std::string::npos);
  EXPECT_NE(page.find(">19.05<"), std::string::npos);
  EXPECT_NE(page.find(">4.50<"), std::string::npos);
  EXPECT_NE(page.find("Averages by outage duration"), std::string::npos);  // lc2d has 60 s and 120 s
  // A missing statistic shows as a dash, never as nan.
  EXPECT_EQ(page.find(">nan<"), std::string::npos);
  EXPECT_NE(page.find(">\u2014<"), std::string::npos);
}

TEST(ReportHtml, FilterUpdatesTablePerScheme) {
  RunResults r = test::synthetic_results();
  results::UpdateCounts c;
  c.fused = 123;
  c.rejected = 4;
  c.resets = 1;
  c.nis_sum = 307.5;  // over 246 dof: 1.25
  c.nis_dof = 246;
  test::method(r.outages[0], "kf").updates_before = c;
  const std::string page = report(r);
  const std::size_t table = page.find("<table class=\"data updates\">");
  ASSERT_NE(table, std::string::npos);
  const std::string row = page.substr(table, page.find("</table>", table) - table);
  EXPECT_NE(row.find("<td>KF</td><td class=\"num\">123</td><td class=\"num\">4</td><td class=\"num\">1</td>"
                     "<td class=\"num\">1.25</td><td class=\"num\">0</td>"),
            std::string::npos)
      << row;
  EXPECT_NE(row.find("<td>KF-PCI</td><td class=\"num\">0</td>"), std::string::npos) << row;
  EXPECT_EQ(test::check_html(page), "");
}

TEST(ReportHtml, PciPerOutageTableOnlyWithPciDiagnostics) {
  EXPECT_EQ(report(test::synthetic_results()).find("PCI per outage"), std::string::npos);
  RunResults r = test::synthetic_results();
  results::PciOutageMetrics p;
  p.models_attempted = 3;
  p.models_fitted = 2;
  p.cascades = 4;
  p.training_samples = 590;
  p.training_span_s = 299.0;
  p.target_rms = 0.5;
  p.vaf_pct = 7.5;
  p.inputs_clamped = 58;
  p.corrections_applied = 110;
  p.corrections_guarded = 10;
  p.max_abs_correction = 1.125;
  test::method(r.outages[4], "kf-pci").pci = p;
  const std::string page = report(r);
  const std::size_t table = page.find("<table class=\"data pci\">");
  ASSERT_NE(table, std::string::npos);
  const std::string t = page.substr(table, page.find("</table>", table) - table);
  EXPECT_NE(t.find("Target RMS (m)"), std::string::npos) << t;
  EXPECT_NE(t.find("<td>KF-PCI</td><td class=\"num\">2 / 3</td><td class=\"num\">4</td><td class=\"num\">590</td>"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find(">1.1250<"), std::string::npos) << t;
  EXPECT_EQ(test::check_html(page), "");
}

// The TC error budget: per satellite count, the KF's error at the start, the RMS of KF,
// KF-PCI and the 0-satellite variant of the same outages (synthetic_results: tc3d veh1 #1
// with 3, 2, 0 satellites; #2 with 3, 2).
TEST(ReportHtml, TcErrorBudgetBySatellitesKept) {
  const std::string page = report(test::synthetic_results());
  const std::size_t table = page.find("<table class=\"data budget\">");
  ASSERT_NE(table, std::string::npos);
  const std::string t = page.substr(table, page.find("</table>", table) - table);
  EXPECT_NE(t.find("Dead reckoning: KF RMS with 0 satellites (m)"), std::string::npos) << t;
  EXPECT_NE(t.find("<tr><td class=\"num\">0</td>"), std::string::npos) << t;
  EXPECT_NE(t.find("<td class=\"num\">0.00</td>"), std::string::npos) << t;  // the series start at 0 m
  EXPECT_EQ(test::check_html(page), "");
}

// KF-PCI above its ceiling (kf-oracle) is a defect the report names; below it, nothing.
TEST(ReportHtml, KfPciAboveItsOracleIsFlaggedAsADefect) {
  const auto with_oracle = [](double factor_of_kf_pci) {
    RunResults r = test::synthetic_results();
    r.methods.push_back("kf-oracle");
    for (results::OutageResult& o : r.outages) {
      const results::MethodOutageMetrics& pci = test::method(o, "kf-pci");
      o.methods.push_back(test::method_metrics("kf-oracle", pci.rms_2d_m * factor_of_kf_pci, pci.samples));
    }
    return report(r);
  };
  const std::string above = with_oracle(2.0);  // the oracle twice KF-PCI's error
  EXPECT_NE(above.find("<p class=\"defect\"><strong>Defect:</strong> KF-PCI gains more than its ceiling"),
            std::string::npos);
  EXPECT_NE(above.find("over all outages, 3 satellites, 2 satellites"), std::string::npos);
  EXPECT_EQ(test::check_html(above), "");
  EXPECT_EQ(with_oracle(0.5).find("class=\"defect\""), std::string::npos);
  EXPECT_EQ(report(test::synthetic_results()).find("class=\"defect\""), std::string::npos);
}

TEST(ReportHtml, EveryFigureWithContent) {
  const std::string page = report(test::synthetic_results());
  for (const char* id : {"fig-map-lc2d", "fig-error-lc2d", "fig-bars-lc2d", "fig-sats-lc2d", "fig-cdf-lc2d",
                         "fig-drift-lc2d", "fig-map-tc3d", "fig-error-tc3d", "fig-bars-tc3d", "fig-sats-tc3d",
                         "fig-cdf-tc3d", "fig-drift-tc3d", "fig-sky"}) {
    const std::string f = figure(page, id);
    ASSERT_FALSE(f.empty()) << id;
    EXPECT_NE(f.find("data-figure=\""), std::string::npos) << id;
    EXPECT_NE(f.find("<svg "), std::string::npos) << id;
    EXPECT_NE(f.find("<figcaption>"), std::string::npos) << id;
    EXPECT_GE(count(f, "<polyline") + count(f, "<rect") + count(f, "<circle"), 3u) << id;
    EXPECT_EQ(test::check_html(f), "") << id;
  }
  const std::string map = figure(page, "fig-map-lc2d");
  EXPECT_NE(map.find("class=\"scale-bar\""), std::string::npos);
  EXPECT_NE(map.find("class=\"roads\""), std::string::npos);
  EXPECT_NE(map.find("data-method=\"kf-pci\""), std::string::npos);
  EXPECT_EQ(count(map, "<circle"), 4u);  // outages 1 and 2 of two vehicles, numbered
  EXPECT_EQ(count(figure(page, "fig-error-lc2d"), "class=\"panel\""), 4u);
  EXPECT_EQ(count(figure(page, "fig-error-tc3d"), "class=\"panel\""), 6u);
  EXPECT_EQ(count(figure(page, "fig-bars-lc2d"), "class=\"bar-group\""), 4u);
  EXPECT_EQ(count(figure(page, "fig-sats-tc3d"), "class=\"bar-group\""), 4u);
  const std::string sky = figure(page, "fig-sky");
  EXPECT_EQ(count(sky, "class=\"sat\""), 2u);
  for (const char* label : {">los<", ">nlos<", ">outage<", ">N<", ">E<", ">S<", ">W<", ">30\u00b0<"}) {
    EXPECT_NE(sky.find(label), std::string::npos) << label;
  }
}

/// The points of every <polyline> inside the first element opening with `marker` (up to its
/// closing "</g>"), one vector of (x, y) per polyline.
std::vector<std::vector<std::pair<double, double>>> polylines_in(const std::string& svg, const std::string& marker) {
  std::vector<std::vector<std::pair<double, double>>> out;
  const std::size_t start = svg.find(marker);
  if (start == std::string::npos) return out;
  const std::string part = svg.substr(start, svg.find("</g>", start) - start);
  for (std::size_t p = part.find("points=\""); p != std::string::npos; p = part.find("points=\"", p + 1)) {
    const std::size_t end = part.find('"', p + 8);
    std::istringstream in(part.substr(p + 8, end - p - 8));
    std::vector<std::pair<double, double>> pts;
    for (std::string xy; in >> xy;) {
      const std::size_t comma = xy.find(',');
      pts.emplace_back(std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1)));
    }
    out.push_back(std::move(pts));
  }
  return out;
}

TEST(ReportHtml, MonteCarloHeaderFailedUnitsAndRunColumns) {
  const std::string page = report(test::synthetic_monte_carlo_results());
  EXPECT_EQ(test::check_html(page), "");
  EXPECT_NE(page.find("<th scope=\"row\">Monte Carlo runs</th><td>3</td>"), std::string::npos);
  EXPECT_NE(page.find("<th scope=\"row\">Traffic seeds</th><td>1001, 1002, 1003</td>"), std::string::npos);
  EXPECT_NE(page.find("<th scope=\"row\">Vehicles</th><td>2</td>"), std::string::npos);
  EXPECT_NE(page.find("<th scope=\"row\">Vehicle drives (all runs)</th><td>5</td>"), std::string::npos);
  EXPECT_NE(page.find("<th scope=\"row\">Failed units</th><td>1</td>"), std::string::npos);
  const std::size_t failed = page.find("<section id=\"failed-units\">");
  ASSERT_NE(failed, std::string::npos);
  const std::string table = page.substr(failed, page.find("</section>", failed) - failed);
  EXPECT_NE(table.find("<td class=\"num\">2</td><td>a&lt;b&amp;&quot;c&quot;</td><td class=\"num\">1003</td>"
                       "<td>sensors threw: &lt;bad &quot;fix&quot;&gt;, &amp; more</td>"),
            std::string::npos)
      << table;
  // The vehicle and per-outage tables get a Run column.
  EXPECT_NE(page.find("<th>Run</th><th>Vehicle</th><th>Start (s)</th>"), std::string::npos);
  EXPECT_NE(page.find("<th rowspan=\"2\">No.</th><th rowspan=\"2\">Run</th>"), std::string::npos);
  EXPECT_NE(page.find("colspan=\"9\">Average over 9 scored outages"), std::string::npos);

  // A single run has no failed-unit table, no Run column, and says so in the header.
  const std::string single = report(test::synthetic_results());
  EXPECT_EQ(single.find("id=\"failed-units\""), std::string::npos);
  EXPECT_NE(single.find("<th scope=\"row\">Monte Carlo runs</th><td>1</td>"), std::string::npos);
  EXPECT_NE(single.find("<th scope=\"row\">Failed units</th><td>0</td>"), std::string::npos);
  EXPECT_EQ(single.find("<th>Run</th>"), std::string::npos);
  EXPECT_EQ(single.find("Traffic seeds"), std::string::npos);
}

TEST(ReportHtml, ManyTrafficSeedsAreCounted) {
  RunResults r = test::synthetic_monte_carlo_results();
  r.traffic_seeds.clear();
  for (std::uint64_t k = 0; k < 30; ++k) r.traffic_seeds.push_back(500 + k);
  const std::string page = report(r);
  EXPECT_NE(page.find("500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510, 511, \u2026 (30 in all)"),
            std::string::npos);
}

TEST(ReportHtml, MonteCarloTablesCarryTheStatistics) {
  const std::string page = report(test::synthetic_monte_carlo_results());
  const std::size_t start = page.find("<section id=\"monte-carlo\">");
  ASSERT_NE(start, std::string::npos);
  const std::string mc = page.substr(start, page.find("<section class=\"scheme\"", start) - start);
  EXPECT_NE(mc.find("all 3 runs and every vehicle"), std::string::npos);
  const std::size_t lc = mc.find("id=\"monte-carlo-lc2d\"");
  ASSERT_NE(lc, std::string::npos);
  const std::string lc_mc = mc.substr(lc, mc.find("</table>", lc) - lc);
  // All 9 lc2d outages: KF mean 184/9, CI +- t_{0.975,8} sqrt(1006/9) / 3, median 20, p95 36,
  // SD sqrt(1006/9); improvement 50 % with Fieller's [43.09, 56.07].
  EXPECT_NE(lc_mc.find("<tr><th scope=\"row\">All</th><td class=\"num\">10</td><td class=\"num\">9</td>"
                       "<td class=\"num\">20.44</td><td class=\"num\">[12.32, 28.57]</td><td class=\"num\">20.00</td>"
                       "<td class=\"num\">36.00</td><td class=\"num\">10.57</td>"),
            std::string::npos)
      << lc_mc;
  EXPECT_NE(lc_mc.find("<td class=\"num\">50.00</td><td class=\"num\">[43.09, 56.07]</td></tr>"), std::string::npos);
  // The 60 s and 120 s rows: KF p95 13.70, median 26.00.
  EXPECT_NE(lc_mc.find("<th scope=\"row\">60 s</th>"), std::string::npos);
  EXPECT_NE(lc_mc.find(">13.70<"), std::string::npos);
  EXPECT_NE(lc_mc.find("<th scope=\"row\">120 s</th>"), std::string::npos);
  EXPECT_NE(lc_mc.find(">26.00<"), std::string::npos);
  EXPECT_EQ(lc_mc.find("visible sats</th>"), std::string::npos);  // one satellite count only
  // Per-run averages: KF 18 / 21.33 / 24.
  const std::size_t runs = mc.find("class=\"data monte-carlo-runs\"", lc);
  ASSERT_NE(runs, std::string::npos);
  const std::string runs_table = mc.substr(runs, mc.find("</table>", runs) - runs);
  EXPECT_NE(runs_table.find("<tr><td class=\"num\">1</td><td class=\"num\">4</td><td class=\"num\">3</td>"
                            "<td class=\"num\">21.33</td><td class=\"num\">11.33</td>"),
            std::string::npos)
      << runs_table;
  // tc3d: rows per satellite count; two outages with 3 satellites have an unbounded interval.
  const std::size_t tc = mc.find("id=\"monte-carlo-tc3d\"");
  ASSERT_NE(tc, std::string::npos);
  const std::string tc_mc = mc.substr(tc, mc.find("</table>", tc) - tc);
  EXPECT_NE(tc_mc.find("<th scope=\"row\">3 visible sats</th>"), std::string::npos);
  EXPECT_NE(tc_mc.find("<td class=\"num\">50.00</td><td class=\"num\">\u2014</td></tr>"), std::string::npos);
  // 3.125 % lies exactly halfway at two decimals and rounds to even: 3.12.
  EXPECT_NE(tc_mc.find("<td class=\"num\">3.12</td><td class=\"num\">[-177.70, 23.87]</td></tr>"), std::string::npos);
  EXPECT_EQ(mc.find(">nan<"), std::string::npos);
}

TEST(ReportHtml, ErrorCdfFigureHasOneStepCurvePerMethod) {
  const std::string page = report(test::synthetic_monte_carlo_results());
  const std::string cdf = figure(page, "fig-cdf-lc2d");
  ASSERT_FALSE(cdf.empty());
  EXPECT_NE(cdf.find("data-figure=\"error-cdf\""), std::string::npos);
  EXPECT_EQ(test::check_html(cdf), "");
  EXPECT_EQ(count(cdf, "class=\"guide\""), 2u);
  for (const char* m : {"kf", "kf-pci"}) {
    const auto lines = polylines_in(cdf, std::string("<g data-method=\"") + m + "\">");
    ASSERT_EQ(lines.size(), 1u) << m;
    const auto& pts = lines[0];
    // Axis start, two points per step of the 9 scored outages, the right edge.
    ASSERT_EQ(pts.size(), 1u + 2u * 9u + 1u) << m;
    // A CDF never decreases: y (downwards in SVG) never grows, x never shrinks.
    for (std::size_t i = 1; i < pts.size(); ++i) {
      EXPECT_GE(pts[i].first, pts[i - 1].first) << m << " " << i;
      EXPECT_LE(pts[i].second, pts[i - 1].second) << m << " " << i;
    }
    // It rises by 1/9 of the plot height at each outage: 250 px / 9 = 27.8 px.
    EXPECT_NEAR(pts[1].second - pts[2].second, 250.0 / 9.0, 0.11) << m;
    EXPECT_NEAR(pts.front().second - pts.back().second, 250.0, 0.11) << m;
  }
  // The KF curve lies right of the KF-PCI one: its median step is at 20 m, KF-PCI's at 10 m.
  const auto kf = polylines_in(cdf, "<g data-method=\"kf\">")[0];
  const auto pci = polylines_in(cdf, "<g data-method=\"kf-pci\">")[0];
  EXPECT_GT(kf[9].first, pci[9].first);
  EXPECT_NE(cdf.find("over the 9 outages scored"), std::string::npos);
}

TEST(ReportHtml, ErrorCdfOfManyOutagesIsThinned) {
  RunResults r = test::synthetic_monte_carlo_results();
  r.outages.resize(10);  // lc2d only
  r.schemes = {"lc2d"};
  for (int k = 0; k < 2500; ++k) {
    OutageResult o = test::outage("lc2d", "veh1", 3 + k, 10.0 * k, 20, 0, "auto", 5.0 + 0.01 * k, 4.0 + 0.005 * k);
    o.run = k % 3;
    r.outages.push_back(std::move(o));
  }
  const std::string cdf = figure(report(r), "fig-cdf-lc2d");
  const auto kf = polylines_in(cdf, "<g data-method=\"kf\">");
  ASSERT_EQ(kf.size(), 1u);
  EXPECT_LE(kf[0].size(), svg::kMaxCdfPoints + 3);
  EXPECT_GE(kf[0].size(), svg::kMaxCdfPoints);
  EXPECT_NE(cdf.find("Drawn through 1000 evenly spaced ranks."), std::string::npos);
}

TEST(ReportHtml, DriftFigureShowsMeanAndP95PerDuration) {
  const std::string page = report(test::synthetic_monte_carlo_results());
  const std::string drift = figure(page, "fig-drift-lc2d");
  ASSERT_FALSE(drift.empty());
  EXPECT_NE(drift.find("data-figure=\"drift\""), std::string::npos);
  EXPECT_EQ(test::check_html(drift), "");
  EXPECT_EQ(count(drift, "class=\"panel\""), 2u);  // 60 s and 120 s
  EXPECT_NE(drift.find("60 s outages \u00b7 4 scored"), std::string::npos);
  EXPECT_NE(drift.find("120 s outages \u00b7 5 scored"), std::string::npos);
  EXPECT_NE(drift.find("stroke-dasharray=\"5 3\""), std::string::npos);
  // The 60 s panel comes first: its KF mean and p95 curves have a point per second.
  const auto mean = polylines_in(drift, "<g data-method=\"kf\" data-stat=\"mean\">");
  const auto p95 = polylines_in(drift, "<g data-method=\"kf\" data-stat=\"p95\">");
  ASSERT_EQ(mean.size(), 1u);
  ASSERT_EQ(p95.size(), 1u);
  ASSERT_EQ(mean[0].size(), 60u);
  ASSERT_EQ(p95[0].size(), 60u);
  // Second 59: mean 11 * 59 / 40 = 16.2 m, p95 13.7 * 59 / 40 = 20.2 m on an axis to 25 m
  // (the plot area is 198 px high, from y = 52 down to 250; coordinates have one decimal).
  EXPECT_NEAR(mean[0].back().second, 250.0 - 198.0 * (11.0 * 59.0 / 40.0) / 25.0, 0.051);
  EXPECT_NEAR(p95[0].back().second, 250.0 - 198.0 * (13.7 * 59.0 / 40.0) / 25.0, 0.051);
  EXPECT_NEAR(mean[0].front().second, 250.0, 0.051);  // no error at the outage's start
  EXPECT_EQ(count(drift, "data-stat=\"mean\""), 4u);  // 2 methods x 2 panels
  EXPECT_EQ(count(drift, "data-stat=\"p95\""), 4u);

  // One duration: a single panel over all outages.
  const std::string tc = figure(page, "fig-drift-tc3d");
  EXPECT_EQ(count(tc, "class=\"panel\""), 1u);
  EXPECT_NE(tc.find("all outages \u00b7 4 scored"), std::string::npos);
}

TEST(ReportHtml, NoScoredOutageNoMonteCarloSection) {
  RunResults r = test::synthetic_monte_carlo_results();
  for (OutageResult& o : r.outages) test::method(o, "kf") = test::method_metrics("kf", std::nan(""), 0);
  const std::string page = report(r);
  EXPECT_EQ(test::check_html(page), "");
  EXPECT_EQ(page.find("id=\"monte-carlo\""), std::string::npos);
  EXPECT_TRUE(figure(page, "fig-cdf-lc2d").empty());
  EXPECT_TRUE(figure(page, "fig-drift-lc2d").empty());
  // Scored outages without error series: the CDF stays, the drift figure goes.
  RunResults bare = test::synthetic_monte_carlo_results();
  for (OutageResult& o : bare.outages) {
    for (MethodOutageMetrics& m : o.methods) m.error_1hz_m.clear();
  }
  const std::string bare_page = report(bare);
  EXPECT_FALSE(figure(bare_page, "fig-cdf-lc2d").empty());
  EXPECT_TRUE(figure(bare_page, "fig-drift-lc2d").empty());
}

TEST(ReportHtml, MonteCarloReportIsWellFormedAndDeterministic) {
  const RunResults r = test::synthetic_monte_carlo_results();
  const std::string page = report(r, {true});
  EXPECT_EQ(test::check_html(page), "");
  EXPECT_EQ(page, report(r, {true}));
  EXPECT_EQ(page.find(test::kOddVehicle), std::string::npos);
}

TEST(ReportHtml, EscapesEverything) {
  const std::string page = report(test::synthetic_results());
  EXPECT_EQ(page.find(test::kOddVehicle), std::string::npos);
  EXPECT_NE(page.find("a&lt;b&amp;&quot;c&quot;"), std::string::npos);
  EXPECT_EQ(page.find("<test>"), std::string::npos);
}

TEST(ReportHtml, FiguresWithoutDataAreLeftOut) {
  RunResults r = test::synthetic_results();
  r.schemes = {"lc2d"};
  r.outages.resize(4);
  r.tracks.resize(6);
  r.sky.clear();
  const std::string page = report(r);
  EXPECT_EQ(test::check_html(page), "");
  EXPECT_FALSE(figure(page, "fig-map-lc2d").empty());
  for (const char* id : {"fig-map-tc3d", "fig-error-tc3d", "fig-bars-tc3d", "fig-sats-tc3d", "fig-sky"}) {
    EXPECT_TRUE(figure(page, id).empty()) << id;
  }
  // No track, no error series: no map and no error figure, but the bars remain.
  for (OutageResult& o : r.outages) {
    for (MethodOutageMetrics& m : o.methods) m.error_1hz_m.clear();
  }
  r.tracks.clear();
  const std::string bare = report(r);
  EXPECT_TRUE(figure(bare, "fig-map-lc2d").empty());
  EXPECT_TRUE(figure(bare, "fig-error-lc2d").empty());
  EXPECT_FALSE(figure(bare, "fig-bars-lc2d").empty());
  EXPECT_EQ(test::check_html(bare), "");
}

TEST(ReportHtml, SingleMethodRun) {
  RunResults r = test::synthetic_results();
  test::remove_method(r, "kf-pci");
  const std::string page = report(r);
  EXPECT_EQ(test::check_html(page), "");
  EXPECT_EQ(test::check_html(report(r, {true})), "");  // the paper's tables show dashes for KF-PCI
  EXPECT_EQ(page.find("Improvement (%)"), std::string::npos);
  EXPECT_EQ(page.find("The improvement"), std::string::npos);
  EXPECT_EQ(page.find("data-method=\"kf-pci\""), std::string::npos);
  EXPECT_EQ(page.find("KF-PCI in blue"), std::string::npos);
  EXPECT_NE(page.find(">20.67<"), std::string::npos);
  // Without the baseline: no improvement column either, and KF-PCI keeps its blue.
  RunResults pci = test::synthetic_results();
  test::remove_method(pci, "kf");
  const std::string pci_page = report(pci);
  EXPECT_EQ(test::check_html(pci_page), "");
  EXPECT_EQ(test::check_html(report(pci, {true})), "");
  EXPECT_EQ(pci_page.find("Improvement (%)"), std::string::npos);
  EXPECT_NE(figure(pci_page, "fig-cdf-lc2d").find("<g data-method=\"kf-pci\"><polyline"), std::string::npos);
  EXPECT_NE(figure(pci_page, "fig-error-lc2d").find("KF-PCI in blue"), std::string::npos);
}

// The <table> element of `page` starting with `opening` ("" when none).
std::string table(const std::string& page, const std::string& opening, std::size_t from = 0) {
  const std::size_t start = page.find(opening, from);
  if (start == std::string::npos) return "";
  return page.substr(start, page.find("</table>", start) + 8 - start);
}

// KF and KF-PCI alone: one compared method, so the improvement columns carry no method name
// (the layout of the reports written before methods were a list).
TEST(ReportHtml, OneComparedMethodHasUnnamedImprovementColumns) {
  const RunResults r = test::synthetic_results();
  const std::string page = report(r, {true});
  const std::string outages = table(page, "<table class=\"data outages\">");
  EXPECT_NE(outages.find("<th rowspan=\"2\">Improvement (%)</th></tr><tr>"), std::string::npos) << outages;
  EXPECT_EQ(outages.find("<th colspan=\"1\">"), std::string::npos) << outages;
  const std::string mc = table(page, "<table class=\"data monte-carlo\">");
  EXPECT_NE(mc.find("<th colspan=\"2\">Improvement of the mean (%)</th>"), std::string::npos) << mc;
}

TEST(ReportHtml, AThirdMethodHasItsColumnsAndCurves) {
  const RunResults r = test::synthetic_three_method_results();
  const std::string page = report(r, {true});
  EXPECT_EQ(test::check_html(page), "");
  EXPECT_NE(page.find("KF, KF-PCI, KF-TEST"), std::string::npos);
  // Per-outage table: three columns under each error, an improvement column per compared method.
  const std::string outages = table(page, "<table class=\"data outages\">");
  EXPECT_NE(outages.find("<th colspan=\"3\">RMS error in position (m)</th>"), std::string::npos) << outages;
  EXPECT_NE(outages.find("<th colspan=\"2\">Improvement (%)</th>"), std::string::npos);
  EXPECT_NE(outages.find("<th>KF</th><th>KF-PCI</th><th>KF-TEST</th><th>KF</th>"), std::string::npos);
  EXPECT_NE(outages.find("<th>KF-TEST</th><th>KF-PCI</th><th>KF-TEST</th></tr></thead>"), std::string::npos);
  // lc2d veh1 #1: RMS 20 / 10 / 5, improvements 50 % and 75 %; the averages 62/3, 34/3, 17/3
  // with 45.16 % and 72.58 %.
  EXPECT_NE(outages.find("<td class=\"num\">20.00</td><td class=\"num\">10.00</td><td class=\"num\">5.00</td>"),
            std::string::npos);
  EXPECT_NE(outages.find("<td class=\"num\">50.00</td><td class=\"num\">75.00</td></tr>"), std::string::npos);
  EXPECT_NE(outages.find("<td class=\"num\">20.67</td><td class=\"num\">11.33</td><td class=\"num\">5.67</td>"),
            std::string::npos);
  EXPECT_NE(outages.find("<td class=\"num\">45.16</td><td class=\"num\">72.58</td></tr></tfoot>"), std::string::npos);
  // tc3d by satellites: 3 -> 8 / 4.5 / 2.25, 43.75 % and 71.88 %.
  const std::string sats = table(page, "<table class=\"data by-sats\">", page.find("id=\"scheme-tc3d\""));
  EXPECT_NE(sats.find("<td class=\"num\">8.00</td><td class=\"num\">4.50</td><td class=\"num\">2.25</td>"
                      "<td class=\"num\">43.75</td><td class=\"num\">71.88</td>"),
            std::string::npos)
      << sats;
  // Monte Carlo: a block of five columns and an improvement pair per method.
  const std::string mc = table(page, "<table class=\"data monte-carlo\">");
  EXPECT_NE(mc.find("<th colspan=\"5\">KF-TEST: RMS 2D error per outage (m)</th>"), std::string::npos) << mc;
  EXPECT_NE(mc.find("<th colspan=\"2\">KF-TEST: improvement of the mean (%)</th>"), std::string::npos);
  EXPECT_NE(page.find("The improvement of each method M other than KF is 100 (KF \u2212 M) / KF"), std::string::npos);

  // The third's curves, in the palette's third colour (green).
  const std::string green = "stroke=\"#2ca02c\"";
  const std::string cdf = figure(page, "fig-cdf-lc2d");
  ASSERT_EQ(polylines_in(cdf, "<g data-method=\"kf-test\">").size(), 1u);
  EXPECT_NE(cdf.find("<g data-method=\"kf-test\"><polyline"), std::string::npos);
  EXPECT_NE(cdf.substr(cdf.find("<g data-method=\"kf-test\">")).find(green), std::string::npos);
  EXPECT_NE(cdf.find("KF in red, KF-PCI in blue, KF-TEST in green."), std::string::npos);
  const std::string drift = figure(page, "fig-drift-lc2d");
  EXPECT_EQ(count(drift, "data-stat=\"mean\""), 6u);  // 3 methods x 2 panels
  EXPECT_EQ(polylines_in(drift, "<g data-method=\"kf-test\" data-stat=\"p95\">").size(), 1u);
  EXPECT_NE(drift.find(">KF-TEST 95th pct<"), std::string::npos);
  EXPECT_GE(count(figure(page, "fig-error-lc2d"), green), 4u);  // a line per panel
  EXPECT_EQ(count(figure(page, "fig-bars-lc2d"), "fill=\"#2ca02c\""), 4u);
  const std::string map = figure(page, "fig-map-lc2d");
  EXPECT_NE(map.find("data-method=\"kf-test\" " + green), std::string::npos);
  EXPECT_NE(map.find(">KF-TEST<"), std::string::npos);
  // A one-duration drift figure is widened to hold its six legend entries.
  const std::string tc = figure(page, "fig-drift-tc3d");
  EXPECT_EQ(count(tc, "class=\"panel\""), 1u);
  EXPECT_EQ(tc.find("viewBox=\"0 0 470 "), std::string::npos);
  EXPECT_NE(figure(report(test::synthetic_results()), "fig-drift-tc3d").find("viewBox=\"0 0 470 "), std::string::npos);
}

TEST(ReportHtml, MethodStylesAreFixedByTheMethodsOrder) {
  const std::vector<std::string> methods = {"kf-a", "kf",   "kf-b", "kf-c", "kf-d",
                                            "kf-e", "kf-f", "kf-g", "kf-h", "kf-i"};
  EXPECT_EQ(svg::method_style(methods, "kf").color, "#d62728");  // the baseline is red wherever it is listed
  EXPECT_EQ(svg::method_style(methods, "kf-a").color, "#1f77b4");
  EXPECT_EQ(svg::method_style(methods, "kf-b").color, "#2ca02c");
  EXPECT_FALSE(svg::method_style(methods, "kf-h").alternate);
  // Beyond the eight colours they repeat, dotted.
  const svg::MethodStyle ninth = svg::method_style(methods, "kf-i");
  EXPECT_EQ(ninth.color, "#1f77b4");
  EXPECT_TRUE(ninth.alternate);
  EXPECT_EQ(ninth.stroke("1"), "stroke=\"#1f77b4\" stroke-width=\"1\" stroke-dasharray=\"1.5 2.5\"");
  EXPECT_EQ(ninth.described(), "dotted blue");
  EXPECT_EQ(svg::colour_phrase({"kf", "kf-pci"}, " and "), "KF in red and KF-PCI in blue");
  EXPECT_EQ(method_label("kf-oracle-azimuth"), "KF-ORACLE-AZIMUTH");
}

TEST(ReportHtml, PaperTablesOnlyWhenAsked) {
  const RunResults r = test::synthetic_results();
  const std::string plain = report(r);
  EXPECT_EQ(plain.find("77.91"), std::string::npos);
  EXPECT_EQ(plain.find("class=\"data paper-compare\""), std::string::npos);
  const std::string paper = report(r, {true});
  EXPECT_EQ(count(paper, "class=\"data paper-compare\""), 2u);
  for (const char* v : {">42.6<", ">9.7<", ">77.91<", ">91.4<", ">7.9<", ">15.7<", ">10.4<", ">8.7<"}) {
    EXPECT_NE(paper.find(v), std::string::npos) << v;
  }
}

TEST(ReportHtml, ManyOutagesStayReadable) {
  RunResults r = test::synthetic_results();
  r.outages.resize(4);
  for (int k = 0; k < 60; ++k) {
    r.outages.push_back(test::outage("tc3d", "veh1", k + 1, 10.0 * k, 30, k % 4, "auto", 5.0 + k, 4.0 + k));
  }
  const std::string page = report(r);
  EXPECT_EQ(test::check_html(page), "");
  const std::string err = figure(page, "fig-error-tc3d");
  EXPECT_EQ(count(err, "class=\"panel\""), svg::kMaxErrorPanels);
  EXPECT_NE(err.find("The first 24 of 60 outages are shown; 36 are omitted."), std::string::npos);
  const std::string bars = figure(page, "fig-bars-tc3d");
  EXPECT_EQ(count(bars, "class=\"bar-group\""), svg::kMaxOutageBars);
  EXPECT_NE(bars.find("12 are omitted"), std::string::npos);
}

TEST(ReportHtml, LongTracksAreDownsampled) {
  std::vector<TrackPoint> pts(20000);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i].t_s = static_cast<double>(i);
    pts[i].outage = (i >= 5001 && i <= 5003) ? 1 : 0;  // a short outage between kept points
  }
  const std::vector<std::size_t> keep = svg::downsample(pts, svg::kMaxTrackPoints);
  EXPECT_LE(keep.size(), svg::kMaxTrackPoints + 8);
  EXPECT_GE(keep.size(), svg::kMaxTrackPoints - 8);
  EXPECT_EQ(keep.front(), 0u);
  EXPECT_EQ(keep.back(), pts.size() - 1);
  for (std::size_t i : {5000u, 5001u, 5003u, 5004u}) {
    EXPECT_TRUE(std::find(keep.begin(), keep.end(), i) != keep.end()) << i;
  }
  EXPECT_EQ(svg::downsample(std::vector<TrackPoint>(5), svg::kMaxTrackPoints).size(), 5u);

  RunResults r = test::synthetic_results();
  r.tracks[1] = test::track("veh1", "lc2d", "kf", 0, 50000, {{10000, 10119, 1}});
  const std::string map = figure(report(r), "fig-map-lc2d");
  std::size_t points_drawn = 0;
  const std::string kf = map.substr(map.find("data-method=\"kf\""));
  const std::string kf_track = kf.substr(0, kf.find("</g>"));
  for (std::size_t p = kf_track.find("points=\""); p != std::string::npos; p = kf_track.find("points=\"", p + 1)) {
    const std::size_t end = kf_track.find('"', p + 8);
    points_drawn += count(kf_track.substr(p + 8, end - p - 8), ",");
  }
  EXPECT_GT(points_drawn, 1000u);
  EXPECT_LE(points_drawn, svg::kMaxTrackPoints + 10);
}

TEST(ReportHtml, Deterministic) {
  EXPECT_EQ(report(test::synthetic_results(), {true}), report(test::synthetic_results(), {true}));
}

TEST(ReportHtml, RejectsASummaryOfSomethingElse) {
  const RunResults r = test::synthetic_results();
  nlohmann::json s = summarize(r);
  s.erase("schemes");
  EXPECT_THROW(report_html(r, s), DataError);
  nlohmann::json wrong = summarize(r);
  wrong["seed"] = "forty-two";
  EXPECT_THROW(report_html(r, wrong), DataError);
}

TEST(HtmlText, EscapeAndNumbers) {
  EXPECT_EQ(html::escape("a<b&\"c\"'>"), "a&lt;b&amp;&quot;c&quot;&#39;&gt;");
  EXPECT_EQ(html::fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(html::fixed(2.345, 1), "2.3");
  EXPECT_EQ(html::trimmed(120.0, 2), "120");
  EXPECT_EQ(html::trimmed(2.50, 2), "2.5");
  EXPECT_EQ(html::cell(std::nan(""), 2), "\u2014");
  EXPECT_EQ(html::id_token("tc 3d<x>"), "tc-3d-x-");
  EXPECT_EQ(html::shorten("\u00e9\u00e9\u00e9", 3), "\u00e9\u2026");
  EXPECT_EQ(svg::nice_step(0.7), 0.5);
  EXPECT_EQ(svg::nice_step(2.2), 2.0);
  EXPECT_EQ(svg::nice_ceiling(37.0, 4), 40.0);
  EXPECT_EQ(svg::nice_ticks(0.0, 60.0, 5), (std::vector<double>{0, 10, 20, 30, 40, 50, 60}));
}

}  // namespace
}  // namespace sumonav::results
