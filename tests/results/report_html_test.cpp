// report.html: well formed, self-contained, escaped, with the tables' numbers and every figure.

#include <gtest/gtest.h>

#include <regex>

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

TEST(ReportHtml, EveryFigureWithContent) {
  const std::string page = report(test::synthetic_results());
  for (const char* id : {"fig-map-lc2d", "fig-error-lc2d", "fig-bars-lc2d", "fig-sats-lc2d", "fig-map-tc3d",
                         "fig-error-tc3d", "fig-bars-tc3d", "fig-sats-tc3d", "fig-sky"}) {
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
  EXPECT_NE(map.find("data-method=\"kf_pci\""), std::string::npos);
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
    o.kf->error_1hz_m.clear();
    o.kf_pci->error_1hz_m.clear();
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
  r.methods = {"kf"};
  for (OutageResult& o : r.outages) o.kf_pci.reset();
  for (Track& t : r.tracks) {
    if (t.method == "kf_pci") t.points.clear();
  }
  const std::string page = report(r);
  EXPECT_EQ(test::check_html(page), "");
  EXPECT_EQ(page.find("Improvement (%)"), std::string::npos);
  EXPECT_EQ(page.find("data-method=\"kf_pci\""), std::string::npos);
  EXPECT_NE(page.find(">20.67<"), std::string::npos);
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
