// Figures (b)-(d): error against time into each outage, and the bar charts.

#include <algorithm>
#include <cmath>

#include "html_text.hpp"
#include "svg_figures.hpp"
#include "svg_plot.hpp"

namespace sumonav::results::svg {

namespace {

std::string num(double v) { return html::trimmed(v, 1); }

std::string sats_text(int n) { return std::to_string(n) + (n == 1 ? " sat" : " sats"); }

bool has_series(const OutageResult& o, const std::vector<std::string>& methods) {
  return std::any_of(methods.begin(), methods.end(), [&](const std::string& id) {
    const MethodOutageMetrics* mm = o.metrics(id);
    return mm != nullptr &&
           std::any_of(mm->error_1hz_m.begin(), mm->error_1hz_m.end(), [](double e) { return std::isfinite(e); });
  });
}

// One method's 1 Hz errors as a line, broken at a missing second (NaN) rather than bridged.
std::string error_line(const std::vector<double>& errors, const LinearScale& xs, const LinearScale& ys,
                       const MethodStyle& style) {
  std::string s;
  std::vector<std::pair<double, double>> run;
  const auto flush = [&] {
    if (run.size() >= 2) {
      s += polyline(run, style.stroke("1.6"));
    } else if (run.size() == 1) {
      s += "<circle cx=\"" + num(run[0].first) + "\" cy=\"" + num(run[0].second) + "\" r=\"2\" fill=\"" + style.color +
           "\"/>";
    }
    run.clear();
  };
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (std::isfinite(errors[i])) {
      run.emplace_back(xs(static_cast<double>(i)), ys(errors[i]));
    } else {
      flush();
    }
  }
  flush();
  return s;
}

std::string error_panel(const OutageResult& o, std::size_t number, const std::vector<std::string>& methods, double x0,
                        double y0, double w, double h) {
  const PlotArea area{x0 + 52, y0 + 22, w - 62, h - 62};
  double t_max = std::isfinite(o.duration_s) ? o.duration_s : 0.0;
  double e_max = 0.0;
  for (const std::string& id : methods) {
    const MethodOutageMetrics* mm = o.metrics(id);
    if (mm == nullptr) continue;
    t_max = std::max(t_max, static_cast<double>(mm->error_1hz_m.size()) - 1.0);
    for (const double e : mm->error_1hz_m) {
      if (std::isfinite(e)) e_max = std::max(e_max, e);
    }
  }
  if (!(t_max > 0.0)) t_max = 1.0;
  const double y_top = nice_ceiling(e_max, 4);
  const LinearScale xs{0.0, t_max, area.x, area.x + area.w};
  const LinearScale ys{0.0, y_top, area.y + area.h, area.y};
  std::string s = "<g class=\"panel\">";
  s += text(x0 + 52, y0 + 14,
            "No. " + std::to_string(number) + " \u00b7 " + html::shorten(o.vehicle, 20) + " \u00b7 outage " +
                std::to_string(o.id) + " \u00b7 " + sats_text(o.visible_sats),
            "class=\"panel-title\"");
  s += axes(area, xs, nice_ticks(0.0, t_max, 5), ys, nice_ticks(0.0, y_top, 4), "time into outage (s)", "2D error (m)");
  for (const std::string& id : methods) {
    const MethodOutageMetrics* mm = o.metrics(id);
    if (mm != nullptr) s += error_line(mm->error_1hz_m, xs, ys, method_style(methods, id));
  }
  s += "</g>";
  return s;
}

// One group of bars (one per method) with its label and hover text.
struct BarGroup {
  std::string label;
  std::string tooltip;
  std::vector<double> values;  // aligned with the methods; NaN draws no bar
};

std::string bar(double x, double top, double bar_w, double bottom, const MethodStyle& style) {
  return "<rect x=\"" + num(x) + "\" y=\"" + num(top) + "\" width=\"" + num(std::max(bar_w - 1.0, 1.0)) +
         "\" height=\"" + num(std::max(bottom - top, 0.5)) + "\" fill=\"" + style.color + "\"" +
         (style.alternate ? " fill-opacity=\"0.5\"" : "") + "/>";
}

std::string grouped_bars(const std::vector<BarGroup>& groups, const std::vector<std::string>& methods,
                         const std::string& x_title, const std::string& y_title, bool value_labels,
                         const std::string& aria) {
  double v_max = 0.0;
  for (const BarGroup& g : groups) {
    for (const double v : g.values) {
      if (std::isfinite(v)) v_max = std::max(v_max, v);
    }
  }
  const double n = static_cast<double>(groups.size());
  const double group_w = std::clamp(880.0 / n, 16.0, 90.0);
  const PlotArea area{60, 30, group_w * n, 260};
  const std::vector<LegendEntry> entries = method_legend(methods);
  const double width = std::max({420.0, area.x + area.w + 20, area.x + legend_width(entries)});
  const double height = area.y + area.h + 56;
  const double y_top = nice_ceiling(v_max * (value_labels ? 1.12 : 1.0), 5);
  const LinearScale ys{0.0, y_top, area.y + area.h, area.y};
  const LinearScale none{0.0, 1.0, area.x, area.x + area.w};
  std::string s = open(width, height, aria);
  s += legend(area.x, 18, entries);
  s += axes(area, none, {}, ys, nice_ticks(0.0, y_top, 5), x_title, y_title);
  // Labels thin out so that they never overlap (about 30 px each).
  const std::size_t label_every = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(30.0 / group_w)));
  const double bar_w = group_w * 0.8 / static_cast<double>(std::max<std::size_t>(1, methods.size()));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double gx = area.x + group_w * static_cast<double>(g) + group_w * 0.1;
    s += "<g class=\"bar-group\"><title>" + html::escape(groups[g].tooltip) + "</title>";
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const double v = groups[g].values[k];
      if (!std::isfinite(v)) continue;
      const double x = gx + bar_w * static_cast<double>(k);
      const double top = ys(v);
      s += bar(x, top, bar_w, area.y + area.h, method_style(methods, methods[k]));
      if (value_labels) s += text(x + bar_w / 2, top - 4, html::fixed(v, 1), "text-anchor=\"middle\" class=\"tick\"");
    }
    if (g % label_every == 0) {
      s += text(gx + group_w * 0.4, area.y + area.h + 15, groups[g].label, "text-anchor=\"middle\" class=\"tick\"");
    }
    s += "</g>";
  }
  s += "</svg>";
  return s;
}

std::string method_values_text(const std::vector<double>& v, const std::vector<std::string>& methods) {
  std::string s;
  for (std::size_t k = 0; k < methods.size(); ++k) {
    s += (s.empty() ? "" : ", ") + method_label(methods[k]) + " " + html::cell(v[k], 2) + " m";
  }
  return s;
}

// "KF beside KF-PCI".
std::string labels_beside(const std::vector<std::string>& methods) {
  std::string s;
  for (const std::string& id : methods) s += (s.empty() ? "" : " beside ") + method_label(id);
  return s;
}

}  // namespace

std::string figure_html(const Figure& f) {
  if (f.svg.empty()) return "";
  return "<figure id=\"" + html::escape(f.id) + "\" data-figure=\"" + html::escape(f.kind) + "\">" + f.svg +
         "<figcaption>" + html::escape(f.caption) + "</figcaption></figure>\n";
}

Figure error_vs_time_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods) {
  Figure f;
  f.id = "fig-error-" + html::id_token(stats.scheme);
  f.kind = "error-vs-time";
  std::vector<std::size_t> drawn;  // indices into stats.outages
  std::size_t with_series = 0;
  for (std::size_t i = 0; i < stats.outages.size(); ++i) {
    if (!has_series(*stats.outages[i], methods)) continue;
    ++with_series;
    if (drawn.size() < kMaxErrorPanels) drawn.push_back(i);
  }
  if (drawn.empty()) return f;
  const std::size_t cols = std::min<std::size_t>(3, drawn.size());
  const std::size_t rows = (drawn.size() + cols - 1) / cols;
  const double pw = 310.0, ph = 210.0;
  const std::vector<LegendEntry> entries = method_legend(methods);
  std::string s =
      open(std::max(pw * static_cast<double>(cols) + 10.0, 62.0 + legend_width(entries)),
           30.0 + ph * static_cast<double>(rows), "2D error against time into each " + stats.scheme + " outage");
  s += legend(62, 18, entries);
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const double x0 = 5.0 + pw * static_cast<double>(k % cols);
    const double y0 = 30.0 + ph * static_cast<double>(k / cols);
    s += error_panel(*stats.outages[drawn[k]], drawn[k] + 1, methods, x0, y0, pw, ph);
  }
  s += "</svg>";
  f.svg = std::move(s);
  f.caption = "2D position error against time into each outage (" + stats.scheme + "), " +
              colour_phrase(methods, " and ") + "; panels are numbered like the per-outage table.";
  if (with_series > drawn.size()) {
    f.caption += " The first " + std::to_string(drawn.size()) + " of " + std::to_string(with_series) +
                 " outages are shown; " + std::to_string(with_series - drawn.size()) + " are omitted.";
  }
  if (with_series < stats.outages.size()) {
    f.caption += " " + std::to_string(stats.outages.size() - with_series) + " outages have no error series.";
  }
  return f;
}

Figure outage_bars_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods) {
  Figure f;
  f.id = "fig-bars-" + html::id_token(stats.scheme);
  f.kind = "outage-bars";
  std::vector<BarGroup> groups;
  std::size_t with_stats = 0;
  for (std::size_t i = 0; i < stats.outages.size(); ++i) {
    const OutageResult& o = *stats.outages[i];
    BarGroup g;
    g.values.assign(methods.size(), std::nan(""));
    bool any = false;
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const MethodOutageMetrics* mm = o.metrics(methods[k]);
      if (has_statistics(mm)) {
        g.values[k] = mm->rms_2d_m;
        any = true;
      }
    }
    if (!any) continue;
    ++with_stats;
    if (groups.size() >= kMaxOutageBars) continue;
    g.label = std::to_string(i + 1);
    g.tooltip = "No. " + std::to_string(i + 1) + ": " + o.vehicle + ", outage " + std::to_string(o.id) + ", " +
                sats_text(o.visible_sats) + ", " + html::trimmed(o.duration_s, 2) + " s: RMS " +
                method_values_text(g.values, methods);
    groups.push_back(std::move(g));
  }
  if (groups.empty()) return f;
  f.svg = grouped_bars(groups, methods, "outage (No. in the per-outage table)", "RMS 2D error (m)", false,
                       "RMS error per " + stats.scheme + " outage");
  f.caption = "RMS 2D position error per outage (" + stats.scheme + "), " + labels_beside(methods) + ".";
  if (with_stats > groups.size()) {
    f.caption += " The first " + std::to_string(groups.size()) + " of " + std::to_string(with_stats) +
                 " outages are shown; " + std::to_string(with_stats - groups.size()) + " are omitted.";
  }
  return f;
}

Figure visible_sats_figure(const SchemeStatistics& stats, const std::vector<std::string>& methods) {
  Figure f;
  f.id = "fig-sats-" + html::id_token(stats.scheme);
  f.kind = "visible-sats-bars";
  std::vector<BarGroup> groups;
  for (const VisibleSatsGroup& vg : stats.by_visible_sats) {
    BarGroup g;
    for (const MethodAverage& m : vg.average.methods) g.values.push_back(m.rms_2d_m);
    if (std::none_of(g.values.begin(), g.values.end(), [](double v) { return std::isfinite(v); })) continue;
    g.label = sats_text(vg.visible_sats);
    g.tooltip = sats_text(vg.visible_sats) + ", " + std::to_string(vg.average.outages_scored) +
                " outages scored: average RMS " + method_values_text(g.values, methods);
    groups.push_back(std::move(g));
  }
  if (groups.empty()) return f;
  f.svg = grouped_bars(groups, methods, "satellites kept during the outage", "average RMS 2D error (m)", true,
                       "Average RMS error per number of visible satellites (" + stats.scheme + ")");
  f.caption = "Average RMS 2D position error per number of visible satellites (" + stats.scheme +
              "), over the outages scored by every method.";
  return f;
}

}  // namespace sumonav::results::svg
