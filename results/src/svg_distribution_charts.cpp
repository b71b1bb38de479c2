// Figures of the Monte Carlo section: the empirical CDF of the per-outage RMS errors and the
// drift (mean and 95th percentile of the error against time into the outage).

#include <algorithm>
#include <cmath>
#include <map>

#include "html_text.hpp"
#include "sumonav/results/monte_carlo_statistics.hpp"
#include "svg_figures.hpp"
#include "svg_plot.hpp"

namespace sumonav::results::svg {

namespace {

std::string num(double v) { return html::trimmed(v, 1); }

// The sorted RMS errors of method `id` over the scored outages.
std::vector<double> scored_rms(const std::vector<const OutageResult*>& outages, const std::string& id,
                               const std::vector<std::string>& methods) {
  const auto k = static_cast<std::size_t>(std::find(methods.begin(), methods.end(), id) - methods.begin());
  std::vector<double> v;
  for (const OutageResult* o : outages) {
    const std::vector<const MethodOutageMetrics*> scored = scored_metrics(*o, methods);
    if (!scored.empty()) v.push_back(scored[k]->rms_2d_m);
  }
  std::sort(v.begin(), v.end());
  return v;
}

// The ECDF of ascending `sorted` as points in data units: exact steps up to kMaxCdfPoints
// values; beyond, the points (x_(i), (i + 1) / n) at evenly spaced ranks i (first and last
// kept), joined straight, which at that density is indistinguishable from the steps.
std::vector<std::pair<double, double>> ecdf_points(const std::vector<double>& sorted, double x_right) {
  std::vector<std::pair<double, double>> pts;
  const std::size_t n = sorted.size();
  const double nd = static_cast<double>(n);
  pts.emplace_back(std::min(0.0, sorted.front()), 0.0);
  if (n <= kMaxCdfPoints) {
    for (std::size_t i = 0; i < n; ++i) {
      pts.emplace_back(sorted[i], static_cast<double>(i) / nd);
      pts.emplace_back(sorted[i], static_cast<double>(i + 1) / nd);
    }
  } else {
    pts.emplace_back(sorted.front(), 0.0);
    const std::size_t m = kMaxCdfPoints;
    std::size_t last = n;  // no rank yet
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i =
          static_cast<std::size_t>(std::llround(static_cast<double>(j) * (nd - 1.0) / static_cast<double>(m - 1)));
      if (i == last) continue;
      pts.emplace_back(sorted[i], static_cast<double>(i + 1) / nd);
      last = i;
    }
  }
  pts.emplace_back(x_right, 1.0);
  return pts;
}

// A polyline of data points broken at NaN values; a lone point becomes a dot.
std::string broken_line(const std::vector<double>& values, const LinearScale& xs, const LinearScale& ys,
                        const MethodStyle& style, bool dashed, const std::string& width) {
  std::string s;
  std::vector<std::pair<double, double>> run;
  const auto flush = [&] {
    if (run.size() >= 2) {
      s += polyline(run, style.stroke(width, dashed));
    } else if (run.size() == 1) {
      s += "<circle cx=\"" + num(run[0].first) + "\" cy=\"" + num(run[0].second) + "\" r=\"2\" fill=\"" + style.color +
           "\"/>";
    }
    run.clear();
  };
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (std::isfinite(values[k])) {
      run.emplace_back(xs(static_cast<double>(k)), ys(values[k]));
    } else {
      flush();
    }
  }
  flush();
  return s;
}

struct DriftPanel {
  std::string title;
  std::vector<std::pair<std::string, DriftProfile>> profiles;  // by method id
  double t_max = 0.0;                                          // [s]
  double e_max = 0.0;                                          // [m]
};

std::string drift_panel(const DriftPanel& p, const std::vector<std::string>& methods, double x0, double y0, double w,
                        double h) {
  const PlotArea area{x0 + 52, y0 + 22, w - 62, h - 62};
  const double t_max = p.t_max > 0.0 ? p.t_max : 1.0;
  const double y_top = nice_ceiling(p.e_max, 4);
  const LinearScale xs{0.0, t_max, area.x, area.x + area.w};
  const LinearScale ys{0.0, y_top, area.y + area.h, area.y};
  std::string s = "<g class=\"panel\">";
  s += text(x0 + 52, y0 + 14, p.title, "class=\"panel-title\"");
  s += axes(area, xs, nice_ticks(0.0, t_max, 5), ys, nice_ticks(0.0, y_top, 4), "time into outage (s)", "2D error (m)");
  for (const auto& [id, profile] : p.profiles) {
    const MethodStyle style = method_style(methods, id);
    s += "<g data-method=\"" + id + "\" data-stat=\"mean\">" +
         broken_line(profile.mean_m, xs, ys, style, false, "1.8") + "</g>";
    s += "<g data-method=\"" + id + "\" data-stat=\"p95\">" + broken_line(profile.p95_m, xs, ys, style, true, "1.4") +
         "</g>";
  }
  s += "</g>";
  return s;
}

int scored_count(const std::vector<const OutageResult*>& outages, const std::vector<std::string>& methods) {
  int n = 0;
  for (const OutageResult* o : outages) n += is_scored(*o, methods) ? 1 : 0;
  return n;
}

}  // namespace

Figure error_cdf_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods) {
  Figure f;
  f.id = "fig-cdf-" + html::id_token(stats.scheme);
  f.kind = "error-cdf";
  std::vector<std::pair<std::string, std::vector<double>>> samples;  // by method id
  double x_max = 0.0;
  for (const std::string& id : methods) {
    std::vector<double> v = scored_rms(stats.outages, id, methods);
    if (v.empty()) continue;
    x_max = std::max(x_max, v.back());
    samples.emplace_back(id, std::move(v));
  }
  if (samples.empty()) return f;
  const std::size_t n = samples.front().second.size();
  const PlotArea area{60, 30, 560, 250};
  const double x_top = nice_ceiling(x_max, 6);
  const LinearScale xs{0.0, x_top, area.x, area.x + area.w};
  const LinearScale ys{0.0, 1.0, area.y + area.h, area.y};
  const std::vector<LegendEntry> entries = method_legend(methods);
  std::string s = open(std::max(area.x + area.w + 90, area.x + legend_width(entries)), area.y + area.h + 50,
                       "Empirical distribution of the RMS 2D error per " + stats.scheme + " outage");
  s += legend(area.x, 18, entries);
  s += axes(area, xs, nice_ticks(0.0, x_top, 6), ys, nice_ticks(0.0, 1.0, 5), "RMS 2D error per outage (m)",
            "fraction of outages");
  // Guides where the median and the 95th percentile are read off.
  for (const auto& [level, label] : {std::pair{0.5, "median"}, std::pair{0.95, "95th pct"}}) {
    const double y = ys(level);
    s += "<line class=\"guide\" x1=\"" + num(area.x) + "\" y1=\"" + num(y) + "\" x2=\"" + num(area.x + area.w) +
         "\" y2=\"" + num(y) + "\" stroke=\"#999\" stroke-dasharray=\"" + kDash + "\"/>";
    s += text(area.x + area.w + 4, y + 4, label, "class=\"tick\"");
  }
  for (const auto& [id, v] : samples) {
    std::vector<std::pair<double, double>> px;
    for (const auto& [x, y] : ecdf_points(v, x_top)) px.emplace_back(xs(x), ys(y));
    s += "<g data-method=\"" + id + "\">" + polyline(px, method_style(methods, id).stroke("1.8")) + "</g>";
  }
  s += "</svg>";
  f.svg = std::move(s);
  f.caption = "Empirical cumulative distribution of the RMS 2D position error per outage (" + stats.scheme +
              "), over the " + std::to_string(n) + " outages scored by every method in all runs and vehicles; " +
              colour_phrase(methods, ", ") +
              ". Where a curve crosses the dashed lines reads its median and 95th percentile.";
  if (n > kMaxCdfPoints) {
    f.caption += " Drawn through " + std::to_string(kMaxCdfPoints) + " evenly spaced ranks.";
  }
  return f;
}

Figure drift_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods) {
  Figure f;
  f.id = "fig-drift-" + html::id_token(stats.scheme);
  f.kind = "drift";
  // One panel per outage duration when there are several, in ascending order.
  std::map<double, std::vector<const OutageResult*>> by_duration;
  for (const OutageResult* o : stats.outages) by_duration[o->duration_s].push_back(o);
  std::vector<std::pair<std::string, std::vector<const OutageResult*>>> groups;
  if (by_duration.size() > 1) {
    for (const auto& [d, members] : by_duration) groups.emplace_back(html::trimmed(d, 2) + " s outages", members);
  } else {
    groups.emplace_back("all outages", stats.outages);
  }
  std::vector<DriftPanel> panels;
  std::size_t with_data = 0;
  for (const auto& [title, members] : groups) {
    DriftPanel p;
    for (const std::string& id : methods) {
      DriftProfile profile = drift_profile(members, id, methods);
      bool any = false;
      for (std::size_t k = 0; k < profile.p95_m.size(); ++k) {
        if (!std::isfinite(profile.p95_m[k])) continue;
        any = true;
        p.t_max = std::max(p.t_max, static_cast<double>(k));
        p.e_max = std::max(p.e_max, profile.p95_m[k]);
      }
      if (any) p.profiles.emplace_back(id, std::move(profile));
    }
    if (p.profiles.empty()) continue;
    ++with_data;
    if (panels.size() >= kMaxDriftPanels) continue;
    p.title = title + " \u00b7 " + std::to_string(scored_count(members, methods)) + " scored";
    panels.push_back(std::move(p));
  }
  if (panels.empty()) return f;
  const std::size_t cols = std::min<std::size_t>(2, panels.size());
  const std::size_t rows = (panels.size() + cols - 1) / cols;
  const double pw = 460.0, ph = 260.0;
  std::vector<LegendEntry> entries;
  for (const std::string& id : methods) {
    const MethodStyle style = method_style(methods, id);
    entries.push_back({method_label(id) + " mean", style.color, false, style.solid_dash()});
    entries.push_back({method_label(id) + " 95th pct", style.color, false, style.dashed_dash()});
  }
  std::string s =
      open(std::max(pw * static_cast<double>(cols) + 10.0, 62.0 + legend_width(entries)),
           30.0 + ph * static_cast<double>(rows), "Error growth against time into the " + stats.scheme + " outages");
  s += legend(62, 18, entries);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    s += drift_panel(panels[k], methods, 5.0 + pw * static_cast<double>(k % cols),
                     30.0 + ph * static_cast<double>(k / cols), pw, ph);
  }
  s += "</svg>";
  f.svg = std::move(s);
  f.caption = "Error growth during the outages (" + stats.scheme +
              "): mean (solid) and 95th percentile (dashed) of the 2D error at each second into the outage, over "
              "the outages scored by every method in all runs and vehicles; " +
              colour_phrase(methods, ", ") + ". At each second only the outages with an error value there count.";
  if (with_data > panels.size()) {
    f.caption += " The first " + std::to_string(panels.size()) + " of " + std::to_string(with_data) +
                 " durations are shown; " + std::to_string(with_data - panels.size()) + " are omitted.";
  }
  return f;
}

}  // namespace sumonav::results::svg
